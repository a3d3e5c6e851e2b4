#!/usr/bin/env bash
# The liquid against OpenFOAM (Debian package `openfoam`) on the paper's 42 x 16 x 15 box,
# run side by side on one core, in a scratch folder. Prints both costs and their ratios.
# usage: bench/fluid/vs_openfoam.sh BUILD_DIR PEER_CASES_DIR [CORE]
#   BUILD_DIR       a bedshear build with bench_fluid (bench/fluid/bench_fluid)
#   PEER_CASES_DIR  folder with the OpenFOAM decks ico_x42/ and icotight_x42_dt0.05/
# FOAM_BASHRC must point at the package's etc/bashrc (dpkg -L openfoam | grep etc/bashrc).
set -euo pipefail
BUILD=$(realpath "$1"); PEERS=$(realpath "$2"); CORE=${3:-1}
: "${FOAM_BASHRC:?set FOAM_BASHRC to the openfoam package etc/bashrc}"
SCRATCH=$(mktemp -d /tmp/bedshear-fluid-bench.XXXXXX)
echo "scratch: $SCRATCH"

# --- OpenFOAM: icoFoam at the paper's step (per-step CPU cost from ExecutionTime, 200 steps) ---
set +u; source "$FOAM_BASHRC" >/dev/null 2>&1 || true; set -u
cp -r "$PEERS/ico_x42" "$SCRATCH/ico"
sed -i -e 's/^endTime .*/endTime         0.02;/' -e 's/^writeInterval .*/writeInterval   0.02;/' \
    "$SCRATCH/ico/system/controlDict"
(cd "$SCRATCH/ico" && blockMesh > log.blockMesh 2>&1 && taskset -c "$CORE" icoFoam > log.icoFoam 2>&1)
ico_step=$(awk '/^ExecutionTime/ {n++; t[n]=$3} END {print (t[n]-t[11])/(n-11)}' "$SCRATCH/ico/log.icoFoam")

# --- OpenFOAM: icoFoam, dt = 0.05 s, tight tolerances, to steady (the peer deck as given) ---
cp -r "$PEERS/icotight_x42_dt0.05" "$SCRATCH/icotight"
(cd "$SCRATCH/icotight" && blockMesh > log.blockMesh 2>&1 &&
  /usr/bin/time -f "%U %S" -o time.txt taskset -c "$CORE" icoFoam > log.icoFoam 2>&1)
tight_cpu=$(awk '{print $1 + $2}' "$SCRATCH/icotight/time.txt")  # user + sys, s

# --- bedshear ---
taskset -c "$CORE" "$BUILD/bench/fluid/bench_fluid" --benchmark_format=csv \
  > "$SCRATCH/bench.csv" 2>/dev/null
# CPU time (ms): the machine may be shared, and ExecutionTime and user+sys are CPU times too.
ms() { awk -F, -v n="\"$1\"" '$1 == n {print $4}' "$SCRATCH/bench.csv"; }
fixed=$(ms FixedStep); euler=$(ms FixedStepEuler); exch=$(ms FixedStepWithExchange)
adaptive=$(ms SteadyAdaptive); large=$(ms SteadyLargeSteps)

awk -v a="$ico_step" -v b="$fixed" -v b2="$euler" -v b3="$exch" -v c="$tight_cpu" -v d="$adaptive" \
    -v e="$large" 'BEGIN {
  printf "%-52s %12s %12s %8s\n", "CPU time (42x16x15, one core)", "OpenFOAM", "bedshear", "ratio"
  printf "%-52s %9.2f ms %9.2f ms %8.3f\n", "one step at dt = 1e-4 s: icoFoam vs ark324", a * 1e3, b, b / (a * 1e3)
  printf "%-52s %9.2f ms %9.2f ms %8.3f\n", "one step at dt = 1e-4 s: icoFoam vs euler", a * 1e3, b2, b2 / (a * 1e3)
  printf "%-52s %9.2f ms %9.2f ms %8.3f\n", "one step, 1e-4 s: icoFoam vs ark324 with exchange", a * 1e3, b3, b3 / (a * 1e3)
  printf "%-52s %10.2f s %10.3f s %8.3f\n", "to steady: icoFoam dt 0.05 s vs ARKODE adaptive", c, d / 1e3, d / 1e3 / c
  printf "%-52s %10.2f s %10.3f s %8.3f\n", "to steady: icoFoam dt 0.05 s vs 1 s implicit steps", c, e / 1e3, e / 1e3 / c
}'
