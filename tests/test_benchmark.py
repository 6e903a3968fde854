"""benchmark.py's table: what it prints for a CPU row and a CUDA row."""

from humanoid_gym.scripts import benchmark


def _row(card: str, memory_gb: float) -> dict:
    return {"num_envs": 16, "physics": 1000.0, "env_step": 900.0, "env_policy": 800.0, "ppo": 700.0,
            "ppo_iteration_s": 0.5, "memory_gb": memory_gb, "card": card, "device": "cpu", "graph": False}


def test_the_memory_column_says_n_a_on_the_cpu_and_gigabytes_on_a_card():
    cpu = benchmark.table([_row("cpu", float("nan"))], "h1_walking").splitlines()[-1]
    assert cpu.rstrip().endswith("| n/a |") and "nan" not in cpu
    cuda = benchmark.table([_row("NVIDIA H100", 3.25)], "h1_walking").splitlines()[-1]
    assert cuda.rstrip().endswith("| 3.25 |")
