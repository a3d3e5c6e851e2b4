#!/usr/bin/env bash
# The main job: install what is missing, build, run the verification suite (tables on the
# terminal; report.md, results.json and accuracy-cost plots in out/verification), then settle
# a reduced bed and render it and its contact network (out/images).
# Extra arguments go to `bedshear verify` (e.g. --quick).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
bin=./build/app/bedshear
status=0
$bin verify --report out/verification "$@" || status=$?
/usr/bin/python3 scripts/plot_report.py out/verification/results.json out/verification/plots
$bin run cases/dry_settle.toml --output out/dry_settle
for view in bed slab network; do
  $bin render out/dry_settle --view $view --out out/images/dry_settle_$view.png
done
echo "main: report out/verification/report.md, plots out/verification/plots, images out/images"
exit $status
