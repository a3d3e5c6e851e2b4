#!/usr/bin/env bash
# Wall time and peak memory of `bedshear analyze` on a 10 000-grain run of 200 snapshots (made
# by make_analysis_run in a scratch folder, ~4 MB a snapshot), with the plots off and on.
# usage: bench/analysis/analyze_10k.sh BUILD_DIR [SNAPSHOTS=200] [GRAINS=10000]
set -euo pipefail
BUILD=$(realpath "$1"); N=${2:-200}; GRAINS=${3:-10000}
SCRATCH=$(mktemp -d /tmp/bedshear-analyze-bench.XXXXXX)
trap 'rm -rf "$SCRATCH"' EXIT
"$BUILD/bench/analysis/make_analysis_run" "$SCRATCH/run" "$N" "$GRAINS"
echo "run folder: $(du -sh "$SCRATCH/run" | cut -f1); one snapshot: $(du -h "$SCRATCH/run/snapshots/000000.h5" | cut -f1)"
for plots in --no-plots ""; do
  /usr/bin/time -f "analyze ${plots:-with plots}: %e s wall, %M KB peak resident" \
    "$BUILD/app/bedshear" analyze "$SCRATCH/run" --scene "$SCRATCH/run/scene.toml" \
    --out "$SCRATCH/analysis" --quiet $plots > "$SCRATCH/analyze.log"
done
grep -E "theta|z_s " "$SCRATCH/analysis/summary.md" | head -4
