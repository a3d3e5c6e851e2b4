#!/usr/bin/env python3
"""Linear model of a settled bed's vertical rattling mode under the liquid (docs/coupling.md,
"Backward Euler on a settled bed").

One layer of grains on a linear contact spring k (per grain, with the damping of the restitution
coefficient) in a closed liquid column of void fraction alpha, Darcy drag K per grain, coupled in
the code's sequence: at each fluid step the drag's v_seen (the grains' mean velocity over the last
interval), the liquid's continuity alpha u = -(1 - alpha) v_seen, its momentum equation advanced
by the integrator's stability function R(-z) (z = lambda dt_f, lambda = beta/(alpha rho)) under a
pressure gradient held over the step, which gives the pressure the grains feel; over the DEM steps
the drag K (u - v) with the implicit return flow's drag K (1 - alpha)/alpha and pressure
K (1 - alpha)/alpha^2 on the drift of the running mean from v_seen; the drag's ledger (what the
grains got minus what the liquid gave) handed to the liquid at the next fluid step. Prints the
growth factor per fluid step of the least damped mode, for backward Euler and ARK3(2)4L[2]SA
(Kennedy & Carpenter 2003), with and without the liquid getting the return flow's drag back
along z (`--fixed`), for a range of contact stiffness.

  /usr/bin/python3 scripts/settled_bed_mode.py
"""
import argparse

import numpy as np

G = 0.4358665215084590  # ARK3(2)4L[2]SA's ESDIRK diagonal
A = np.array([[0, 0, 0, 0], [G, G, 0, 0],
              [2746238789719 / 10658868560708, -640167445237 / 6845629431997, G, 0],
              [1471266399579 / 7840856788654, -4482444167858 / 7529755066697,
               11266239266428 / 11593286722821, G]])


def r_ark324(z):
    """Stability function of the ESDIRK part at -z (stiffly accurate: b = last row of A)."""
    return 1 - z * A[3] @ np.linalg.solve(np.eye(4) + z * A, np.ones(4))


def r_euler(z):
    return 1 / (1 + z)


def growth(R, k, give_back=False, pressure=True, dt_dem=1e-6, interval=100, alpha=0.4,
           k_over_m=2e4, rho=931.0, rho_p=2500.0, d=2e-3, e=0.051, steps=400):
    vp = np.pi * d**3 / 6
    m = rho_p * vp
    K = k_over_m * m
    dtf = dt_dem * interval
    c = (1 - alpha) / alpha
    lam = (1 - alpha) * K / (alpha * rho * vp)  # beta/(alpha rho), beta = n K, n = (1-alpha)/V_p
    Rz = R(lam * dtf)
    E = (1 - Rz) / lam  # the end of the step's response to a unit force held over it
    b = np.log(e) / np.sqrt(np.log(e) ** 2 + np.pi**2)
    gamma = -2 * b * np.sqrt(k * m)
    kr = K * (1 - alpha) / alpha  # the return flow's drag
    krp = kr / alpha if pressure else 0.0  # and its pressure
    n = (1 - alpha) / vp
    x, v, u, vseen, pending, owed = 1e-9, 0.0, 0.0, 0.0, 0.0, 0.0
    vsum, count, amp = 0.0, 0, []
    for _ in range(steps):
        vseen = vsum / count if count else v
        vsum, count = 0.0, 0
        f_liquid = -n * pending / dtf + (n * owed / dtf if give_back else 0.0)
        u_new = -c * vseen
        # alpha grad p = beta (v_seen - u) + f - rho alpha (u_new - R u)/E, per liquid volume
        gradp = rho * (lam * vseen + f_liquid / (alpha * rho) - (u_new - Rz * u) / E)
        u = u_new
        Fp = -vp * gradp if pressure else 0.0
        ledger, owed = 0.0, 0.0
        for _ in range(interval):
            drift = (vsum + v) / (count + 1) - vseen
            Fd = K * (u - v) - kr * drift
            F = -k * x - gamma * v + Fd + Fp - krp * drift
            vsum += v
            count += 1
            ledger += dt_dem * Fd
            owed -= dt_dem * kr * drift
            v += dt_dem * F / m
            x += dt_dem * v
        pending = ledger - dtf * K * (u - vseen)
        amp.append(np.hypot(x * np.sqrt(k / m), v))
    return (amp[-1] / amp[-101]) ** 0.01


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--stiffness", type=float, nargs="*", default=[100, 200, 500, 1000, 3800])
    a = ap.parse_args()
    cols = [("euler", r_euler, {}), ("ark324", r_ark324, {}),
            ("euler, dt_f 2e-4", r_euler, {"interval": 200}),
            ("euler, no pressure force", r_euler, {"pressure": False}),
            ("euler, given back", r_euler, {"give_back": True}),
            ("ark324, given back", r_ark324, {"give_back": True}),
            ("euler 2e-4, given back", r_euler, {"interval": 200, "give_back": True})]
    print("| k [N/m] | " + " | ".join(c[0] for c in cols) + " |")
    print("|---:|" + "---:|" * len(cols))
    for k in a.stiffness:
        print(f"| {k:g} | " + " | ".join(f"{growth(R, k, **kw):.3f}" for _, R, kw in cols) + " |")


if __name__ == "__main__":
    main()
