#!/usr/bin/env bash
# The main job: install what is missing, build, run the verification suite (tables on the
# terminal; report.md with its plots, results.json and summary.md in out/verification), then
# settle a reduced bed and render it and its contact network (out/images). A run of the whole
# suite (no arguments) also writes the README's summary table and overview plot.
# Extra arguments go to `bedshear verify` (e.g. --quick).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
bin=./build/app/bedshear
status=0
$bin verify --report out/verification "$@" || status=$?
/usr/bin/python3 scripts/plot_report.py out/verification/results.json out/verification
if [ $# -eq 0 ]; then
  /usr/bin/python3 scripts/readme_summary.py update out/verification README.md
fi
# The images' bed is this job's own: a second run of the job replaces the first one's.
$bin run cases/dry_settle.toml --output out/dry_settle --overwrite
for view in bed slab network; do
  $bin render out/dry_settle --view $view --out out/images/dry_settle_$view.png
done
echo "main: report out/verification/report.md (its plots in out/verification/plots), images out/images"
exit $status
