"""docs/python.md shows what the module does: its Python blocks run, and its command's output is
what the command prints now."""

import os
import pathlib
import subprocess
import sys

import pytest

import hybridcat

REPO = pathlib.Path(__file__).resolve().parents[2]
DOC = REPO / "docs" / "python.md"
PACKAGE_ROOT = pathlib.Path(hybridcat.__file__).parent.parent


def blocks(language: str) -> list[str]:
    """The fenced blocks whose fence names `language` ("" for none), in order."""
    found, body, fence = [], None, None
    for line in DOC.read_text().splitlines(keepends=True):
        if body is None and line.startswith("```"):
            body, fence = [], line[3:].strip()
        elif body is not None and line.startswith("```"):
            if fence == language:
                found.append("".join(body))
            body = None
        elif body is not None:
            body.append(line)
    return found


@pytest.mark.parametrize("code", blocks("python"), ids=lambda code: code.splitlines()[-1][:40])
def test_every_python_block_runs(code, tmp_path):
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          cwd=tmp_path, env=dict(os.environ, PYTHONPATH=str(PACKAGE_ROOT)),
                          timeout=300)
    assert done.returncode == 0, done.stderr


def test_the_example_prints_what_the_document_shows(tmp_path):
    shown = [b for b in blocks("") if b.startswith("$ PYTHONPATH=build/python python3 examples/")]
    assert len(shown) == 1
    command, *output = shown[0].splitlines()
    args = command.split()[2:]  # after "$ PYTHONPATH=..."
    args[args.index("-o") + 1] = str(tmp_path / "curves.png")
    done = subprocess.run([sys.executable, *args[1:]], capture_output=True, text=True, cwd=REPO,
                          env=dict(os.environ, PYTHONPATH=str(PACKAGE_ROOT)), timeout=600)
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines() == output
