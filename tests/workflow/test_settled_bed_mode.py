#!/usr/bin/python3
"""scripts/settled_bed_mode.py, the column model of docs/coupling.md ("Backward Euler on a
settled bed"):
  * its ARK3(2)4L[2]SA stability function is the method's: R(0) = 1, third order against
    exp(-z) (|R(-z) - exp(-z)| falls 16-fold when z halves, to 10 %), L-stable (R -> 0);
  * without liquid the layer is a damped spring: its growth per fluid step is that of the DEM
    steps' own map, |eigenvalue| = sqrt(det) = sqrt(1 - gamma dt/m) per step; to 1 %: the norm
    hypot(x omega, v) the model measures varies within a cycle, by an amplitude factor of at most
    sqrt((1 + zeta)/(1 - zeta)) = 2.3 at zeta = 0.69, i.e. 0.9 % over the 100 fluid steps;
  * the documented signs: at k = 500 N/m backward Euler grows (> 1) and ark324 does not, and
    with the return flow's drag given back both decay (< 1) and agree to the table's three
    digits (5e-4).

    tests/workflow/test_settled_bed_mode.py ROOT
"""
import math
import os
import sys

ROOT = os.path.abspath(sys.argv[1])
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import settled_bed_mode as m  # noqa: E402

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


check(abs(m.r_ark324(0.0) - 1) < 1e-15, "R(0) = 1")
e1 = abs(m.r_ark324(0.02) - math.exp(-0.02))
e2 = abs(m.r_ark324(0.01) - math.exp(-0.01))
check(abs(e1 / e2 / 16 - 1) < 0.1, f"third order: error ratio {e1 / e2:.2f} for z halved (16)")
check(abs(m.r_ark324(1e8)) < 1e-6, "L-stable: R(-1e8) -> 0")
check(abs(m.r_euler(4.0) - 0.2) < 1e-15, "backward Euler: R(-4) = 1/5")

# No liquid: a damped linear oscillator, m x'' + gamma x' + k x = 0, in 100 DEM steps of 1e-6 s
# per fluid step (v += dt F/m, then x += dt v: det = 1 - gamma dt/m, complex eigenvalues).
k, d, rho_p, e, dt = 500.0, 2e-3, 2500.0, 0.051, 1e-6
mass = rho_p * math.pi * d**3 / 6
b = math.log(e) / math.sqrt(math.log(e) ** 2 + math.pi**2)
gamma = -2 * b * math.sqrt(k * mass)
exact = (1 - gamma * dt / mass) ** 50
dry = m.growth(m.r_euler, k, k_over_m=1e-12, rho=1e-12, pressure=False)
check(abs(dry / exact - 1) < 1e-2, f"no liquid: growth {dry:.6f} against the DEM map's {exact:.6f}")

eu, ark = m.growth(m.r_euler, 500.0), m.growth(m.r_ark324, 500.0)
check(eu > 1 and ark <= 1, f"k = 500 N/m: euler grows ({eu:.3f}), ark324 does not ({ark:.3f})")
eu_b = m.growth(m.r_euler, 500.0, give_back=True)
ark_b = m.growth(m.r_ark324, 500.0, give_back=True)
check(eu_b < 1 and ark_b < 1 and abs(eu_b - ark_b) < 5e-4,
      f"given back: both decay ({eu_b:.6f}, {ark_b:.6f}) and agree")

if failures:
    print(f"{len(failures)} failed")
    sys.exit(1)
print("all passed")
