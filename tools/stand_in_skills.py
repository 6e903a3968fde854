"""Untrained stand-in skill files (the shipped architecture, small random weights), so a blended
task can be benchmarked or smoke-tested before real skills exist.

    python tools/stand_in_skills.py h1 /tmp/stand_in   # then HUMANOID_GYM_SKILLS=/tmp/stand_in
"""

import os
import sys

from humanoid_gym.rl.skills import SKILL_GOAL_DIMS, FrozenSkill, proprio_dim, save_skill

NUM_ACTIONS = {"h1": 19, "g1": 21, "h1_2": 21}

if __name__ == "__main__":
    robot, out = sys.argv[1], sys.argv[2]
    for skill, goal_dim in SKILL_GOAL_DIMS.items():
        arch = {"skill": skill, "robot": robot, "num_actions": NUM_ACTIONS[robot], "goal_dim": goal_dim,
                "obs_dim": goal_dim + proprio_dim(NUM_ACTIONS[robot]), "hidden_dims": [512, 256, 128],
                "activation": "elu", "obs_normalization": True}
        net = FrozenSkill(arch)
        for p in net.mlp.parameters():
            p.data.mul_(0.3)  # small actions: the robot stays near its default pose
        print(save_skill(net, os.path.join(out, robot, f"{skill}.pt"), source="stand-in (untrained)"))
