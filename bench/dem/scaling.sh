#!/bin/sh
# DEM cost per grain-step from 1 000 to 100 000 grains, grains in the order they were generated
# in and kept in spatial order, both in the same run (bench_dem_scaling, beds: TiledBed.hpp).
# Prints each run, then the table: median over rounds of CPU microseconds per grain-step, its ratio to
# the 1 000-grain bed of the same order and state, and generated / spatial.
#
# usage: bench/dem/scaling.sh BUILD_DIR [GRAIN_STEPS [ROUNDS [k ...]]]   (k tiles per side)
# env:   OUT (default /tmp/bedshear-dem-scaling.txt): the runs' lines, kept for the table
set -e
build=$(cd "${1:?usage: scaling.sh BUILD_DIR [GRAIN_STEPS [ROUNDS [k ...]]]}" && pwd); shift
bin=$build/bench/dem/bench_dem_scaling
[ -x "$bin" ] || { echo "build bench_dem_scaling first (cmake --build $build --target bench_dem_scaling)"; exit 1; }
out=${OUT:-/tmp/bedshear-dem-scaling.txt}
export OMP_NUM_THREADS=1
"$bin" "$@" | tee "$out"

python3 - "$out" <<'PY'
import sys, statistics as s
rows = {}
for l in open(sys.argv[1]):
    f = l.split()
    kv = dict(zip(f[0::2], f[1::2]))
    key = (kv['state'], int(float(kv['grains'])), kv['order'])
    rows.setdefault(key, []).append(kv)
def med(k, field):
    return s.median(float(r[field]) for r in rows[k])
print()
print(f"{'state':8} {'grains':>7} {'generated [us]':>15} {'x 1 000':>8} {'spatial [us]':>13} {'x 1 000':>8} {'generated / spatial':>20} {'builds':>7} {'sort share':>10} {'peak MB':>8}")
for state in ('settled', 'sheared'):
    sizes = sorted({n for (st, n, _) in rows if st == state})
    if not sizes: continue
    base = {o: med((state, sizes[0], o), 'us_per_grain_step') for o in ('generated', 'spatial')}
    for n in sizes:
        g = med((state, n, 'generated'), 'us_per_grain_step')
        p = med((state, n, 'spatial'), 'us_per_grain_step')
        k = (state, n, 'spatial')
        print(f"{state:8} {n:7d} {g:15.4f} {g / base['generated']:8.2f} {p:13.4f} {p / base['spatial']:8.2f} {g / p:20.2f} "
              f"{rows[k][-1]['builds']:>7} {100 * med(k, 'reorder_share'):9.2f}% {float(rows[k][-1]['peak_resident_MB']):8.0f}")
PY
