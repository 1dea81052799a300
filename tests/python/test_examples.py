"""The sweep examples of tools/python/examples run (short: BIOLOCO_EXAMPLE_DURATION=1) and print their tables."""
import os
import subprocess
import sys

import pytest

from conftest import ROOT


@pytest.mark.parametrize("example, rows", [("weakness_sweep.py", 6), ("speed_sweep.py", 4)])
def test_example_prints_its_table(example, rows, tmp_path):
    env = dict(os.environ, BIOLOCO_EXAMPLE_DURATION="1", BIOLOCO_EXAMPLE_FIGURE_DIR=str(tmp_path), MPLBACKEND="Agg")
    script = ROOT / "tools" / "python" / "examples" / example
    p = subprocess.run([sys.executable, str(script)], cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    assert len(lines) >= rows + 1 and all(len(l.split()) >= 5 for l in lines[1:rows + 1]), p.stdout
