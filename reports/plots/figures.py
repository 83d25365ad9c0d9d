#!/usr/bin/python3
"""Draws the figures of one scenario's output folder from its metrics.json (matplotlib, Agg).

    figures.py OUT/<scenario>

Every stage result in metrics.json may list figures:

    "figures": [{"name": "residuals", "title": "...", "caption": "...",
                 "data": "figures/residuals.json",   # in the stage folder: {"panels": [...]}
                 "panels": [...]}]                    # or the panels inline (small ones)

and each becomes <stage folder>/<name>.png, its panels side by side. Panel kinds:

    {"kind": "image", "image": "render/low.png", "overlays": [OVERLAY...], "circle": [u, v, r]}
        or, without an image, its frame: "image_size": [w, h]
        OVERLAY: {"label", "points": [[u, v], ...], "marker": "+"} or {"label", "polyline": [...]}
        or {"label", "polylines": [[[u, v], ...], ...]}
    {"kind": "xy", "series": [{"label", "x": [...], "y": [...], "style": "line|points"}],
     "xlabel", "ylabel", "equal": false, "logx": false, "logy": false}
    {"kind": "quiver", "x", "y", "dx", "dy": [...], "scale": 100, "circle": [u, v, r], "xlabel", ...}
        optionally over "image": "view.png"
    {"kind": "bars", "labels": [...], "series": [{"label", "values": [...]}], "ylabel"}
    {"kind": "table", "table": 0, "x": 0, "y": [2, 3], "logx": false, "xlabel", "ylabel"}
        columns of that stage's table in metrics.json; a non-numeric x column is categorical

Every text (titles, labels, legends, ticks) is drawn as plain text: "$" is never mathtext.
A panel without data is an error: a figure is never drawn empty. The PNGs are deterministic
(fixed size, DejaVu Sans, no date or software version in the metadata).
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker as ticker  # noqa: E402

matplotlib.rcParams.update({
    "font.family": "DejaVu Sans",
    "font.size": 9,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "savefig.dpi": 100,
    # Labels, titles and tick texts come from metric keys and sweep labels: plain text, never
    # TeX ("$\frac{$" is a label, not a formula that fails to parse after the whole run).
    "text.parse_math": False,
})
PNG_METADATA = {"Software": None}
COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#17becf"]


class FigureError(Exception):
    pass


def need(condition, what):
    if not condition:
        raise FigureError(what)


def draw_circle(ax, circle):
    if circle:
        ax.add_patch(plt.Circle((circle[0], circle[1]), circle[2], fill=False, color="#888",
                                linestyle="--", linewidth=0.8))


def show_image(ax, panel, stage_dir):
    """The panel's image under its overlays, or only its frame ("image_size": [w, h])."""
    if "image" not in panel:
        ax.set_aspect("equal")
        return panel["image_size"][1], panel["image_size"][0]
    path = os.path.join(stage_dir, panel["image"])
    need(os.path.isfile(path), "image " + path + " does not exist")
    image = mpimg.imread(path)
    ax.imshow(image, cmap="gray", interpolation="nearest")
    return image.shape[0], image.shape[1]


def draw_image(ax, panel, stage_dir):
    height, width = show_image(ax, panel, stage_dir)
    drawn = 0
    for i, overlay in enumerate(panel.get("overlays", [])):
        colour = overlay.get("color", COLOURS[i % len(COLOURS)])
        label = overlay.get("label")
        if "points" in overlay and overlay["points"]:
            u, v = zip(*overlay["points"])
            ax.plot(u, v, linestyle="none", marker=overlay.get("marker", "+"), markersize=5,
                    markeredgewidth=0.8, color=colour, label=label)
            drawn += len(u)
        lines = overlay.get("polylines", [])
        if "polyline" in overlay:
            lines = [overlay["polyline"]]
        for k, line in enumerate(lines):
            if len(line) < 2:
                continue
            u, v = zip(*line)
            ax.plot(u, v, linewidth=0.9, color=colour, label=label if k == 0 else None)
            drawn += len(u)
    need(drawn > 0 or not panel.get("overlays"), "image panel with empty overlays")
    draw_circle(ax, panel.get("circle"))
    ax.set_xlim(-0.5, width - 0.5)
    ax.set_ylim(height - 0.5, -0.5)
    ax.grid(False)
    ax.set_xlabel("u (px)")
    ax.set_ylabel("v (px)")


def apply_axes(ax, panel):
    ax.set_xlabel(panel.get("xlabel", ""))
    ax.set_ylabel(panel.get("ylabel", ""))
    # A log axis's default tick labels are mathtext ("$\\mathdefault{10^{-1}}$"), which
    # text.parse_math = False would print as it is: plain numbers instead.
    if panel.get("logx"):
        ax.set_xscale("log")
        ax.xaxis.set_major_formatter(ticker.LogFormatter())
        ax.xaxis.set_minor_formatter(ticker.NullFormatter())
    if panel.get("logy"):
        ax.set_yscale("log")
        ax.yaxis.set_major_formatter(ticker.LogFormatter())
        ax.yaxis.set_minor_formatter(ticker.NullFormatter())
    if panel.get("equal"):
        ax.set_aspect("equal", adjustable="datalim")


def draw_xy(ax, panel):
    count = 0
    for i, s in enumerate(panel["series"]):
        need(len(s["x"]) == len(s["y"]), "series " + s.get("label", "?") + ": x and y differ")
        colour = s.get("color", COLOURS[i % len(COLOURS)])
        if s.get("style", "line") == "points":
            ax.plot(s["x"], s["y"], linestyle="none", marker=s.get("marker", "."), markersize=4,
                    color=colour, label=s.get("label"))
        else:
            ax.plot(s["x"], s["y"], marker=s.get("marker"), linewidth=1.2, color=colour,
                    label=s.get("label"))
        count += len(s["x"])
    need(count > 0, "xy panel without points")
    apply_axes(ax, panel)


def draw_quiver(ax, panel, stage_dir):
    need(len(panel["x"]) > 0, "quiver panel without vectors")
    if "image" in panel:
        show_image(ax, panel, stage_dir)
        ax.grid(False)
    magnitude = [math.hypot(a, b) for a, b in zip(panel["dx"], panel["dy"])]
    q = ax.quiver(panel["x"], panel["y"], panel["dx"], panel["dy"], magnitude, angles="xy",
                  scale_units="xy", scale=1.0 / panel.get("scale", 100.0), cmap="viridis",
                  width=0.003)
    plt.colorbar(q, ax=ax, label=panel.get("colorbar", "residual (px)"))
    draw_circle(ax, panel.get("circle"))
    if panel.get("image_size"):
        ax.set_xlim(0, panel["image_size"][0])
        ax.set_ylim(panel["image_size"][1], 0)
    ax.set_aspect("equal")
    apply_axes(ax, panel)


def draw_bars(ax, panel):
    labels = panel["labels"]
    need(len(labels) > 0, "bars panel without bars")
    series = panel["series"]
    width = 0.8 / len(series)
    for i, s in enumerate(series):
        positions = [k + (i - (len(series) - 1) / 2) * width for k in range(len(labels))]
        ax.bar(positions, s["values"], width=width, color=s.get("color", COLOURS[i % 7]),
               label=s.get("label"))
    step = max(1, len(labels) // 30)
    ax.set_xticks(range(0, len(labels), step))
    ax.set_xticklabels(labels[::step], rotation=90 if step > 1 or len(labels) > 8 else 0)
    apply_axes(ax, panel)


def numeric(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def draw_table(ax, panel, stage):
    table = stage["tables"][panel.get("table", 0)]
    rows = table["rows"]
    need(len(rows) > 0, "table panel on an empty table")
    xi = panel.get("x", 0)
    xs = [row[xi] for row in rows]
    categorical = not all(numeric(x) for x in xs)
    count = 0
    for i, yi in enumerate(panel["y"]):
        pairs = [(k if categorical else x, row[yi]) for k, (x, row) in enumerate(zip(xs, rows))
                 if numeric(row[yi])]
        if not pairs:
            continue
        px, py = zip(*pairs)
        ax.plot(px, py, marker="o", markersize=4, linewidth=1.2, color=COLOURS[i % 7],
                label=table["columns"][yi])
        count += len(px)
    need(count > 0, "table panel: no numeric value in columns " + str(panel["y"]))
    if categorical:
        ax.set_xticks(range(len(xs)))
        ax.set_xticklabels([str(x) for x in xs], rotation=45 if len(xs) > 6 else 0,
                           ha="right" if len(xs) > 6 else "center")
    panel.setdefault("xlabel", table["columns"][xi])
    apply_axes(ax, panel)


def draw_panel(ax, panel, stage, stage_dir):
    kind = panel.get("kind")
    if kind == "image":
        draw_image(ax, panel, stage_dir)
    elif kind == "xy":
        draw_xy(ax, panel)
    elif kind == "quiver":
        draw_quiver(ax, panel, stage_dir)
    elif kind == "bars":
        draw_bars(ax, panel)
    elif kind == "table":
        draw_table(ax, panel, stage)
    else:
        raise FigureError("unknown panel kind " + repr(kind))
    if panel.get("title"):
        ax.set_title(panel["title"])
    handles, _ = ax.get_legend_handles_labels()
    if handles:
        ax.legend(loc=panel.get("legend", "best"), fontsize=8)


def draw_figure(spec, stage, stage_dir):
    panels = list(spec.get("panels", []))
    if "data" in spec:
        with open(os.path.join(stage_dir, spec["data"]), encoding="utf-8") as f:
            panels += json.load(f)["panels"]
    need(len(panels) > 0, "no panels")
    square = all(p.get("kind") in ("image", "quiver") or p.get("equal") for p in panels)
    width = 4.8 if square else 6.0
    fig, axes = plt.subplots(1, len(panels), figsize=(width * len(panels), 4.6), squeeze=False)
    for ax, panel in zip(axes[0], panels):
        draw_panel(ax, panel, stage, stage_dir)
    if spec.get("title"):
        fig.suptitle(spec["title"])
    fig.tight_layout()
    out = os.path.join(stage_dir, spec["name"] + ".png")
    tmp = out + ".tmp.png"
    fig.savefig(tmp, metadata=PNG_METADATA)
    plt.close(fig)
    os.replace(tmp, out)


def main(argv):
    if len(argv) != 2:
        sys.stderr.write("usage: figures.py OUT/<scenario>\n")
        return 2
    scenario_dir = argv[1]
    with open(os.path.join(scenario_dir, "metrics.json"), encoding="utf-8") as f:
        metrics = json.load(f)
    for name in metrics.get("stage_order", []):
        stage = metrics["stages"][name]
        for spec in stage.get("figures", []):
            try:
                draw_figure(spec, stage, os.path.join(scenario_dir, name))
            except (FigureError, KeyError, IndexError, OSError, ValueError) as e:
                sys.stderr.write("figures.py: %s: stage %s, figure %s: %s\n" %
                                 (scenario_dir, name, spec.get("name", "?"), e))
                return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
