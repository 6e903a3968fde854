"""Config classes of the SkillBench tasks' shared base (the env is in task_env.py). They import no torch, warp or mujoco,
so the catalog, --help and the flag checks read them before those load."""

from __future__ import annotations

from humanoid_gym.envs.base.legged_robot_config import LeggedRobotCfg, LeggedRobotCfgPPO


class TaskCfg(LeggedRobotCfg):
    class env(LeggedRobotCfg.env):
        episode_length_s = 8.0

    class rewards(LeggedRobotCfg.rewards):
        only_positive_rewards = True

        class scales:
            pass

    class evaluation(LeggedRobotCfg.evaluation):
        # a rollout succeeds when evaluation_error() is below this: the paper's 0.05 m of FarReach,
        # ButtonPress, BoxPush and BoxTransfer; the other tasks set their own
        success_threshold = 0.05

        class paper(LeggedRobotCfg.evaluation.paper):
            # the reference evaluated every task but FarReach on 2.5 s episodes (trained on 8 s)
            overrides = {"env": {"episode_length_s": 2.5}}

    class sim(LeggedRobotCfg.sim):
        # objects add contacts: a box resting on a table alone is up to 8 box-box contacts (32 rows)
        nconmax = 64
        njmax = 320


class TaskCfgPPO(LeggedRobotCfgPPO):
    class runner(LeggedRobotCfgPPO.runner):
        max_iterations = 15001
        save_interval = 500
        threshold_evaluations = 3  # a task is done once it keeps meeting the paper's threshold
        # no plateau stop before this: H1 PackageLift (SkillBlender, CPU) stopped at 2.8M env-steps on
        # its not-yet-lifting level (0.44 m, the mean goal lift 0.45 m); the reference trains 1.5e9+
        min_env_steps = 20_000_000

    class policy(LeggedRobotCfgPPO.policy):
        actor_class_name = "humanoid_gym.rl.blend:BlendActorCritic"
        skills = {}  # name -> {clamp, file | run (+ checkpoint)}: see skills/contract.py and rl/skills.py


# ============================================================================ box-like tasks
class BoxTaskCfg(TaskCfg):
    class box:
        size = [0.1, 0.1, 0.1]  # full lengths x, y, z [m]
        mass = 1.0  # the reference's default density 1000 kg/m^3 for a 0.1 m cube
        mass_range = None  # [lo, hi]: drawn per world at creation instead of `mass`
        friction = 1.0
        # its contacts' parameters are its own (priority above the robot's 0 and 1), and hard: with
        # MuJoCo's defaults averaged with the wrists' a package squeezed at 30 N crept out at 48 mm/s
        # with the wrists 50 mm inside it (friction 5), 6 mm/s at friction 1; with these 0.4 mm/s,
        # 0.6 mm (lab/contact_squeeze.py, tests/test_contact_model.py)
        contact_priority = 2
        contact_solimp = [0.999, 0.9999, 0.001]
        spawn_x = [0.55, 0.65]  # world position of the centre at reset
        spawn_y = [-0.3, 0.3]
        spawn_z = 1.05
        spawn_yaw = [0.0, 0.0]
        rgba = [0.85, 0.55, 0.2, 1.0]

    class tables:
        size = [0.9, 1.5, 0.05]
        centres = []  # [[x, y, z], ...]

    class goal:
        pass  # each task's sampling numbers

    class rewards(TaskCfg.rewards):
        box_axes = [0, 1, 2]  # which of x, y, z box_pos rewards (PackageLift: z)

        class scales:
            box_pos = 5.0
            wrist_box_distance = 5.0
