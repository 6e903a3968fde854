"""A live view of one env of a running policy in the browser (viser), for headless machines.

The policy steps in a loop of its own at real time (or as fast as the machine allows); the page's
controls only leave requests that the loop carries out between steps, so the env is never touched
from two threads at once.
"""

from __future__ import annotations

import threading
import time

import numpy as np
import torch

from humanoid_gym.sim.web_scene import WebScene

SKILL_COLOURS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b")


class PolicyViewer:
    def __init__(self, env, policy, env_index: int = 0, host: str = "127.0.0.1", port: int = 8080) -> None:
        import viser  # an extra (setup.py: viewer); scripts/view.py says how to install it when missing

        self.env, self.policy, self.i = env, policy, env_index
        self.server = viser.ViserServer(host=host, port=port, verbose=False)
        self.port = self.server.get_port()
        self.scene = WebScene(self.server, env.sim.mj_model)
        self.obs = env.get_observations()
        self.steps = 0
        self._requests: list = []
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._build_gui()
        self._show()

    # ---------------------------------------------------------------------------------- page
    def _request(self, fn) -> None:
        with self._lock:
            self._requests.append(fn)

    def _build_gui(self) -> None:
        gui, env = self.server.gui, self.env
        self.paused = gui.add_checkbox("Pause", initial_value=False)
        gui.add_button("Step").on_click(lambda _: self._request(self._step))
        gui.add_button("Reset").on_click(lambda _: self._request(self._reset))
        self.status = gui.add_markdown("")
        commands = getattr(env.cfg, "commands", None)
        if hasattr(env, "commands") and commands is not None:
            # the walking command: the page sets it as the evaluation's fixed command
            r = commands.ranges
            start = list(commands.fixed) if commands.fixed is not None else [0.0, 0.0, 0.0]
            with gui.add_folder("Command"):
                self.command = [gui.add_slider(label, min=lo_hi[0], max=lo_hi[1], step=0.05, initial_value=float(v))
                                for label, lo_hi, v in zip(("v_x [m/s]", "v_y [m/s]", "yaw rate [rad/s]"),
                                                           (r.lin_vel_x, r.lin_vel_y, r.ang_vel_yaw), start)]
            for slider in self.command:
                slider.on_update(lambda _: self._request(self._set_command))
            self._set_command()
        else:
            gui.add_button("New goal").on_click(lambda _: self._request(self._new_goal))
        self.markers = []
        self.weights_plot = None
        if hasattr(self.policy, "skill_names") and hasattr(self.policy, "blend_weights"):
            from viser import uplot

            d = env.num_actions
            self._joints = np.arange(d, dtype=np.float64)
            series = [uplot.Series(label="joint")] + [
                uplot.Series(label=name, stroke=SKILL_COLOURS[k % len(SKILL_COLOURS)], width=2)
                for k, name in enumerate(self.policy.skill_names)]
            zeros = tuple(np.zeros(d) for _ in self.policy.skill_names)
            with gui.add_folder("Blend weights per joint"):
                gui.add_markdown("x: joint index (" + ", ".join(f"{j}: {n.replace('_joint', '')}"
                                                               for j, n in enumerate(env.dof_names)) + ")")
                self.weights_plot = gui.add_uplot((self._joints, *zeros), tuple(series), aspect=1.6,
                                                  scales={"y": uplot.Scale(auto=False, range=(0.0, 1.0))})

    def _mask(self) -> torch.Tensor:
        mask = torch.zeros(self.env.num_envs, dtype=torch.bool, device=self.env.device)
        mask[self.i] = True
        return mask

    def _reset(self) -> None:
        self.env.reset_envs(self._mask())
        self.policy.reset(self._mask())
        self.obs = self.env.get_observations()

    def _new_goal(self) -> None:
        self.env.redraw_goals(self._mask())
        self.obs = self.env.get_observations()

    def _set_command(self) -> None:
        env = self.env
        command = [s.value for s in self.command]
        env.cfg.commands.fixed, env.cfg.commands.heading_command = command, False
        env.commands[:, :3] = torch.tensor(command, device=env.device)
        env.compute_observations()
        self.obs = env.get_observations()

    # ---------------------------------------------------------------------------------- loop
    def _step(self) -> None:
        with torch.no_grad():
            actions = self.policy(self.obs)
            self.obs, _, dones, _ = self.env.step(actions)
            self.policy.reset(dones)
        self.steps += 1
        if self.weights_plot is not None and self.policy.blend_weights is not None:
            w = self.policy.blend_weights[self.i].float().cpu().numpy()
            self.weights_plot.data = (self._joints, *w.astype(np.float64))

    def _show(self) -> None:
        self.scene.update(self.env.sim.host_state(self.i))
        targets = self.env.goal_markers()[self.i].cpu().numpy()
        while len(self.markers) < len(targets):
            self.markers.append(self.server.scene.add_icosphere(f"/goal/{len(self.markers)}", radius=0.04,
                                                                color=(230, 60, 60), opacity=0.8))
        for marker, p in zip(self.markers, targets):
            marker.position = p
        text = f"env {self.i} · step {self.steps} · episode step {int(self.env.episode_length_buf[self.i])}"
        if hasattr(type(self.env), "evaluation_error"):
            try:
                text += f" · Error {float(self.env.evaluation_error()[self.i]):.3f}"
            except NotImplementedError:
                pass
        self.status.content = text

    def run(self, max_steps: int | None = None, realtime: bool = True) -> None:
        """Step and draw until stop() (or `max_steps` policy steps)."""
        while not self._stop.is_set() and (max_steps is None or self.steps < max_steps):
            start = time.perf_counter()
            with self._lock:
                requests, self._requests = self._requests, []
            for fn in requests:
                fn()
            if not self.paused.value:
                self._step()
            self._show()
            wait = self.env.dt - (time.perf_counter() - start) if realtime else 0.0
            time.sleep(max(wait, 0.005))

    def stop(self) -> None:
        self._stop.set()

    def close(self) -> None:
        self.stop()
        self.server.stop()
