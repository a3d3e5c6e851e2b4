"""Grid Convergence Index after Roache, in the procedure of Celik et al. (2008), J. Fluids Eng.
130, 078001, for the atlas page (scripts/atlas_report.py): `bedshear gci` computes it, with the
procedure of the verification cases (core/analysis/Gci.hpp), so that there is one implementation.
The executable: $BEDSHEAR, else build/app/bedshear of this repository.
tests/workflow/test_gci.py checks it on Celik's worked example.
"""
import json
import math
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def bedshear():
    return os.environ.get("BEDSHEAR") or os.path.join(ROOT, "build", "app", "bedshear")


def representative_size(measure, cells, dim=3):
    """(measure / cells)^(1/dim): the representative cell size of a mesh."""
    return (measure / cells) ** (1.0 / dim)


def gci(h, phi):
    """h: cell sizes fine to coarse (h1 < h2 < h3); phi: the matching solutions. Returns the dict
    of `bedshear gci --json`: status (monotone, oscillatory, not converging, exact), p, phi_ext,
    e_a21, e_ext21, gci_fine, gci_coarse, asymptotic, message (why there is no GCI)."""
    if not all(math.isfinite(float(v)) for v in phi):  # a quantity a run could not measure
        return {"status": "not converging", "p": 0.0, "phi_ext": 0.0, "e_a21": 0.0,
                "e_ext21": 0.0, "gci_fine": 0.0, "gci_coarse": 0.0, "asymptotic": 0.0,
                "message": "a mesh's value is not finite: no GCI"}
    cmd = [bedshear(), "gci", "--h", *map(repr, map(float, h)), "--phi",
           *map(repr, map(float, phi)), "--json"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: {r.stderr.strip()}")
    return json.loads(r.stdout)
