#!/bin/sh
# bedshear DEM against LIGGGHTS on the same beds, side by side in one run.
#
# Builds the peer beds with the LIGGGHTS decks in ./liggghts (pour + settle, pre-shear), dumps
# their grains, then times 20 000 steps of each bed, settled and top-sheared, alternating
# LIGGGHTS and bedshear round after round on the same core, and prints microseconds per grain per
# step and the ratio (LIGGGHTS time / bedshear time = how many times more grain-steps per second).
#
# usage: bench/dem/run_peer.sh BUILD_DIR [sizes...]      sizes: t1100 t4500 t10000 (default t1100 t4500)
# env:   SCRATCH (default /tmp/bedshear-dem-peer; beds are reused when present), NRUN (default 3),
#        STEPS (default 20000), CORE (default 0)
# Needs: liggghts (Debian package), python3, taskset (util-linux).
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:?usage: run_peer.sh BUILD_DIR [sizes]}" && pwd); shift
sizes=${*:-t1100 t4500}
S=${SCRATCH:-/tmp/bedshear-dem-peer}; NR=${NRUN:-3}; ST=${STEPS:-20000}; CORE=${CORE:-0}
bin=$build/bench/dem/bench_dem_peer
[ -x "$bin" ] || { echo "build bench_dem_peer first (cmake --build $build --target bench_dem_peer)"; exit 1; }
export OMP_NUM_THREADS=1
mkdir -p "$S" && cp "$here"/liggghts/* "$S"/ && cd "$S"
[ -f psd.inc ] || python3 gen_psd.py > /dev/null
pin() { if command -v taskset > /dev/null; then taskset -c "$CORE" "$@"; else "$@"; fi; }

geom() {  # tag -> Lx Ly N zc vmaxlim
  case $1 in
    t1100) echo 0.03 0.015 1100 0.0222 1e-3 ;;
    t4500) echo 0.06 0.03 4500 0.0224 1e-3 ;;
    t10000) echo 0.10 0.04 10000 0.0222 5e-3 ;;
    *) echo "unknown size $1" >&2; exit 1 ;;
  esac
}

for t in $sizes; do
  set -- $(geom $t); Lx=$1; Ly=$2; N=$3; zc=$4; vl=$5
  [ -f settled_$t.restart ] || { echo "settling $t (LIGGGHTS pour + settle)"; pin liggghts -in in.bed_settle -var Lx $Lx -var Ly $Ly -var N $N -var tag $t -var vmaxlim $vl -log settle_$t.log -screen none; }
  [ -f sheared_$t.restart ] || { echo "pre-shearing $t (50 000 steps)"; pin liggghts -in in.bed_time -var rin settled_$t.restart -var Ly $Ly -var nsteps 50000 -var skin 0.0002 -var shear 1 -var zc $zc -var mu 0.1 -var U 0.1 -var wr 1 -var rout sheared_$t.restart -log preshear_$t.log -screen none; }
  for st in settled sheared; do
    [ -f ${st}_$t.state ] || pin liggghts -in in.bed_time -var rin ${st}_$t.restart -var Ly $Ly -var nsteps 0 -var skin 0.0002 -var shear 0 -var zc $zc -var mu 0.1 -var U 0.1 -var wd 1 -var dout ${st}_$t.state -log none -screen none
  done
done

rm -f times.txt
r=0
while [ $r -lt $NR ]; do
  for t in $sizes; do
    set -- $(geom $t); Lx=$1; Ly=$2; N=$3; zc=$4
    for st in settled sheared; do
      sh=0; [ $st = sheared ] && sh=1
      lt=$(pin liggghts -in in.bed_time -var rin ${st}_$t.restart -var Ly $Ly -var nsteps $ST -var skin 0.0002 -var shear $sh -var zc $zc -var mu 0.1 -var U 0.1 -log none | sed -n 's/^Loop time of \([0-9.eE+-]*\) on 1 procs for \([0-9]*\) steps with \([0-9]*\) atoms.*/\1 \3/p')
      bs=$(pin "$bin" ${st}_$t.state $Lx $Ly $ST $sh $zc 0.0002)
      echo "$t $st $lt $(echo "$bs" | awk '{print $6, $2, $10, $12}')" >> times.txt
    done
  done
  r=$((r+1))
done

python3 - "$ST" <<'PY'
import sys, statistics as s
steps = int(sys.argv[1]); rows = {}
for l in open('times.txt'):
    t, st, lt, ln, bt, bn, builds, contacts = l.split()
    rows.setdefault((t, st), []).append((float(lt), int(ln), float(bt), int(float(bn)), builds, contacts))
print(f"{'bed':8} {'state':8} {'grains':>7} {'LIGGGHTS us/grain-step':>23} {'bedshear us/grain-step':>23} {'ratio (median of rounds)':>25} {'builds':>7}")
for (t, st), v in rows.items():
    lg = [a / (steps * n) * 1e6 for a, n, *_ in v]
    bs = [b / (steps * n) * 1e6 for _, _, b, n, *_ in v]
    ratio = [a / b for a, b in zip(lg, bs)]
    print(f"{t:8} {st:8} {v[0][3]:7d} {s.median(lg):23.4f} {s.median(bs):23.4f} {s.median(ratio):25.2f} {v[-1][4]:>7}")
PY
