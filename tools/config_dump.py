"""Every resolved config (every registered task x every method it takes) as one JSON document, with
project paths made relative: what a refactor that changes no behaviour must leave identical.

    python tools/config_dump.py > /tmp/after.json      # and the same in a checkout of the commit before
    python tools/config_dump.py --compare /tmp/before.json
"""

from __future__ import annotations

import argparse
import json
import os
import sys

# the checkout this file is in, also where another checkout is pip-installed in editable mode
sys.meta_path[:] = [f for f in sys.meta_path if "editable" not in repr(f).lower()]
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

import humanoid_gym  # noqa: E402
from humanoid_gym.envs.base.base_config import to_dict  # noqa: E402
from humanoid_gym.rl.methods import METHODS  # noqa: E402
from humanoid_gym.utils import task_registry  # noqa: E402
from humanoid_gym.utils.errors import UserError  # noqa: E402


def dump() -> dict:
    out = {}
    for name in task_registry.task_names():
        for method in METHODS:
            try:
                env_cfg, train_cfg = task_registry.get_cfgs(name, method=method)
            except UserError:  # a method the task does not take (a skill and a composing method, hb on farreach)
                continue
            out[f"{name} {method}"] = [to_dict(env_cfg), to_dict(train_cfg)]
    return json.loads(json.dumps(out, sort_keys=True, default=str).replace(humanoid_gym.ROOT_DIR, "<root>"))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--compare", help="a dump to compare with: the pairs that differ are listed")
    args = parser.parse_args()
    now = dump()
    if not args.compare:
        print(json.dumps(now, sort_keys=True, indent=1))
        return
    with open(args.compare) as f:
        before = json.load(f)
    differ = sorted(k for k in set(now) | set(before) if now.get(k) != before.get(k))
    print(f"{len(now)} configs, {len(differ)} differ" + (": " + ", ".join(differ) if differ else ""))
    sys.exit(1 if differ else 0)


if __name__ == "__main__":
    main()
