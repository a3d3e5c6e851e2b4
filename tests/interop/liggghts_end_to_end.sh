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
# The imported bed's phi profile holds the grains' volume above the floor: sum phi w A = sum V
# less the caps the floor's contacts overlap (about 3e-9 of V here); tolerance for the 12 digits
# of the dumps.
"$python" - "$work" << 'PY'
import sys, h5py, numpy as np
w = sys.argv[1]
with h5py.File(f"{w}/run/snapshots/000001.h5") as s:
    r = s["grains/radius"][:]
    z = s["grains/position"][:, 2]
    lo, hi = s["box/lo"][:], s["box/hi"][:]
with h5py.File(f"{w}/run/analysis/analysis.h5") as a:
    phi = a["profiles/all/phi"][:]
    width = float(a.attrs["bin_width"])
below = np.clip(r - z, 0, None)  # depth of each grain below the floor
volume = (4 / 3 * np.pi * r**3 - np.pi * below**2 * (3 * r - below) / 3).sum()
area = (hi[0] - lo[0]) * (hi[1] - lo[1])
held = phi.sum() * width * area
print(f"sum phi w A = {held:.9e} m^3, grains above the floor {volume:.9e} m^3 "
      f"(relative {held / volume - 1:.1e})")
sys.exit(0 if abs(held / volume - 1) < 1e-11 else 1)
PY
# And back into bedshear: the LIGGGHTS bed as the start of a bedshear run (from_snapshot).
snap="$work/run/snapshots/000001.h5"
sed -e '/^\[\[grains\]\]/,$d' "$data/small_bed.toml" > "$work/again.toml"
for species in large small; do
  printf '[[grains]]\nspecies = "%s"\nmaterial = "glass"\nfrom_snapshot = "%s"\n' "$species" "$snap" \
    >> "$work/again.toml"
done
printf '[effects.gravity]\n[effects.contacts]\n[effects.walls]\n[run]\ndt = 1e-6\nend_time = 1e-4\n' \
  >> "$work/again.toml"
"$bin" run "$work/again.toml" --output "$work/again" --quiet
"$python" - "$work" << 'PY'
import sys, h5py
w = sys.argv[1]
with h5py.File(f"{w}/run/snapshots/000001.h5") as a, h5py.File(f"{w}/again/snapshots/000000.h5") as b:
    same = (a["grains/position"][:] == b["grains/position"][:]).all() and len(b["grains/id"]) == 20
print("from_snapshot: the LIGGGHTS bed starts the bedshear run", "unchanged" if same else "CHANGED")
sys.exit(0 if same else 1)
PY
echo "end to end: export, LIGGGHTS, import, analyze, render, from_snapshot: passed"
