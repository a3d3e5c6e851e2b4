#!/usr/bin/env bash
# End to end with LIGGGHTS: export the dry scene data/small_bed.toml, run the deck in LIGGGHTS,
# import its dumps, analyse and render the imported run. Skipped (exit 77) without liggghts.
# usage: liggghts_end_to_end.sh BEDSHEAR DATA_DIR PYTHON WORK_DIR
set -euo pipefail
bin=$1 data=$2 python=$3 work=$4
if ! command -v liggghts > /dev/null; then
  echo "SKIP: liggghts is not installed (Debian: apt-get install liggghts)"
  exit 77
fi
rm -rf "$work"
mkdir -p "$work"
"$bin" export-liggghts "$data/small_bed.toml" --out "$work/deck"
(cd "$work/deck" && liggghts -in in.bedshear -log log.liggghts -screen none)
# The kept test data are this deck's output (LIGGGHTS runs serially, to the same bits).
for f in atoms_0 atoms_250000 contacts_0 contacts_250000; do
  cmp "$work/deck/$f.dump" "$data/$f.dump"
done
"$bin" import "$work"/deck/atoms_*.dump --contacts "$work"/deck/contacts_*.dump \
  --scene "$data/small_bed.toml" --out "$work/run"
# analyze takes the liquid's constants from a scene with a liquid: the same bed under water.
{ cat "$data/small_bed.toml"; printf '[effects.fluid]\ncells = [4, 4, 8]\n'; } > "$work/wet.toml"
"$bin" analyze "$work/run" --scene "$work/wet.toml" --from 0.2 --no-plots --quiet
"$bin" render "$work/run" --out "$work/last.png"
test -s "$work/last.png"
# The imported bed's phi profile holds the grains' volume: sum phi w A = sum V (exact slab
# volumes; tolerance for the 12 digits of the dumps and the float sums).
"$python" - "$work" << 'PY'
import sys, h5py, numpy as np
w = sys.argv[1]
with h5py.File(f"{w}/run/snapshots/000001.h5") as s:
    r = s["grains/radius"][:]
    lo, hi = s["box/lo"][:], s["box/hi"][:]
with h5py.File(f"{w}/run/analysis/analysis.h5") as a:
    phi = a["profiles/all/phi"][:]
    width = float(a.attrs["bin_width"])
volume = (4 / 3 * np.pi * r**3).sum()
area = (hi[0] - lo[0]) * (hi[1] - lo[1])
held = phi.sum() * width * area
print(f"sum phi w A = {held:.6e} m^3, grains {volume:.6e} m^3")
sys.exit(0 if abs(held / volume - 1) < 1e-9 else 1)
PY
echo "end to end: export, LIGGGHTS, import, analyze, render: passed"
