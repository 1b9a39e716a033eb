#!/usr/bin/env python3
"""Seed Figure 4 from one vtk-writer frame (Python 3 standard library).

    python3 scripts/seed/snapshot.py particles_000151508.vtp out.svg [--title T] [--xmax M] [--zmax M] [--raster]
    python3 scripts/seed/snapshot.py particles_000151508.vtp out.png [--panels ...]
    python3 scripts/seed/snapshot.py FRAME.vtp --stats      # orientation figures of the frame

Reads a .vtp of ovoid's vtk writer (binary base64 with UInt64 headers, or ascii)
and draws four x-z side views (seen from -y): (a) particle-particle contact
force |F_c|, (b) particle-fluid force |F_f|, each particle as the exact x-z
projection of its ellipsoid coloured on a grey-to-red scale, (c) axis a as a
line through each centre, (d) velocity as a line from each centre (scaled).
An .svg has the panel labels, a height scale in mm, the colour scale of (a)
and (b) and the velocity scale of (d); with --raster its particles are drawn
as one embedded PNG (for beds of thousands of particles), otherwise as SVG
shapes. A .png holds the panels alone (no text).
"""
import argparse
import base64
import math
import re
import struct
import zlib

TYPES = {"Float64": ("d", 8), "Float32": ("f", 4), "UInt64": ("Q", 8), "UInt32": ("I", 4), "Int32": ("i", 4),
         "Int64": ("q", 8), "UInt8": ("B", 1)}


def read_vtp(path):
    x = open(path).read()
    out = {}
    for m in re.finditer(r"<DataArray([^>]*)>([^<]*)</DataArray>", x):
        attrs, body = m.group(1), m.group(2).strip()
        name = re.search(r'Name="([^"]+)"', attrs)
        typ = re.search(r'type="([^"]+)"', attrs).group(1)
        fmt = re.search(r'format="([^"]+)"', attrs).group(1)
        key = name.group(1) if name else None
        if key is None:
            if "Points" in x[max(0, m.start() - 40):m.start()]:
                key = "Points"
            else:
                continue
        if fmt == "ascii":
            vals = [float(v) for v in body.split()]
        else:
            raw = base64.b64decode(body)
            n = struct.unpack("<Q", raw[:8])[0]
            c, size = TYPES[typ]
            vals = list(struct.unpack("<%d%s" % (n // size, c), raw[8:8 + n]))
        out[key] = vals
    return out


def colour(t):
    t = max(0.0, min(1.0, t))
    r = int(200 + 55 * t)
    g = int(200 * (1 - t))
    b = int(200 * (1 - t))
    return f"#{r:02x}{g:02x}{b:02x}"


def hex_rgb(h):
    return (int(h[1:3], 16), int(h[3:5], 16), int(h[5:7], 16))


class Raster:
    """A small RGB canvas written as PNG with zlib (no imaging library)."""

    def __init__(self, w, h):
        self.w, self.h = w, h
        self.px = bytearray(b"\xff" * (3 * w * h))

    def set(self, x, y, c):
        if 0 <= x < self.w and 0 <= y < self.h:
            k = 3 * (y * self.w + x)
            self.px[k:k + 3] = bytes(c)

    def ellipse(self, cx, cy, minv, r, c, edge=(85, 85, 85)):
        """Pixels p with (p-c)^T minv (p-c) <= 1; minv = inverse of the 2x2 block."""
        for y in range(int(cy - r) - 1, int(cy + r) + 2):
            for x in range(int(cx - r) - 1, int(cx + r) + 2):
                dx, dy = x + 0.5 - cx, y + 0.5 - cy
                q = minv[0] * dx * dx + 2 * minv[1] * dx * dy + minv[2] * dy * dy
                if q <= 1:
                    self.set(x, y, edge if q > 0.72 else c)

    def line(self, x1, y1, x2, y2, c):
        n = int(max(abs(x2 - x1), abs(y2 - y1))) + 1
        for k in range(n + 1):
            t = k / n
            self.set(int(x1 + t * (x2 - x1)), int(y1 + t * (y2 - y1)), c)

    def rect(self, x0, y0, w, h, c):
        self.line(x0, y0, x0 + w, y0, c)
        self.line(x0, y0 + h, x0 + w, y0 + h, c)
        self.line(x0, y0, x0, y0 + h, c)
        self.line(x0 + w, y0, x0 + w, y0 + h, c)

    def png_bytes(self):
        raw = b"".join(b"\x00" + bytes(self.px[3 * y * self.w:3 * (y + 1) * self.w]) for y in range(self.h))
        chunk = lambda t, d: struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
        return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", self.w, self.h, 8, 2, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))

    def png(self, path):
        with open(path, "wb") as f:
            f.write(self.png_bytes())


PANEL_TITLES = {"fc": "(a) contact force |F_c|", "ff": "(b) particle-fluid force |F_f|", "ax": "(c) axis a",
                "v": "(d) velocity", "shape": "bed structure"}


def nice_step(span, target=6):
    raw = span / target
    mag = 10 ** math.floor(math.log10(raw))
    f = raw / mag
    return (1 if f < 1.5 else 2 if f < 3 else 5 if f < 7 else 10) * mag


def labelled_svg(img, kinds, pwp, php, zmax, xmax, fc95, ff95, vmax, title):
    """The raster's panels in an SVG with panel labels, a height scale (mm),
    the colour scale of (a) and (b) and the velocity scale of (d)."""
    left, top, bottom = 56, 44, 78
    w, h = img.w + left + 10, img.h + top + bottom
    o = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" '
         'font-family="sans-serif" font-size="13">',
         f'<rect width="{w}" height="{h}" fill="white"/>',
         f'<text x="{left}" y="18" font-size="15" font-weight="bold">{title}</text>',
         f'<image x="{left}" y="{top}" width="{img.w}" height="{img.h}" '
         f'href="data:image/png;base64,{base64.b64encode(img.png_bytes()).decode()}"/>']
    sc = pwp / xmax
    y_floor = top + 6 + php
    step = nice_step(zmax * 1000)
    z = 0.0
    while z <= zmax * 1000 + 1e-9:  # height scale left of the first panel
        y = y_floor - z / 1000 * sc
        o.append(f'<line x1="{left + 6}" y1="{y:.1f}" x2="{left + 12}" y2="{y:.1f}" stroke="black"/>')
        o.append(f'<text x="{left + 2}" y="{y + 4:.1f}" text-anchor="end">{z:g}</text>')
        z += step
    o.append(f'<text x="14" y="{top + img.h / 2:.0f}" text-anchor="middle" '
             f'transform="rotate(-90 14 {top + img.h / 2:.0f})">height z [mm]</text>')
    for k, kind in enumerate(kinds):
        x0 = left + 12 + k * (pwp + 12)
        o.append(f'<text x="{x0}" y="{top - 8}" font-weight="bold">{PANEL_TITLES.get(kind, kind)}</text>')
        yb = y_floor + 14
        o.append(f'<text x="{x0 + pwp / 2:.0f}" y="{yb + 2:.0f}" text-anchor="middle" font-size="11">'
                 f'x: 0 to {xmax * 1000:.3g} mm</text>')
        if kind in ("fc", "ff"):  # colour scale: grey (0) to red (95th percentile and above)
            top95 = fc95 if kind == "fc" else ff95
            gid = f"scale-{kind}"
            o.append(f'<linearGradient id="{gid}">' + "".join(
                f'<stop offset="{t / 8:.3f}" stop-color="{colour(t / 8)}"/>' for t in range(9)) + "</linearGradient>")
            o.append(f'<rect x="{x0}" y="{yb + 12}" width="{pwp}" height="12" fill="url(#{gid})" stroke="#555"/>')
            o.append(f'<text x="{x0}" y="{yb + 40}">0</text>')
            o.append(f'<text x="{x0 + pwp}" y="{yb + 40}" text-anchor="end">{top95:.3g} N and above '
                     '(95th percentile)</text>')
        elif kind == "v":
            # the raster draws v as a line of 15 px / vmax per m/s: the longest is 15 px
            o.append(f'<line x1="{x0}" y1="{yb + 18}" x2="{x0 + 15:.1f}" y2="{yb + 18}" stroke="#1f4fbf" '
                     'stroke-width="2"/>')
            o.append(f'<text x="{x0 + 22}" y="{yb + 22}">{vmax:.2f} m/s (the longest line)</text>')
        elif kind == "ax":
            o.append(f'<text x="{x0}" y="{yb + 22}">a line of fixed length along axis a</text>')
    o.append("</svg>")
    return "\n".join(o) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("vtp")
    ap.add_argument("svg", nargs="?")
    ap.add_argument("--title", default="")
    ap.add_argument("--xmax", type=float, default=None)
    ap.add_argument("--zmax", type=float, default=None)
    ap.add_argument("--stats", action="store_true")
    ap.add_argument("--raster", action="store_true", help="an .svg whose particles are one embedded PNG")
    ap.add_argument("--panels", default="fc,ff,ax,v",
                    help="comma-separated of fc, ff, ax, v, shape (grey ellipses: the bed structure, Figure 3)")
    a = ap.parse_args()
    d = read_vtp(a.vtp)
    pts, S = d["Points"], d["shape_tensor"]
    n = len(pts) // 3
    ax = d["axis_a"]
    if a.stats:
        mx = sum(abs(ax[3 * i]) for i in range(n)) / n
        my = sum(abs(ax[3 * i + 1]) for i in range(n)) / n
        mz = sum(abs(ax[3 * i + 2]) for i in range(n)) / n
        print(f"particles {n}  <|a_x|> {mx:.3f}  <|a_y|> {my:.3f}  <|a_z|> {mz:.3f}")
        return
    vel = d["velocity"]
    fc = d["contact_force"]
    ff = d.get("fluid_force", [0.0] * 3 * n)
    xs = [pts[3 * i] for i in range(n)]
    zs = [pts[3 * i + 2] for i in range(n)]
    xmax = a.xmax or max(xs) * 1.02
    zmax = a.zmax or max(zs) * 1.1
    pw = 240
    scale = pw / xmax
    ph = zmax * scale
    W, H = 4 * (pw + 20) + 20, ph + 70
    mag = lambda v, i: math.sqrt(v[3 * i] ** 2 + v[3 * i + 1] ** 2 + v[3 * i + 2] ** 2)
    fcm = sorted(mag(fc, i) for i in range(n))
    ffm = sorted(mag(ff, i) for i in range(n))
    fc95 = fcm[int(0.95 * (n - 1))] or 1.0
    ff95 = ffm[int(0.95 * (n - 1))] or 1.0
    vmax = max(mag(vel, i) for i in range(n)) or 1.0
    panels = [("(a) contact force |F_c|, red = 95th pct %.3g N" % fc95, "fc"),
              ("(b) fluid force |F_f|, red = 95th pct %.3g N" % ff95, "ff"),
              ("(c) axis a", "ax"), ("(d) velocity, longest %.2f m/s" % vmax, "v")]
    order = sorted(range(n), key=lambda i: -pts[3 * i + 1])  # far (large y) first
    if a.svg.endswith(".png") or a.raster:
        pwp = 300
        sc = pwp / xmax
        php = int(zmax * sc)
        kinds = a.panels.split(",")
        img = Raster(len(kinds) * (pwp + 12) + 12, php + 12)
        for k, kind in enumerate(kinds):
            x0, y0 = 12 + k * (pwp + 12), 6
            for i in order:
                cx, cz = x0 + pts[3 * i] * sc, y0 + php - pts[3 * i + 2] * sc
                if kind in ("fc", "ff", "shape"):
                    Si = S[9 * i:9 * i + 9]
                    M = lambda r, c: sum(Si[3 * r + k2] * Si[3 * k2 + c] for k2 in range(3))
                    mxx, mzz, mxz = M(0, 0) * sc * sc, M(2, 2) * sc * sc, -M(0, 2) * sc * sc
                    det = mxx * mzz - mxz * mxz
                    minv = (mzz / det, -mxz / det, mxx / det)
                    if kind == "shape":
                        c = (120 + int(100 * pts[3 * i + 1] / 0.05) % 120,) * 3  # lighter = farther
                    else:
                        val = mag(fc, i) / fc95 if kind == "fc" else mag(ff, i) / ff95
                        c = hex_rgb(colour(val))
                    img.ellipse(cx, cz, minv, math.sqrt(max(mxx, mzz)), c)
                elif kind == "ax":
                    L = 5.0
                    img.line(cx - ax[3 * i] * L, cz + ax[3 * i + 2] * L, cx + ax[3 * i] * L, cz - ax[3 * i + 2] * L, (0, 0, 0))
                else:
                    L = 15.0 / vmax
                    img.line(cx, cz, cx + vel[3 * i] * L, cz - vel[3 * i + 2] * L, (31, 79, 191))
            img.rect(x0, y0, pwp, php, (0, 0, 0))
        if a.svg.endswith(".png"):
            img.png(a.svg)
        else:
            with open(a.svg, "w") as f:
                f.write(labelled_svg(img, kinds, pwp, php, zmax, xmax, fc95, ff95, vmax, a.title))
        print("panels: " + "; ".join(p[0] for p in panels))
        return
    o = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W:.0f}" height="{H:.0f}" font-family="sans-serif" font-size="11">',
         f'<rect width="{W:.0f}" height="{H:.0f}" fill="white"/>',
         f'<text x="20" y="16" font-size="12">{a.title}</text>']
    for k, (label, kind) in enumerate(panels):
        x0, y0 = 20 + k * (pw + 20), 40
        o.append(f'<g transform="translate({x0},{y0})">')
        o.append(f'<rect width="{pw}" height="{ph:.0f}" fill="none" stroke="black"/>')
        o.append(f'<text x="0" y="{ph + 14:.0f}">{label}</text>')
        for i in order:
            cx, cz = pts[3 * i] * scale, ph - pts[3 * i + 2] * scale
            if kind in ("fc", "ff"):
                Si = S[9 * i:9 * i + 9]
                # M = S S (S symmetric); x-z block
                M = lambda r, c: sum(Si[3 * r + k2] * Si[3 * k2 + c] for k2 in range(3))
                mxx, mzz, mxz = M(0, 0), M(2, 2), M(0, 2)
                tr, det = mxx + mzz, mxx * mzz - mxz * mxz
                disc = math.sqrt(max(0.0, tr * tr / 4 - det))
                l1, l2 = tr / 2 + disc, max(0.0, tr / 2 - disc)
                ang = 0.5 * math.degrees(math.atan2(2 * mxz, mxx - mzz))
                val = mag(fc, i) / fc95 if kind == "fc" else mag(ff, i) / ff95
                o.append(f'<ellipse cx="{cx:.1f}" cy="{cz:.1f}" rx="{math.sqrt(l1) * scale:.1f}" ry="{math.sqrt(l2) * scale:.1f}" '
                         f'transform="rotate({-ang:.0f} {cx:.1f} {cz:.1f})" fill="{colour(val)}" stroke="#555" stroke-width="0.3"/>')
            elif kind == "ax":
                L = 4.0
                dx, dz = ax[3 * i] * L, -ax[3 * i + 2] * L
                o.append(f'<line x1="{cx - dx:.1f}" y1="{cz - dz:.1f}" x2="{cx + dx:.1f}" y2="{cz + dz:.1f}" stroke="black" stroke-width="0.8"/>')
            else:
                L = 12.0 / vmax
                o.append(f'<line x1="{cx:.1f}" y1="{cz:.1f}" x2="{cx + vel[3 * i] * L:.1f}" y2="{cz - vel[3 * i + 2] * L:.1f}" stroke="#1f4fbf" stroke-width="0.8"/>')
        o.append("</g>")
    o.append("</svg>")
    with open(a.svg, "w") as f:
        f.write("\n".join(o) + "\n")


if __name__ == "__main__":
    main()
