"""The worked examples of docs/architecture.md (changing one number, adding a robot, adding a task) run as
written, and every relative link of the README and docs/ leads to a file and heading that exist."""

import os
import re

import pytest

from humanoid_gym import ROOT_DIR

DOC = os.path.join(ROOT_DIR, "docs", "architecture.md")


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


def _anchors(path: str) -> set[str]:
    """GitHub's anchors of a markdown file's headings."""
    found, in_code = set(), False
    for line in open(path).read().split("\n"):
        if line.startswith("```"):
            in_code = not in_code
        heading = None if in_code else re.match(r"^#{1,4} (.*)$", line)
        if heading:
            found.add(re.sub(r"[^\w\- ]", "", heading.group(1).strip().lower()).replace(" ", "-"))
    return found


def test_the_readme_and_docs_links_lead_somewhere():
    pages = [os.path.join(ROOT_DIR, "README.md")] + [
        os.path.join(ROOT_DIR, "docs", f) for f in sorted(os.listdir(os.path.join(ROOT_DIR, "docs"))) if f.endswith(".md")]
    broken = []
    for page in pages:
        for link in re.findall(r"\]\(([^)\s]+)\)", open(page).read()):
            if link.startswith(("http://", "https://")):
                continue
            file, _, anchor = link.partition("#")
            target = os.path.normpath(os.path.join(os.path.dirname(page), file)) if file else page
            if not os.path.exists(target):
                broken.append(f"{os.path.relpath(page, ROOT_DIR)}: {link} (no such file)")
            elif anchor and target.endswith(".md") and anchor not in _anchors(target):
                broken.append(f"{os.path.relpath(page, ROOT_DIR)}: {link} (no such heading)")
    assert not broken, "\n".join(broken)
    assert len(open(pages[0]).read()) < 30_000  # the README: install, train, play, evaluate, test, results; the rest in docs/
