"""The paper's Table 1: methods as rows, tasks as columns (Error mean ± std, ✓ when the mean Error
is under the task's success threshold, the paper's success criterion), then the feasibility columns
(Tilt, h, τ, P) averaged over the method's tasks. Built from utils/metrics.py summaries, each
tagged with its `task` and `method` (scripts/evaluate.py).
"""

from __future__ import annotations

import csv
import io
import math

from humanoid_gym.utils.metrics import _num, error_cell, latex_tabular, markdown_grid

FEASIBILITY = (("tilt", "Tilt [rad]", r"Tilt [rad]", 3), ("height", "h [m]", r"$h$ [m]", 3),
               ("torque", "τ [N·m]", r"$\tau$ [N$\cdot$m]", 2), ("power", "P [W]", r"$P$ [W]", 2))


def _grid(rows: list[tuple[str, dict]]):
    """(methods, tasks, cells {(method, task): summary}); a second run of the same method and task
    gets its own row, named after its run folder."""
    methods, tasks, cells = [], [], {}
    for _, s in rows:
        method = s["method"]
        if (method, s["task"]) in cells:
            method = f"{method} ({s.get('run', len(methods))})"
        if method not in methods:
            methods.append(method)
        if s["task"] not in tasks:
            tasks.append(s["task"])
        cells[(method, s["task"])] = s
    return methods, tasks, cells


def succeeded(s: dict) -> bool:
    threshold, error = s.get("success_threshold"), s["error_mean"]
    return threshold is not None and not math.isnan(error) and error < threshold


def _feasibility(summaries: list[dict], key: str) -> float:
    values = [s[key] for s in summaries if not math.isnan(s[key])]
    return sum(values) / len(values) if values else math.nan


def _table(rows, pm: str, mark: str, headers) -> list[list[str]]:
    methods, tasks, cells = _grid(rows)
    out = [["method", *tasks, *headers]]
    for m in methods:
        line = [m]
        for t in tasks:
            s = cells.get((m, t))
            if s is None:
                line.append("–")
                continue
            line.append(error_cell(s, pm) + (mark if succeeded(s) else ""))
        mine = [s for (mm, _), s in cells.items() if mm == m]
        line += [_num(_feasibility(mine, key), digits) for key, _, _, digits in FEASIBILITY]
        out.append(line)
    return out


def markdown(rows: list[tuple[str, dict]]) -> str:
    table = _table(rows, "±", " ✓", [h for _, h, _, _ in FEASIBILITY])
    return markdown_grid(table[0], table[1:]) + "\n✓: mean Error below the task's success threshold\n"


def latex(rows: list[tuple[str, dict]]) -> str:
    def esc(text: str) -> str:
        return text.replace("_", r"\_").replace("%", r"\%").replace("&", r"\&").replace("–", "--")

    table = _table(rows, r"$\pm$", r" \checkmark", [h for _, _, h, _ in FEASIBILITY])
    head = [esc(c) for c in table[0][: len(table[0]) - len(FEASIBILITY)]] + table[0][len(table[0]) - len(FEASIBILITY):]
    body = [" & ".join(esc(c) for c in line) + r" \\" for line in table[1:]]
    return "\n".join([r"% \checkmark needs \usepackage{amssymb}", *latex_tabular(head, body)]) + "\n"


def csv_text(rows: list[tuple[str, dict]]) -> str:
    """One line per (method, task): the numbers, unformatted."""
    methods, tasks, cells = _grid(rows)
    out = io.StringIO()
    fields = ("method", "task", "run", "rollouts", "falls", "error_mean", "error_std", "success_threshold",
              "success", "success_rate", "tilt", "height", "torque", "power", "power_ref")
    writer = csv.DictWriter(out, fieldnames=fields, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    for m in methods:
        for t in tasks:
            if (m, t) in cells:
                s = cells[(m, t)]
                writer.writerow({**s, "method": m, "task": t, "success": int(succeeded(s))})
    return out.getvalue()
