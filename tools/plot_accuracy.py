#!/usr/bin/env python3
"""Turns the JSON of `hdstylized bench accuracy` into one PNG per knob (error vs ms, the
default setting marked), a markdown report with tables, the machine, the resolution and a
recommendation per use (preview, lookdev, final), and presets.json beside the PNGs: the same
recommendations as data. `hdstylized render --quality` embeds docs/accuracy/presets.json, so
its presets are the report's table (tests/accuracy/quality_preset_test.cpp checks both).

usage: plot_accuracy.py accuracy.json --out DIR --md REPORT.md
"""
import argparse
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def column(knob, name):
    i = knob["columns"].index(name)
    return [row[i] for row in knob["rows"]]


def plot(knob, path):
    ms, err = column(knob, knob["time_column"]), column(knob, knob["error_column"])
    fig, ax = plt.subplots(figsize=(6, 4), dpi=100)
    order = sorted(range(len(ms)), key=lambda i: ms[i])  # lines run left to right

    def line(ys, style, color, label, rows=None):
        rows = [i for i in order if rows is None or i in rows]
        ax.plot([ms[i] for i in rows], [ys[i] for i in rows], style, color=color, label=label)

    # Settings of a second kind drawn as their own line (subdivision: limit evaluation).
    family = FAMILIES.get(knob["id"])
    if family and family[0] in knob["columns"]:
        second = {i for i, v in enumerate(column(knob, family[0])) if v > 0}
        first = set(range(len(ms))) - second
        line(err, "o-", "#3465a4", knob["error_column"], first)
        line(err, "o-", "#f57900", knob["error_column"] + " (" + family[1] + ")", second)
        extra = SECOND_SERIES.get(knob["id"])
        if extra in knob["columns"]:
            line(column(knob, extra), "^--", "#3465a4", extra, first)
            line(column(knob, extra), "^--", "#f57900", extra + " (" + family[1] + ")", second)
    else:
        line(err, "o-", "#3465a4", knob["error_column"])
        extra = SECOND_SERIES.get(knob["id"])
        if extra in knob["columns"]:
            line(column(knob, extra), "^--", "#73d216", extra)
    # A second error series where the knob has one (edge field: against its own limit).
    own = knob["error_column"].replace("_abs", "") + "_vs_own_limit"
    if own in knob["columns"]:
        line(column(knob, own), "^--", "#73d216", own)
    # The thesis' figures for the same settings where a knob repeats a thesis table.
    if "thesis_" + knob["error_column"] in knob["columns"]:
        line(column(knob, "thesis_" + knob["error_column"]), "v:", "#75507b",
             "thesis_" + knob["error_column"])
    for label, x, y in zip(knob["settings"], ms, err):
        ax.annotate(label, (x, y), textcoords="offset points", xytext=(5, 5), fontsize=8)
    d = knob["default"]
    if 0 <= d < len(ms):
        ax.plot([ms[d]], [err[d]], "s", markersize=11, markerfacecolor="none",
                markeredgecolor="#cc0000", label="default: " + knob["settings"][d])
    ax.legend(fontsize=8)
    timed = "ms" in knob["time_column"]  # else a cost count (key offsets: keys painted)
    ax.set_xlabel(knob["time_column"] + (" (median)" if timed else ""))
    if not timed and min(ms) > 0 and min(err) > 0:
        ax.set_xscale("log", base=2)  # counts that double: the error's order shows as a slope
        ax.set_yscale("log")
    ax.set_ylabel(knob["error_column"])
    ax.set_title(knob["title"])
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


# Times within this factor of the fastest count as equal: on a shared or software-rendered
# machine one setting's time moves by ~10% between runs, and a pick must not flip with it.
TIME_TIE = 1.10


def cheapest_under(knob, limit, errors=None):
    """Of the settings whose error is at most `limit`, the most accurate among those about as
    fast as the fastest (within TIME_TIE; a cost that is not a time, such as key counts,
    ties only when equal); none within `limit`: the most accurate one."""
    ms = column(knob, knob["time_column"])
    err = errors if errors is not None else column(knob, knob["error_column"])
    ok = [i for i in range(len(ms)) if err[i] <= limit]
    if not ok:
        return knob["settings"][min(range(len(err)), key=lambda i: err[i])]
    tie = TIME_TIE if "ms" in knob["time_column"].split("_") else 1.0
    fastest = min(ms[i] for i in ok)
    tied = [i for i in ok if ms[i] <= fastest * tie]
    return knob["settings"][min(tied, key=lambda i: (err[i], ms[i]))]


# Error budgets per use, in each knob's error column's units: what a viewer tolerates while
# iterating (preview), while judging the look (lookdev) and in a final frame.
BUDGETS = {
    "subdivision": ("silhouette error (px)", 2.0, 0.5, 0.1),
    "supersample": ("mean boundary error (0..1)", 0.06, 0.02, 0.008),
    "edge_field": ("mean band error in E", 0.1, 0.03, 0.005),
    "precision": ("max display error (0..1)", 0.02, 1.0 / 255, 0.5 / 255),
    # Max brightness error of the in-between frames; 0.04 and 0.02 are the thresholds the
    # thesis' error maps show (Fig. 7.4, 7.5).
    "key_offsets_straight": ("max in-between brightness error", 0.1, 0.04, 0.02),
    "key_offsets_edge": ("max in-between brightness error", 0.1, 0.04, 0.02),
    "texture_filter": ("mean display error inside surfaces (0..1)", 0.05, 0.03, 0.02),
    # Painted vertices on the wrong side before the brush's refinements fix them.
    "brush_constraints": ("wrong side after the first solve (% of D)", 2.0, 0.5, 0.1),
}

# The uses a budget is set for, in the order of BUDGETS' values and the report's columns.
USES = ("preview", "lookdev", "final")

# A second error column drawn in the same plot (same units as the error column).
SECOND_SERIES = {"subdivision": "terminator_px"}
# Knobs that measure a feature over settings no preset chooses (ink lines over resolutions):
# reported, not recommended.
REPORT_ONLY = {"lines"}
# Rows where this column is > 0 are another kind of setting, drawn as their own line.
FAMILIES = {"subdivision": ("limit_rate", "limit evaluation")}


def fmt(v):
    if isinstance(v, float) and v != int(v):
        return "%.4g" % v
    return "%d" % v


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("json")
    ap.add_argument("--out", required=True)
    ap.add_argument("--md", required=True)
    a = ap.parse_args()
    with open(a.json) as f:
        report = json.load(f)
    md_dir = os.path.dirname(os.path.abspath(a.md))
    lines = [
        "# Accuracy vs speed",
        "",
        "Written by `hdstylized bench accuracy%s` (tools/accuracy/, plots by "
        "tools/plot_accuracy.py); do not edit by hand." % (" --quick" if report["quick"] else ""),
        "Every knob that trades quality for speed, measured in one run: its error against a "
        "high-accuracy reference of the same scene, and its time (median of %d frames after a "
        "warm-up frame)." % report["repeats"],
        "",
        "- CPU: %s" % report["machine"]["cpu"],
        "- GL renderer (`EglContext::Renderer()`): %s" % report["machine"]["renderer"],
        "- Resolution: %dx%d" % tuple(report["resolution"]),
        "",
        "Times are wall-clock medians of `RenderDelegate::Render` (sync excluded) on this "
        "machine; compare them within one run only (on a shared or software-rendered machine "
        "the same setting varies by tens of percent between runs).",
        "",
        "The default setting is marked **bold** in the tables and with a red square in the plots.",
        "",
        "## Recommendations",
        "",
        "| Knob | Error budget (preview / lookdev / final) | Preview | Lookdev | Final |",
        "|---|---|---|---|---|",
    ]
    sections = []
    presets = {"generated_by": "tools/plot_accuracy.py from accuracy.json; do not edit by hand",
               "uses": list(USES), "knobs": {}}
    for knob in report["knobs"]:
        png = os.path.join(a.out, knob["id"] + ".png")
        plot(knob, png)
        rel = os.path.relpath(png, md_dir)
        if knob["id"] not in REPORT_ONLY:
            name, preview, lookdev, final = BUDGETS.get(
                knob["id"], (knob["error_column"], float("inf"), float("inf"), 0.0))
            picks = [cheapest_under(knob, budget) for budget in (preview, lookdev, final)]
            lines.append("| %s | %s ≤ %.3g / %.3g / %.3g | %s | %s | %s |" % (
                (knob["title"], name, preview, lookdev, final) + tuple(picks)))
            presets["knobs"][knob["id"]] = dict(zip(USES, picks))
        s = ["## " + knob["title"], "",
             "Stage `%s`. Reference: %s." % (os.path.relpath(knob["stage"], os.getcwd())
                                             if os.path.isabs(knob["stage"]) else knob["stage"],
                                             knob["reference"]), ""]
        s += ["- " + n for n in knob["notes"]]
        s += ["", "| setting | " + " | ".join(knob["columns"]) + " |",
              "|---|" + "---|" * len(knob["columns"])]
        for i, (label, row) in enumerate(zip(knob["settings"], knob["rows"])):
            cells = [fmt(v) for v in row]
            if i == knob["default"]:
                label, cells = "**%s** (default)" % label, ["**%s**" % c for c in cells]
            s.append("| %s | %s |" % (label, " | ".join(cells)))
        s += ["", "![%s](%s)" % (knob["title"], rel), "",
              "Data: [`%s.csv`](%s)." % (knob["id"], os.path.relpath(
                  os.path.join(a.out, knob["id"] + ".csv"), md_dir)), ""]
        sections += s
    lines += ["", "Each cell is, of the settings whose error is within that use's budget, the "
              "most accurate among those within %d%% of the fastest one's time (run-to-run "
              "noise; the most accurate setting when none is within budget); for key offsets "
              "the fewest keys." % round((TIME_TIE - 1) * 100), "",
              "`hdstylized render --quality preview|lookdev|final` (or `stylized:quality` on "
              "the RenderSettings prim) applies a column's subdivision, supersampling, edge "
              "field, precision and map filtering picks; they are read from "
              "[`presets.json`](%s), written with this table. The key offset and brush rows "
              "are authoring choices, not render settings." % os.path.relpath(
                  os.path.join(a.out, "presets.json"), md_dir), ""]
    with open(a.md, "w") as f:
        f.write("\n".join(lines + sections))
    with open(os.path.join(a.out, "presets.json"), "w") as f:
        json.dump(presets, f, indent=2, sort_keys=True)
        f.write("\n")


if __name__ == "__main__":
    main()
