"""Registers every task name; `import humanoid_gym.envs` is all a script needs."""

from humanoid_gym.envs.robots import g1, h1, h1_2
from humanoid_gym.envs.robots.g1 import G1WalkingCfg, G1WalkingCfgPPO
from humanoid_gym.envs.robots.h1 import H1WalkingCfg, H1WalkingCfgPPO
from humanoid_gym.envs.robots.h1_2 import H1_2WalkingCfg, H1_2WalkingCfgPPO
from humanoid_gym.envs.skills.reaching import ReachingEnv
from humanoid_gym.envs.skills.squatting import SquattingEnv
from humanoid_gym.envs.skills.stepping import SteppingEnv
from humanoid_gym.envs.skills.walking import WalkingEnv
from humanoid_gym.envs.tasks.box_push import BoxPushEnv
from humanoid_gym.envs.tasks.box_transfer import BoxTransferEnv
from humanoid_gym.envs.tasks.button_press import ButtonPressEnv
from humanoid_gym.envs.tasks.cabinet_close import CabinetCloseEnv
from humanoid_gym.envs.tasks.far_reach import FarReachEnv
from humanoid_gym.envs.tasks.football_shoot import FootballShootEnv
from humanoid_gym.envs.tasks.package_carry import PackageCarryEnv
from humanoid_gym.envs.tasks.package_lift import PackageLiftEnv
from humanoid_gym.utils.task_registry import task_registry

task_registry.register("h1_walking", WalkingEnv, H1WalkingCfg(), H1WalkingCfgPPO())
task_registry.register("g1_walking", WalkingEnv, G1WalkingCfg(), G1WalkingCfgPPO())
task_registry.register("h1_2_walking", WalkingEnv, H1_2WalkingCfg(), H1_2WalkingCfgPPO())
task_registry.register("h1_reaching", ReachingEnv, h1.H1ReachingCfg(), h1.H1ReachingCfgPPO())
task_registry.register("g1_reaching", ReachingEnv, g1.G1ReachingCfg(), g1.G1ReachingCfgPPO())
task_registry.register("h1_2_reaching", ReachingEnv, h1_2.H1_2ReachingCfg(), h1_2.H1_2ReachingCfgPPO())
task_registry.register("h1_squatting", SquattingEnv, h1.H1SquattingCfg(), h1.H1SquattingCfgPPO())
task_registry.register("g1_squatting", SquattingEnv, g1.G1SquattingCfg(), g1.G1SquattingCfgPPO())
task_registry.register("h1_2_squatting", SquattingEnv, h1_2.H1_2SquattingCfg(), h1_2.H1_2SquattingCfgPPO())
task_registry.register("h1_stepping", SteppingEnv, h1.H1SteppingCfg(), h1.H1SteppingCfgPPO())
task_registry.register("g1_stepping", SteppingEnv, g1.G1SteppingCfg(), g1.G1SteppingCfgPPO())
task_registry.register("h1_2_stepping", SteppingEnv, h1_2.H1_2SteppingCfg(), h1_2.H1_2SteppingCfgPPO())

# SkillBench: <robot>_<task> -> (env class, the robot file's <Robot><Task>Cfg and <Robot><Task>CfgPPO)
SKILLBENCH = {
    "farreach": (FarReachEnv, "FarReach"),
    "buttonpress": (ButtonPressEnv, "ButtonPress"),
    "cabinetclose": (CabinetCloseEnv, "CabinetClose"),
    "footballshoot": (FootballShootEnv, "FootballShoot"),
    "boxpush": (BoxPushEnv, "BoxPush"),
    "packagelift": (PackageLiftEnv, "PackageLift"),
    "boxtransfer": (BoxTransferEnv, "BoxTransfer"),
    "packagecarry": (PackageCarryEnv, "PackageCarry"),
}
for _robot, _module, _prefix in (("h1", h1, "H1"), ("g1", g1, "G1"), ("h1_2", h1_2, "H1_2")):
    for _task, (_env_class, _name) in SKILLBENCH.items():
        _cfg, _ppo = getattr(_module, f"{_prefix}{_name}Cfg"), getattr(_module, f"{_prefix}{_name}CfgPPO")
        task_registry.register(f"{_robot}_{_task}", _env_class, _cfg(), _ppo())
