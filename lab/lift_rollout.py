"""Where a trained PackageLift policy puts the hands: rolls a run (C engine, evaluation settings) and
prints every 0.25 s the pelvis height, each wrist's offset from the package's centre (heading frame;
the package is 0.5 × 0.1 × 1.0 m, so its faces are at y ±0.05 and its top at z +0.5), the package's
height, and which contacts end each episode; then each world's largest rise of the package.

With --stand_at=T the trained high level is overridden from T s on (a SkillBlender run): its
squatting subgoal asks for a pelvis at --stand_z, its reaching subgoals ask for both wrists --raise m
higher (and --squeeze m further inward), over --ramp s; with --track they hold the wrists where they
were across the package instead (closed loop); with --arms_to_reaching the reaching skill also gets
every arm and torso joint: can the policy's own grip lift the package if it stands up?

    python lab/lift_rollout.py --load_run=<run> [--task=h1_packagelift] [--checkpoint=-1] [--worlds=8]
        [--stand_at=2.0 --stand_z=0.95 --raise=0.3 --squeeze=0.0 --ramp=0.0 --arms_to_reaching --track] [--partners]
"""

from __future__ import annotations

import argparse

import torch

from humanoid_gym.rl.blend import SkillBlend
from humanoid_gym.run import load_run
from humanoid_gym.utils.cli import get_args


def tracked_wrist_goal(env, clock: dict, a: argparse.Namespace, part: float) -> torch.Tensor:
    """Reaching's goal (n, 6) that holds each wrist where it was at --stand_at across the package
    (its x, y from the package, --squeeze m further inward) and at its height above the pelvis then
    (plus part x --raise): the subgoals a high level that kept the grip while standing would give."""
    if "across" not in clock:
        clock["across"] = env.to_heading(env.wrist_pos - env.box_pos[:, None])  # (n, 2, 3)
        clock["above_pelvis"] = env.wrist_pos[..., 2] - env.root_pos[:, None, 2]  # (n, 2)
    across = clock["across"].clone()
    across[:, 0, 1] -= a.squeeze  # the left wrist is on the package's +y side
    across[:, 1, 1] += a.squeeze
    target = env.box_pos[:, None] + env.heading_to_world(across)
    target[..., 2] = env.root_pos[:, None, 2] + clock["above_pelvis"] + part * a.raise_by
    return env.to_heading(env.wrist_pos - target).reshape(env.num_envs, 6)


def termination_partners(env, world: int) -> list[str]:
    """'body-other body' for each contact of a termination body in `world` now (what may end it)."""
    model, data = env.sim.mj_model, env.sim.host_state(world)
    watched = set(env.termination_bodies.tolist())
    found = []
    for c in data.contact[:data.ncon]:
        b1, b2 = int(model.geom_bodyid[c.geom1]), int(model.geom_bodyid[c.geom2])
        for mine, other in ((b1, b2), (b2, b1)):
            if mine in watched:
                found.append(f"{env.body_names[mine]}-{env.body_names[other] or 'world'}")
    return sorted(set(found))


def override_high_level(blend: SkillBlend, env, a: argparse.Namespace, clock: dict) -> None:
    """From clock["t"] >= a.stand_at on, replace squatting's subgoal and shift reaching's (wrist − target)."""
    if not {"reaching", "squatting"} <= set(blend.skill_names):
        raise SystemExit("--stand_at needs a blend of reaching and squatting")
    start = {name: sum(blend.goal_dims[:i]) for i, name in enumerate(blend.skill_names)}
    r, s = start["reaching"], start["squatting"]
    trained = blend.high_level.forward
    arm_joints = [j for j, name in enumerate(env.dof_names) if any(k in name for k in ("shoulder", "elbow", "torso"))]

    def overridden(x: torch.Tensor) -> torch.Tensor:
        out = trained(x)
        if clock["t"] < a.stand_at:
            return out
        if "z0" not in clock:  # the pelvis height the ramp starts from
            clock["z0"] = env.root_pos[:, 2].clone()
        part = min((clock["t"] - a.stand_at) / a.ramp, 1.0) if a.ramp > 0 else 1.0
        out = out.clone()
        out[:, s] = env.root_pos[:, 2] - (clock["z0"] + part * (a.stand_z - clock["z0"]))  # squatting's goal: pelvis − target
        if a.track:
            out[:, r:r + 6] = tracked_wrist_goal(env, clock, a, part)
        else:
            out[:, r + 2] -= part * a.raise_by  # each wrist's target higher
            out[:, r + 5] -= part * a.raise_by
            out[:, r + 1] += a.squeeze  # left wrist's target towards the midline (−y)
            out[:, r + 4] -= a.squeeze  # right wrist's (+y)
        if a.arms_to_reaching:  # reaching's action on every arm and torso joint, whatever the trained weights
            logits = out[:, blend.num_subgoals:].view(-1, blend.num_skills, blend.num_actions)
            logits[:, :, arm_joints] = -20.0
            logits[:, blend.skill_names.index("reaching"), arm_joints] = 20.0
        return out

    blend.high_level.forward = overridden


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--load_run", required=True)
    p.add_argument("--task", default="h1_packagelift")
    p.add_argument("--checkpoint", default="-1")
    p.add_argument("--worlds", type=int, default=8)
    p.add_argument("--seconds", type=float, default=4.0)
    p.add_argument("--stand_at", type=float, default=None, help="override the high level from this time [s]")
    p.add_argument("--stand_z", type=float, default=0.95, help="squatting's target pelvis height when overridden [m]")
    p.add_argument("--raise", dest="raise_by", type=float, default=0.3, help="how much higher the wrists' targets go [m]")
    p.add_argument("--squeeze", type=float, default=0.0, help="how much further inward the wrists' targets go [m]")
    p.add_argument("--arms_to_reaching", action="store_true",
                   help="when overridden, also give reaching's action every arm and torso joint (weight 1)")
    p.add_argument("--track", action="store_true",
                   help="when overridden, reaching's subgoals hold the wrists across the package (closed loop) "
                        "instead of shifting the trained ones")
    p.add_argument("--partners", action="store_true",
                   help="name what each termination body touched the step before an episode ended (slower)")
    p.add_argument("--ramp", type=float, default=0.0,
                   help="seconds over which the pelvis and wrist targets move from where they are to the override's "
                        "(0: at once)")
    a = p.parse_args()
    args = get_args(argv=[f"--task={a.task}", f"--num_envs={a.worlds}", "--device=cpu", f"--load_run={a.load_run}",
                          f"--checkpoint={a.checkpoint}", "--backend=mujoco"])
    _, env, runner = load_run(args, default_num_envs=a.worlds)
    policy = runner.get_inference_policy(device="cpu")
    clock = {"t": 0.0}
    if a.stand_at is not None:
        override_high_level(next(m for m in runner.alg.actor.modules() if isinstance(m, SkillBlend)), env, a, clock)
    obs = env.get_observations()
    z0 = env.box_pos[:, 2].clone()
    rise = torch.zeros(env.num_envs)
    alive = torch.ones(env.num_envs, dtype=torch.bool)
    touching = {}  # world -> the termination bodies' contacts of the step before (a reset clears them)
    for step in range(int(a.seconds / env.dt)):
        clock["t"] = step * env.dt
        with torch.no_grad():
            obs, _, dones, extras = env.step(policy(obs))
        for i in (dones.bool() & alive).nonzero().flatten().tolist():
            why = 'time-out' if extras['time_outs'][i] else ', '.join(env.termination_contact_names(i))
            partners = f"; touching a step before: {', '.join(touching.get(i, [])) or 'nothing'}" if a.partners else ""
            print(f"  world {i} ended at {step * env.dt:.2f} s ({why}{partners})")
        if a.partners:
            touching = {i: termination_partners(env, i) for i in (alive & ~dones.bool()).nonzero().flatten().tolist()}
        alive &= ~dones.bool()
        if not alive.any():
            break
        rise = torch.where(alive, torch.maximum(rise, env.box_pos[:, 2] - z0), rise)
        if step % max(round(0.25 / env.dt), 1) == 0:
            rel = env.to_heading(env.wrist_pos - env.box_pos[:, None])[alive]  # (alive, 2 wrists, xyz)
            print(f"t={step * env.dt:4.2f} s  alive {int(alive.sum())}  pelvis z {env.root_pos[alive, 2].mean():.3f}"
                  f"  wrist - package: x {rel[..., 0].mean():+.2f}  y left {rel[:, 0, 1].mean():+.3f} right {rel[:, 1, 1].mean():+.3f}"
                  f"  z {rel[..., 2].mean():+.2f}  package z {env.box_pos[alive, 2].mean():.3f}")
    print("largest rise of the package while the episode lasted [m]:", " ".join(f"{r:.3f}" for r in rise.tolist()))
    print("package height at the end, from its start [m]:", " ".join(f"{d:.3f}" for d in (env.box_pos[:, 2] - z0).tolist()))


if __name__ == "__main__":
    main()
