"""The printed forms of an evaluation: the terminal table, the worst cases, and the
README's Markdown table (both policies side by side with the papers' figures).

Why it is its own module: the command only dispatches; how a summary reads is decided
here, once, and the README's table is this module's output pasted, never typed.
"""

from __future__ import annotations

PAPER = {"paper_overall": 0.8923, "dist": 0.8610, "cartesian": 0.9227,
         "dtw_overall": 2.639, "dtw_dist": 3.060, "dtw_cartesian": 2.210}
"""ExTraCT's reported numbers (65,261 LaTTe samples, speed removed)."""
LATTE = {"paper_overall": 0.7337, "dist": 0.5348, "cartesian": 0.9264}
"""LaTTe's numbers under the same evaluation, as the ExTraCT paper reports them."""
ROWS = ("dist", "cartesian", "paper_overall", "speed", "overall", "novel")
LABELS = {"dist": "dist", "cartesian": "cartesian", "speed": "speed", "paper_overall": "paper (d+c)",
          "novel": "novel text", "overall": "overall"}
MARKDOWN_LABELS = {
    "dist": "object distance", "cartesian": "cartesian", "paper_overall": "paper overall (dist + cartesian)",
    "speed": "speed (ours; the paper left it out)", "overall": "overall",
    "novel": "novel text (not a template phrase)",
}


def _pct(x: float | None) -> str:
    return "-" if x is None else f"{100 * x:.1f}%"


def _num(x: float | None, digits: int = 3) -> str:
    return "-" if x is None else f"{x:.{digits}f}"


def format_table(summary: dict, report) -> str:
    """The terminal table of one run, with the notes a reader needs to trust it."""
    cols = ("n", "judged", "accuracy", "size", "match", "asked", "DTW", "DTW copy", "DTW best w")
    widths = (7, 7, 9, 6, 7, 7, 7, 9, 11)
    head = f"{'group':<13}" + "".join(f"{c:>{w}}" for c, w in zip(cols, widths, strict=True))
    lines = [head, "-" * len(head)]
    for key in ROWS:
        g = summary[key]
        cells = (str(g["n"]), str(g["n_judged"]), _pct(g["accuracy"]), _num(g["size_ratio"], 2),
                 _pct(g["match_accuracy"]), _pct(g["clarification_rate"]), _num(g["dtw"]),
                 _num(g["dtw_input"]), _num(g.get("dtw_best_w")))
        lines.append(f"{LABELS[key]:<13}" + "".join(f"{c:>{w}}" for c, w in zip(cells, widths, strict=True)))
    lines.append("accuracy: our change has the ground truth's sign on its dominant component; "
                 "size: median ours / ground truth where right")
    cart = summary["cartesian"]
    if cart.get("dtw_wrong_axis") is not None and cart["dtw"] is not None:
        if abs(cart["dtw"] - cart["dtw_wrong_axis"]) < 1e-9:
            verdict = "nothing to check: no cartesian change was applied"
        else:
            verdict = "ok" if cart["dtw"] < cart["dtw_wrong_axis"] else "AXIS SWAPPED?"
        lines.append(f"axis check: cartesian DTW {cart['dtw']:.3f} vs same shift on a wrong axis "
                     f"{cart['dtw_wrong_axis']:.3f} ({verdict})")
    overall = summary["overall"]
    for reason, count in sorted(overall["unjudged"].items()):
        lines.append(f"not judged: {count} samples, {reason}")
    if overall.get("robot_feasible_rate") is not None:
        lines.append(f"robot {report.robot}: {_pct(overall['robot_feasible_rate'])} of applied results executable "
                     f"(a refused one keeps the input)")
    lines.append(
        f"paper (ExTraCT, 65,261 LaTTe samples, its own judge): overall {100 * PAPER['paper_overall']:.2f}%, "
        f"dist {100 * PAPER['dist']:.2f}%, cartesian {100 * PAPER['cartesian']:.2f}%, "
        f"DTW {PAPER['dtw_overall']:.3f} / {PAPER['dtw_dist']:.3f} / {PAPER['dtw_cartesian']:.3f}"
    )
    rate = overall["n"] / report.seconds if report.seconds > 0 else float("inf")
    lines.append(f"{overall['n']} samples in {report.seconds:.1f} s ({rate:.0f} samples/s)")
    return "\n".join(lines)


def format_worst(rows) -> str:
    if not rows:
        return "worst cases: none (every judged sample correct)"
    lines = ["worst cases (utterance | expected | got | confidence, DTW to ground truth | "
             "ground truth's change vs ours):"]
    for r in rows:
        got = ", ".join(r.got) if r.got else f"asked ({r.reason})"
        conf = "-" if r.confidence is None else f"{r.confidence:.2f}"
        dtw = "-" if r.dtw is None else f"{r.dtw:.3f}"
        if r.component is not None:
            change = f"{r.component} {r.truth_change:+.3f} vs {r.our_change:+.3f}"
        else:
            change = f"not judged: {r.unjudged}"
        lines.append(f"  #{r.index} {r.utterance!r} | {', '.join(r.expected) or '?'} | {got} | {conf}, {dtw} | {change}")
    return "\n".join(lines)


def markdown_table(ours: dict, embedding: dict, regressions: dict) -> str:
    """The README's table: per group our accuracy (with judged n and size ratio), the
    embedding-only policy's, the papers' (their data, their judge), and DTW figures;
    then the counts behind it."""
    head = ("| | n | judged | accuracy (ours) | size ratio | accuracy, embedding-only policy | "
            "ExTraCT paper | LaTTe (paper) | DTW to GT (ours) | DTW, copy input | DTW, best w (cartesian) |")
    lines = [head, "|" + "---|" * 11]
    for key in ROWS:
        g, e = ours[key], embedding[key]
        paper = f"{100 * PAPER[key]:.2f}%" if key in PAPER else "-"
        latte = f"{100 * LATTE[key]:.2f}%" if key in LATTE else "-"
        best_w = _num(g.get("dtw_best_w")) if key == "cartesian" else "-"
        lines.append(
            f"| {MARKDOWN_LABELS[key]} | {g['n']} | {g['n_judged']} | **{_pct(g['accuracy'])}** | "
            f"{_num(g['size_ratio'], 2)} | {_pct(e['accuracy'])} | {paper} | {latte} | {_num(g['dtw'])} | "
            f"{_num(g['dtw_input'])} | {best_w} |"
        )
    o, eo = ours["overall"], embedding["overall"]
    unjudged = "; ".join(f"{count} ({reason})" for reason, count in sorted(o["unjudged"].items())) or "none"
    lines.append("")
    lines.append(
        f"Feature-matching accuracy (against the generator's labels) {_pct(o['match_accuracy'])} ours, "
        f"{_pct(eo['match_accuracy'])} embedding-only; clarification rate {_pct(o['clarification_rate'])} ours, "
        f"{_pct(eo['clarification_rate'])} embedding-only. Not judged: {unjudged}. Against the "
        f"embedding-only decision the direction-word policy fixes {regressions['fixed']} samples and breaks "
        f"{regressions['regressed']}."
    )
    return "\n".join(lines)
