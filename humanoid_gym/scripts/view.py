"""Watch a trained policy live in the browser: a 3-D view of one env, with pause, step, reset, the
walking command or a new goal, and the blend weights per joint of a blended task.

    python humanoid_gym/scripts/view.py --task=h1_walking --load_run=-1   # then open the printed address
"""

from __future__ import annotations

import os
import sys

from humanoid_gym.evaluation.protocol import apply_evaluation_overrides
from humanoid_gym.utils.cli import RUN_FLAGS, get_args, run_main
from humanoid_gym.utils.errors import UserError

EXTRA = [
    {"name": "--env", "type": int, "default": 0, "min": 0, "help": "which env to show (default: %(default)s)"},
    {"name": "--host", "type": str, "default": "127.0.0.1",
     "help": "address to serve on; 0.0.0.0 shows the viewer to the whole network (default: %(default)s)"},
    {"name": "--port", "type": int, "default": 8080, "min": 1, "help": "port; the next free one if taken (default: %(default)s)"},
    {"name": "--steps", "type": int, "default": None, "min": 1, "help": "stop after this many policy steps (default: run until Ctrl-C)"},
]
EXAMPLE = "python humanoid_gym/scripts/view.py --task=h1_walking --load_run=-1 --device=cpu"


def open_viewer(args):
    # torch, warp, mujoco and viser load here, after the flags are parsed and viser is checked for
    from humanoid_gym.run import load_run
    from humanoid_gym.viewer import PolicyViewer

    run, env, runner = load_run(args, default_num_envs=1, edit_env_cfg=apply_evaluation_overrides)
    checkpoint = run.checkpoint
    if args.env >= env.num_envs:
        raise UserError(f"--env={args.env}, but there are {env.num_envs} envs (--num_envs)")
    policy = runner.get_inference_policy(device=str(env.device))
    viewer = PolicyViewer(env, policy, args.env, args.host, args.port)
    host = "localhost" if args.host in ("0.0.0.0", "") else args.host
    print(f"viewing env {args.env} of {args.task} from {checkpoint}: http://{host}:{viewer.port}", flush=True)
    return viewer


def check_viewer_installed() -> None:
    """viser is an extra (setup.py): say how to get it before a run is loaded, not after."""
    try:
        import viser  # noqa: F401
    except ImportError:
        raise UserError('view.py needs the viewer extra: pip install -e ".[viewer]"') from None


def main() -> None:
    args = get_args("Watch a trained policy live in the browser (viser).", EXTRA, flags=RUN_FLAGS, example=EXAMPLE,
                    defaults={"num_envs": 1, "load_run": -1})
    check_viewer_installed()
    viewer = None
    try:
        viewer = open_viewer(args)
        viewer.run(args.steps)
    except KeyboardInterrupt:  # exit status 130, as train.py and play.py
        if viewer is not None:
            viewer.close()
        print(f"interrupted after {viewer.steps if viewer is not None else 0} policy steps", flush=True)
        sys.stderr.flush()
        # a viewer has nothing to save, and the interpreter's teardown of torch, warp and mujoco
        # takes seconds under load (25 s seen): leave at once
        os._exit(130)
    viewer.close()


if __name__ == "__main__":
    run_main(main)
