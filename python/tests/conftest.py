"""Shared fixtures: the command-line tool the bindings are compared with, and rendered photos."""

import csv
import os
import pathlib
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli() -> str:
    path = os.environ.get("HYBRIDCAT_CLI")
    if not path or not os.access(path, os.X_OK):
        pytest.fail("HYBRIDCAT_CLI must name the hybridcat tool (ctest sets it)")
    return path


def run_cli(cli: str, *args: str) -> str:
    done = subprocess.run([cli, *args], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, f"hybridcat {' '.join(args)}: {done.stderr}"
    return done.stdout


@pytest.fixture(scope="session")
def renders(cli, tmp_path_factory) -> list[dict[str, str]]:
    """Eight rendered photographs of the scenario's objects, with their true labels."""
    out = tmp_path_factory.mktemp("renders")
    run_cli(cli, "render", "-o", str(out), "-n", "8", "--seed", "3", "--width", "320",
            "--height", "240", "--quiet")
    with open(out / "labels.csv", newline="") as f:
        rows = list(csv.DictReader(row for row in f if not row.startswith("#")))
    for row in rows:
        row["path"] = str(out / row["file"])
    return rows
