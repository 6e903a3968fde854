"""LeggedRobot: the rsl_rl 5 VecEnv every skill and task env derives from.

One step reads like the paper: actions -> PD targets -> physics -> observations, rewards, resets.
Subclasses add a goal (first in the policy observation), their reward terms and their scene
objects through the hooks at the bottom of this file.
"""

from __future__ import annotations

import math
import os

import torch
from rsl_rl.env import VecEnv
from tensordict import TensorDict

from humanoid_gym import project_path
from humanoid_gym.envs import observations as obs_fn
from humanoid_gym.envs.base.base_config import to_dict
from humanoid_gym.envs.base.legged_robot_config import LeggedRobotCfg
from humanoid_gym.envs.base.terrain import TerrainLevels
from humanoid_gym.envs.base.vision import VisionObservations, check_vision_cfg
from humanoid_gym.envs.skills.contract import CLOCK_GROUP, goal_obs_dims
from humanoid_gym.sim import CapturedStep, build_scene, make_simulator
from humanoid_gym.sim import terrain as terrain_grid
from humanoid_gym.utils.errors import UserError
from humanoid_gym.utils.math import heading_yaw, quat_rotate_inverse, quat_to_euler_xyz, world_to_heading, yaw_quat


class LeggedRobot(VecEnv):
    skill: str | None = None  # a skill env names its entry of the skill contract (skills/contract.py)
    vision: VisionObservations | None = None  # the head camera's groups, when cfg.vision names any
    terrain: TerrainLevels | None = None  # each env's tile, on rough terrain (cfg.terrain.mesh_type)

    def __init__(self, cfg: LeggedRobotCfg, device: str = "cpu") -> None:
        self.cfg = cfg
        self.device = torch.device(device)
        self.num_envs = int(cfg.env.num_envs)
        self.dt = cfg.sim.dt * cfg.control.decimation
        self.max_episode_length = int(math.ceil(cfg.env.episode_length_s / self.dt))
        self.reward_scales = {k: float(v) * self.dt for k, v in to_dict(cfg.rewards.scales).items() if v != 0}

        robot_file = project_path(cfg.asset.file)
        if not os.path.isfile(robot_file):
            raise UserError(f"robot model not found: {cfg.asset.file} (asset.file of the config)")
        vision_groups = check_vision_cfg(cfg)
        if cfg.asset.variant not in ("project", "reference"):
            raise UserError(f"asset.variant is 'project' or 'reference', not {cfg.asset.variant!r}")
        grid = self._make_terrain_grid()
        mj_model = build_scene(
            robot_file,
            timestep=cfg.sim.dt,
            integrator=cfg.sim.integrator,
            cone=cfg.sim.cone,
            iterations=cfg.sim.iterations,
            ls_iterations=cfg.sim.ls_iterations,
            ground_friction=cfg.terrain.friction,
            root_height=cfg.init_state.pos[2],
            add_objects=self._add_scene_objects,
            variant=cfg.asset.variant,
            reference_foot_box=cfg.asset.reference_foot_box,
            head_camera=cfg.asset.head_camera,
            terrain=None if grid is None else (grid, cfg.terrain.mesh_type, cfg.terrain.boxes_cell),
            contact_force_sensor=cfg.sim.backend == "mujoco",
        )
        if vision_groups and cfg.sim.backend != "warp":
            raise UserError("vision observations render with MuJoCo Warp: they need sim.backend 'warp'")
        self.sim = make_simulator(
            cfg.sim.backend,
            mj_model,
            self.num_envs,
            str(self.device),
            decimation=cfg.control.decimation,
            nconmax=cfg.sim.nconmax,
            njmax=cfg.sim.njmax,
            batched_fields=("geom_friction", "body_mass"),
            use_graphs=cfg.sim.use_graphs,
            threads=cfg.sim.threads,
        )
        # on CUDA the whole policy step is one graph (sim/simulator.py); a reset from outside the
        # step changes state the graph does not know, so it drops the graph
        self.step_graph = CapturedStep(self.sim, self._step_once, enabled=cfg.sim.capture_env_step)
        self._find_indices()
        if grid is not None:
            self.terrain = TerrainLevels(grid.origins, cfg.terrain, self.num_envs, self.device)
        self._init_buffers()
        self._randomize_model()
        self._prepare_rewards()
        self.reset_idx(torch.ones(self.num_envs, dtype=torch.bool, device=self.device))
        self._curricula_on = True  # from now on a reset ends an episode that the curricula judge
        self._compute_observations()
        if vision_groups:
            self.vision = VisionObservations(self, vision_groups)
            self.vision.update()
        if self.skill is not None and self.goal_dim not in goal_obs_dims(self.skill):
            raise ValueError(f"{type(self).__name__}: goal of {self.goal_dim}, "
                             f"the {self.skill} contract says {' or '.join(map(str, goal_obs_dims(self.skill)))}")

    # =================================================================================== setup
    def _make_terrain_grid(self):
        t = self.cfg.terrain
        if t.mesh_type not in terrain_grid.MESH_TYPES:
            raise UserError(f"terrain.mesh_type is one of {', '.join(terrain_grid.MESH_TYPES)}, not {t.mesh_type!r}")
        if t.mesh_type == "plane":
            return None
        if len(t.proportions) != len(terrain_grid.TILE_TYPES) or min(t.proportions) < 0 or sum(t.proportions) <= 0:
            raise UserError(f"terrain.proportions needs {len(terrain_grid.TILE_TYPES)} non-negative shares "
                            f"({', '.join(terrain_grid.TILE_TYPES)}), got {t.proportions}")
        if int(t.num_rows) < 1 or int(t.num_cols) < 1:
            raise UserError(f"terrain.num_rows and num_cols must be at least 1 (got {t.num_rows} x {t.num_cols})")
        return terrain_grid.generate(t)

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
        self._curricula_on = False
        self.spawn_pos = torch.zeros(n, 3, device=dev)
        self._ended_means: dict[str, torch.Tensor] = {}
        self._in_step = False
        self.extras = {"time_outs": self.time_out_buf, "log": {}}
        self._gravity_dir = obs_fn.gravity_direction(n, dev)
        self._update_state()
        self.critic_history = None  # sized on first observation

    def _randomize_model(self) -> None:
        """Per-world friction and base mass, drawn once at creation (as the reference)."""
        dr, n, dev = self.cfg.domain_rand, self.num_envs, self.device
        changed = False
        if dr.randomize_friction:
            lo, hi = dr.friction_range
            self.friction_coeffs = lo + (hi - lo) * torch.rand(n, 1, device=dev)
        if dr.randomize_friction or dr.combine_with_ground is not None:
            # the feet have contact priority, so MuJoCo's foot-ground contact takes their friction
            # alone; PhysX (the reference) averaged the shape's with its ground's: written as that mean
            ground = dr.combine_with_ground
            contact = self.friction_coeffs if ground is None else (self.friction_coeffs + ground) / 2
            self.sim.geom_friction[:, self.robot_geoms, 0] = contact
        if dr.randomize_base_mass:
            lo, hi = dr.added_mass_range
            self.added_mass = lo + (hi - lo) * torch.rand(n, 1, device=dev)
            self.sim.body_mass[:, self.root_body] += self.added_mass[:, 0]
            changed = True
        if changed:
            self.sim.set_const()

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

    def _step_once(self, actions: torch.Tensor) -> None:
        """One policy step. On CUDA this is recorded once into a CUDA graph and replayed, so it
        must not sync with the host or branch on changing Python state."""
        self._in_step = True
        try:
            self._policy_step(actions)
        finally:
            self._in_step = False

    def _policy_step(self, actions: torch.Tensor) -> None:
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
        clip_obs = self.cfg.normalization.clip_observations
        self.policy_obs.clamp_(-clip_obs, clip_obs)
        self.critic_obs.clamp_(-clip_obs, clip_obs)
        self._log_keys = list(self.extras["log"])
        self._log_values = torch.stack([torch.as_tensor(v, dtype=torch.float, device=self.device).reshape(())
                                        for v in self.extras["log"].values()])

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
        self._update_state()
        bad = self.sim.bad_worlds()
        self._post_physics_step_callback()
        self._check_termination()
        self._compute_reward(bad)
        self.extras["log"] = {}
        self.bad_world_count = bad.sum()
        self.extras["log"]["Sim/bad_world_resets"] = self.bad_world_count.float()
        # a bad world ends as a failure: its state is garbage and must not be bootstrapped
        self.reset_buf |= bad
        self.time_out_buf &= ~bad
        self.extras["time_outs"] = self.time_out_buf
        self._log_episode_sums(self.reset_buf, bad)
        if self.cfg.env.final_observations:
            self.final_policy_obs = self._policy_observation()
        self.reset_idx(self.reset_buf)
        self._compute_observations()
        if self.vision is not None:
            self.vision.update()
        self.last_last_actions[:] = self.last_actions
        self.last_actions[:] = self.actions
        self.last_dof_vel[:] = self.dof_vel
        self.last_root_vel[:] = self.root_vel
        self.last_foot_pos[:] = self.foot_pos

    def _update_state(self) -> None:
        """Read the simulator's views into named quantities (no host copies)."""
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
        if len(self.termination_bodies) > 0:
            forces = torch.norm(self.contact_forces[:, self.termination_bodies], dim=-1)
            terminated = (forces > 1.0).any(dim=1)
        else:
            terminated = torch.zeros_like(self.reset_buf)
        self.time_out_buf = self.episode_length_buf >= self.max_episode_length
        self.extras["time_outs"] = self.time_out_buf
        self.reset_buf = terminated | self.time_out_buf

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
        qpos[:, 0:3] = torch.tensor(self.cfg.init_state.pos, device=dev)
        if self.terrain is not None:
            xy = self.cfg.terrain.spawn_xy_noise * (2 * torch.rand(n, 2, device=dev) - 1)
            qpos[:, 0:3] += self.terrain.env_origins
            qpos[:, 0:2] += xy
        self.spawn_pos[:] = torch.where(mask[:, None], qpos[:, 0:3], self.spawn_pos)
        quat = torch.tensor(self.cfg.init_state.rot, device=dev).expand(n, 4)
        if self.cfg.init_state.random_yaw:
            quat = yaw_quat((2 * torch.rand(n, device=dev) - 1) * math.pi)
        qpos[:, 3:7] = quat
        m = mask[:, None]
        s.qpos[:] = torch.where(m, qpos, s.qpos)
        s.qvel[:] = torch.where(m, torch.zeros_like(s.qvel), s.qvel)
        s.ctrl[:] = torch.where(m, self.default_dof_pos.expand(n, -1), s.ctrl)
        self._reset_objects(mask)
        s.refresh_kinematics()
        self._update_state()

        zero = torch.zeros((), device=dev)
        for buf in (self.actions, self.last_actions, self.last_last_actions, self.last_dof_vel):
            buf[:] = torch.where(m, zero, buf)
        self.last_root_vel[:] = torch.where(m, zero, self.last_root_vel)
        self.last_foot_pos[:] = torch.where(m[:, :, None], self.foot_pos, self.last_foot_pos)
        self.push_vel[:] = torch.where(m, zero, self.push_vel)
        self.episode_length_buf[:] = torch.where(mask, 0, self.episode_length_buf)
        for buf in self.episode_sums.values() if hasattr(self, "episode_sums") else ():
            buf[:] = torch.where(mask, zero, buf)
        self._reset_goals(mask)
        if self.critic_history is not None:
            self._critic_history_reset = mask.clone()

    def _log_episode_sums(self, mask: torch.Tensor, bad: torch.Tensor | None = None) -> None:
        # a world reset as bad (non-finite, overflowed) spent its last steps in a blown-up state: its
        # sums are garbage (one such world once logged a walking Error of 43 m/s among ~1) and stay
        # out of the logged means; Sim/bad_world_resets counts it
        good = ~bad if bad is not None else torch.ones_like(mask)
        for name, total in self.episode_sums.items():
            self.extras["log"][f"Episode_Reward/{name}"] = self._mean_of_ended(
                f"reward/{name}", total / self.cfg.env.episode_length_s, mask & good)
        if type(self).evaluation_error is not LeggedRobot.evaluation_error:
            # at each rollout's end, and where an episode ends early (a fall ends the rollout too)
            ended = (self.rollout_boundary() | mask) & good
            self.extras["log"]["Task/error"] = self._mean_of_ended("error", self.evaluation_error(), ended)

    def _mean_of_ended(self, key: str, values: torch.Tensor, ended: torch.Tensor) -> torch.Tensor:
        """Mean of `values` over the envs where `ended`, held until more end: rsl_rl averages a log
        value over every step, and a step where nothing ended would otherwise count as a zero. The
        buffer is updated in place so a captured step graph keeps it current."""
        if key not in self._ended_means:
            self._ended_means[key] = torch.zeros((), device=self.device)
        held = self._ended_means[key]
        count = ended.sum()
        held.copy_(torch.where(count > 0, (values * ended).sum() / count.clamp(min=1), held))
        return held

    # ============================================================================ observations
    def proprioception(self) -> torch.Tensor:
        """[q - q_default, dq * 0.05, last action, base angular velocity, projected gravity]: 3d + 6
        (envs/observations.py, which the sim-to-sim runner calls too)."""
        return obs_fn.proprioception(self.dof_pos, self.dof_vel, self.default_dof_pos, self.actions,
                                     self.base_ang_vel, self.projected_gravity, self.cfg.normalization.obs_scales)

    def _proprio_noise_std(self) -> torch.Tensor:
        ns, sc, level = self.cfg.noise.noise_scales, self.cfg.normalization.obs_scales, self.cfg.noise.noise_level
        d = self.num_dofs
        return torch.cat(
            (
                torch.full((d,), ns.dof_pos * sc.dof_pos),
                torch.full((d,), ns.dof_vel * sc.dof_vel),
                torch.zeros(d),
                torch.full((3,), ns.ang_vel * sc.ang_vel),
                torch.full((3,), ns.gravity * sc.gravity),
            )
        ).to(self.device) * level

    def _policy_observation(self, goal: torch.Tensor | None = None, proprio: torch.Tensor | None = None) -> torch.Tensor:
        """[goal | proprio] of the current state, with the training noise when it is on."""
        goal = self._goal_obs() if goal is None else goal
        proprio = self.proprioception() if proprio is None else proprio
        if self.cfg.noise.add_noise:
            if not hasattr(self, "_noise_std"):
                self._noise_std = self._proprio_noise_std()
            proprio = proprio + torch.randn_like(proprio) * self._noise_std
        return obs_fn.policy_observation(goal, proprio)

    def _compute_observations(self) -> None:
        proprio = self.proprioception()
        goal = self._goal_obs()
        critic_frame = torch.cat(
            (
                goal,
                proprio,
                self.base_lin_vel * self.cfg.normalization.obs_scales.lin_vel,
                self.foot_contact.float(),
                self.friction_coeffs,
                self.added_mass,
                self.push_vel,
                self._critic_extras(),
            ),
            dim=-1,
        )
        self.policy_obs = self._policy_observation(goal, proprio)

        k = self.cfg.env.critic_frame_stack
        if self.critic_history is None:
            self.critic_history = critic_frame[:, None].repeat(1, k, 1)
        else:
            self.critic_history = torch.cat((self.critic_history[:, 1:], critic_frame[:, None]), dim=1)
            # a new episode starts with its history filled by its first frame
            fresh = getattr(self, "_critic_history_reset", None)
            if fresh is not None:
                self.critic_history = torch.where(fresh[:, None, None], critic_frame[:, None], self.critic_history)
                self._critic_history_reset = None
        self.critic_obs = self.critic_history.reshape(self.num_envs, -1)

    def reset_envs(self, mask: torch.Tensor) -> None:
        """Reset the masked envs from outside the step (viewers), observations included."""
        self.reset_idx(mask)
        self._compute_observations()

    def redraw_goals(self, mask: torch.Tensor) -> None:
        """New goals (or commands) for the masked envs now, as at a reset (viewers)."""
        self._reset_goals(mask)
        self._compute_observations()

    def get_observations(self) -> TensorDict:
        return TensorDict(
            {"policy": self.policy_obs.clone(), "critic": self.critic_obs.clone(), CLOCK_GROUP: self.gait_clock(),
             **self._vision_groups()},
            batch_size=[self.num_envs],
            device=self.device,
        )

    def gait_phase(self) -> torch.Tensor:
        """(n,) episode time in gait cycles (rewards.cycle_time): walking's gait reference runs on it."""
        return self.episode_length_buf * self.dt / self.cfg.rewards.cycle_time

    def gait_clock(self) -> torch.Tensor:
        """(n, 2) [sin, cos] of 2 pi gait_phase(): the clock a walking skill with one is fed."""
        phase = 2 * math.pi * self.gait_phase()
        return torch.stack((torch.sin(phase), torch.cos(phase)), dim=1)

    def _vision_groups(self) -> dict:
        """cfg.vision's groups, rendered in the last step (envs/base/vision.py)."""
        return {} if self.vision is None else self.vision.groups()

    @property
    def goal_dim(self) -> int:
        return self._goal_obs().shape[1]

    # ============================================================================ heading frame
    def to_heading(self, v: torch.Tensor) -> torch.Tensor:
        """World vectors (n, 3) or (n, k, 3) in each robot's current heading frame."""
        yaw = self.heading if v.dim() == 2 else self.heading[:, None]
        return world_to_heading(yaw, v)

    def heading_to_world(self, v: torch.Tensor) -> torch.Tensor:
        yaw = self.heading if v.dim() == 2 else self.heading[:, None]
        return world_to_heading(-yaw, v)

    # ================================================================================= rewards
    @staticmethod
    def kernel(delta: torch.Tensor, k: float = 4.0) -> torch.Tensor:
        """exp(−k · mean |Δ|) over every dimension but the first: the reference's goal kernel."""
        return torch.exp(-k * delta.abs().flatten(1).mean(dim=1))

    def _prepare_rewards(self) -> None:
        self.reward_functions = {}
        for name in self.reward_scales:
            fn = getattr(self, f"_reward_{name}", None)
            if fn is None:
                raise AttributeError(f"{type(self).__name__} has a scale for '{name}' but no _reward_{name}()")
            self.reward_functions[name] = fn
        self.episode_sums = {name: torch.zeros(self.num_envs, device=self.device) for name in self.reward_scales}

    def _compute_reward(self, bad: torch.Tensor) -> None:
        """Sum of scaled terms; worlds flagged bad (non-finite, overflowed) get zero."""
        self.rew_buf = torch.zeros(self.num_envs, device=self.device)
        for name, fn in self.reward_functions.items():
            term = torch.where(bad, 0.0, fn() * self.reward_scales[name])
            self.rew_buf += term
            self.episode_sums[name] += term
        if self.cfg.rewards.only_positive_rewards:
            self.rew_buf = torch.clamp(self.rew_buf, min=0.0)

    # shared regularisers (legged_gym / SkillBlender definitions)
    def _reward_torques(self):
        """sum(tau^2) over actuators: torque penalty (negative scale)."""
        return torch.sum(self.torques**2, dim=1)

    def _reward_dof_vel(self):
        """sum(dq^2) over joints: joint velocity penalty (negative scale)."""
        return torch.sum(self.dof_vel**2, dim=1)

    def _reward_dof_acc(self):
        """sum(((dq_last - dq) / dt)^2) over joints: joint acceleration penalty (negative scale)."""
        return torch.sum(((self.last_dof_vel - self.dof_vel) / self.dt) ** 2, dim=1)

    def _reward_orientation(self):
        """0.5 * (exp(-10 * (|roll| + |pitch|)) + exp(-20 * |projected_gravity_xy|)): base kept upright."""
        roll_pitch = torch.abs(self.base_euler[:, :2]).sum(dim=1)
        return 0.5 * (torch.exp(-10.0 * roll_pitch) + torch.exp(-20.0 * torch.norm(self.projected_gravity[:, :2], dim=1)))

    def _reward_collision(self):
        """count of penalized_bodies with contact force |F| > 0.1 (0 if none): penalty (negative scale)."""
        if len(self.penalized_bodies) == 0:
            return torch.zeros(self.num_envs, device=self.device)
        forces = torch.norm(self.contact_forces[:, self.penalized_bodies], dim=-1)
        return (forces > 0.1).float().sum(dim=1)

    def _reward_action_smoothness(self):
        """sum((a - a_1)^2) + sum((a - 2*a_1 + a_2)^2) + 0.05 * sum(|a|): penalty (negative scale)."""
        a, a1, a2 = self.actions, self.last_actions, self.last_last_actions
        return (
            torch.sum((a - a1) ** 2, dim=1)
            + torch.sum((a - 2 * a1 + a2) ** 2, dim=1)
            + 0.05 * torch.sum(torch.abs(a), dim=1)
        )

    def _reward_base_acc(self):
        """exp(-3 * |root_vel_last - root_vel|), the 6-D free-joint velocity: small base acceleration."""
        return torch.exp(-3.0 * torch.norm(self.last_root_vel - self.root_vel, dim=1))

    def _reward_feet_distance(self):
        """0.5*(exp(-100|clamp(d-min_feet_dist,-0.5,0)|) + exp(-100|clamp(d-max_feet_dist,0,0.5)|)), d: feet xy."""
        d = torch.norm(self.foot_pos[:, 0, :2] - self.foot_pos[:, 1, :2], dim=1)
        r = self.cfg.rewards
        low = torch.exp(-100 * torch.abs(torch.clamp(d - r.min_feet_dist, -0.5, 0.0)))
        high = torch.exp(-100 * torch.abs(torch.clamp(d - r.max_feet_dist, 0.0, 0.5)))
        return 0.5 * (low + high)

    def _reward_feet_contact_forces(self):
        """sum over feet of clamp(|F| - max_contact_force, 0, 400): excess force penalty (negative scale)."""
        forces = torch.norm(self.contact_forces[:, self.foot_bodies], dim=-1)
        return torch.clamp(forces - self.cfg.rewards.max_contact_force, 0.0, 400.0).sum(dim=1)

    def _reward_default_joint_pos(self):
        """exp(-100 * clamp(|dq_hip_L| + |dq_hip_R| - 0.1, 0, 50)) - 0.01 * |dq|; dq_hip: hip yaw/roll q - q0."""
        if not hasattr(self, "_hip_yaw_roll_idx"):
            idx = self.joint_group("hip_yaw_roll")
            self._hip_yaw_roll_idx = torch.as_tensor(idx, device=self.device)
            self._left_mask = torch.as_tensor(["left" in self.dof_names[i] for i in idx], device=self.device)
        dq = self.dof_pos - self.default_dof_pos
        hips = dq[:, self._hip_yaw_roll_idx]
        y = torch.norm(hips * self._left_mask, dim=1) + torch.norm(hips * ~self._left_mask, dim=1)
        return torch.exp(-100 * torch.clamp(y - 0.1, 0, 50)) - 0.01 * torch.norm(dq, dim=1)

    def _reward_upper_body_pos(self):
        """exp(-4 * mean|q - q_default|) over rewards.upper_body_joint_groups (kernel): upper body at default."""
        if not hasattr(self, "_upper_body_idx"):
            self._upper_body_idx = torch.as_tensor(self._upper_body_joints(), device=self.device)
        return self.kernel(self.dof_pos[:, self._upper_body_idx] - self.default_dof_pos[self._upper_body_idx])

    def _upper_body_joints(self) -> list[int]:
        """The joint groups `rewards.upper_body_joint_groups` names (waist and arms; reaching: waist)."""
        return sorted({i for g in self.cfg.rewards.upper_body_joint_groups for i in self.joint_group(g)})

    def joint_group(self, group: str) -> list[int]:
        """Indices (in dof order) of the joints of `asset.joint_groups[group]`."""
        keys = self.cfg.asset.joint_groups.get(group)
        if keys is None:
            raise KeyError(f"no joint group '{group}' in asset.joint_groups ({', '.join(self.cfg.asset.joint_groups)})")
        return [i for i, n in enumerate(self.dof_names) if any(k in n for k in keys)]

    # ============================================================================== evaluation
    def evaluation_error(self) -> torch.Tensor:
        """(num_envs,) the env's Error now, in its own units (metres, m/s, rad); read by evaluate.py
        at the steps where `rollout_boundary()` is True."""
        raise NotImplementedError(f"{type(self).__name__} defines no evaluation_error()")

    def idle_error(self) -> float | None:
        """The mean Error a policy gets by holding its pose, where that is well above what the skill
        should reach (stepping: feet kept at home); the stop rule's plateau does not count evaluations
        at or above it. None: no such level."""
        return None

    def evaluation_step_errors(self) -> dict[str, torch.Tensor]:
        """Errors (num_envs,) of this step that evaluate.py averages over every step beside the
        Error (walking: the reference's per-step velocity errors); none by default."""
        return {}

    def rollout_boundary(self) -> torch.Tensor:
        """(num_envs,) True on the step after which a rollout ends: by default the last step of an
        episode (the next step times out)."""
        return self.episode_length_buf >= self.max_episode_length - 1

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

    def _push_robots(self, mask: torch.Tensor) -> None:
        """Set the base velocity of the masked envs to a random one (the reference's push)."""
        dr, n = self.cfg.domain_rand, self.num_envs
        lin = dr.max_push_vel_xy * (2 * torch.rand(n, 2, device=self.device) - 1)
        ang = dr.max_push_ang_vel * (2 * torch.rand(n, 3, device=self.device) - 1)
        m = mask[:, None]
        qvel = self.sim.qvel
        qvel[:, 0:2] = torch.where(m, lin, qvel[:, 0:2])
        qvel[:, 3:6] = torch.where(m, ang, qvel[:, 3:6])
        self.push_vel[:] = torch.where(m, torch.cat((lin, ang), dim=1), self.push_vel)

    def _reset_goals(self, mask: torch.Tensor) -> None:
        """Skills and tasks draw new goals for the masked envs here."""

    def _goal_obs(self) -> torch.Tensor:
        """The goal that comes first in the policy observation (relative, heading frame)."""
        return torch.zeros(self.num_envs, 0, device=self.device)

    def goal_markers(self) -> torch.Tensor:
        """(n, k, 3) world points of each env's current goal, which videos and the viewer draw;
        k = 0 where the goal is no point (walking's velocity command)."""
        return torch.zeros(self.num_envs, 0, 3, device=self.device)

    def _critic_extras(self) -> torch.Tensor:
        return torch.zeros(self.num_envs, 0, device=self.device)
