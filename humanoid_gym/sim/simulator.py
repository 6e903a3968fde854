"""N worlds of MuJoCo Warp on one device, seen from torch without copies.

The env never touches warp arrays: it reads and writes the torch views exposed here, calls
`step()` (decimation physics steps, one captured graph on CUDA), `reset_worlds(mask)` and
`forward()`. Views alias warp memory, so they stay valid for the life of the simulator; nothing
here rebinds a data array, which would silently detach a captured graph.
"""

from __future__ import annotations

import gc
import os
import sys
from contextlib import contextmanager

import mujoco
import mujoco_warp as mjw
import torch
import warp as wp

from humanoid_gym.sim.lookup import ModelLookup
from humanoid_gym.sim.memory import check_fits, size_text, world_bytes
from humanoid_gym.sim.state_bounds import unphysical
from humanoid_gym.utils.cli import is_verbose


def _init_warp_quietly() -> None:
    """Start Warp without its banner, its per-kernel "Module ... load" lines and, on a machine without
    CUDA, the driver warning its C++ side prints to stderr; HUMANOID_GYM_VERBOSE=1 shows them all."""
    if is_verbose():
        wp.init()
        return
    wp.config.quiet = True
    if hasattr(wp.config, "log_level"):  # warp >= 1.20 logs module loads at INFO
        wp.config.log_level = wp.LOG_WARNING
    sys.stderr.flush()
    saved = os.dup(2)
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), 2)
            wp.init()
    finally:
        os.dup2(saved, 2)
        os.close(saved)

# Buffer overflows corrupt a world's contacts or constraints; solver iteration limits do not.
BUFFER_OVERFLOWS = int(
    mjw.OverflowType.NEFC
    | mjw.OverflowType.NJMAX_NNZ
    | mjw.OverflowType.BROADPHASE
    | mjw.OverflowType.NARROWPHASE
    | mjw.OverflowType.CCD
    | mjw.OverflowType.HFIELD
    | mjw.OverflowType.CONTACT_MATCH
    | mjw.OverflowType.NVMAX
    | mjw.OverflowType.EPA_HORIZON
)


# the Data fields the envs read or write, exposed as torch views of the same name
DATA_VIEWS = ("qpos", "qvel", "ctrl", "xpos", "site_xpos", "cfrc_ext", "actuator_force", "overflow", "nacon")


@contextmanager
def _gc_paused():
    # destructors of stale warp objects must not be recorded into a graph being captured
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()


class Simulator(ModelLookup):
    """`num_worlds` copies of one MjModel stepped together on `device` ("cpu" or "cuda[:i]")."""

    def __init__(
        self,
        mj_model: mujoco.MjModel,
        num_worlds: int,
        device: str,
        decimation: int,
        nconmax: int,
        njmax: int,
        batched_fields: tuple[str, ...] = (),
        use_graphs: bool = True,
        threads: int = 1,  # (Warp's CPU kernels run on the calling thread; torch's pool is set by the env)
    ) -> None:
        _init_warp_quietly()
        self.mj_model = mj_model
        self.num_worlds = num_worlds
        self.decimation = decimation
        self.device = torch.device(device)
        # before anything is allocated: too many worlds would otherwise grow until the kernel kills us
        per_world = world_bytes(mj_model, nconmax, njmax, batched_fields)
        check_fits(per_world * num_worlds + mj_model.nbuffer, self.device,
                   f"the simulation of {num_worlds:,} worlds ({size_text(per_world)} a world)",
                   "use fewer worlds (--num_envs)")
        self.wp_device = wp.get_device("cpu" if self.device.type == "cpu" else f"cuda:{self.device.index or 0}")
        with wp.ScopedDevice(self.wp_device):
            self.model = mjw.put_model(mj_model, batch_sizes={name: num_worlds for name in batched_fields})
            # cfrc_ext (contact forces per body) is only filled when rne_postconstraint runs
            self.model.opt.run_rne_postconstraint = True
            # overflows are detected and counted per world instead of printed every step
            self.model.opt.warn_overflow = 0
            self.data = mjw.make_data(mj_model, nworld=num_worlds, nconmax=nconmax, njmax=njmax)
            self._reset_mask_wp = wp.zeros(num_worlds, dtype=bool)

        for name in DATA_VIEWS:
            setattr(self, name, wp.to_torch(getattr(self.data, name)))
        self.reset_mask = wp.to_torch(self._reset_mask_wp)
        self._contact_dist = wp.to_torch(self.data.contact.dist)
        self._contact_world = wp.to_torch(self.data.contact.worldid)
        self.body_mass = wp.to_torch(self.model.body_mass)
        self.body_inertia = wp.to_torch(self.model.body_inertia)
        self.geom_friction = wp.to_torch(self.model.geom_friction)

        self.use_graphs = use_graphs
        self._graphs: dict[str, object] = {}
        self._torch_capture_stream = None
        self._stages: dict[str, object] = {}  # add_stage's, recaptured with the others
        if use_graphs:
            self._capture_all()

    # ----------------------------------------------------------------------------------- graphs
    def _physics_steps(self) -> None:
        for _ in range(self.decimation):
            mjw.step(self.model, self.data)

    def _forward(self) -> None:
        mjw.forward(self.model, self.data)

    def _kinematics(self) -> None:
        mjw.kinematics(self.model, self.data)

    def _reset_masked(self) -> None:
        mjw.reset_data(self.model, self.data, reset=self._reset_mask_wp)

    def _capture_all(self) -> None:
        """Capture step, forward and reset; CUDA graphs on GPU, Warp's API capture on CPU."""
        # compile every kernel outside capture first (module loading cannot be captured)
        with wp.ScopedDevice(self.wp_device):
            stages = (
                ("step", self._physics_steps),
                ("forward", self._forward),
                ("kinematics", self._kinematics),
                ("reset", self._reset_masked),
            )
            for name, fn in (*stages, *self._stages.items()):
                if not self._capture(name, fn):
                    break
            self.reset_mask.zero_()
            self._reset_masked_all()

    def _capture(self, name: str, fn) -> bool:
        fn()
        try:
            with _gc_paused(), wp.ScopedCapture() as capture:
                fn()
            self._graphs[name] = capture.graph
            return True
        except Exception:  # capture unsupported here: run the kernels directly
            self._graphs.clear()
            self.use_graphs = False
            return False

    def _run(self, name: str, fn) -> None:
        graph = self._graphs.get(name)
        with wp.ScopedDevice(self.wp_device):
            if self._torch_capture_stream is not None:
                # inside a torch CUDA graph being recorded: record the warp work on its stream. Warp's
                # current stream must be that stream too (ScopedCapture does not set it): mujoco_warp
                # allocates and runs its solver's conditional loop on the current stream, and a
                # synchronising stream switch would tie the capture to uncaptured work
                stream = self._torch_capture_stream
                with (wp.ScopedStream(stream, sync_enter=False, sync_exit=False),
                      wp.ScopedCapture(stream=stream, external=True)):
                    fn()
            elif graph is not None:
                wp.capture_launch(graph)
            else:
                fn()

    @contextmanager
    def torch_stream_capture(self, graph: "torch.cuda.CUDAGraph"):
        """Record torch ops and this simulator's warp work, in program order, into one CUDA graph."""
        side = torch.cuda.Stream(self.device)
        side.wait_stream(torch.cuda.current_stream(self.device))
        try:
            with _gc_paused(), torch.cuda.graph(graph, stream=side):
                self._torch_capture_stream = wp.stream_from_torch(side)
                yield
        finally:
            self._torch_capture_stream = None
            torch.cuda.current_stream(self.device).wait_stream(side)

    def _reset_masked_all(self) -> None:
        self.reset_mask.fill_(True)
        self._run("reset", self._reset_masked)
        self._run("forward", self._forward)
        self.reset_mask.zero_()

    def add_stage(self, name: str, fn) -> None:
        """`run_stage(name)` runs `fn` (warp work on this simulator's model and data, e.g. the
        cameras' render) as a captured graph, as `step` is, and inside a recorded env step."""
        self._stages[name] = fn
        with wp.ScopedDevice(self.wp_device):
            if self.use_graphs:
                self._capture(name, fn)
            else:
                fn()  # compiles its kernels now, not in the first env step

    def run_stage(self, name: str) -> None:
        self._run(name, self._stages[name])

    # ------------------------------------------------------------------------------------- API
    def step(self) -> None:
        """`decimation` physics steps with the current `ctrl` (the PD lives in the actuators)."""
        self._run("step", self._physics_steps)

    def forward(self) -> None:
        """Recompute derived quantities (xpos, site_xpos, contact forces, ...) after writing qpos/qvel."""
        self._run("forward", self._forward)

    def refresh_kinematics(self) -> None:
        """Body and site poses from qpos only: all a freshly reset world needs before its first
        observation, at a fraction of a full forward (the next step recomputes everything)."""
        self._run("kinematics", self._kinematics)

    def reset_worlds(self, mask: torch.Tensor) -> None:
        """Reset the worlds where `mask` is True to qpos0 / zero velocity, clearing contacts,
        warm starts and overflow flags. The caller then writes its own initial state and calls
        `forward()`."""
        self.reset_mask.copy_(mask)
        self._run("reset", self._reset_masked)

    def bad_worlds(self) -> torch.Tensor:
        """Worlds whose state has left physics (state_bounds.unphysical) or whose contact/constraint
        buffers overflowed."""
        return unphysical(self.qpos, self.qvel) | ((self.overflow & BUFFER_OVERFLOWS) != 0)

    def deepest_contact(self) -> torch.Tensor:
        """(num_worlds,) the most negative contact distance [m] of each world's contacts of the last
        physics step (+inf without contacts). No host sync: the live contacts are masked, not sliced."""
        live = torch.arange(self._contact_dist.shape[0], device=self.device) < self.nacon[0]
        dist = torch.where(live, self._contact_dist, torch.inf)
        world = torch.where(live, self._contact_world, 0).long()
        deepest = torch.full((self.num_worlds,), torch.inf, device=self.device)
        return deepest.scatter_reduce(0, world, dist, "amin")

    def set_const(self) -> None:
        """Recompute model constants after editing batched mass fields."""
        with wp.ScopedDevice(self.wp_device):
            mjw.set_const(self.model, self.data)
        if self.use_graphs:
            self._graphs.clear()
            self._capture_all()

    def host_state(self, world: int = 0) -> mujoco.MjData:
        """A host MjData copy of one world (video, debugging); not for the training loop."""
        mjd = mujoco.MjData(self.mj_model)
        mjw.get_data_into(mjd, self.mj_model, self.data, world_id=world)
        return mjd


class CapturedStep:
    """`step(x)`: a function of one tensor that runs torch ops and `sim`'s warp work (an env's whole
    policy step), recorded as one CUDA graph and replayed.

    The first `warmup` calls run eagerly, so that buffers created lazily exist before recording;
    the next call is recorded with `x` copied into a static input. Off CUDA, when not `enabled`, or
    once an op has refused capture, every call runs eagerly. `drop()` discards the graph when state
    was changed outside it (it is recorded again `warmup` calls later).
    """

    def __init__(self, sim: Simulator, fn, enabled: bool, warmup: int = 3) -> None:
        self.sim, self.fn, self.warmup = sim, fn, warmup
        self.enabled = enabled and sim.device.type == "cuda"
        self.graph = None
        self._eager_calls = 0
        self._input = None

    @property
    def captured(self) -> bool:
        return self.graph is not None

    def __call__(self, x: torch.Tensor) -> None:
        if self.graph is not None:
            self._input.copy_(x)
            self.graph.replay()
            return
        self.fn(x)
        self._eager_calls += 1
        if self.enabled and self._eager_calls == self.warmup:
            self._capture(x)

    def _capture(self, x: torch.Tensor) -> None:
        self._input = x.clone()
        graph = torch.cuda.CUDAGraph()
        try:
            with self.sim.torch_stream_capture(graph):
                self.fn(self._input)
        except Exception as e:  # an op that cannot be captured: keep stepping eagerly
            torch.cuda.synchronize(self.sim.device)
            print(f"[humanoid_gym] env step not captured as a CUDA graph ({type(e).__name__}: {e}); running eagerly")
            self.enabled = False
            return
        self.graph = graph

    def drop(self) -> None:
        if self.graph is not None:
            self.graph = None
            self._eager_calls = 0
