"""Run folders: logs/<experiment>/<date>_<run>/ with config.yaml and model_<it>.pt."""

from __future__ import annotations

import difflib
import os
import re
import shutil
from datetime import datetime

import yaml

from humanoid_gym import PACKAGE_DIR, ROOT_DIR, logs_dir
from humanoid_gym.utils.errors import UserError

CONFIG_FILE = "config.yaml"
RECORD_KEYS = ("task", "started", "ended", "env", "train")  # what save_config and mark_ended write
_MODEL = re.compile(r"^model_(\d+)\.pt$")


def experiment_dir(experiment_name: str) -> str:
    return os.path.join(logs_dir(), experiment_name)


def new_run_dir(experiment_name: str, run_name: str = "") -> str:
    """Create logs/<experiment>/<date>_<run>/ now, so an unwritable log folder fails before any work."""
    stamp = datetime.now().strftime("%Y-%m-%d_%H-%M-%S")
    existed = os.path.isdir(experiment_dir(experiment_name))
    # a second run started in the same second (a resume right after its run) gets the stamp -2, -3, ...
    for n in range(1, 1000):
        name = (stamp if n == 1 else f"{stamp}-{n}") + (f"_{run_name}" if run_name else "")
        path = os.path.join(experiment_dir(experiment_name), name)
        if not os.path.exists(path):
            break
    try:
        os.makedirs(path)
        probe = os.path.join(path, ".write_test")
        open(probe, "w").close()
        os.remove(probe)
    except OSError as e:
        if os.path.isdir(path):
            shutil.rmtree(path, ignore_errors=True)
        if not existed and os.path.isdir(experiment_dir(experiment_name)):
            shutil.rmtree(experiment_dir(experiment_name), ignore_errors=True)
        raise UserError(f"cannot write the run folder {path} ({e.strerror}); "
                        "set HUMANOID_GYM_LOGS to a writable folder") from None
    return path


def checkpoints(run_dir: str) -> list[tuple[int, str]]:
    found = []
    for f in os.listdir(run_dir) if os.path.isdir(run_dir) else []:
        m = _MODEL.match(f)
        if m:
            found.append((int(m.group(1)), os.path.join(run_dir, f)))
    return sorted(found)


def _record(run_dir: str) -> dict | None:
    """A run's config.yaml as read for choosing runs (not loading one): None where it is missing or
    not valid YAML, {} where it holds no mapping."""
    try:
        with open(os.path.join(run_dir, CONFIG_FILE)) as f:
            saved = yaml.safe_load(f)
    except (OSError, ValueError, yaml.YAMLError):  # ValueError: not UTF-8 (UnicodeDecodeError)
        return None
    return saved if isinstance(saved, dict) else {}


def _readable(run_dir: str) -> bool:
    """A run whose config.yaml reads as a run record (task, env, train): one -1 may choose."""
    record = _record(run_dir) or {}
    return all(key in record for key in ("task", "env", "train"))


def started_at(run_dir: str) -> float:
    """When a run started: the time its config.yaml records, else (older runs) the file's mtime."""
    path = os.path.join(run_dir, CONFIG_FILE)
    try:
        return datetime.fromisoformat(str((_record(run_dir) or {}).get("started"))).timestamp()
    except (ValueError, TypeError):
        return os.path.getmtime(path) if os.path.isfile(path) else 0.0


def is_path(load_run: str) -> bool:
    return os.sep in load_run or "/" in load_run


def find_run(experiment_name: str, load_run: str | int = -1) -> str:
    """A run folder by name, or (-1) the newest run of the experiment, by recorded start time,
    that holds a checkpoint (folder names can be copied or renamed; the record travels with them)."""
    root = experiment_dir(experiment_name)
    if str(load_run) not in ("-1", ""):
        # a name is a folder of logs/<experiment>/; a path (a committed chunk in runs/) is itself
        path = os.path.abspath(str(load_run)) if is_path(str(load_run)) else os.path.join(root, str(load_run))
        model = _MODEL.match(os.path.basename(path))
        if os.path.isfile(path) and model:  # a checkpoint, not its run
            raise UserError(f"--load_run names a run folder, not a checkpoint: use --load_run={os.path.dirname(path)} "
                            f"--checkpoint={model.group(1)}")
        if not os.path.isdir(path):
            where = os.path.dirname(path)  # the folder it was looked for in: logs/<task>/, or a path's own
            known = [os.path.join(where, d) for d in os.listdir(where)] if os.path.isdir(where) else []
            recent = sorted((r for r in known if os.path.isdir(r)), key=started_at, reverse=True)[:5]
            raise UserError(f"run '{load_run}' not found: looked for {path}"
                            + (f"; the newest runs there: {', '.join(map(os.path.basename, recent))}" if recent else ""))
        return path
    folders = [os.path.join(root, d) for d in os.listdir(root)] if os.path.isdir(root) else []
    runs = [r for r in folders if os.path.isdir(r) and checkpoints(r)]
    unreadable = [r for r in runs if not _readable(r)]
    if unreadable and len(unreadable) == len(runs):  # nothing else to choose: say what is wrong with it
        load_config(max(unreadable, key=started_at))
    if unreadable:  # one bad folder must not break the task's -1: it is skipped, and named
        print(f"note: skipped run folder(s) whose {CONFIG_FILE} cannot be read as a run record: "
              f"{', '.join(sorted(map(os.path.basename, unreadable)))} (--load_run=<name> still takes one)", flush=True)
        runs = [r for r in runs if _readable(r)]
    if not runs:
        raise UserError(f"no run with a checkpoint found: looked in {root}")
    newest = max(runs, key=started_at)
    ended = [r for r in runs if ended_how(r) is not None]
    if newest in ended:
        return newest
    # a run killed after its first checkpoint (out of memory, a machine taken back) is not what
    # "the newest run" means to a user; it is still one --load_run=<name> away
    chosen = max(ended, key=started_at) if ended else newest
    also = f"; using {os.path.basename(chosen)}, the newest that did" if chosen is not newest else ""
    why = "did not end (killed?)"
    print(f"note: the newest run {os.path.basename(newest)} {why}{also}; "
          f"--load_run={os.path.basename(newest)} takes it", flush=True)
    return chosen


def find_checkpoint(run_dir: str, checkpoint: int = -1) -> str:
    found = checkpoints(run_dir)
    if not found:
        raise UserError(f"no checkpoint (model_<it>.pt) in {run_dir}")
    if int(checkpoint) == -1:
        return found[-1][1]
    for it, path in found:
        if it == int(checkpoint):
            return path
    raise UserError(f"checkpoint {checkpoint} not in {run_dir}; it has {[it for it, _ in found]}")


def _relative_to_package(value):
    """Paths inside the project are stored relative to it, so a run folder can be moved or shared."""
    if isinstance(value, dict):
        return {k: _relative_to_package(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_relative_to_package(v) for v in value]
    if isinstance(value, str) and os.path.isabs(value) and value.startswith(ROOT_DIR + os.sep):
        return os.path.relpath(value, ROOT_DIR)
    return value


def save_config(run_dir: str, task: str, env_cfg: dict, train_cfg: dict) -> None:
    os.makedirs(run_dir, exist_ok=True)
    record = {"task": task, "started": datetime.now().isoformat(timespec="microseconds")}
    record.update({"env": _relative_to_package(env_cfg), "train": _relative_to_package(train_cfg)})
    with open(os.path.join(run_dir, CONFIG_FILE), "w") as f:
        yaml.safe_dump(record, f, sort_keys=False)


def output_dir(run_dir: str, kind: str, out: str | None = None) -> str:
    """The folder a script writes what it makes of a run into (evaluate.py's tables, play.py's
    exports), made now, before anything is computed: `out` if given; else the run's own `kind/`,
    except for a committed chunk (the project's runs/, tracked: never written into) or a run folder
    that cannot be written: then logs/<task>/<run>/<kind>. One UserError where it cannot be made."""
    committed = os.path.commonpath([os.path.abspath(run_dir), os.path.join(ROOT_DIR, "runs")]) == os.path.join(ROOT_DIR, "runs")
    if out:
        target = os.path.abspath(out)
    elif committed or not os.access(run_dir, os.W_OK):
        target = os.path.join(logs_dir(), os.path.basename(os.path.dirname(os.path.abspath(run_dir))),
                              os.path.basename(os.path.abspath(run_dir)), kind)
    else:
        target = os.path.join(run_dir, kind)
    return writable_folder(target)


def writable_folder(path: str) -> str:
    """`path` made and written to once (a probe file), or one UserError saying why not."""
    target = os.path.abspath(path)
    if os.path.exists(target) and not os.path.isdir(target):
        raise UserError(f"{target} is a file: --out names a folder to write into")
    try:
        os.makedirs(target, exist_ok=True)
        probe = os.path.join(target, ".write_test")
        with open(probe, "w"):
            pass
        os.remove(probe)
    except OSError as e:
        raise UserError(f"cannot write into {target} ({e.strerror}): give --out=<a writable folder>") from None
    return target


def mark_ended(run_dir: str, how: str, env_steps: int | None = None) -> None:
    """Record in config.yaml how a run ended ('completed', 'stopped: <the stop rule's reason>',
    'interrupted') and after how many env-steps (of this process), so -1 can tell a run that ended
    from one that was killed."""
    path = os.path.join(run_dir, CONFIG_FILE)
    with open(path) as f:
        record = yaml.safe_load(f)
    record["ended"] = {"how": how, "at": datetime.now().isoformat(timespec="seconds")}
    if env_steps is not None:
        record["ended"]["env_steps"] = int(env_steps)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:  # written whole, then swapped in: a kill now leaves the old file
        yaml.safe_dump(record, f, sort_keys=False)
    os.replace(tmp, path)


def ended_how(run_dir: str) -> str | None:
    """How a run ended, or None for one still going or killed (and runs from before the record)."""
    ended = (_record(run_dir) or {}).get("ended")
    return ended.get("how") if isinstance(ended, dict) else None


def load_config(run_dir: str) -> dict:
    path = os.path.join(run_dir, CONFIG_FILE)
    if not os.path.isfile(path):
        raise UserError(f"run {run_dir} has no {CONFIG_FILE}")
    try:
        with open(path) as f:
            saved = yaml.safe_load(f)
    except UnicodeDecodeError:
        raise UserError(f"{path} is not UTF-8 text: fix or restore it") from None
    except yaml.YAMLError as e:
        where = getattr(e, "problem_mark", None)
        line = f" (line {where.line + 1})" if where is not None else ""
        raise UserError(f"{path} is not valid YAML{line}: fix or restore it") from None
    if not isinstance(saved, dict) or not isinstance(saved.get("env"), dict) or not isinstance(saved.get("train"), dict):
        raise UserError(f"{path} is not a humanoid_gym run config (it needs 'task', 'env' and 'train')")
    for key in saved:
        if key not in RECORD_KEYS:  # below env and train, the config loader refuses unknown keys
            near = difflib.get_close_matches(str(key), RECORD_KEYS, n=1)
            hint = f"did you mean {near[0]}? " if near else ""
            raise UserError(f"{path}: unknown top-level key '{key}'; {hint}a run config holds {', '.join(RECORD_KEYS)}")
    return saved


def save_checkpoint(state: dict, path: str) -> None:
    """torch.save to `path` + ".tmp", then renamed: never a truncated file under a checkpoint's name.
    A failed write (a full disk) is one UserError naming the folder and the space the file needs."""
    import torch

    tmp = path + ".tmp"
    try:
        torch.save(state, tmp)
        os.replace(tmp, path)
    except (OSError, RuntimeError) as e:
        size = sum(v.numel() * v.element_size() for v in _tensors(state))
        if os.path.exists(tmp):
            os.remove(tmp)
        folder = os.path.dirname(os.path.abspath(path))
        free = shutil.disk_usage(folder).free if os.path.isdir(folder) else 0
        reason = str(e).splitlines()[0] if str(e) else type(e).__name__
        raise UserError(f"could not write {os.path.basename(path)} in {folder} ({reason}): it needs about "
                        f"{size / 1e6:.1f} MB, {free / 1e6:.1f} MB are free there") from None


def _tensors(value):
    import torch

    if isinstance(value, torch.Tensor):
        yield value
    elif isinstance(value, dict):
        for v in value.values():
            yield from _tensors(v)
    elif isinstance(value, (list, tuple)):
        for v in value:
            yield from _tensors(v)


def drop_old_checkpoints(run_dir: str, keep: int) -> None:
    """Delete all but the newest `keep` model_<it>.pt of a run (runner.keep_checkpoints)."""
    for _, path in checkpoints(run_dir)[:-keep]:
        os.remove(path)


def load_checkpoint(path: str, map_location="cpu") -> dict:
    """torch.load of a model_<it>.pt or skill file; a truncated or foreign file is one clear error."""
    import torch

    if not os.path.isfile(path):
        raise UserError(f"checkpoint not found: {path}")
    try:
        loaded = torch.load(path, weights_only=False, map_location=map_location)
    except Exception as e:  # torch raises RuntimeError, EOFError, UnpicklingError, ... for a bad file
        raise UserError(f"checkpoint {path} cannot be read ({type(e).__name__}): it is truncated or not a "
                        "humanoid_gym checkpoint; pick another with --checkpoint or retrain") from None
    if not isinstance(loaded, dict):
        raise UserError(f"checkpoint {path} is not a humanoid_gym checkpoint (it holds a {type(loaded).__name__})")
    return loaded


def remove_if_unfinished(run_dir: str) -> None:
    """A run that never wrote a checkpoint is not a run: leave nothing half-written behind."""
    if os.path.isdir(run_dir) and not checkpoints(run_dir):
        shutil.rmtree(run_dir, ignore_errors=True)
        print(f"note: no checkpoint was written: removed {run_dir}", flush=True)
        parent = os.path.dirname(run_dir)
        if os.path.isdir(parent) and not os.listdir(parent):
            os.rmdir(parent)


class RunFolder:
    """A training run's folder for its whole life: made now (new_run_dir), its config.yaml written by
    save_config(), how it ended recorded by end(), and on close() (leaving a `with`) removed if it
    never got a checkpoint, so a run that fails early leaves nothing behind."""

    def __init__(self, experiment_name: str, run_name: str = "") -> None:
        self.path = new_run_dir(experiment_name, run_name)

    def save_config(self, task: str, env_cfg: dict, train_cfg: dict) -> None:
        save_config(self.path, task, env_cfg, train_cfg)

    def end(self, how: str, env_steps: int | None = None) -> None:
        mark_ended(self.path, how, env_steps)

    def has_checkpoints(self) -> bool:
        return bool(checkpoints(self.path))

    def close(self, unended: str | None = None) -> None:
        """Remove the folder if it holds no checkpoint; else, with `unended`, record that as how a
        run that has not recorded its end ended (a legged_gym script's runner going away)."""
        remove_if_unfinished(self.path)
        if unended is not None and os.path.isdir(self.path) and ended_how(self.path) is None:
            self.end(unended)

    def __enter__(self) -> "RunFolder":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


class NoRunFolder:
    """What a distributed run's other ranks have instead of a RunFolder: rank 0 alone writes one."""

    path = None

    def save_config(self, *_) -> None:
        pass

    def __enter__(self) -> "NoRunFolder":
        return self

    def __exit__(self, *exc) -> None:
        pass


def store_code_state(run_dir: str) -> None:
    """git/<checkout>.diff in a run folder: this project's commit, status and diff, as rsl_rl's
    runner writes it for PPO runs (runners of our own call this); nothing outside a git checkout."""
    try:
        import git

        repo = git.Repo(PACKAGE_DIR, search_parent_directories=True)
        commit = repo.head.commit
    except Exception:  # an installed copy, or git missing: the run is still a run
        return
    folder = os.path.join(run_dir, "git")
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, f"{os.path.basename(repo.working_dir)}.diff")
    if not os.path.isfile(path):
        with open(path, "w", encoding="utf-8") as f:
            f.write(f"--- git commit ---\n{commit.hexsha}\n\n\n--- git status ---\n{repo.git.status()} \n\n\n"
                    f"--- git diff ---\n{repo.git.diff(commit.tree)}")
