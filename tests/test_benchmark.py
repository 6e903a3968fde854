"""benchmark.py's table: what it prints for a CPU row and a CUDA row; --parts, the step's parts."""

import re

from helpers import run_script

from humanoid_gym.evaluation.step_profile import ENV_PARTS, OTHER
from humanoid_gym.scripts import benchmark


def _row(card: str, memory_gb: float) -> dict:
    return {"num_envs": 16, "physics": 1000.0, "env_step": 900.0, "env_policy": 800.0, "ppo": 700.0,
            "ppo_iteration_s": 0.5, "memory_gb": memory_gb, "card": card, "device": "cpu", "graph": False}


def test_the_memory_column_says_n_a_on_the_cpu_and_gigabytes_on_a_card():
    cpu = benchmark.table([_row("cpu", float("nan"))], "h1_walking").splitlines()[-1]
    assert cpu.rstrip().endswith("| n/a |") and "nan" not in cpu
    cuda = benchmark.table([_row("NVIDIA H100", 3.25)], "h1_walking").splitlines()[-1]
    assert cuda.rstrip().endswith("| 3.25 |")


def test_parts_splits_the_eager_step_and_the_ppo_iteration(monkeypatch, capsys):
    code, out, err = run_script("benchmark", "--task=h1_reaching", "--num_envs=2", "--device=cpu", "--steps=3",
                                "--parts", monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    rows = dict(re.findall(r"^\| ([a-z /(),]+) \| [0-9.]+ \| ([0-9]+)% \|$", out, re.M))
    # every env part was reached, and the shares are of the whole step
    assert set(ENV_PARTS.values()) | {OTHER, "policy inference"} == set(rows), rows
    assert 95 <= sum(int(v) for v in rows.values()) <= 105
    rollout, update = map(float, re.search(r"= rollout ([0-9.]+) s \+ update ([0-9.]+) s", out).groups())
    assert rollout > 0 and update > 0
    code, _, err = run_script("benchmark", "--task=h1_reaching", "--device=cpu", "--parts", "--method=dreamerv3",
                              monkeypatch=monkeypatch, capsys=capsys)
    assert code == 2 and len(err) == 1 and "--parts profiles PPO" in err[0]
