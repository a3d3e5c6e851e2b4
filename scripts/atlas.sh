#!/usr/bin/env bash
# The accuracy-cost atlas of the bed and the effect ablation with one command (docs/atlas.md):
# the campaign workflow/campaigns/atlas.yaml (--quick: atlas_quick.yaml) through
# workflow/Snakefile, ending with the page OUT/atlas.md. Killed, the same command resumes.
#   scripts/atlas.sh [--quick] [--cores N] [--campaign FILE] [--directory DIR] [SNAKEMAKE_ARGS...]
# --cores N      runs at once (default 1: the runs' wall times are the cost they measure)
# --campaign F   another campaign file of this form
# --directory D  the working directory the campaign's paths are relative to (default: the
#                repository's root)
# --report R     copy the page (with atlas.json and atlas_figures/) into R/atlas/, where
#                `bedshear verify --report R` links it from report.md; default for the full atlas:
#                out/verification (of the working directory), none for --quick or --campaign
# A campaign or a variant's scene bedshear cannot read (a key it does not know) exits 2, naming
# it, before anything runs.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
campaign=$root/workflow/campaigns/atlas.yaml
cores=1
dir=$root
extra=()
while [ $# -gt 0 ]; do
  case $1 in
    --quick) campaign=$root/workflow/campaigns/atlas_quick.yaml; report=${report-} ;;
    --report) report=${2:?--report needs a folder}; shift ;;
    --cores) cores=${2:?--cores needs a number}; shift ;;
    --campaign) campaign=$(realpath "${2:?--campaign needs a file}"); report=${report-}; shift ;;
    --directory) dir=${2:?--directory needs a folder}; shift ;;
    -h | --help) sed -n '2,14p' "$0"; exit 0 ;;
    *) extra+=("$1") ;;
  esac
  shift
done
if [ ! -f "$campaign" ]; then
  echo "atlas: error: campaign file '$campaign' not found; remedy: give --campaign FILE" >&2
  exit 2
fi
cd "$dir"
smk=(snakemake -s "$root/workflow/Snakefile" --configfile "$campaign" --cores "$cores")
# Plan first: the campaign's keys and every scene are checked while the workflow is parsed.
if ! plan=$("${smk[@]}" -n -q "${extra[@]}" 2>&1); then
  echo "$plan" | grep -v "^\s*$" | grep -iE "error|remedy|unknown|campaign" >&2 || echo "$plan" >&2
  echo "atlas: error: the campaign $campaign cannot run (above); nothing was run" >&2
  exit 2
fi
start=$(date +%s)
"${smk[@]}" "${extra[@]}"
page=$(/usr/bin/python3 -c 'import sys, yaml; c = yaml.safe_load(open(sys.argv[1]))
print(c["out"] + "/" + c["report"]["page"])' "$campaign")
echo "atlas: $(($(date +%s) - start)) s of wall time for this call; the page: $dir/$page"
report=${report-out/verification}
if [ -n "$report" ]; then
  mkdir -p "$report/atlas"
  cp "$page" "${page%.md}.json" "$report/atlas/"
  cp -r "$(dirname "$page")/atlas_figures" "$report/atlas/"
  [ "$(basename "$page")" = atlas.md ] || mv "$report/atlas/$(basename "$page")" "$report/atlas/atlas.md"
  echo "atlas: copied to $report/atlas/ (bedshear verify --report $report links it)"
fi
