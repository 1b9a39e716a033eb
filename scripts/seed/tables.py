#!/usr/bin/env python3
"""Tables and SVG plots of the seed reproduction (Python 3 standard library).

    python3 scripts/seed/tables.py --packs DIR --quick DIR [--sweep DIR] [--figures docs/figures]

--packs: folder holding chocolate-case<N>-pack-2000/ run folders (summary.json,
series.csv, orientation.svg); --quick: folder holding the quick runs
chocolate-{prolate,sphere,oblate}/ and plastic-{holzer-sommerfeld,ergun-wu}/;
--sweep: optional run folder of a plastic fluidization sweep. Prints Markdown
tables to stdout and writes SVG plots into --figures.
"""
import argparse
import csv
import json
import math
import os
import shutil

G = 9.81
RHO_F, MU = 1.2, 1.8e-5
DV_CHOC, RHO_CHOC = 8.634e-3, 1439.0
PLASTIC_SEMI = (0.841e-3, 2.75e-3, 2.75e-3)
RHO_PLASTIC = 950.0
TABLE3 = {  # case: shape, eta, sphericity, porosity, contact number (10,000 particles)
    1: ("prolate", 1.933, 0.935, 0.354, 295757),
    2: ("prolate", 1.333, 0.986, 0.363, 148624),
    3: ("sphere", 1.0, 1.0, 0.396, 70206),
    4: ("oblate", 0.75, 0.985, 0.365, 102759),
    5: ("oblate", 0.5, 0.912, 0.360, 160676),
}
PHI_PLASTIC = 0.768  # exact surface; Table 2 gives 0.764 (Thomsen's approximation)


def load(d):
    s = os.path.join(d, "summary.json")
    summary = json.load(open(s)) if os.path.isfile(s) else None
    rows = []
    p = os.path.join(d, "series.csv")
    if os.path.isfile(p):
        for r in csv.DictReader(open(p)):
            rows.append({k.split(" [")[0]: (float(v) if v != "" else float("nan")) for k, v in r.items()})
    return summary, rows


def archimedes(d, rho_p):
    return RHO_F * (rho_p - RHO_F) * G * d ** 3 / MU ** 2


def umf_ergun(d, rho_p, eps, phi, a=150.0, b=1.75):
    """Ergun at incipient fluidization: b/(phi eps^3) Re^2 + a (1-eps)/(phi^2 eps^3) Re = Ar."""
    ar = archimedes(d, rho_p)
    A = b / (phi * eps ** 3)
    B = a * (1 - eps) / (phi ** 2 * eps ** 3)
    re = (-B + math.sqrt(B * B + 4 * A * ar)) / (2 * A)
    return re * MU / (RHO_F * d)


def umf_wen_yu(d, rho_p):
    re = math.sqrt(33.7 ** 2 + 0.0408 * archimedes(d, rho_p)) - 33.7
    return re * MU / (RHO_F * d)


def umf_from_curve(rows, weight, t_from):
    """First U on the up ramp where dP reaches the bed weight per area (linear
    interpolation between rows); None when it never does."""
    prev = None
    for r in rows:
        if r["time"] < t_from:
            continue
        if prev is not None and r["superficial_velocity"] > prev["superficial_velocity"] and \
                prev["pressure_drop"] < weight <= r["pressure_drop"]:
            f = (weight - prev["pressure_drop"]) / (r["pressure_drop"] - prev["pressure_drop"])
            return prev["superficial_velocity"] + f * (r["superficial_velocity"] - prev["superficial_velocity"])
        prev = r
    return None


def packed_row(rows, t_end):
    best = None
    for r in rows:
        if r["time"] <= t_end:
            best = r
    return best


# ---------------------------------------------------------------- SVG helpers
def branch_bins(pts, width):
    """(U, y) samples in time order split by the way U went (rising, falling;
    a held U joins neither) and binned by U: per branch, [(mean U, mean y,
    std y)] per bin of `width` m/s."""
    out = {"rising": {}, "falling": {}}
    for (u0, _), (u1, y1) in zip(pts, pts[1:]):
        if u1 == u0 or not math.isfinite(y1):
            continue
        b = out["rising" if u1 > u0 else "falling"].setdefault(int(u1 // width), [])
        b.append((u1, y1))
    res = {}
    for name, bins in out.items():
        rows = []
        for k in sorted(bins):
            us, ys = [u for u, _ in bins[k]], [y for _, y in bins[k]]
            m = sum(ys) / len(ys)
            rows.append((sum(us) / len(us), m, math.sqrt(max(0.0, sum(y * y for y in ys) / len(ys) - m * m))))
        res[name] = rows
    return res


def svg_plot(path, title, xlabel, ylabel, series, xmax, ymax, hline=None, w=560, h=380):
    """series: list of (label, colour, [(x, y)], marker 'line'|'dot'|'branches'); 'branches':
    samples in time order drawn as the binned means (+- one standard deviation) of the
    rising branch (filled circles, solid line) and of the falling one (open triangles,
    dashed line), bins of xmax / 40."""
    legend = []
    for label, col, pts, kind in series:
        if kind == "branches":
            legend += [(label + ", U rising", col, "rising"), (label + ", U falling", col, "falling")]
        else:
            legend.append((label, col, kind))
    # the legend sits right of the plot: room for the longest label, plot kept as wide
    R = max(150, 40 + 7 * max((len(e[0]) for e in legend), default=0))
    w += R - 150
    L, T, B = 74, 34, 48
    pw, ph = w - L - R, h - T - B
    X = lambda x: L + pw * x / xmax
    Y = lambda y: T + ph * (1 - y / ymax)
    o = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="12">',
         f'<rect width="{w}" height="{h}" fill="white"/>',
         f'<text x="{L}" y="20" font-size="13">{title}</text>',
         f'<rect x="{L}" y="{T}" width="{pw}" height="{ph}" fill="none" stroke="black"/>']
    for i in range(6):
        xv, yv = xmax * i / 5, ymax * i / 5
        o.append(f'<line x1="{X(xv):.1f}" y1="{T+ph}" x2="{X(xv):.1f}" y2="{T+ph+4}" stroke="black"/>')
        o.append(f'<text x="{X(xv):.1f}" y="{T+ph+17}" text-anchor="middle">{xv:g}</text>')
        o.append(f'<line x1="{L-4}" y1="{Y(yv):.1f}" x2="{L}" y2="{Y(yv):.1f}" stroke="black"/>')
        tick = f"{yv:,.0f}" if abs(yv) >= 1000 else f"{yv:.4g}"  # no 2.88e+04 over the axis title
        o.append(f'<text x="{L-7}" y="{Y(yv)+4:.1f}" text-anchor="end">{tick}</text>')
    o.append(f'<text x="{L+pw/2}" y="{h-10}" text-anchor="middle">{xlabel}</text>')
    o.append(f'<text x="14" y="{T+ph/2}" text-anchor="middle" transform="rotate(-90 14 {T+ph/2})">{ylabel}</text>')
    if hline is not None:
        o.append(f'<line x1="{L}" y1="{Y(hline):.1f}" x2="{L+pw}" y2="{Y(hline):.1f}" stroke="grey" stroke-dasharray="5,4"/>')
    def mark(x, y, col, branch):
        if branch == "falling":
            return (f'<polygon points="{x:.1f},{y - 4.5:.1f} {x - 4:.1f},{y + 3:.1f} {x + 4:.1f},{y + 3:.1f}" '
                    f'fill="white" stroke="{col}" stroke-width="1.5"/>')
        return f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3" fill="{col}"/>'
    inside = lambda x, y: 0 <= x <= xmax and -0.05 * ymax <= y <= ymax and math.isfinite(y)
    for label, col, pts, kind in series:
        if kind == "branches":
            for branch, rows in branch_bins(pts, xmax / 40).items():
                rows = [r for r in rows if inside(r[0], r[1])]
                dash = ' stroke-dasharray="5,3"' if branch == "falling" else ""
                if rows:
                    d = " ".join(f"{X(u):.1f},{Y(m):.1f}" for u, m, _ in rows)
                    o.append(f'<polyline points="{d}" fill="none" stroke="{col}" stroke-width="1.2"{dash}/>')
                for u, m, sd in rows:
                    if sd > 0:
                        o.append(f'<line x1="{X(u):.1f}" y1="{Y(max(0.0, m - sd)):.1f}" x2="{X(u):.1f}" '
                                 f'y2="{Y(min(ymax, m + sd)):.1f}" stroke="{col}" stroke-width="1"/>')
                    o.append(mark(X(u), Y(m), col, branch))
            continue
        pts = [(x, y) for x, y in pts if inside(x, y)]
        if kind == "line" and pts:
            d = " ".join(f"{X(x):.1f},{Y(y):.1f}" for x, y in pts)
            o.append(f'<polyline points="{d}" fill="none" stroke="{col}" stroke-width="1.5"/>')
        else:
            for x, y in pts:
                o.append(f'<circle cx="{X(x):.1f}" cy="{Y(y):.1f}" r="3" fill="{col}"/>')
    for k, (label, col, kind) in enumerate(legend):
        ly = T + 14 + 18 * k
        dash = ' stroke-dasharray="5,3"' if kind == "falling" else ""
        o.append(f'<line x1="{L+pw+10}" y1="{ly-4}" x2="{L+pw+28}" y2="{ly-4}" stroke="{col}" stroke-width="2"{dash}/>')
        if kind in ("rising", "falling"):
            o.append(mark(L + pw + 19, ly - 4, col, kind))
        o.append(f'<text x="{L+pw+32}" y="{ly}">{label}</text>')
    o.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(o) + "\n")


def svg_bars(path, title, groups, labels, colours, ymax, ylabel, w=560, h=340):
    """groups: list of (name, [value per label or None])."""
    L, R, T, B = 62, 130, 34, 48
    pw, ph = w - L - R, h - T - B
    Y = lambda y: T + ph * (1 - y / ymax)
    o = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="12">',
         f'<rect width="{w}" height="{h}" fill="white"/>',
         f'<text x="{L}" y="20" font-size="13">{title}</text>',
         f'<rect x="{L}" y="{T}" width="{pw}" height="{ph}" fill="none" stroke="black"/>']
    for i in range(6):
        yv = ymax * i / 5
        tick = f"{yv:,.0f}" if abs(yv) >= 1000 else f"{yv:.4g}"  # no 2.88e+04 over the axis title
        o.append(f'<text x="{L-7}" y="{Y(yv)+4:.1f}" text-anchor="end">{tick}</text>')
        o.append(f'<line x1="{L}" y1="{Y(yv):.1f}" x2="{L+pw}" y2="{Y(yv):.1f}" stroke="#ddd"/>')
    gw = pw / len(groups)
    bw = gw * 0.8 / len(labels)
    for g, (name, vals) in enumerate(groups):
        for k, v in enumerate(vals):
            if v is None:
                continue
            x = L + g * gw + gw * 0.1 + k * bw
            o.append(f'<rect x="{x:.1f}" y="{Y(min(v, ymax)):.1f}" width="{bw:.1f}" height="{Y(0)-Y(min(v, ymax)):.1f}" fill="{colours[k]}"/>')
            o.append(f'<text x="{x+bw/2:.1f}" y="{Y(min(v, ymax))-3:.1f}" text-anchor="middle" font-size="9">{v:.3g}</text>')
        o.append(f'<text x="{L+g*gw+gw/2:.1f}" y="{T+ph+17}" text-anchor="middle">{name}</text>')
    o.append(f'<text x="16" y="{T+ph/2}" text-anchor="middle" transform="rotate(-90 16 {T+ph/2})">{ylabel}</text>')
    for k, lab in enumerate(labels):
        ly = T + 14 + 18 * k
        o.append(f'<rect x="{L+pw+10}" y="{ly-10}" width="14" height="10" fill="{colours[k]}"/>')
        o.append(f'<text x="{L+pw+30}" y="{ly}">{lab}</text>')
    o.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(o) + "\n")


def fmt(v, spec):
    return "-" if v is None else format(v, spec)


def fluidization_report(fl, figures, heading, plots):
    """Table row per run and the Figure 2/6/7 plots. fl: (name, folder, bed
    weight per particle per area (Pa), time the inlet opens (s), d_v, rho_p,
    sphericity, colour); plots: file name and title per figure key."""
    print(heading)
    print("| run | status, t (s) | packed porosity | U_mf ovoid up ramp (dP = W) | U_mf ovoid down ramp | peak dP/W (at U) | plateau dP/W (mean, 1.3-2 U_mf, up ramp) | U_mf Ergun (eps, phi) | U_mf Wen-Yu | wall (s) | phases (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    plots_dp, plots_c = [], []
    for name, d, w1, t0, dv, rho, phi, col in fl:
        s, rows = load(d)
        if not rows:
            continue
        if not any(r["time"] >= t0 + 0.1 for r in rows):
            continue
        n = rows[-1]["particles"]
        w = n * w1
        pk = packed_row(rows, t0 - 0.01)
        eps = pk["porosity"]
        umf = umf_from_curve(rows, w, t0)
        upr = []
        for r in rows:
            if r["time"] < t0:
                continue
            if upr and r["superficial_velocity"] < upr[-1]["superficial_velocity"]:
                break
            upr.append(r)
        peak = max((r for r in rows if r["time"] >= t0), key=lambda r: r["pressure_drop"])
        plat = [r["pressure_drop"] / w for r in upr if umf and 1.3 * umf < r["superficial_velocity"] < 2 * umf]
        # down ramp: first fall of dP below W at U below 2 U_mf (up)
        umf_down = None
        down = [r for r in rows if r["time"] > (upr[-1]["time"] if upr else 1e9)]
        for r0, r1 in zip(down, down[1:]):
            if umf and r1["superficial_velocity"] < 2 * umf and r0["pressure_drop"] >= w > r1["pressure_drop"]:
                umf_down = r1["superficial_velocity"]
                break
        status = f"{s['status']}, {s['time']:.2f}" if s else f"running, {rows[-1]['time']:.2f}"
        phases = ", ".join(f"{k} {v:.0f}" for k, v in s["phases"].items()) if s else "-"
        print(f"| {name} ({n:.0f}) | {status} | {eps:.3f} | {fmt(umf, '.2f')} | {fmt(umf_down, '.2f')} | "
              f"{peak['pressure_drop'] / w:.2f} ({peak['superficial_velocity']:.2f}) | "
              f"{(sum(plat) / len(plat)) if plat else float('nan'):.3f} | {umf_ergun(dv, rho, eps, phi):.2f} | "
              f"{umf_wen_yu(dv, rho):.2f} | {s['wall_seconds']:.0f} | {phases} |" if s else
              f"| {name} ({n:.0f}) | {status} | {eps:.3f} | {fmt(umf, '.2f')} | - | - | - | - | - | - | - |")
        after = [r for r in rows if r["time"] >= t0]
        plots_dp.append((name, col, [(r["superficial_velocity"], r["pressure_drop"] / w) for r in after], "branches"))
        if name.startswith("case"):
            plots_c.append((name + " up", col, [(r["superficial_velocity"], r["contacts"]) for r in upr], "line"))
    print()
    pl = [p for p in plots_dp if p[0].startswith("plastic")]
    ch = [p for p in plots_dp if p[0].startswith("case")]
    if pl:
        svg_plot(os.path.join(figures, plots["fig2"][0]), plots["fig2"][1], "U (m/s)",
                 "dP / (bed weight / area)", pl, 2.6, 2.0, hline=1.0)
    if ch:
        svg_plot(os.path.join(figures, plots["fig6"][0]), plots["fig6"][1], "U (m/s)",
                 "dP / (bed weight / area)", ch, 4.0, 2.0, hline=1.0)
    if plots_c:
        cmax = max(max(y for _, y in p[2]) for p in plots_c if p[2])
        svg_plot(os.path.join(figures, plots["fig7"][0]), plots["fig7"][1], "U (m/s)",
                 "pair contacts", plots_c, 4.0, math.ceil(cmax / 1000) * 1000)



def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--packs", required=True)
    ap.add_argument("--quick", required=True)
    ap.add_argument("--sweep")
    ap.add_argument("--packs-full", help="folder holding chocolate-case<N>-pack/ runs at 10,000 particles")
    ap.add_argument("--fluid", help="folder holding chocolate-case<N>-2000/ fluidization runs")
    ap.add_argument("--full-fluid", help="folder holding plastic-<law>/ and chocolate-case<N>/ runs at the paper's counts")
    ap.add_argument("--figures", default="docs/figures")
    a = ap.parse_args()
    os.makedirs(a.figures, exist_ok=True)

    # ------------------------------------------------------------ Table 3
    packs = {}
    for c in TABLE3:
        s, rows = load(os.path.join(a.packs, f"chocolate-case{c}-pack-2000"))
        if s and s["status"] in ("settled", "completed"):
            packs[c] = (s, rows)
    print("### Table 3 (paper: 10,000 particles, 300 x 50 mm; ovoid: 2,000 particles, 60 x 50 mm)\n")
    print("| property | " + " | ".join(f"case {c}" for c in TABLE3) + " |")
    print("|---|" + "---|" * len(TABLE3))
    print("| shape, eta | " + " | ".join(f"{TABLE3[c][0]}, {TABLE3[c][1]}" for c in TABLE3) + " |")
    print("| bed porosity, paper | " + " | ".join(f"{TABLE3[c][3]:.3f}" for c in TABLE3) + " |")
    print("| bed porosity, ovoid | " + " | ".join(fmt(packs[c][0].get("porosity") if c in packs else None, ".3f") for c in TABLE3) + " |")
    print("| difference | " + " | ".join(
        (f"{packs[c][0]['porosity'] - TABLE3[c][3]:+.3f} ({(packs[c][0]['porosity'] / TABLE3[c][3] - 1) * 100:+.1f} %)"
         if c in packs else "not run") for c in TABLE3) + " |")
    full = {}
    if a.packs_full:
        for c in TABLE3:
            s, _ = load(os.path.join(a.packs_full, f"chocolate-case{c}-pack"))
            if s and s["status"] in ("settled", "completed"):
                full[c] = s
        print("| bed porosity, ovoid 10,000 (300 x 50 mm) | " + " | ".join(
            fmt(full[c].get("porosity") if c in full else None, ".3f") for c in TABLE3) + " |")
        print("| Z, ovoid 10,000 | " + " | ".join(
            fmt(full[c]["coordination_number"] if c in full else None, ".2f") for c in TABLE3) + " |")
        print("| 10,000: simulated time (s), wall time (s) | " + " | ".join(
            (f"{full[c]['time']:.2f}, {full[c]['wall_seconds']:.0f}" if c in full else "not run") for c in TABLE3) + " |")
    print("| contact number, paper (10,000 particles) | " + " | ".join(f"{TABLE3[c][4]}" for c in TABLE3) + " |")
    print("| paper / 10,000 (contacts per particle) | " + " | ".join(f"{TABLE3[c][4] / 1e4:.2f}" for c in TABLE3) + " |")
    print("| ovoid coordination number Z = 2 pairs / N | " + " | ".join(
        fmt(packs[c][0].get("coordination_number") if c in packs else None, ".2f") for c in TABLE3) + " |")
    print("| ovoid N Z scaled to 10,000 particles | " + " | ".join(
        fmt(packs[c][0]["coordination_number"] * 1e4 if c in packs else None, ".0f") for c in TABLE3) + " |")
    print("| ovoid pair contacts (2,000 particles) / wall contacts | " + " | ".join(
        (f"{packs[c][0]['contacts']:.0f} / {packs[c][0]['wall_contacts']:.0f}" if c in packs else "-") for c in TABLE3) + " |")
    print("| ovoid status, simulated time (s), wall time (s) | " + " | ".join(
        (f"{packs[c][0]['status']}, {packs[c][0]['time']:.2f}, {packs[c][0]['wall_seconds']:.0f}" if c in packs else "-")
        for c in TABLE3) + " |")
    print()
    if packs:
        svg_bars(os.path.join(a.figures, "seed-table3-porosity.svg"),
                 "Table 3 bed porosity: paper vs ovoid",
                 [(f"case {c}", [TABLE3[c][3], packs[c][0]["porosity"] if c in packs else None,
                                 full[c]["porosity"] if c in full else None]) for c in TABLE3],
                 ["paper", "ovoid 2,000", "ovoid 10,000"], ["#888888", "#9ecae1", "#1f77b4"], 0.5, "porosity")
        svg_bars(os.path.join(a.figures, "seed-table3-contacts.svg"),
                 "Table 3 contacts per particle: paper CN/10,000 vs ovoid Z",
                 [(f"case {c}", [TABLE3[c][4] / 1e4, packs[c][0]["coordination_number"] if c in packs else None,
                                 full[c]["coordination_number"] if c in full else None])
                  for c in TABLE3], ["paper CN/N", "ovoid Z 2,000", "ovoid Z 10,000"],
                 ["#888888", "#9ecae1", "#1f77b4"], 30, "contacts per particle")
        for c in (1, 3, 5):
            src = os.path.join(a.packs, f"chocolate-case{c}-pack-2000", "orientation.svg")
            if c in packs and os.path.isfile(src):
                shutil.copyfile(src, os.path.join(a.figures, f"seed-fig5-case{c}-packed-orientation.svg"))
        print("### Orientation of axis a in the packed beds (orientation writer, final frame)\n")
        print("| case | S (order parameter) | <abs a_x> | <abs a_y> | <abs a_z> |")
        print("|---|---|---|---|---|")
        for c, (s, _) in packs.items():
            o = s.get("output", {}).get("orientation", {})
            if o:
                print(f"| {c} | {o['order_parameter']:.3f} | {o['mean_abs_ax']:.3f} | {o['mean_abs_ay']:.3f} | {o['mean_abs_az']:.3f} |")
        print()
        print("### Pack runs: phases (s of wall time)\n")
        print("| case | steps | wall (s) | particle-steps/s | " + " | ".join(
            ["integrate", "neighbour", "contact", "output"]) + " |")
        print("|---|---|---|---|---|---|---|---|")
        for c, (s, _) in packs.items():
            ph = s["phases"]
            print(f"| {c} | {s['steps']} | {s['wall_seconds']:.0f} | {s['particle_steps_per_second']:.3g} | " +
                  " | ".join(f"{ph.get(k, 0):.0f} ({100 * ph.get(k, 0) / s['wall_seconds']:.0f} %)"
                             for k in ["integrate", "neighbour", "contact", "output"]) + " |")
        print()

    # ------------------------------------------------------------ quick chocolate: Figure 6 analogue
    vp = math.pi / 6 * DV_CHOC ** 3
    w_choc = 300 * vp * (RHO_CHOC - RHO_F) * G / (0.06 * 0.05)
    cols = {"prolate": "#d62728", "sphere": "#2ca02c", "oblate": "#1f77b4"}
    case_of = {"prolate": 1, "sphere": 3, "oblate": 5}
    series = []
    print("### Quick chocolate beds (300 particles, 60 x 50 mm): minimum fluidization\n")
    print("| case | packed porosity | Z packed | dP/W at 1.2 m/s | peak dP/W (at U) | U_mf ovoid (dP = W) | U_mf Ergun (eps, phi) | U_mf Wen-Yu | wall (s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for sh in ("prolate", "sphere", "oblate"):
        s, rows = load(os.path.join(a.quick, "chocolate-" + sh))
        if not s:
            continue
        pk = packed_row(rows, 0.69)
        eps = pk["porosity"]
        phi = TABLE3[case_of[sh]][2]
        up = [r for r in rows if r["time"] >= 0.7]
        u12 = min(up, key=lambda r: abs(r["superficial_velocity"] - 1.2))
        peak = max(rows, key=lambda r: r["pressure_drop"])
        umf = umf_from_curve(rows, w_choc, 0.7)
        print(f"| {case_of[sh]} {sh} | {eps:.3f} | {pk['coordination_number']:.2f} | {u12['pressure_drop'] / w_choc:.3f} | "
              f"{peak['pressure_drop'] / w_choc:.2f} ({peak['superficial_velocity']:.2f}) | "
              f"{fmt(umf, '.2f') if umf else '> 2.2 (not reached)'} | {umf_ergun(DV_CHOC, RHO_CHOC, eps, phi):.2f} | "
              f"{umf_wen_yu(DV_CHOC, RHO_CHOC):.2f} | {s['wall_seconds']:.0f} |")
        series.append((f"case {case_of[sh]} {sh}", cols[sh],
                       [(r["superficial_velocity"], r["pressure_drop"] / w_choc) for r in up], "line"))
    print()
    if series:
        svg_plot(os.path.join(a.figures, "seed-fig6-quick-chocolate-dp-u.svg"),
                 "Fig. 6 analogue: 300 candies, 60 x 50 mm, up ramp (ovoid)", "U (m/s)", "dP / (bed weight / area)",
                 series, 2.4, 1.4, hline=1.0)

    # ------------------------------------------------------------ quick plastic: Figure 2 analogue
    vpl = 4 / 3 * math.pi * PLASTIC_SEMI[0] * PLASTIC_SEMI[1] * PLASTIC_SEMI[2]
    dvl = 2 * (PLASTIC_SEMI[0] * PLASTIC_SEMI[1] * PLASTIC_SEMI[2]) ** (1 / 3)
    w_pl = 300 * vpl * (RHO_PLASTIC - RHO_F) * G / (0.03 * 0.033)
    series = []
    print("### Quick plastic beds (300 particles, 30 x 33 mm): Figure 2 analogue\n")
    print("| drag | packed porosity | dP/W at 0.8 m/s | plateau dP/W (1.75 m/s hold) | U_mf ovoid | U_mf Ergun 150/1.75 | U_mf Ergun Wu 102.93/2.5 | U_mf Wen-Yu | wall (s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, col in (("ergun", "#ff7f0e"), ("ergun-wu", "#d62728"), ("haider-levenspiel", "#9467bd"),
                      ("ganser", "#8c564b"), ("holzer-sommerfeld", "#1f77b4")):
        s, rows = load(os.path.join(a.quick, "plastic-" + name))
        if not s:
            continue
        pk = packed_row(rows, 0.19)
        eps = pk["porosity"]
        up = [r for r in rows if r["time"] >= 0.2]
        u08 = min(up, key=lambda r: abs(r["superficial_velocity"] - 0.8))
        hold = [r["pressure_drop"] for r in rows if r["time"] >= 0.95]
        umf = umf_from_curve(rows, w_pl, 0.2)
        print(f"| {name} | {eps:.3f} | {u08['pressure_drop'] / w_pl:.3f} | {sum(hold) / len(hold) / w_pl:.3f} | "
              f"{fmt(umf, '.2f')} | {umf_ergun(dvl, RHO_PLASTIC, eps, PHI_PLASTIC):.2f} | "
              f"{umf_ergun(dvl, RHO_PLASTIC, eps, PHI_PLASTIC, 102.93, 2.5):.2f} | {umf_wen_yu(dvl, RHO_PLASTIC):.2f} | "
              f"{s['wall_seconds']:.0f} |")
        series.append((name, col, [(r["superficial_velocity"], r["pressure_drop"] / w_pl) for r in up if r["time"] <= 0.95],
                       "line"))
    print()
    if series:
        svg_plot(os.path.join(a.figures, "seed-fig2-quick-plastic-dp-u.svg"),
                 "Fig. 2 analogue: 300 plastic ellipsoids, 30 x 33 mm, up ramp (ovoid)", "U (m/s)",
                 "dP / (bed weight / area)", series, 1.8, 1.4, hline=1.0)

    # ------------------------------------------------------------ fluidization runs (reduced counts)
    fl = []
    if a.sweep:
        fl.append(("plastic Hoelzer-Sommerfeld", a.sweep, vpl * (RHO_PLASTIC - RHO_F) * G / (0.036 * 0.033), 2.3,
                   dvl, RHO_PLASTIC, PHI_PLASTIC, "#1f77b4"))
    for c, col in ((1, "#d62728"), (5, "#1f77b4"), (3, "#2ca02c")):
        d = os.path.join(a.fluid, f"chocolate-case{c}-2000") if a.fluid else None
        if d and os.path.isdir(d):
            # inlet opens at 1.6 s (case 5) / 2.0 s (case 1) in the single-pour files that ran
            fl.append((f"case {c} {TABLE3[c][0]}", d, vp * (RHO_CHOC - RHO_F) * G / (0.06 * 0.05),
                       {5: 1.6, 1: 2.0}.get(c, 3.0), DV_CHOC,
                       RHO_CHOC, TABLE3[c][2], col))
    fluidization_report(fl, a.figures, "### Fluidization runs (reduced counts): ramp up then down\n", {
        "fig2": ("seed-fig2-sweep-dp-u.svg",
                 "Fig. 2: plastic, 3,600, 36 x 33 mm, up and down (ovoid); off scale: bed at the lid"),
        "fig6": ("seed-fig6-dp-u.svg", "Fig. 6: candies, 2,000 particles, 60 x 50 mm, up ramp (ovoid)"),
        "fig7": ("seed-fig7-contacts-u.svg", "Fig. 7: particle-particle contacts, 2,000 candies, up ramp (ovoid)")})

    # ------------------------------------------------------------ fluidization runs at the paper's counts
    if a.full_fluid:
        full_fl = []
        for law, col in (("ergun", "#1f77b4"), ("ergun-wu", "#ff7f0e"), ("haider-levenspiel", "#2ca02c"),
                         ("ganser", "#9467bd"), ("holzer-sommerfeld", "#d62728")):
            d = os.path.join(a.full_fluid, f"plastic-{law}")
            if os.path.isdir(d):
                full_fl.append((f"plastic {law}", d, vpl * (RHO_PLASTIC - RHO_F) * G / (0.12 * 0.033), 2.3,
                                dvl, RHO_PLASTIC, PHI_PLASTIC, col))
        for c, col in ((1, "#d62728"), (2, "#ff7f0e"), (3, "#2ca02c"), (4, "#9467bd"), (5, "#1f77b4")):
            d = os.path.join(a.full_fluid, f"chocolate-case{c}")
            if os.path.isdir(d):
                full_fl.append((f"case {c} {TABLE3[c][0]}", d, vp * (RHO_CHOC - RHO_F) * G / (0.3 * 0.05), 3.0,
                                DV_CHOC, RHO_CHOC, TABLE3[c][2], col))
        fluidization_report(full_fl, a.figures, "### Fluidization runs at the paper's counts\n", {
            "fig2": ("seed-fig2-full-dp-u.svg", "Fig. 2: 12,000 plastic, 120 x 33 mm, up and down (ovoid)"),
            "fig6": ("seed-fig6-full-dp-u.svg", "Fig. 6: 10,000 candies, 300 x 50 mm (ovoid)"),
            "fig7": ("seed-fig7-full-contacts-u.svg", "Fig. 7: pair contacts, 10,000 candies, up ramp (ovoid)")})


if __name__ == "__main__":
    main()
