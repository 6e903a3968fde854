"""legged_gym's `Logger` for play scripts: one robot's states step by step, plotted to a PNG (there is no
window to show them in here), and the episode reward terms of the episodes that ended, averaged."""

from __future__ import annotations

import os
from collections import defaultdict

import numpy as np

from humanoid_gym import logs_dir
from humanoid_gym.utils.errors import UserError

# (row, column) of a 3 x 3 grid: title, y label, [(key, curve label)]
_PANELS = {
    (0, 0): ("Base velocity x", "base lin vel [m/s]", [("base_vel_x", "measured"), ("command_x", "commanded")]),
    (0, 1): ("Base velocity y", "base lin vel [m/s]", [("base_vel_y", "measured"), ("command_y", "commanded")]),
    (0, 2): ("Base velocity yaw", "base ang vel [rad/s]", [("base_vel_yaw", "measured"), ("command_yaw", "commanded")]),
    (1, 0): ("DOF Position", "Position [rad]", [("dof_pos", "measured"), ("dof_pos_target", "target")]),
    (1, 1): ("Joint Velocity", "Velocity [rad/s]", [("dof_vel", "measured"), ("dof_vel_target", "target")]),
    (1, 2): ("Base velocity z", "base lin vel [m/s]", [("base_vel_z", "measured")]),
    (2, 2): ("Torque", "Joint Torque [Nm]", [("dof_torque", "measured")]),
}


class Logger:
    """`log_states({...})` each step, `plot_states()` once (writes `path`, default
    <logs>/play_states.png), `log_rewards(infos["episode"], num_episodes)` and `print_rewards()`."""

    def __init__(self, dt: float, path: str | None = None) -> None:
        self.dt = dt
        self.path = path or os.path.join(logs_dir(), "play_states.png")
        self.state_log: dict[str, list] = defaultdict(list)
        self.rew_log: dict[str, list[float]] = defaultdict(list)
        self.num_episodes = 0

    def log_state(self, key: str, value) -> None:
        self.state_log[key].append(value)

    def log_states(self, states: dict) -> None:
        for key, value in states.items():
            self.log_state(key, value)

    def log_rewards(self, episode: dict, num_episodes: int) -> None:
        """The reward terms of `episode` (the env's extras["episode"], means over the episodes that
        ended), weighted by how many ended."""
        for key, value in episode.items():
            if "rew" in key.lower():
                self.rew_log[key].append(float(value) * num_episodes)
        self.num_episodes += num_episodes

    def reset(self) -> None:
        self.state_log.clear()
        self.rew_log.clear()

    def plot_states(self) -> str:
        try:
            import matplotlib

            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError as e:
            raise UserError("Logger.plot_states needs matplotlib (pip install -e '.[plots]')") from e
        log = self.state_log
        steps = max((len(v) for v in log.values()), default=0)
        time = np.arange(steps) * self.dt
        fig, axes = plt.subplots(3, 3, figsize=(14, 10))
        for (row, col), (title, ylabel, curves) in _PANELS.items():
            ax = axes[row, col]
            for key, label in curves:
                if log.get(key):
                    ax.plot(time[: len(log[key])], log[key], label=label)
            ax.set(xlabel="time [s]", ylabel=ylabel, title=title)
            ax.legend(fontsize=7)
        ax = axes[2, 0]
        if log.get("contact_forces_z"):
            forces = np.asarray(log["contact_forces_z"], dtype=float).reshape(len(log["contact_forces_z"]), -1)
            for i in range(forces.shape[1]):
                ax.plot(time[: len(forces)], forces[:, i], label=f"force {i}")
        ax.set(xlabel="time [s]", ylabel="Forces z [N]", title="Vertical contact forces")
        ax.legend(fontsize=7)
        ax = axes[2, 1]
        if log.get("dof_vel") and log.get("dof_torque"):
            n = min(len(log["dof_vel"]), len(log["dof_torque"]))
            ax.plot(log["dof_vel"][:n], log["dof_torque"][:n], "x", label="measured")
        ax.set(xlabel="Joint vel [rad/s]", ylabel="Joint Torque [Nm]", title="Torque/velocity curves")
        ax.legend(fontsize=7)
        fig.tight_layout()
        os.makedirs(os.path.dirname(os.path.abspath(self.path)), exist_ok=True)
        fig.savefig(self.path, dpi=80)
        plt.close(fig)
        print(f"states plotted: {self.path}", flush=True)
        return self.path

    def print_rewards(self) -> None:
        print("Average episode rewards:")
        for key, values in self.rew_log.items():
            print(f" - {key}: {np.sum(values) / max(self.num_episodes, 1)}")
        print(f"Total number of episodes: {self.num_episodes}")
