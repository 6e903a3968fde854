"""legged_gym's command-line flags, and the wrapper that turns bad input into one error line."""

from __future__ import annotations

import argparse
import sys

import torch

from humanoid_gym.utils.errors import UserError


def default_device() -> str:
    return "cuda:0" if torch.cuda.is_available() else "cpu"


def get_args(description: str = "", extra: list[dict] | None = None, argv=None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--task", type=str, default="h1_walking", help="registered task name")
    parser.add_argument("--num_envs", type=int, default=None, help="parallel worlds (default: config; 16 on cpu)")
    parser.add_argument("--headless", action="store_true", help="no viewer (always true: rendering is offscreen)")
    parser.add_argument("--resume", action="store_true", help="resume training from a checkpoint")
    parser.add_argument("--load_run", type=str, default=None, help="run folder name, or -1 for the latest")
    parser.add_argument("--checkpoint", type=int, default=None, help="iteration of model_<it>.pt, -1 = latest")
    parser.add_argument("--experiment_name", type=str, default=None)
    parser.add_argument("--run_name", type=str, default=None)
    parser.add_argument("--max_iterations", type=int, default=None)
    parser.add_argument("--seed", type=int, default=None)
    parser.add_argument("--device", type=str, default=None, help="cpu, cuda or cuda:i (default: cuda:0 if present)")
    for spec in extra or []:
        spec = dict(spec)
        parser.add_argument(spec.pop("name"), **spec)
    args = parser.parse_args(argv)
    if args.device is None:
        args.device = default_device()
    if args.device == "cuda":
        args.device = "cuda:0"
    return args


def run_main(main) -> None:
    """Run a script's main(); a UserError becomes one line on stderr and exit status 2."""
    try:
        main()
    except UserError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(2)
