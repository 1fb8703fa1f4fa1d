"""The cell report of `cellplan check --report` (reportlab): what an integrator hands to the customer with the
layout. Reproducible: no timestamps (the date only when given), page X of Y, headings kept with what follows."""

from __future__ import annotations


from .pdf import Report, escape


NOT_MODELLED = (
    "Cycle (docs/simulate.md, What is not simulated): controller look-ahead and the exact blend curve; bus and PLC "
    "latencies beyond the stated ones; the conveyor's queue limit; the direction a table turns; dynamics and payload "
    "effects on the speed limits; for machines a door shared by several parts, process times varying from part to "
    "part, tool changes and breakdowns. The cycle time is a schedule of the stated limits.",
    "Collisions (docs/collision.md, What is not modelled): parts a source or the operator presents, and parts on a "
    "conveyor or a rotating table (the held part and the parts a robot put down are bodies); a Cartesian corner "
    "whose box is not proven (named, CP316); gates as openings; reach-over of curtains; concavities of a mesh finer "
    "than its slabs (conservative). The guarantee holds for the geometry listed below.",
    "Zones (docs/collision.md): entries, and the largest speed inside a reduced-speed zone, are decided over "
    "intervals (a speed over the limit is a proven bound within 0.1 % of the limit).",
)


def cell_report_pdf(path_name: str, sha256: str, version: str, date: str | None, got,
                    template: dict | None = None, inputs: list | None = None) -> bytes:
    """The report of one checked cell: ``got`` (check.cell.CellCheck: its findings and what each stage computed);
    ``inputs``: (what, file name, SHA-256) of every file the result rests on (model.inputs)."""
    from ..errors import Severity

    findings = got.findings
    cell = got.cell
    name = (cell.cell.name if cell is not None else "") or path_name
    rep = Report(f"Cell report: {name}", {}, template)
    from .text import shorten

    short = shorten(name, 60)  # in the figures' titles: a long name made them wide and their plots tiny
    errors = [f for f in findings if f.severity is Severity.ERROR]
    warnings = [f for f in findings if f.severity is Severity.WARNING]
    safety = got.safety
    # never an unqualified PASS over something the check did not cover (docs/collision.md)
    uncovered = _grouped(safety.collision.certified_except) if safety is not None else []
    stages = [f for f in findings if f.code == "CP409"]
    verdict = (f"FAIL: {len(errors)} error(s)" if errors else
               "PASS, except: " + ", ".join(uncovered) + " (not covered by the certified check, CP316)" if uncovered
               else "PASS")
    rep.title_block([("Cell", name), ("Cell file", path_name), ("Revision", f"SHA-256 {sha256}"),
                     ("Checked by", f"cellplan {version} (cellplan check: validate, reach, assembly, simulate "
                                    "with certified collisions, requirements)"),
                     ("Date", date), ("Result", verdict)
                     ])
    rep.heading("Summary", 2)
    rep.para(f"<b>{escape(verdict.split(':')[0])}</b> with {len(errors)} error(s) and {len(warnings)} warning(s)."
             + (f" Not covered by the certified collision check: {escape(', '.join(uncovered))}." if uncovered else "")
             + (f" {len(stages)} stage(s) did not run (CP409)." if stages else ""))
    key = key_figures(got, verdict)
    if key:
        rep.heading("Key figures", 2)
        rep.table([["figure", "value", "against", "result"]] + key)
    if got.requirements:
        rows = [["requirement", "asked", "got", "result"]]
        hl = {}
        for i, r in enumerate(got.requirements, 1):
            rows.append([r.requirement, r.asked, r.got, "pass" if r.passed else "FAIL"])
            hl[i] = "#c7e9c0" if r.passed else "#fcbba1"
        rep.table(rows, highlight=hl)
    if got.payload:
        from ..model.payload import describe_use

        rep.heading("Payload", 2)
        rep.para("What each robot carries (its heaviest load: gripper and part), its centre of gravity at the flange "
                 "and the maker's payload diagram (docs/cell-format.md, Payload).", keep_with_next=True)
        rep.table([["robot", "payload in use"]] + [[u.robot, describe_use(u)] for u in got.payload],
                  highlight={i: "#fcbba1" for i, u in enumerate(got.payload, 1) if u.diagram == "outside"})
    sim = got.sim
    if sim is not None and cell is not None:
        from .safety import clearance_figure, layout_figure
        from .simulate import gantt_figure

        rep.heading("Plan view", 2)
        rep.para("Top view of the cell: zones, fences, the safety devices with their ISO 13855 distance (a curtain's "
                 "or guard's dashed on both sides, a mat's or scanner field's named on it), the "
                 "robots' bases with their reach (dotted: the farthest the TCP gets from the first axis), the TCP "
                 "paths of the simulated cycle; x marks contacts.", keep_with_next=True)
        rep.figure(layout_figure(cell, sim, safety, got.plan_reach), 150)
    if got.reach:
        rep.page_break()
        rep.heading("Reach", 2)
        n = sum(len(rp.checks) for rp in got.reach)
        rep.para(f"{n} task pose(s) judged; by robot and verdict, then the {min(n, WORST)} that matter most (not ok "
                 "first, then the smallest joint margin). Every pose is in the appendix.", keep_with_next=True)
        rep.table(reach_summary(got.reach))
        rows, hl = reach_rows(got, worst_first(got.reach)[:WORST])
        rep.table(rows, highlight=hl)
    if got.assembly:
        rep.heading("Assembly", 2)
        rep.table([["product", "feasible", "plan"]] + [[p.product, "yes" if p.feasible else "NO", p.text]
                                                       for p in got.assembly])
    if sim is not None:
        rep.page_break()
        rep.heading("Cycle", 2)
        ct = f"{sim.cycle_time:.3f} s" if sim.cycle_time is not None else "none (no unit finished)"
        state = "" if sim.cycle_time is None else f" ({'steady state' if sim.steady else 'not yet steady'})"
        verdict = {True: "met", False: "MISSED", None: "not judged"}[sim.takt_met]
        rep.para(f"Cycle time {ct}{state}, {sim.units} units {'simulated' if sim.stopped is None else 'asked'}"
                 + (f"; takt {sim.takt:.3f} s: {verdict}" if sim.takt else "")
                 + (f"; bottleneck {escape(sim.bottleneck)}" if sim.bottleneck else "") + ".", keep_with_next=True)
        rep.figure(gantt_figure(sim, short), 170)
        from .simulate import period_rows

        rows = period_rows(sim)
        if rows:
            rep.para(f"The steps of the chart's last unit{' (steady state)' if sim.steady else ''}: start, duration "
                     "and the wait before each step with its reason.", keep_with_next=True)
            rep.table([["lane", "step", "start s", "duration s", "wait before s"]] + rows)
        if safety.scenarios:
            rep.table([["presence scenario", "cycle time", "lost per stop"]] +
                      [[sc.name, "—" if sc.cycle_time is None else f"{sc.cycle_time:.3f} s", f"{sc.lost:.2f} s"]
                       for sc in safety.scenarios])
        col = safety.collision
        rep.page_break()
        rep.heading("Collisions and clearance", 2)
        stop = "" if sim.stopped is None else (f" <b>{escape(sim.stopped[:1].upper() + sim.stopped[1:])}</b>: only "
                                                "the motions made before it stopped are checked, not a cycle.")
        if col.certified:
            rep.para(f"Every motion {'of the cycle' if not stop else 'simulated'} is certified collision-free "
                     f"({col.pairs} pairs, conservative advancement, docs/collision.md).{stop}")
        elif col.free:
            rep.para(f"No contact found ({col.pairs} pairs, conservative advancement, docs/collision.md), but "
                     f"<b>the certification does not cover</b> {escape(', '.join(uncovered))}: their "
                     "geometry is an approximation that need not enclose the real body, or there is none (CP316).")
        else:
            rep.para(f"<b>{len(col.collisions)} pair(s) touch</b> ({col.mode} check): the first contact of each.")
            rep.table([["time s", "body", "touches"]] + [[f"{c.time:.3f}", str(c.a), str(c.b)] for c in col.collisions])
        if col.clearance:
            rep.para("The closest pairs: the true minimum of each lies between its closest sample (min) and its "
                     "proven lower bound. Pairs of a robot with other bodies are refined to 0.5 mm + 5 %, a "
                     "robot's own links to 1 mm + 25 %; a clearance a requirement judges is decided at that "
                     "clearance, a safety distance to 1 % (docs/collision.md).")
            rep.table([["body", "and", "min mm", "at s", "proven ≥ mm"]] +
                      [[str(c.a), str(c.b), f"{c.min_distance * 1e3:.1f}", "—" if c.time is None else f"{c.time:.3f}",
                        f"{c.lower_bound * 1e3:.1f}"] for c in col.clearance[:10]])
        if col.series:
            rep.figure(clearance_figure(safety, short), 170)
        if col.geometry:
            from .safety import geometry_rows

            rep.para("The collision geometry of the moving bodies (the certified distances hold for these shapes):",
                     keep_with_next=True)
            rep.table([["bodies", "geometry"]] + geometry_rows(col.geometry))
        rows = [["zone / device", "rule", "measured", "limit", "verdict"]]
        for z in safety.zones:
            rows.append([z.zone, z.rule, f"{len(z.entries)} entries" + (f", {z.max_speed * 1e3:.0f} mm/s"
                                                                          if z.rule != "forbidden" else ""),
                         f"{z.limit * 1e3:.0f} mm/s" if z.limit else "—", z.verdict])
        for d in safety.distances:
            rows.append([d.device, f"ISO 13855 ({d.kind})", "—" if d.actual is None else f"{d.actual * 1e3:.0f} mm",
                         f"{d.required * 1e3:.0f} mm", d.verdict])
        if len(rows) > 1:
            rep.heading("Safety", 2)
            if sim.stopped is not None:  # never a pass over a cycle that was not run
                rep.para("<b>Measured over the motions made before the cell stopped</b>, not over a cycle: a pass "
                         "here holds for those only.", keep_with_next=True)
            rep.table(rows)
    if safety is not None and safety.distances:
        rep.heading("ISO 13855 inputs", 2)
        rep.para("S = K·T + C (ISO 13855:2010; the 2024 edition: S = K·T + D_DS + Z), T = the device's response time "
                 "+ the protected robots' stopping time; the actual distance is the proven nearest approach of the "
                 "swept volume less the robots' stopping distance.", keep_with_next=True)
        rows = [["device", "kind", "edition", "K mm/s", "T ms (response + stop)", "C / D_DS mm", "d mm", "Z mm",
                 "stop dist. mm", "S mm", "actual mm", "verdict"]]
        for d in safety.distances:
            rows.append([d.device, d.kind, d.edition, f"{d.K * 1e3:.0f}",
                         f"{d.T * 1e3:.0f} ({d.response_time * 1e3:.0f} + {d.stopping_time * 1e3:.0f})",
                         f"{d.C * 1e3:.0f}", "—" if d.resolution is None else f"{d.resolution * 1e3:.0f}",
                         f"{d.Z * 1e3:.0f}", f"{d.stopping_distance * 1e3:.0f}",
                         f"{d.required * 1e3:.0f}" + (f" (floor {d.floor * 1e3:.0f})" if d.floor else ""),
                         "—" if d.actual is None else f"{d.actual * 1e3:.0f}", d.verdict])
        rep.table(rows)
    rep.heading("Assumptions", 2)
    infos = [f for f in findings if f.severity is Severity.INFO]
    if infos:
        rep.para("Stated by the check (info findings): defaults the result rests on.", keep_with_next=True)
        rep.table([["line", "code", "assumption"]] +
                  [["—" if f.line is None else str(f.line), f.code, f.message] for f in infos])
    for text in NOT_MODELLED:
        rep.para(escape(text))
    if inputs:
        rep.heading("Inputs", 2)
        rep.para(f"Every file the result rests on, by SHA-256 (cellplan {escape(version)}).", keep_with_next=True)
        rep.table([["what", "file", "SHA-256"]] + [[what, name, sha] for what, name, sha in inputs])
    rep.heading("Findings", 2)
    shown = [f for f in findings if f.severity is not Severity.INFO]
    if shown:
        rep.table([["line", "severity", "code", "message"]] +
                  [["—" if f.line is None else str(f.line), f.severity.value, f.code, f.message] for f in shown])
    else:
        rep.para("None.")
    if got.reach:
        rep.page_break()
        rep.heading("Appendix: every reach pose", 2)
        rows, hl = reach_rows(got, [(rp.robot, c) for rp in got.reach for c in rp.checks])
        rep.table(rows, highlight=hl)
    return rep.build()


WORST = 10  # reach poses in the report's Reach section (all of them in its appendix)
REACH_HEADER = ["robot", "pose", "verdict", "joint margin", "manipulability", "to boundary mm", "reason"]


def worst_first(reach) -> list:
    """(robot, PoseCheck) of every pose, errors and warnings first, then by the smallest joint margin."""
    rank = {"error": 0, "warning": 1, "ok": 2}
    out = [(rp.robot, c) for rp in reach for c in rp.checks]
    return sorted(out, key=lambda rc: (rank.get(rc[1].severity, 0), rc[1].joint_margin
                                       if rc[1].joint_margin is not None else -1.0))


def _revolute(got, robot: str):
    sim = got.sim
    if sim is not None and robot in sim.builders:
        return sim.builders[robot].chain.revolute
    from ..kinematics.robot import robot_kinematics

    return robot_kinematics(got.cell.robot(robot), got.cell).chain.revolute


def reach_rows(got, checks) -> tuple[list, dict]:
    """The CLI's reach columns (render.reach.reach_text) for (robot, PoseCheck) pairs: rows with the header and
    the highlight of the rows not ok."""
    import math

    rows, hl, rev = [REACH_HEADER], {}, {}
    for robot, c in checks:
        m = ""
        if c.joint_margin is not None:
            j = c.joint_margin_joint
            if robot not in rev:
                rev[robot] = _revolute(got, robot)
            m = (f"{math.degrees(c.joint_margin):.1f}° j{j + 1}" if rev[robot][j]
                 else f"{c.joint_margin * 1e3:.1f} mm j{j + 1}")
        w = "" if c.manipulability is None else f"{c.manipulability:.2e}"
        b = "" if c.boundary_distance is None else f"{c.boundary_distance * 1e3:.0f}"
        rows.append([robot, c.name, str(c.verdict), m, w, b, c.reason or "—"])
        if c.severity != "ok":
            hl[len(rows) - 1] = "#fcbba1" if c.severity == "error" else "#fdd0a2"
    return rows, hl


def reach_summary(reach) -> list:
    """Per robot: poses, how many of each severity."""
    rows = [["robot", "poses", "ok", "warning", "error"]]
    for rp in reach:
        sev = [c.severity for c in rp.checks]
        rows.append([rp.robot, str(len(sev)), str(sev.count("ok")), str(sev.count("warning")),
                     str(sev.count("error"))])
    return rows


def key_figures(got, verdict: str) -> list:
    """Page 1 of the report: the figures a signer looks for (render.check_json.check_figures): cycle time against
    takt, the smallest clearance of each class, each safety device's margin, the payload in use, the verdict."""
    from .check_json import check_figures

    if got is None or got.cell is None:
        return []
    f = check_figures(got)
    rows = []
    if f["cycle_time_s"] is not None:
        takt = f["takt_s"]
        rows.append(["cycle time", f"{f['cycle_time_s']:.3f} s", "—" if takt is None else f"takt {takt:.3f} s",
                     {True: "met", False: "MISSED", None: "not judged"}[f["takt_met"]] if takt is not None else "—"])
    elif f["cycle_time_reason"]:
        rows.append(["cycle time", "—", "", f["cycle_time_reason"]])
    for cls, c in f["clearance"].items():
        if c["min_mm"] is not None:
            rows.append([f"smallest clearance ({cls})", f"{c['min_mm']:.1f} mm",
                         f"{c['a']} / {c['b']}" + ("" if c["time_s"] is None else f" at {c['time_s']:.3f} s"),
                         "contact" if c["min_mm"] <= 0 else f"proven ≥ {c['lower_bound_mm']:.1f} mm"])
    stopped = got.sim is not None and got.sim.stopped is not None  # a pass over the motions before a stop only
    for d in f["safety_devices"]:
        rows.append([f"safety distance {d['device']}",
                     "—" if d["actual_mm"] is None else f"{d['actual_mm']:.0f} mm",
                     f"S = {d['required_mm']:.0f} mm" + ("" if d["margin_mm"] is None else
                                                         f", margin {d['margin_mm']:+.0f} mm"),
                     d["verdict"] + (" (the motions before the cell stopped only)" if stopped and d["verdict"] == "pass"
                                     else "")])
    for u in f["payload"]:
        if u["percent_of_rated"] is not None:
            rows.append([f"payload {u['robot']}", f"{u['mass_kg'] or 0:.2f} kg",
                         "—" if u["rated_kg"] is None else f"{u['percent_of_rated']:.0f} % of {u['rated_kg']:.1f} kg",
                         u["diagram"] or ""])
    rows.append(["verdict", verdict.split(":")[0], "", ""])
    return rows


def _grouped(names: list) -> list:
    """Bodies per owner, for people: ``left/link1`` .. ``left/link6`` → ``left (link1–link6)`` (``names``:
    collision.ids.BodyId, an element's by itself)."""
    by: dict = {}
    for n in names:
        owner, body = (n.owner, n.part) if n.owned else (str(n), "")
        by.setdefault(owner, []).append(body)
    import re

    out = []
    for owner, bodies in by.items():
        links = sorted((b for b in bodies if re.fullmatch(r"link\d+", b)), key=lambda b: int(b[4:]))
        others = [b for b in bodies if b not in links]
        if len(links) > 2:
            out.append(f"{owner} links {links[0][4:]}–{links[-1][4:]}")
        else:
            others = links + others
        out += [f"{owner}/{b}" if b else owner for b in others]
    return out
