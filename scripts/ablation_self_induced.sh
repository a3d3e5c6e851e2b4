#!/usr/bin/env bash
# Ablation of the drag's self-induced velocity correction on a settling dense bed: the loose
# thin bed of tests/analysis/loose_bed_sheared.toml (427 grains of 2-3 mm, Gaussian kernel, cells
# of 2.5 mm, about one grain) settling from rest in the liquid, run with self_induced = none and
# = balachandar2019. Prints, every 0.05 s, the grains' mean height and mean settling speed
# (all, 3 mm and 2 mm), and the wall time of each run (docs/coupling.md, "Ablation").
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
print("run, t [s]: mean grain height [mm], mean settling speed -v_z [mm/s], same for 3 mm / 2 mm")
for corr in ("none", "balachandar2019"):
    for s in sorted(glob.glob(os.path.join(out, corr, "snapshots", "*.h5"))):
        with h5py.File(s, "r") as f:
            t = float(f.attrs["time"])
            z = f["grains/position"][()][:, 2]
            w = -f["grains/velocity"][()][:, 2]
            large = f["grains/radius"][()] > 1.25e-3
        print(f"{corr:16s} {t:5.2f}: {1e3 * z.mean():7.3f} {1e3 * w.mean():7.3f} | "
              f"{1e3 * w[large].mean():7.3f} {1e3 * w[~large].mean():7.3f}")
PY
