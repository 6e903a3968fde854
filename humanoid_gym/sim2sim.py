"""Sim-to-sim: a trained policy, exported to ONNX, driving the robot in plain MuJoCo (CPU, one
world) at physics settings that differ from training, with the observation rebuilt from the run's
config by the same functions the envs use (envs/observations.py).

Observations are built with those shared torch functions on CPU tensors, not with a numpy copy of
them: a second implementation is exactly what could drift, and the process has torch loaded anyway
(the run's config is rebuilt through the registry, and the training simulator's numbers come from
the Warp env). The policy itself runs in onnxruntime, physics in MuJoCo's C engine.

Supported: the primitive skills (walking with the evaluation's fixed command; reaching, squatting,
stepping with targets drawn as their envs draw them). SkillBench tasks are not: their objects and
goals live in the Warp env only.
"""

from __future__ import annotations

import math

import numpy as np
import torch

from humanoid_gym import project_path
from humanoid_gym.envs import observations as obs_fn
from humanoid_gym.envs.base.base_config import BaseConfig
from humanoid_gym.envs.skills.goal_skill import place_in_heading_frame
from humanoid_gym.envs.skills.reaching import sample_sphere_in_box
from humanoid_gym.envs.skills.squatting import sample_heights
from humanoid_gym.envs.skills.stepping import sample_step_offsets
from humanoid_gym.sim.plain import PlainWorld
from humanoid_gym.utils.errors import UserError
from humanoid_gym.utils.math import heading_yaw, quat_rotate_inverse, quat_to_euler_xyz, yaw_quat
from humanoid_gym.utils.metrics import RolloutCollector, step_quantities

SUPPORTED_SKILLS = ("walking", "reaching", "squatting", "stepping")


class Sim2SimCfg(BaseConfig):
    class sim:
        # training runs 5 ms, 10 Newton iterations, pyramidal cones; the check changes all three:
        # the reference's 1 ms step, elliptic friction cones, a solver run closer to convergence
        dt = 0.001
        integrator = "implicitfast"
        cone = "elliptic"
        iterations = 50
        ls_iterations = 50


def check_supported(task: str, env_class: type) -> str:
    skill = getattr(env_class, "skill", None)
    if skill not in SUPPORTED_SKILLS:
        raise UserError(f"sim2sim supports the primitive skills ({', '.join(SUPPORTED_SKILLS)}); '{task}' is a "
                        "SkillBench task whose objects and goals are only built in the training env")
    return skill


class PlainRobot:
    """The run's robot in a PlainWorld, as the env sees it: named state as (1, ...) torch tensors,
    resets and action processing as LeggedRobot does them (evaluation settings)."""

    def __init__(self, env_cfg, sim_cfg: Sim2SimCfg) -> None:
        self.cfg = env_cfg
        policy_dt = env_cfg.sim.dt * env_cfg.control.decimation
        substeps = policy_dt / sim_cfg.sim.dt if sim_cfg.sim.dt > 0 else 0.5
        if substeps < 1 or abs(substeps - round(substeps)) > 1e-6:
            raise UserError(f"--dt={sim_cfg.sim.dt} must divide the policy step of {policy_dt * 1000:g} ms")
        self.world = PlainWorld(project_path(env_cfg.asset.file), timestep=sim_cfg.sim.dt, substeps=round(substeps),
                                integrator=sim_cfg.sim.integrator, cone=sim_cfg.sim.cone,
                                iterations=sim_cfg.sim.iterations, ls_iterations=sim_cfg.sim.ls_iterations,
                                ground_friction=env_cfg.terrain.friction, root_height=env_cfg.init_state.pos[2])
        w = self.world
        self.dt, self.num_dofs = policy_dt, len(w.dof_names)
        self.max_episode_length = int(math.ceil(env_cfg.env.episode_length_s / policy_dt))
        self.default_dof_pos = obs_fn.default_dof_pos(w.dof_names, env_cfg.init_state.default_joint_angles)
        self.wrist_sites = [w.site_id(n) for n in env_cfg.asset.wrist_sites]
        self.foot_sites = [w.site_id(n) for n in env_cfg.asset.foot_sites]
        keys = env_cfg.asset.terminate_after_contacts_on
        self.termination_bodies = [i for i, n in enumerate(w.body_names) if i > 0 and any(k in n for k in keys)]
        self._down = obs_fn.gravity_direction(1)
        self._command_scale = obs_fn.command_scale(env_cfg.normalization.obs_scales)
        self.actions = torch.zeros(1, self.num_dofs)
        self.wrist_home = self._sites_at_default_pose(self.wrist_sites)
        self.foot_home = self._sites_at_default_pose(self.foot_sites)

    def _t(self, array) -> torch.Tensor:
        return torch.as_tensor(np.asarray(array), dtype=torch.float32)[None]

    def _qpos(self, root_quat: torch.Tensor, dof_pos: torch.Tensor) -> np.ndarray:
        qpos = self.world.mj_model.qpos0.copy()
        qpos[0:3] = self.cfg.init_state.pos
        qpos[3:7] = root_quat.numpy()
        qpos[self.world.dof_qpos_idx] = dof_pos.numpy()
        return qpos

    def _sites_at_default_pose(self, sites: list[int]) -> torch.Tensor:
        """(k, 3) sites relative to the root, upright at yaw 0 in the default pose (as the env)."""
        qpos = self._qpos(torch.tensor([1.0, 0.0, 0.0, 0.0]), self.default_dof_pos)
        self.world.set_state(qpos, np.zeros(self.world.mj_model.nv), self.world.data.ctrl)
        d = self.world.data
        return torch.as_tensor(d.site_xpos[sites] - d.qpos[0:3], dtype=torch.float32)

    def reset(self) -> None:
        init = self.cfg.init_state
        dof_pos = self.default_dof_pos + init.joint_pos_noise * (2 * torch.rand(self.num_dofs) - 1)
        quat = torch.tensor(init.rot, dtype=torch.float32)
        if init.random_yaw:
            quat = yaw_quat((2 * torch.rand(1) - 1) * math.pi)[0]
        self.world.set_state(self._qpos(quat, dof_pos), np.zeros(self.world.mj_model.nv), self.default_dof_pos.numpy())
        self.actions = torch.zeros(1, self.num_dofs)
        self.read()

    def apply(self, actions: torch.Tensor) -> None:
        """LeggedRobot._policy_step's action path: clip, the modelled actuator delay and noise
        (they stay on in evaluation), PD targets, physics."""
        clip, dr = self.cfg.normalization.clip_actions, self.cfg.domain_rand
        actions = torch.clamp(actions, -clip, clip)
        if dr.action_delay:
            delay = torch.rand(1, 1)
            actions = (1 - delay) * actions + delay * self.actions
        if dr.action_noise > 0:
            actions = actions + dr.action_noise * torch.randn_like(actions) * actions
        self.actions = actions
        self.world.step((self.default_dof_pos + self.cfg.control.action_scale * actions)[0].numpy())
        self.read()

    def read(self) -> None:
        d, w = self.world.data, self.world
        self.root_pos, self.root_quat, self.root_vel = self._t(d.qpos[0:3]), self._t(d.qpos[3:7]), self._t(d.qvel[0:6])
        self.dof_pos, self.dof_vel = self._t(d.qpos[w.dof_qpos_idx]), self._t(d.qvel[w.dof_qvel_idx])
        self.base_lin_vel = quat_rotate_inverse(self.root_quat, self.root_vel[:, 0:3])
        self.base_ang_vel = obs_fn.base_angular_velocity(self.root_vel)
        self.projected_gravity = obs_fn.projected_gravity(self.root_quat, self._down)
        self.base_euler = quat_to_euler_xyz(self.root_quat)
        self.heading = heading_yaw(self.root_quat)
        self.torques = self._t(d.actuator_force)
        self.wrist_pos, self.foot_pos = self._t(d.site_xpos[self.wrist_sites]), self._t(d.site_xpos[self.foot_sites])

    def fell(self) -> bool:
        """The env's termination rule (a forbidden body touching with more than 1 N), or a broken state."""
        forces = np.linalg.norm(self.world.data.cfrc_ext[self.termination_bodies, 3:6], axis=-1)
        return bool((forces > 1.0).any()) or not self.world.is_finite()

    def proprioception(self) -> torch.Tensor:
        return obs_fn.proprioception(self.dof_pos, self.dof_vel, self.default_dof_pos, self.actions,
                                     self.base_ang_vel, self.projected_gravity, self.cfg.normalization.obs_scales)


class WalkingGoals:
    """The evaluation's fixed command; Error = mean |v_xy − command_xy| (base frame) over the episode."""

    def __init__(self, robot: PlainRobot) -> None:
        fixed = robot.cfg.commands.fixed
        if fixed is None:
            raise UserError("sim2sim of walking needs a fixed command (commands.fixed; the task's evaluation overrides set it)")
        self.robot, self.command = robot, torch.tensor([list(fixed)], dtype=torch.float32)

    def reset(self) -> None:
        self.error_sum, self.steps = torch.zeros(1), torch.zeros(1)

    def after_step(self, length: int) -> None:
        self.error_sum += (self.robot.base_lin_vel[:, :2] - self.command[:, :2]).abs().mean(dim=1)
        self.steps += 1

    def goal(self) -> torch.Tensor:
        return obs_fn.walking_goal(self.command, self.robot._command_scale)

    def error(self) -> torch.Tensor:
        return self.error_sum / self.steps.clamp(min=1)

    def boundary(self, length: int) -> bool:
        return length >= self.robot.max_episode_length - 1


class TimedTargets:
    """Reaching, squatting, stepping: a new target every `goals.resampling_time`, anchored on the
    robot as it stood after the reset (skills/goal_skill.py); a rollout is one target."""

    def __init__(self, robot: PlainRobot, skill: str) -> None:
        self.robot, self.skill, self.g = robot, skill, robot.cfg.goals
        self.interval = max(round(self.g.resampling_time / robot.dt), 1)

    def reset(self) -> None:
        self.anchor_pos, self.anchor_yaw = self.robot.root_pos.clone(), self.robot.heading.clone()
        self.resample()

    def resample(self) -> None:
        g, r = self.g, self.robot
        if self.skill == "reaching":
            offsets = torch.stack([sample_sphere_in_box(g.wrist_max_radius, box, 1)[0]
                                   for box in (g.left_wrist_box, g.right_wrist_box)])[None]
            self.target = place_in_heading_frame(self.anchor_pos, self.anchor_yaw, r.wrist_home + offsets)
        elif self.skill == "squatting":
            self.target = sample_heights(g, 1)
        else:
            offsets = sample_step_offsets(g.feet_max_radius, 1)
            offsets = torch.cat((offsets, torch.zeros_like(offsets[..., :1])), dim=-1)
            self.target = place_in_heading_frame(self.anchor_pos, self.anchor_yaw, r.foot_home + offsets)

    def after_step(self, length: int) -> None:
        if length % self.interval == 0:
            self.resample()

    def goal(self) -> torch.Tensor:
        r = self.robot
        if self.skill == "reaching":
            return obs_fn.wrist_goal(r.wrist_pos, self.target, r.heading)
        if self.skill == "squatting":
            return obs_fn.height_goal(r.root_pos[:, 2], self.target)
        return obs_fn.foot_goal(r.foot_pos, self.target, r.heading)

    def error(self) -> torch.Tensor:
        """The env's evaluation_error(): mean |goal| for the relative goals, |Δz| for squatting."""
        return self.goal().abs().mean(dim=1)

    def boundary(self, length: int) -> bool:
        return (length + 1) % self.interval == 0 or length >= self.robot.max_episode_length - 1


def make_goals(robot: PlainRobot, skill: str):
    return WalkingGoals(robot) if skill == "walking" else TimedTargets(robot, skill)


def observation(robot: PlainRobot, goals) -> torch.Tensor:
    clip = robot.cfg.normalization.clip_observations
    return torch.clamp(obs_fn.policy_observation(goals.goal(), robot.proprioception()), -clip, clip)


def run_plain_rollouts(robot: PlainRobot, goals, onnx_path: str, rollouts: int, video=None, video_steps: int = 0):
    """Roll the ONNX policy out in `robot`'s world until `rollouts` rollouts have ended, cut and
    scored by the same collector evaluate.py uses; returns them (metrics.Rollout)."""
    import onnxruntime  # an extra (setup.py: onnx), needed only here

    session = onnxruntime.InferenceSession(onnx_path, providers=["CPUExecutionProvider"])
    input_name = session.get_inputs()[0].name
    collector = RolloutCollector(1)
    max_steps = (rollouts + 1) * robot.max_episode_length
    robot.reset()
    goals.reset()
    length = 0
    obs = observation(robot, goals)
    with torch.no_grad():
        while len(collector.rollouts) < rollouts and collector.step < max_steps:
            actions = session.run(None, {input_name: obs.numpy()})[0]
            robot.apply(torch.from_numpy(actions))
            length += 1
            goals.after_step(length)
            fell, time_out = robot.fell(), length >= robot.max_episode_length
            quantities = step_quantities(robot.base_euler, robot.root_pos[:, 2], robot.torques, robot.dof_vel)
            if video is not None and collector.step < video_steps:
                video.capture()
            if fell or time_out:
                robot.reset()
                goals.reset()
                length = 0
            obs = observation(robot, goals)
            collector.record(quantities, goals.error(), torch.tensor([goals.boundary(length)]),
                             torch.tensor([fell or time_out]), torch.tensor([time_out]))
    return collector.rollouts[:rollouts]
