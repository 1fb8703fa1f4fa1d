"""Semantic checks of a validated cell, each with a stable code and severity.

The codes are listed in docs/cell-format.md ("Validation codes"). Checks run
on the SI model and locate their findings through the YAML document.
"""

from __future__ import annotations

import difflib
import math
import os
from typing import Any

from ..errors import Finding, Severity
from .. import yamlio
from . import frames as F
from . import schema as S
from .checks_products import check_products
from .checks_safety import check_safety
from .checks_programs import check_payloads, check_program_lines
from .checks_units import check_unit_slips

E, W, I = Severity.ERROR, Severity.WARNING, Severity.INFO


class Report:
    """Collects located findings of one cell document (shared with the checks of analysis packages)."""

    def __init__(self, doc: yamlio.Document):
        self.doc = doc
        self.findings: list[Finding] = []

    def add(self, severity, code, message, loc: tuple, hint: str = "", key_loc: bool = False):
        line, col = self.doc.locate_key(loc) if key_loc else self.doc.locate(loc)
        self.findings.append(Finding(severity, code, message, self.doc.path, line, col, yamlio.dotted(loc), hint))

    def unknown(self, what: str, name: str, known, loc: tuple, code: str = "CP102"):
        known = sorted(set(known))
        close = difflib.get_close_matches(name, known, n=1, cutoff=0.5)
        if close:
            hint = f"did you mean `{close[0]}`?"
        elif known:
            hint = f"known {what}s: " + ", ".join(known[:12]) + (" ..." if len(known) > 12 else "")
        else:
            hint = f"the cell defines no {what}"
        self.add(E, code, f"unknown {what} `{name}`", loc, hint)


def check_cell(cell: S.Cell, doc: yamlio.Document) -> list[Finding]:
    rep = Report(doc)
    _world(cell, rep)
    _duplicates(cell, rep)
    _frames(cell, rep)
    _robots(cell, rep)
    _grippers(cell, rep)
    _feeders(cell, rep)
    _conveyors(cell, rep)
    check_safety(cell, rep)
    check_products(cell, rep)
    _targets(cell, rep)
    _tasks(cell, rep)
    check_payloads(cell, rep)
    if any(r.payload_diagram or r.max_inertia is not None for r in cell.robots):  # numpy: only when there is one
        from .payload import check_payload_diagram

        check_payload_diagram(cell, rep)
    check_program_lines(cell, rep)
    from .checks_pallets import check_pallets, check_station_places

    check_station_places(cell, rep)
    if any(f.pallet is not None for f in cell.feeders):  # numpy: only for a cell with pallets (validate starts fast)
        check_pallets(cell, rep)
    check_unit_slips(cell, rep)
    _shapes(cell, rep)
    _io(cell, rep)
    return rep.findings


def _io(cell: S.Cell, rep: Report) -> None:
    """`io:` (docs/export.md): a known robot, each number once per robot and direction."""
    robots = [r.name for r in cell.robots]
    for i, t in enumerate(cell.io):
        if t.robot not in robots:
            rep.unknown("robot", t.robot, robots, ("io", i, "robot"))
        for side in ("inputs", "outputs"):
            seen: dict = {}
            for name, n in getattr(t, side).items():
                if n in seen:
                    rep.add(E, "CP010", f"io of `{t.robot}`: {side[:-1]} {n} is both `{seen[n]}` and `{name}`",
                            ("io", i, side, name), "give each signal its own number")
                seen.setdefault(n, name)


# --------------------------------------------------------------------------- #


def _world(cell: S.Cell, rep: Report):
    gx, gy, gz = cell.cell.world.gravity
    norm = math.sqrt(gx * gx + gy * gy + gz * gz)
    if norm == 0:
        rep.add(E, "CP126", "gravity is a zero vector", ("cell", "world", "gravity"), "use [0, 0, -9.81]")
    elif -gz / norm < 1 - 1e-9:
        rep.add(W, "CP126", "gravity is not along -z: ISO 9787 puts the world z axis against gravity",
                ("cell", "world", "gravity"), "choose the world frame with z up, gravity [0, 0, -9.81]")


def _duplicates(cell: S.Cell, rep: Report):
    sections: dict[str, tuple[Any, ...]] = {  # each section's named items
        "robots": cell.robots, "grippers": cell.grippers, "feeders": cell.feeders,
        "conveyors": cell.conveyors, "obstacles": cell.obstacles, "targets": cell.targets,
        "products": cell.products, "tasks": cell.tasks,
    }
    frames_seen: dict[str, tuple] = {}
    for section, items in sections.items():
        seen: dict[str, int] = {}
        for i, item in enumerate(items):
            if item.name in seen:
                rep.add(E, "CP103", f"duplicate {section[:-1]} name `{item.name}` (also {section}[{seen[item.name]}])",
                        (section, i, "name"), "names must be unique")
            else:
                seen[item.name] = i
            if section in ("robots", "feeders", "conveyors", "obstacles", "targets"):
                if item.name in frames_seen and frames_seen[item.name][0] != section:
                    other = frames_seen[item.name]
                    rep.add(E, "CP103", f"`{item.name}` names both a {other[0][:-1]} and a {section[:-1]}; "
                            "frame names must be unique", (section, i, "name"), "rename one of them")
                frames_seen.setdefault(item.name, (section, i))
        if item_is_world := [i for i, it in enumerate(items) if getattr(it, "name", None) == "world"]:
            for i in item_is_world:
                rep.add(E, "CP103", "`world` is the name of the world frame", (section, i, "name"), "choose another name")
    for sname in ("fences",) + tuple(k.section for k in S.DEVICES) + ("zones",):
        items = getattr(cell.safety, sname)
        seen = {}
        for i, item in enumerate(items):
            if item.name in seen:
                rep.add(E, "CP103", f"duplicate name `{item.name}` in safety.{sname}", ("safety", sname, i, "name"))
            seen[item.name] = i
    for c, conv in enumerate(cell.conveyors):
        stops: set[str] = set()
        for s, stop in enumerate(conv.stops):
            if stop.name in stops:
                rep.add(E, "CP103", f"duplicate stop `{stop.name}` on conveyor `{conv.name}`",
                        ("conveyors", c, "stops", s, "name"))
            stops.add(stop.name)


def _pose_refs(cell: S.Cell):
    """(location, relative_to) of every pose that may name a frame."""
    for i, r in enumerate(cell.robots):
        yield ("robots", i, "base", "relative_to"), r.base.relative_to
    for i, f in enumerate(cell.feeders):
        yield ("feeders", i, "pose", "relative_to"), f.pose.relative_to
        for j, p in enumerate(f.picks):
            yield ("feeders", i, "picks", j, "relative_to"), p.relative_to
    for i, c in enumerate(cell.conveyors):
        yield ("conveyors", i, "pose", "relative_to"), c.pose.relative_to
    for i, o in enumerate(cell.obstacles):
        yield ("obstacles", i, "pose", "relative_to"), o.pose.relative_to
    for i, t in enumerate(cell.targets):
        yield ("targets", i, "relative_to"), t.relative_to
    for i, z in enumerate(cell.safety.zones):
        yield ("safety", "zones", i, "relative_to"), z.relative_to
    for i, task in enumerate(cell.tasks):
        if task.place is not None:
            yield ("tasks", i, "place", "relative_to"), task.place.relative_to


def _frames(cell: S.Cell, rep: Report):
    table = F.frame_table(cell)
    known = list(table) + ["world"]
    moving = F.moving_frames(cell)
    reported_cycle = False
    for loc, ref in _pose_refs(cell):
        if ref is None or ref == "world":
            continue
        if ref in moving:
            rep.add(E, "CP121", f"`{ref}` moves with the robot's joints; a fixed pose cannot be given in it",
                    loc, "give the pose in the world frame or in a fixed frame (a robot base, a feeder ...)")
            continue
        if ref not in table:
            rep.unknown("frame", ref, known, loc)
            continue
        try:
            F.ancestry(cell, ref, table)
        except F.FrameError as exc:
            if exc.kind == "cycle" and not reported_cycle:
                rep.add(E, "CP105", str(exc), loc, "one of these poses must be given in the world frame")
                reported_cycle = True


def _metres_in_mm(cell: S.Cell, rep: Report):
    """CP129: lengths that look like metres written in a mm file (a robot base at 0.8, a TCP at 0.15)."""
    if cell.cell.units.length != "mm":
        return

    def small(xyz) -> bool:
        m = max((abs(v) for v in xyz), default=0.0)
        return 0.0 < m < 0.005  # every coordinate under 5 mm, one of them not zero

    hint = "lengths are in mm in this file: write 800 (or \"0.8 m\") for 0.8 m"
    for i, r in enumerate(cell.robots):
        if small(r.base.xyz):
            rep.add(W, "CP129", f"robot `{r.name}` stands {max(abs(v) for v in r.base.xyz) * 1e3:.3g} mm from its "
                    "frame's origin: were metres meant?", ("robots", i, "base", "xyz"), hint)
        if r.tool.tcp is not None and small(r.tool.tcp.xyz):
            rep.add(W, "CP129", f"robot `{r.name}`: its TCP is {max(abs(v) for v in r.tool.tcp.xyz) * 1e3:.3g} mm from "
                    "the flange: were metres meant?", ("robots", i, "tool", "tcp", "xyz"), hint)
    for i, g in enumerate(cell.grippers):
        if small(g.tcp.xyz):
            rep.add(W, "CP129", f"gripper `{g.name}`: its TCP is {max(abs(v) for v in g.tcp.xyz) * 1e3:.3g} mm from the "
                    "flange: were metres meant?", ("grippers", i, "tcp", "xyz"), hint)
    pts = [t for t in cell.targets if any(t.xyz)]
    if pts and all(small(t.xyz) for t in pts):
        rep.add(W, "CP129", "every target lies within 5 mm of its frame's origin: were metres meant?",
                ("targets", 0, "xyz"), hint)


def _programs(cell: S.Cell, rep: Report):
    """CP102: every frame a program moves to exists; every `wait` is a signal some program sets, or a station."""
    table = F.frame_table(cell)
    program_sets = {ins.set for r in cell.robots for ins in r.program if ins.set}
    signals = program_sets | {f.process.done for f in cell.feeders if f.process is not None and f.process.done} | {
        s.signal for c in cell.conveyors for s in c.stops if s.signal}
    stations = {f"{c.name}.{s.name}" for c in cell.conveyors for s in c.stops} | {f.name for f in cell.feeders}
    for i, f in enumerate(cell.feeders):  # a machine started by a signal nothing sets would never run
        if f.process is not None and f.process.start_on and f.process.start_on not in program_sets:
            rep.unknown("signal", f.process.start_on, program_sets,
                        ("feeders", i, "process", "start_on"))
    for i, r in enumerate(cell.robots):
        for k, ins in enumerate(r.program):
            loc = ("robots", i, "program", k)
            if ins.move is not None and ins.move.to is not None and ins.move.to not in table:
                rep.unknown("frame", ins.move.to, list(table), loc + ("move", "to"))
            if ins.wait is not None and ins.wait not in signals | stations:
                rep.unknown("signal or station", ins.wait, signals | stations, loc + ("wait",))
            if ins.at is not None and ins.at not in stations:
                rep.unknown("station", ins.at, stations, loc + ("at",))
    tasks = [t.name for t in cell.tasks]
    for i, t in enumerate(cell.tasks):  # `after:` names tasks (a typo would never be waited for)
        for k, name in enumerate(t.after):
            if name not in tasks:
                rep.unknown("task", name, tasks, ("tasks", i, "after", k))
        if r.program and any(t.robot == r.name for t in cell.tasks):
            rep.add(I, "CP131", f"robot `{r.name}` has a `program`: `simulate` runs it instead of the robot's tasks "
                    "(`reach` still checks the tasks' poses)", ("robots", i, "program"))


def _robots(cell: S.Cell, rep: Report):
    _programs(cell, rep)
    _metres_in_mm(cell, rep)
    gripper_names = [g.name for g in cell.grippers]
    for i, r in enumerate(cell.robots):
        base = ("robots", i)
        if r.kinematics is None:
            if r.model is not None:
                continue  # the template could not be used: reported with it
            rep.add(E, "CP108", f"robot `{r.name}` has no kinematic model", base + ("name",),
                    "add `kinematics:` (vector, dh or urdf) or `model: <template>`")
            continue
        kin = r.kinematics
        joints: tuple[Any, ...] = ()  # the vector or DH joints (a URDF's are read from its file)
        if kin.vector is not None:
            joints = kin.vector.joints
            jloc = base + ("kinematics", "vector", "joints")
        elif kin.dh is not None:
            joints = kin.dh.joints
            jloc = base + ("kinematics", "dh", "joints")
        else:
            u = kin.urdf
            assert u is not None  # the schema holds one of vector, dh, urdf
            if not os.path.isfile(u.file):
                rep.add(E, "CP106", f"URDF file not found: {u.file}", base + ("kinematics", "urdf", "file"),
                        "paths are relative to the cell file")
            for k, d in enumerate(u.package_dirs):
                if not os.path.isdir(d):
                    rep.add(W, "CP106", f"package folder not found: {d}", base + ("kinematics", "urdf", "package_dirs", k))
            if os.path.isfile(u.file):
                _urdf(u, rep, base + ("kinematics", "urdf"))
        names = set()
        for k, j in enumerate(joints):
            if j.limits is not None and j.limits[0] > j.limits[1]:
                rep.add(E, "CP104", f"joint {k + 1} limits are reversed (min > max)", jloc + (k, "limits"),
                        "write them as [min, max]")
            if j.limits is not None and j.limits[0] == j.limits[1]:
                rep.add(W, "CP104", f"joint {k + 1} has equal limits: it cannot move", jloc + (k, "limits"))
            if j.name:
                if j.name in names:
                    rep.add(E, "CP103", f"duplicate joint name `{j.name}`", jloc + (k, "name"))
                names.add(j.name)
            if j.type == "R" and j.limits is not None:
                lo, hi = j.limits
                if hi - lo > 6 * math.pi + 1e-9:
                    rep.add(W, "CP110", f"joint {k + 1} turns more than three revolutions between its limits",
                            jloc + (k, "limits"), "check the unit (deg by default)")
                elif 0 < hi - lo < math.radians(10) and max(abs(lo), abs(hi)) <= math.radians(2 * math.pi + 1e-9):
                    rep.add(W, "CP110", f"joint {k + 1} moves only {math.degrees(hi - lo):.2f} deg; were radians meant?",
                            jloc + (k, "limits"), "write e.g. ['-3.14 rad', '3.14 rad'] or set cell.units.angle: rad")
        if kin.vector is not None:
            raw = yamlio.value_at(rep.doc.data, jloc)
            for k, jr in enumerate(raw if isinstance(raw, list) else []):
                e = jr.get("e") if isinstance(jr, dict) else None
                if isinstance(e, list) and len(e) == 3 and all(isinstance(x, (int, float)) for x in e):
                    norm = math.sqrt(sum(float(x) ** 2 for x in e))
                    if abs(norm - 1.0) > 1e-6:
                        rep.add(I, "CP109", f"joint {k + 1} axis {e} has length {norm:.4g}; it is used normalised",
                                jloc + (k, "e"))
        n = len(joints) if joints else None
        for k, enc in enumerate(r.encoders):
            if n is not None and enc.joint > n:
                rep.add(E, "CP111", f"encoder for joint {enc.joint}, but the robot has {n} joints",
                        base + ("encoders", k, "joint"))
        for k, link in enumerate(r.links):
            if isinstance(link.link, int) and n is not None and not 0 <= link.link <= n:
                rep.add(E, "CP115", f"link {link.link} does not exist (0 = base .. {n} = last link)",
                        base + ("links", k, "link"))
            elif isinstance(link.link, str) and joints and link.link not in {j.name for j in joints if j.name}:
                rep.unknown("joint", link.link, [j.name for j in joints if j.name], base + ("links", k, "link"))
        if r.tool.gripper is not None:
            if r.tool.gripper not in gripper_names:
                rep.unknown("gripper", r.tool.gripper, gripper_names, base + ("tool", "gripper"))
            elif r.payload is not None:
                g = cell.gripper(r.tool.gripper)
                if g.mass > r.payload:
                    rep.add(E, "CP112", f"gripper `{g.name}` ({g.mass:.3g} kg) is heavier than the payload of "
                            f"`{r.name}` ({r.payload:.3g} kg)", base + ("tool", "gripper"))
        if r.max_tcp_speed is None:
            rep.add(I, "CP113", f"robot `{r.name}` has no `max_tcp_speed`; cycle times will use joint limits only",
                    base + ("name",))
        kin = r.kinematics
        joints = (kin.vector.joints if kin is not None and kin.vector is not None else
                  kin.dh.joints if kin is not None and kin.dh is not None else ())
        no_acc = [str(k + 1) for k, j in enumerate(joints) if j.acceleration is None]
        if no_acc:
            rep.add(I, "CP130", f"robot `{r.name}`: joints {', '.join(no_acc)} state no acceleration (the maker "
                    "publishes none); `simulate` reaches their top speed in 0.25 s", base + ("name",),
                    "give `acceleration` per joint for cycle times you can sign" + (
                        f" (only what changes: `kinematics: {{{kin.kind}: {{joints: [{{acceleration: 200}}, {{}}, "
                        "...]}}`)" if r.model is not None and kin.kind != "urdf" else ""))


def _urdf(u: S.URDFKinematics, rep: Report, loc):
    """A URDF robot: the chain must build; collision meshes must exist (visual ones should)."""
    from . import urdf as U  # yourdfpy: only for cells with URDF robots
    from ..errors import CellplanError

    try:
        problems = U.chain_problems(u.file, u.base_link, u.tip_link, u.package_dirs)
        for msg in problems:
            rep.add(E, "CP127", f"URDF robot cannot be used: {msg}", loc + ("file",))
        if problems:
            return
        links = U.chain_links(u.file, u.base_link, u.tip_link, u.package_dirs)
        geometry = U.link_geometry(u.file, u.package_dirs, links)
    except CellplanError as exc:
        rep.add(E, "CP127", f"URDF robot cannot be used: {exc}", loc + ("file",))
        return
    collision_links = {g.link for g in geometry if g.role == "collision"}
    for g in geometry:
        if g.kind != "mesh" or g.file is not None:
            continue
        if g.role == "collision":
            rep.add(E, "CP106", f"collision mesh of link `{g.link}` not found: {g.url}", loc + ("package_dirs",),
                    "add the folder that holds the package to `package_dirs`")
        else:
            rep.add(W, "CP106", f"visual mesh of link `{g.link}` not found: {g.url} (collision geometry is used)",
                    loc + ("file",))
    bare = [l for l in links[1:] if l not in collision_links]
    if bare and len(bare) == len(links) - 1:
        rep.add(W, "CP128", "the URDF chain has no collision geometry: collision checks will not see this robot",
                loc + ("file",))


def _grippers(cell: S.Cell, rep: Report):
    for i, g in enumerate(cell.grippers):
        loc = ("grippers", i)
        if g.kind == "vacuum" and g.vacuum is None:
            rep.add(W, "CP116", f"vacuum gripper `{g.name}` has no `vacuum:` section (source, cups)", loc + ("kind",))
        if g.kind == "magnetic" and g.magnetic is None:
            rep.add(W, "CP116", f"magnetic gripper `{g.name}` has no `magnetic:` section", loc + ("kind",))
        if g.kind == "multi_finger" and g.fingers is None:
            rep.add(W, "CP116", f"multi-finger gripper `{g.name}` does not say how many `fingers`", loc + ("kind",))
        if g.vacuum is not None and g.vacuum.pattern is not None and g.vacuum.pitch is None:
            rep.add(E, "CP116", "a cup `pattern` needs a `pitch`", loc + ("vacuum", "pattern"))
        if g.kind.startswith("two_finger") and g.stroke is None:
            rep.add(I, "CP116", f"two-finger gripper `{g.name}` has no `stroke`", loc + ("kind",))


def _part_names(cell: S.Cell, product: str | None) -> tuple[list[str], str | None]:
    if product is not None:
        for p in cell.products:
            if p.name == product:
                return list(p.part_names), None
        return [], "product"
    names: list[str] = []
    for p in cell.products:
        names.extend(p.part_names)
    return names, None


def _part_ref(cell: S.Cell, rep: Report, part, product, loc):
    if part is None:
        return
    if product is not None and product not in [p.name for p in cell.products]:
        rep.unknown("product", product, [p.name for p in cell.products], loc[:-1] + ("product",))
        return
    names, _ = _part_names(cell, product)
    if part not in names:
        rep.unknown("part", part, names, loc)


def _feeders(cell: S.Cell, rep: Report):
    for i, f in enumerate(cell.feeders):
        loc = ("feeders", i)
        _part_ref(cell, rep, f.part, f.product, loc + ("part",))
        if f.kind == "pallet" and f.pallet is None:
            rep.add(E, "CP116", f"pallet `{f.name}` needs a `pallet:` section (rows, columns, pitch)", loc + ("kind",))
        if f.kind == "rotating_table" and f.table is None:
            rep.add(E, "CP116", f"rotating table `{f.name}` needs a `table:` section (positions, radius)", loc + ("kind",))
        if f.table is not None and f.table.work_position > f.table.positions:
            rep.add(E, "CP116", f"work position {f.table.work_position} of a {f.table.positions}-position table",
                    loc + ("table", "work_position"))
        if f.kind == "machine" and f.process is None:
            rep.add(E, "CP116", f"machine `{f.name}` needs a `process:` section (at least `time`)", loc + ("kind",))
        if f.process is not None and f.kind != "machine":
            rep.add(E, "CP116", f"`process` is for `kind: machine`; `{f.name}` is a {f.kind.replace('_', ' ')}",
                    loc + ("process",))
        if f.kind in ("fixture_table", "vibratory_bowl", "magazine", "machine") and not f.picks:
            rep.add(W, "CP116", f"{f.kind.replace('_', ' ')} `{f.name}` has no `picks:`; the pick pose is "
                    "its own frame", loc + ("kind",))
        if f.kind in ("vibratory_bowl", "magazine") and f.rate is None:
            rep.add(W, "CP117", f"feeder `{f.name}` has no `rate`; it cannot be checked against the cycle time",
                    loc + ("kind",))
        if f.kind == "magazine" and f.capacity is not None and f.reload_time is None:
            rep.add(I, "CP117", f"magazine `{f.name}` has a capacity but no `reload_time`", loc + ("capacity",))


def _conveyors(cell: S.Cell, rep: Report):
    for i, c in enumerate(cell.conveyors):
        loc = ("conveyors", i)
        length = F.path_length(c.path)
        if length <= 0:
            rep.add(E, "CP118", f"conveyor `{c.name}` has a path of zero length", loc + ("path",))
        for k, s in enumerate(c.stops):
            if s.at is None and s.pose is None:
                rep.add(E, "CP118", f"stop `{s.name}` needs `at` (distance along the path) or `pose`",
                        loc + ("stops", k, "name"))
            if s.at is not None and s.at > length + 1e-9:
                rep.add(E, "CP118", f"stop `{s.name}` is {s.at * 1e3:.0f} mm along a path of {length * 1e3:.0f} mm",
                        loc + ("stops", k, "at"), "a stop must lie on the path")
        _part_ref(cell, rep, c.part, c.product, loc + ("part",))


def _targets(cell: S.Cell, rep: Report):
    robots = [r.name for r in cell.robots]
    for i, t in enumerate(cell.targets):
        if t.robot is not None and t.robot not in robots:
            rep.unknown("robot", t.robot, robots, ("targets", i, "robot"))


def _tasks(cell: S.Cell, rep: Report):
    robots = [r.name for r in cell.robots]
    grippers = {g.name: g for g in cell.grippers}
    feeders = {f.name: f for f in cell.feeders}
    stops = {f"{c.name}.{s.name}": c for c in cell.conveyors for s in c.stops}
    targets = [t.name for t in cell.targets]
    places = list(feeders) + list(stops) + targets + [o.name for o in cell.obstacles]
    for i, t in enumerate(cell.tasks):
        loc = ("tasks", i)
        if t.robot not in robots:
            rep.unknown("robot", t.robot, robots, loc + ("robot",))
        _part_ref(cell, rep, t.part, t.product, loc + ("part",))
        if t.source is not None:
            if t.source in feeders:
                f = feeders[t.source]
                if t.part is not None and f.part is not None and f.part != t.part:
                    rep.add(W, "CP124", f"task `{t.name}` takes `{t.part}` from `{f.name}`, which presents `{f.part}`",
                            loc + ("from",))
                if t.pick is not None:
                    _pick_ref(rep, f, t.pick, loc + ("pick",))
            elif t.source not in stops:
                rep.unknown("feeder or conveyor stop", t.source, list(feeders) + list(stops), loc + ("from",))
        if t.to is not None and t.to not in places:
            rep.unknown("place (target, feeder or conveyor stop)", t.to, places, loc + ("to",))
        if t.to is None and t.place is None and t.source is not None:
            rep.add(W, "CP124", f"task `{t.name}` has no `to` or `place`", loc + ("name",))
        if t.via:
            frames = F.frame_table(cell)
            for k, v in enumerate(t.via):
                for key, name in (("to", v.to), ("relative_to", v.relative_to)):
                    if name is not None and name != "world" and name not in frames:
                        rep.unknown("frame", name, list(frames), loc + ("via", k, key))
        if t.gripper is not None and t.gripper not in grippers:
            rep.unknown("gripper", t.gripper, list(grippers), loc + ("gripper",))
        if t.connection is not None:
            conns = [p.connection_name(k) for p in cell.products for k in range(len(p.connections))]
            if t.connection not in conns:
                rep.unknown("connection", t.connection, conns, loc + ("connection",))


def _pick_ref(rep, feeder: S.Feeder, pick, loc):
    if isinstance(pick, int):
        n = len(feeder.picks)
        if feeder.pallet is not None:
            n = feeder.pallet.count * feeder.pallet.n_places
        elif feeder.table is not None:
            n = feeder.table.positions
        if not 1 <= pick <= max(n, 1):
            rep.add(E, "CP125", f"pick {pick} of feeder `{feeder.name}`, which has {n} pick poses", loc)
    else:
        names = [p.name for p in feeder.picks if p.name]
        if pick not in names:
            rep.unknown("pick pose", pick, names, loc)


def _iter_shapes(cell: S.Cell):
    for i, r in enumerate(cell.robots):
        for k, link in enumerate(r.links):
            for j, s in enumerate(link.shapes):
                yield ("robots", i, "links", k, "shapes", j), s
    for i, g in enumerate(cell.grippers):
        for j, s in enumerate(g.shapes):
            yield ("grippers", i, "shapes", j), s
    for i, f in enumerate(cell.feeders):
        for j, s in enumerate(f.shapes):
            yield ("feeders", i, "shapes", j), s
    for i, o in enumerate(cell.obstacles):
        yield ("obstacles", i), o
    for i, p in enumerate(cell.products):
        for k, part in enumerate(p.parts):
            if isinstance(part, S.Part) and part.shape is not None:
                yield ("products", i, "parts", k, "shape"), part.shape


def _shapes(cell: S.Cell, rep: Report):
    from . import meshes

    for loc, s in _iter_shapes(cell):
        if s.kind != "mesh":
            continue
        if not os.path.isfile(s.file):
            rep.add(E, "CP106", f"mesh file not found: {s.file}", loc + ("file",),
                    "paths are relative to the file that names them")
            continue
        err = meshes.precheck(s.file) if _shipped(s.file) else mesh_problem(s.file)
        if err:
            rep.add(E, "CP107", f"mesh {os.path.basename(s.file)} cannot be used: {err}", loc + ("file",))


def _shipped(path: str) -> bool:
    """Whether ``path`` is one of cellplan's own template meshes (UR's, tested by tests/test_ur_geometry.py): validate
    checks only their size and header, so that it starts without loading a mesh library; `check` loads them."""
    from .loader import templates_root

    root = os.path.realpath(templates_root())
    return os.path.realpath(path).startswith(root + os.sep)


def mesh_problem(path: str) -> str | None:
    """None if ``path`` loads as a non-empty mesh within the limits of :mod:`cellplan.model.meshes`, else why not."""
    from . import meshes

    try:
        meshes.load(path)
    except ValueError as exc:
        return str(exc)
    return None
