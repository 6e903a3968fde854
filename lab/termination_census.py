"""Which bodies' contacts end a trained policy's episodes, and with what.

Runs the run's deterministic policy (evaluation config: no noise, pushes or friction draws) on N worlds
for S seconds and counts, per termination, the termination bodies in contact and what each touched
(the other body of the contact, read from MuJoCo's contact list: the C engine's own, or a host copy of
a MuJoCo Warp world).

    python lab/termination_census.py --task=h1_reaching_wide --load_run=<run> [--worlds=16] [--seconds=8]
"""

from __future__ import annotations

import argparse
from collections import Counter

import torch

from humanoid_gym.run import load_run
from humanoid_gym.utils.cli import get_args


def main() -> None:
    own = argparse.ArgumentParser(add_help=False)
    own.add_argument("--worlds", type=int, default=16)
    own.add_argument("--seconds", type=float, default=8.0)
    mine, rest = own.parse_known_args()
    args = get_args(argv=rest + [f"--num_envs={mine.worlds}", "--device=cpu"])
    _, env, runner = load_run(args, default_num_envs=mine.worlds)
    policy = runner.get_inference_policy(device="cpu")
    model, names = env.sim.mj_model, env.body_names
    ended, pairs = 0, Counter()
    watched = set(env.termination_bodies.tolist())
    check_termination = env._check_termination

    def check_and_count() -> None:  # read the contact list before the step's reset overwrites it
        nonlocal ended
        check_termination()
        for w in (env.termination_contact.any(dim=1) & env.reset_buf).nonzero().flatten().tolist():
            ended += 1
            data = env.sim.host_state(w)
            for c in data.contact[: data.ncon]:
                a, b = int(model.geom_bodyid[c.geom1]), int(model.geom_bodyid[c.geom2])
                for mine_, other in ((a, b), (b, a)):
                    if mine_ in watched:
                        pairs[f"{names[mine_]} - {names[other] if other else 'ground'}"] += 1

    env._check_termination = check_and_count
    obs = env.get_observations()
    steps = int(mine.seconds / env.dt)
    timeouts = 0
    for _ in range(steps):
        with torch.no_grad():
            obs, _, dones, extras = env.step(policy(obs))
        timeouts += int((dones.bool() & extras["time_outs"].bool()).sum())
    print(f"{mine.worlds} worlds x {mine.seconds:g} s: {ended} episodes ended by a contact, "
          f"{timeouts} by the time limit")
    for pair, count in pairs.most_common(12):
        print(f"  {count:4d}  {pair}")


if __name__ == "__main__":
    main()
