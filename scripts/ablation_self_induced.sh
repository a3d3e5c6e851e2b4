#!/usr/bin/env bash
# Ablation of the drag's self-induced velocity correction on a settling dense bed: the loose
# thin bed of tests/analysis/loose_bed_sheared.toml (427 grains of 2-3 mm, Gaussian kernel, cells
# of 2.5 mm, about one grain) settling from rest in the liquid, run with self_induced = none and
# = balachandar2019. Prints the grains' mean sedimentation velocity -P_z / M and their mean
# height at a few times, and the wall time of each run (docs/coupling.md, "Ablation").
# usage: scripts/ablation_self_induced.sh [end_time_s=0.3] [build_dir=build]
set -euo pipefail
cd "$(dirname "$0")/.."
end=${1:-0.3}
bin=${2:-build}/app/bedshear
out=out/ablation_self_induced
mkdir -p "$out"
for corr in none balachandar2019; do
  scene=$out/$corr.toml
  sed -e "s|^law = \"difelice\"|law = \"difelice\"\nself_induced = \"$corr\"|" \
      -e "s|^\[run\]|[probes.momentum]\n\n[run]|" \
      -e "s|^snapshot_interval = .*|snapshot_interval = 0.05|" \
      tests/analysis/loose_bed_sheared.toml >"$scene"
  start=$(date +%s.%N)
  "$bin" run "$scene" --output "$out/$corr" --end-time "$end" --overwrite --quiet
  echo "$corr wall $(echo "$(date +%s.%N) - $start" | bc) s"
done
/usr/bin/python3 - "$out" <<'PY'
import glob, os, sys
import h5py
import numpy as np
out = sys.argv[1]
for corr in ("none", "balachandar2019"):
    with h5py.File(os.path.join(out, corr, "timeseries.h5"), "r") as f:
        t = f["timeseries/time"][()]
        pz = f["timeseries/momentum/grains_z"][()]
    heights = []
    for s in sorted(glob.glob(os.path.join(out, corr, "snapshots", "*.h5"))):
        with h5py.File(s, "r") as f:
            heights.append((float(f.attrs["time"]) if "time" in f.attrs else float("nan"),
                            float(np.mean(f["grains/position"][()][:, 2]))))
    print(corr, "t [s], -P_z [kg m/s]:", [(round(float(a), 3), float(-b)) for a, b in zip(t[::10], pz[::10])])
    print(corr, "t [s], mean grain height [mm]:", [(round(a, 3), round(1e3 * z, 4)) for a, z in heights])
PY
