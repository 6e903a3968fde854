"""rl/slim.py: a committed chunk leaves out the optimiser and a blend's frozen skills; a resume, play or
evaluation reads the skills again from their files, and refuses files that are not the ones it trained with."""

import os
import shutil

import pytest
import torch
from test_task_train_play import stand_in_skill

from humanoid_gym.rl.slim import DROPPED, FROZEN_PREFIX, LEARNING_RATE, frozen_digest, slim_checkpoint
from humanoid_gym.utils.cli import get_args
from humanoid_gym.utils.errors import UserError

FAST = ["--task=h1_buttonpress", "--num_envs=4", "--device=cpu"]


def test_the_digest_sees_every_frozen_value_and_nothing_else():
    state = {f"{FROZEN_PREFIX}0.mlp.0.weight": torch.zeros(3, 2), f"{FROZEN_PREFIX}0.normalizer.count": torch.tensor(7),
             "mlp.high_level.0.weight": torch.ones(2)}
    before = frozen_digest(state)
    assert frozen_digest({**state, "mlp.high_level.0.weight": torch.zeros(2)}) == before
    changed = dict(state)
    changed[f"{FROZEN_PREFIX}0.mlp.0.weight"] = torch.zeros(3, 2).index_fill(0, torch.tensor([1]), 1e-7)
    assert frozen_digest(changed) != before
    assert frozen_digest({**state, f"{FROZEN_PREFIX}0.normalizer.count": torch.tensor(8)}) != before


def test_a_plain_ppo_checkpoint_keeps_its_actor():
    saved = {"actor_state_dict": {"mlp.0.weight": torch.ones(2)}, "optimizer_state_dict": {"state": {}}, "iter": 3}
    slim = slim_checkpoint(saved)
    assert set(slim) == {"actor_state_dict", "iter"} and torch.equal(slim["actor_state_dict"]["mlp.0.weight"], torch.ones(2))


@pytest.fixture()
def blend_run(tmp_path, monkeypatch):
    import humanoid_gym.rl.slim as slim_module
    from humanoid_gym.scripts.train import EXTRA, train

    # the skills as the project ships them (resources/checkpoints/), here of a tree of the test's own
    monkeypatch.setattr(slim_module, "RESOURCES_DIR", str(tmp_path / "resources"))
    monkeypatch.setenv("HUMANOID_GYM_LOGS", str(tmp_path / "logs"))
    monkeypatch.setenv("HUMANOID_GYM_SKILLS", str(tmp_path / "resources" / "checkpoints"))
    stand_in_skill("walking", 3, tmp_path / "resources" / "checkpoints" / "h1" / "walking.pt")
    stand_in_skill("reaching", 6, tmp_path / "resources" / "checkpoints" / "h1" / "reaching.pt")
    run = train(get_args(argv=FAST + ["--max_iterations=1"], extra=EXTRA))
    return run, tmp_path / "resources" / "checkpoints"


def test_a_slim_blend_chunk_resumes_with_the_skills_of_its_files(blend_run):
    from humanoid_gym.scripts.train import EXTRA, train
    from lab.slim_chunk import slim

    run, tmp = blend_run
    checkpoint = os.path.join(run, "model_0.pt")
    full = torch.load(checkpoint, weights_only=False)["actor_state_dict"]
    before, after = slim(checkpoint)
    slimmed = torch.load(checkpoint, weights_only=False)
    assert after < before and DROPPED in slimmed
    assert not any(k.startswith(FROZEN_PREFIX) for k in slimmed["actor_state_dict"])
    assert any(k.startswith(FROZEN_PREFIX) for k in full)
    resumed = train(get_args(argv=FAST + ["--max_iterations=1", "--resume", f"--load_run={os.path.basename(run)}"],
                             extra=EXTRA))
    again = torch.load(os.path.join(resumed, "model_1.pt"), weights_only=False)["actor_state_dict"]
    frozen = [k for k in full if k.startswith(FROZEN_PREFIX)]
    assert all(torch.equal(full[k], again[k]) for k in frozen)  # the skills it trained with, read from the files
    # a skill shipped again since: the resume refuses, in one line, before training anything
    shutil.move(str(tmp / "h1" / "reaching.pt"), str(tmp / "reaching_before.pt"))
    stand_in_skill("reaching", 6, tmp / "h1" / "reaching.pt")
    with pytest.raises(UserError, match="not the ones it trained with"):
        train(get_args(argv=FAST + ["--max_iterations=1", "--resume", f"--load_run={os.path.basename(run)}",
                                    "--checkpoint=0"], extra=EXTRA))
    # a chunk whose skills are not the files' keeps its own copy: nothing it needs is left out
    kept = os.path.join(resumed, "model_1.pt")
    slim(kept)
    assert DROPPED not in torch.load(kept, weights_only=False)
    assert all(torch.equal(full[k], torch.load(kept, weights_only=False)["actor_state_dict"][k]) for k in frozen)


def test_a_slim_chunk_resumes_at_the_learning_rate_its_run_had_adapted_to(run_copy):
    """The adaptive schedule's learning rate outlives the optimiser state: a resume starts Adam
    afresh there, not at the config's (whose first fresh-moment updates threw trained policies off)."""
    from humanoid_gym.run import resolve
    from lab.slim_chunk import slim

    checkpoint = os.path.join(run_copy, "model_0.pt")
    saved = torch.load(checkpoint, weights_only=False)
    adapted = saved["optimizer_state_dict"]["param_groups"][0]["lr"] * 0.37  # as a long run leaves it
    saved["optimizer_state_dict"]["param_groups"][0]["lr"] = adapted
    torch.save(saved, checkpoint)
    slim(checkpoint)
    assert torch.load(checkpoint, weights_only=False)[LEARNING_RATE] == pytest.approx(adapted)
    run = resolve(get_args(argv=["--task=h1_walking", "--device=cpu", "--num_envs=2", "--resume",
                                 f"--load_run={os.path.basename(run_copy)}", "--checkpoint=0"]))
    runner = run.make_runner(run.make_env())
    assert runner.alg.learning_rate == pytest.approx(adapted)
    assert all(g["lr"] == pytest.approx(adapted) for g in runner.alg.optimizer.param_groups)
    assert adapted != pytest.approx(run.train_cfg.algorithm.learning_rate)


def test_a_chunk_slimmed_before_the_rate_was_kept_takes_it_from_its_events(tmp_path):
    from torch.utils.tensorboard import SummaryWriter

    from lab.slim_chunk import slim

    writer = SummaryWriter(str(tmp_path))
    for step, rate in ((5, 1e-3), (9, 2e-4), (12, 7e-5)):  # 12 comes after the checkpoint's iteration
        writer.add_scalar("Loss/learning_rate", rate, step)
    writer.close()
    torch.save({"actor_state_dict": {"mlp.0.weight": torch.ones(2)}, "iter": 10}, tmp_path / "model_10.pt")
    slim(str(tmp_path / "model_10.pt"))
    assert torch.load(tmp_path / "model_10.pt", weights_only=False)[LEARNING_RATE] == pytest.approx(2e-4)


def test_a_chunk_on_skills_the_project_does_not_ship_keeps_them(blend_run, monkeypatch):
    """A provisional skill (HUMANOID_GYM_SKILLS elsewhere, as FootballShoot's stepping on the GPU) is no
    file of the tree: the committed chunk keeps its copy, even where the files are equal."""
    from lab.slim_chunk import slim

    run, shipped = blend_run
    elsewhere = shipped.parent.parent / "provisional"
    shutil.copytree(shipped, elsewhere)
    monkeypatch.setenv("HUMANOID_GYM_SKILLS", str(elsewhere))
    checkpoint = os.path.join(run, "model_0.pt")
    slim(checkpoint)
    kept = torch.load(checkpoint, weights_only=False)
    assert DROPPED not in kept and any(k.startswith(FROZEN_PREFIX) for k in kept["actor_state_dict"])
