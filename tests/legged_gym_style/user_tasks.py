"""A user's own task, registered in their own module (train.py / play.py / evaluate.py --import=user_tasks)."""

from humanoid_gym.envs import H1WalkingCfg, H1WalkingCfgPPO, WalkingEnv
from humanoid_gym.utils import task_registry


class ShortWalkingCfg(H1WalkingCfg):
    class env(H1WalkingCfg.env):
        episode_length_s = 0.6  # 30 policy steps: ten episodes of the play script stay short

    class terrain(H1WalkingCfg.terrain):
        mesh_type = "plane"


class ShortWalkingCfgPPO(H1WalkingCfgPPO):
    class runner(H1WalkingCfgPPO.runner):
        max_iterations = 1
        stop_rule = "none"


task_registry.register("h1_walking_short", WalkingEnv, ShortWalkingCfg(), ShortWalkingCfgPPO())
