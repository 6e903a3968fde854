"""Registers every task name; `import humanoid_gym.envs` is all a script needs."""

from humanoid_gym.envs.robots.h1 import H1WalkingCfg, H1WalkingCfgPPO
from humanoid_gym.envs.skills.walking import WalkingEnv
from humanoid_gym.utils.task_registry import task_registry

task_registry.register("h1_walking", WalkingEnv, H1WalkingCfg(), H1WalkingCfgPPO())
