#!/usr/bin/env python3
"""Writes the reproduction report: report.html with Table 1 beside the paper's numbers, the grasp
success per object class and per object, and the PNG figures (Fig. 4 iterations, Fig. 5 initial vs
final estimate, Fig. 6 a/b1/b2, calibration, and the reliability diagram of the estimate on novel
objects: the test objects' touching initial grasps beside the held-out training objects').

    make_report.py --summary summary.json --out-dir report/ [--run-dir DIR]
    make_report.py --sweep sweep.json --out-dir report/

It reads the summary alone (`grasp reproduce`'s or `grasp summarize`'s, schema "grasp-summary/3",
docs/batch.md): its trials table lists every trial and the snapshot sheet each one has
(`grasp reproduce --snapshots`), as a path relative to the run folder (DIR, default the summary's
folder); the sheets are linked from the table and shown. Needs python3 and matplotlib (Debian: python3-matplotlib).
With --sweep (`grasp sweep`'s sweep.json, schema "grasp-sweep/1", docs/experiment.md "Sweep") it
writes the sweep page instead (sweep_page.py): sweep.html with the table of the levels and
sweep.png (success without and with corrections, of the random action and of the oracle against
the level, with Wilson intervals, and the failure categories per level), and each level's own
report beside its summary (<level folder>/report/report.html, linked from the table).
Exit status 2 on bad input, with one "make_report: error: ..." line; 3 without matplotlib; 1 when
a figure's title or labels do not fit the figure (they would be cut off in the PNG; titles are
broken onto more lines to fit, so this means a single word or a label is too wide).
"""

import argparse
import html
import json
import os
import sys

import sweep_page

SCHEMA = "grasp-summary/3"

# The paper's numbers (Hyttinen, Kragic, Detry: Table 1 and section IV).
PAPER = {
    "with": {"total": (37, 5), "predicted_stable": (22, 2), "predicted_unstable": (15, 3)},
    "without": {"total": (30, 12), "predicted_stable": (22, 2), "predicted_unstable": (8, 10)},
    "a": 0.294, "b1": 0.628, "b2": 0.558, "initial_p": 0.267, "final_p": 0.701,
    "calibration": {"n": 40, "mean_p": 0.811, "failures": 3},
}


class InputError(Exception):
    pass


def read_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror}")
    except json.JSONDecodeError as e:
        raise InputError(f"{path}:{e.lineno}: not valid JSON: {e.msg}")


def load_summary(path):
    summary = read_json(path)
    if not isinstance(summary, dict) or summary.get("schema") != SCHEMA:
        raise InputError(f"{path}: field 'schema' must be \"{SCHEMA}\"")
    for field in ("table1", "mcnemar", "adaption", "calibration", "baselines", "methods", "trials",
                  "decomposition"):
        if field not in summary:
            raise InputError(f"{path}: missing field '{field}'")
    return summary


def pct(x):
    return "n/a" if x is None else f"{100.0 * x:.1f}%"


def interval(ci):
    return "" if not ci else f"[{100.0 * ci[0]:.1f}, {100.0 * ci[1]:.1f}]"


def mean_of(entry):
    return None if entry is None else entry.get("mean")


class LayoutError(Exception):
    """A figure's drawn content does not fit inside the figure (a title or label cut off)."""


DPI = 100  # figure pixels per inch


def fit_title(fig, ax, text):
    """Sets the axes' title, broken at spaces onto as many lines as it takes for every line to be
    no wider than the axes (so no wider than the figure), then lays the figure out again. A single
    word wider than the axes stays whole; save() then reports it."""
    fig.tight_layout()
    renderer = fig.canvas.get_renderer()
    limit_px = ax.get_window_extent(renderer).width
    lines, current = [], ""
    for word in text.split():
        candidate = f"{current} {word}" if current else word
        ax.set_title(candidate)
        if current and ax.title.get_window_extent(renderer).width > limit_px:
            lines.append(current)
            current = word
        else:
            current = candidate
    lines.append(current)
    ax.set_title("\n".join(lines))
    fig.tight_layout()


def texts_outside(fig, renderer):
    """The visible titles, axis labels and legend texts of fig whose extent leaves the figure."""
    bounds = fig.bbox
    texts = []
    for ax in fig.axes:
        texts += [ax.title, ax.xaxis.label, ax.yaxis.label]
        if ax.get_legend() is not None:
            texts += ax.get_legend().get_texts()
    outside = []
    for t in texts:
        if not t.get_visible() or not t.get_text():
            continue
        e = t.get_window_extent(renderer)
        if e.x0 < bounds.x0 or e.y0 < bounds.y0 or e.x1 > bounds.x1 or e.y1 > bounds.y1:
            outside.append(f"'{t.get_text()}' spans x {e.x0:.0f}..{e.x1:.0f}, y {e.y0:.0f}..{e.y1:.0f}")
    return outside


def save(fig, path):
    """Writes fig as a PNG, after checking with matplotlib's own extents that everything drawn
    (titles, labels, ticks, legends) lies inside the figure: a title wider than the figure is cut
    off in the PNG, so it raises LayoutError naming the file and the text instead."""
    renderer = fig.canvas.get_renderer()
    drawn = fig.get_tightbbox(renderer)  # inches, the union of every visible artist
    frame = fig.bbox_inches
    slack = 0.5 / DPI  # half a pixel: extents are fractional, pixels are not
    if (drawn.x0 < frame.x0 - slack or drawn.y0 < frame.y0 - slack or
            drawn.x1 > frame.x1 + slack or drawn.y1 > frame.y1 + slack):
        width, height = fig.bbox.width, fig.bbox.height
        details = "; ".join(texts_outside(fig, renderer)) or (
            f"drawn content spans x {drawn.x0 * DPI:.0f}..{drawn.x1 * DPI:.0f}, "
            f"y {drawn.y0 * DPI:.0f}..{drawn.y1 * DPI:.0f}")
        raise LayoutError(f"{os.path.basename(path)}: content does not fit the {width:.0f} x "
                          f"{height:.0f} px figure: {details}")
    # No software/version metadata, so that the same data gives the same bytes.
    fig.savefig(path, dpi=DPI, metadata={"Software": None})


def figure_iterations(summary, path, plt):
    histogram = summary["adaption"].get("iterations_histogram", [])
    fig, ax = plt.subplots(figsize=(5, 3.2))
    ax.bar(range(len(histogram)), histogram, color="#4477aa")
    ax.set_xlabel("adaption iterations (executed actions)")
    ax.set_ylabel("trials")
    ax.set_xticks(range(len(histogram)))
    fit_title(fig, ax, "Fig. 4: iterations needed (predicted-unstable initial grasps)")
    save(fig, path)
    plt.close(fig)


def bars_with_paper(ax, labels, ours, paper, errors):
    xs = range(len(labels))
    ours_plot = [0.0 if v is None else v for v in ours]
    yerr = [[max(0.0, o - e[0]) if e else 0.0 for o, e in zip(ours_plot, errors)],
            [max(0.0, e[1] - o) if e else 0.0 for o, e in zip(ours_plot, errors)]]
    ax.bar([x - 0.2 for x in xs], ours_plot, width=0.4, yerr=yerr, capsize=4,
           label="this run (95% t-interval)", color="#4477aa")
    ax.bar([x + 0.2 for x in xs], paper, width=0.4, label="paper", color="#bbbbbb")
    ax.set_xticks(list(xs))
    ax.set_xticklabels(labels)
    ax.set_ylim(0, 1)
    ax.set_ylabel("mean estimated stability")
    ax.legend(loc="upper left", fontsize=8)


def figure_estimates(summary, path, plt):
    adaption = summary["adaption"]
    fig, ax = plt.subplots(figsize=(5, 3.2))
    entries = [adaption["initial_p"], adaption["final_p"]]
    bars_with_paper(ax, ["initial", "final"], [mean_of(e) for e in entries],
                    [PAPER["initial_p"], PAPER["final_p"]], [e.get("t_interval") for e in entries])
    fit_title(fig, ax, "Fig. 5: estimate before and after adaption")
    save(fig, path)
    plt.close(fig)


def figure_steps(summary, path, plt):
    steps = summary["adaption"]["steps"]
    fig, ax = plt.subplots(figsize=(5, 3.2))
    names = ["a", "b1", "b2"]
    bars_with_paper(ax, names, [mean_of(steps[n]) for n in names], [PAPER[n] for n in names],
                    [steps[n].get("t_interval") for n in names])
    fit_title(fig, ax, "Fig. 6: a (before), b1 (predicted), b2 (after)")
    save(fig, path)
    plt.close(fig)


def figure_calibration(summary, path, plt):
    calibration = summary["calibration"]
    fig, ax = plt.subplots(figsize=(4.5, 4.5))
    ax.plot([0, 1], [0, 1], "--", color="#999999", label="perfect calibration")
    for name, style, label in (("initial_all", "o-", "all initial grasps (lift at once)"),
                               ("predicted_stable_block", "s-", "predicted-stable grasps")):
        bins = [b for b in (calibration.get(name) or {}).get("reliability", []) if b.get("count")]
        ax.plot([b["mean_p"] for b in bins], [b["rate"] for b in bins], style, label=label)
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.set_xlabel("estimated p(stable)")
    ax.set_ylabel("observed success rate")
    ax.legend(loc="upper left", fontsize=8)
    fit_title(fig, ax, "Calibration of the stability estimate")
    save(fig, path)
    plt.close(fig)


# The reliability diagrams of reliability.png and the rows of the table beside it: the summary's
# calibration blocks (docs/experiment.md), by where they sit in summary["calibration"].
NOVEL_SETS = (("test objects, touching initial grasps", ("initial_touching",)),
              ("test objects, all initial grasps", ("initial_all",)),
              ("held-out training objects, touching samples", ("held_out_training", "touching")),
              ("held-out training objects, all samples", ("held_out_training", "all")))


def calibration_block(summary, path):
    """The calibration block at `path` under summary["calibration"], or None when the summary has
    none there (written before it existed, or no training report beside the trials)."""
    block = summary["calibration"]
    for key in path:
        if not isinstance(block, dict) or key not in block:
            return None
        block = block[key]
    return block if isinstance(block, dict) and "n" in block else None


def draw_reliability(ax, block, title, fig):
    """One reliability diagram: each non-empty bin's mean estimate against its observed stable
    rate with the Wilson interval, the diagonal, and each bin's count in a strip below rate 0
    (the legend has its own strip above rate 1, so neither hides a point)."""
    ax.plot([0, 1], [0, 1], "--", color="#999999", label="perfect calibration")
    ax.axhline(1.0, color="#cccccc", linewidth=0.8)
    bins = [b for b in (block or {}).get("reliability", []) if b.get("count")]
    if bins:
        xs = [b["mean_p"] for b in bins]
        ys = [b["rate"] for b in bins]
        yerr = [[max(0.0, y - b["wilson"][0]) for y, b in zip(ys, bins)],
                [max(0.0, b["wilson"][1] - y) for y, b in zip(ys, bins)]]
        ax.errorbar(xs, ys, yerr=yerr, fmt="o-", capsize=3, color="#4477aa",
                    label="observed (95% Wilson)")
        for b in bins:
            ax.text((b["lower"] + b["upper"]) / 2, -0.06, str(b["count"]), ha="center",
                    va="center", fontsize=7, color="#555555")
    else:
        ax.text(0.5, 0.5, "no estimates" if block else "not in this summary", ha="center",
                va="center", transform=ax.transAxes, color="#aa3333")
    ax.axhline(0.0, color="#cccccc", linewidth=0.8)
    ax.set_xlim(0, 1)
    ax.set_ylim(-0.12, 1.24)  # a strip below 0 for the counts, one above 1 for the legend
    ax.set_yticks([0, 0.2, 0.4, 0.6, 0.8, 1.0])
    ax.set_xlabel("estimated p(stable) (bin counts below rate 0)")
    ax.set_ylabel("observed stable rate")
    ax.legend(loc="upper center", ncol=2, fontsize=8)
    n = "" if not block else f" (n = {block['n']})"
    fit_title(fig, ax, title + n)


def figure_reliability(summary, path, plt):
    fig, axes = plt.subplots(1, 2, figsize=(9, 4.5))
    for ax, (title, where) in zip(axes, (NOVEL_SETS[0], NOVEL_SETS[2])):
        draw_reliability(ax, calibration_block(summary, where), title[0].upper() + title[1:], fig)
    save(fig, path)
    plt.close(fig)


def novel_calibration_html(summary):
    def number(block, key, digits=3):
        value = None if block is None else block.get(key)
        return "n/a" if value is None else f"{value:.{digits}f}"

    rows = []
    for title, where in NOVEL_SETS:
        block = calibration_block(summary, where)
        if block is None:
            rows.append(f"<tr><td>{html.escape(title)}</td><td colspan=5>&ndash;</td></tr>")
            continue
        clustered = (f"{block['num_clustered']} ({pct(block['clustered_share'])})"
                     if block.get("clustered_share") is not None else "0")
        rows.append(f"<tr><td>{html.escape(title)}</td><td>{block['n']}</td>"
                    f"<td>{number(block, 'roc_auc')}</td>"
                    f"<td>{number(block, 'expected_calibration_error')}</td>"
                    f"<td>{number(block, 'brier_score')}</td><td>{clustered}</td></tr>")
    held = summary["calibration"].get("held_out_training")
    note = ""
    if isinstance(held, dict) and "absent" in held:
        note = f"<p>No held-out training figures: {html.escape(str(held['absent']))}.</p>"
    return ("<p>The initial estimate p(stable | x<sub>0</sub>) against the outcome without "
            "corrections (test objects) and the held-out classifier on the experience samples "
            "of the training objects it was not trained on; touching: some pad has a taxel "
            "above 0. Clustered: estimates whose value to 3 decimals is shared by 3 or more "
            "(the classifier answering alike far from its data). ECE over 10 equal-width bins; "
            "the diagrams are reliability.png.</p>"
            "<table><tr><th></th><th>n</th><th>ROC AUC</th><th>ECE</th><th>Brier</th>"
            "<th>clustered</th></tr>" + "".join(rows) + "</table>" + note)


def cell_counts(row):
    if not row or not row.get("n"):
        return "<td>0</td><td>0</td>"
    return (f"<td>{row['stable']} ({pct(row['rate'])})<br><small>Wilson {interval(row['wilson'])}"
            f"</small></td><td>{row['unstable']}</td>")


def paper_counts(counts):
    stable, unstable = counts
    return f"<td>{stable} ({pct(stable / (stable + unstable))})</td><td>{unstable}</td>"


def table1_html(summary):
    table = summary["table1"]
    rows = []
    for split, title in (("total", "Total"), ("predicted_stable", "Initial grasp predicted stable"),
                         ("predicted_unstable", "Initial grasp predicted unstable")):
        rows.append(f"<tr><th>{title}</th>{cell_counts(table['with'][split])}"
                    f"{cell_counts(table['without'][split])}"
                    f"{paper_counts(PAPER['with'][split])}{paper_counts(PAPER['without'][split])}</tr>")
    head = ("<tr><th rowspan=2></th><th colspan=2>This run: with corrections</th>"
            "<th colspan=2>This run: without</th><th colspan=2>Paper: with</th>"
            "<th colspan=2>Paper: without</th></tr>"
            "<tr>" + "<th>stable</th><th>unstable</th>" * 4 + "</tr>")
    return "<table>" + head + "".join(rows) + "</table>"


def verdict_html(summary):
    difference = summary.get("difference")
    p_value = summary["mcnemar"]["p_value"]
    if difference is None:
        return "<p class=warn>No counted trials: nothing to compare.</p>"
    reproduced = difference >= 0.10 and p_value < 0.05
    text = (f"Corrections change the success rate by {100 * difference:+.1f} percentage points "
            f"(paper: +16.7); exact McNemar p = {p_value:.3g} over {summary['mcnemar']['n']} pairs "
            f"({summary['mcnemar']['only_a']} rescued, {summary['mcnemar']['only_b']} lost). ")
    text += ("The paper's effect (>= +10 points, p < 0.05) is reproduced." if reproduced else
             "The paper's effect (>= +10 points, p < 0.05) is NOT reproduced by this run.")
    return f"<p class={'ok' if reproduced else 'warn'}>{html.escape(text)}</p>"


def adaption_html(summary):
    adaption = summary["adaption"]
    steps = adaption["steps"]
    rows = [("initial estimate of adapted grasps", adaption["initial_p"], PAPER["initial_p"]),
            ("final estimate after adaption", adaption["final_p"], PAPER["final_p"]),
            ("a: estimate before an action", steps["a"], PAPER["a"]),
            ("b1: predicted estimate of the action", steps["b1"], PAPER["b1"]),
            ("b2: estimate after the action", steps["b2"], PAPER["b2"])]
    body = "".join(f"<tr><td>{name}</td><td>{pct(mean_of(entry))} "
                   f"<small>{interval(entry.get('t_interval'))}</small></td><td>{entry['n']}</td>"
                   f"<td>{pct(paper)}</td></tr>" for name, entry, paper in rows)
    stops = ", ".join(f"{html.escape(k)}: {v}" for k, v in sorted(adaption["stop_reasons"].items()))
    return ("<table><tr><th></th><th>this run (95% t-interval)</th><th>n</th><th>paper</th></tr>"
            + body + f"</table><p>{adaption['num_adapted']} adapted trials, {steps['n']} executed "
            f"actions; stop reasons: {stops or 'none'}.</p>")


def calibration_html(summary):
    stable = summary["calibration"]["predicted_stable"]
    paper = PAPER["calibration"]
    if not stable.get("n"):
        return "<p>No grasp was predicted stable.</p>"
    return (f"<p>{stable['n']} grasps were predicted stable (initial ones, and final ones after "
            f"adaption); their mean estimate was {pct(stable['mean_p'])}, so "
            f"{stable['expected_failures']:.1f} failures were expected; {stable['failures']} failed "
            f"(success {pct(stable['rate'])}, Wilson {interval(stable['wilson'])}). Paper: "
            f"{paper['n']} grasps, mean estimate {pct(paper['mean_p'])}, "
            f"{paper['n'] * (1 - paper['mean_p']):.1f} expected failures, {paper['failures']} "
            f"failed.</p>")


def baselines_html(summary):
    rows = []
    for name, label in (("with", "method (predicted best action)"), ("without", "no corrections")):
        rows.append(f"<tr><td>{label}</td>{cell_counts(summary['table1'][name]['total'])}"
                    f"{cell_counts(summary['table1'][name]['predicted_unstable'])}<td></td><td></td></tr>")
    for name, row in sorted(summary["baselines"].items()):
        rows.append(f"<tr><td>baseline: {html.escape(name)}</td>{cell_counts(row['total'])}"
                    f"{cell_counts(row['predicted_unstable'])}"
                    f"<td>{row['mcnemar_vs_without']['p_value']:.3g}</td>"
                    f"<td>{row['mcnemar_vs_with']['p_value']:.3g}</td></tr>")
    return ("<table><tr><th></th><th colspan=2>all trials</th><th colspan=2>predicted unstable</th>"
            "<th>McNemar p vs without</th><th>vs method</th></tr>" + "".join(rows) + "</table>")


CLASSES = ("box", "cylinder", "sphere_fruit", "flat_tool", "open_container", "unknown")


def p_text(row, test):
    m = row.get(test)
    return "&ndash;" if m is None else f"{m['p_value']:.3g}"


def methods_cell(cell):
    """stable/n (rate) of a method row in one class or in total, with both McNemar p-values."""
    if not cell or not cell.get("n"):
        return "<td>&ndash;</td>"
    return (f"<td>{cell['stable']}/{cell['n']} ({pct(cell['rate'])})<br><small>p {p_text(cell, 'mcnemar_vs_without')}"
            f" / {p_text(cell, 'mcnemar_vs_random')}</small></td>")


def methods_html(summary):
    """The methods x classes table: every method row alike, with the exact McNemar p against
    "without" and against the random row (when it ran) in each cell."""
    methods = summary["methods"]
    per_class = summary.get("per_class") or {}
    classes = [c for c in CLASSES if c in per_class]
    order = summary["decomposition"].get("rows") or sorted(methods)
    head = ("<tr><th>row</th>" + "".join(f"<th>{html.escape(c)}</th>" for c in classes)
            + "<th>total</th></tr>")
    without = ("<tr><td>no corrections</td>"
               + "".join(f"<td>{per_class[c]['stable_without']}/{per_class[c]['n']}</td>"
                         for c in classes)
               + f"<td>{summary['table1']['without']['total']['stable']}/"
                 f"{summary['table1']['without']['total']['n']}</td></tr>")
    body = []
    for name in [r for r in order if r in methods]:
        row = methods[name]
        cells = "".join(methods_cell(row["per_class"].get(c)) for c in classes)
        total = dict(row["total"], mcnemar_vs_without=row["mcnemar_vs_without"],
                     mcnemar_vs_random=row.get("mcnemar_vs_random"))
        body.append(f"<tr><td>{html.escape(row_label(name))} <small>({html.escape(name)})</small>"
                    f"</td>{cells}{methods_cell(total)}</tr>")
    lifted_first = [n for n in order if n in methods and "test_lift" in methods[n]]
    note = ""
    if lifted_first:
        lifts = "; ".join(
            f"{html.escape(n)}: {methods[n]['test_lift']['test_lifts']} test lifts, "
            f"{methods[n]['test_lift']['regrasps']} regrasps, "
            f"{methods[n]['test_lift']['dropped_in_test_lift']} objects dropped in one"
            for n in lifted_first)
        note = ("<p><b>The test-lift rows lift before they decide</b>, unlike the paper's method, "
                "which decides without lifting: each lifts the grasp 1.5 cm, senses the turn "
                "with its pads and wrist, sets the object down and regrasps (docs/test_lift.md); "
                "a test lift that drops the object fails the row. " + lifts + ".</p>")
    return ("<p>Every method row from the identical state after the initial grasp, lifted and "
            "judged alike (docs/experiment.md, \"Method rows\"). Each cell: stable/n, then the "
            "exact McNemar p against no corrections / against the random row (&ndash; where "
            "there is none).</p>" + note + "<table>" + head + without + "".join(body) + "</table>")


def count_rate(stable, n):
    return "&ndash;" if not n else f"{stable} ({pct(stable / n)})"


def held_out_block(summary):
    """The summary's held_out_training block, or None when it is absent (no training files)."""
    held = summary.get("held_out_training")
    return None if not isinstance(held, dict) or "absent" in held else held


def class_row(name_html, row, held_row):
    """A row of the per-class table: the test trials' counts and the held-out planned grasps."""
    held_cell = "&ndash;"
    if held_row and held_row["n"]:
        objects = held_row["objects"]
        held_cell = (f"{held_row['stable']}/{held_row['n']} "
                     f"({objects} object{'' if objects == 1 else 's'})")
    return (f"<tr><td>{name_html}</td><td>{row['objects']}</td><td>{row['n']}</td>"
            f"<td>{count_rate(row['stable_without'], row['n'])}</td>"
            f"<td>{count_rate(row['stable_with'], row['n'])}</td><td>{held_cell}</td></tr>")


def per_class_html(summary):
    per_class = summary.get("per_class")
    if not isinstance(per_class, dict):
        return "<p>This summary has no per-class counts (written before they existed).</p>"
    held = held_out_block(summary)
    rows = []
    for name in [c for c in CLASSES if c in per_class]:
        row = per_class[name]
        held_row = (held or {}).get("per_class", {}).get(name)
        rows.append(class_row(html.escape(name), row, held_row))
    totals = {k: sum(per_class[c][k] for c in per_class)
              for k in ("objects", "n", "stable_without", "stable_with")}
    rows.append(class_row("<b>total</b>", totals, (held or {}).get("total")))
    note = "" if held else (
        "<p>No held-out training objects in this summary: "
        f"{html.escape(str((summary.get('held_out_training') or {}).get('absent', 'not computed')))}.</p>")
    return ("<table><tr><th>class</th><th>test objects</th><th>trials</th>"
            "<th>stable without corrections</th><th>stable with corrections</th>"
            "<th>held-out training objects: planned grasps stable/n</th></tr>" + "".join(rows) +
            "</table>" + note + exploration_html(summary))


def exploration_html(summary):
    by_class = summary.get("exploration_by_class")
    if not isinstance(by_class, dict) or "absent" in by_class or not by_class:
        return ""
    rows = "".join(f"<tr><td>{html.escape(name)}</td><td>{row['objects']}</td><td>{row['grasps']}</td>"
                   f"<td>{count_rate(row['stable'], row['grasps'])}</td></tr>"
                   for name, row in ((c, by_class[c]) for c in CLASSES if c in by_class))
    return ("<p>Exploration grasps on the training objects (random candidates, lifted at once):</p>"
            "<table><tr><th>class</th><th>training objects</th><th>grasps tried</th>"
            "<th>lifted and held</th></tr>" + rows + "</table>")


def per_object_html(summary):
    per_object = summary.get("per_object")
    if not isinstance(per_object, dict):
        return ""
    rows = []
    for object_id, row in sorted(per_object.items()):
        rows.append(f"<tr><td>{html.escape(object_id)}</td><td>{html.escape(row['class'])}</td>"
                    f"<td>test</td><td>{row['n']}</td>"
                    f"<td>{count_rate(row['stable_without'], row['n'])}</td>"
                    f"<td>{count_rate(row['stable_with'], row['n'])}</td></tr>")
    held = held_out_block(summary)
    for object_id, row in sorted((held or {}).get("per_object", {}).items()):
        rows.append(f"<tr><td>{html.escape(object_id)}</td><td>{html.escape(row['class'])}</td>"
                    f"<td>held-out training</td><td>{row['n']}</td>"
                    f"<td>{count_rate(row['stable'], row['n'])}</td><td>&ndash;</td></tr>")
    return ("<table class=small><tr><th>object</th><th>class</th><th>set</th>"
            "<th>trials (held out: planned grasps)</th><th>stable without corrections</th>"
            "<th>stable with corrections</th></tr>" + "".join(rows) + "</table>")


# What each method row is called in the report (records/method_row.h); a row without a label here
# is shown by its name.
ROW_LABELS = {"with": "method", "random": "random action", "naive": "naive predictor",
              "oracle": "oracle", "replan": "re-plan on lost contact",
              "paper+replan": "method + re-plan", "test_lift": "test lift, regrasp to the wrist's centre of mass",
              "test_lift_halfway": "test lift, regrasp halfway (Feng et al.)",
              "test_lift_random": "test lift, regrasp at random"}


def row_label(name):
    return ROW_LABELS.get(name, name)


def decomposition_rows(decomposition):
    """The method rows of the decomposition, "with" first (the summary's order)."""
    return decomposition.get("rows") or ["with"]
# The failure categories in the anatomy rule's order (grasp_sim/scene/failure_anatomy.h).
CATEGORIES = ("missed", "touched_without_pad", "pushed_away", "turned_out", "slid_out",
              "dropped_in_shake", "no_grasp_planned")


def of(k, n):
    """'k of n (p%)', or 'k' alone when n is 0 or missing."""
    return f"{k}" if not n else f"{k} of {n} ({pct(k / n)})"


def count_or_dash(value):
    return "&ndash;" if value is None else str(value)


def per_row(counts, rows):
    """The counts of `rows` joined by ' / ' (a dash for a row that did not run)."""
    return " / ".join(count_or_dash(counts.get(row)) for row in rows)


def rows_head(rows):
    return " / ".join(html.escape(row_label(row)) for row in rows)


def depths(decomposition):
    return range(1, (decomposition.get("ceiling_depth") or 0) + 1)


def rescuable_cells(block, decomposition):
    rescuable = block.get("rescuable")
    cells = [count_or_dash(None if rescuable is None else rescuable.get(str(d)))
             for d in depths(decomposition)]
    return "".join(f"<td>{c}</td>" for c in cells) or "<td>&ndash;</td>"


def rescuable_heads(decomposition, prefix="rescuable"):
    heads = [f"<th>{prefix} at depth {d}</th>" for d in depths(decomposition)]
    return "".join(heads) or f"<th>{prefix} (no ceiling run)</th>"


def category_names(block):
    names = [c for c in CATEGORIES if c in block["categories"]]
    return names + sorted(c for c in block["categories"] if c not in CATEGORIES)


def decomposition_chain_html(decomposition):
    total = decomposition["total"]
    failures = total["failures"]
    rows = [("counted trials", str(total["trials"]), ""),
            ("stable without corrections", of(total["without_stable"], total["trials"]), ""),
            ("failures without corrections", of(failures, total["trials"]),
             "the failures are what corrections could change"),
            ("flagged by the estimate (predicted unstable)", of(total["flagged"], failures),
             f"recall of the gate {pct(total['gate']['recall'])}"),
            ("stable grasps flagged too (false alarms)", str(total["false_alarms"]),
             f"precision of the gate {pct(total['gate']['precision'])}")]
    rescuable = total.get("rescuable")
    for d in depths(decomposition):
        rows.append((f"rescuable by the action set with at most {d} action{'s' if d > 1 else ''}",
                     of(rescuable[str(d)], failures),
                     "the ceiling: every sequence tried physically from the identical state"))
    if not rescuable:
        rows.append(("rescuable by the action set", "&ndash;", "no ceiling in these trials"))
    method_rows = decomposition_rows(decomposition)
    for row in method_rows:
        rescued = total["rescued"].get(row)
        if rescued is None:
            continue
        rows.append((f"rescued by the {row_label(row)}", of(rescued, failures), ""))
    for row in method_rows:
        broken = total["broken"].get(row)
        if broken is None:
            continue
        rows.append((f"stable grasps the {row_label(row)} broke",
                     of(broken, total["without_stable"]), ""))
    body = "".join(f"<tr><td>{name}</td><td>{value}</td><td>{html.escape(note)}</td></tr>"
                   for name, value, note in rows)
    rates = total["rates"]
    rate_rows = []
    labelled = ([("without", "no corrections")] + [(r, row_label(r)) for r in method_rows]
                + [("ceiling", "action-set ceiling")])
    for row, label in labelled:
        rate = rates.get(row)
        if rate is None:
            continue
        rate_rows.append(f"<tr><td>{html.escape(label)}</td>{cell_counts(rate)}</tr>")
    missing = []
    for row in method_rows[1:]:
        m = (total.get("missing") or {}).get(row)
        if m and m["without_stable"] + m["failures"]:
            missing.append(f"{html.escape(row_label(row))}: {m['without_stable'] + m['failures']}")
    note = (f"<p>Trials a method row has no outcome for (lines without the row, or a simulation "
            f"fault in the row) are left out of it: {', '.join(missing)}.</p>" if missing else "")
    return ("<table><tr><th>step</th><th>count</th><th></th></tr>" + body + "</table>"
            "<p>What each row ends with: stable without corrections, less the stable grasps it "
            "broke, plus the failures it rescued.</p>"
            "<table><tr><th>row</th><th>stable</th><th>unstable</th></tr>" + "".join(rate_rows) +
            "</table>" + note)


def lever_arm_text(lever):
    if not lever or lever.get("median") is None:
        return "&ndash;"
    return f"{1e3 * lever['median']:.0f} / {1e3 * lever['max_abs']:.0f}"


def decomposition_categories_html(decomposition):
    total = decomposition["total"]
    method_rows = decomposition_rows(decomposition)
    rows = []
    for name in category_names(total):
        c = total["by_category"][name]
        rows.append(f"<tr><td>{html.escape(name)}</td><td>{c['failures']}</td><td>{c['flagged']}</td>"
                    f"{rescuable_cells(c, decomposition)}<td>{per_row(c['rescued'], method_rows)}</td>"
                    f"<td>{lever_arm_text(c.get('lever_arm_m'))}</td></tr>")
    return ("<table><tr><th>failure category</th><th>failures</th><th>flagged</th>"
            + rescuable_heads(decomposition) +
            f"<th>rescued: {rows_head(method_rows)}</th>"
            "<th>|lever arm|: median / max [mm]</th></tr>" + "".join(rows) + "</table>")


def decomposition_classes_html(decomposition):
    per_class = decomposition["per_class"]
    method_rows = decomposition_rows(decomposition)
    rows = []
    for name, block in [(c, per_class[c]) for c in CLASSES if c in per_class] + [
            ("<b>total</b>", decomposition["total"])]:
        label = name if name.startswith("<b>") else html.escape(name)
        rows.append(f"<tr><td>{label}</td><td>{block['trials']}</td><td>{block['failures']}</td>"
                    f"<td>{block['flagged']}</td>{rescuable_cells(block, decomposition)}"
                    f"<td>{per_row(block['rescued'], method_rows)}</td>"
                    f"<td>{per_row(block['broken'], method_rows)}</td></tr>")
    return ("<table><tr><th>class</th><th>trials</th><th>failures without</th><th>flagged</th>"
            + rescuable_heads(decomposition) +
            f"<th>rescued: {rows_head(method_rows)}</th><th>broken: {rows_head(method_rows)}</th></tr>"
            + "".join(rows) + "</table>")


def decomposition_html(summary):
    decomposition = summary["decomposition"]
    return ("<p>Corrections can only change a grasp the estimate flags (predicted unstable: the "
            "others are lifted at once in every row). Of the failures without corrections, the "
            "estimate must flag them, the action set must hold a sequence that rescues them (the "
            "ceiling, tried physically from the identical state), and the method must find it; "
            "a flagged grasp that was stable can be broken. The failure categories come from the "
            "simulator's truth (the failure anatomy); the lever arm is gravity's moment arm about "
            "the closing axis at the reading.</p>"
            + decomposition_chain_html(decomposition)
            + "<h3>Failures by category</h3>" + decomposition_categories_html(decomposition)
            + "<h3>Per object class</h3>" + decomposition_classes_html(decomposition))


def snapshot_sheets(summary, run_dir, out_dir):
    """{trial key: path of its sheet relative to out_dir} for the trials whose row names a sheet
    (a path relative to the run folder)."""
    return {t["key"]: os.path.relpath(os.path.join(run_dir, t["sheet"]), out_dir)
            for t in summary["trials"] if t.get("sheet")}


def sheets_html(sheets):
    if not sheets:
        return ""
    items = "".join(
        f"<figure><a href='{html.escape(path)}'><img src='{html.escape(path)}' alt='{html.escape(key)}'>"
        f"</a><figcaption>{html.escape(key)}</figcaption></figure>" for key, path in sorted(sheets.items()))
    return ("<h2>Snapshot sheets</h2><p>Initial grasp, the lift without corrections, each correction "
            "with its action's arrow, the final grasp and the lift with corrections.</p>"
            f"<div class=sheets>{items}</div>")


def sheet_cell(path):
    return f"<td><a href='{html.escape(path)}'>sheet</a></td>" if path else "<td></td>"


def trials_html(trials, sheets):
    rows = []
    for t in trials:
        p = t.get("initial_p")
        rows.append("<tr>" + "".join(f"<td>{html.escape(str(v))}</td>" for v in (
            t["key"], t.get("status", ""), t.get("prototype", ""),
            "" if p is None else f"{p:.3f}", t.get("without", ""), t.get("with", ""),
            t.get("iterations", ""), t.get("stop", ""))) + sheet_cell(sheets.get(t["key"])) + "</tr>")
    return ("<table class=small><tr><th>key</th><th>status</th><th>prototype</th><th>initial p</th>"
            "<th>without</th><th>with</th><th>iterations</th><th>stop</th><th>sheet</th></tr>"
            + "".join(rows) + "</table>")


STYLE = """body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}
table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:4px 8px;text-align:center}
table.small{font-size:80%}.warn{background:#fee;padding:6px;border-left:4px solid #c33}
.ok{background:#efe;padding:6px;border-left:4px solid #3a3}.figs img{max-width:48%;margin:1%}
.sheets img{max-width:100%}figure{margin:1em 0}"""


def report_html(summary, figures, sheets):
    notes = list(summary.get("notes", []))
    if summary.get("stand_ins"):
        notes.insert(0, "The objects are built-in STAND-INS (primitive shapes with the YCB objects' "
                        "sizes and masses), not the YCB scans: " + str(summary.get("objects_source", "")))
    notes = "".join(f"<p class=warn>{html.escape(str(n))}</p>" for n in notes)
    excluded = summary["excluded"]
    reasons = ", ".join(f"{html.escape(k)}: {v}" for k, v in sorted(excluded["by_reason"].items()))
    images = "".join(f"<img src='{name}' alt='{name}'>" for name in figures)
    return f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>Tactile grasp adaption: reproduction report</title>
<link rel="icon" href="data:,">
<style>{STYLE}</style></head><body>
<h1>Estimating tactile data for adaptive grasping: reproduction report</h1>
{notes}
<p>{summary['num_counted']} paired trials on {summary['num_objects']} objects counted;
{excluded['count']} excluded ({reasons or 'none'}). Intervals are {100 * summary['confidence']:.0f}%
two-sided; a grasp is predicted stable when p &gt; {summary['predicted_stable_threshold']}.</p>
<h2>Table 1: with and without corrections</h2>
{table1_html(summary)}
{verdict_html(summary)}
<h2>Adaption (Figs. 5 and 6)</h2>
{adaption_html(summary)}
<h2>Calibration of predicted-stable grasps</h2>
{calibration_html(summary)}
<h2>Calibration on novel objects</h2>
{novel_calibration_html(summary)}
<h2>Method rows per object class</h2>
{methods_html(summary)}
<h2>Baselines (same paired design)</h2>
{baselines_html(summary)}
<h2>Why corrections help or not</h2>
{decomposition_html(summary)}
<h2>Grasp success per object class</h2>
{per_class_html(summary)}
<h2>Grasp success per object</h2>
<p>Test objects, then the held-out training objects, whose row counts the planned grasps of the
experience stage lifted at once (no corrections).</p>
{per_object_html(summary)}
<h2>Figures</h2><div class=figs>{images}</div>
{sheets_html(sheets)}
<h2>Trials</h2>
{trials_html(summary["trials"], sheets)}
</body></html>
"""


def write_run_report(summary_path, out_dir, run_dir, plt):
    """report.html and its figures of one summary into out_dir; the sheets' paths are relative to
    run_dir (default: the summary's folder)."""
    summary = load_summary(summary_path)
    os.makedirs(out_dir, exist_ok=True)
    figures = {"fig4_iterations.png": figure_iterations, "fig5_estimates.png": figure_estimates,
               "fig6_a_b1_b2.png": figure_steps, "calibration.png": figure_calibration,
               "reliability.png": figure_reliability}
    for name, draw in figures.items():
        draw(summary, os.path.join(out_dir, name), plt)
    path = os.path.join(out_dir, "report.html")
    with open(path + ".tmp", "w", encoding="utf-8") as f:
        run_dir = run_dir or os.path.dirname(os.path.abspath(summary_path))
        sheets = snapshot_sheets(summary, run_dir, out_dir)
        f.write(report_html(summary, list(figures), sheets))
    os.replace(path + ".tmp", path)
    return path


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    given = parser.add_mutually_exclusive_group(required=True)
    given.add_argument("--summary", help="summary JSON (grasp summarize)")
    given.add_argument("--sweep", help="sweep JSON (grasp sweep): writes the sweep page")
    parser.add_argument("--out-dir", required=True, help="folder for the HTML page and the PNGs")
    parser.add_argument("--run-dir", help="the run folder the summary's sheet paths are relative "
                        "to (default: the summary's folder)")
    args = parser.parse_args(argv)
    source = args.summary or args.sweep
    try:
        report = sys.modules[__name__]  # the sweep page draws with this module's helpers
        if args.summary:
            load_summary(source)  # bad input is status 2, matplotlib or not
        else:
            sweep_page.load_sweep(source, report)
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            print("make_report: error: matplotlib is not installed (Debian: python3-matplotlib)",
                  file=sys.stderr)
            return 3
        path = (write_run_report(args.summary, args.out_dir, args.run_dir, plt) if args.summary
                else sweep_page.write_sweep_report(args.sweep, args.out_dir, plt, report))
    except InputError as e:
        print(f"make_report: error: {e}", file=sys.stderr)
        return 2
    except (KeyError, TypeError) as e:
        kind = "summary" if args.summary else "sweep"
        print(f"make_report: error: {source}: unexpected {kind} layout ({e!r})", file=sys.stderr)
        return 2
    except LayoutError as e:
        print(f"make_report: error: {e}", file=sys.stderr)
        return 1
    print(f"make_report: wrote {path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
