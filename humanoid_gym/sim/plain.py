"""MuJoCo's own C engine on the CPU, every world in one batched call (`mujoco.batch`, MuJoCo 4.0's
thread pool of simulations): the CPU training path (`sim.backend = "mujoco"`) and the second
simulator sim2sim.py checks a policy in.

`PlainSimulator` answers the env exactly as `Simulator` does (the same torch views, `step()`,
`forward()`, `refresh_kinematics()`, `reset_worlds()`, `bad_worlds()`, ...), so an env built with
`sim.backend = "mujoco"` runs its own observation, action, reward, termination and goal code on the
C engine's state: one implementation of the robot's logic, two simulators.

The worlds' states live in the batch's float64 rows; the torch views are float32 copies, so the
env's arithmetic is the same as under Warp. Between calls the views are the truth: each call first
writes into the rows what the env changed (only the changed entries of qpos and qvel, so untouched
state keeps its float64 precision), runs the engine on `sim.threads` threads (the GIL released),
then reads everything back, all of it whole-array numpy, without a Python loop over worlds.
"""

from __future__ import annotations

import mujoco
import mujoco.batch
import numpy as np
import torch

from humanoid_gym.sim.lookup import ModelLookup
from humanoid_gym.sim.state_bounds import unphysical
from humanoid_gym.utils.errors import UserError

# the Data fields the envs read or write (simulator.DATA_VIEWS less Warp's overflow bookkeeping)
STATE_VIEWS = ("qpos", "qvel", "ctrl")
DERIVED_VIEWS = ("xpos", "site_xpos", "cfrc_ext", "actuator_force")

# MuJoCo resets a world whose acceleration blew up (and warns); a full arena drops contacts. Either
# leaves a state that must not be learnt from or scored, as an overflow under Warp.
_BAD_WARNINGS = [int(w) for w in (mujoco.mjtWarning.mjWARN_BADQPOS, mujoco.mjtWarning.mjWARN_BADQVEL,
                                  mujoco.mjtWarning.mjWARN_BADQACC, mujoco.mjtWarning.mjWARN_CONTACTFULL,
                                  mujoco.mjtWarning.mjWARN_CNSTRFULL)]
_STAGE = mujoco.mjtStage


class PlainSimulator(ModelLookup):
    """`num_worlds` simulations of one MjModel in a `mujoco.batch.Batch`, with per-world friction
    and masses, stepped by MuJoCo's C engine on `threads` threads."""

    use_graphs = False

    def __init__(self, mj_model: mujoco.MjModel, num_worlds: int, device: str, decimation: int,
                 batched_fields: tuple[str, ...] = ("geom_friction", "body_mass", "body_inertia"), threads: int = 1,
                 **_warp_only) -> None:
        self.device = torch.device(device)
        if self.device.type != "cpu":
            raise UserError(f"sim.backend 'mujoco' (MuJoCo's C engine) steps on the CPU: use --device=cpu, not {device}")
        if mj_model.nsensor == 0:
            raise ValueError("PlainSimulator needs build_scene(contact_force_sensor=True): without a sensor that "
                             "asks for them, MuJoCo's step leaves the contact forces (cfrc_ext) at zero")
        self.mj_model, self.num_worlds, self.decimation = mj_model, num_worlds, decimation
        self.batch = mujoco.batch.Batch(mj_model, nsim=num_worlds, nthread=int(threads))
        self._rows = {name: self.batch.bind(name) for name in STATE_VIEWS + DERIVED_VIEWS}
        for name in STATE_VIEWS + DERIVED_VIEWS:
            setattr(self, name, torch.zeros(self._rows[name].shape, dtype=torch.float32))
        self._model_rows = {name: self.batch.expand(name) for name in ("geom_friction", "body_mass", "body_inertia")}
        self.body_mass = torch.as_tensor(mj_model.body_mass, dtype=torch.float32).repeat(num_worlds, 1)
        self.body_inertia = torch.as_tensor(mj_model.body_inertia, dtype=torch.float32).repeat(num_worlds, 1, 1)
        self.geom_friction = torch.as_tensor(mj_model.geom_friction, dtype=torch.float32).repeat(num_worlds, 1, 1)
        self._friction_written = self.geom_friction.numpy().copy()
        self._written = {}  # qpos / qvel as last read back: what the env changed since differs from it
        self._bad = torch.zeros(num_worlds, dtype=torch.bool)
        self._host_models: dict[int, mujoco.MjModel] = {}  # host_state's per-world models, until they change
        self.batch.reset()
        self._read()

    # ----------------------------------------------------------------------- torch <-> the rows
    def _write(self) -> None:
        for name in ("qpos", "qvel"):
            now = getattr(self, name).numpy()
            changed = now != self._written[name]
            if changed.any():
                self._rows[name][changed] = now[changed]
        self._rows["ctrl"][:] = self.ctrl.numpy()
        friction = self.geom_friction.numpy()
        if not np.array_equal(friction, self._friction_written):
            self._model_rows["geom_friction"][:] = friction
            self._friction_written = friction.copy()
            self._host_models.clear()

    def _read(self) -> None:
        for name in STATE_VIEWS + DERIVED_VIEWS:
            getattr(self, name).copy_(torch.from_numpy(np.asarray(self._rows[name], dtype=np.float32)))
        self._written = {name: getattr(self, name).numpy().copy() for name in ("qpos", "qvel")}

    def _bad_warning_counts(self) -> np.ndarray:
        return self.batch.warning[:, _BAD_WARNINGS, 1].copy()  # (worlds, warnings): mjWarningStat.number

    # ------------------------------------------------------------------------------------- API
    def step(self) -> None:
        """`decimation` physics steps with the current `ctrl` (the PD lives in the actuators).
        As under Warp, the derived fields (poses, contact forces) are those of the last substep's
        forward pass."""
        self._write()
        before = self._bad_warning_counts()
        try:
            self.batch.step(nstep=self.decimation)
        except mujoco.batch.SimulationError as e:  # those worlds kept their state: bad, as a blow-up is
            self._bad[torch.as_tensor(e.ids, dtype=torch.long)] = True
        self._bad |= torch.from_numpy((self._bad_warning_counts() != before).any(axis=1))
        self._read()

    def forward(self) -> None:
        """Recompute derived quantities (xpos, site_xpos, contact forces, ...) after writing qpos/qvel."""
        self._write()
        self.batch.forward(stage=_STAGE.mjSTAGE_ACC)
        self._read()

    def refresh_kinematics(self) -> None:
        """Body and site poses from qpos (as Simulator.refresh_kinematics)."""
        self._write()
        self.batch.forward(stage=_STAGE.mjSTAGE_POS)
        self._read()

    def reset_worlds(self, mask: torch.Tensor) -> None:
        """Reset the masked worlds to qpos0 / zero velocity; the caller writes its own initial state
        and calls `forward()` (or `refresh_kinematics()`)."""
        ids = torch.nonzero(mask.cpu()).flatten().numpy().astype(np.int32)
        if len(ids) == 0:
            return
        self._write()
        self.batch.reset(ids, stage=_STAGE.mjSTAGE_NONE)
        self._bad[torch.from_numpy(ids).long()] = False
        self._read()

    def bad_worlds(self) -> torch.Tensor:
        """Worlds whose state has left physics (state_bounds.unphysical), or that MuJoCo reset or cut
        short in the last step."""
        return unphysical(self.qpos, self.qvel) | self._bad

    def deepest_contact(self) -> torch.Tensor:
        """(num_worlds,) the most negative contact distance [m] of each world (+inf without contacts);
        contacts live in each MjData's arena, so this materialises every world (tests and tools)."""
        return torch.tensor([float(d.contact.dist[:d.ncon].min()) if d.ncon else float("inf")
                             for d in (self.host_state(i) for i in range(self.num_worlds))])

    def set_const(self) -> None:
        """Recompute model constants after editing the per-world masses."""
        self._write()
        self._model_rows["body_mass"][:] = self.body_mass.numpy()
        self._model_rows["body_inertia"][:] = self.body_inertia.numpy()
        self.batch.set_const()
        self._host_models.clear()
        self.batch.forward(stage=_STAGE.mjSTAGE_ACC)
        self._read()

    def host_state(self, world: int = 0) -> mujoco.MjData:
        """One world as an MjData with its derived quantities (videos, the viewer)."""
        self._write()
        if world not in self._host_models:
            self._host_models[world] = self.batch.get_model(world)
        model = self._host_models[world]
        data = self.batch.get_data(world)
        mujoco.mj_forward(model, data)
        return data

    def add_stage(self, name: str, fn) -> None:
        raise UserError("the head camera renders with MuJoCo Warp: vision observations need sim.backend 'warp'")
