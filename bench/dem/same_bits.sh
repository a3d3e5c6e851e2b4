#!/bin/sh
# Whether two builds give the same bits: runs same_bits.toml (grains falling into a bed under a
# moving lid, 0.15 s) with each build, straight through and stopped at 0.1 s then restarted from
# its checkpoint, and compares every dataset of every file the runs write (snapshots, time series,
# checkpoints) byte for byte, between the builds and between the straight and restarted runs.
# For changes that must not change a bit (docs/dem.md, "Cost per grain-step"). Exit status 1 when
# something differs.
#
# usage: bench/dem/same_bits.sh BUILD_DIR_A BUILD_DIR_B      (about a minute)
# env:   SCRATCH (default /tmp/bedshear-same-bits), PYTHON (default python3: one with h5py)
set -e
here=$(cd "$(dirname "$0")" && pwd)
a=$(cd "${1:?usage: same_bits.sh BUILD_DIR_A BUILD_DIR_B}" && pwd)
b=$(cd "${2:?usage: same_bits.sh BUILD_DIR_A BUILD_DIR_B}" && pwd)
S=${SCRATCH:-/tmp/bedshear-same-bits}
rm -rf "$S" && mkdir -p "$S"
for tag in a b; do
  eval bin=\$$tag/app/bedshear
  [ -x "$bin" ] || { echo "build bedshear in $(eval echo \$$tag) first"; exit 1; }
  "$bin" run "$here/same_bits.toml" --output "$S/$tag" --quiet
  "$bin" run "$here/same_bits.toml" --output "$S/$tag-first" --end-time 0.1 --quiet
  "$bin" run "$here/same_bits.toml" --output "$S/$tag-restart" --quiet \
    --restart "$S/$tag-first/checkpoint.h5"
done 2>&1 | grep -v '^bedshear:' || true

"${PYTHON:-python3}" - "$S" <<'PY'
import os, sys, h5py, numpy as np
S = sys.argv[1]

def datasets(path):
    out = {}
    with h5py.File(path, 'r') as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                v = obj[()]
                out[name] = v.tolist() if isinstance(v, np.ndarray) and v.dtype == object else (
                    v.tobytes() if isinstance(v, np.ndarray) else v)
        f.visititems(visit)
    return out

def compare(p, q):
    x, y = datasets(p), datasets(q)
    bad = sorted(k for k in set(x) | set(y) if x.get(k) != y.get(k))
    print(f"{os.path.relpath(p, S):34} {os.path.relpath(q, S):40} {len(x):3} datasets, "
          + (f"differ: {', '.join(bad)}" if bad else "same bits"))
    return not bad

def files(run):
    d = os.path.join(S, run)
    snaps = sorted(os.listdir(os.path.join(d, 'snapshots')))
    return [os.path.join(d, 'checkpoint.h5'), os.path.join(d, 'timeseries.h5')] + [
        os.path.join(d, 'snapshots', s) for s in snaps]

ok = True
for run in ('', '-first', '-restart'):
    fa, fb = files('a' + run), files('b' + run)
    if len(fa) != len(fb):
        print(f"run{run}: {len(fa)} files against {len(fb)}")
        ok = False
    for p, q in zip(fa, fb):
        ok = compare(p, q) and ok
# The restarted run's last snapshot and checkpoint against the straight run's (same build).
for tag in 'ab':
    ok = compare(files(tag)[-1], files(tag + '-restart')[-1]) and ok
    ok = compare(files(tag)[0], files(tag + '-restart')[0]) and ok
print('same bits' if ok else 'DIFFERENT')
sys.exit(0 if ok else 1)
PY
