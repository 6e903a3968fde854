"""Minimal reproduction of the heightfield blow-up: one foot-sized box dropped and slid on one
heightfield, stepped by plain MuJoCo (mujoco.mj_step) and by MuJoCo Warp (CPU device) from the
same initial states, printing the worst contact depth per step in each and when the first bogus
contact (deeper than --bogus) appears.

    python lab/heightfield_contact_repro.py                  # 100 m from the centre: warp -10 to -20 m
    python lab/heightfield_contact_repro.py --at=-30,-25     # 39 m: about -1 m
    python lab/heightfield_contact_repro.py --at=0,0         # at the centre: as plain MuJoCo, ~1-2 cm
    python lab/heightfield_contact_repro.py --hfield_half=8 --at=4,4   # one 16 m terrain piece

The heightfield is like the project's (0.1 m cells, 0.5 m base, 210 m across as the 20 x 20
walking grid with its border), flat or with the rough tiles' uniform noise (--noise). MuJoCo Warp
collides in float32 in the heightfield's frame, centred on it, and its contact point correction
for prism side faces loses precision with the cube of the distance from that centre; plain MuJoCo
never shows it. See docs/notes/heightfield_blowup.md.
"""

from __future__ import annotations

import argparse
import time

import mujoco
import numpy as np


def build_model(hfield_half: float, cell: float, noise: float, box: list[float], dt: float, seed: int):
    """One square heightfield "ground" centred on the origin and one free box "box" (geom 1)."""
    n = int(round(2 * hfield_half / cell)) + 1
    heights = np.zeros((n, n))
    if noise > 0:  # the rough tiles' uniform noise: levels of 5 mm drawn on a 0.5 m grid, interpolated
        rng = np.random.default_rng(seed)
        step = int(round(0.5 / cell))
        coarse = rng.choice(np.arange(-noise, noise + 1e-9, 0.005), size=(n // step + 2, n // step + 2))
        at = np.arange(n) / step
        rows = np.array([np.interp(at, np.arange(coarse.shape[0]), coarse[:, j]) for j in range(coarse.shape[1])]).T
        heights = np.array([np.interp(at, np.arange(coarse.shape[1]), rows[i]) for i in range(n)])
        heights = np.round(heights / 0.005) * 0.005
    low, span = float(heights.min()), max(float(heights.max() - heights.min()), 1e-3)
    spec = mujoco.MjSpec()
    spec.option.timestep = dt
    spec.add_hfield(name="terrain", size=[hfield_half, hfield_half, span, 0.5], nrow=n, ncol=n,
                    userdata=((heights - low) / span).T.ravel().tolist())
    spec.worldbody.add_geom(name="ground", type=mujoco.mjtGeom.mjGEOM_HFIELD, hfieldname="terrain", pos=[0, 0, low])
    body = spec.worldbody.add_body(name="foot")
    body.add_freejoint()
    body.add_geom(name="box", type=mujoco.mjtGeom.mjGEOM_BOX, size=box, mass=0.6)
    return spec.compile()


def initial_states(m: mujoco.MjModel, worlds: int, at: tuple[float, float], seed: int):
    """Each world: the box within 0.5 m of `at`, 2-5 cm above the ground, tilted up to 30 degrees,
    sliding at up to 1 m/s and spinning at up to 5 rad/s: a foot landing and scuffing."""
    rng = np.random.default_rng(seed + 1)
    qpos = np.zeros((worlds, m.nq))
    qvel = np.zeros((worlds, m.nv))
    qpos[:, 0:2] = np.asarray(at) + rng.uniform(-0.5, 0.5, (worlds, 2))
    axis = rng.normal(size=(worlds, 3))
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    angle = rng.uniform(0, np.radians(30), worlds)
    qpos[:, 3] = np.cos(angle / 2)
    qpos[:, 4:7] = axis * np.sin(angle / 2)[:, None]
    qvel[:, 0:2] = rng.uniform(-1, 1, (worlds, 2))
    qvel[:, 3:6] = rng.uniform(-5, 5, (worlds, 3))
    d = mujoco.MjData(m)
    for i in range(worlds):  # put the lowest point of each box 2-5 cm above the ground under it
        d.qpos[:] = qpos[i]
        d.qpos[2] = 1.0
        mujoco.mj_kinematics(m, d)
        bottom = d.geom_xpos[1][2] - np.abs(d.geom_xmat[1].reshape(3, 3)[2] * m.geom_size[1]).sum()
        ground = _ground_z(m, d.geom_xpos[1])
        qpos[i, 2] = 1.0 - (bottom - ground) + rng.uniform(0.02, 0.05)
    return qpos, qvel


def _ground_z(m: mujoco.MjModel, p: np.ndarray) -> float:
    """The heightfield's top at the nearest sample to p (x, y)."""
    nrow, ncol = int(m.hfield_nrow[0]), int(m.hfield_ncol[0])
    sx, sy, sz = m.hfield_size[0][:3]
    c = int(round((p[0] + sx) / (2 * sx) * (ncol - 1)))
    r = int(round((p[1] + sy) / (2 * sy) * (nrow - 1)))
    return float(m.geom_pos[0][2] + m.hfield_data[r * ncol + c] * sz)


def worst_depth_mujoco(datas) -> np.ndarray:
    return np.array([min((d.contact[k].dist for k in range(d.ncon)), default=np.inf) for d in datas])


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--worlds", type=int, default=32)
    p.add_argument("--seconds", type=float, default=1.0)
    p.add_argument("--dt", type=float, default=0.005, help="physics step [s] (the project's)")
    p.add_argument("--hfield_half", type=float, default=105.0, help="half the heightfield's side [m]")
    p.add_argument("--cell", type=float, default=0.1, help="sample spacing [m]")
    p.add_argument("--noise", type=float, default=0.0, help="uniform-noise amplitude [m] (rough tiles: up to 0.07)")
    p.add_argument("--at", default="-75,-70", help="where the boxes fall, x,y from the heightfield's centre [m]")
    p.add_argument("--box", default="0.09,0.035,0.01", help="box half sizes [m] (G1's foot; H1-2: 0.13,0.043,0.0125)")
    p.add_argument("--bogus", type=float, default=0.1, help="a contact deeper than this [m] counts as bogus")
    p.add_argument("--print_every", type=int, default=10, help="print every n-th step (and every first bogus contact)")
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args()

    import warp as wp

    wp.config.quiet = True
    import mujoco_warp as mjw
    at = tuple(float(v) for v in args.at.split(","))
    m = build_model(args.hfield_half, args.cell, args.noise, [float(v) for v in args.box.split(",")], args.dt, args.seed)
    qpos, qvel = initial_states(m, args.worlds, at, args.seed)
    steps = int(round(args.seconds / args.dt))
    print(f"box {args.box} on a {2 * args.hfield_half:g} m heightfield ({m.hfield_ncol[0]} x {m.hfield_nrow[0]} samples, "
          f"noise {args.noise:g} m), {args.worlds} worlds around {at}, {steps} steps of {args.dt:g} s")

    datas = []
    for i in range(args.worlds):
        d = mujoco.MjData(m)
        d.qpos[:], d.qvel[:] = qpos[i], qvel[i]
        datas.append(d)
    with wp.ScopedDevice("cpu"):
        mw = mjw.put_model(m)
        dw = mjw.make_data(m, nworld=args.worlds, nconmax=16, njmax=64)
        wp.copy(dw.qpos, wp.array(qpos.astype(np.float32), dtype=float))
        wp.copy(dw.qvel, wp.array(qvel.astype(np.float32), dtype=float))
        t0 = time.time()
        mjw.step(mw, dw)  # compiles the kernels (tens of seconds the first time, cached afterwards)
        wp.copy(dw.qpos, wp.array(qpos.astype(np.float32), dtype=float))
        wp.copy(dw.qvel, wp.array(qvel.astype(np.float32), dtype=float))
        print(f"(MuJoCo Warp kernels ready in {time.time() - t0:.0f} s)")

        first = {"mujoco": np.full(args.worlds, -1), "warp": np.full(args.worlds, -1)}
        worst_ever = {"mujoco": np.inf, "warp": np.inf}
        print(f"{'step':>5} {'t [s]':>6}  worst depth [m]: {'mujoco':>9} {'warp':>9}")
        for k in range(steps):
            for d in datas:
                mujoco.mj_step(m, d)
            mjw.step(mw, dw)
            # after a step the contacts are the ones the step used, found at its start
            worst = {"mujoco": worst_depth_mujoco(datas), "warp": np.full(args.worlds, np.inf)}
            nacon = int(dw.nacon.numpy()[0])
            np.minimum.at(worst["warp"], dw.contact.worldid.numpy()[:nacon], dw.contact.dist.numpy()[:nacon])
            news = []
            for engine, w in worst.items():
                worst_ever[engine] = min(worst_ever[engine], w.min())
                new = np.nonzero((w < -args.bogus) & (first[engine] < 0))[0]
                first[engine][new] = k
                news += [f"{engine} world {i}: first bogus contact, depth {w[i]:.3f} m" for i in new]
            if k % args.print_every == 0 or news:
                def fmt(x):
                    return f"{x:9.4f}" if np.isfinite(x) else f"{'none':>9}"
                print(f"{k:5d} {k * args.dt:6.3f}  {'':16} {fmt(worst['mujoco'].min())} {fmt(worst['warp'].min())}"
                      + ("   " + "; ".join(news) if news else ""))
    for engine in ("mujoco", "warp"):
        hit = first[engine] >= 0
        when = f", first at step {first[engine][hit].min()}" if hit.any() else ""
        print(f"{engine:>6}: worst contact depth {worst_ever[engine]:.4f} m; worlds with a bogus contact "
              f"(< -{args.bogus:g} m) {hit.sum()} of {args.worlds}{when}")


if __name__ == "__main__":
    main()
