"""The paper's Table 1 (evaluation/comparison.py) from evaluation summaries: methods x tasks, success
marked, and the feasibility of each method on each task apart, the paper's P beside the true one."""

from humanoid_gym.evaluation import comparison


def summary(task, method, error, threshold=0.05, tilt=0.1):
    return {"task": task, "method": method, "run": "2026-01-01_00-00-00_" + method, "rollouts": 20, "falls": 0,
            "error_mean": error, "error_std": 0.01, "success_threshold": threshold, "success_rate": 1.0,
            "tilt": tilt, "height": 0.9, "torque": 12.0, "power": 30.0, "power_ref": 40.0, "env_steps": 1_474_560}


ROWS = [("a", summary("h1_farreach", "skillblender", 0.03)), ("b", summary("h1_buttonpress", "skillblender", 0.08, tilt=0.3)),
        ("c", summary("h1_farreach", "ppo", 0.2)), ("d", summary("h1_farreach", "skillblender w/o walking", 0.04))]


def test_markdown_has_methods_as_rows_and_tasks_as_columns():
    lines = comparison.markdown(ROWS).splitlines()
    assert lines[0] == "| method | h1_farreach | h1_buttonpress |"
    assert lines[2] == "| skillblender | 0.030 ± 0.010 ✓ | 0.080 ± 0.010 |"
    assert lines[3] == "| ppo | 0.200 ± 0.010 | – |"
    assert lines[4] == "| skillblender w/o walking | 0.040 ± 0.010 ✓ | – |"


def test_feasibility_is_per_task_with_the_papers_power_beside_the_true_one():
    lines = comparison.markdown(ROWS).splitlines()
    start = lines.index("| method | task | Tilt [rad] | h [m] | τ [N·m] | P paper [W] | P true [W] | env-steps |")
    # skillblender's two tasks keep their own Tilt (0.1 and 0.3), not their mean 0.2; each row its env-steps
    assert lines[start + 2] == "| skillblender | h1_farreach | 0.100 | 0.900 | 12.00 | 40.00 | 30.00 | 1.5M |"
    assert lines[start + 3] == "| skillblender | h1_buttonpress | 0.300 | 0.900 | 12.00 | 40.00 | 30.00 | 1.5M |"
    assert len([line for line in lines[start + 2:] if line.startswith("|")]) == len(ROWS)


def test_csv_and_latex_carry_the_same_cells():
    csv_lines = comparison.csv_text(ROWS).splitlines()
    assert csv_lines[0].startswith("method,task,run,rollouts,falls,error_mean,error_std,success_threshold,success,")
    assert csv_lines[1].startswith("skillblender,h1_farreach,") and ",0.03,0.01,0.05,1," in csv_lines[1]
    tex = comparison.latex(ROWS)
    assert r"method & h1\_farreach & h1\_buttonpress \\" in tex
    assert r"skillblender & 0.030 $\pm$ 0.010 \checkmark & 0.080 $\pm$ 0.010 \\" in tex
    assert r"ppo & 0.200 $\pm$ 0.010 & -- \\" in tex
    assert r"skillblender & h1\_buttonpress & 0.300 & 0.900 & 12.00 & 40.00 & 30.00 & 1.5M \\" in tex


def test_a_second_run_of_the_same_method_and_task_gets_its_own_row():
    rows = ROWS + [("e", summary("h1_farreach", "ppo", 0.1))]
    lines = comparison.markdown(rows).splitlines()
    assert lines[5].startswith("| ppo (2026-01-01_00-00-00_ppo) | 0.100 ± 0.010 |")
