"""The paper's Table 1: methods as rows, tasks as columns (Error mean ± std, ✓ when the mean Error
is under the task's success threshold, the paper's success criterion), and below it the feasibility
of every method on every task (Tilt, h, τ, the paper's P = mean |q̇| · mean |τ| and the true mean
joint power |τ · q̇|), each task apart: an average over tasks would mix a squat with a walk. Built
from evaluation/rollouts.py summaries, each tagged with its `task` and `method` (scripts/evaluate.py).
"""

from __future__ import annotations

import csv
import io
import math

from humanoid_gym.evaluation.tables import _num, env_steps_text, error_cell, latex_tabular, markdown_grid

FEASIBILITY = (("tilt", "Tilt [rad]", r"Tilt [rad]", 3), ("height", "h [m]", r"$h$ [m]", 3),
               ("torque", "τ [N·m]", r"$\tau$ [N$\cdot$m]", 2),
               ("power_ref", "P paper [W]", r"$P_\mathrm{paper}$ [W]", 2),  # mean |q̇| · mean |τ|, as the paper's
               ("power", "P true [W]", r"$P$ [W]", 2))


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


def _table(rows, pm: str, mark: str) -> list[list[str]]:
    methods, tasks, cells = _grid(rows)
    out = [["method", *tasks]]
    for m in methods:
        line = [m]
        for t in tasks:
            s = cells.get((m, t))
            if s is None:
                line.append("–")
                continue
            line.append(error_cell(s, pm) + (mark if succeeded(s) else ""))
        out.append(line)
    return out


def _feasibility_table(rows, headers) -> list[list[str]]:
    """One line per (method, task), as Table 1's rows and columns order them."""
    methods, tasks, cells = _grid(rows)
    out = [["method", "task", *headers, "env-steps"]]
    for m in methods:
        for t in tasks:
            if (m, t) in cells:
                s = cells[(m, t)]
                out.append([m, t, *(_num(s[key], digits) for key, _, _, digits in FEASIBILITY),
                            env_steps_text(s.get("env_steps"))])
    return out


def markdown(rows: list[tuple[str, dict]]) -> str:
    table = _table(rows, "±", " ✓")
    feasibility = _feasibility_table(rows, [h for _, h, _, _ in FEASIBILITY])
    return (markdown_grid(table[0], table[1:]) + "\n✓: mean Error below the task's success threshold\n\n"
            + markdown_grid(feasibility[0], feasibility[1:])
            + "\nP paper: mean |q̇| · mean |τ| (the paper's); P true: mean |τ · q̇| per joint\n")


def latex(rows: list[tuple[str, dict]]) -> str:
    def esc(text: str) -> str:
        return text.replace("_", r"\_").replace("%", r"\%").replace("&", r"\&").replace("–", "--")

    table = _table(rows, r"$\pm$", r" \checkmark")
    body = [" & ".join(esc(c) for c in line) + r" \\" for line in table[1:]]
    feasibility = _feasibility_table(rows, [h for _, _, h, _ in FEASIBILITY])
    head = [esc(c) for c in feasibility[0][:2]] + feasibility[0][2:]
    feasibility_body = [" & ".join(esc(c) for c in line) + r" \\" for line in feasibility[1:]]
    return "\n".join([r"% \checkmark needs \usepackage{amssymb}", *latex_tabular([esc(c) for c in table[0]], body), "",
                      *latex_tabular(head, feasibility_body)]) + "\n"


def csv_text(rows: list[tuple[str, dict]]) -> str:
    """One line per (method, task): the numbers, unformatted."""
    methods, tasks, cells = _grid(rows)
    out = io.StringIO()
    fields = ("method", "task", "run", "rollouts", "falls", "error_mean", "error_std", "success_threshold",
              "success", "success_rate", "tilt", "height", "torque", "power", "power_ref", "env_steps")
    writer = csv.DictWriter(out, fieldnames=fields, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    for m in methods:
        for t in tasks:
            if (m, t) in cells:
                s = cells[(m, t)]
                writer.writerow({**s, "method": m, "task": t, "success": int(succeeded(s))})
    return out.getvalue()
