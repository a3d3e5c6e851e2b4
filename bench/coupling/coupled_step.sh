#!/usr/bin/env bash
# What the liquid and the coupling cost beside the grains, on the paper's step 2: the settled bed
# of cases/paper/settle.toml under the liquid (cases/paper/shear_106.toml), run for a short time
# in a scratch folder, once with every effect and once with the grains alone (the same bed, the
# same DEM steps, no liquid). Prints bedshear's own cost split (grains vs liquid and coupling, by
# effect) of both runs, the cost of one fluid step's worth of DEM, and, when OpenFOAM is installed
# (FOAM_BASHRC set), icoFoam's step on the same 42 x 16 x 15 mesh from the peer deck.
# usage: bench/coupling/coupled_step.sh BUILD_DIR SETTLED_SNAPSHOT [END_TIME] [PEER_CASES_DIR]
#   SETTLED_SNAPSHOT  e.g. out/paper_settle/snapshots/000010.h5 (bedshear run cases/paper/settle.toml)
#   END_TIME          simulated seconds of each run (default 0.01)
#   PEER_CASES_DIR    folder with the OpenFOAM deck ico_x42/ (optional)
set -euo pipefail
BUILD=$(realpath "$1"); SNAP=$(realpath "$2"); T=${3:-0.01}; PEERS=${4:-}
HERE=$(cd "$(dirname "$0")/../.." && pwd)
SCRATCH=$(mktemp -d /tmp/bedshear-coupled-bench.XXXXXX)
echo "scratch: $SCRATCH"
sed -e "s#out/paper_settle/snapshots/000010.h5#$SNAP#" -e "s#out/paper_shear_106#$SCRATCH/coupled#" \
  "$HERE/cases/paper/shear_106.toml" > "$SCRATCH/coupled.toml"
# The grains alone: the same scene without the liquid's effects (and no lid: it moves no grain).
awk '/^\[effects\.(fluid|void_fraction|drag|pressure_gradient|viscous_force|virtual_mass)\]/ {skip = 1; next}
     /^\[/ {skip = 0} !skip' "$SCRATCH/coupled.toml" |
  sed -e "s#$SCRATCH/coupled#$SCRATCH/grains#" -e 's/^lid = true/lid = false/' \
      -e '/^lid_velocity/d' > "$SCRATCH/grains.toml"

for run in coupled grains; do
  "$BUILD/app/bedshear" run "$SCRATCH/$run.toml" --end-time "$T" 2> "$SCRATCH/$run.log" >/dev/null
  echo "== $run"; grep -A1 "bedshear: cost:" "$SCRATCH/$run.log"
done

# One fluid step's worth of DEM (coupling_interval steps) against the liquid side of a fluid step.
awk -v ci="$(awk -F= '/^coupling_interval/ {gsub(/ /, "", $2); print $2}' "$SCRATCH/coupled.toml")" '
  /bedshear: cost:/ {
    match($0, /grains [0-9.e+-]+ s/); g = substr($0, RSTART + 7, RLENGTH - 9)
    match($0, /liquid and coupling [0-9.e+-]+ s/); l = substr($0, RSTART + 20, RLENGTH - 22)
    match($0, /; [0-9]+ fluid steps/); nf = substr($0, RSTART + 2, RLENGTH - 14)
    match($0, /, [0-9]+ DEM steps/); nd = substr($0, RSTART + 2, RLENGTH - 12)
    if (FILENAME ~ /coupled\.log$/) { cg = g; cl = l; cnf = nf; cnd = nd } else { gg = g; gnd = nd }
  }
  END {
    printf "DEM step, grains alone:              %8.3f ms\n", 1e3 * gg / gnd
    printf "DEM step, grains of the coupled run: %8.3f ms\n", 1e3 * cg / cnd
    printf "liquid and coupling per fluid step:  %8.3f ms (every %d DEM steps)\n", 1e3 * cl / cnf, ci
    printf "liquid and coupling / DEM of a fluid step (grains alone): %.2f\n", (cl / cnf) / (ci * gg / gnd)
    # Steadier on a shared machine: both in one process, whose speed moves alike.
    printf "liquid and coupling / DEM of a fluid step (grains of the same run): %.3f\n", (cl / cnf) / (ci * cg / cnd)
  }' "$SCRATCH/coupled.log" "$SCRATCH/grains.log"

if [ -n "${FOAM_BASHRC:-}" ] && [ -n "$PEERS" ]; then
  set +u; source "$FOAM_BASHRC" >/dev/null 2>&1 || true; set -u
  cp -r "$PEERS/ico_x42" "$SCRATCH/ico"
  sed -i -e 's/^endTime .*/endTime         0.02;/' -e 's/^writeInterval .*/writeInterval   0.02;/' \
    "$SCRATCH/ico/system/controlDict"
  (cd "$SCRATCH/ico" && blockMesh > log.blockMesh 2>&1 && icoFoam > log.icoFoam 2>&1)
  awk '/^ExecutionTime/ {n++; t[n]=$3} END {printf "icoFoam step, same mesh, dt = 1e-4 s:  %8.3f ms\n", 1e3 * (t[n]-t[11])/(n-11)}' \
    "$SCRATCH/ico/log.icoFoam"
fi
