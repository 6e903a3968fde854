"""TaskEnv: the robot-agnostic base of the eight SkillBench tasks, and BoxTaskEnv for the four box tasks.

A task adds its objects to the MjSpec (`_add_scene_objects`), resets them per world
(`_reset_objects`, masked and vectorised), draws its goal (`_reset_goals`), and exposes
- `_goal_obs()`: relative vectors (current − target) in the robot's heading frame, first in the
  policy observation, so a blended skill's observation is [subgoal | proprio];
- the paper's one or two reward terms, exp(−k·mean|Δ|) kernels as the reference code;
- `evaluation_error()` (the paper's Error, §11.2) and `rollout_boundary()` for scripts/evaluate.py.

Objects live in the same worlds as the robot: their free joints come after the robot's in qpos/qvel
and are found by joint name once. Every env has its own world, so object positions are plain world
coordinates with the robot starting at the origin, facing +x.
"""

from __future__ import annotations

import torch

from humanoid_gym.envs.base.legged_robot import LeggedRobot
from humanoid_gym.envs.base.reward_terms import kernel
from humanoid_gym.envs.tasks.task_env_config import BoxTaskCfg, TaskCfg, TaskCfgPPO  # noqa: F401 (also their address before the split)
from humanoid_gym.sim import objects
from humanoid_gym.utils.math import yaw_quat


def uniform(lo_hi, n: int, device) -> torch.Tensor:
    lo, hi = lo_hi
    return lo + (hi - lo) * torch.rand(n, device=device)


class TaskEnv(LeggedRobot):
    cfg: TaskCfg

    # =============================================================================== scene
    # the tasks' objects, written into the MjSpec by sim/objects.py
    add_fixed_box = staticmethod(objects.add_fixed_box)
    add_free_body = staticmethod(objects.add_free_body)

    def _free_joint(self, name: str) -> tuple[int, int]:
        """(qpos address, dof address) of the free joint of object `name`."""
        joint = self.sim.mj_model.joint(f"{name}_free")
        return int(joint.qposadr[0]), int(joint.dofadr[0])

    def _hinge(self, name: str) -> tuple[int, int]:
        joint = self.sim.mj_model.joint(name)
        return int(joint.qposadr[0]), int(joint.dofadr[0])

    def _spawn_points(self, x_range, y_range, z: float) -> torch.Tensor:
        """(n, 3) object positions: x and y uniform in their ranges, at height z."""
        n, dev = self.num_envs, self.device
        return torch.stack((uniform(x_range, n, dev), uniform(y_range, n, dev), torch.full((n,), z, device=dev)), 1)

    def _write_free_object(self, mask: torch.Tensor, qadr: int, dadr: int, pos: torch.Tensor, quat: torch.Tensor) -> None:
        """Place an object in the masked worlds, at rest."""
        s, m = self.sim, mask[:, None]
        s.qpos[:, qadr : qadr + 3] = torch.where(m, pos, s.qpos[:, qadr : qadr + 3])
        s.qpos[:, qadr + 3 : qadr + 7] = torch.where(m, quat, s.qpos[:, qadr + 3 : qadr + 7])
        s.qvel[:, dadr : dadr + 6] = torch.where(m, 0.0, s.qvel[:, dadr : dadr + 6])

    # ===================================================================== randomisation
    def _randomize_model(self) -> None:
        changed = self._randomize_objects()
        super()._randomize_model()
        if changed and not self.cfg.domain_rand.randomize_base_mass:
            self.sim.set_const()  # the parent recomputes constants only when it changed a mass

    def _randomize_objects(self) -> bool:
        """Per-world object masses etc., drawn once at creation; True if a mass changed."""
        return False

    def set_object_mass(self, body: int, mass: torch.Tensor) -> None:
        """Per-world masses (num_envs,) of a uniform object, its inertia scaled with them (the model's
        inertia is that of its nominal mass; a 0.1 kg package kept a 1 kg one's)."""
        nominal_mass = float(self.sim.mj_model.body_mass[body])
        nominal = torch.as_tensor(self.sim.mj_model.body_inertia[body], dtype=torch.float, device=self.device)
        self.sim.body_mass[:, body] = mass
        self.sim.body_inertia[:, body] = nominal * (mass / nominal_mass)[:, None]

    # ====================================================================== evaluation
    def evaluation_error(self) -> torch.Tensor:
        """(num_envs,) the task's Error (§11.2) in the current state."""
        raise NotImplementedError

    # the idle level is the Error of doing nothing (evaluation/evaluator.Evaluator.idle_error): the
    # robot holding its default pose for the whole rollout, every object untouched
    idle_by_doing_nothing = True

    # rollout_boundary(): LeggedRobot's, the last step of an episode (the next one times out)

    def success(self) -> torch.Tensor:
        return self.evaluation_error() < self.cfg.evaluation.success_threshold


def box_pos(s, cfg) -> torch.Tensor:
    """exp(-4 * mean|box_pos - box_goal|) over rewards.box_axes (kernel): box to its goal."""
    return kernel((s.box_pos - s.box_goal)[:, s.box_axes])


def wrist_box_distance(s, cfg) -> torch.Tensor:
    """exp(-4 * mean|wrist - box_pos|) (kernel), both wrists, world frame: hands to the box."""
    return kernel(s.wrist_box_error())


class BoxTaskEnv(TaskEnv):
    """A free box (or package) to move to a goal point. Goal: [box − goal (3), wrists − box (6)]."""

    cfg: BoxTaskCfg
    # its reward terms (envs/base/rewards.py: a scale finds its term here or in a base class's table)
    reward_terms = {"box_pos": box_pos, "wrist_box_distance": wrist_box_distance}

    def _add_scene_objects(self, spec) -> None:
        t, b = self.cfg.tables, self.cfg.box
        for i, centre in enumerate(t.centres):
            self.add_fixed_box(spec, f"table_{i}", t.size, centre)
        mass = b.mass if b.mass_range is None else 0.5 * (b.mass_range[0] + b.mass_range[1])
        start = [0.5 * (b.spawn_x[0] + b.spawn_x[1]), 0.5 * (b.spawn_y[0] + b.spawn_y[1]), b.spawn_z]
        self.add_free_body(spec, "box", "box", b.size, start, mass, b.rgba, b.friction, b.contact_priority,
                           b.contact_solimp)

    def _find_indices(self) -> None:
        super()._find_indices()
        self.box_qadr, self.box_dadr = self._free_joint("box")
        self.box_body = self.sim.body_id("box")
        self.box_axes = torch.as_tensor(self.cfg.rewards.box_axes, device=self.device)

    def _init_buffers(self) -> None:
        super()._init_buffers()
        n, dev = self.num_envs, self.device
        self.box_goal = torch.zeros(n, 3, device=dev)
        self.box_spawn = torch.zeros(n, 3, device=dev)
        self.box_mass = torch.full((n, 1), float(self.cfg.box.mass), device=dev)

    def _randomize_objects(self) -> bool:
        lo_hi = self.cfg.box.mass_range
        if lo_hi is None:
            return False
        self.box_mass = uniform(lo_hi, self.num_envs, self.device)[:, None]
        self.set_object_mass(self.box_body, self.box_mass[:, 0])
        return True


    # --------------------------------------------------------------------------- state
    @property
    def box_pos(self) -> torch.Tensor:
        return self.sim.qpos[:, self.box_qadr : self.box_qadr + 3]

    @property
    def box_lin_vel(self) -> torch.Tensor:
        return self.sim.qvel[:, self.box_dadr : self.box_dadr + 3]

    # --------------------------------------------------------------------------- resets
    def _reset_objects(self, mask: torch.Tensor) -> None:
        b, n, dev = self.cfg.box, self.num_envs, self.device
        spawn = self._spawn_points(b.spawn_x, b.spawn_y, b.spawn_z)
        quat = yaw_quat(uniform(b.spawn_yaw, n, dev))
        self.box_spawn[:] = torch.where(mask[:, None], spawn, self.box_spawn)
        # orientation and velocity are restored too (the reference's BoxPush restored position only)
        self._write_free_object(mask, self.box_qadr, self.box_dadr, spawn, quat)

    def _reset_goals(self, mask: torch.Tensor) -> None:
        self.box_goal[:] = torch.where(mask[:, None], self._sample_goal(self.box_spawn), self.box_goal)

    def _sample_goal(self, spawn: torch.Tensor) -> torch.Tensor:
        """(n, 3) world goal of the box centre for every env (the caller keeps the masked ones)."""
        raise NotImplementedError

    # --------------------------------------------------------------------- observations
    def wrist_box_error(self) -> torch.Tensor:
        return self.wrist_pos - self.box_pos[:, None]  # (n, 2, 3), world

    def goal_markers(self) -> torch.Tensor:
        return self.box_goal[:, None]

    def _goal_obs(self) -> torch.Tensor:
        box_goal = self.to_heading(self.box_pos - self.box_goal)
        wrists_box = self.to_heading(self.wrist_box_error()).reshape(self.num_envs, 6)
        return torch.cat((box_goal, wrists_box), dim=1)

    def _critic_extras(self) -> torch.Tensor:
        return torch.cat(
            (
                self.to_heading(self.box_pos - self.root_pos),
                self.to_heading(self.box_goal - self.root_pos),
                self.to_heading(self.box_lin_vel),
                self.box_mass,
            ),
            dim=1,
        )

    def evaluation_error(self) -> torch.Tensor:
        """Mean |box − goal| over the rewarded axes [m] (PackageLift: |Δz|)."""
        return (self.box_pos - self.box_goal)[:, self.box_axes].abs().mean(dim=1)
