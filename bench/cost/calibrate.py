#!/usr/bin/python3
"""Measures the cost model's constants (core/scene/CostModel.hpp, docs/campaigns.md "The cost
model") on this machine: short runs of the reduced paper bed under the liquid, varied so that
each constant has a run that moves it, then the fit.

    bench/cost/calibrate.py BUILD_DIR SETTLED_SNAPSHOT [END_TIME]

SETTLED_SNAPSHOT: a settled reduced bed, e.g. out/reduced_settle/snapshots/000007.h5
(bedshear run cases/reduced/settle.toml). END_TIME: simulated seconds per run (default 0.02).

The runs (scenes written in a scratch folder from cases/reduced/shear_053.toml and
cases/paper/settle.toml):
  grains   the settled bed without the liquid                         c_grain (all four
  coupled  the bed under the liquid, 13 x 6 x 15 cells, interval 50     bed runs' grain side),
  often    the same with coupling_interval 25                           c_cell, c_coupled_grain
  fine     the same with 26 x 12 x 30 cells                             b_cell; and the model's
                                                                        error on cells finer
                                                                        than a grain
  big      the paper's 10 238 generated grains, dry, 1 ms               b_grain, b_base
  wet      the same under the liquid, with cells of the paper's size    b_coupled_grain (wet
  wet_half the same with half the grains                                against wet_half), b_cell
Each run's split (bedshear run's cost lines, wall time by phase) is scaled to the process's CPU
time, so that a loaded machine does not inflate the constants: they are for a core of one's own.
"""
import os
import re
import resource
import subprocess
import sys
import tempfile

import numpy as np
import toml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
LIQUID = ("fluid", "void_fraction", "drag", "pressure_gradient", "viscous_force", "virtual_mass")


def scene(base, folder, end, snapshot=None, cells=None, interval=None, dry=False, liquid=None,
          grains=1.0):
    s = toml.load(os.path.join(ROOT, base))
    if liquid:  # the liquid's effects of the scene `liquid`
        wet = toml.load(os.path.join(ROOT, liquid))
        for e in LIQUID:
            s["effects"][e] = wet["effects"][e]
    for g in s["grains"]:
        if "solid_volume" in g:
            g["solid_volume"] *= grains
    s["output"] = {"folder": folder, "snapshot_interval": 10.0}
    s["run"]["end_time"] = end
    for g in s["grains"]:
        if snapshot and "from_snapshot" in g:
            g["from_snapshot"] = snapshot
    if cells:
        s["effects"]["fluid"]["cells"] = cells
    if interval:
        s["run"]["coupling_interval"] = interval
    if dry:
        for e in LIQUID:
            s["effects"].pop(e, None)
        s["domain"]["lid"] = False
        s["domain"].pop("lid_velocity", None)
    path = folder + ".toml"
    with open(path, "w") as f:
        toml.dump(s, f)
    return path


def run(bedshear, path):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    r = subprocess.run([bedshear, "run", path, "--overwrite"], capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if r.returncode != 0:
        sys.exit(f"{path}: {r.stderr[-2000:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    text = r.stderr
    m = re.search(r"bedshear: (\d+) grains", text)
    cost = re.search(r"cost: grains ([0-9.e+-]+) s .*liquid and coupling ([0-9.e+-]+) s .*?"
                     r"(\d+) fluid steps, (\d+) DEM steps; peak memory ([0-9.]+) (kB|MB|GB)", text)
    cells = re.search(r"grains, (\d+) cells", text)
    # The split by effect: "  integrator 5.8 s, contacts 35.2 s, drag 88.8 s, fluid 316 s, ..."
    split = text.split("bedshear: cost:")[-1].splitlines()[1]
    by_effect = {k: float(v) for k, v in re.findall(r"(\w+) ([0-9.e+-]+) s", split)}
    scale = {"kB": 1e3, "MB": 1e6, "GB": 1e9}[cost.group(6)]
    grains, liquid = float(cost.group(1)), float(cost.group(2))
    k = cpu / (grains + liquid)  # wall time of the profile -> CPU time of the process
    return {"N": int(m.group(1)), "M": int(cells.group(1)), "fluid_steps": int(cost.group(3)),
            "dem_steps": int(cost.group(4)), "grains": k * grains, "liquid": k * liquid,
            "cpu": cpu, "wall_share": 1 / k, "peak": float(cost.group(5)) * scale,
            "fluid": k * by_effect.get("fluid", 0.0)}


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    bedshear = os.path.join(os.path.abspath(sys.argv[1]), "app", "bedshear")
    snapshot = os.path.abspath(sys.argv[2])
    end = float(sys.argv[3]) if len(sys.argv) > 3 else 0.02
    os.environ["OMP_NUM_THREADS"] = "1"
    tmp = tempfile.mkdtemp(prefix="bedshear-cost-")
    shear = "cases/reduced/shear_053.toml"
    runs = {
        "grains": scene(shear, f"{tmp}/grains", end, snapshot, dry=True),
        "coupled": scene(shear, f"{tmp}/coupled", end, snapshot),
        "fine": scene(shear, f"{tmp}/fine", end, snapshot, cells=[26, 12, 30]),
        "often": scene(shear, f"{tmp}/often", end, snapshot, interval=25),
        "big": scene("cases/paper/settle.toml", f"{tmp}/big", 0.001),
        # The settle's box is 0.1 m high: 50 cells along z give the paper's 2 mm cells (its
        # 42 x 16 x 15 over 0.03 m), so each grain covers as many cells as in the paper's runs.
        "wet": scene("cases/paper/settle.toml", f"{tmp}/wet", 0.001, cells=[42, 16, 50],
                     liquid="cases/paper/shear_106.toml"),
        "wet_half": scene("cases/paper/settle.toml", f"{tmp}/wet_half", 0.001, cells=[42, 16, 50],
                          liquid="cases/paper/shear_106.toml", grains=0.5),
    }
    r = {}
    for name, path in runs.items():
        r[name] = run(bedshear, path)
        x = r[name]
        print(f"{name:8} N {x['N']:6d} M {x['M']:5d} DEM {x['dem_steps']:7d} fluid "
              f"{x['fluid_steps']:5d}  CPU {x['cpu']:7.2f} s (wall/CPU {x['wall_share']:.2f})  "
              f"grains {x['grains']:7.2f} s liquid {x['liquid']:7.2f} s  peak "
              f"{x['peak'] / 1e6:6.1f} MB")
    g = r["grains"]
    # The grain side is the same effects with and without the liquid: the mean over the bed's runs.
    per = [r[k]["grains"] / (r[k]["dem_steps"] * r[k]["N"]) for k in ("grains", "coupled", "fine",
                                                                      "often")]
    c_grain = float(np.mean(per))
    # liquid = n_fluid (M c_cell + N c_coupled_grain): the liquid's own step (effect "fluid")
    # per cell, the rest of a fluid step (the exchange, and the liquid-side forces of the DEM
    # steps it covers) per grain; with cells about a grain wide, as the paper's (coupled, often).
    pair = (r["coupled"], r["often"])
    c_cell = float(np.mean([x["fluid"] / (x["fluid_steps"] * x["M"]) for x in pair]))
    c_cg = float(np.mean([(x["liquid"] / x["fluid_steps"] - x["M"] * c_cell) / x["N"]
                          for x in pair]))
    # The liquid-side forces are applied at every DEM step: per DEM step, from the two coupling
    # intervals (within the noise here, hence not a constant of the model).
    c, o = pair
    per_fluid = (o["liquid"] - c["liquid"]) / (o["fluid_steps"] - c["fluid_steps"])
    per_dem = (c["liquid"] - c["fluid_steps"] * per_fluid) / (c["dem_steps"] * c["N"])
    print(f"liquid per grain and DEM step (coupled against often): {per_dem:.3g} s")
    fine = r["fine"]
    model = fine["fluid_steps"] * (fine["M"] * c_cell + fine["N"] * c_cg)
    print(f"fine cells (26 x 12 x 30): liquid {fine['liquid']:.2f} s, model {model:.2f} s")
    b_grain = (r["big"]["peak"] - g["peak"]) / (r["big"]["N"] - g["N"])
    b_base = g["peak"] - g["N"] * b_grain
    # Memory with the liquid: per grain from two runs that differ in grains alone, then per cell.
    w, h = r["wet"], r["wet_half"]
    b_cg = (w["peak"] - h["peak"]) / (w["N"] - h["N"]) - b_grain
    b_cell = (w["peak"] - b_base - w["N"] * (b_grain + b_cg)) / w["M"]
    for k, x in r.items():
        model = b_base + x["N"] * b_grain + (x["M"] * b_cell + x["N"] * b_cg if x["M"] else 0)
        print(f"peak memory {k:8}: {x['peak'] / 1e6:6.1f} MB, model {model / 1e6:6.1f} MB")
    print()
    print("grain side per grain-step (grains, coupled, fine, often): "
          + ", ".join(f"{x:.3g}" for x in per) + " s")
    print(f"grain_step          = {c_grain:.3g}   # c_grain, s per grain and DEM step")
    print(f"cell_step           = {c_cell:.3g}   # c_cell, s per cell and fluid step")
    print(f"coupled_grain_step  = {c_cg:.3g}   # c_coupled_grain, s per grain and fluid step")
    print(f"base_bytes          = {b_base:.3g}")
    print(f"grain_bytes         = {b_grain:.3g}")
    print(f"cell_bytes          = {b_cell:.3g}")
    print(f"coupled_grain_bytes = {b_cg:.3g}")
    print(f"scratch: {tmp}")


if __name__ == "__main__":
    main()
