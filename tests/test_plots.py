"""utils/plots.py promises the figures of a rollout: a foot's lift is its height above its own lowest
point in the rollout, summarised as its maximum and the share of steps it is more than 2 cm up; the
foot trace and the per-joint blend weights are written as PNG files (folders made as needed); the
recorder keeps one env's weights of every policy call without changing the actions, and plots the
first steps of them; without matplotlib the plots are one UserError. (scripts/plot.py's training
curves: test_plot.py.)"""

import sys

import numpy as np
import pytest
import torch

from humanoid_gym.utils import plots
from humanoid_gym.utils.errors import UserError

PNG = b"\x89PNG\r\n\x1a\n"


def _png_size(path) -> tuple[int, int]:
    with open(path, "rb") as f:
        head = f.read(24)
    assert head[:8] == PNG, head[:8]
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")  # IHDR width, height


def _trace():
    """20 steps: the left foot (site 5 cm above its sole) swings 6 cm up over steps 5-9, 3 of them
    above 2 cm; the right foot stands on a 25 cm step and jitters by +-5 mm."""
    left = np.full(20, 0.05)
    left[5:10] += [0.01, 0.03, 0.06, 0.03, 0.01]
    right = 0.30 + 0.005 * np.where(np.arange(20) % 2, 1.0, -1.0)
    return np.stack([left, right], axis=1)


def test_each_foot_lifts_from_its_own_lowest_point():
    heights = _trace()
    lift = plots.foot_lifts(heights)
    np.testing.assert_allclose(lift.min(axis=0), [0.0, 0.0])
    np.testing.assert_allclose(lift[7], [0.06, 0.01])  # the swing's top; the right foot's jitter
    np.testing.assert_allclose(np.diff(lift, axis=0), np.diff(heights, axis=0))  # only shifted


def test_the_foot_lift_summary_gives_the_known_maxima_and_shares():
    summary = plots.foot_lift_summary(_trace())
    assert summary == ("left foot max 6.0 cm, up > 2 cm 15% of steps, "
                       "right foot max 1.0 cm, up > 2 cm 0% of steps")


def test_the_foot_trace_is_a_png_in_a_folder_made_for_it(tmp_path):
    pytest.importorskip("matplotlib")
    path = tmp_path / "new" / "feet.png"
    heights = _trace()
    written = plots.plot_foot_trace(heights, np.abs(heights - 0.1), 0.02, "h1_stepping", str(path))
    assert written == str(path)
    width, height = _png_size(path)
    assert width > 0 and height > 0


def test_the_blend_weights_are_a_png_with_a_heat_map_per_skill(tmp_path):
    pytest.importorskip("matplotlib")
    joints = [f"joint_{i}_joint" for i in range(6)]
    sizes = {}
    for k in (1, 3):
        w = torch.softmax(torch.randn(40, k, len(joints), generator=torch.Generator().manual_seed(k)), dim=1)
        path = tmp_path / "out" / f"w{k}.png"
        assert plots.plot_blend_weights(w, [f"skill{i}" for i in range(k)], joints, 0.02, str(path)) == str(path)
        sizes[k] = _png_size(path)
    assert sizes[3][1] > sizes[1][1]  # three heat maps stacked: a taller figure


class _Blended(torch.nn.Module):
    """A policy as BlendActorCritic looks from outside: fresh weights (n, K, d) after each call."""

    skill_names = ["walking", "reaching"]

    def __init__(self):
        super().__init__()
        self.blend_weights, self.calls, self.resets = None, 0, []

    def forward(self, obs):
        self.calls += 1
        self.blend_weights = torch.full((3, 2, 4), float(self.calls)) + torch.arange(3.0)[:, None, None]
        return 2 * obs

    def reset(self, dones=None):
        self.resets.append(dones)


def test_the_recorder_keeps_one_envs_weights_and_plots_the_first_steps(tmp_path, monkeypatch):
    assert plots.BlendWeightRecorder.applies(_Blended())
    assert not plots.BlendWeightRecorder.applies(torch.nn.Linear(2, 2))  # not a blended policy
    policy = _Blended()
    recorder = plots.BlendWeightRecorder(policy, env=1)
    obs = torch.randn(3, 5)
    for _ in range(4):
        torch.testing.assert_close(recorder(obs), 2 * obs)  # the actions pass through unchanged
    dones = torch.tensor([True, False, False])
    recorder.reset(dones)
    assert policy.resets == [dones]
    # env 1's weights (call number + 1) of each call, each its own tensor
    assert [float(w[0, 0]) for w in recorder.weights] == [2.0, 3.0, 4.0, 5.0]
    seen = {}
    monkeypatch.setattr(plots, "plot_blend_weights",
                        lambda w, skills, joints, dt, path: seen.update(w=w, skills=skills) or path)
    recorder.save(["a", "b", "c", "d"], 0.02, str(tmp_path / "w.png"), steps=2)
    assert seen["skills"] == policy.skill_names and seen["w"].shape == (2, 2, 4)
    torch.testing.assert_close(seen["w"], torch.stack(recorder.weights[:2]))


def test_without_matplotlib_the_plots_are_one_user_error(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # `import matplotlib` raises ImportError
    with pytest.raises(UserError, match="the plots need matplotlib"):
        plots.plot_foot_trace(_trace(), _trace(), 0.02, "t", str(tmp_path / "f.png"))
    assert not (tmp_path / "f.png").exists()
