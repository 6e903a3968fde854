"""The package's layers (.importlinter, docs/architecture.md): scripts -> registry | sim2sim | viewer ->
rl -> evaluation -> envs -> sim -> utils, nothing the other way, and only sim/ imports mujoco,
mujoco_warp and warp. import-linter sees imports inside functions too."""

import ast
import importlib.util
import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PACKAGE = os.path.join(ROOT, "humanoid_gym")


def test_the_imports_keep_the_layers():
    if importlib.util.find_spec("importlinter") is None:
        pytest.skip("import-linter is not installed (pip install -e '.[dev]')")
    code = "import sys\nfrom importlinter.cli import lint_imports\nsys.exit(lint_imports(no_cache=True, no_logo=True))\n"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "0 broken" in out.stdout, out.stdout


def _imports_in_functions(path: str):
    """(line, module) of each import of the package's own modules made inside a function."""
    found = []

    def visit(node, in_function: bool) -> None:
        for child in ast.iter_child_nodes(node):
            if in_function and isinstance(child, ast.ImportFrom):
                if child.level or (child.module or "").startswith("humanoid_gym"):
                    found.append((child.lineno, "." * child.level + (child.module or "")))
            elif in_function and isinstance(child, ast.Import):
                found.extend((child.lineno, a.name) for a in child.names if a.name.startswith("humanoid_gym"))
            visit(child, in_function or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)))

    with open(path) as f:
        visit(ast.parse(f.read()), False)
    return found


def test_imports_of_the_package_inside_functions_only_defer_torch_in_the_scripts():
    """A script imports what loads torch, warp and mujoco after its flags are parsed; utils/__init__.py
    reaches the registry as legged_gym's address; utils/cli.py reads the task names from the catalog
    (torch-free, one layer up: .importlinter's one declared up-import of a module); legged_gym's
    task_registry.make_env / make_alg_runner reach run.py, the layer above them. Anywhere else such an
    import belongs at the top."""
    allowed = (os.path.join(PACKAGE, "scripts"), os.path.join(PACKAGE, "utils", "__init__.py"))
    allowed_imports = {("humanoid_gym/utils/cli.py", "humanoid_gym.envs.catalog"), ("humanoid_gym/registry.py", "humanoid_gym")}
    elsewhere = []
    for folder, _, files in os.walk(PACKAGE):
        for name in sorted(files):
            path = os.path.join(folder, name)
            if name.endswith(".py") and not path.startswith(allowed):
                where = os.path.relpath(path, ROOT)
                elsewhere += [f"{where}:{line} {module}" for line, module in _imports_in_functions(path)
                              if (where, module) not in allowed_imports]
    assert not elsewhere, "imports inside functions (move them to the module's top):\n" + "\n".join(elsewhere)


def test_importing_a_script_loads_no_torch_warp_or_mujoco():
    """What lets the scripts' imports sit inside their functions: a bad flag answers before these load."""
    scripts = sorted(n[:-3] for n in os.listdir(os.path.join(PACKAGE, "scripts")) if n.endswith(".py"))
    code = ("import importlib, sys\n"
            f"for name in {scripts!r}:\n"
            "    importlib.import_module('humanoid_gym.scripts.' + name)\n"
            "print(sorted(m for m in ('torch', 'warp', 'mujoco', 'mujoco_warp') if m in sys.modules))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]"


def test_ruff_finds_nothing():
    """ruff.toml's rules (pyflakes, pycodestyle at 140 columns, import order) over the package, tests and tools."""
    if importlib.util.find_spec("ruff") is None:
        pytest.skip("ruff is in the dev extra: pip install -e '.[dev]'")
    out = subprocess.run([sys.executable, "-m", "ruff", "check", "--output-format=concise", "humanoid_gym", "tests", "tools", "lab"],
                         capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-1000:]


@pytest.mark.slow  # about 20 s cold: in the full suite
def test_the_public_api_type_checks():
    """mypy.ini's files (the registry, flags, run folders, catalog, configs, skill contract and files,
    evaluation protocol) have consistent types."""
    if importlib.util.find_spec("mypy") is None:
        pytest.skip("mypy is in the dev extra: pip install -e '.[dev]'")
    out = subprocess.run([sys.executable, "-m", "mypy"], capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-1000:]
