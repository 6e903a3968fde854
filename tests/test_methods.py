"""train.py --method / --skills (rl/methods.py): each method trains 2 iterations of h1_buttonpress on
stand-in skills, records itself in config.yaml and the run folder name, and its run reloads, plays
and exports; bad choices are one clear line."""

import os

import pytest
import torch
import yaml
from test_task_train_play import stand_in_skill

from humanoid_gym.rl.methods import METHODS, MCPCfg, apply_method, method_label, register_method
from humanoid_gym.utils.cli import get_args
from humanoid_gym.utils.errors import UserError

pytestmark = pytest.mark.slow  # end-to-end: in .ci/run's full suite, not the quick default

FAST = ["--task=h1_buttonpress", "--num_envs=4", "--device=cpu"]
RUNS = {  # name -> train.py flags
    "ppo": ["--method=ppo"],
    "hb": ["--method=hb"],
    "sequential": ["--method=sequential"],
    "mcp": ["--method=mcp"],
    "no_softmax": ["--method=no_softmax"],
    "skillblender_wo_walking": ["--skills=reaching"],
}
ACTORS = {"ppo": "MLPModel", "hb": "HBActorCritic", "sequential": "SequentialActorCritic",
          "mcp": "MCPActorCritic", "no_softmax": "NoSoftmaxActorCritic", "skillblender_wo_walking": "BlendActorCritic"}


@pytest.fixture(scope="module")
def method_runs(tmp_path_factory):
    """{tag: run folder} of 2-iteration runs of every method, trained on the shipped-skill path."""
    import humanoid_gym.envs  # noqa: F401
    from humanoid_gym.scripts.train import EXTRA, train

    tmp = tmp_path_factory.mktemp("methods")
    patch = pytest.MonkeyPatch()
    patch.setenv("HUMANOID_GYM_LOGS", str(tmp / "logs"))
    patch.setenv("HUMANOID_GYM_SKILLS", str(tmp / "skills"))
    stand_in_skill("walking", 3, tmp / "skills" / "h1" / "walking.pt")
    stand_in_skill("reaching", 6, tmp / "skills" / "h1" / "reaching.pt")
    runs = {tag: train(get_args(argv=FAST + flags + ["--max_iterations=2"], extra=EXTRA)) for tag, flags in RUNS.items()}
    yield runs
    patch.undo()


@pytest.mark.parametrize("tag", list(RUNS))
def test_each_method_trains_records_itself_reloads_plays_and_exports(method_runs, tag):
    from humanoid_gym.run import load_run
    from humanoid_gym.scripts.play import EXTRA, play

    run = method_runs[tag]
    # no FarReach PPO run in these logs: hb's low level falls back to the reaching skill, and says so
    assert os.path.basename(run).endswith("_" + ("hb_reaching_fallback" if tag == "hb" else tag))
    saved = yaml.safe_load(open(os.path.join(run, "config.yaml")))
    method = saved["train"]["method"]
    assert method["name"] == tag.split("_wo_")[0]
    assert saved["train"]["policy"]["actor_class_name"].endswith(ACTORS[tag])
    skills = saved["train"]["policy"]["skills"]
    expected_skills = {"ppo": [], "hb": ["reaching"], "skillblender_wo_walking": ["reaching"]}.get(tag, ["walking", "reaching"])
    assert list(skills) == expected_skills
    assert method["without"] == (["walking"] if tag == "skillblender_wo_walking" else [])
    first = torch.load(os.path.join(run, "model_0.pt"), weights_only=False)["actor_state_dict"]
    last = torch.load(os.path.join(run, "model_1.pt"), weights_only=False)["actor_state_dict"]
    trained = [k for k in first if ".skills." not in k and not torch.equal(first[k], last[k])]
    assert trained, "nothing learned"
    assert all(torch.equal(first[k], last[k]) for k in first if ".skills." in k)  # frozen

    args = FAST + [f"--load_run={os.path.basename(run)}", "--steps=2", "--no_video", "--num_envs=1"]
    written = play(get_args(argv=args, extra=EXTRA))
    assert os.path.isfile(written["onnx"])
    rebuilt, env, runner = load_run(get_args(argv=FAST + [f"--load_run={os.path.basename(run)}"]), default_num_envs=2)
    assert rebuilt.train_cfg.method.name == method["name"]
    obs = env.get_observations()
    with torch.no_grad():
        # the export is the deterministic policy: compare with the actor in eval mode (in training
        # mode sequential draws its pick with Gumbel noise)
        torch.testing.assert_close(torch.jit.load(written["jit"])(obs["policy"]), runner.alg.get_policy().eval()(obs),
                                   rtol=1e-5, atol=1e-5)


def test_runs_of_several_methods_make_the_papers_table(method_runs, tmp_path):
    from humanoid_gym.scripts.evaluate import EXTRA, evaluate

    names = ",".join(f"h1_buttonpress:{os.path.basename(method_runs[t])}" for t in ("ppo", "mcp"))
    rows = evaluate(get_args(argv=["--runs=" + names, "--rollouts=2", "--num_envs=2", "--device=cpu",
                                   f"--out={tmp_path}"], extra=EXTRA))
    assert [s["method"] for _, s in rows] == ["ppo", "mcp"]
    table = open(tmp_path / "comparison.md").read().splitlines()
    assert table[0] == "| method | h1_buttonpress |"
    assert table[2].startswith("| ppo | ") and table[3].startswith("| mcp | ")
    assert "| method | task | Tilt [rad] | h [m] | τ [N·m] | P paper [W] | P true [W] | env-steps |" in table
    assert any(line.startswith("| ppo | h1_buttonpress |") and line.endswith("| 192 |") for line in table)  # 2 x 4 x 24
    assert {"comparison.csv", "comparison.tex"} <= set(os.listdir(tmp_path))


def _cfg(task="h1_buttonpress"):
    import copy

    from humanoid_gym.registry import task_registry

    return copy.deepcopy(task_registry.train_cfgs[task])


def test_hb_low_level_is_the_robots_farreach_ppo_run_with_its_whole_goal_range(logs_root):
    from humanoid_gym.envs.base.base_config import to_dict
    from humanoid_gym.registry import task_registry
    from humanoid_gym.rl.methods import run_tag
    from humanoid_gym.utils import runs

    cfg = _cfg()
    apply_method(cfg, "h1_buttonpress", "hb")
    assert cfg.method.low_level_source == "reaching_fallback" and run_tag(cfg) == "hb_reaching_fallback"
    assert cfg.policy.skills["reaching"]["clamp"] == [-1.0, 1.0] and "run" not in cfg.policy.skills["reaching"]
    # an ended FarReach PPO run of this robot (and a newer one that never ended, and a g1 one)
    for robot, name, ended in (("h1", "2026-01-01_00-00-00_ppo", True), ("h1", "2026-01-02_00-00-00_ppo", False),
                               ("g1", "2026-01-03_00-00-00_ppo", True)):
        run = runs.new_run_dir(f"{robot}_farreach", name.split("_", 2)[2])
        os.rename(run, os.path.join(os.path.dirname(run), name))
        run = os.path.join(os.path.dirname(run), name)
        runs.save_config(run, f"{robot}_farreach", to_dict(task_registry.get_cfgs(f"{robot}_farreach")[0]), {})
        open(os.path.join(run, "model_10.pt"), "wb").close()
        if ended:
            runs.mark_ended(run, "completed")
    cfg = _cfg()
    apply_method(cfg, "h1_buttonpress", "hb")
    assert cfg.policy.skills["reaching"] == {"run": "h1_farreach/2026-01-01_00-00-00_ppo", "clamp": [-2.5, 2.5]}
    assert cfg.method.low_level_source == "farreach_ppo" and run_tag(cfg) == "hb"


def test_bad_method_choices_are_one_clear_line():
    with pytest.raises(UserError, match="unknown method 'mpc'; known methods: skillblender, ppo, hb, sequential, mcp, no_softmax"):
        apply_method(_cfg(), "h1_buttonpress", "mpc")
    with pytest.raises(UserError, match="hb is not defined for farreach"):
        apply_method(_cfg("h1_farreach"), "h1_farreach", "hb")
    with pytest.raises(UserError, match="task 'h1_walking' is a skill.*--method=ppo or dreamerv3"):
        apply_method(_cfg("h1_walking"), "h1_walking", "mcp")
    with pytest.raises(UserError, match="task 'h1_buttonpress' has no skill 'squatting'; its skills: walking, reaching"):
        apply_method(_cfg(), "h1_buttonpress", "skillblender", ["squatting"])
    with pytest.raises(UserError, match="--skills applies to the methods that compose skills .*not 'ppo'"):
        apply_method(_cfg(), "h1_buttonpress", "ppo", ["walking"])


def test_method_configs_subclass_and_ablations_are_labelled():
    cfg = _cfg()
    apply_method(cfg, "h1_buttonpress", "sequential", ["reaching"])
    assert list(cfg.policy.skills) == ["reaching"] and method_label(cfg) == "sequential w/o walking"
    cfg = _cfg("h1_packagelift")  # reaching + squatting: hb gets the task's reaching clamp
    apply_method(cfg, "h1_packagelift", "hb")
    assert list(cfg.policy.skills) == ["reaching"]
    assert cfg.policy.skills["reaching"]["clamp"] == _cfg("h1_packagelift").policy.skills["reaching"]["clamp"]

    class NarrowMCPCfg(MCPCfg):
        class options(MCPCfg.options):
            skill_std = 0.2

    original = METHODS["mcp"]
    try:
        register_method(NarrowMCPCfg)
        cfg = _cfg()
        apply_method(cfg, "h1_buttonpress", "mcp")
        assert cfg.method.options.skill_std == 0.2 and cfg.method.options.max_std == 1.0
    finally:
        register_method(original)


def test_resume_continues_with_the_method_the_run_trained(method_runs):
    from humanoid_gym.scripts.train import EXTRA, train

    mcp = os.path.basename(method_runs["mcp"])
    run = train(get_args(argv=FAST + ["--resume", f"--load_run={mcp}", "--max_iterations=1"], extra=EXTRA))
    assert os.path.basename(run).endswith("_mcp")
    assert yaml.safe_load(open(os.path.join(run, "config.yaml")))["train"]["method"]["name"] == "mcp"
    assert "model_2.pt" in os.listdir(run)


def test_a_ppo_farreach_run_stands_in_as_hbs_low_level_with_its_learned_std(method_runs, tmp_path):
    """The paper's HB low level is the PPO FarReach policy: a farreach run has reaching's
    observation contract, so it loads as the reaching skill; its learned std travels along."""
    from rsl_rl.models import MLPModel
    from tensordict import TensorDict

    from humanoid_gym.rl.skills import proprio_dim, read_action_std, resolve_skills, write_skill_file

    logs = os.environ["HUMANOID_GYM_LOGS"]
    obs = TensorDict({"policy": torch.randn(4, 6 + proprio_dim(19))}, batch_size=[4])
    dist = {"class_name": "GaussianDistribution", "init_std": 0.7, "std_type": "scalar"}
    model = MLPModel(obs, {"actor": ["policy"]}, "actor", 19, hidden_dims=[16], obs_normalization=True,
                     distribution_cfg=dist)
    run = os.path.join(logs, "h1_farreach", "2026-01-01_00-00-00_ppo")
    os.makedirs(run)
    torch.save({"actor_state_dict": model.state_dict(), "iter": 0}, os.path.join(run, "model_0.pt"))
    config = {"task": "h1_farreach", "env": {"asset": {"name": "h1"}},
              "train": {"policy": {"actor_class_name": "MLPModel", "activation": "elu", "actor_obs_normalization": True}}}
    with open(os.path.join(run, "config.yaml"), "w") as f:
        yaml.safe_dump(config, f)
    entries = resolve_skills({"reaching": {"run": "h1_farreach/2026-01-01_00-00-00_ppo", "clamp": [-0.5, 0.5]}}, "h1", 19)
    assert entries["reaching"]["arch"]["goal_dim"] == 6
    torch.testing.assert_close(read_action_std(entries["reaching"]["weights"]), torch.full((19,), 0.7))
    out = write_skill_file(run, out=str(tmp_path / "reaching.pt"), skill="reaching")
    torch.testing.assert_close(read_action_std(out), torch.full((19,), 0.7))
