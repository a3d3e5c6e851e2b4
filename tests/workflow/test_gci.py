#!/usr/bin/python3
"""The atlas page's GCI (scripts/gci.py, through `bedshear gci`) on the worked example of Celik et al. (2008), Table 1:
phi = 6.063, 5.972, 5.863 on 18000, 8000, 4500 cells of a 2-D mesh give p = 1.53,
phi_ext = 6.1685, e_a21 = 1.5 %, GCI_fine = 2.2 % (tolerances: half a unit in the last published
digit, as the verification case gci_celik); and the statuses: a change that grows under
refinement is "not converging", one that flips sign is "oscillatory", equal values "exact";
and bad input to `bedshear gci` is refused naming the option.

    tests/workflow/test_gci.py ROOT BEDSHEAR
"""
import os
import subprocess
import sys

os.environ["BEDSHEAR"] = os.path.abspath(sys.argv[2])
sys.path.insert(0, os.path.join(sys.argv[1], "scripts"))
from gci import gci, representative_size  # noqa: E402

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


h = [representative_size(1.0, n, 2) for n in (18000, 8000, 4500)]
g = gci(h, [6.063, 5.972, 5.863])
check(g["status"] == "monotone", f"status monotone ({g['status']})")
check(abs(g["p"] - 1.53) <= 0.005, f"apparent order {g['p']:.4f} (1.53)")
check(abs(g["phi_ext"] - 6.1685) <= 0.00005, f"extrapolated {g['phi_ext']:.5f} (6.1685)")
check(abs(100 * g["e_a21"] - 1.5) <= 0.05, f"e_a21 {100 * g['e_a21']:.3f} % (1.5)")
check(abs(100 * g["gci_fine"] - 2.2) <= 0.05, f"GCI_fine {100 * g['gci_fine']:.3f} % (2.2)")
check(gci(h, [1.0, 1.1, 1.15])["status"] == "not converging", "growing change: not converging")
check(gci(h, [1.0, 1.02, 0.99])["status"] == "oscillatory", "sign flip: oscillatory")
check(gci(h, [2.0, 2.0, 2.0])["status"] == "exact", "equal values: exact")
check(gci(h, [1.0, float("nan"), 1.2])["status"] == "not converging", "a NaN: not converging")
check(gci(h, [-6.063, -5.972, -5.863])["status"] == "monotone", "negative values: monotone")
for args, key in ((["--h", "2", "1", "3", "--phi", "1", "2", "3"], "--h"),
                  (["--h", "1", "2", "3", "--phi", "1", "nan", "3"], "--phi"),
                  (["--h", "0", "2", "3", "--phi", "1", "2", "3"], "--h")):
    r = subprocess.run([sys.argv[2], "gci", *args], capture_output=True, text=True)
    check(r.returncode == 2 and key in r.stderr and "remedy" in r.stderr,
          f"gci {' '.join(args)}: refused naming {key} ({r.stderr.strip()!r})")
sys.exit(1 if failures else 0)
