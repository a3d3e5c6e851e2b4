#!/bin/sh
# DEM cost per grain-step from 1 000 to 100 000 grains: one bed with its grains in the order they
# were generated in, one bed kept in spatial order, and the bed's tiles as separate simulations
# stepped in turn, all in the same run (bench_dem_scaling, beds: TiledBed.hpp). Prints each run,
# then the table: median over rounds of CPU microseconds per grain-step, its ratio to the
# 1 000-grain bed of the same arrangement and state, and the memory bandwidth of the same process.
#
# usage: bench/dem/scaling.sh BUILD_DIR [GRAIN_STEPS [ROUNDS [k ...]]]   (k tiles per side)
# env:   OUT (default /tmp/bedshear-dem-scaling.txt): the runs' lines, kept for the table;
#        BEDSHEAR_BENCH_ORDERS, BEDSHEAR_BENCH_VISIT_STEPS as bench_dem_scaling reads them (the
#        separate tiles taking s steps a visit are labelled separate/s)
set -e
build=$(cd "${1:?usage: scaling.sh BUILD_DIR [GRAIN_STEPS [ROUNDS [k ...]]]}" && pwd); shift
bin=$build/bench/dem/bench_dem_scaling
[ -x "$bin" ] || { echo "build bench_dem_scaling first (cmake --build $build --target bench_dem_scaling)"; exit 1; }
out=${OUT:-/tmp/bedshear-dem-scaling.txt}
export OMP_NUM_THREADS=1
"$bin" "$@" | tee "$out"

python3 - "$out" <<'PY'
import sys, statistics as s
rows, stream = {}, None
for l in open(sys.argv[1]):
    f = l.split()
    if f and f[0] == 'stream_GB_per_s':
        stream = float(f[1])
        continue
    kv = dict(zip(f[0::2], f[1::2]))
    key = (kv['state'], int(float(kv['grains'])), kv['order'])
    rows.setdefault(key, []).append(kv)
orders = [o for o in ('generated', 'spatial', 'separate') if any(k[2] == o for k in rows)]
def med(k, field):
    return s.median(float(r[field]) for r in rows[k])
print()
head = f"{'state':8} {'grains':>7}"
for o in orders:
    visit = next(r[0].get('visit_steps', '1') for k, r in rows.items() if k[2] == o)
    label = o if visit == '1' else f"{o}/{visit}"
    head += f" {label + ' [us]':>15} {'x 1 000':>8}"
print(head + f" {'builds':>7} {'sort share':>10} {'peak MB':>8}")
for state in ('settled', 'sheared'):
    sizes = sorted({n for (st, n, _) in rows if st == state})
    if not sizes: continue
    base = {o: med((state, sizes[0], o), 'us_per_grain_step') for o in orders}
    for n in sizes:
        line = f"{state:8} {n:7d}"
        for o in orders:
            c = med((state, n, o), 'us_per_grain_step')
            line += f" {c:15.4f} {c / base[o]:8.2f}"
        k = (state, n, "spatial" if "spatial" in orders else orders[-1])
        print(line + f" {rows[k][-1]['builds']:>7} {100 * med(k, 'reorder_share'):9.2f}% "
              f"{float(rows[k][0]['peak_resident_MB']):8.0f}")
if stream:
    print(f"\nmemory bandwidth of the same process (a stream over 200 MB): {stream:.1f} GB/s")
PY
