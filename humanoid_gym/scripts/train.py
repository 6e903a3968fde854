"""Train a skill or a task with PPO:  python humanoid_gym/scripts/train.py --task=h1_walking"""

from __future__ import annotations

import os

from humanoid_gym.utils.cli import TRAIN_FLAGS, check_seed, get_args, run_main
from humanoid_gym.utils.errors import UserError

EXAMPLE = ("python humanoid_gym/scripts/train.py --task=h1_walking --num_envs=4096\n"
           "  python humanoid_gym/scripts/train.py --task=h1_walking --resume --load_run=-1 --max_iterations=500\n"
           "  python humanoid_gym/scripts/train.py --task=h1_buttonpress --method=mcp\n"
           "  python humanoid_gym/scripts/train.py --task=h1_buttonpress --skills=reaching   # w/o Walking\n"
           "  python humanoid_gym/scripts/train.py --task=h1_walking --vision=rgb,depth   # head camera images")
EXTRA = [
    {"name": "--method", "type": str, "default": None,
     "help": "skillblender (a task's default), ppo, hb, sequential, mcp, no_softmax (see rl/methods.py)"},
    {"name": "--skills", "type": str, "default": None,
     "help": "a subset of the task's skills, e.g. walking,reaching (default: all of them)"},
    {"name": "--vision", "type": str, "default": None,
     "help": "head camera groups to observe: rgb, depth, segmentation, points, comma-separated, or none "
             "(default: the task's config; a resumed run keeps its own)"},
]


def train(args) -> str:
    """Returns the run folder."""
    from humanoid_gym.envs.base.vision import parse_groups
    from humanoid_gym.loading import saved_configs
    from humanoid_gym.rl.distributed import local_device_and_seed
    from humanoid_gym.utils import runs
    from humanoid_gym.utils.config_check import check_values
    from humanoid_gym.utils.task_registry import apply_train_args, config_dicts, task_registry

    if not args.resume and (args.load_run is not None or args.checkpoint is not None):
        raise UserError("--load_run and --checkpoint choose what to continue: add --resume "
                        "(a new run always starts from scratch)")
    from humanoid_gym.rl.methods import method_label, parse_skills, run_tag, saved_method

    method, skills = getattr(args, "method", None), parse_skills(getattr(args, "skills", None))
    vision = parse_groups(getattr(args, "vision", None))
    # fails fast on an unknown task, method or skill
    env_cfg, train_cfg = task_registry.get_cfgs(args.task, method=method, skills=skills)
    apply_train_args(train_cfg, args)
    where = f"the config of {args.task}"
    resume_path = None
    if train_cfg.runner.resume:
        experiment = train_cfg.runner.experiment_name
        run = runs.find_run(experiment, train_cfg.runner.load_run if train_cfg.runner.load_run is not None else -1)
        resume_path = runs.find_checkpoint(run, train_cfg.runner.checkpoint if train_cfg.runner.checkpoint is not None else -1)
        runs.load_checkpoint(resume_path)  # a broken checkpoint fails before the env is built
        saved = runs.load_config(run)
        if saved.get("task") != args.task:
            raise UserError(f"run {run} was trained on task '{saved.get('task')}', not '{args.task}'")
        saved_name, saved_without = saved_method(saved)
        if (method is not None or skills is not None) and saved_name is not None and \
                (train_cfg.method.name, list(train_cfg.method.without)) != (saved_name, saved_without):
            trained = saved_name + (" w/o " + ", ".join(saved_without) if saved_without else "")
            raise UserError(f"run {run} trained {trained}, not {method_label(train_cfg)}: a resumed run continues "
                            "with its own method and skills (drop --method and --skills, or start a new run)")
        # the run's config.yaml wins over the task's config classes, hand edits included, as when
        # play.py and evaluate.py rebuild it; the flags given still override it
        env_cfg, train_cfg = saved_configs(args.task, saved, run)
        apply_train_args(train_cfg, args)
        where = os.path.join(run, runs.CONFIG_FILE)
    if vision is not None:
        env_cfg.vision.groups = list(vision)
    if train_cfg.runner.max_iterations < 1:
        raise UserError(f"max_iterations must be at least 1 ({where} says {train_cfg.runner.max_iterations})")
    check_values(*config_dicts(env_cfg, train_cfg), where)
    train_cfg.seed = check_seed(train_cfg.seed, "seed")  # a config's -1 draws one, as --seed=-1 does
    args.device, args.seed, is_main_rank = local_device_and_seed(args.device, train_cfg.seed)
    if getattr(train_cfg.policy, "skills", None):  # a blended task: its skills must exist first
        from humanoid_gym.rl.skills import check_skill_sources

        check_skill_sources(train_cfg.policy.skills, env_cfg.asset.name)

    vision_tag = "-".join(env_cfg.vision.groups)
    name = "_".join(filter(None, (run_tag(train_cfg), vision_tag, train_cfg.runner.run_name)))
    run_dir = runs.new_run_dir(train_cfg.runner.experiment_name, name) if is_main_rank else None
    try:
        env, env_cfg = task_registry.make_env(args.task, args, env_cfg)
        runner, train_cfg = task_registry.make_alg_runner(env, args.task, args, train_cfg, log_dir=run_dir)
        if resume_path is not None:
            runner.load(resume_path)
            print(f"resuming from {resume_path} at iteration {runner.current_learning_iteration}")
        if run_dir is not None:
            runs.save_config(run_dir, args.task, *config_dicts(env_cfg, train_cfg))
            print(f"run folder: {run_dir}", flush=True)
        try:
            runner.learn(train_cfg.runner.max_iterations, init_at_random_ep_len=True)
        except KeyboardInterrupt:  # Ctrl-C (or timeout --signal=INT) keeps what was learned so far
            if run_dir is not None and runner.logger.tot_timesteps > 0:  # at least one iteration done
                path = os.path.join(run_dir, f"model_{runner.current_learning_iteration}.pt")
                runner.save(path)
                runs.mark_ended(run_dir, "interrupted")
                print(f"interrupted: saved {path}", flush=True)
            raise  # run_main exits with 130, so a shell or a job queue sees the run was stopped
        if run_dir is not None:
            runs.mark_ended(run_dir, "stopped at its threshold" if runner.stopped_at is not None else "completed")
    finally:
        if run_dir is not None:
            runs.remove_if_unfinished(run_dir)
    if run_dir is not None:
        print(f"done: {run_dir}")
    return run_dir


def main() -> None:
    train(get_args("Train a humanoid_gym skill or task with PPO.", EXTRA, flags=TRAIN_FLAGS, example=EXAMPLE))


if __name__ == "__main__":
    run_main(main)
