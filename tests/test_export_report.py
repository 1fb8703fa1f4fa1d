"""`cellplan check --report R.pdf --export FOLDER` (issue 39): the programs written from the certified run are the
ones `cellplan export` writes, and the signed report names each by its SHA-256."""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "cellplan.cli", *args], capture_output=True, text=True, cwd=ROOT,
                          env=dict(os.environ, PYTHONPATH=ROOT))


def test_the_report_names_the_exported_programs_by_sha256(tmp_path):
    pypdf = pytest.importorskip("pypdf")
    cell = os.path.join(ROOT, "cells", "dual_arm_conveyor.yaml")
    r = _cli("check", cell, "--report", str(tmp_path / "r.pdf"), "--export", str(tmp_path / "progs"), "--json")
    assert r.returncode == 0, r.stderr
    assert "CP501" in r.stdout
    files = sorted(os.listdir(tmp_path / "progs"))
    assert files == ["left.mod", "left.script", "left.src", "plan.json", "right.mod", "right.script", "right.src"]
    text = "".join(page.extract_text() for page in pypdf.PdfReader(str(tmp_path / "r.pdf")).pages)
    flat = "".join(text.split())
    for f in files:
        sha = hashlib.sha256((tmp_path / "progs" / f).read_bytes()).hexdigest()
        assert sha in flat, f
    # the same bytes as `cellplan export` (its run is not certified again, its moves are the same)
    e = _cli("export", cell, "--format", "urscript", "-o", str(tmp_path / "ur"))
    assert e.returncode == 0, e.stderr
    for name in ("left.script", "right.script"):
        assert (tmp_path / "ur" / name).read_bytes() == (tmp_path / "progs" / name).read_bytes()
