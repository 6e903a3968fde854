"""One world in MuJoCo's own C engine on the CPU: the second simulator a policy is checked in.

Same scene as training (`build_scene`: robot MJCF, ground, position actuators with the same gains),
but stepped by `mujoco.mj_step` at its own timestep and solver settings, with no MuJoCo Warp
anywhere. State is handed out as numpy arrays of the one MjData; the caller turns them into the
observation with the same functions the envs use (envs/observations.py).
"""

from __future__ import annotations

import mujoco
import numpy as np

from humanoid_gym.sim.scene import build_scene


class PlainWorld:
    def __init__(self, robot_file: str, timestep: float, substeps: int, integrator: str, cone: str,
                 iterations: int, ls_iterations: int, ground_friction: float, root_height: float) -> None:
        self.mj_model = build_scene(robot_file, timestep=timestep, integrator=integrator, cone=cone,
                                    iterations=iterations, ls_iterations=ls_iterations,
                                    ground_friction=ground_friction, root_height=root_height)
        self.data = mujoco.MjData(self.mj_model)
        self.substeps = substeps
        m = self.mj_model
        joint_ids = [int(m.actuator_trnid[i, 0]) for i in range(m.nu)]
        self.dof_names = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, j) for j in joint_ids]
        self.dof_qpos_idx = m.jnt_qposadr[joint_ids].copy()
        self.dof_qvel_idx = m.jnt_dofadr[joint_ids].copy()
        self.body_names = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, i) or "" for i in range(m.nbody)]

    def site_id(self, name: str) -> int:
        i = mujoco.mj_name2id(self.mj_model, mujoco.mjtObj.mjOBJ_SITE, name)
        if i < 0:
            raise KeyError(f"no site '{name}' in the model")
        return i

    def set_state(self, qpos: np.ndarray, qvel: np.ndarray, ctrl: np.ndarray) -> None:
        d = self.data
        mujoco.mj_resetData(self.mj_model, d)
        d.qpos[:], d.qvel[:], d.ctrl[:] = qpos, qvel, ctrl
        mujoco.mj_forward(self.mj_model, d)
        mujoco.mj_rnePostConstraint(self.mj_model, d)

    def step(self, ctrl: np.ndarray) -> None:
        """One policy step: `substeps` physics steps at the PD targets `ctrl`."""
        d = self.data
        d.ctrl[:] = ctrl
        for _ in range(self.substeps):
            mujoco.mj_step(self.mj_model, d)
        # per-body contact forces (cfrc_ext) are not part of mj_step's outputs; training reads them
        # to end an episode on a forbidden contact, so they are computed the same way here
        mujoco.mj_rnePostConstraint(self.mj_model, d)

    def is_finite(self) -> bool:
        return bool(np.isfinite(self.data.qpos).all() and np.isfinite(self.data.qvel).all())

    def host_state(self, world: int = 0) -> mujoco.MjData:
        """The MjData itself, so render.WorldVideo can film this world as it films a Simulator's."""
        return self.data
