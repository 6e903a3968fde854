"""The tables of evaluations: markdown, csv and LaTeX of metrics rows (one row per run and protocol),
the per-rollout csv, and the files evaluate.py and sim2sim.py write."""

from __future__ import annotations

import csv
import io
import math
import os

from humanoid_gym.evaluation.rollouts import STEP_QUANTITIES, Rollout

# idle: the Error of an untouched object or a held pose (the env's idle_error()), the level a
# trained policy must leave; – where the env has none
HEADERS = ("run", "protocol", "Error", "success", "falls", "Tilt [rad]", "h [m]", "τ [N·m]", "P [W]", "P_ref [W]", "idle")
LATEX_HEADERS = ("run", "protocol", "Error", "success", "falls", r"Tilt [rad]", r"$h$ [m]", r"$\tau$ [N$\cdot$m]",
                 r"$P$ [W]", r"$P_\mathrm{ref}$ [W]", "idle")
CSV_FIELDS = ("run", "protocol", "rollouts", "falls", "diverged", "falls_in_error", "error_mean", "error_std",
              "success_rate", "success_threshold", "mean_success", "tilt", "height", "torque", "power", "power_ref", "steps",
              "env_steps", "error_sem", "idle_error")


def env_steps_text(n: int | None) -> str:
    """8.3M, 192, or – where the checkpoint did not record them."""
    if not n:
        return "–"
    return f"{n / 1e6:.1f}M" if n >= 100_000 else f"{n:,}"


def _num(x: float, digits: int) -> str:
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{digits}f}"


def error_cell(s: dict, pm: str) -> str:
    """Error mean ± std of a summary, as every table writes it (`pm`: "±" or LaTeX's)."""
    return f"{_num(s['error_mean'], 3)} {pm} {_num(s['error_std'], 3)}"


def markdown_grid(header: list[str], rows: list[list[str]]) -> str:
    """A markdown table, the first column left-aligned and the others right-aligned."""
    lines = ["| " + " | ".join(header) + " |", "|---|" + "---:|" * (len(header) - 1)]
    return "\n".join(lines + ["| " + " | ".join(row) + " |" for row in rows]) + "\n"


def latex_tabular(header: list[str], body: list[str]) -> list[str]:
    """The lines of a booktabs tabular: `header` cells and `body` lines, both already escaped."""
    return [r"\begin{tabular}{l" + "r" * (len(header) - 1) + "}", r"\toprule", " & ".join(header) + r" \\",
            r"\midrule", *body, r"\bottomrule", r"\end{tabular}"]


def falls_cell(s: dict) -> str:
    """e.g. "3/20", or "3/20 (1 diverged)" where the simulator reset worlds as bad."""
    diverged = s.get("diverged", 0)  # (summaries written before it was counted have none)
    return f"{s['falls']}/{s['rollouts']}" + (f" ({diverged} diverged)" if diverged else "")


def _cells(label: str, s: dict, pm: str) -> list[str]:
    success = "–" if math.isnan(s["success_rate"]) else f"{100 * s['success_rate']:.0f}%"
    return [
        label,
        s.get("protocol") or "–",
        error_cell(s, pm),
        success,
        falls_cell(s),
        _num(s["tilt"], 3),
        _num(s["height"], 3),
        _num(s["torque"], 2),
        _num(s["power"], 2),
        _num(s["power_ref"], 2),
        "–" if s.get("idle_error") is None else _num(s["idle_error"], 3),
    ]


STEP_ERRORS_HEADER = "per step |Δ|"


def _step_errors_cell(s: dict, pm: str) -> str:
    """e.g. "v_x 0.123 ± 0.050, v_y 0.041 ± 0.030" (the reference logger's per-step means)."""
    return ", ".join(f"{name} {_num(m, 3)} {pm} {_num(sd, 3)}" for name, (m, sd) in s.get("step_errors", {}).items()) or "–"


def _with_step_errors(rows, header: list[str], cells: list[list[str]], pm: str, title: str):
    """The table's header and cells, with a last column of per-step errors where any row has them."""
    if any(s.get("step_errors") for _, s in rows):
        header = header + [title]
        cells = [c + [_step_errors_cell(s, pm)] for c, (_, s) in zip(cells, rows)]
    return header, cells


def markdown_table(rows: list[tuple[str, dict]]) -> str:
    return markdown_grid(*_with_step_errors(rows, list(HEADERS), [_cells(label, s, "±") for label, s in rows], "±",
                                            STEP_ERRORS_HEADER))


def latex_table(rows: list[tuple[str, dict]]) -> str:
    def esc(text: str) -> str:
        return text.replace("\\", r"\textbackslash{}").replace("_", r"\_").replace("%", r"\%").replace("&", r"\&")

    header, cells = _with_step_errors(rows, list(LATEX_HEADERS), [_cells(label, s, r"$\pm$") for label, s in rows],
                                      r"$\pm$", r"per step $|\Delta|$")
    body = []
    for row in cells:
        # cells after the label hold $\pm$: their backslashes stay
        row = [esc(row[0])] + [c.replace("_", r"\_").replace("%", r"\%").replace("–", "--") for c in row[1:]]
        body.append(" & ".join(row) + r" \\")
    return "\n".join(latex_tabular(header, body)) + "\n"


def csv_table(rows: list[tuple[str, dict]]) -> str:
    names = sorted({name for _, s in rows for name in s.get("step_errors", {})})
    extra = [f"step_error_{n}_{stat}" for n in names for stat in ("mean", "std")]
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=[*CSV_FIELDS, *extra], extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    for label, s in rows:
        per_step = {f"step_error_{n}_{stat}": v for n, (m, sd) in s.get("step_errors", {}).items()
                    for stat, v in (("mean", m), ("std", sd))}
        writer.writerow({"run": label, **s, **per_step})
    return out.getvalue()


def rollouts_csv(rollouts: list[Rollout]) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(("env", "end_step", "error", "fell", "steps", *(f"mean_{k}" for k in STEP_QUANTITIES)))
    for r in rollouts:
        writer.writerow((r.env, r.end_step, r.error, int(r.fell), r.steps, *(r.sums[k] / max(r.steps, 1) for k in STEP_QUANTITIES)))
    return out.getvalue()


def write_tables(out_dir: str, name: str, rows) -> None:
    """`rows` of (label, rollouts.summarize(...)) as <name>.md, .csv and .tex in `out_dir`."""
    os.makedirs(out_dir, exist_ok=True)
    for ext, text in (("md", markdown_table(rows)), ("csv", csv_table(rows)), ("tex", latex_table(rows))):
        with open(os.path.join(out_dir, f"{name}.{ext}"), "w") as f:
            f.write(text)
