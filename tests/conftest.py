from __future__ import annotations

import os
from pathlib import Path

import pytest
from click.testing import CliRunner

ROOT = Path(__file__).resolve().parents[1]
CELLS = ROOT / "cells"
SHARED = ROOT.parent / "shared"
ROBOTS = SHARED / "data" / "robots"
UR5_URDF = ROBOTS / "example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"
UR10_URDF = ROBOTS / "example-robot-data/robots/ur_description/urdf/ur10_robot.urdf"


def pytest_configure(config):
    os.environ.setdefault("NO_COLOR", "1")
    # cache entries are signed (cellplan/cache.py): a fixed test key, never the user's key file
    os.environ.setdefault("CELLPLAN_CACHE_KEY", "cellplan test suite")


@pytest.fixture(autouse=True)
def cache_dir(tmp_path, monkeypatch):
    """Every test gets its own workspace cache (CELLPLAN_CACHE_DIR), never the user's."""
    folder = tmp_path / "cellplan-cache"
    monkeypatch.setenv("CELLPLAN_CACHE_DIR", str(folder))
    return folder


@pytest.fixture
def run():
    """Run the CLI in-process; returns click's Result (exit_code, output)."""
    from cellplan.cli import cli

    runner = CliRunner()

    def _run(*args):
        return runner.invoke(cli, [str(a) for a in args], catch_exceptions=False)

    return _run


needs_shared = pytest.mark.skipif(not ROBOTS.is_dir(), reason="../shared/data/robots not present")
