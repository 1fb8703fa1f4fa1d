"""The ISO 9283 acceptance-test report (reportlab): title block, summary, method, then one part per load and
velocity condition. Reproducible: no timestamps; the date is what the caller gives.

Signed by people: it states the standard's edition and cites its clauses, the tool's version, the SHA-256 of
every input file, the test conditions given, and marks whatever was not measured or not computable.
"""

from __future__ import annotations

import math

from .pdf import DEG, MM, Report, fmt_value, fmt_vector, escape

EDITION = "ISO 9283:1998"
CLAUSES = {"pose": "ISO 9283:1998, 7.2", "distance": "7.4", "stabilization": "7.5, 7.6", "drift": "7.7",
           "multidirectional": "7.3", "path": "8.2, 8.3"}


def iso9283_pdf(results: list, info: dict, commands: dict | None, plan: dict | None, template: dict | None,
                corners_mm=None) -> bytes:
    """The report: ``results`` is [(condition label, evaluation result)], the rated condition first."""
    from ..iso.evaluate import Status
    from . import figures as F

    rep = Report("ISO 9283 performance acceptance test", info, template)
    fields = [("Cell", info.get("cell")), ("Robot", info.get("robot")), ("Serial number", info.get("serial")),
              ("Test date", info.get("date")), ("Tester", info.get("tester")), ("Witness", info.get("witness")),
              ("Instrument", info.get("instrument")), ("Conditions", info.get("conditions"))]
    # ISO 9283 clause 6: the test conditions are stated, or the report says they were not
    fields += [(k, v or "not stated") for k, v in (("Temperature", info.get("temperature")),
                                                   ("Warm-up", info.get("warm_up")))]
    fields += [("Measuring frame", info["frame"])] if info.get("frame") else []
    if info.get("virtual"):
        fields = [("Test", "VIRTUAL TEST: simulated, not measured (cellplan iso9283 simulate)")] + fields
        fields += [("Model assumption", a) for a in info["virtual"] if not a.startswith("input: ")]
        fields += [("Simulated from", a.removeprefix("input: ")) for a in info["virtual"] if a.startswith("input: ")]
    fields += [
              ("Standard", f"{EDITION} (clauses cited per characteristic)"),
              ("Evaluated by", f"cellplan {info.get('version', '')}"),
              ("Load / velocity", ", ".join(label for label, _ in results))]
    fields += [(f"Input: {name}", f"SHA-256 {digest}") for name, digest in info.get("inputs", [])]
    rep.title_block(fields)
    rep.heading("Summary", 2)
    for label, res in results:
        if len(results) > 1:
            rep.heading(f"Condition: {escape(label)}", 2)
        v = res["verdict"]
        if v.stated:
            failed = v.stated - v.count(Status.PASS)
            rep.para(f"<b>{'PASS' if v.passed else 'FAIL'}</b>: {v.count(Status.PASS)} of {v.stated} stated "
                     "characteristics within the specification" + (f"; {failed} failed, not computable or not measured"
                                                                    if failed else "")
                     + " (worst pose of each shown; failures first).")
            groups: dict = {}
            for c in v.checks:
                g = groups.setdefault(c.family, {"worst": None, "n": 0, "fails": 0})
                g["n"] += 1
                g["fails"] += not c.passed
                score = math.inf if c.value is None else c.value / max(c.limit, 1e-300)
                if g["worst"] is None or score > g["worst"][0]:
                    g["worst"] = (score, c)
            rows = [["characteristic", "worst", "measured", "specified", "unit", "result"]]
            hl = {}
            order = sorted(groups.items(), key=lambda kv: (kv[1]["fails"] == 0, kv[0]))
            for i, (fam, g) in enumerate(order, 1):
                c = g["worst"][1]
                result = "pass" if not g["fails"] else (f"{c.status} ({g['fails']} of {g['n']})" if c.status is not Status.FAIL
                                                        else f"FAIL ({g['fails']} of {g['n']})")
                rows.append([fam, c.pose or "—", "—" if c.value is None else f"{c.value:.4f}", f"{c.limit:.4f}", c.unit,
                             result])
                hl[i] = "#c7e9c0" if not g["fails"] else "#fcbba1"
            rep.table(rows, highlight=hl)
            notes = sorted({f"{c.characteristic}: {c.status}, {c.note}" for c in v.checks if c.value is None})
            for n in notes[:20]:
                rep.para(escape(n), rep.small)
        else:
            rep.para("No specification given: values are reported without pass/fail.")
        if not res["accuracy_measured"]:
            rep.para("<b>Accuracy was not measured</b>: no command poses were given, so AP, AD and the path "
                     "accuracy cannot be computed; repeatability is.")
        for w in res["warnings"]:
            rep.para(f"<font color='#b30000'>Warning: {escape(w)}</font>")
    rep.heading("Method", 2)
    rep.para(f"Pose characteristics per {EDITION}, clause 7 (pose characteristics) and clause 6 (test conditions); "
             "clause numbers below are those of that edition. The pose test runs 30 cycles P5 → P4 → P3 → P2 → P1 after "
             "starting at P1, every point approached from the same direction (unidirectional); the distance test "
             "30 cycles between P2 and P4; stabilisation and overshoot 3 cycles at P1..P5; drift 8 h of cycling "
             "between P4 and P2, measuring at P4. Formulas (the tags name cellplan's docs/method.md): AP = |barycentre - command| [I1], 7.2.1; "
             "AP_a = mean(a) - a_c [I2]; RP = mean(l) + 3 S_l, l the distances from the barycentre [I3]; "
             "RP_a = ±3 S_a [I4], 7.2.2; AD = D_c - mean(D), RD = ±3 S_D [I5]; "
             "stabilisation time and overshoot after the attained-pose signal, relative to the settled pose [I6]; "
             "drift |AP(0) - AP(T)| and |RP(0) - RP(T)| between the first and last 30 measurements [I7] "
             "(magnitudes, compared with the stated limits; the table gives the sign of the RP change). "
             "Lengths in mm, angles in degrees, times in s.")
    if plan is not None:
        rep.heading("Test cube and poses", 2)
        rep.para(f"Cube centre {fmt_vector(plan['centre_mm'])} mm, edge {plan['edge_mm']:.1f} mm, measuring plane "
                 f"C1-C2-C7-C8; P2-P5 at 10 % of the plane's diagonal from its corners.",
                 keep_with_next=corners_mm is not None)
        if corners_mm is not None:
            rep.figure(F.cube_figure(plan, corners_mm), 170)
    for label, res in results:
        rep.page_break()
        if len(results) > 1:
            rep.heading(f"Condition: {escape(label)}", 1)
        rep.heading("Pose accuracy and repeatability (" + CLAUSES["pose"] + ")", 2)
        rows = [["pose", "cycles", "AP", "APx", "APy", "APz", "RP", "APa", "APb", "APc", "RPa", "RPb", "RPc"]]
        for name, r in res["poses"].items():
            rows.append([name, r["cycles"], fmt_value(r.get("AP"), MM), fmt_value(r.get("APx"), MM), fmt_value(r.get("APy"), MM),
                         fmt_value(r.get("APz"), MM), fmt_value(r.get("RP"), MM), fmt_value(r.get("APa"), DEG), fmt_value(r.get("APb"), DEG),
                         fmt_value(r.get("APc"), DEG), fmt_value(r.get("RPa"), DEG), fmt_value(r.get("RPb"), DEG), fmt_value(r.get("RPc"), DEG)])
        if res["poses"]:
            rep.table(rows)
            rep.para("AP, RP in mm; orientation in degrees.", rep.small)
            rep.figure(F.cluster_figure(res, commands), 170)
            rep.figure(F.error_bar_figure(res), 150)
        else:
            rep.para("<b>Not measured</b>: the data has no pose test rows (test `pose`).")
        if "distance" in res:
            d = res["distance"]
            rep.heading("Distance accuracy and repeatability (" + CLAUSES["distance"] + ")", 2)
            rep.table([["poses", "pairs", "D_c mm", "mean D mm", "AD mm", "RD mm"],
                       [" – ".join(d["poses"]), d["pairs"], fmt_value(d.get("D_c"), MM), fmt_value(d.get("D_mean"), MM),
                        fmt_value(d.get("AD"), MM), fmt_value(d.get("RD"), MM)]])
        if "stabilization" in res:
            rep.heading("Pose stabilisation time and overshoot (" + CLAUSES["stabilization"] + ")", 2)
            rows = [["pose", "cycles", "stabilisation time s", "overshoot mm", "band mm"]]
            for name, r in res["stabilization"].items():
                rows.append([name, r["cycles"], fmt_value(r["time"], 1, 3), fmt_value(r["overshoot"], MM), fmt_value(r["band"], MM)])
            rep.table(rows)
            rep.figure(F.stabilization_figure(res["stabilization"]), 170)
        if "drift" in res:
            d = res["drift"]
            rep.heading("Drift of pose characteristics (" + CLAUSES["drift"] + ")", 2)
            rows = [["duration h", "window", "drift of AP mm", "drift of RP mm", "RP change mm"],
                    [f"{d['duration_s'] / 3600:.2f}", d["window"], fmt_value(d["dAP"], MM), fmt_value(d["dRP"], MM),
                     fmt_value(d["RP_change"], MM)]]
            rep.table(rows)
            rep.figure(F.drift_figure(d), 160)
        if "multidirectional" in res:
            rep.heading("Multidirectional pose accuracy variation (" + CLAUSES["multidirectional"] + ")", 2)
            rep.table([["pose", "directions", "vAP mm"]] + [[k, r["directions"], fmt_value(r["vAP"], MM)]
                                                              for k, r in res["multidirectional"].items()])
        if "path" in res:
            rep.heading("Path accuracy and repeatability (" + CLAUSES["path"] + ")", 2)
            p = res["path"]
            rep.table([["points", "AT mm", "RT mm"], [p["points"], fmt_value(p.get("AT"), MM), fmt_value(p.get("RT"), MM)]])
    return rep.build()
