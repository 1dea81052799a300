"""Shared helpers of the bioloco Python-module tests (run by CTest: `python3 -m pytest tests/python` with
PYTHONPATH=build/tools/python and BIOLOCO_CLI set, from the repository root)."""
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
MODEL = "models/gh2010_walker.yaml"
CONTROLLER = "models/controllers/walk_1.25_default.yaml"


@pytest.fixture(autouse=True)
def _in_repository_root(monkeypatch):
    """Relative paths (models/..., the summary's model:) mean the same to the module and to the CLI."""
    monkeypatch.chdir(ROOT)


def cli_path():
    return os.environ.get("BIOLOCO_CLI", str(ROOT / "build" / "tools" / "bioloco"))


def run_cli(*args, expect=0):
    """Runs the `bioloco` command; returns the CompletedProcess (stdout and stderr as text)."""
    p = subprocess.run([cli_path(), *map(str, args)], cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == expect, f"bioloco {' '.join(map(str, args))}: exit {p.returncode}\n{p.stderr}"
    return p


def read_summary_yaml(path):
    """summary.yaml's `key: value` lines (numbers as float, the rest as text)."""
    out = {}
    for line in Path(path).read_text().splitlines():
        if line.startswith("#") or ": " not in line:
            continue
        key, value = line.split(": ", 1)
        try:
            out[key] = float(value)
        except ValueError:
            out[key] = value.strip('"')
    return out
