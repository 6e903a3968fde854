"""Config classes of FootballShoot (the env is in football_shoot.py). They import no torch, warp or mujoco,
so the catalog, --help and the flag checks read them before those load."""

from __future__ import annotations

from humanoid_gym.envs.skills.contract import skill_set
from humanoid_gym.envs.tasks.task_env_config import TaskCfg, TaskCfgPPO


class FootballShootCfg(TaskCfg):
    class asset(TaskCfg.asset):
        terminate_after_contacts_on = ["pelvis", "torso", "shoulder", "elbow", "hip"]

    class ball:
        radius = 0.2
        mass_range = [0.3, 0.5]  # [kg] per world, drawn at creation
        spawn_x = [0.5, 1.0]
        spawn_y = [-0.3, 0.3]
        friction = 1.0

    class goal_frame:
        # part: (full size x, y, z; centre)
        back = ([0.05, 4.0, 2.0], [5.0, 0.0, 1.0])
        left = ([1.0, 0.05, 2.0], [4.5, 2.0, 1.0])
        right = ([1.0, 0.05, 2.0], [4.5, -2.0, 1.0])

    class goal:
        z = [0.2, 0.5]  # ball centre height of the goal point (>= the radius)

    class rewards(TaskCfg.rewards):
        class scales:
            torso_pos = 1.0
            ball_pos = 5.0

    class evaluation(TaskCfg.evaluation):
        success_threshold = 1.5  # [m]
        # "distance": ||ball − goal||, which a ball that never moved (over 3.7 m away) cannot pass;
        # "mean_abs": mean |ball − goal| over x, y, z, the reference's, 1.3–1.9 m for an unmoved ball
        error = "distance"

        class paper(TaskCfg.evaluation.paper):
            overrides = {**TaskCfg.evaluation.paper.overrides, "evaluation": {"error": "mean_abs"}}


class FootballShootCfgPPO(TaskCfgPPO):
    class policy(TaskCfgPPO.policy):
        skills = skill_set("walking", "stepping")
