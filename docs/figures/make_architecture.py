#!/usr/bin/python3
"""Draws the three block diagrams of docs/architecture.md.

    /usr/bin/python3 docs/figures/make_architecture.py [software|hardware|rtl ...]

writes, next to this script (all three when no name is given),
    architecture_software.png   layers and their dependencies; data flow
                                (model/, the hls/ C model, the Verilated RTL)
    architecture_hardware.png   the streaming datapath of rtl/nlcwfs_top.sv
                                (docs/architecture.md, section 4), its area
                                and cycle count at N = 128
    architecture_rtl.png        the RTL hierarchy of nlcwfs_top (which unit
                                reads and writes which memory, in which state
                                of the frame control) and the cycle schedule
                                of one pass and of a frame at N = 128

Needs Debian's python3-matplotlib (scripts/install-deps.sh installs it).

Every box, arrow and label is placed by hand on a grid of "units" (one axes
per panel, x from 0 to 28); the timelines are bar charts in clock cycles.
After drawing, check_layout() measures every text, box, bar and arrow in
pixels and fails (exit status 1, naming the pair) when a text leaves its box,
two texts overlap, a label covers a box, a box leaves the group box it
belongs to, or an arrow runs through a box or a text that is not its own: the
pictures are checked, not only looked at. A group box (nlcwfs_top,
nlcwfs_lane, nlcwfs_tail) may hold boxes, and the arrows and labels of its
members; bars of one timeline row may touch.

The numbers are the project's: cycle counts from hls/cycles.hpp (the C model
counts them; testbench/top/tb_top_cycles asserts the RTL's equal at N = 32),
area from rtl/synth.sh (yosys synth_xilinx -family xcup, N = 128, one lane).
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch, Patch, Rectangle  # noqa: E402
from matplotlib.path import Path  # noqa: E402
from matplotlib.ticker import FuncFormatter  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DPI = 130
MONO = "DejaVu Sans Mono"

# Kind of a block: face colour, edge colour, line style.
STYLE = {
    "built": ("#dcefdc", "#2e7d32", "solid"),
    "progress": ("#fff1cc", "#b26a00", "dashed"),
    "missing": ("#eeeeee", "#707070", "dotted"),
    "hw": ("#e3ecfa", "#1f4e96", "solid"),     # datapath block
    "ram": ("#dff2ef", "#00695c", "solid"),    # RAM (nlcwfs_sdp_ram): working memory or table written by the host
    "rom": ("#f3e6f7", "#6a1b9a", "solid"),    # ROM: the generator's .mem file
    "ctrl": ("#fde4e1", "#b3261e", "solid"),   # control / status
    "io": ("#fff0d9", "#c25e00", "solid"),     # stream or bus port
    "group": ("#fbfcfe", "#5f6b7a", "dashed"),  # a module that holds the boxes drawn in it
    "note": ("#f7f7f7", "#9e9e9e", "solid"),   # numbers, not a block
}
LEGEND = {"built": "built", "progress": "in progress", "missing": "not built (empty folder)",
          "hw": "datapath block", "ram": "RAM (written at run time)", "rom": "ROM (generator's .mem file)",
          "ctrl": "control / status", "io": "port (AXI4-Stream, register bus)",
          "group": "module holding the boxes in it"}
CTRL_RED = "#b3261e"


class Sheet:
    """One axes and the parts drawn on it, for the layout check."""

    def __init__(self, ax, axis_texts=False):
        self.ax = ax
        self.boxes = []     # (name, patch)
        self.texts = []     # (owner name, Text)
        self.arrows = []    # (name, patch, endpoints' box names)
        self.parent = {}    # box name -> the group box it is drawn in
        self.abut = set()   # bars: may touch each other
        self.axis_texts = axis_texts  # tick and axis labels join the check
        self.legends = []   # legends join the check as texts

    def _line(self, size):
        to_data = self.ax.transData.inverted()
        return abs(to_data.transform((0, 0))[1] - to_data.transform((0, size * 1.45 * DPI / 72))[1])

    def box(self, name, x0, y0, x1, y1, title, body="", kind="built", size=8.5, module=None, parent=None,
            body_y=None, mono=False, title_x=None):
        face, edge, ls = STYLE[kind]
        p = FancyBboxPatch((x0, y0), x1 - x0, y1 - y0, boxstyle="round,pad=0,rounding_size=0.18",
                           facecolor=face, edgecolor=edge, linestyle=ls, linewidth=1.6,
                           zorder=1 if kind == "group" else 2)
        self.ax.add_patch(p)
        self.boxes.append((name, p))
        if parent:
            self.parent[name] = parent
        cx = 0.5 * (x0 + x1)
        # Title on top in bold, the module name under it in monospace, the
        # body centred in the space below.
        line = self._line(size)
        top = y1 - 0.12
        if title:
            t = self.ax.text(cx if title_x is None else title_x, top, title,
                             ha="center" if title_x is None else "left", va="top", fontsize=size + 0.5,
                             fontweight="bold", zorder=4)
            self.texts.append((name, t))
            top -= line * (title.count("\n") + 1)
        if module:
            t = self.ax.text(cx, top, module, ha="center", va="top", fontsize=size - 0.2, family=MONO,
                             color="#1a2a44", zorder=4, linespacing=1.15)
            self.texts.append((name, t))
            top -= line * 0.98 * (module.count("\n") + 1)
        if body:
            t = self.ax.text(cx, body_y if body_y is not None else 0.5 * (y0 + top), body, ha="center",
                             va="center", fontsize=size, linespacing=1.25, zorder=4,
                             family=MONO if mono else None, multialignment="left" if mono else "center")
            self.texts.append((name, t))
        return p

    def bar(self, name, x0, x1, y0, y1, face, edge="#333333", label=None, size=8.3, color="black", hatch=None):
        """A timeline bar (data coordinates of a bar chart); its label is drawn inside it."""
        p = Rectangle((x0, y0), x1 - x0, y1 - y0, facecolor=face, edgecolor=edge, linewidth=0.8, zorder=2,
                      hatch=hatch)
        self.ax.add_patch(p)
        self.boxes.append((name, p))
        self.abut.add(name)
        if label:
            t = self.ax.text(0.5 * (x0 + x1), 0.5 * (y0 + y1), label, ha="center", va="center", fontsize=size,
                             color=color, zorder=4, linespacing=1.1)
            self.texts.append((name, t))
        return p

    def arrow(self, name, points, ends=(), label=None, label_xy=None, dashed=False, color="#333333",
              ha="center", size=7.8, lw=1.4, head=True):
        codes = [Path.MOVETO] + [Path.LINETO] * (len(points) - 1)
        style = "-|>,head_length=6,head_width=3.2" if head else "-"
        p = FancyArrowPatch(path=Path(points, codes), arrowstyle=style,
                            color=color, linewidth=lw, linestyle=(0, (4, 3)) if dashed else "solid",
                            shrinkA=0, shrinkB=0, zorder=3, joinstyle="miter")
        self.ax.add_patch(p)
        self.arrows.append((name, p, set(ends)))
        if label:
            t = self.ax.text(label_xy[0], label_xy[1], label, ha=ha, va="center", fontsize=size,
                             color="#222222", zorder=5, linespacing=1.2,
                             bbox=dict(boxstyle="round,pad=0.15", facecolor="white", edgecolor="none"))
            self.texts.append((name, t))

    def note(self, name, x, y, text, ha="left", size=8.5, **kw):
        kw.setdefault("va", "center")
        t = self.ax.text(x, y, text, ha=ha, fontsize=size, zorder=5, **kw)
        self.texts.append((name, t))
        return t

    # -- relations used by the check --
    def ancestors(self, name):
        out = []
        while name in self.parent:
            name = self.parent[name]
            out.append(name)
        return out

    def groups_open_to(self, owner, ends=()):
        """Group boxes a part named `owner` (with arrow ends `ends`) may lie in."""
        out = set(self.ancestors(owner))
        for e in ends:
            out.add(e)
            out.update(self.ancestors(e))
        return out


def _inside(bb, x, y, margin=0.0):
    return bb.x0 + margin < x < bb.x1 - margin and bb.y0 + margin < y < bb.y1 - margin


def _overlap(a, b, pad=0.0):
    return a.x0 < b.x1 + pad and b.x0 < a.x1 + pad and a.y0 < b.y1 + pad and b.y0 < a.y1 + pad


def _contains(outer, inner, margin):
    return (inner.x0 >= outer.x0 + margin and inner.x1 <= outer.x1 - margin and
            inner.y0 >= outer.y0 + margin and inner.y1 <= outer.y1 - margin)


def _text_bbox(t, renderer):
    # With a background patch, its extent is what covers other things.
    patch = t.get_bbox_patch()
    return patch.get_window_extent(renderer) if patch is not None else t.get_window_extent(renderer)


def _arrow_points(patch, step=2.0):
    """Points every `step` pixels along the arrow's polyline, in display coordinates."""
    verts = patch.get_transform().transform(patch.get_path().vertices)  # the path is in data units
    pts = []
    for (x0, y0), (x1, y1) in zip(verts[:-1], verts[1:]):
        n = max(1, int(((x1 - x0) ** 2 + (y1 - y0) ** 2) ** 0.5 / step))
        pts += [(x0 + (x1 - x0) * k / n, y0 + (y1 - y0) * k / n) for k in range(n + 1)]
    return pts


def _axis_texts(sheet):
    """Tick labels and axis labels of a chart sheet, each its own owner."""
    ax = sheet.ax
    out = []
    for axis, tag in [(ax.xaxis, "x"), (ax.yaxis, "y")]:
        for t in axis.get_ticklabels():
            if t.get_visible() and t.get_text():
                out.append((f"{tag}tick '{t.get_text()}'", t))
        if axis.label.get_text():
            out.append((f"{tag}label", axis.label))
    if ax.title.get_text():
        out.append(("title", ax.title))
    return out


def check_layout(fig, sheets):
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    problems = []
    arrow_ends = {n: ends for s in sheets for n, _, ends in s.arrows}
    boxes = [(s, n, p.get_window_extent(r)) for s in sheets for n, p in s.boxes]
    texts = [(s, n, t, _text_bbox(t, r)) for s in sheets for n, t in s.texts]
    for s in sheets:
        if s.axis_texts:
            texts += [(s, n, t, t.get_window_extent(r)) for n, t in _axis_texts(s)]
        elif s.ax.title.get_text():
            texts.append((s, "title", s.ax.title, s.ax.title.get_window_extent(r)))
        texts += [(s, f"legend {i}", leg, leg.get_window_extent(r)) for i, leg in enumerate(s.legends)]
    fig_bb = fig.bbox
    for s, n, t, bb in texts:
        if bb.x0 < fig_bb.x0 or bb.x1 > fig_bb.x1 or bb.y0 < fig_bb.y0 or bb.y1 > fig_bb.y1:
            problems.append(f"text of '{n}' leaves the figure")
    # A box's own text stays inside it, 3 px clear of the edge.
    for s, n, p in [(s, n, p) for s in sheets for n, p in s.boxes]:
        bb = p.get_window_extent(r)
        for s2, n2, t, tb in texts:
            if s2 is s and n2 == n and not _contains(bb, tb, 3):
                problems.append(f"text of box '{n}' does not fit its box ({tb.width:.0f} x {tb.height:.0f} px "
                                f"in {bb.width:.0f} x {bb.height:.0f})")
    # No two texts touch; no text covers a box but its own (or a group its owner is drawn in).
    for i, (s, n, t, bb) in enumerate(texts):
        for s2, n2, t2, bb2 in texts[i + 1:]:
            if _overlap(bb, bb2, 2):
                problems.append(f"texts of '{n}' and '{n2}' overlap")
        open_groups = s.groups_open_to(n, arrow_ends.get(n, ()))
        for s2, n2, pb in boxes:
            if n2 != n and _overlap(bb, pb, 2) and not (s2 is s and n2 in open_groups and _contains(pb, bb, 3)):
                problems.append(f"text of '{n}' covers box '{n2}'")
    # Boxes do not touch each other (bars of a timeline may); a box stays inside its group.
    for i, (s, n, bb) in enumerate(boxes):
        for s2, n2, bb2 in boxes[i + 1:]:
            if s is not s2 or (n in s.abut and n2 in s.abut):
                continue
            if n2 in s.ancestors(n) or n in s.ancestors(n2):
                continue
            if _overlap(bb, bb2, 4):
                problems.append(f"boxes '{n}' and '{n2}' overlap")
        for g in s.ancestors(n)[:1]:
            gb = next(b for s2, n2, b in boxes if s2 is s and n2 == g)
            if not _contains(gb, bb, 4):
                problems.append(f"box '{n}' leaves its group '{g}'")
    # An arrow runs through no box but its endpoints' (and the groups they are
    # drawn in) and crosses no text but its label and its endpoints'.
    for s in sheets:
        for n, p, ends in s.arrows:
            pts = _arrow_points(p)
            open_groups = s.groups_open_to(n, ends)
            for s2, n2, bb in boxes:
                if s2 is s and n2 not in ends and n2 not in open_groups and any(_inside(bb, x, y, 1)
                                                                                 for x, y in pts):
                    problems.append(f"arrow '{n}' runs through box '{n2}'")
            for s2, n2, t, bb in texts:
                if s2 is s and n2 != n and n2 not in ends and any(_inside(bb, x, y) for x, y in pts):
                    problems.append(f"arrow '{n}' crosses the text of '{n2}'")
    return problems


def legend(sheet, kinds, loc, ncol, anchor=None, size=8.5):
    ax = sheet.ax
    handles = [Patch(facecolor=STYLE[k][0], edgecolor=STYLE[k][1], linestyle=STYLE[k][2], linewidth=1.4,
                     label=LEGEND[k]) for k in kinds]
    leg = ax.legend(handles=handles, loc=loc, ncol=ncol, fontsize=size, frameon=False, handlelength=2.2)
    if anchor is not None:
        leg.set_bbox_to_anchor(anchor, transform=ax.transAxes)
    sheet.legends.append(leg)
    return leg


def setup_axes(fig, rect, ylim, title, bold=True, xlim=(0, 28)):
    ax = fig.add_axes(rect)
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.axis("off")
    ax.set_title(title, loc="left", fontsize=11.5, fontweight="bold" if bold else "normal", pad=4)
    return ax


def thousands(x, _pos=None):
    return f"{int(round(x)):,}"


# --------------------------------------------------------------- software --
def software():
    fig = plt.figure(figsize=(18, 15.6), dpi=DPI)

    # (a) layers --------------------------------------------------------
    a = Sheet(setup_axes(fig, [0.01, 0.555, 0.98, 0.415], (-0.25, 9.75),
                         "(a) Layers. Arrow A \u2192 B: B builds on A (dependencies run one way; nothing points back)"))
    ra = (0.9, 2.7)   # libraries and the C model
    rb = (4.3, 6.1)   # what is built on them
    rt = (7.8, 9.3)  # tests
    a.box("fixedpoint", 0.5, ra[0], 5.5, ra[1], "fixedpoint/",
          "fixed<W,I,Q,O> (ap_fixed semantics),\ncomplex, CORDIC, square root,\n"
          "leading zeros, saturation counter;\nheader-only", "built", size=8.0)
    a.box("model", 7.5, ra[0], 13.0, ra[1], "model/",
          "double-precision reference: FFT\n(KISS, FFTW), propagation, screens,\n"
          "measurement, GS, unwrapping,\nmetrics, design calculator", "built", size=8.0)
    a.box("hls", 15.5, ra[0], 21.5, ra[1], "hls/",
          "fixed-point streaming C model (golden): kernel\nheaders, C++14 (synthesis top hls/top.cpp);\n"
          "host code in hls/host/, table generator in\nhls/gen/ (these use model/; the kernel does not)",
          "built", size=8.0)
    a.box("bench", 1.2, rb[0], 7.0, rb[1], "bench/",
          "bench_model, bench_fixed_fft,\nbench_hls_fft (FFT SQNR),\n"
          "bench_hls_reconstruct (speed,\ncycles, accuracy)", "built", size=8.0)
    a.box("apps", 8.5, rb[0], 13.6, rb[1], "apps/",
          "nlcwfs: design, screen, propagate,\nsimulate, reconstruct, run, study,\n"
          "compare, cosim; apps/io: FITS,\nPNG, JSON / TOML", "built", size=8.0)
    a.box("testbench", 15.6, rb[0], 21.5, rb[1], "testbench/",
          "Verilator benches: module benches\n(testbench/unit/), the top-level\n"
          "cosimulation library (cosim/) that\nnlcwfs cosim runs; labels rtl, cycles", "built", size=8.0)
    a.box("rtl", 22.5, rb[0], 27.2, rb[1], "rtl/",
          "SystemVerilog of the loop,\nbit for bit equal to hls/:\n"
          "nlcwfs_top and 28 units;\nrtl/synth.sh: yosys area", "built", size=8.0)
    a.box("tests", 0.5, rt[0], 27.95, rt[1], "tests/",
          "GoogleTest, one executable per file; the CTest label is the folder name:  model  fixed  hls  cli  "
          "vendor (the project's types against the vendor's ap_fixed.h, when its folder is given).\n"
          "testbench/ adds the labels  rtl  (module benches, the top-level cosimulation)  and  cycles  "
          "(the RTL's cycle counts against hls/cycles.hpp).", "built", size=8.0)

    s = 7.5
    a.arrow("fx>bench", [(3.2, ra[1]), (3.2, rb[0])], ("fixedpoint", "bench"))
    a.arrow("fx>hls", [(3.0, ra[0]), (3.0, 0.2), (18.5, 0.2), (18.5, ra[0])], ("fixedpoint", "hls"),
            "types, primitives", (4.6, 0.2), size=s)
    a.arrow("fx>tests", [(0.85, ra[1]), (0.85, rt[0])], ("fixedpoint", "tests"), "fixed,\nvendor", (0.85, 7.0),
            size=s)
    a.arrow("model>hls", [(13.0, 1.8), (15.5, 1.8)], ("model", "hls"), "host side:\nhls/host/,\nhls/gen/",
            (14.25, 1.8), dashed=True, size=s)
    a.arrow("model>bench", [(7.8, ra[1]), (7.8, 5.2), (7.0, 5.2)], ("model", "bench"))
    a.arrow("model>tests", [(8.15, ra[1]), (8.15, rt[0])], ("model", "tests"), "model", (8.15, 7.0), size=s)
    a.arrow("model>apps", [(11.0, ra[1]), (11.0, rb[0])], ("model", "apps"))
    a.arrow("hls>bench", [(16.3, ra[0]), (16.3, 0.55), (6.4, 0.55), (6.4, rb[0])], ("hls", "bench"),
            "bench_hls_fft, bench_hls_reconstruct", (11.2, 0.55), size=s)
    a.arrow("hls>apps", [(15.8, ra[1]), (13.3, rb[0])], ("hls", "apps"), "C model", (14.55, 3.5), size=s)
    a.arrow("hls>tb", [(19.5, ra[1]), (19.5, rb[0])], ("hls", "testbench"), "golden\nmodel", (19.5, 3.5), size=s)
    a.arrow("hls>rtl", [(21.5, 2.1), (24.9, 2.1), (24.9, rb[0])], ("hls", "rtl"), "tables\n(.mem)", (24.9, 3.45),
            size=s)
    a.arrow("hls>tests", [(21.5, 1.4), (27.7, 1.4), (27.7, rt[0])], ("hls", "tests"), "hls, vendor", (27.55, 7.0),
            size=s, ha="right")
    a.arrow("rtl>tb", [(22.5, 4.85), (21.5, 4.85)], ("rtl", "testbench"), "Verilated", (22.0, 5.6), size=s)
    a.arrow("tb>apps", [(15.6, 4.75), (13.6, 4.75)], ("testbench", "apps"), "cosim library\n(if Verilator\nis found)",
            (14.6, 5.55), size=s)
    a.arrow("apps>tests", [(11.0, rb[1]), (11.0, rt[0])], ("apps", "tests"), "cli (runs nlcwfs)", (11.0, 7.0),
            size=s)
    legend(a, ["built"], "center", 1, anchor=(0.68, 0.72)).get_texts()[0].set_text("built (every folder is)")

    # (b) data flow ----------------------------------------------------
    b = Sheet(setup_axes(fig, [0.01, 0.015, 0.98, 0.49], (0.45, 12.0),
                         "(b) Data flow. Top row: reference path (model/, double precision). Middle row: fixed-point "
                         "C model (hls/). Bottom row: the RTL (rtl/, Verilated in testbench/cosim), bit-exact with "
                         "the C model."))
    top = (8.7, 10.8)
    mid = (4.9, 7.0)
    low = (1.0, 3.1)
    xs = [(0.5 + i * 4.7, 0.5 + i * 4.7 + 3.55) for i in range(6)]
    (x1, x2, x3, x4, x5, x6) = xs
    b.box("screen", x1[0], top[0], x1[1], top[1], "phase screen",
          "model/phase_screen: FFT + 3 levels\nof 3x3 subharmonics, Kolmogorov\n"
          "or von Karman, seeded;\nK N x K N samples at pitch dx/K", "built", size=8.0)
    b.box("prop", x2[0], top[0], x2[1], top[1], "oversampled propagation",
          "model/measurement, propagator:\nband-limited angular spectrum\n"
          "from the pupil to each z_k\non the fine grid (K N)^2", "built", size=8.0)
    b.box("bin", x3[0], top[0], x3[1], top[1], "detector intensities",
          "|U_k|^2 summed over K x K blocks:\nN x N photons per pixel, zero\n"
          "outside the detector crop;\noptional Poisson + read noise", "built", size=8.0)
    b.box("gs", x4[0], top[0], x4[1], top[1], "GS loop",
          "model/gs: P propagations, each\nwith amplitude replacement,\n"
          "return to z = 0, pupil support;\nstop: 1 nm RMS change, 20 loops", "built", size=8.0)
    b.box("unwrap", x5[0], top[0], x5[1], top[1], "phase unwrapping",
          "model/unwrap: least squares,\nweighted by the pupil mask\n"
          "(conjugate gradients with\na DCT Poisson preconditioner)", "built", size=8.0)
    b.box("metrics", x6[0], top[0], x6[1], top[1], "metrics",
          "model/evaluate, metrics: RMS WFE\nover the inner 95% of the pupil,\n"
          "piston removed (unwrapped and\nwrapped), Strehl, iterations, time", "built", size=8.0)
    ym = 0.5 * (top[0] + top[1])
    names = ["screen", "prop", "bin", "gs", "unwrap", "metrics"]
    labels = ["phase\n(rad)", "fine\nfields U_k", "I_k\nN x N", "phase\n(-pi, pi]", "unwrapped\nphase"]
    for i, lab in enumerate(labels):
        xa, xb = xs[i][1], xs[i + 1][0]
        b.arrow(f"flow{i}", [(xa, ym - 0.45), (xb, ym - 0.45)], (names[i], names[i + 1]), lab,
                (0.5 * (xa + xb), ym + 0.25), size=7.5)
    b.arrow("truth", [(2.4, top[1]), (2.4, 11.5), (25.9, 11.5), (25.9, top[1])], ("screen", "metrics"),
            "true phase at the detector pitch (K x K block means) and the true pupil field, for scoring",
            (14.15, 11.5), dashed=True)

    b.box("host", x1[0], mid[0], x1[1], mid[1], "16-bit detector words",
          "hls/host/host.cpp: photons x\ngain, rounded; above 65535\n"
          "clamped and counted\n(detector saturations)", "built", size=8.0)
    b.box("sqrt", x2[0], mid[0], x2[1], mid[1], "square root",
          "load, once per frame:\nA_k = sqrt(word) 2^-9 / K_N\n"
          "(CORDIC gain folded in);\nstart amplitude a0", "built", size=8.0)
    b.box("passes", x3[0], mid[0], x3[1], mid[1], "row / column passes",
          "hls/pass.hpp: 2(P+1) per loop,\nrow then column, over one\n"
          "N x N frame buffer:\nFFT -> x H(f) -> IFFT", "built", size=8.0)
    b.box("cordic", x4[0], mid[0], x4[1], mid[1], "CORDIC replacement",
          "tail of the column pass:\nvectoring, rotate (A_k, 0);\n"
          "return pass: pupil support,\nangle, convergence metric", "built", size=8.0)
    b.box("turns", x5[0], mid[0], x5[1], mid[1], "16-bit phase turns",
          "phase stream: two's-complement\nturns, 0 outside the pupil;\n"
          "status word; the host makes\nrad (FixedOutcome.phase)", "built", size=8.0)
    yb = 0.5 * (mid[0] + mid[1])
    b.arrow("to_fixed", [(12.6, top[0]), (12.6, 7.85), (2.4, 7.85), (2.4, mid[1])], ("bin", "host"),
            "same intensities I_k (host entry reconstruct_fixed)", (7.5, 7.85))
    for i, (na, nb, lab) in enumerate([("host", "sqrt", "16-bit\nwords"), ("sqrt", "passes", "A_k"),
                                       ("passes", "cordic", "U per\nsample")]):
        xa, xb = xs[i][1], xs[i + 1][0]
        b.arrow(f"fflow{i}", [(xa, yb - 0.45), (xb, yb - 0.45)], (na, nb), lab, (0.5 * (xa + xb), yb + 0.3), size=7.5)
    b.arrow("cordic>turns", [(x4[1], yb - 0.45), (x5[0], yb - 0.45)], ("cordic", "turns"), "at the\nend",
            (0.5 * (x4[1] + x5[0]), yb + 0.3), size=7.5)
    b.arrow("loop", [(16.5, mid[0]), (16.5, 4.15), (11.8, 4.15), (11.8, mid[0])], ("cordic", "passes"),
            "next loop, until the sum over the pupil of (angle change)^2 < tol_sq_n, or max_iter loops",
            (14.15, 4.15), size=7.5)
    b.arrow("turns>unwrap", [(21.2, mid[1]), (21.2, top[0])], ("turns", "unwrap"),
            "phase, rad: same unwrapping\nand metrics as the model", (21.45, 7.85), size=7.5, ha="left")

    # The RTL path: the same words and tables through the Verilated loop.
    b.box("r_in", x2[0], low[0], x2[1], low[1], "register block, stream",
          "testbench/cosim: transfer table,\npupil rows, configuration\nwritten through nlcwfs_regs;\n"
          "words on s_axis (TVALID gaps\nwith --stall-in)", "built", size=7.8)
    b.box("r_top", x3[0], low[0], x4[1], low[1], "Verilated nlcwfs_top (rtl/)",
          "the RTL loop at N = 32 and 128: load (square root), start amplitude a0,\n"
          "2(P+1) passes per loop (FFT, transfer multiply, IFFT, CORDIC tail), unload;\n"
          "the C model's registers, so its words and its cycle counts (hls/cycles.hpp);\n"
          "--trace FILE.fst writes the waveform", "built", size=7.8)
    b.box("r_out", x5[0], low[0], x5[1], low[1], "RTL outputs",
          "m_axis: 16-bit phase turns,\nTLAST on the last word;\nmetric per loop, status\n"
          "word, cycle counters", "built", size=7.8)
    b.box("r_cmp", x6[0], low[0], x6[1], low[1], "bit-exact compare",
          "cosim::compare: every phase\nword, metric and status equal\n(else the first difference);\n"
          "both phases scored (WFE):\nnlcwfs cosim, tb_top", "built", size=7.8)
    yl = 0.5 * (low[0] + low[1])
    b.arrow("host>rtl", [(1.6, mid[0]), (1.6, yl - 0.45), (x2[0], yl - 0.45)], ("host", "r_in"),
            "the same words;\ntables from hls/gen", (2.45, yl + 0.35), size=7.5)
    for na, nb, lab, xa, xb in [("r_in", "r_top", "words,\ntables", x2[1], x3[0]),
                                ("r_top", "r_out", "AXI4-\nStream", x4[1], x5[0]),
                                ("r_out", "r_cmp", "RTL\nwords", x5[1], x6[0])]:
        b.arrow(f"{na}>{nb}", [(xa, yl - 0.45), (xb, yl - 0.45)], (na, nb), lab, (0.5 * (xa + xb), yl + 0.3),
                size=7.5)
    b.arrow("turns>cmp", [(x5[1], yb + 0.45), (25.8, yb + 0.45), (25.8, low[1])], ("turns", "r_cmp"),
            "C model's words,\nmetric, status", (25.8, 4.15), size=7.5)
    return fig, [a, b]


# --------------------------------------------------------------- hardware --
def hardware():
    fig = plt.figure(figsize=(22, 15.2), dpi=DPI)
    fig.text(0.01, 0.985, "Hardware datapath of rtl/nlcwfs_top.sv, one lane (the hls/ C model has the same "
             "registers: bit for bit and cycle for cycle)", fontsize=12, fontweight="bold", va="top")
    h = Sheet(setup_axes(fig, [0.01, 0.205, 0.98, 0.745], (-0.05, 12.55),
                         "One GS loop = (P+1) propagations = 2(P+1) passes of N^2 samples through one N x N frame "
                         "buffer, one sample per clock: a row pass, then a column pass (one corner turn per pass)",
                         bold=False))
    P = (9.3, 11.05)   # the pass pipeline
    T = (6.9, 8.4)     # its tables
    M = (4.8, 6.2)     # metric; load
    R = (2.55, 3.95)   # memories of the tail; pass sequencer, unload
    C = (0.1, 1.6)     # control
    A, B, Cc, D = (0.3, 3.7), (4.6, 7.5), (8.4, 11.3), (12.2, 15.1)
    E, F, G = (16.3, 19.2), (20.1, 23.1), (23.9, 27.45)
    sz = 8.4

    h.box("tail", 16.0, 4.5, 27.75, 12.0, "CORDIC tail   nlcwfs_tail   (2 CordicIters + 4 = 36 cycles; mode "
          "and window from nlcwfs_frame_ctrl)", kind="group", size=8.3)
    h.box("fb", A[0], T[0], A[1], P[1], "frame buffer",
          "N x N complex words,\n2 x 18 bit (nlcwfs_sdp_ram);\nbanked by (r + c) mod Lanes:\n"
          "one bank at Lanes = 1\n\nreader: row or column\norder (nlcwfs_pass_seq),\n"
          "one read register;\nwriter: each result back\nto the address it was\nread from", "ram", size=sz,
          module="nlcwfs_frame_buffer")
    h.box("fft", B[0], P[0], B[1], P[1], "DIF FFT",
          "log2 N R2SDF stages; natural\nin, bit-reversed out; 1/2 per\nstage; stages with L >= 4:\n"
          "3-multiplier twiddle (cmul3)", "hw", size=sz, module="nlcwfs_fft_dif")
    h.box("mul", Cc[0], P[0], Cc[1], P[1], "transfer multiply",
          "x H_j(bin): 3 real multipliers\n(Gauss form, nlcwfs_cmul3);\nbins bit-reversed, as the\n"
          "table is stored", "hw", size=sz, module="nlcwfs_transfer_mul")
    h.box("ifft", D[0], P[0], D[1], P[1], "DIT IFFT",
          "log2 N R2SDF stages; bit-\nreversed in, natural out; no\nscaling; stages with L >= 4:\n"
          "3-multiplier twiddle (cmul3)", "hw", size=sz, module="nlcwfs_ifft_dit")
    h.box("vec", E[0], P[0], E[1], P[1], "CORDIC vectoring",
          "leading-zero normalise, flip;\n16 steps, 4 guard bits ->\ndirection bits and angle", "hw", size=sz,
          module="nlcwfs_cordic_norm,\nnlcwfs_cordic_vec_stage", parent="tail")
    h.box("rot", F[0], P[0], F[1], P[1], "CORDIC rotation",
          "rotate (A_k, 0) by the\ndirection bits: shifts\nand adds, no DSP", "hw", size=sz,
          module="nlcwfs_cordic_rot_stage", parent="tail")
    h.box("sel", G[0], P[0], G[1], P[1], "output select",
          "plain (row passes): u; replace:\nrotated inside the window\n[crop_lo, crop_hi), else u;\n"
          "support: u on the pupil, else 0", "hw", size=sz, module="nlcwfs_round_sat (x2)", parent="tail")

    ym = 0.5 * (P[0] + P[1])
    ya = ym - 0.45
    h.arrow("fb>fft", [(A[1], ya), (B[0], ya)], ("fb", "fft"), "a row or\na column", (4.15, ym + 0.4), size=8.0)
    for na, nb, lab, xa, xb in [("fft", "mul", "bit-\nreversed", B[1], Cc[0]),
                                ("mul", "ifft", "bit-\nreversed", Cc[1], D[0]),
                                ("ifft", "vec", "natural\norder", D[1], E[0]),
                                ("vec", "rot", "dir.\nbits", E[1], F[0]),
                                ("rot", "sel", "rotated", F[1], G[0])]:
        yl = ya - 0.5 if na == "ifft" else ym + 0.4
        xl = 15.55 if na == "ifft" else 0.5 * (xa + xb)
        h.arrow(f"{na}>{nb}", [(xa, ya), (xb, ya)], (na, nb), lab, (xl, yl), size=8.0)
    h.arrow("bypass", [(15.55, ya), (15.55, 11.4), (25.7, 11.4), (25.7, P[1])], ("ifft", "vec", "sel"),
            "u, delayed alongside the CORDIC (nlcwfs_cordic_delay): every mode has the same latency",
            (20.9, 11.4), size=8.0)
    h.arrow("writeback", [(G[1], ym), (27.92, ym), (27.92, 12.3), (2.0, 12.3), (2.0, P[1])], ("sel", "fb", "tail"),
            "writer: every result back to the address it was read from (nlcwfs_pass_seq); "
            "the next pass reads in the other order", (14.5, 12.3), size=8.2)

    # Tables of the pass, under the blocks that read them.
    h.box("tw", B[0], T[0], B[1], T[1], "twiddle ROMs",
          "W_N^k, <cfg>_twiddle.mem;\none per twiddle stage", "rom", size=sz, module="nlcwfs_twiddle_rom")
    h.box("xfer", Cc[0], T[0], Cc[1], T[1], "transfer table RAM",
          "9 x N words {step j, bin}, bit-\nreversed; written through\nnlcwfs_regs (TBL_ADDR, _RE, _IM)",
          "ram", size=8.0)
    h.box("itw", D[0], T[0], D[1], T[1], "twiddle ROMs",
          "the same words, used\nconjugated: a conj(w)", "rom", size=sz, module="nlcwfs_twiddle_rom")
    h.box("angle", E[0], T[0], 18.3, T[1], "angle ROM",
          "atan(2^-i) turns,\n<cfg>_cordic.mem", "rom", size=8.0, module="nlcwfs_cordic_rom", parent="tail")
    for n, blk, col in [("tw", "fft", B), ("xfer", "mul", Cc), ("itw", "ifft", D)]:
        x = 0.5 * (col[0] + col[1])
        h.arrow(f"{n}>{blk}", [(x, T[1]), (x, P[0])], (n, blk))
    h.arrow("angle>vec", [(17.3, T[1]), (17.3, P[0])], ("angle", "vec"))
    h.box("metric", E[0], M[0], E[1], M[1], "convergence metric",
          "support pass: d = angle - previous\n(16-bit turns); metric += d^2\n"
          "(1 DSP) -> nlcwfs_frame_ctrl", "ctrl", size=8.0, parent="tail")
    h.arrow("vec>metric", [(18.75, P[0]), (18.75, M[1])], ("vec", "metric"), "angle", (18.75, 8.75), size=8.0)

    # Memories of the tail, below it.
    h.box("prev", E[0], R[0], E[1], R[1], "previous-phase RAM",
          "N^2 x 16 bit: the last loop's\nangles, the frame's answer", "ram", size=8.0, module="nlcwfs_sdp_ram")
    h.box("amp", F[0], R[0], F[1], R[1], "amplitude RAM",
          "MaxPlanes N^2 x 17 bit:\nA_k of the P planes", "ram", size=8.0, module="nlcwfs_sdp_ram")
    h.box("pupil", G[0], R[0], G[1], R[1], "pupil RAM",
          "N rows of N bits, written\nthrough nlcwfs_regs (PUPIL_*)", "ram", size=8.0, module="nlcwfs_pupil_mem")
    h.arrow("prev>metric", [(17.0, R[1]), (17.0, M[0])], ("prev", "metric", "tail"), "old", (17.0, 4.28), size=8.0)
    h.arrow("metric>prev", [(18.5, M[0]), (18.5, R[1])], ("metric", "prev", "tail"), "new", (18.5, 4.28), size=8.0)
    xr = 20.6
    xg = 27.0
    h.arrow("amp>rot", [(xr, R[1]), (xr, P[0])], ("amp", "rot", "tail"), "A_k of\nplane k", (xr, 6.6), size=7.8)
    h.arrow("pupil>sel", [(xg, R[1]), (xg, P[0])], ("pupil", "sel", "tail"), "pupil\nbit", (xg, 6.6), size=7.8)
    h.box("tailpipe", 21.15, M[0], 26.45, T[1], "the tail's pipeline: a sample in at cycle t",
          "t+1, t+2      normalise, guard bits, flip\n"
          "t+3 .. t+18   16 vectoring steps (angle z)\n"
          "t+17          amp / pupil / phase reads\n"
          "t+18          data; angle rounded, - previous\n"
          "t+19 .. t+34  16 rotation steps from (A_k, 0)\n"
          "t+19, t+20    phase write, d^2; metric sum\n"
          "t+35          un-flip\n"
          "t+36          2 conversions, mode select: y",
          "note", size=8.6, mono=True, parent="tail")

    # Detector input: the load, once per frame; the start amplitude.
    h.box("a0", 1.1, M[0], A[1], M[1], "start amplitude, tilt",
          "a0 and the centroid tilt:\nserial divide, multiply,\nroot; no DSP", "hw", size=7.8,
          module="nlcwfs_a0 + nlcwfs_tilt_slope")
    h.box("load", B[0], M[0], Cc[1], M[1], "load, once per frame",
          "per word: A = sqrt(word) 2^-9 / K_N (square root\npipeline, 23 cycles, 1 DSP); window moments,\n"
          "phase clear; TLAST checks (short / long plane)", "hw", size=8.0,
          module="nlcwfs_load + nlcwfs_sqrt_amp")
    h.box("s_axis", D[0], M[0], D[1], M[1], "detector input",
          "16-bit words, P planes,\nTLAST on each plane's last", "io", size=8.0, module="s_axis (AXI4-Stream)")
    yM = 0.5 * (M[0] + M[1])
    h.arrow("s_axis>load", [(D[0], yM - 0.3), (Cc[1], yM - 0.3)], ("s_axis", "load"))
    h.arrow("load>a0", [(B[0], yM - 0.3), (A[1], yM - 0.3)], ("load", "a0"), "sum", (4.15, yM + 0.2), size=8.0)
    h.arrow("a0>fb", [(2.4, M[1]), (2.4, T[0])], ("a0", "fb"), "a0 e^(i tilt) on the\npupil (first row pass)", (2.4, 6.55),
            size=7.8)
    h.arrow("load>amp", [(7.9, M[0]), (7.9, 2.15), (21.0, 2.15), (21.0, R[0])], ("load", "amp"),
            "A_k at {plane, pixel}, during LOAD", (14.0, 2.15), size=8.0)

    # Phase output.
    h.box("unload", D[0], R[0], D[1], R[1], "unload",
          "the phase RAM, row-major;\nN^2 + 1 cycles", "hw", size=8.0, module="nlcwfs_unload")
    h.box("m_axis", Cc[0], R[0], Cc[1], R[1], "phase output",
          "16-bit turns, 0 outside the\npupil; TLAST on the last", "io", size=7.8, module="m_axis (AXI4-Stream)")
    yR = 0.5 * (R[0] + R[1])
    h.arrow("prev>unload", [(E[0], yR), (D[1], yR)], ("prev", "unload"))
    h.arrow("unload>m_axis", [(D[0], yR), (Cc[1], yR)], ("unload", "m_axis"))

    # Control.
    h.box("seq", A[0], R[0], 7.3, R[1], "pass sequencer",
          "reader tokens: N^2 pixels in row or column\norder, then 2(N-1) flush zeros; the tail's\n"
          "and the writer's addresses; the last write\nends the pass", "ctrl", size=8.0,
          module="nlcwfs_pass_seq")
    h.box("ctrl", A[0], C[0], 14.6, C[1], "frame control",
          "IDLE -> LOAD -> A0 -> PASS (2(P+1) per loop: row or column, step j, mode) -> UNLOAD -> DONE;\n"
          "a loop ends on metric < tol_sq_n or max_iter; status word (nlcwfs_sat_counter), cycle counters",
          "ctrl", size=8.0, module="nlcwfs_frame_ctrl")
    h.box("regs", 16.5, C[0], G[1], C[1], "register block",
          "32-bit bus: configuration, start; status, metric, cycle counters\n"
          "(load, pass, loop, unload, frame); transfer-table and pupil writes", "ctrl", size=8.0,
          module="nlcwfs_regs")
    red = dict(dashed=True, color=CTRL_RED, size=7.8)
    h.arrow("ctrl>seq", [(3.8, C[1]), (3.8, R[0])], ("ctrl", "seq"), "start, columns", (3.8, 2.1), **red)
    h.arrow("seq>fb", [(0.65, R[1]), (0.65, T[0])], ("seq", "fb"), "addr.", (0.65, 4.4), **red)
    h.arrow("metric>ctrl", [(E[0], 5.1), (15.55, 5.1), (15.55, 1.3), (14.6, 1.3)], ("metric", "ctrl", "tail"),
            "metric", (15.55, 4.4), **red)
    h.arrow("regs>ctrl", [(16.5, 0.85), (14.6, 0.85)], ("regs", "ctrl"), "configuration", (15.55, 1.02), **red)
    h.arrow("ctrl>regs", [(14.6, 0.3), (16.5, 0.3)], ("ctrl", "regs"), "status, counters", (15.55, 0.47), **red)
    h.arrow("regs>pupil", [(xg, C[1]), (xg, R[0])], ("regs", "pupil"), "rows", (xg, 2.08), **red)
    legend(h, ["hw", "ram", "rom", "ctrl", "io", "group"], "lower left", 6, anchor=(0.0, -0.045), size=8.3)

    # Numbers at N = 128.
    f = Sheet(setup_axes(fig, [0.01, 0.012, 0.98, 0.15], (0, 3.0), "", bold=False))

    def table(rows, width):
        return "\n".join(a.ljust(width) + b for a, b in rows)

    f.box("cycles", 0.3, 0.1, 14.4, 2.9, "cycles at N = 128, P = 4, CordicIters = 16 (hls/cycles.hpp; "
          "tb_top_cycles asserts the RTL's equal at N = 32)",
          table([("pass = N^2 + 2(N-1)", "samples, then the SDF delay lines' flush"),
                 ("     + 2 log2 N + 3", "one register per process"),
                 ("     + 3", "the transfer multiply's pipeline"),
                 ("     + 2 (log2 N - 2) 3", "twiddle multipliers (stages with L >= 4)"),
                 ("     + (2 CordicIters + 3)", "the CORDIC tail's pipeline"),
                 ("     = 16,384 + 254 + 17 + 3 + 30 + 35 = 16,723 cycles", ""),
                 ("loop = 2(P+1) = 10 passes = 167,230 cycles", ""),
                 ("     = 1.0207 x the bound 2(P+1) N^2 = 163,840", "")], 28),
          "note", size=9.0, mono=True)
    f.box("area", 15.0, 0.1, 27.7, 2.9, "area at N = 128, one lane (rtl/synth.sh: yosys synth_xilinx -family xcup)",
          table([("DSP48E2", "35 = FFT 15 + IFFT 15 + transfer multiply 3"),
                 ("", "   + tail 1 (the metric's square) + square root 1"),
                 ("", "(3 per twiddle stage, 5 such stages per transform;"),
                 ("", " the L = 2 and L = 1 stages and a0 use none)"),
                 ("RAMB36", "92 = frame buffer 16 + transfer table 2 + pupil 2"),
                 ("", "   + the amplitude and phase RAMs 72"),
                 ("LUT", "10,075"),
                 ("FF", "8,816")], 9),
          "note", size=9.0, mono=True)
    return fig, [h, f]


# ------------------------------------------------------------------- rtl --
# hls/cycles.hpp and hls/params.hpp at the default configuration, N = 128.
class Cycles:
    N, LOG2N, P, CORDIC_ITERS, MUL = 128, 7, 4, 16, 3
    WA, SQRT_GUARD = 17, 2

    @classmethod
    def stages(cls):
        """Delay lengths L of the DIF and the DIT stages, and each stage's latency."""
        dif = [cls.N >> (s + 1) for s in range(cls.LOG2N)]
        dit = [1 << s for s in range(cls.LOG2N)]
        lat = lambda length: 1 + (cls.MUL if length >= 4 else 0)  # noqa: E731  (has_multiplier: L >= 4)
        return [(L, lat(L)) for L in dif], [(L, lat(L)) for L in dit]

    tokens = N * N + 2 * (N - 1)
    tail = 2 * CORDIC_ITERS + 3 + 1                   # kTailLatency + the tail's output register
    sqrt = WA + SQRT_GUARD + MUL + 1                  # kSqrtLatency
    mean, a0 = 41, WA + 1                             # kMeanLatency, kA0Latency
    pass_ = (N * N + 2 * (N - 1) + 2 * LOG2N + 3 + MUL + 2 * (LOG2N - 2) * MUL + 2 * CORDIC_ITERS + 3)
    loop = 2 * (P + 1) * pass_
    bound = 2 * (P + 1) * N * N
    load = P * N * N + sqrt + mean + a0
    unload = N * N + 1


def rtl():
    c = Cycles
    dif, dit = c.stages()
    latency = 1 + sum(t for _, t in dif) + 1 + c.MUL + sum(t for _, t in dit) + c.tail
    assert c.tokens + latency == c.pass_ == 16723, (c.tokens, latency, c.pass_)
    assert (c.loop, c.bound, c.load, c.unload) == (167230, 163840, 65618, 16385)

    fig = plt.figure(figsize=(22, 21.5), dpi=DPI)
    fig.text(0.01, 0.992, "The RTL loop: rtl/nlcwfs_top.sv, its units and memories, and its cycle schedule at "
             "N = 128, P = 4 planes, one lane", fontsize=12.5, fontweight="bold", va="top")

    # (a) hierarchy --------------------------------------------------
    a = Sheet(setup_axes(fig, [0.01, 0.435, 0.98, 0.535], (0.0, 14.9),
                         "(a) The units of nlcwfs_top and who reads (R) and writes (W) which memory, in which state "
                         "of the frame control; dashed red: control"))
    r1, r2, r3, r4 = (10.9, 12.75), (8.1, 9.9), (4.8, 6.75), (1.7, 3.6)
    a.box("top", 1.9, 1.15, 27.6, 13.35, "nlcwfs_top   (Log2N = 7, MaxPlanes = 8, Lanes = 1;\nevery memory: "
          "nlcwfs_sdp_ram with one read and one write port)", kind="group", size=8.6, title_x=17.6)
    sz = 8.7

    # Ports, outside the top.
    a.box("p_reg", 2.2, 13.75, 6.6, 14.8, "reg_*", "32-bit register bus (host)", "io", size=sz)
    a.box("p_ctl", 11.0, 13.75, 17.4, 14.8, "start_i, busy_o, done_o",
          "status_o (64 bit), metric_o every loop", "io", size=sz)
    a.box("p_in", 10.6, 0.05, 15.2, 0.95, "s_axis", "detector words, TLAST per plane", "io", size=8.4)
    a.box("p_out", 23.0, 0.05, 27.6, 0.95, "m_axis", "phase words, TLAST on the last", "io", size=8.4)

    # Row 1: control.
    a.box("regs", 2.2, r1[0], 6.6, r1[1], "register block",
          "configuration (latched at\nstart), status, metric,\ncycle counters; table and\npupil writes (IDLE)",
          "ctrl", size=sz, module="nlcwfs_regs", parent="top")
    a.box("ctrl", 7.4, r1[0], 19.6, r1[1], "frame control",
          "IDLE -> LOAD -> A0 -> PASS -> UNLOAD -> DONE -> IDLE\n"
          "PASS: 2(P+1) passes per loop, back to back (pass j: columns when j is odd, step j/2;\n"
          "replace on column passes of steps < P, support on step P); the loop ends on metric < tol_sq_n\n"
          "or max_iter. A long plane: LOAD -> DRAIN (drop words up to TLAST) -> DONE;\n"
          "a short plane or a bad configuration: -> DONE with only the error bit",
          "ctrl", size=sz, module="nlcwfs_frame_ctrl", parent="top")
    a.box("seq", 20.4, r1[0], 27.3, r1[1], "pass sequencer",
          "reader tokens: N^2 pixels in row\nor column order, then 2(N-1) flush\nzeros; the tail's and the "
          "writer's\naddresses; last_o on the last write", "ctrl", size=sz, module="nlcwfs_pass_seq",
          parent="top")
    red = dict(dashed=True, color=CTRL_RED, size=8.4)
    a.arrow("reg>regs", [(3.6, 13.75), (3.6, r1[1])], ("p_reg", "regs"), "write", (3.6, 13.15), size=8.0)
    a.arrow("regs>reg", [(5.2, r1[1]), (5.2, 13.75)], ("regs", "p_reg"), "read", (5.2, 13.15), size=8.0)
    a.arrow("ctl>ctrl", [(12.6, 13.75), (12.6, r1[1])], ("p_ctl", "ctrl"), "start_i", (12.6, 13.15), **red)
    a.arrow("ctrl>ctl", [(15.8, r1[1]), (15.8, 13.75)], ("ctrl", "p_ctl"), "status, metric", (15.8, 13.15), **red)
    a.arrow("regs>ctrl", [(6.6, 12.0), (7.4, 12.0)], ("regs", "ctrl"), "config", (7.0, 12.38), **red)
    a.arrow("ctrl>regs", [(7.4, 11.5), (6.6, 11.5)], ("ctrl", "regs"), "status", (7.0, 11.12), **red)
    a.arrow("ctrl>seq", [(19.6, 12.0), (20.4, 12.0)], ("ctrl", "seq"), "start", (20.0, 12.38), **red)
    a.arrow("seq>ctrl", [(20.4, 11.5), (19.6, 11.5)], ("seq", "ctrl"), "last", (20.0, 11.12), **red)

    # Row 2: saturation counter, frame buffer.
    a.box("sat", 2.2, r2[0], 4.8, r2[1], "saturation\ncounter",
          "events of the\nlane, load, a0", "ctrl", size=8.4, module="nlcwfs_sat_\ncounter", parent="top")
    a.box("fb", 5.6, r2[0], 17.0, r2[1], "frame buffer",
          "N x N complex words {im, re}, 2 x 18 bit (16 RAMB36 at N = 128): banked by (r + c) mod Lanes, "
          "one bank\nat Lanes = 1; each address read once per pass and written a pass latency later",
          "ram", size=sz, module="nlcwfs_frame_buffer", parent="top")
    a.arrow("sat>ctrl", [(3.5, r2[1]), (3.5, 10.45), (8.0, 10.45), (8.0, r1[0])], ("sat", "ctrl"),
            "count, sticky", (5.75, 10.45), **red)
    a.arrow("seq>fb", [(21.0, r1[0]), (21.0, 9.0), (17.0, 9.0)], ("seq", "fb"), "read, write\naddresses",
            (19.0, 9.0), **red)

    # Row 3: reader and the lane.
    a.box("lane", 5.3, 4.45, 27.3, 7.45,
          "nlcwfs_lane   (one row / column engine, PASS; step j and mode from the frame control)", kind="group",
          size=8.6,
          title_x=5.6, parent="top")
    a.box("reader", 2.2, r3[0], 4.8, r3[1], "reader",
          "read register;\nfirst pass: a0\n(tilt: rotator)\non the pupil", "hw", size=8.4, parent="top")
    a.box("fft", 5.6, r3[0], 8.8, r3[1], "DIF FFT",
          "7 R2SDF stages, twiddle\nROMs (<cfg>_twiddle.mem);\n1 + 3 cycles for L >= 4", "hw", size=sz,
          module="nlcwfs_fft_dif", parent="lane")
    a.box("mul", 9.6, r3[0], 12.8, r3[1], "transfer multiply",
          "x H_j(bin), nlcwfs_cmul3;\ntable RAM 9 x N, written\nthrough nlcwfs_regs", "hw", size=sz,
          module="nlcwfs_transfer_mul", parent="lane")
    a.box("ifft", 13.6, r3[0], 16.8, r3[1], "DIT IFFT",
          "7 R2SDF stages, the same\ntwiddles conjugated;\n1 + 3 cycles for L >= 4", "hw", size=sz,
          module="nlcwfs_ifft_dit", parent="lane")
    a.box("tail", 17.6, r3[0], 27.0, r3[1], "CORDIC tail",
          "normalise (nlcwfs_cordic_norm), 16 vectoring steps with the angle from\n"
          "nlcwfs_cordic_rom (<cfg>_cordic.mem), 16 rotation steps, output select:\n"
          "plain, replace (A_k inside the window), support (pupil, angle, metric);\n"
          "36 cycles, 1 DSP (the metric's d^2)", "hw", size=sz,
          module="nlcwfs_tail", parent="lane")
    yl = 0.5 * (r3[0] + r3[1]) - 0.3
    a.arrow("reader>fft", [(4.8, yl), (5.6, yl)], ("reader", "fft"))
    a.arrow("fft>mul", [(8.8, yl), (9.6, yl)], ("fft", "mul"))
    a.arrow("mul>ifft", [(12.8, yl), (13.6, yl)], ("mul", "ifft"))
    a.arrow("ifft>tail", [(16.8, yl), (17.6, yl)], ("ifft", "tail"))
    a.arrow("fb>reader", [(6.2, r2[0]), (6.2, 7.75), (3.5, 7.75), (3.5, r3[1])], ("fb", "reader"),
            "R  (PASS)", (4.85, 7.75), size=8.4)
    a.arrow("tail>fb", [(18.2, r3[1]), (18.2, 7.75), (16.4, 7.75), (16.4, r2[0])], ("tail", "fb", "lane"),
            "W  (PASS): the writer", (17.3, 7.75), size=8.4, ha="center")
    a.arrow("seq>tail", [(24.5, r1[0]), (24.5, r3[1])], ("seq", "tail", "lane"), "tail address\n(amp, pupil, phase)",
            (24.5, 9.0), **red)

    # Row 4: start amplitude, memories, load, unload.
    a.box("a0", 2.2, r4[0], 4.8, r4[1], "start\namplitude",
          "serial multiply\n+ serial root,\n59 cycles (A0)", "hw", size=8.4, module="nlcwfs_a0", parent="top")
    a.box("pupil", 5.6, r4[0], 9.2, r4[1], "pupil RAM",
          "N rows of N bits; rows\nwritten through the\nregisters (IDLE)", "ram", size=sz, module="nlcwfs_pupil_mem",
          parent="top")
    a.box("load", 10.0, r4[0], 16.8, r4[1], "load  (LOAD)",
          "AXI4-Stream in -> square root pipeline (nlcwfs_sqrt_amp,\n23 cycles) -> amplitude RAM; plane 1: window "
          "sum and\nphase clear; TLAST checks: short / long plane", "hw", size=sz, module="nlcwfs_load",
          parent="top")
    a.box("amp", 17.6, r4[0], 20.8, r4[1], "amplitude RAM",
          "MaxPlanes N^2 x 17 bit\n(sqrt(word) 2^-9 / K_N)", "ram", size=sz, module="nlcwfs_sdp_ram", parent="top")
    a.box("prev", 21.6, r4[0], 24.4, r4[1], "previous-\nphase RAM",
          "N^2 x 16 bit\n(turns)", "ram", size=sz, module="nlcwfs_sdp_ram", parent="top")
    a.box("unload", 25.0, r4[0], 27.3, r4[1], "unload",
          "phase RAM ->\nAXI4-Stream;\nN^2 + 1 cycles\n(UNLOAD)", "hw", size=8.4, module="nlcwfs_\nunload",
          parent="top")
    a.arrow("a0>reader", [(3.5, r4[1]), (3.5, r3[0])], ("a0", "reader"), "a0", (3.5, 4.2), size=8.4)
    a.arrow("pupil>reader", [(6.0, r4[1]), (6.0, 4.15), (4.4, 4.15), (4.4, r3[0])], ("pupil", "reader"),
            "R (first\nPASS)", (5.15, 4.15), size=8.0)
    a.arrow("pupil>tail", [(8.8, r4[1]), (8.8, 4.15), (18.0, 4.15), (18.0, r3[0])], ("pupil", "tail", "lane"),
            "R  (PASS, support)", (13.4, 4.15), size=8.4)
    a.arrow("amp>tail", [(19.2, r4[1]), (19.2, r3[0])], ("amp", "tail", "lane"), "R plane k\n(replace)",
            (19.2, 4.1), size=8.0)
    a.arrow("prev>tail", [(22.3, r4[1]), (22.3, r3[0])], ("prev", "tail", "lane"), "R\n(support)", (22.3, 4.1),
            size=8.0)
    a.arrow("tail>prev", [(23.6, r3[0]), (23.6, r4[1])], ("tail", "prev", "lane"), "W angle\n(support)",
            (23.6, 4.1), size=8.0)
    a.arrow("load>amp", [(16.8, 2.65), (17.6, 2.65)], ("load", "amp"), "W", (17.2, 3.05), size=8.0)
    a.arrow("load>prev", [(16.4, r4[0]), (16.4, 1.42), (23.0, 1.42), (23.0, r4[0])], ("load", "prev"),
            "W 0 (clear, plane 1)", (20.3, 1.42), size=8.0)
    a.arrow("load>a0", [(10.4, r4[0]), (10.4, 1.42), (3.5, 1.42), (3.5, r4[0])], ("load", "a0"),
            "plane-1 window sum", (7.0, 1.42), size=8.0)
    a.arrow("in>load", [(13.4, 0.95), (13.4, r4[0])], ("p_in", "load"))
    a.arrow("prev>unload", [(24.4, 2.65), (25.0, 2.65)], ("prev", "unload"), "R", (24.7, 3.05), size=8.0)
    a.arrow("unload>out", [(26.1, r4[0]), (26.1, 0.95)], ("unload", "p_out"))
    legend(a, ["hw", "ram", "ctrl", "io", "group"], "center right", 3, anchor=(1.0, 0.955), size=8.3)

    # (b) cycle schedule --------------------------------------------
    fig.text(0.01, 0.418, "(b) Cycle schedule at N = 128 (hls/cycles.hpp: the C model counts these clocks; "
             "tb_top_cycles asserts the RTL's equal at N = 32): one pass, its end in detail, and a frame",
             fontsize=11.5, fontweight="bold", va="top")
    colours = {"reader": "#cfd8dc", "flush": "#eceff1", "dif": "#bbdefb", "mul": "#b2dfdb", "dit": "#c5cae9",
               "tail": "#e1bee7", "writer": "#c8e6c9", "load": "#ffe0b2", "loop": "#d6e4f5", "loop2": "#e8eff8",
               "unload": "#ffe0b2"}

    def chart(rect, xlim, rows, title, xlabel):
        ax = fig.add_axes(rect)
        ax.set_xlim(*xlim)
        ax.set_ylim(-0.5, len(rows) - 0.5)
        ax.set_yticks(range(len(rows)))
        ax.set_yticklabels(list(reversed(rows)), fontsize=9.2)
        ax.tick_params(axis="x", labelsize=9.0)
        ax.xaxis.set_major_formatter(FuncFormatter(thousands))
        ax.set_xlabel(xlabel, fontsize=9.5)
        ax.set_title(title, loc="left", fontsize=10.5, pad=4)
        for side in ("top", "right"):
            ax.spines[side].set_visible(False)
        ax.grid(axis="x", color="#e0e0e0", linewidth=0.6, zorder=0)
        return Sheet(ax, axis_texts=True)

    def row(rows, name):
        return len(rows) - 1 - rows.index(name)

    h = 0.32  # half a bar's height

    # (b1) the whole pass.
    rows1 = ["reader: tokens", "writer: results"]
    b1 = chart([0.085, 0.315, 0.905, 0.07], (0, 19000), rows1,
               f"One pass: {c.N * c.N:,} pixel tokens and {c.tokens - c.N * c.N} flush zeros in, "
               f"{c.N * c.N:,} results out: {c.pass_:,} cycles", "clock cycle of the pass")
    y = row(rows1, "reader: tokens")
    b1.bar("tok", 0, c.N * c.N, y - h, y + h, colours["reader"],
           label=f"N^2 = {c.N * c.N:,} pixels, one per clock, in row (or column) order")
    b1.bar("flush", c.N * c.N, c.tokens, y - h, y + h, colours["flush"])
    b1.note("flush_l", c.tokens + 120, y, f"+ 2(N-1) = {c.tokens - c.N * c.N} flush zeros", size=8.3)
    first_write = c.tokens - c.N * c.N + latency  # the SDF stages drop their first L outputs
    y = row(rows1, "writer: results")
    b1.bar("inflight", 0, first_write, y - h, y + h, "white", edge="#9e9e9e", hatch="////")
    b1.bar("wr", first_write, c.pass_, y - h, y + h, colours["writer"],
           label=f"N^2 = {c.N * c.N:,} results written back, one per clock, from cycle {first_write + 1:,} "
                 f"(the SDF stages drop their first {c.tokens - c.N * c.N} outputs; the pipeline is {latency} "
                 f"cycles deep)")
    b1.note("pass_l", c.pass_ + 120, y, f"the pass ends: {c.pass_:,}", size=8.3, color="#b3261e")
    b1.ax.axvline(c.pass_, color="#b3261e", linewidth=1.2, zorder=3)
    b1.ax.axvspan(16620, c.pass_, color="#ffe082", zorder=0)
    b1.ax.set_xticks([0, 2000, 4000, 6000, 8000, 10000, 12000, 14000, c.pass_])

    # (b2) the end of the pass: the last token through every unit.
    rows2 = ["reader", "DIF stages (L)", "transfer multiply", "DIT stages (L)", "CORDIC tail", "writer"]
    x0, x1 = 16620, 16762
    b2 = chart([0.085, 0.15, 0.905, 0.125], (x0, x1), rows2,
               f"The pass's last {c.pass_ - x0} cycles (shaded above): the last flush token, issued in cycle "
               f"{c.tokens:,}, "
               f"through every unit; a bar's width is the unit's latency", "clock cycle of the pass")
    t = c.tokens
    y = row(rows2, "reader")
    b2.bar("flush2", x0, t, y - h, y + h, colours["flush"], label="flush zeros (last: 16,638)")
    b2.bar("rreg", t, t + 1, y - h, y + h, colours["reader"], label="1")
    b2.note("rreg_l", t + 1.6, y, "the reader's register: 1", size=8.3)
    t0 = t + 1
    y = row(rows2, "DIF stages (L)")
    for i, (L, lat) in enumerate(dif):
        b2.bar(f"dif{i}", t0, t0 + lat, y - h, y + h, colours["dif"], label=str(L))
        t0 += lat
    b2.note("dif_l", t0 + 0.6, y, "1 each, + 3 (a 3-DSP twiddle multiplier) for L >= 4: 22", size=8.3)
    y = row(rows2, "transfer multiply")
    b2.bar("mul", t0, t0 + 1 + c.MUL, y - h, y + h, colours["mul"], label="1 + 3")
    t0 += 1 + c.MUL
    b2.note("mul_l", t0 + 0.6, y, "1 register + MulLatency 3 (nlcwfs_cmul3: 3 DSP)", size=8.3)
    y = row(rows2, "DIT stages (L)")
    for i, (L, lat) in enumerate(dit):
        b2.bar(f"dit{i}", t0, t0 + lat, y - h, y + h, colours["dit"], label=str(L))
        t0 += lat
    b2.note("dit_l", t0 + 0.6, y, "the same: 22", size=8.3)
    y = row(rows2, "CORDIC tail")
    b2.bar("tail", t0, t0 + c.tail, y - h, y + h, colours["tail"],
           label="2 x 16 + 3 + 1 output register = 36")
    t0 += c.tail
    assert t0 == c.pass_
    y = row(rows2, "writer")
    b2.bar("wr2", x0, t0 - 1, y - h, y + h, colours["writer"], label="a result written every clock")
    b2.bar("wlast", t0 - 1, t0, y - h, y + h, "#81c784")
    b2.note("wlast_l", t0 + 0.6, y, f"the last write: cycle {c.pass_:,}; the pass ends", size=8.3, color="#b3261e")
    b2.note("tail_l", t0 + 0.6, row(rows2, "CORDIC tail"), "kTailLatency (35) + the output register", size=8.3)
    b2.ax.axvline(c.pass_, color="#b3261e", linewidth=1.2, zorder=3)
    b2.ax.set_xticks([x0, t, t + 1 + 22, t + 1 + 22 + 4, t + 1 + 22 + 4 + 22, c.pass_])

    # (b3) a frame.
    n_loops = 3
    frame = c.load + n_loops * c.loop + c.unload
    rows3 = ["frame"]
    b3 = chart([0.085, 0.035, 0.905, 0.07], (0, 600000), rows3,
               f"A frame: load {c.load:,} + n x {c.loop:,} (loops of 10 passes) + unload {c.unload:,} cycles; "
               f"{frame:,} at n = {n_loops} ({frame / 250e3:.2f} ms at an assumed 250 MHz)",
               "clock cycle of the frame")
    y = 0
    b3.bar("load", 0, c.load, y - h, y + h, colours["load"], label=f"load: P N^2 + 23 + 41 + 18\n= {c.load:,}")
    for k in range(n_loops):
        x = c.load + k * c.loop
        if k == 0:
            for j in range(10):
                name = ("r" if j % 2 == 0 else "c") + str(j // 2)
                b3.bar(f"pass{j}", x + j * c.pass_, x + (j + 1) * c.pass_, y - h, y + h,
                       colours["loop"] if j % 2 == 0 else colours["loop2"], label=name, size=8.3)
        else:
            b3.bar(f"loop{k}", x, x + c.loop, y - h, y + h, colours["loop"], label=f"loop {k + 1}: {c.loop:,}")
    b3.bar("unload", c.load + n_loops * c.loop, frame, y - h, y + h, colours["unload"])
    b3.ax.set_ylim(-0.5, 1.15)
    b3.ax.plot([c.load, c.load, c.load + c.loop, c.load + c.loop], [0.4, 0.5, 0.5, 0.4], color="#555555",
               linewidth=1.0)
    b3.note("loop1_l", c.load, 0.75, f"loop 1 = 10 passes of {c.pass_:,}: r j, c j = the row and the column pass "
            "of step j; c0 .. c3 replace the amplitude of plane j, c4 applies the pupil support and sums the metric",
            size=8.3)
    b3.note("unload_l", frame + 3000, y, f"unload\n{c.unload:,}", size=8.3)
    b3.ax.set_xticks([0, c.load, c.load + c.loop, c.load + 2 * c.loop, c.load + 3 * c.loop, frame])
    b3.ax.set_yticklabels(["frame (n = 3)"], fontsize=9.2)
    return fig, [a, b1, b2, b3]


FIGURES = {"software": (lambda: software(), "architecture_software.png"),
           "hardware": (lambda: hardware(), "architecture_hardware.png"),
           "rtl": (lambda: rtl(), "architecture_rtl.png")}


def main(argv):
    names = argv or list(FIGURES)
    unknown = [n for n in names if n not in FIGURES]
    if unknown:
        print(f"make_architecture.py: unknown figure '{unknown[0]}'; allowed: {', '.join(FIGURES)}", file=sys.stderr)
        return 2
    failed = False
    for key in names:
        make, name = FIGURES[key]
        fig, sheets = make()
        problems = check_layout(fig, sheets)
        for p in problems:
            print(f"{name}: {p}", file=sys.stderr)
        failed |= bool(problems)
        out = os.path.join(HERE, name)
        tmp = out + ".tmp.png"
        fig.savefig(tmp, dpi=DPI, facecolor="white")
        os.replace(tmp, out)
        plt.close(fig)
        print(f"wrote {out}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
