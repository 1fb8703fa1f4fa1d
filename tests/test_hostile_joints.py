"""Hostile joint values, joint counts, programs and pose files (issue #36: W4, W5, W6, I2, I5, H5, M1, M2): each
a located finding at validate or a stated limit (exit 2), never an internal error or an unbounded allocation."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
import tracemalloc

import numpy as np
import pytest

HOME = "[0, -90, 90, -90, -90, 0]"
HEADER = "name,x_mm,y_mm,z_mm,roll_deg,pitch_deg,yaw_deg\n"


def _write(tmp_path, name, text):
    f = tmp_path / name
    f.write_text(textwrap.dedent(text))
    return f


def _ur5e(tmp_path, home=HOME, joints=HOME, extra=""):
    """A UR5e (joint limits ±360°) with one program move to ``joints``; its lines as written."""
    return _write(tmp_path, "c.yaml", f"""\
        robots:
          - name: a
            model: ur5e
            home: {home}
            program:
              - move: {{joints: {joints}}}
        {extra}""")


def _findings(run, command, f):
    r = run(command, f, "--format", "json", *(("--jobs", "1") if command == "check" else ()))
    d = json.loads(r.stdout)
    return r.exit_code, [x for file in d["files"] for x in file["findings"] if x["severity"] != "info"]


def _at(f, line_needle, value):
    """(line, column) of ``value`` on the line holding ``line_needle``, counted by hand from the file's text."""
    for n, text in enumerate(f.read_text().splitlines(), 1):
        if line_needle in text:
            return n, text.index(value, text.index(line_needle)) + 1
    raise AssertionError(line_needle)


# --------------------------------------------------------------------------- #
# W4: joint values outside the joint's limits


def test_home_and_program_joints_beyond_the_limits_are_located_errors(run, tmp_path):
    f = _ur5e(tmp_path, "[400, -90, 90, -90, -90, 0]", "[0, -90, 90, -90, -361, 0]")
    rc, found = _findings(run, "validate", f)
    assert rc == 1
    errors = {(x["key"], x["line"], x["column"]) for x in found if x["code"] == "CP010"}
    assert errors == {("robots[0].home[0]", *_at(f, "home:", "400")),
                      ("robots[0].program[0].move.joints[4]", *_at(f, "joints:", "-361"))}
    msg = next(x["message"] for x in found if x["key"] == "robots[0].home[0]")
    assert "400 deg" in msg and "[-360, 360]" in msg and "shoulder_pan" in msg
    rc, found = _findings(run, "check", f)
    assert rc == 1 and {x["code"] for x in found} >= {"CP010"} and "CP000" not in {x["code"] for x in found}


def test_joint_values_on_the_limits_and_in_other_units_pass(run, tmp_path):
    """±360° is inside ±360° (closed limits); 6.2832 rad and '-6.283 rad' too; 360.001° is not."""
    f = _ur5e(tmp_path, "[360, -90, 90, -90, -90, -360]", "['6.2831 rad', -90, 90, -90, '-6.2831 rad', 0]")
    rc, found = _findings(run, "validate", f)
    assert rc == 0 and not [x for x in found if x["severity"] == "error"], found
    f = _ur5e(tmp_path, "[360.001, -90, 90, -90, -90, 0]")
    rc, found = _findings(run, "validate", f)
    assert rc == 1 and [x["key"] for x in found if x["code"] == "CP010"] == ["robots[0].home[0]"]


def test_a_translational_joint_beyond_its_stroke(run, tmp_path):
    f = _write(tmp_path, "t.yaml", """\
        robots:
          - name: lift
            kinematics:
              vector:
                joints: [{type: T, e: z, limits: [0, 500]}, {type: R, e: z, b: [0, 0, 100], limits: [-170, 170]}]
            home: [0, 0]
            program:
              - move: {joints: [650, 10]}
        """)
    rc, found = _findings(run, "validate", f)
    assert rc == 1
    [x] = [x for x in found if x["code"] == "CP010"]
    assert x["key"] == "robots[0].program[0].move.joints[0]" and (x["line"], x["column"]) == _at(f, "joints: [6", "650")
    assert "650 mm" in x["message"] and "[0, 500] mm" in x["message"]


# --------------------------------------------------------------------------- #
# W5, I2: values that are not finite, not of the joint's dimension, or absurd


@pytest.mark.parametrize("value", [".nan", "-.inf", ".inf", "'1e-9 s'", "'3 kg'", "1e308", "-1e308", "'1e400'",
                                   "'12 parsecs'"])
@pytest.mark.parametrize("where", ["home", "joints"])
def test_broken_joint_values_are_located_at_validate(run, tmp_path, value, where):
    vals = f"[0, -90, 90, {value}, -90, 0]"
    f = _ur5e(tmp_path, vals, HOME) if where == "home" else _ur5e(tmp_path, HOME, vals)
    rc, found = _findings(run, "validate", f)
    key = "robots[0].home[3]" if where == "home" else "robots[0].program[0].move.joints[3]"
    assert rc == 1 and [(x["code"], x["key"]) for x in found if x["severity"] == "error"] == [("CP010", key)]
    x = next(x for x in found if x["key"] == key)
    assert (x["line"], x["column"]) == _at(f, "home:" if where == "home" else "joints:", value)
    for command in ("check", "simulate"):  # never an internal error, never an unlocated message
        r = run(command, f)
        assert r.exit_code in (1, 2) and "CP000" not in r.output and "internal error" not in r.output
        assert f"{f}:{x['line']}:{x['column']}" in r.output


def test_a_joint_without_limits_takes_ten_turns_not_more(run, tmp_path):
    def cell(v):
        return _write(tmp_path, "u.yaml", f"""\
            robots:
              - name: spin
                kinematics: {{vector: {{joints: [{{type: R, e: z}}], end: [500, 0, 0]}}}}
                home: [0]
                program:
                  - move: {{joints: [{v}]}}
            """)

    assert _findings(run, "validate", cell(3600))[0] == 0  # ten turns
    for v in (3600.5, 1e308, "'-1e300 deg'"):
        rc, found = _findings(run, "validate", cell(v))
        [x] = [x for x in found if x["code"] == "CP010"]
        assert rc == 1 and x["key"] == "robots[0].program[0].move.joints[0]" and "10 turns" in x["message"]


# --------------------------------------------------------------------------- #
# I5: the number of joints


def _arm(n: int, parallel: bool = False, link: float = 100) -> str:
    axes = (["z", "z"] if parallel else ["z", "y"]) + ["y" if k % 2 == 0 else "z" for k in range(n - 2)]
    rows = ", ".join(f"{{type: R, e: {a}, b: [{link if k else 0}, 0, 0], limits: [-170, 170]}}"
                     for k, a in enumerate(axes))
    return (f"robots:\n  - name: a\n    kinematics:\n      vector:\n        joints: [{rows}]\n"
            f"        end: [0, 0, 100]\n")


def test_more_than_sixteen_joints_is_a_located_error(run, tmp_path):
    from cellplan.check.joints import MAX_JOINTS

    assert MAX_JOINTS == 16  # the documented limit (docs/limits.md)
    ok = _write(tmp_path, "a16.yaml", _arm(16))
    assert _findings(run, "validate", ok)[0] == 0
    bad = _write(tmp_path, "a33.yaml", _arm(33))  # 33: past numpy's 32 dimensions
    rc, found = _findings(run, "validate", bad)
    assert rc == 1
    [x] = [x for x in found if x["severity"] == "error"]
    assert x["code"] == "CP010" and x["key"] == "robots[0].kinematics.vector.joints" and "33" in x["message"]
    assert x["line"] == _at(bad, "joints:", "joints")[0]
    r = run("reach", bad, "--no-workspace")
    assert r.exit_code == 2 and "at most 16" in r.output and "internal error" not in r.output


# --------------------------------------------------------------------------- #
# M1: the joint-range grid of a robot without a shoulder


def test_the_range_grid_is_the_full_grid_up_to_its_cap_and_bounded_beyond():
    from cellplan.kinematics.chain import chain_from_vectors
    from cellplan.reach.verdicts import MAX_GRID, range_grid

    def chain(n):
        return chain_from_vectors([{"type": "R", "e": (0, 0, 1), "b": (0.1, 0, 0),
                                    "limits": (-1.0 - 0.1 * k, 2.0 + 0.2 * k)} for k in range(n)])

    ch = chain(3)
    g = range_grid(ch, 5)  # by hand: every combination of {lo, 3lo/4 + hi/4, (lo+hi)/2, ...}
    levels = [np.linspace(-1.0 - 0.1 * k, 2.0 + 0.2 * k, 5) for k in range(3)]
    want = {(a, b, c) for a in levels[0] for b in levels[1] for c in levels[2]}
    assert g.shape == (125, 3) and {tuple(r) for r in g} == want
    assert range_grid(chain(8), 5).shape == (5 ** 8, 8) == (MAX_GRID, 8)
    for n in (11, 16):  # 5^11 points were 4.3 GB
        ch = chain(n)
        tracemalloc.start()
        g = range_grid(ch, 5)
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        assert g.shape == (MAX_GRID, n) and peak < 200e6
        lo, hi = ch.sampling_limits()
        on_level = np.isclose((g - lo) / (hi - lo) * 4, np.round((g - lo) / (hi - lo) * 4))
        assert on_level.all() and (g >= lo - 1e-12).all() and (g <= hi + 1e-12).all()


def test_reach_of_an_eleven_joint_arm_without_a_shoulder_stays_in_memory(tmp_path):
    """The issue's case (`reach --no-workspace` took 4.3 GB): run in a process held to 1.5 GB of address space."""
    f = _write(tmp_path, "a11.yaml", _arm(11, parallel=True, link=200)  # no solution: the reason needs the grid
               + "targets:\n  - {name: t1, robot: a, xyz: [1500, 0, 1400], rpy: [180, 0, 0]}\n")
    code = ("import resource, sys; resource.setrlimit(resource.RLIMIT_AS, (1_500_000_000, 1_500_000_000)); "
            "from cellplan.cli import cli; sys.argv = ['cellplan', 'reach', sys.argv[1], '--no-workspace']; cli()")
    env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1")
    r = subprocess.run([sys.executable, "-c", code, str(f)], capture_output=True, text=True, env=env, timeout=300)
    assert r.returncode in (0, 1), r.stdout + r.stderr
    assert "out of memory" not in r.stderr and "t1" in r.stdout


def test_the_out_of_memory_hint_names_only_options_the_command_uses(run, tmp_path, monkeypatch):
    from cellplan.reach import cells

    def boom(*a, **k):
        raise MemoryError

    monkeypatch.setattr(cells, "cell_reach", boom)
    f = _ur5e(tmp_path)
    r = run("reach", f, "--no-workspace")
    assert r.exit_code == 2 and "out of memory" in r.output and "--resolution" not in r.output
    r = run("reach", f)
    assert r.exit_code == 2 and "--resolution" in r.output


# --------------------------------------------------------------------------- #
# W6: a program that does nothing


@pytest.mark.parametrize("line", ["grip: false", "release: false"])
def test_a_program_of_false_grips_says_what_is_wrong(run, tmp_path, line):
    f = _write(tmp_path, "g.yaml", f"""\
        robots:
          - name: a
            model: ur5e
            home: {HOME}
            program:
              - {{{line}}}
        """)
    rc, found = _findings(run, "validate", f)
    assert rc == 1
    got = {(x["code"], x["key"], x["line"]) for x in found if x["severity"] == "error"}
    key = line.split(":")[0]
    assert got == {("CP010", "robots[0].program", _at(f, "program:", "program")[0]),
                   ("CP010", f"robots[0].program[0].{key}", _at(f, line, key)[0])}
    assert any("no move" in x["message"] for x in found)
    rc, found = _findings(run, "check", f)
    assert rc == 1 and any("no move" in x["message"] for x in found)
    r = run("simulate", f)
    assert r.exit_code == 2 and "no move" in r.output and "see the findings" not in r.output


def test_a_false_grip_between_moves_is_located_and_a_true_one_is_not(run, tmp_path):
    f = _write(tmp_path, "g.yaml", f"""\
        robots:
          - name: a
            model: ur5e
            home: {HOME}
            program:
              - move: {{joints: [10, -90, 90, -90, -90, 0]}}
              - grip: true
              - release: false
              - move: {{joints: {HOME}}}
        """)
    rc, found = _findings(run, "validate", f)
    assert rc == 1
    assert [(x["key"], x["line"]) for x in found if x["severity"] == "error"] == [
        ("robots[0].program[2].release", _at(f, "release: false", "release")[0])]


# --------------------------------------------------------------------------- #
# H5, M2: pose files


def _poses(tmp_path, rows: int, name="p.csv") -> str:
    p = tmp_path / name
    with open(p, "w") as fh:
        fh.write(HEADER)
        fh.writelines(f"p{i},{300 + i % 100},{i % 50},400,180,0,0\n" for i in range(rows))
    return str(p)


def test_poses_up_to_the_row_limit_are_read_and_one_more_is_refused(tmp_path):
    from cellplan import io
    from cellplan.errors import InputError

    assert io.MAX_POSES == 50_000
    names, T = io.read_poses_csv(_poses(tmp_path, 50_000))
    assert len(names) == 50_000 and T.shape == (50_000, 4, 4) and names[-1] == "p49999"
    assert np.allclose(T[7, :3, 3], [0.307, 0.007, 0.4])  # row p7: 307, 7, 400 mm
    with pytest.raises(InputError, match=r"p.csv:50002:1: more than 50,000 poses"):
        io.read_poses_csv(_poses(tmp_path, 50_001))


def test_ik_above_the_row_limit_is_exit_2_before_any_ik(run, tmp_path, monkeypatch):
    from cellplan.reach import verdicts

    solved = []

    def check(self, T, names, progress=None):  # stands in for the IK: records what it was given
        solved.append(len(T))
        return []

    monkeypatch.setattr(verdicts.RobotReach, "check", check)
    f = _ur5e(tmp_path)
    assert run("ik", f, "--poses", _poses(tmp_path, 50_000)).exit_code == 0 and solved == [50_000]
    r = run("ik", f, "--poses", _poses(tmp_path, 50_001))
    assert r.exit_code == 2 and "more than 50,000 poses" in r.output and "docs/limits.md" in r.output
    assert solved == [50_000]  # refused before any IK


def test_a_large_poses_file_is_refused_in_bounded_memory(tmp_path):
    """Under the 8 MB size limit a file of short rows holds 550,000 rows: the reading stops at the row limit, so
    memory follows the rows read (the whole file was parsed into lists: 200 MB took 5.5 GB); over 8 MB, exit 2
    before reading."""
    from cellplan import io
    from cellplan.errors import InputError

    p = tmp_path / "short.csv"
    p.write_text(HEADER + "p,1,2,3,0,0,0\n" * 550_000)
    assert p.stat().st_size < io.MAX_POSES_BYTES
    tracemalloc.start()
    with pytest.raises(InputError, match="more than 50,000 poses"):
        io.read_poses_csv(str(p))
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert peak < 120e6, peak
    big = tmp_path / "big.csv"
    big.write_text(HEADER + "p,1,2,3,0,0,0\n" * 650_000)
    with pytest.raises(InputError, match="8 MB limit"):
        io.read_poses_csv(str(big))
