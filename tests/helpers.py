"""What several test modules share that is not a fixture."""

import importlib
import sys


def run_script(name, *argv, monkeypatch, capsys):
    """(exit status, stdout, non-blank stderr lines) of scripts/<name>.py's main(), run in this
    process as the command line would run it (run_main: one error line, exit status)."""
    module = importlib.import_module(f"humanoid_gym.scripts.{name}")
    from humanoid_gym.utils.cli import run_main

    monkeypatch.setattr(sys, "argv", [f"{name}.py", *argv])
    capsys.readouterr()
    try:
        run_main(module.main)
        code = 0
    except SystemExit as e:
        code = e.code
    out, err = capsys.readouterr()
    return code, out, [line for line in err.splitlines() if line.strip()]


def catalog_robots() -> list[str]:
    """The robots of the catalog's entries (envs/catalog.py), the order they come in: tests run for each."""
    from humanoid_gym.envs.catalog import CATALOG

    return list(dict.fromkeys(e.robot.name for e in CATALOG if e.robot is not None))


ROBOTS = catalog_robots()


def interrupt_after(argv: list[str], prefix: str, timeout: float, sig=None, **popen) -> tuple[int, str]:
    """Run `argv`, send SIGINT (or `sig`) once a line of its output starts with `prefix` (Ctrl-C at
    that point), and return (exit status, the output after that line)."""
    import signal
    import subprocess

    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **popen)
    try:
        for line in proc.stdout:
            if line.startswith(prefix):
                break
        proc.send_signal(signal.SIGINT if sig is None else sig)
        out, _ = proc.communicate(timeout=timeout)
    finally:
        if proc.poll() is None:
            proc.kill()
    return proc.returncode, out


def one_error(result, *expected):
    """A run_script result that is one `error:` line with exit status 2, containing each of `expected`."""
    code, _, err = result
    assert code == 2, err
    assert len(err) == 1 and err[0].startswith("error: "), err
    for text in expected:
        assert text in err[0], err[0]
    return err[0]


def edit_saved(run, path, value):
    """Set the dotted `path` of a run folder's config.yaml to `value` (a hand edit)."""
    import os

    import yaml

    config = os.path.join(run, "config.yaml")
    saved = yaml.safe_load(open(config))
    group = saved
    for key in path.split(".")[:-1]:
        group = group[key]
    group[path.split(".")[-1]] = value
    yaml.safe_dump(saved, open(config, "w"), sort_keys=False)


def assert_gradients_skip_the_frozen_skills(actor, obs, batch: int, num_actions: int) -> set[str]:
    """Backpropagate a loss through the actor's sampled output (PPO's train mode): every parameter of
    a frozen skill (`.skills.` in its name) gets no gradient and needs none, every other one a nonzero
    gradient. Returns the trainable parts' names (the first name under `mlp.`, else the name)."""
    import torch

    actor.train()  # PPO's train mode must not unfreeze the skills
    assert all(not s.training for s in actor.mlp.skills)
    actor(obs, stochastic_output=True)
    (-actor.get_output_log_prob(torch.zeros(batch, num_actions)).mean() + actor.output_mean.pow(2).sum()).backward()
    learned = set()
    for name, p in actor.named_parameters():
        if ".skills." in name:
            assert not p.requires_grad and p.grad is None, name
        else:
            assert p.grad is not None and p.grad.abs().sum() > 0, name
            learned.add(name.split(".")[1] if name.startswith("mlp.") else name)
    return learned
