"""LeggedRobot: the rsl_rl 5 VecEnv every skill and task env derives from.

One step reads like the paper: actions -> PD targets -> physics -> observations, rewards, resets.
Subclasses add a goal (first in the policy observation), their reward terms and their scene
objects through the hooks at the bottom of this file.
"""

from __future__ import annotations

import math

import torch
from rsl_rl.env import VecEnv
from tensordict import TensorDict

from humanoid_gym.envs import observations as obs_fn
from humanoid_gym.envs.base.base_config import to_dict
from humanoid_gym.envs.base.domain_rand import DomainRandomisation
from humanoid_gym.envs.base.episode_measures import EpisodeMeasures
from humanoid_gym.envs.base.legged_robot_config import LeggedRobotCfg
from humanoid_gym.envs.base.mirror import MirrorSymmetry
from humanoid_gym.envs.base.observation_groups import ObservationGroups
from humanoid_gym.envs.base.rewards import RewardTerms
from humanoid_gym.envs.base.simulator_setup import build_simulator
from humanoid_gym.envs.base.terrain import TerrainLevels
from humanoid_gym.envs.base.vision import VisionObservations, check_vision_cfg
from humanoid_gym.sim import CapturedStep
from humanoid_gym.utils.math import heading_yaw, quat_rotate_inverse, quat_to_euler_xyz, world_to_heading, yaw_quat


class LeggedRobot(ObservationGroups, RewardTerms, EpisodeMeasures, DomainRandomisation, MirrorSymmetry, VecEnv):
    """Orchestrates a step; its parts live beside it: observation_groups.py (what the policy and
    critic see), rewards.py (the reward sum and shared terms), episode_measures.py (logged means and
    the evaluation hooks), domain_rand.py, simulator_setup.py (scene and simulator from the config),
    mirror.py (left-right mirror images for symmetry augmentation)."""

    vision: VisionObservations | None = None  # the head camera's groups, when cfg.vision names any
    terrain: TerrainLevels | None = None  # each env's tile, on rough terrain (cfg.terrain.mesh_type)

    def __init__(self, cfg: LeggedRobotCfg, device: str = "cpu") -> None:
        self.cfg = cfg
        self.device = torch.device(device)
        self.num_envs = int(cfg.env.num_envs)
        self.dt = cfg.sim.dt * cfg.control.decimation
        self.max_episode_length = int(math.ceil(cfg.env.episode_length_s / self.dt))
        self.reward_scales = {k: float(v) * self.dt for k, v in to_dict(cfg.rewards.scales).items() if v != 0}

        vision_groups = check_vision_cfg(cfg)
        self.sim, grid = build_simulator(cfg, str(self.device), self._add_scene_objects, vision=bool(vision_groups))
        # on CUDA the whole policy step is one graph (sim/simulator.py); a reset from outside the
        # step changes state the graph does not know, so it drops the graph
        self.step_graph = CapturedStep(self.sim, self._policy_step, enabled=cfg.sim.capture_env_step)
        self._find_indices()
        if grid is not None:
            self.terrain = TerrainLevels(grid.origins, cfg.terrain, self.num_envs, self.device)
        self._init_buffers()
        self._randomize_model()
        self._prepare_rewards()
        self.reset_idx(torch.ones(self.num_envs, dtype=torch.bool, device=self.device))
        self._curricula_on = True  # from now on a reset ends an episode that the curricula judge
        self.compute_observations()
        if vision_groups:
            self.vision = VisionObservations(self, vision_groups)
            self.vision.update()

    # =================================================================================== setup
    def _find_indices(self) -> None:
        """Joints, bodies and sites by name, once; index tensors from here on."""
        sim, dev = self.sim, self.device
        self.dof_names, qadr, dadr = sim.actuated_joints()
        self.num_dofs = self.num_actions = len(self.dof_names)
        self.dof_qpos_idx = torch.as_tensor(qadr, device=dev, dtype=torch.long)
        self.dof_qvel_idx = torch.as_tensor(dadr, device=dev, dtype=torch.long)
        self.body_names = sim.body_names()
        self.root_body = 1  # the robot is the first body under the world

        def bodies_matching(substrings):
            ids = [i for i, n in enumerate(self.body_names) if i > 0 and any(s in n for s in substrings)]
            return torch.as_tensor(ids, device=dev, dtype=torch.long)

        self.termination_bodies = bodies_matching(self.cfg.asset.terminate_after_contacts_on)
        self.penalized_bodies = bodies_matching(self.cfg.asset.penalize_contacts_on)
        self.knee_bodies = bodies_matching([self.cfg.asset.knee_body_substring])
        self.foot_sites = torch.as_tensor([sim.site_id(n) for n in self.cfg.asset.foot_sites], device=dev)
        self.wrist_sites = torch.as_tensor([sim.site_id(n) for n in self.cfg.asset.wrist_sites], device=dev)
        self.torso_site = sim.site_id(self.cfg.asset.torso_site)
        site_body = sim.mj_model.site_bodyid
        self.foot_bodies = torch.as_tensor([int(site_body[int(s)]) for s in self.foot_sites], device=dev)
        # robot geoms are the ones whose body is in the robot's subtree (task objects are not)
        rootid = sim.mj_model.body_rootid
        self.robot_geoms = torch.as_tensor(
            [g for g in range(sim.mj_model.ngeom) if rootid[sim.mj_model.geom_bodyid[g]] == self.root_body],
            device=dev,
        )

        self.default_dof_pos = obs_fn.default_dof_pos(self.dof_names, self.cfg.init_state.default_joint_angles, dev)
        self._reward_indices()

    def _init_buffers(self) -> None:
        n, d, dev = self.num_envs, self.num_dofs, self.device
        self.actions = torch.zeros(n, d, device=dev)
        self.last_actions = torch.zeros(n, d, device=dev)
        self.last_last_actions = torch.zeros(n, d, device=dev)
        self.last_dof_vel = torch.zeros(n, d, device=dev)
        self.last_root_vel = torch.zeros(n, 6, device=dev)
        self.last_foot_pos = torch.zeros(n, len(self.foot_sites), 3, device=dev)
        self.rew_buf = torch.zeros(n, device=dev)
        self.reset_buf = torch.zeros(n, dtype=torch.bool, device=dev)
        self.time_out_buf = torch.zeros(n, dtype=torch.bool, device=dev)
        self._episode_length = torch.zeros(n, dtype=torch.long, device=dev)
        self.push_vel = torch.zeros(n, 5, device=dev)
        self.friction_coeffs = torch.ones(n, 1, device=dev)
        self.added_mass = torch.zeros(n, 1, device=dev)
        self.bad_world_count = torch.zeros((), device=dev)
        self.bad_world_buf = torch.zeros(n, dtype=torch.bool, device=dev)  # reset as bad in the last step
        self.obs_fault_buf = torch.zeros(n, dtype=torch.bool, device=dev)  # a non-finite observation in the last step
        self._curricula_on = False
        self.spawn_pos = torch.zeros(n, 3, device=dev)
        # made here, not in reset_idx: a tensor built from a list inside a captured CUDA step is a host copy
        self._init_pos = torch.tensor(self.cfg.init_state.pos, dtype=torch.float, device=dev)
        self._init_rot = torch.tensor(self.cfg.init_state.rot, dtype=torch.float, device=dev)
        self._ended_means: dict[str, torch.Tensor] = {}
        self._in_step = False
        self.extras = {"time_outs": self.time_out_buf, "log": {}}
        self._gravity_dir = obs_fn.gravity_direction(n, dev)
        self.read_state()
        self.critic_history = None  # sized on first observation
        self.proprio_noise_std = self._proprio_noise_std()  # the training noise of the policy proprio

    @property
    def episode_length_buf(self) -> torch.Tensor:
        return self._episode_length

    @property
    def feet_indices(self) -> torch.Tensor:
        """legged_gym's name for the foot bodies (rows of `contact_forces`)."""
        return self.foot_bodies

    @episode_length_buf.setter
    def episode_length_buf(self, value: torch.Tensor) -> None:
        # rsl_rl assigns a new tensor (random initial lengths); a captured step graph reads this
        # buffer's memory, so the values are copied in, never rebound
        self._episode_length.copy_(value)

    # ==================================================================================== step
    def step(self, actions: torch.Tensor):
        self.step_graph(actions.to(self.device))
        return self._step_outputs()

    def _policy_step(self, actions: torch.Tensor) -> None:
        """One policy step. On CUDA this is recorded once into a CUDA graph and replayed, so it
        must not sync with the host or branch on changing Python state."""
        self._in_step = True  # a reset from outside the step drops the graph (reset_idx)
        try:
            clip = self.cfg.normalization.clip_actions
            actions = torch.clamp(actions, -clip, clip)
            dr = self.cfg.domain_rand
            if dr.action_delay:
                delay = torch.rand(self.num_envs, 1, device=self.device)
                actions = (1 - delay) * actions + delay * self.actions
            if dr.action_noise > 0:
                actions = actions + dr.action_noise * torch.randn_like(actions) * actions
            self.actions = actions

            self.sim.ctrl[:] = self.default_dof_pos + self.cfg.control.action_scale * actions
            self.sim.step()
            self._post_physics_step()
            # a world whose observation is not finite although its state passed bad_worlds() (once on the
            # GPU: BoxTransfer at iteration 15, source not found) must not end the run of every world in
            # rsl_rl's NaN check: its entries read 0 and it is reset as bad at the next step
            torch.logical_and(torch.isfinite(self.policy_obs).all(1), torch.isfinite(self.critic_obs).all(1),
                              out=self.obs_fault_buf)
            self.obs_fault_buf.logical_not_()
            self.extras["log"]["Sim/nonfinite_observation_worlds"] = self.obs_fault_buf.sum().float()
            self.policy_obs.nan_to_num_(nan=0.0)
            self.critic_obs.nan_to_num_(nan=0.0)
            clip_obs = self.cfg.normalization.clip_observations
            self.policy_obs.clamp_(-clip_obs, clip_obs)
            self.critic_obs.clamp_(-clip_obs, clip_obs)
            self._log_keys = list(self.extras["log"])
            self._log_values = torch.stack([_log_scalar(v, self.device) for v in self.extras["log"].values()])
        finally:
            self._in_step = False

    def _step_outputs(self):
        """Copies of this step's results: a replayed graph overwrites its buffers in place, and
        rsl_rl keeps the observation until the next step has run."""
        values = self._log_values.clone()
        self.extras["log"] = dict(zip(self._log_keys, values.unbind()))
        self.extras["time_outs"] = self.time_out_buf.clone()
        if self.cfg.env.final_observations:
            clip = self.cfg.normalization.clip_observations
            self.extras["final_observations"] = TensorDict(
                {"policy": self.final_policy_obs.clamp(-clip, clip)}, batch_size=[self.num_envs], device=self.device)
        self.extras["episode"] = self.extras["log"]  # legged_gym's key for the same dict (rsl_rl reads one)
        return self.get_observations(), self.rew_buf.clone(), self.reset_buf.long(), self.extras

    def _post_physics_step(self) -> None:
        self.episode_length_buf += 1
        self.read_state()
        bad = self.sim.bad_worlds() | self.obs_fault_buf
        self._post_physics_step_callback()
        self._check_termination()
        self._compute_reward(bad)
        self.extras["log"] = {}
        self.bad_world_buf, self.bad_world_count = bad, bad.sum()
        self.extras["log"]["Sim/bad_world_resets"] = self.bad_world_count.float()
        # a bad world ends as a failure: its state is garbage and must not be bootstrapped
        self.reset_buf |= bad
        self.time_out_buf &= ~bad
        self.extras["time_outs"] = self.time_out_buf
        self._log_episode_sums(self.reset_buf, bad)
        if self.cfg.env.final_observations:
            self.final_policy_obs = self._policy_observation()
        self.reset_idx(self.reset_buf)
        self.compute_observations()
        if self.vision is not None:
            self.vision.update()
        self.last_last_actions[:] = self.last_actions
        self.last_actions[:] = self.actions
        self.last_dof_vel[:] = self.dof_vel
        self.last_root_vel[:] = self.root_vel
        self.last_foot_pos[:] = self.foot_pos

    def read_state(self) -> None:
        """Read the simulator's views into named quantities (no host copies). Code that writes the
        simulator's state itself (a test, a tool) calls sim.forward(), this, then compute_observations()."""
        s = self.sim
        self.root_pos = s.qpos[:, 0:3]
        self.root_quat = s.qpos[:, 3:7]
        self.root_vel = s.qvel[:, 0:6]  # world linear, body angular (MuJoCo free joint)
        self.dof_pos = s.qpos[:, self.dof_qpos_idx]
        self.dof_vel = s.qvel[:, self.dof_qvel_idx]
        self.base_lin_vel = quat_rotate_inverse(self.root_quat, s.qvel[:, 0:3])
        self.base_ang_vel = obs_fn.base_angular_velocity(self.root_vel)
        self.projected_gravity = obs_fn.projected_gravity(self.root_quat, self._gravity_dir)
        self.base_euler = quat_to_euler_xyz(self.root_quat)
        self.heading = heading_yaw(self.root_quat)
        self.torques = s.actuator_force
        self.foot_pos = s.site_xpos[:, self.foot_sites]
        self.wrist_pos = s.site_xpos[:, self.wrist_sites]
        self.torso_pos = s.site_xpos[:, self.torso_site]
        self.contact_forces = s.cfrc_ext[:, :, 3:6]  # world-frame force part of each body's external wrench
        self.foot_contact = self.contact_forces[:, self.foot_bodies, 2] > 5.0

    def _check_termination(self) -> None:
        # (n, len(termination_bodies)): which of those bodies touch something; kept after the step
        # (a reset does not clear it), so tools can say what ended an episode
        self.termination_contact = torch.norm(self.contact_forces[:, self.termination_bodies], dim=-1) > 1.0
        terminated = self.termination_contact.any(dim=1)
        self.time_out_buf = self.episode_length_buf >= self.max_episode_length
        self.extras["time_outs"] = self.time_out_buf
        self.reset_buf = terminated | self.time_out_buf

    def termination_contact_names(self, world: int) -> list[str]:
        """Names of the termination bodies in contact in `world` at the last step (what ended its episode)."""
        hits = self.termination_contact[world].tolist()
        return [self.body_names[b] for b, hit in zip(self.termination_bodies.tolist(), hits) if hit]

    def _sites_at_default_pose(self, sites: torch.Tensor, joint_noise: float = 0.0) -> torch.Tensor:
        """(num_envs, k, 3) positions of `sites` relative to the root, with the robot upright at yaw
        0 in its default pose, each joint off by U(-joint_noise, joint_noise) per env (world and
        heading frame agree). Construction only: the first reset overwrites the pose written here."""
        s, dev = self.sim, self.device
        s.qpos[:, 0:3] = torch.tensor(self.cfg.init_state.pos, device=dev)
        s.qpos[:, 3:7] = torch.tensor([1.0, 0.0, 0.0, 0.0], device=dev)
        noise = joint_noise * (2 * torch.rand(self.num_envs, self.num_dofs, device=dev) - 1)
        s.qpos[:, self.dof_qpos_idx] = self.default_dof_pos + noise
        s.forward()
        return (s.site_xpos[:, sites] - s.qpos[:, None, 0:3]).clone()

    # ================================================================================== resets
    def reset_idx(self, mask: torch.Tensor) -> None:
        """Reset the envs where `mask` is True; vectorised, the others are untouched."""
        if not self._in_step:
            self.step_graph.drop()
        s, dev, n = self.sim, self.device, self.num_envs
        if self._curricula_on:
            self._update_curricula(mask)
        s.reset_worlds(mask)
        qpos = s.qpos.clone()
        noise = self.cfg.init_state.joint_pos_noise
        qpos[:, self.dof_qpos_idx] = self.default_dof_pos + noise * (2 * torch.rand(n, self.num_dofs, device=dev) - 1)
        qpos[:, 0:3] = self._init_pos
        if self.terrain is not None:
            xy = self.cfg.terrain.spawn_xy_noise * (2 * torch.rand(n, 2, device=dev) - 1)
            qpos[:, 0:3] += self.terrain.env_origins
            qpos[:, 0:2] += xy
        self.spawn_pos[:] = torch.where(mask[:, None], qpos[:, 0:3], self.spawn_pos)
        quat = self._init_rot.expand(n, 4)
        if self.cfg.init_state.random_yaw:
            quat = yaw_quat((2 * torch.rand(n, device=dev) - 1) * math.pi)
        qpos[:, 3:7] = quat
        m = mask[:, None]
        s.qpos[:] = torch.where(m, qpos, s.qpos)
        s.qvel[:] = torch.where(m, torch.zeros_like(s.qvel), s.qvel)
        s.ctrl[:] = torch.where(m, self.default_dof_pos.expand(n, -1), s.ctrl)
        self._reset_objects(mask)
        s.refresh_kinematics()
        self.read_state()

        zero = torch.zeros((), device=dev)
        for buf in (self.actions, self.last_actions, self.last_last_actions, self.last_dof_vel):
            buf[:] = torch.where(m, zero, buf)
        self.last_root_vel[:] = torch.where(m, zero, self.last_root_vel)
        self.last_foot_pos[:] = torch.where(m[:, :, None], self.foot_pos, self.last_foot_pos)
        self.push_vel[:] = torch.where(m, zero, self.push_vel)
        self.episode_length_buf[:] = torch.where(mask, 0, self.episode_length_buf)
        if hasattr(self, "episode_sum_table"):
            self.episode_sum_table[:] = torch.where(mask, zero, self.episode_sum_table)
        self._reset_goals(mask)
        if self.critic_history is not None:
            self._critic_history_reset = mask.clone()

    def reset_envs(self, mask: torch.Tensor) -> None:
        """Reset the masked envs from outside the step (viewers), observations included."""
        self.reset_idx(mask)
        self.compute_observations()

    def redraw_goals(self, mask: torch.Tensor) -> None:
        """New goals (or commands) for the masked envs now, as at a reset (viewers)."""
        self.step_graph.drop()  # a captured step holds what it read when it was recorded
        self._reset_goals(mask)
        self.compute_observations()

    # ============================================================================ heading frame
    def to_heading(self, v: torch.Tensor) -> torch.Tensor:
        """World vectors (n, 3) or (n, k, 3) in each robot's current heading frame."""
        yaw = self.heading if v.dim() == 2 else self.heading[:, None]
        return world_to_heading(yaw, v)

    def heading_to_world(self, v: torch.Tensor) -> torch.Tensor:
        yaw = self.heading if v.dim() == 2 else self.heading[:, None]
        return world_to_heading(-yaw, v)

    # ============================================================================== curricula
    def _update_curricula(self, mask: torch.Tensor) -> None:
        """Called with the envs about to reset, before their state is cleared: the terrain
        curriculum moves them to their next tile (skills add their own curricula)."""
        if self.terrain is None:
            return
        walked = torch.norm(self.root_pos[:, :2] - self.spawn_pos[:, :2], dim=1)
        self.terrain.update(mask, walked, self._expected_travel())
        self.extras["log"]["Curriculum/terrain_level"] = self.terrain.mean_level()

    def _expected_travel(self) -> torch.Tensor:
        """(num_envs,) distance [m] under which an ended episode moves its env a terrain row down;
        nothing is asked of an env without a velocity command."""
        return torch.zeros(self.num_envs, device=self.device)

    # =================================================================================== hooks
    def _add_scene_objects(self, spec) -> None:
        """Tasks add their objects to the MjSpec here."""

    def _reset_objects(self, mask: torch.Tensor) -> None:
        """Tasks write their objects' initial state for the masked worlds here."""

    def _post_physics_step_callback(self) -> None:
        """Commands, goal updates and pushes; called after physics, before rewards."""
        dr = self.cfg.domain_rand
        if dr.push_robots:
            interval = max(int(round(dr.push_interval_s / self.dt)), 1)
            push = (self.episode_length_buf % interval) == 0
            self._push_robots(push)

    def _reset_goals(self, mask: torch.Tensor) -> None:
        """Skills and tasks draw new goals for the masked envs here."""

    def goal_markers(self) -> torch.Tensor:
        """(n, k, 3) world points of each env's current goal, which videos and the viewer draw;
        k = 0 where the goal is no point (walking's velocity command)."""
        return torch.zeros(self.num_envs, 0, 3, device=self.device)


def _log_scalar(value, device) -> torch.Tensor:
    """A logged value as a 0-d float tensor on `device`; a Python number by a fill, not a host copy
    (which a captured CUDA step refuses)."""
    if isinstance(value, torch.Tensor):
        return value.to(device=device, dtype=torch.float).reshape(())
    return torch.full((), float(value), device=device)
