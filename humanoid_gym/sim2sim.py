"""Sim-to-sim: a trained policy, exported to ONNX, driving its env in plain MuJoCo (MuJoCo's C engine
on the CPU) at physics settings that differ from training.

Nothing of the robot's logic is written twice: the env is the training env, built from the run's
config with `sim.backend = "mujoco"` (sim/plain.py answers it as MuJoCo Warp does), so observation,
action processing, termination, goals and Error are the env's own code on the other simulator's
state, and evaluation.run_rollouts scores both simulators' rollouts. The policy runs in
onnxruntime, the deployment path, not in torch.
"""

from __future__ import annotations

import copy

import numpy as np
import torch

from humanoid_gym.envs.base.base_config import BaseConfig, to_dict, update_from_dict
from humanoid_gym.utils.errors import UserError


class Sim2SimCfg(BaseConfig):
    class sim:
        backend = "mujoco"
        # training runs 5 ms, 10 Newton iterations, pyramidal cones; the check changes all three:
        # the reference's 1 ms step, elliptic friction cones, a solver run closer to convergence
        dt = 0.001
        integrator = "implicitfast"
        cone = "elliptic"
        iterations = 50
        ls_iterations = 50


def plain_mujoco_cfg(env_cfg, check: Sim2SimCfg):
    """A copy of the run's env config for plain MuJoCo: the check's physics, at the same policy step
    (decimation recomputed), everything else as the run was evaluated."""
    if list(env_cfg.vision.groups):
        raise UserError(f"sim2sim runs state-based policies; this run observes {list(env_cfg.vision.groups)}, "
                        "which the head camera renders with MuJoCo Warp only")
    policy_dt = env_cfg.sim.dt * env_cfg.control.decimation
    substeps = policy_dt / check.sim.dt if check.sim.dt > 0 else 0.5
    if substeps < 1 or abs(substeps - round(substeps)) > 1e-6:
        raise UserError(f"--dt={check.sim.dt} must divide the policy step of {policy_dt * 1000:g} ms")
    cfg = copy.deepcopy(env_cfg)
    update_from_dict(cfg, {"sim": to_dict(check.sim), "control": {"decimation": round(substeps)}})
    return cfg


class OnnxPolicy:
    """obs (TensorDict) -> actions through onnxruntime, one row at a time (the export's batch is 1).

    A recurrent export (DreamerV3's, rl/dreamer.py) also takes `is_first` and its states, which
    come back as `<name>_out` and are fed in again at the next step; `reset(dones)` starts those
    worlds' next episode."""

    STATE_INPUTS = ("recurrent_state", "stochastic_state", "prev_action")

    def __init__(self, path: str, groups: list[str] | tuple[str, ...] = ("policy",)) -> None:
        """`groups`: the actor's 1-D observation groups, concatenated in this order as the export's input
        (a blend whose walking skill takes the gait clock reads ["policy", "gait_clock"])."""
        import onnxruntime  # an extra (setup.py: onnx), needed only here

        self.groups = list(groups)

        self.session = onnxruntime.InferenceSession(path, providers=["CPUExecutionProvider"])
        inputs = {i.name: i for i in self.session.get_inputs()}
        self.input_name = next(iter(inputs))
        self.states = {name: int(inputs[name].shape[-1]) for name in self.STATE_INPUTS if name in inputs}
        self.memory: list[dict] | None = None  # per world: is_first and the states

    def __call__(self, obs) -> torch.Tensor:
        rows = torch.cat([obs[g] for g in self.groups], dim=1).cpu().numpy()
        if not self.states:
            actions = [self.session.run(None, {self.input_name: row[None]})[0] for row in rows]
            return torch.from_numpy(np.concatenate(actions))
        if self.memory is None or len(self.memory) != len(rows):
            self.memory = [self._fresh() for _ in rows]
        actions = []
        for row, memory in zip(rows, self.memory):
            out = self.session.run(None, {self.input_name: row[None], **memory})
            memory.update(zip(self.states, out[1:]))
            memory["prev_action"], memory["is_first"] = out[0], np.zeros(1, np.float32)
            actions.append(out[0])
        return torch.from_numpy(np.concatenate(actions))

    def _fresh(self) -> dict:
        return {"is_first": np.ones(1, np.float32), **{k: np.zeros((1, n), np.float32) for k, n in self.states.items()}}

    def reset(self, dones=None) -> None:
        if self.memory is None:  # nothing stepped yet
            return
        for i, done in enumerate(dones.tolist() if dones is not None else [True] * len(self.memory)):
            if done:
                self.memory[i] = self._fresh()
