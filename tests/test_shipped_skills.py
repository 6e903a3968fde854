"""The trained skills shipped in resources/checkpoints/<robot>/ still do what they were trained for,
run for a few seconds in their own env on the CPU: a change that breaks a skill turns this red.

A skill that is not shipped yet is skipped, naming the command that makes it; `HUMANOID_GYM_SKILLS`
points the test at another folder of skill files (an untrained stand-in must fail it).
"""

import os
from types import SimpleNamespace

import pytest
import torch

from humanoid_gym.rl.skill_files import skill_key
from humanoid_gym.rl.skills import default_skill_file

NUM_ENVS, SECONDS = 4, 3.0
ROBOTS = ("h1", "g1", "h1_2")
VARIANTS = {"h1": {"reaching": ("wide",)}}  # shipped variants of a robot's skill


def shipped(skills, slow=()):
    """pytest params (robot, skill, variant) for every robot's `skills` and their variants; the
    `slow` skills marked slow."""
    return [pytest.param(robot, skill, variant, marks=[pytest.mark.slow] if skill in slow else [],
                         id=f"{robot}-{skill_key(skill, variant)}")
            for robot in ROBOTS for skill in skills for variant in (None, *VARIANTS.get(robot, {}).get(skill, ()))]


def skill_env(skill: str, variant: str | None = None, robot: str = "h1"):
    """(env, frozen skill) for `robot`'s `skill` (or its shipped `variant`) in its own task,
    evaluation settings (no noise, pushes or friction randomisation)."""
    path, task = default_skill_file(robot, skill, variant), f"{robot}_{skill_key(skill, variant)}"
    if not os.path.isfile(path):
        pytest.skip(f"no shipped {skill_key(skill, variant)} skill ({path}): train it with "
                    f"`train.py --task={task}` and write it with `export_skill.py --task={task}`")
    from humanoid_gym.run import skill_file_in_its_env

    built, env, _, frozen = skill_file_in_its_env(path, SimpleNamespace(num_envs=NUM_ENVS, device="cpu", seed=1), "strict")
    assert built == task  # the file names the task that trained it (older files: <robot>_<skill>)
    return env, frozen


def run(env, skill, seconds=SECONDS, each_step=None):
    """Steps the env with the skill; returns whether any env ended an episode early (a fall)."""
    obs = env.get_observations()
    fell = torch.zeros(env.num_envs, dtype=torch.bool)
    with torch.no_grad():
        for _ in range(int(seconds / env.dt)):
            obs, _, dones, extras = env.step(skill(obs["policy"]))
            fell |= dones.bool() & ~extras["time_outs"].bool()
            if each_step is not None:
                each_step()
    return fell


# measured, not hidden (strict: it turns red once the skill meets it, and the mark must go)
SHORT_OF = {("h1", "sideways", "rough"): "the shipped H1 walking makes 0.23 m/s of a 0.5 m/s sideways command on "
                                         "the rough tiles (flat and G1 pass): its next training stretch is due",
            ("h1_2", "forward", "rough"): "the shipped H1-2 walking (57.2M env-steps) makes 0.66 m/s of 1 m/s in "
                                          "its first 3 s: its next training stretch is due"}


def _short_of(*case):
    return [pytest.mark.xfail(strict=True, reason=SHORT_OF[case])] if case in SHORT_OF else []


@pytest.mark.parametrize("robot", [pytest.param(r, marks=_short_of(r, "forward", "rough")) for r in ROBOTS])
def test_walking_follows_a_forward_command_without_falling(robot):
    env, skill = skill_env("walking", robot=robot)
    start = env.root_pos[:, :2].clone()
    velocities = []
    fell = run(env, skill, each_step=lambda: velocities.append(env.base_lin_vel[:, 0].clone()))
    assert not fell.any()
    forward = torch.stack(velocities[len(velocities) // 3 :]).mean()  # after the first second
    assert 0.7 < forward < 1.3, f"mean forward speed {forward:.2f} m/s at a 1 m/s command"
    assert (env.root_pos[:, :2] - start).norm(dim=1).min() > 1.5


COMMANDS = {"sideways": ((0.0, 0.5, 0.0), "v_y"), "turning": ((0.0, 0.0, 0.5), "yaw rate")}


@pytest.mark.slow
@pytest.mark.parametrize("robot, command, terrain", [pytest.param(r, c, t, id=f"{r}-{c}-{t}", marks=_short_of(r, c, t))
                                                     for r in ROBOTS for c in sorted(COMMANDS) for t in ("flat", "rough")])
def test_walking_goes_where_it_is_told(robot, command, terrain):
    """Sideways at 0.5 m/s and turning at 0.5 rad/s, on flat ground and the evaluation's rough tiles:
    the body-frame velocity (the free joint's state) follows the command after the first second."""
    from humanoid_gym.run import skill_file_in_its_env

    path = default_skill_file(robot, "walking")
    if not os.path.isfile(path):
        pytest.skip(f"no shipped {robot} walking skill ({path})")
    (vx, vy, yaw), what = COMMANDS[command]
    _, env, _, skill = skill_file_in_its_env(path, SimpleNamespace(num_envs=NUM_ENVS, device="cpu", seed=1), "strict",
                                             terrain, [vx, vy, yaw])
    measured = []
    fell = run(env, skill, each_step=lambda: measured.append(
        env.base_lin_vel[:, 1].clone() if what == "v_y" else env.base_ang_vel[:, 2].clone()))
    assert not fell.any()
    mean = torch.stack(measured[len(measured) // 3:]).mean()
    target = vy if what == "v_y" else yaw
    assert 0.5 * target < mean < 1.5 * target, f"{robot} {command} on {terrain}: mean {what} {mean:.2f} at {target}"


ERRORS = {"reaching": "wrist_error", "squatting": "height_error", "stepping": "foot_error"}


@pytest.mark.parametrize("robot, skill, variant", shipped(ERRORS))
def test_a_goal_skill_closes_on_its_goal(robot, skill, variant):
    env, policy = skill_env(skill, variant, robot)
    error = ERRORS[skill]
    interval = env.goal_interval  # one goal per interval: compare its start with its end
    first = getattr(env, error)().abs().reshape(env.num_envs, -1).mean(dim=1).clone()
    fell = run(env, policy, seconds=(interval - 2) * env.dt)
    last = getattr(env, error)().abs().reshape(env.num_envs, -1).mean(dim=1)
    assert not fell.any()
    # halved (the wide reach: cut by 30 %, its shell's targets start as near as 0.05 m), or already
    # inside the threshold where a goal happened to start close
    shrink = 0.7 if variant == "wide" else 0.5
    assert ((last < shrink * first) | (last < 0.02)).all(), f"{skill}: error {first.tolist()} -> {last.tolist()}"
    assert last.mean() < 0.05


@pytest.mark.parametrize("robot, skill, variant", shipped(("reaching", "squatting", "walking"), slow=("walking",)))
def test_the_readme_command_evaluates_a_shipped_skill_file(robot, skill, variant, monkeypatch, capsys):
    """`evaluate.py --skill=<file>`, as the README's Results give it, on a few rollouts; a variant's
    file in its own task's env (h1_reaching_wide), which the file records."""
    from helpers import run_script

    path = default_skill_file(robot, skill, variant)
    if not os.path.isfile(path):
        pytest.skip(f"no shipped {skill_key(skill, variant)} skill ({path})")
    code, out, err = run_script("evaluate", f"--skill={path}", "--device=cpu", "--rollouts=4", "--num_envs=2",
                                monkeypatch=monkeypatch, capsys=capsys)
    assert code == 0, err
    row = next(line for line in out.splitlines() if line.startswith(f"| {robot}_{skill_key(skill, variant)} "))
    error = float(row.split("|")[3].split("±")[0])
    assert error < {"walking": 0.2}.get(skill, 0.05), row  # walking's threshold is in m/s


def test_a_skill_file_of_a_task_not_registered_here_is_one_error_line(tmp_path, monkeypatch, capsys):
    """A file whose run trained an --import'ed task: evaluate.py names that task, without a traceback."""
    from helpers import run_script

    path = default_skill_file("h1", "reaching")
    if not os.path.isfile(path):
        pytest.skip(f"no shipped reaching skill ({path})")
    record = torch.load(path, map_location="cpu", weights_only=False)
    record["task"] = "h1_reaching_elsewhere"
    torch.save(record, tmp_path / "reaching.pt")
    code, out, err = run_script("evaluate", f"--skill={tmp_path / 'reaching.pt'}", "--device=cpu",
                                monkeypatch=monkeypatch, capsys=capsys)
    assert code != 0 and len(err) == 1 and "h1_reaching_elsewhere" in err[0] and "not registered" in err[0], err
