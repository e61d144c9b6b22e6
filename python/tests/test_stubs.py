"""The type stubs say what the module holds: mypy's stubtest compares them with the module."""

import ast
import inspect
import os
import pathlib
import subprocess
import sys

import hybridcat

HERE = pathlib.Path(__file__).parent
PACKAGE = pathlib.Path(hybridcat.__file__).parent


def stub_names(stub: pathlib.Path) -> dict[str, set[str]]:
    """Every class in a stub and the names it declares (methods and properties)."""
    tree = ast.parse(stub.read_text())
    classes = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            classes[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
    return classes


def test_every_public_class_and_member_is_in_the_stubs():
    classes = stub_names(PACKAGE / "__init__.pyi")
    for name in hybridcat.__all__:
        value = getattr(hybridcat, name)
        if not inspect.isclass(value):
            continue
        assert name in classes, f"{name} is missing from __init__.pyi"
        if issubclass(value, BaseException):
            continue
        public = {m for m in vars(value) if not m.startswith("_")}
        assert public <= classes[name], f"{name}: {sorted(public - classes[name])} not in the stub"


def test_stubtest_finds_the_stubs_and_the_module_agree():
    env = dict(os.environ, MYPYPATH=str(PACKAGE.parent))
    done = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "hybridcat", "--concise",
         "--allowlist", str(HERE / "stubtest_allowlist.txt")],
        capture_output=True, text=True, env=env, cwd=PACKAGE.parent, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
