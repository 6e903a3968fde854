"""Config classes of Reaching (the env is in reaching.py). They import no torch, warp or mujoco,
so the catalog, --help and the flag checks read them before those load."""

from __future__ import annotations

from humanoid_gym.envs.base.legged_robot_config import LeggedRobotCfgPPO
from humanoid_gym.envs.skills.goal_skill_config import GoalSkillCfg


class ReachingCfg(GoalSkillCfg):
    class goals(GoalSkillCfg.goals):
        # offsets from each wrist's home lie on this sphere, inside the hand's box (heading frame:
        # x forward, y left, z up) [[x lo, x hi], [y lo, y hi], [z lo, z hi]]
        wrist_max_radius = 0.25
        wrist_min_radius = None  # None: every offset on the sphere (the reference); a number: the shell between
        left_wrist_box = [[-0.10, 0.25], [-0.10, 0.25], [-0.25, 0.25]]
        right_wrist_box = [[-0.10, 0.25], [-0.25, 0.10], [-0.25, 0.25]]
        pool_size = 65536  # offsets per hand drawn once at construction; goals pick from them

    class rewards(GoalSkillCfg.rewards):
        upper_body_joint_groups = ["waist"]  # the torso joint only: the arms are what reaches

        class scales(GoalSkillCfg.rewards.scales):
            wrist_pos = 5.0
            feet_distance = 0.5
            default_joint_pos = 0.5
            upper_body_pos = 0.5

    class evaluation(GoalSkillCfg.evaluation):
        class paper(GoalSkillCfg.evaluation.paper):
            falls_in_error = False  # the reference skipped a goal that a reset cut short


class ReachingCfgPPO(LeggedRobotCfgPPO):
    class runner(LeggedRobotCfgPPO.runner):
        # the shipped run passed 0.05 m after ~8M
        min_env_steps = 3_000_000


class ReachingWideCfg(ReachingCfg):
    """Reaching trained for grasping between the hands (PackageLift, PackageCarry): a departure.
    The reference's targets (0.25 m from home, each wrist kept 0.10 m outside its home) leave the
    wrists short of a 0.1 m package's faces (lab/lift_reach_probe.py); here targets fill the shell
    from 0.05 to 0.30 m and reach 0.15 m inward (each wrist stays on its own side of the midline; a run
    with 0.18 m ended its episodes on the elbow meeting the torso, lab/termination_census.py).
    Down and forward stay the reference's 0.25 m: standing, the arm reaches no lower (the hanging
    wrist is 0.26 m under its home), and a first run with targets 0.40 m down fell in a third of
    its evaluations; the package tasks lower the wrists by squatting."""

    class goals(ReachingCfg.goals):
        wrist_max_radius = 0.30
        wrist_min_radius = 0.05
        left_wrist_box = [[-0.10, 0.25], [-0.15, 0.25], [-0.25, 0.25]]
        right_wrist_box = [[-0.10, 0.25], [-0.25, 0.15], [-0.25, 0.25]]


class ReachingWideCfgPPO(ReachingCfgPPO):
    class runner(ReachingCfgPPO.runner):
        # the wider targets are slower to learn: the first wide run (targets 0.40 m down) was still
        # improving when the plateau rule ended it at 3.4M (Error 0.10-0.15 m)
        min_env_steps = 20_000_000
