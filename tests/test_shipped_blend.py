"""The shipped skill files blended in a real task: h1_packagelift (H1's grasping reach, the
variant reaching_wide.pt, and squatting, both shipped) trains, resumes, exports and runs in the
second simulator with them, and its frozen skills act exactly as the shipped files do (their
normalisers included)."""

import os

import pytest
import torch
import yaml

from humanoid_gym.rl.skills import default_skill_file, read_skill
from humanoid_gym.utils.cli import get_args

pytestmark = pytest.mark.slow
FAST = ["--task=h1_packagelift", "--num_envs=4", "--device=cpu"]
SKILLS = {"reaching": "wide", "squatting": None}  # skill: the shipped variant H1's package tasks blend


@pytest.fixture(scope="module")
def lift_run(tmp_path_factory):
    for skill, variant in SKILLS.items():
        if not os.path.isfile(default_skill_file("h1", skill, variant)):
            pytest.skip(f"the shipped h1 {skill} skill ({variant or 'plain'}) is missing")
    from humanoid_gym.scripts.train import EXTRA, train

    patch = pytest.MonkeyPatch()
    patch.setenv("HUMANOID_GYM_LOGS", str(tmp_path_factory.mktemp("lift") / "logs"))
    run = train(get_args(extra=EXTRA, argv=FAST + ["--max_iterations=2"]))
    yield run
    patch.undo()


def test_the_run_holds_the_shipped_skills_frozen_with_their_normalisers(lift_run):
    saved = yaml.safe_load(open(os.path.join(lift_run, "config.yaml")))
    skills = saved["train"]["policy"]["skills"]
    assert list(skills) == list(SKILLS)
    assert skills["reaching"]["clamp"] == [-1.0, 1.0] and skills["squatting"]["clamp"] == [-1.0, 1.0]
    assert skills["reaching"]["variant"] == "wide" and "variant" not in skills["squatting"]
    actor = torch.load(os.path.join(lift_run, "model_1.pt"), weights_only=False)["actor_state_dict"]
    for i, (skill, variant) in enumerate(SKILLS.items()):
        arch, state = read_skill(default_skill_file("h1", skill, variant), skill)
        assert arch["obs_normalization"] and skills[skill]["arch"]["goal_dim"] == arch["goal_dim"]
        normaliser = [k for k in state if "normalizer" in k or "obs_norm" in k]
        assert normaliser, f"the shipped {skill} file keeps its observation normaliser"
        for key, value in state.items():
            torch.testing.assert_close(actor[f"mlp.skills.{i}.{key}"], value)


def test_the_blended_action_is_finite_and_within_the_clip(lift_run):
    from humanoid_gym.run import load_run

    run, env, runner = load_run(get_args(argv=FAST + ["--load_run=-1"]), default_num_envs=4)
    policy = runner.get_inference_policy(device="cpu")
    obs = env.get_observations()
    for _ in range(20):
        with torch.no_grad():
            actions = policy(obs)
        assert actions.shape == (4, 19) and torch.isfinite(actions).all()
        assert actions.abs().max() <= run.env_cfg.normalization.clip_actions
        obs, _, _, _ = env.step(actions)


def test_the_run_resumes_exports_and_runs_in_plain_mujoco(lift_run):
    from humanoid_gym.scripts import play, sim2sim
    from humanoid_gym.scripts.train import EXTRA, train

    resumed = train(get_args(extra=EXTRA, argv=FAST + ["--max_iterations=1", "--resume",
                                                       f"--load_run={os.path.basename(lift_run)}"]))
    assert "model_2.pt" in os.listdir(resumed)
    written = play.play(get_args(argv=FAST + ["--load_run=-1", "--steps=5", "--no_video", "--num_envs=1"],
                                 extra=play.EXTRA))
    assert os.path.isfile(written["onnx"])
    result = sim2sim.sim2sim(get_args(argv=FAST + ["--load_run=-1", "--rollouts=2", "--num_envs=2"],
                                      extra=sim2sim.EXTRA))
    assert result["plain"]["rollouts"] == 2 and result["warp"]["rollouts"] == 2
