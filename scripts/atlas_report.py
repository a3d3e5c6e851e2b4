#!/usr/bin/python3
"""The accuracy-cost atlas page (docs/atlas.md): one table per axis, a log-log plot per quantity
of the change against the cost (CPU time), the GCI of the mesh axis and the cheapest settings.

    scripts/atlas_report.py MANIFEST PAGE

MANIFEST is a campaign's manifest.json (workflow/Snakefile) whose runs carry variants with `axes`
(the tables a run is a row of, with its label) and `reference` (the tables it is the reference
of). Each run's folder holds run_status.json, analysis_status.json and, when it ran through its
window, analysis/analysis.h5 (`bedshear analyze`). Figures go to PAGE's folder, atlas_figures/.
"""
import json
import math
import os
import sys

import numpy as np
import toml

import atlas_measures as am

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# The cheapest-settings table: a setting is "within X %" when every change is at most X % (alpha:
# X/100 in alpha's own units, 0 to 1).
THRESHOLDS = (0.05, 0.10)
# Axes of numerical settings (the cheapest-settings table); the ablation changes the physics.
NUMERICAL = ("dem_step", "coupling", "mesh", "integrator", "tensile", "wall")
TITLES = {"dem_step": "DEM step", "coupling": "Coupling interval (DEM steps per fluid step)",
          "mesh": "Fluid mesh", "integrator": "Fluid integrator",
          "tensile": "Tensile end of contact", "wall": "Wall convention",
          "ablation": "Effect ablation (against the paper's settings)"}


def fail(message):
    print(f"atlas_report: error: {message}", file=sys.stderr)
    sys.exit(2)


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, json.JSONDecodeError):
        return None


def load_run(run, root):
    folder = os.path.join(root, run["folder"])
    status = read_json(f"{folder}/run_status.json") or {}
    analysis = read_json(f"{folder}/analysis_status.json") or {}
    out = {"id": run["id"], "variant": run["variant"], "folder": folder, "status": status,
           "analysis_status": analysis, "data": None}
    h5 = f"{folder}/analysis/analysis.h5"
    if analysis.get("exit_status") == 0 and os.path.exists(h5):
        out["data"] = am.read_analysis(h5)
        out["data"]["u_bed_max"] = am.liquid_speed_in_bed(
            f"{folder}/snapshots", out["data"]["t_from"], out["data"]["z_s"])
    scene = os.path.join(root, os.path.dirname(run["folder"]), "scenes", f"{run['id']}.toml")
    out["scene"] = toml.load(scene) if os.path.exists(scene) else {}
    return out


def first_stages(out):
    """{stage: run_status} of the settle and pre-shear stages in the campaign's folder."""
    names = sorted(n for n in os.listdir(out) if n.startswith("settle")
                   and os.path.exists(os.path.join(out, n, "run_status.json")))
    return {n: read_json(os.path.join(out, n, "run_status.json")) or {} for n in names}


def outcome(r):
    s = r["status"]
    if not s:
        return "not run"
    if s.get("exit_status") is None:
        return "cut short, to be resumed"
    if s["exit_status"] != 0:
        return f"stopped: {s.get('message', '')}"
    if not r["analysis_status"]:
        return "ran, not analysed yet"
    if r["data"] is None:
        return f"no analysis: {r['analysis_status'].get('message', '')}"
    return "ok"


def fmt(d, key, noise=None):
    """'value ± error' of a difference, bold when it exceeds its error bar and the null
    variant's change of the same quantity (`noise`: its differences; None: no null variant)."""
    if d is None:
        return "–"
    v, e = d[key]
    if not (math.isfinite(v) and math.isfinite(e)):
        return "n/a"
    scale = 1 if key == "alpha" else 100
    text = f"{scale * v:.3g} ± {scale * e:.2g}"
    return f"**{text}**" if v > e and v > am.noise_floor(noise, key) else text


def null_variant(runs):
    """The run marked `noise: true` (a change no quantity resolves, e.g. the lid 1e-6 faster)
    and its differences against its table's reference, the spread between two runs from the
    same start; (None, None) without one."""
    marked = [r for r in runs if r["variant"] and r["variant"].get("noise")]
    if len(marked) > 1:
        fail(f"{len(marked)} variants are marked noise: true; remedy: mark one null variant")
    if not marked:
        return None, None
    axis = next(iter(marked[0]["variant"].get("axes", {})), None)
    if axis is None:
        fail(f"the null variant `{marked[0]['id']}` is in no table; remedy: give it an axis")
    _, ref, _ = axis_rows(runs, axis)
    if marked[0]["data"] is None or ref["data"] is None:
        return marked[0], None
    return marked[0], am.differences(marked[0]["data"], ref["data"])


def axis_rows(runs, axis):
    rows = [r for r in runs if r["variant"] and axis in r["variant"].get("axes", {})]
    refs = [r for r in rows if axis in r["variant"].get("reference", [])]
    if len(refs) != 1:
        fail(f"axis '{axis}' needs exactly one variant with it in 'reference', has {len(refs)}; "
             "remedy: mark the finest setting of the axis")
    # A study cut short: without the finest setting's analysis, the axis's first analysed row
    # stands in, and the page says so.
    if refs[0]["data"] is None:
        stand_in = next((r for r in rows if r["data"] is not None), refs[0])
        return rows, stand_in, refs[0]
    return rows, refs[0], refs[0]


def cells_size(scene):
    size = scene.get("domain", {}).get("size", [0, 0, 0])
    cells = scene.get("effects", {}).get("fluid", {}).get("cells", [1, 1, 1])
    return am.representative_size(float(np.prod(size)), float(np.prod(cells)))


def figure_profiles(rows, axis, folder):
    fig, ax = plt.subplots(1, 2, figsize=(9, 4.2), sharey=True)
    for r in rows:
        if r["data"] is None:
            continue
        d = r["data"]
        label = r["variant"]["axes"][axis]
        ax[0].plot(d["phi"], d["z_over_d"], label=label)
        ax[1].semilogx(np.maximum(d["vx"], 1e-7), d["z_over_d"], label=label)
    ax[0].set_xlabel("φ")
    ax[0].set_ylabel("z / d")
    ax[1].set_xlabel("V_x (m/s)")
    if ax[1].get_lines():
        ax[1].legend(fontsize=7)
    fig.suptitle(TITLES[axis])
    fig.tight_layout()
    name = f"profiles_{axis}.png"
    fig.savefig(os.path.join(folder, name), dpi=90)
    plt.close(fig)
    return name


def figure_cost(entries, quantity, folder):
    fig, ax = plt.subplots(figsize=(6, 4.2))
    shown = 0
    for axis in TITLES:
        pts = [(e["cpu"], e["diff"][quantity][0]) for e in entries
               if e["axis"] == axis and e["diff"] and e["diff"][quantity][0] > 0 and e["cpu"] > 0]
        if pts:
            ax.loglog(*zip(*pts), "o", label=TITLES[axis].split(" (")[0])
            shown += len(pts)
    ax.set_xlabel("CPU time of the run (s): its wall time on a core of its own")
    ax.set_ylabel(f"change of {am.LABELS[quantity]}" + (" (α)" if quantity == "alpha" else
                                                         " (fraction)"))
    ax.set_title(f"{am.LABELS[quantity]}: change against the axis's reference vs cost")
    if shown:
        ax.legend(fontsize=7)
    fig.tight_layout()
    name = f"cost_{quantity}.png"
    fig.savefig(os.path.join(folder, name), dpi=90)
    plt.close(fig)
    return name


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    manifest, page = sys.argv[1:]
    m = read_json(manifest)
    if m is None:
        fail(f"{manifest}: not a manifest; remedy: run the campaign's workflow first")
    root = os.getcwd()  # the manifest's folders are relative to the workflow's directory
    runs = [load_run(r, root) for r in m["runs"]]
    axes = [a for a in TITLES if any(r["variant"] and a in r["variant"].get("axes", {})
                                     for r in runs)]
    figures = os.path.join(os.path.dirname(os.path.abspath(page)), "atlas_figures")
    os.makedirs(figures, exist_ok=True)
    lines = ["# The accuracy–cost atlas of the bed", "",
             "Written by `scripts/atlas_report.py` from the campaign's runs "
             f"(`bedshear analyze {' '.join(m.get('analyze', []))}`). Each row changes one "
             "setting of the paper's; every change is against the table's reference, the finest "
             "setting (for the ablation: the paper's settings), with its error bar from the two "
             "runs' block averages; **bold**: the change exceeds its error bar and, when the "
             "campaign has a null variant (`noise: true`, a change no quantity resolves), that "
             "variant's change of the same quantity: the spread between two runs from the same "
             "start, which the error bars over time within a run do not hold.", "",
             am.METHOD, ""]
    total_wall = sum(r["status"].get("wall_seconds", 0) for r in runs)
    total_cpu = sum(r["status"].get("cpu_seconds", 0) for r in runs)
    stages = first_stages(os.path.dirname(os.path.abspath(manifest)))
    lines += [f"Runs: {len(runs)}, {sum(outcome(r) == 'ok' for r in runs)} analysed; their wall "
              f"time {total_wall / 60:.1f} min, CPU time {total_cpu / 60:.1f} min. The shared "
              "start (" + ", ".join(f"`{k}` {v.get('wall_seconds', 0) / 60:.1f} min of wall time, "
                                    f"{v.get('cpu_seconds', 0) / 60:.1f} min of CPU"
                                    for k, v in stages.items())
              + ") before them. The analyses add a few seconds per run.", ""]
    null_run, noise = null_variant(runs)
    if null_run is not None:
        lines += [f"Null variant: `{null_run['id']}` ("
                  + ("its differences are the noise floor of every table)." if noise else
                     "not analysed: no noise floor, the error bars alone decide)."), ""]
    entries = []
    for axis in axes:
        rows, ref, finest = axis_rows(runs, axis)
        note = "" if ref is finest else (
            f" The finest setting, {finest['variant']['axes'][axis]} (`{finest['id']}`), has "
            f"no analysis ({outcome(finest)}): the changes are against this row instead.")
        lines += [f"## {TITLES[axis]}", "",
                  f"Reference: {ref['variant']['axes'][axis]} (`{ref['id']}`).{note}", "",
                  "| setting | run | wall (s) | CPU (s) | Δφ (%) | ΔV_x (%) | Δz_s (%) | Δz_c (%) "
                  "| Δ⟨Z⟩ (%) | Δα | max liquid speed in the bed (mm/s) | ⟨F_c⟩/(m g) in the bed "
                  "| result |", "|" + "---|" * 13]
        for r in rows:
            diff = am.differences(r["data"], ref["data"]) if r["data"] and ref["data"] else None
            s = r["status"]
            wall, cpu = s.get("wall_seconds", 0), s.get("cpu_seconds", 0)
            entries.append({"axis": axis, "row": r, "diff": diff, "wall": wall, "cpu": cpu,
                            "ref": ref})
            d = r["data"] or {}
            res = outcome(r) + "".join(f"; {w}" for w in s.get("warnings", []))
            lines.append(
                f"| {r['variant']['axes'][axis]} | `{r['id']}` | {wall:.0f} | {cpu:.0f} | "
                + " | ".join(fmt(diff, q, None if r is null_run else noise)
                             for q in am.QUANTITIES)
                + f" | {1e3 * d['u_bed_max']:.1f} | {d['fc_over_weight']:.3f} | {res} |"
                if d else
                f"| {r['variant']['axes'][axis]} | `{r['id']}` | {wall:.0f} | {cpu:.0f} | "
                + " | ".join("–" for _ in am.QUANTITIES) + f" | – | – | {res} |")
        lines += ["", f"![profiles]({'atlas_figures/' + figure_profiles(rows, axis, figures)})", ""]
        if axis == "mesh":
            lines += mesh_gci(rows)
    lines += ["## Change against cost", "",
              "One point per run and quantity (log–log; the references, whose change is 0, and "
              "runs without an analysis are not drawn). The cost is the run's CPU time, which is "
              "its wall time when it has a core of its own; on a shared machine the wall time "
              "also measures the other work (both are in the tables).", ""]
    for q in am.QUANTITIES:
        lines.append(f"![{q}](atlas_figures/{figure_cost(entries, q, figures)})")
    lines += ["", cheapest_table(entries, noise), ""]
    with open(page, "w") as f:
        f.write("\n".join(lines))
    # The same rows for programs (tests/workflow/test_atlas.py): per axis and run, its outcome,
    # times and the changes with their error bars.
    rows = [{"axis": e["axis"], "run": e["row"]["id"], "reference": e["ref"]["id"],
             "outcome": outcome(e["row"]), "exit_status": e["row"]["status"].get("exit_status"),
             "warnings": e["row"]["status"].get("warnings", []), "wall_seconds": e["wall"],
             "cpu_seconds": e["row"]["status"].get("cpu_seconds", 0),
             "changes": e["diff"]} for e in entries]
    with open(os.path.splitext(page)[0] + ".json", "w") as f:
        json.dump({"rows": rows, "stages": stages, "null": null_run["id"] if null_run else None,
                   "noise": noise}, f, indent=1, allow_nan=True)


def mesh_gci(rows):
    ok = sorted((r for r in rows if r["data"]), key=lambda r: cells_size(r["scene"]))
    out = ["### Grid convergence (GCI, Celik et al. 2008)", ""]
    if len(ok) != 3:
        return out + [f"Needs three analysed meshes, has {len(ok)}: no GCI.", ""]
    h = [cells_size(r["scene"]) for r in ok]
    out += [f"Representative cell sizes (V/N)^(1/3): {', '.join(f'{1e3 * x:.2f} mm' for x in h)}.",
            "", "| quantity | fine, middle, coarse | status | apparent order p | extrapolated "
            "| GCI fine (%) |", "|---|---|---|---|---|---|"]
    for name, label in am.GCI_SCALARS:
        phi = [r["data"]["scalars"][name] for r in ok]
        g = am.gci(h, phi)
        vals = ", ".join(f"{v:.4g}" for v in phi)
        if g["status"] in ("monotone", "oscillatory"):
            out.append(f"| {label} | {vals} | {g['status']} | {g['p']:.2f} | {g['phi_ext']:.4g} "
                       f"| {100 * g['gci_fine']:.2f} |")
        else:
            out.append(f"| {label} | {vals} | {g['status']}: {g['message']} | – | – | – |")
    return out + [""]


def cheapest_table(entries, noise=None):
    lines = ["## Cheapest settings within X %", "",
             "Per numerical axis, the run of least CPU time whose every change (φ, V_x, z_s, z_c, "
             "⟨Z⟩; α in its own units, X/100) is within X % of the axis's reference, within "
             "its error bar or at most the null variant's change (not told apart from the runs' "
             "noise); ✗: no analysed run.", "",
             "| axis | " +
             " | ".join(f"within {100 * x:g} %" for x in THRESHOLDS) + " |",
             "|---|" + "---|" * len(THRESHOLDS)]
    for axis in NUMERICAL:
        rows = [e for e in entries if e["axis"] == axis and e["diff"]]
        if not rows:
            continue
        cells = []
        for x in THRESHOLDS:
            fits = [e for e in rows if am.within(e["diff"], x, noise)]
            best = min(fits, key=lambda e: e["cpu"]) if fits else None
            cells.append("✗" if best is None else
                         f"{best['row']['variant']['axes'][axis]} ({best['cpu']:.0f} s CPU)")
        lines.append(f"| {TITLES[axis]} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


if __name__ == "__main__":
    main()
