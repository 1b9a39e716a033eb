#!/usr/bin/env python3
"""Bed-height check of the seed's Table 2 geometry (Python 3 standard library).

For each case: solid volume N V_p, floor area Lx Ly, and the packed-bed height
H = N V_p / (Lx Ly (1 - eps)) at the porosities of Table 3 (chocolate) or a
range 0.35-0.45 (plastic, whose porosity the seed does not give), against the
column height stated in Table 2. Prints a Markdown table.
"""
import math

PLASTIC = dict(name="plastic (Wu 2001)", n=12000, semi=(0.841e-3, 2.75e-3, 2.75e-3),
               lx=0.120, ly=0.033, stated=0.130, eps=[0.35, 0.40, 0.45])
DV = 8.634e-3
CHOC_EPS = {1: 0.354, 2: 0.363, 3: 0.396, 4: 0.365, 5: 0.360}


def vol_semi(a, b, c):
    return 4.0 / 3.0 * math.pi * a * b * c


def height(n, vp, lx, ly, eps):
    return n * vp / (lx * ly * (1.0 - eps))


def main():
    print("| case | N | V_p (mm^3) | floor (mm) | solid height (mm) | porosity | packed-bed height (mm) | Table 2 column (mm) |")
    print("|---|---|---|---|---|---|---|---|")
    p = PLASTIC
    vp = vol_semi(*p["semi"])
    hs = p["n"] * vp / (p["lx"] * p["ly"])
    for e in p["eps"]:
        print(f"| {p['name']} | {p['n']} | {vp*1e9:.2f} | {p['lx']*1e3:.0f} x {p['ly']*1e3:.0f} | {hs*1e3:.1f} | {e:.2f} (assumed) "
              f"| {height(p['n'], vp, p['lx'], p['ly'], e)*1e3:.1f} | {p['stated']*1e3:.0f} |")
    vp = math.pi / 6 * DV ** 3
    hs = 10000 * vp / (0.300 * 0.050)
    for case, e in CHOC_EPS.items():
        print(f"| chocolate case {case} | 10000 | {vp*1e9:.1f} | 300 x 50 | {hs*1e3:.1f} | {e:.3f} (Table 3) "
              f"| {height(10000, vp, 0.3, 0.05, e)*1e3:.1f} | 320 |")


if __name__ == "__main__":
    main()
