"""Config classes of Stepping (the env is in stepping.py). They import no torch, warp or mujoco,
so the catalog, --help and the flag checks read them before those load."""

from __future__ import annotations

from humanoid_gym.envs.base.legged_robot_config import LeggedRobotCfgPPO
from humanoid_gym.envs.skills.goal_skill_config import GoalSkillCfg


class SteppingCfg(GoalSkillCfg):
    class asset(GoalSkillCfg.asset):
        # the legs fold (squatting) or lift (stepping) near the ground: a knee or hip that
        # touches it is a fall
        terminate_after_contacts_on = GoalSkillCfg.asset.terminate_after_contacts_on + ["hip", "knee"]

    class goals(GoalSkillCfg.goals):
        feet_max_radius = 0.25  # [m], distance of the moving foot's target from its home

    class rewards(GoalSkillCfg.rewards):
        class scales(GoalSkillCfg.rewards.scales):
            feet_pos = 5.0
            upper_body_pos = 0.5  # torso and arms

    class evaluation(GoalSkillCfg.evaluation):
        class paper(GoalSkillCfg.evaluation.paper):
            # the reference's evaluate.py skipped a stepping goal that a reset cut short (its
            # RESET_FLAG, as for reaching); squatting's it scored, so squatting keeps the default
            falls_in_error = False


class SteppingCfgPPO(LeggedRobotCfgPPO):
    class runner(LeggedRobotCfgPPO.runner):
        # it stands at the feet-at-home level for millions of env-steps first
        min_env_steps = 15_000_000

    class symmetry(LeggedRobotCfgPPO.symmetry):
        # on from the first iteration: H1 stepping trained without it for 92 % of 253.6M env-steps
        # and stayed lopsided (one foot hovers, the other never lifts); the reference trains without
        use_data_augmentation = True
