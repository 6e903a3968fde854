"""The second simulator a policy is checked in: MuJoCo's own C engine on the CPU, one MjData per
world, with no MuJoCo Warp anywhere.

`PlainSimulator` answers the env exactly as `Simulator` does (the same torch views, `step()`,
`forward()`, `refresh_kinematics()`, `reset_worlds()`, `bad_worlds()`, ...), so an env built with
`sim.backend = "mujoco"` runs its own observation, action, reward, termination and goal code on the
plain engine's state: one implementation of the robot's logic, two simulators (sim2sim.py).

The torch views are float32 copies of the float64 MjData arrays, so the env's arithmetic is the
same as under Warp. Between calls they are the truth: each call first writes into MjData what the
env changed (only the changed entries of qpos and qvel, so untouched state keeps its float64
precision), runs the engine, then reads everything back.
"""

from __future__ import annotations

import copy

import mujoco
import numpy as np
import torch

from humanoid_gym.sim.lookup import ModelLookup
from humanoid_gym.utils.errors import UserError

# the Data fields the envs read or write (simulator.DATA_VIEWS less Warp's overflow bookkeeping)
STATE_VIEWS = ("qpos", "qvel", "ctrl", "xpos", "site_xpos", "cfrc_ext", "actuator_force")

# MuJoCo resets a world whose acceleration blew up (and warns); a full arena drops contacts. Either
# leaves a state that must not be learnt from or scored, as an overflow under Warp.
_BAD_WARNINGS = tuple(int(w) for w in (mujoco.mjtWarning.mjWARN_BADQPOS, mujoco.mjtWarning.mjWARN_BADQVEL,
                                       mujoco.mjtWarning.mjWARN_BADQACC, mujoco.mjtWarning.mjWARN_CONTACTFULL,
                                       mujoco.mjtWarning.mjWARN_CNSTRFULL))


class PlainSimulator(ModelLookup):
    """`num_worlds` copies of one MjModel, each with its own MjModel (per-world friction and masses)
    and MjData, stepped one after the other by `mujoco.mj_step` on the CPU."""

    use_graphs = False

    def __init__(self, mj_model: mujoco.MjModel, num_worlds: int, device: str, decimation: int,
                 batched_fields: tuple[str, ...] = ("geom_friction", "body_mass"), **_warp_only) -> None:
        self.device = torch.device(device)
        if self.device.type != "cpu":
            raise UserError(f"sim.backend 'mujoco' (plain MuJoCo) steps on the CPU: use --device=cpu, not {device}")
        self.mj_model, self.num_worlds, self.decimation = mj_model, num_worlds, decimation
        self.models = [copy.deepcopy(mj_model) for _ in range(num_worlds)]
        self.datas = [mujoco.MjData(m) for m in self.models]
        n = num_worlds
        shapes = {"qpos": (mj_model.nq,), "qvel": (mj_model.nv,), "ctrl": (mj_model.nu,), "xpos": (mj_model.nbody, 3),
                  "site_xpos": (mj_model.nsite, 3), "cfrc_ext": (mj_model.nbody, 6), "actuator_force": (mj_model.nu,)}
        for name in STATE_VIEWS:
            setattr(self, name, torch.zeros(n, *shapes[name]))
        self.body_mass = torch.as_tensor(mj_model.body_mass, dtype=torch.float32).repeat(n, 1)
        self.geom_friction = torch.as_tensor(mj_model.geom_friction, dtype=torch.float32).repeat(n, 1, 1)
        self._written = {}  # qpos / qvel as last read back: what the env changed since differs from it
        self._bad = torch.zeros(n, dtype=torch.bool)
        for d in self.datas:
            mujoco.mj_forward(mj_model, d)
        self._read()

    # ----------------------------------------------------------------------- torch <-> MjData
    def _write(self) -> None:
        for i, (m, d) in enumerate(zip(self.models, self.datas)):
            for name in ("qpos", "qvel"):
                now = getattr(self, name)[i].numpy()
                changed = now != self._written[name][i]
                if changed.any():
                    getattr(d, name)[changed] = now[changed]
            d.ctrl[:] = self.ctrl[i].numpy()
            m.geom_friction[:] = self.geom_friction[i].numpy()

    def _read(self) -> None:
        for name in STATE_VIEWS:
            getattr(self, name).copy_(torch.from_numpy(np.stack([getattr(d, name) for d in self.datas])))
        self._written = {name: getattr(self, name).numpy().copy() for name in ("qpos", "qvel")}

    def _run(self, engine_call) -> None:
        self._write()
        for m, d in zip(self.models, self.datas):
            engine_call(m, d)
        self._read()

    # ------------------------------------------------------------------------------------- API
    def step(self) -> None:
        """`decimation` physics steps with the current `ctrl` (the PD lives in the actuators)."""
        def steps(m, d):
            before = [d.warning[w].number for w in _BAD_WARNINGS]
            for _ in range(self.decimation):
                mujoco.mj_step(m, d)
            # per-body contact forces (cfrc_ext) are not an output of mj_step; the env ends an
            # episode on them, so they are computed as Warp's step does (run_rne_postconstraint)
            mujoco.mj_rnePostConstraint(m, d)
            return [d.warning[w].number for w in _BAD_WARNINGS] != before

        self._write()
        for i, (m, d) in enumerate(zip(self.models, self.datas)):
            if steps(m, d):
                self._bad[i] = True
        self._read()

    def forward(self) -> None:
        """Recompute derived quantities (xpos, site_xpos, contact forces, ...) after writing qpos/qvel."""
        def forward(m, d):
            mujoco.mj_forward(m, d)
            mujoco.mj_rnePostConstraint(m, d)

        self._run(forward)

    def refresh_kinematics(self) -> None:
        """Body and site poses from qpos only (as Simulator.refresh_kinematics)."""
        self._run(mujoco.mj_kinematics)

    def reset_worlds(self, mask: torch.Tensor) -> None:
        """Reset the masked worlds to qpos0 / zero velocity; the caller writes its own initial state
        and calls `forward()` (or `refresh_kinematics()`)."""
        self._write()
        for i in torch.nonzero(mask.cpu()).flatten().tolist():
            mujoco.mj_resetData(self.models[i], self.datas[i])
            self._bad[i] = False
        self._read()

    def bad_worlds(self) -> torch.Tensor:
        """Worlds whose state is non-finite, or that MuJoCo reset or cut short in the last step."""
        finite = torch.isfinite(self.qpos).all(dim=1) & torch.isfinite(self.qvel).all(dim=1)
        return ~finite | self._bad

    def deepest_contact(self) -> torch.Tensor:
        """(num_worlds,) the most negative contact distance [m] of each world (+inf without contacts)."""
        return torch.tensor([float(d.contact.dist[:d.ncon].min()) if d.ncon else float("inf") for d in self.datas])

    def set_const(self) -> None:
        """Recompute model constants after editing the per-world masses."""
        self._write()
        for i, (m, d) in enumerate(zip(self.models, self.datas)):
            m.body_mass[:] = self.body_mass[i].numpy()
            qpos, qvel = d.qpos.copy(), d.qvel.copy()
            mujoco.mj_setConst(m, d)
            d.qpos[:], d.qvel[:] = qpos, qvel
            mujoco.mj_forward(m, d)
        self._read()

    def host_state(self, world: int = 0) -> mujoco.MjData:
        """The world's MjData itself (videos, the viewer)."""
        return self.datas[world]

    def add_stage(self, name: str, fn) -> None:
        raise UserError("the head camera renders with MuJoCo Warp: vision observations need sim.backend 'warp'")
