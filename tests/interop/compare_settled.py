#!/usr/bin/env python3
"""Compare the settled beds of two run folders (bedshear's and LIGGGHTS's imported): the bulk
solid fraction and the mean coordination number of their last snapshots.

usage: compare_settled.py BEDSHEAR_RUN LIGGGHTS_RUN [--phi-tol 0.01] [--z-tol 0.25]
                          [--band LO HI] [--max-speed 0.01]
phi: exact volume of the spheres inside the band of heights [LO, HI] (m) over the band's volume
(spherical caps), a band inside the bed away from the floor's layering and the surface.
Z: grain-grain contacts per grain, 2 M / N, over every grain (wall contacts are no neighbours).
Exit status 0 when both differences are within their tolerances, 1 otherwise."""
import argparse, glob, math, os, sys
import h5py, numpy as np


def last_snapshot(folder):
    files = sorted(glob.glob(os.path.join(folder, "snapshots", "[0-9]" * 6 + ".h5")))
    if not files:
        sys.exit(f"compare_settled: no snapshots in {folder}")
    return files[-1]


def cap(r, h):
    """Volume of the part of a sphere of radius r below height h above its bottom (0..2r)."""
    h = np.clip(h, 0.0, 2.0 * r)
    return math.pi * h * h * (3.0 * r - h) / 3.0


def measure(folder, lo, hi):
    with h5py.File(last_snapshot(folder)) as f:
        x = f["grains/position"][:]
        r = f["grains/radius"][:]
        v = f["grains/velocity"][:]
        box_lo, box_hi = f["box/lo"][:], f["box/hi"][:]
        t = float(f.attrs["time"])
        j = f["contacts/j"][:] if "contacts/j" in f else np.zeros(0)
    bottom = x[:, 2] - r
    inside = cap(r, hi - bottom) - cap(r, lo - bottom)
    area = (box_hi[0] - box_lo[0]) * (box_hi[1] - box_lo[1])
    pairs = int(np.count_nonzero(j >= 0))
    return {"time": t, "grains": len(r), "phi": float(inside.sum() / (area * (hi - lo))),
            "Z": 2.0 * pairs / len(r), "max_speed": float(np.linalg.norm(v, axis=1).max()),
            "top": float((x[:, 2] + r).max())}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("bedshear_run")
    p.add_argument("liggghts_run")
    p.add_argument("--phi-tol", type=float, default=0.01)
    p.add_argument("--z-tol", type=float, default=0.25)
    p.add_argument("--band", type=float, nargs=2, default=(0.005, 0.018))
    p.add_argument("--max-speed", type=float, default=0.01)
    a = p.parse_args()
    b = measure(a.bedshear_run, *a.band)
    l = measure(a.liggghts_run, *a.band)
    ok = True
    print(f"band {a.band[0]*1e3:g}-{a.band[1]*1e3:g} mm   bedshear   LIGGGHTS   difference  tolerance")
    for key, tol in (("phi", a.phi_tol), ("Z", a.z_tol)):
        d = l[key] - b[key]
        ok = ok and abs(d) <= tol
        print(f"{key:<20} {b[key]:9.4f}  {l[key]:9.4f}  {d:+10.4f}  {tol:9.4f}")
    for key in ("grains", "time", "top", "max_speed"):
        print(f"{key:<20} {b[key]:9.4g}  {l[key]:9.4g}")
    for name, m in (("bedshear", b), ("LIGGGHTS", l)):
        if m["max_speed"] > a.max_speed:
            print(f"{name}'s bed is not settled: a grain moves at {m['max_speed']:.3g} m/s "
                  f"(> {a.max_speed:g})")
            ok = False
    print("within tolerance" if ok else "OUTSIDE TOLERANCE")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
