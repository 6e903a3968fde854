"""Registers every task name; `import humanoid_gym.envs` is all a script needs."""

from humanoid_gym.envs.robots.g1 import G1WalkingCfg, G1WalkingCfgPPO
from humanoid_gym.envs.robots.h1 import H1WalkingCfg, H1WalkingCfgPPO
from humanoid_gym.envs.robots.h1_2 import H1_2WalkingCfg, H1_2WalkingCfgPPO
from humanoid_gym.envs.skills.walking import WalkingEnv
from humanoid_gym.utils.task_registry import task_registry

task_registry.register("h1_walking", WalkingEnv, H1WalkingCfg(), H1WalkingCfgPPO())
task_registry.register("g1_walking", WalkingEnv, G1WalkingCfg(), G1WalkingCfgPPO())
task_registry.register("h1_2_walking", WalkingEnv, H1_2WalkingCfg(), H1_2WalkingCfgPPO())
