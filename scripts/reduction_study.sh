#!/usr/bin/env bash
# The reduction study (docs/reduction.md): the reduced bed at 106 mm/s, its baseline, its null
# variant and one campaign per reduction or model choice (workflow/campaigns/reduction/), run one
# after the other, the shear-time windows of the reduced campaign's 106 mm/s run (3 s of shear),
# then the page.
#   scripts/reduction_study.sh            (from anywhere; about 25 min on one core here)
# BEDSHEAR: the executable (default build/app/bedshear). REDUCED_RUN: the 3 s run whose analysis
# windows give the shear-time row (default out/campaigns/reduced/u106, made by the reduced
# campaign if missing). CORES: snakemake's --cores (default 1).
set -euo pipefail
cd "$(dirname "$0")/.."
bedshear=${BEDSHEAR:-build/app/bedshear}
reduced=${REDUCED_RUN:-out/campaigns/reduced/u106}
cores=${CORES:-1}
for study in baseline perturbed perturbed_slower stiffness dem_step depth footprint liquid_euler kernel_width \
  euler_width; do
  snakemake -s workflow/Snakefile --cores "$cores" \
    --configfile "workflow/campaigns/reduction/$study.yaml" --config bedshear="$bedshear"
done
if [ ! -f "$reduced/finished" ]; then
  snakemake -s workflow/Snakefile --cores "$cores" --configfile workflow/campaigns/reduced.yaml \
    --config bedshear="$bedshear" -- "$reduced/finished"
fi
# Shear time: the first 0.5, 1 and 2 s of shear against all 3 s (the lid starts at 0.2 s).
for to in 0.7 1.2 2.2 3.2; do
  "$bedshear" analyze "$reduced" --from 0.2 --to "$to" --no-plots --quiet \
    --out "out/reduction/shear_time/to$to"
done
/usr/bin/python3 scripts/reduction_compare.py out/reduction "$reduced" docs/reduction.md
