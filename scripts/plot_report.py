#!/usr/bin/env python3
"""Plots of the verification report, at the paths report.md embeds (results.json names them):

- plots/overview.png: every case in one figure, its worst error / tolerance against its wall
  time (log-log; the stability cases marked apart; above 1 a case fails);
- for every table that has an error column and a wall-time column, error against wall time
  (the accuracy-cost curve), log-log, points joined in the table's order (coarse to fine).

- for every NAME.series.csv a case writes beside results.json (first column the abscissa, one
  column per curve): plots/NAME.png, every curve against the first column.

usage: plot_report.py out/verification/results.json out/verification
"""
import csv
import glob
import json
import math
import os
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def column(cols, *words):
    for i, c in enumerate(cols):
        low = c.lower()
        if all(w in low for w in words):
            return i
    return None


def worst_ratio(case):
    """Largest |error| / tolerance of a case's checks, as report.md states it (None if unknown)."""
    worst = 0.0
    for c in case["checks"]:
        v, ref, tol = c["value"], c["reference"], c["tolerance"]
        if v is None or ref is None or tol is None:
            return None
        err = abs(v - ref) / (abs(ref) if c["relative"] else 1.0)
        if not math.isfinite(err):
            return None
        # an exact check (tolerance 0) counts 0 when met and without bound when not
        worst = max(worst, err / tol if tol > 0 else (0.0 if err == 0 else math.inf))
    return worst if case["checks"] else None


def overview(results, path):
    fig, ax = plt.subplots(figsize=(8, 5.5))
    floor = 1e-17  # checks at exact round-off zero are drawn at this floor
    for hard in (False, True):
        pts = [(c["wall_seconds"], max(worst_ratio(c), floor), c["name"]) for c in results
               if c["name"].startswith("hard_") == hard and worst_ratio(c) is not None
               and math.isfinite(worst_ratio(c)) and c["wall_seconds"] > 0]
        if not pts:
            continue
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], "s" if hard else "o",
                  label="stability suite" if hard else "model checks",
                  color="tab:red" if hard else "tab:blue")
        for x, y, name in pts:
            ax.annotate(name, (x, y), fontsize=6, xytext=(3, 2), textcoords="offset points")
    ax.axhline(1.0, color="k", lw=0.8, ls="--")
    ax.text(ax.get_xlim()[0], 1.2, " tolerance", fontsize=7, va="bottom")
    ax.set_xlabel("wall time of the case [s]")
    ax.set_ylabel("worst error / tolerance of its checks")
    ax.set_title("bedshear verification: accuracy and cost of every case", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def table_plot(case, table, path):
    cols = table["columns"]
    wall = column(cols, "wall")
    errs = [i for i, c in enumerate(cols) if "error" in c.lower() and i != wall]
    fig, ax = plt.subplots(figsize=(5.5, 4))
    families = {}
    for r in table["rows"]:
        key = str(r[0]).split(" ")[0] if isinstance(r[0], str) else ""
        families.setdefault(key, []).append(r)
    markers = "os^vDx"
    for e in errs:
        for k, (family, rows) in enumerate(families.items()):
            pts = [(r[wall], abs(r[e])) for r in rows
                   if isinstance(r[wall], (int, float)) and isinstance(r[e], (int, float))
                   and r[wall] > 0 and r[e] and math.isfinite(r[e])]
            if not pts:
                continue
            label = cols[e] if len(families) == 1 else f"{cols[e]}: {family}"
            ax.loglog([p[0] for p in pts], [p[1] for p in pts],
                      markers[k % len(markers)] + "-", label=label)
    ax.set_xlabel(cols[wall])
    ax.set_ylabel("error")
    ax.set_title(textwrap.fill(f"{case['name']}: {table['title']}", 60), fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def plot_series(path, out_dir):
    with open(path) as f:
        rows = list(csv.reader(f))
    head, data = rows[0], [[float(x) for x in r] for r in rows[1:] if r]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    styles = ["-", "--", ":", "-."]
    for c in range(1, len(head)):
        ax.plot([r[0] for r in data], [r[c] for r in data], styles[(c - 1) % len(styles)],
                label=head[c], lw=1.2)
    # Spikes (e.g. liquid jets of a kernel at its limits) may not hide the curves: the axis
    # spans the 1st to 99th percentile of all values.
    values = sorted(v for r in data for v in r[1:] if math.isfinite(v))
    if values:
        lo, hi = values[len(values) // 100], values[-1 - len(values) // 100]
        pad = 0.05 * (hi - lo or 1)
        ax.set_ylim(lo - pad, hi + pad)
    name = os.path.basename(path)[: -len(".series.csv")]
    ax.set_xlabel(head[0])
    ax.set_title(name, fontsize=9)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, name + ".png"), dpi=130)
    plt.close(fig)



def main(results_path, report_dir):
    with open(results_path) as f:
        results = json.load(f)
    os.makedirs(os.path.join(report_dir, "plots"), exist_ok=True)
    overview(results, os.path.join(report_dir, "plots", "overview.png"))
    written = 1
    for case in results:
        for table in case["tables"]:
            if table.get("plot"):
                table_plot(case, table, os.path.join(report_dir, table["plot"]))
                written += 1
    for path in sorted(glob.glob(os.path.join(os.path.dirname(results_path), "*.series.csv"))):
        plot_series(path, os.path.join(report_dir, "plots"))
        written += 1
    print(f"plot_report: {written} plots in {os.path.join(report_dir, 'plots')}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
