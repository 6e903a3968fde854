"""Names to ids in a simulator's MjModel: what both simulators (MuJoCo Warp's and plain MuJoCo's)
answer the same way, since they hold the same scene."""

from __future__ import annotations

import mujoco
import numpy as np


class ModelLookup:
    mj_model: mujoco.MjModel

    def names(self, obj: mujoco.mjtObj, count: int) -> list[str]:
        return [mujoco.mj_id2name(self.mj_model, obj, i) or "" for i in range(count)]

    def body_names(self) -> list[str]:
        return self.names(mujoco.mjtObj.mjOBJ_BODY, self.mj_model.nbody)

    def body_id(self, name: str) -> int:
        i = mujoco.mj_name2id(self.mj_model, mujoco.mjtObj.mjOBJ_BODY, name)
        if i < 0:
            raise KeyError(f"no body named '{name}' in the model")
        return i

    def site_id(self, name: str) -> int:
        i = mujoco.mj_name2id(self.mj_model, mujoco.mjtObj.mjOBJ_SITE, name)
        if i < 0:
            raise KeyError(f"no site named '{name}' in the model")
        return i

    def joint_axes(self, names: list[str]) -> np.ndarray:
        """(len(names), 3) each joint's axis in its body frame."""
        return np.stack([self.mj_model.joint(n).axis.copy() for n in names])

    def actuated_joints(self) -> tuple[list[str], np.ndarray, np.ndarray]:
        """Names, qpos addresses and dof addresses of the joints driven by actuators, in ctrl order."""
        m = self.mj_model
        joint_ids = [int(m.actuator_trnid[i, 0]) for i in range(m.nu)]
        names = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, j) for j in joint_ids]
        return names, m.jnt_qposadr[joint_ids].copy(), m.jnt_dofadr[joint_ids].copy()
