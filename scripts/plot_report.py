#!/usr/bin/env python3
"""Plots of the verification report: for every table with an error column and a wall-time
column, error against wall time (the accuracy-cost curve), log-log, points joined in the table's order
(coarse to fine); one PNG per table. A case may also write NAME.series.csv beside results.json
(first column the abscissa, one column per curve): each becomes NAME.png, every curve against
the first column.

usage: plot_report.py out/verification/results.json out/verification/plots
"""
import csv
import glob
import json
import math
import os
import textwrap
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def column(cols, *words):
    for i, c in enumerate(cols):
        low = c.lower()
        if all(w in low for w in words):
            return i
    return None


def main(results_path, out_dir):
    with open(results_path) as f:
        results = json.load(f)
    os.makedirs(out_dir, exist_ok=True)
    written = 0
    for case in results:
        for n, table in enumerate(case["tables"]):
            cols = table["columns"]
            wall = column(cols, "wall")
            errs = [i for i, c in enumerate(cols) if "error" in c.lower() and i != wall]
            if wall is None or not errs:
                continue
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
                    if len(pts) < 2:
                        continue
                    label = cols[e] if len(families) == 1 else f"{cols[e]}: {family}"
                    ax.loglog([p[0] for p in pts], [p[1] for p in pts],
                              markers[k % len(markers)] + "-", label=label)
            if not ax.lines:
                plt.close(fig)
                continue
            ax.set_xlabel(cols[wall])
            ax.set_ylabel("error")
            ax.set_title(textwrap.fill(f"{case['name']}: {table['title']}", 60), fontsize=8)
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=7)
            fig.tight_layout()
            path = os.path.join(out_dir, f"{case['name']}_{n}.png")
            fig.savefig(path, dpi=130)
            plt.close(fig)
            written += 1
    print(f"plot_report: {written} accuracy-cost plots in {out_dir}")
    series = sorted(glob.glob(os.path.join(os.path.dirname(results_path), "*.series.csv")))
    for path in series:
        plot_series(path, out_dir)
    print(f"plot_report: {len(series)} series plots in {out_dir}")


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


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
