"""The README's worked examples (changing one number, adding a robot, adding a task) run as written."""

import os
import re

import pytest

from humanoid_gym import ROOT_DIR

DOC = os.path.join(ROOT_DIR, "README.md")


def sections() -> dict[str, str]:
    text = open(DOC).read()
    out = {}
    for part in re.split(r"^#{2,3} ", text, flags=re.M)[1:]:
        title, body = part.split("\n", 1)
        out[title.strip()] = "\n".join(re.findall(r"```python\n(.*?)```", body, flags=re.S))
    return out


@pytest.mark.parametrize("title", ["Changing one number", "Adding a robot", "Adding a task"])
def test_the_example_runs(title):
    from humanoid_gym.utils import task_registry

    code = sections()[title]
    assert code, title
    before = set(task_registry.task_names())
    try:
        exec(compile(code, f"{DOC}: {title}", "exec"), {"__name__": "docs_example"})
    finally:
        for name in set(task_registry.task_names()) - before:
            for table in (task_registry.task_classes, task_registry.env_cfgs, task_registry.train_cfgs):
                table.pop(name, None)
