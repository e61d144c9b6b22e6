"""The example script runs as its docstring says and draws its plot."""

import os
import pathlib
import subprocess
import sys

import hybridcat

SCRIPT = pathlib.Path(__file__).resolve().parents[2] / "examples" / "python" / "compare_learners.py"


def test_compare_learners_prints_the_table_and_writes_the_plot(tmp_path):
    out = tmp_path / "curves.png"
    env = dict(os.environ, PYTHONPATH=str(pathlib.Path(hybridcat.__file__).parent.parent))
    done = subprocess.run(
        [sys.executable, str(SCRIPT), "--variant", "exact", "--streams", "4", "--objects", "40",
         "-o", str(out)], capture_output=True, text=True, env=env, timeout=300)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[0] == "sorting, exact features, 4 streams of 40 objects"
    rows = {line[:36].strip(): line[36:].split() for line in lines[2:]}
    assert set(rows) == {"hybridcat default", "hybridcat reference (the paper)",
                         "LinUCB (alpha 0.25, in Python)"}
    for median, p10, p90 in rows.values():
        assert 0 <= float(p10) <= float(median) <= float(p90) <= 40
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
