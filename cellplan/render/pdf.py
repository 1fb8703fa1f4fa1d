"""Signed-off PDF reports (reportlab): ISO 9283 acceptance test and ISO 9946 characteristics.

Reproducible: reportlab's invariant mode (no timestamps, fixed ids), figures as
PNG without dates; the report date is whatever the caller gives (none by default).
"""

from __future__ import annotations

import io
import math
from xml.sax.saxutils import escape

import numpy as np

MM = 1e3
DEG = 180 / math.pi
MAX_FIGURE_HEIGHT_MM = 200


def _rl():
    from reportlab import rl_config

    rl_config.invariant = 1
    from reportlab.lib import colors
    from reportlab.lib.pagesizes import A4
    from reportlab.lib.styles import getSampleStyleSheet
    from reportlab.lib.units import mm
    from reportlab.platypus import (CondPageBreak, Image, Paragraph, SimpleDocTemplate, Spacer, Table,
                                    TableStyle)

    return dict(colors=colors, A4=A4, styles=getSampleStyleSheet(), mm=mm, Image=Image, CondPageBreak=CondPageBreak,
                Paragraph=Paragraph, SimpleDocTemplate=SimpleDocTemplate, Spacer=Spacer, Table=Table,
                TableStyle=TableStyle)


class Report:
    """A small wrapper: title block, headings, tables, figures, page numbers."""

    def __init__(self, title: str, header: dict, template: dict | None = None):
        self.rl = _rl()
        self.title = title
        self.header = header
        self.template = template or {}
        self.story = []
        st = self.rl["styles"]
        self.h1, self.h2, self.body = st["Heading1"], st["Heading2"], st["BodyText"]
        self.small = st["BodyText"].clone("small", fontSize=8, leading=10)

    def para(self, text, style=None):
        self.story.append(self.rl["Paragraph"](text, style or self.body))

    def heading(self, text, level=1):
        self.story.append(self.rl["Paragraph"](text, self.h1 if level == 1 else self.h2))

    def table(self, rows, widths=None, highlight=None):
        R = self.rl
        t = R["Table"]([[R["Paragraph"](escape(str(c)), self.small) for c in row] for row in rows],
                       colWidths=widths, repeatRows=1)
        style = [("GRID", (0, 0), (-1, -1), 0.4, R["colors"].grey),
                 ("BACKGROUND", (0, 0), (-1, 0), R["colors"].HexColor("#deebf7")),
                 ("VALIGN", (0, 0), (-1, -1), "TOP")]
        for r, colour in (highlight or {}).items():
            style.append(("BACKGROUND", (0, r), (-1, r), R["colors"].HexColor(colour)))
        t.setStyle(R["TableStyle"](style))
        self.story.append(t)
        self.story.append(R["Spacer"](1, 4 * R["mm"]))

    def figure(self, fig, width_mm=170):
        from ..render.figures import save

        data = save(fig, "x.png")
        import matplotlib.pyplot as plt

        w, h = fig.get_size_inches()
        plt.close(fig)
        R = self.rl
        height_mm = width_mm * h / w
        if height_mm > MAX_FIGURE_HEIGHT_MM:  # a tall figure (one pose, say) is shrunk to fit the page
            width_mm, height_mm = width_mm * MAX_FIGURE_HEIGHT_MM / height_mm, MAX_FIGURE_HEIGHT_MM
        img = R["Image"](io.BytesIO(data), width=width_mm * R["mm"], height=height_mm * R["mm"])
        self.story.append(img)
        self.story.append(R["Spacer"](1, 3 * R["mm"]))

    def page_break(self, need_mm: float = 120):
        """A new page unless ``need_mm`` still fits on this one (no blank pages)."""
        self.story.append(self.rl["CondPageBreak"](need_mm * self.rl["mm"]))

    def title_block(self, fields: list[tuple[str, str]]):
        R = self.rl
        company = self.template.get("company", "")
        logo = self.template.get("logo")
        if logo:
            data = _image_bytes(logo)
            from reportlab.lib.utils import ImageReader

            iw, ih = ImageReader(io.BytesIO(data)).getSize()
            self.story.append(R["Image"](io.BytesIO(data), width=40 * R["mm"], height=40 * R["mm"] * ih / iw))
        if company:
            self.para(f"<b>{escape(str(company))}</b>")
        self.heading(escape(self.title))
        rows = [[k, R["Paragraph"](escape(str(v)), self.small) if v not in (None, "") else "—"] for k, v in fields]
        rows += [["Tester signature", ""], ["Witness signature", ""], ["Date of signature", ""]]
        t = R["Table"](rows, colWidths=[55 * R["mm"], 115 * R["mm"]], rowHeights=[None] * len(fields) + [12 * R["mm"]] * 3)
        t.setStyle(R["TableStyle"]([("GRID", (0, 0), (-1, -1), 0.4, R["colors"].grey),
                                    ("BACKGROUND", (0, 0), (0, -1), R["colors"].HexColor("#f0f0f0"))]))
        self.story.append(t)
        self.story.append(R["Spacer"](1, 5 * R["mm"]))

    def build(self) -> bytes:
        R = self.rl
        buf = io.BytesIO()
        footer = self.template.get("footer", "cellplan")
        title = self.title

        def on_page(canvas, doc):
            canvas.saveState()
            canvas.setFont("Helvetica", 8)
            canvas.drawString(15 * R["mm"], 10 * R["mm"], f"{title} — {footer}")
            canvas.drawRightString(195 * R["mm"], 10 * R["mm"], f"page {doc.page}")
            canvas.restoreState()

        doc = R["SimpleDocTemplate"](buf, pagesize=R["A4"], leftMargin=18 * R["mm"], rightMargin=18 * R["mm"],
                                     topMargin=16 * R["mm"], bottomMargin=18 * R["mm"], title=title,
                                     author=self.template.get("company", "cellplan"), creator="cellplan",
                                     invariant=1)
        doc.build(self.story, onFirstPage=on_page, onLaterPages=on_page)
        return buf.getvalue()


def _image_bytes(path: str) -> bytes:
    """The bytes of a PNG or JPEG logo (a regular file of at most 5 MB); InputError for anything else."""
    from ..errors import InputError
    from ..io import read_bytes

    data = read_bytes(path, 5 * 1024 * 1024, "report logo")
    if not (data.startswith(b"\x89PNG\r\n\x1a\n") or data.startswith(b"\xff\xd8\xff")):
        raise InputError(f"{path}: the report logo must be a PNG or JPEG image")
    return data


def _f(v, scale=1.0, nd=4):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "—" if v is None else "∞ (never settled)"
    return f"{v * scale:.{nd}f}"


# --------------------------------------------------------------------------- #
# ISO 9283


def iso9283_pdf(res: dict, info: dict, commands: dict | None, plan: dict | None, template: dict | None,
                corners_mm=None) -> bytes:
    from ..iso.evaluate import Status
    from . import figures as F

    rep = Report("ISO 9283 performance acceptance test", info, template)
    rep.title_block([("Cell", info.get("cell")), ("Robot", info.get("robot")), ("Serial number", info.get("serial")),
                     ("Test date", info.get("date")), ("Tester", info.get("tester")), ("Witness", info.get("witness")),
                     ("Measurements", info.get("measurements")), ("Instrument", info.get("instrument")),
                     ("Load / velocity", info.get("conditions"))])
    v = res["verdict"]
    rep.heading("Summary", 2)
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
    rep.para("Pose characteristics per ISO 9283: the pose test runs 30 cycles P5 → P4 → P3 → P2 → P1 after "
             "starting at P1, every point approached from the same direction (unidirectional); the distance test "
             "30 cycles between P2 and P4; stabilisation and overshoot 3 cycles at P1..P5; drift 8 h of cycling "
             "between P4 and P2, measuring at P4. Formulas (method.md §10): AP = |barycentre - command| [I1]; "
             "AP_a = mean(a) - a_c [I2]; RP = mean(l) + 3 S_l, l the distances from the barycentre [I3]; "
             "RP_a = ±3 S_a [I4]; AD = D_c - mean(D), RD = ±3 S_D [I5]; "
             "stabilisation time and overshoot after the attained-pose signal, relative to the settled pose [I6]; "
             "drift |AP(0) - AP(T)| and RP(0) - RP(T) between the first and last 30 measurements [I7]. "
             "Lengths in mm, angles in degrees, times in s.")
    if plan is not None:
        rep.heading("Test cube and poses", 2)
        rep.para(f"Cube centre {_vec(plan['centre_mm'])} mm, edge {plan['edge_mm']:.1f} mm, measuring plane "
                 f"C1-C2-C7-C8; P2-P5 at 10 % of the plane's diagonal from its corners.")
        if corners_mm is not None:
            rep.figure(F.cube_figure(plan, corners_mm), 170)
    rep.page_break()
    rep.heading("Pose accuracy and repeatability", 2)
    rows = [["pose", "cycles", "AP", "APx", "APy", "APz", "RP", "APa", "APb", "APc", "RPa", "RPb", "RPc"]]
    for name, r in res["poses"].items():
        rows.append([name, r["cycles"], _f(r.get("AP"), MM), _f(r.get("APx"), MM), _f(r.get("APy"), MM),
                     _f(r.get("APz"), MM), _f(r.get("RP"), MM), _f(r.get("APa"), DEG), _f(r.get("APb"), DEG),
                     _f(r.get("APc"), DEG), _f(r.get("RPa"), DEG), _f(r.get("RPb"), DEG), _f(r.get("RPc"), DEG)])
    rep.table(rows)
    rep.para("AP, RP in mm; orientation in degrees.", rep.small)
    rep.figure(F.cluster_figure(res, commands), 170)
    rep.figure(F.error_bar_figure(res), 150)
    if "distance" in res:
        d = res["distance"]
        rep.heading("Distance accuracy and repeatability", 2)
        rep.table([["poses", "pairs", "D_c mm", "mean D mm", "AD mm", "RD mm"],
                   [" – ".join(d["poses"]), d["pairs"], _f(d.get("D_c"), MM), _f(d.get("D_mean"), MM),
                    _f(d.get("AD"), MM), _f(d.get("RD"), MM)]])
    if "stabilization" in res:
        rep.heading("Pose stabilisation time and overshoot", 2)
        rows = [["pose", "cycles", "stabilisation time s", "overshoot mm", "band mm"]]
        for name, r in res["stabilization"].items():
            rows.append([name, r["cycles"], _f(r["time"], 1, 3), _f(r["overshoot"], MM), _f(r["band"], MM)])
        rep.table(rows)
        rep.figure(F.stabilization_figure(res["stabilization"]), 170)
    if "drift" in res:
        d = res["drift"]
        rep.heading("Drift of pose characteristics", 2)
        rows = [["duration h", "window", "drift of AP mm", "drift of RP mm"],
                [f"{d['duration_s'] / 3600:.2f}", d["window"], _f(d["dAP"], MM), _f(d["dRP"], MM)]]
        rep.table(rows)
        rep.figure(F.drift_figure(d), 160)
    if "multidirectional" in res:
        rep.heading("Multidirectional pose accuracy variation", 2)
        rep.table([["pose", "directions", "vAP mm"]] + [[k, r["directions"], _f(r["vAP"], MM)]
                                                          for k, r in res["multidirectional"].items()])
    if "path" in res:
        rep.heading("Path accuracy and repeatability", 2)
        p = res["path"]
        rep.table([["points", "AT mm", "RT mm"], [p["points"], _f(p.get("AT"), MM), _f(p.get("RT"), MM)]])
    return rep.build()


def _vec(v):
    return "[" + ", ".join(f"{x:.1f}" for x in v) + "]"


# --------------------------------------------------------------------------- #
# ISO 9946


def iso9946_pdf(ch, date: str | None, template: dict | None) -> bytes:
    """The ISO 9946 report of a :class:`cellplan.iso.iso9946.Characteristics`."""
    from . import figures as F

    info = dict(ch.info, date=date)
    ws = ch.workspace
    name = info.get("robot")
    figures = {"structure": F.structure_figure(ch.schematic, name),
               "workspace": F.area_figure(ws, name) if ws.planar else
               F.workspace_figure(ws, f"{name}: workspace", ch.centre, ch.task_points)}
    rep = Report("ISO 9946 robot characteristics", info, template)
    rep.title_block([("Cell", info.get("cell")), ("Robot", info.get("robot")), ("Manufacturer", info.get("manufacturer")),
                     ("Serial number", info.get("serial")), ("Date", info.get("date"))])
    rep.heading("Characteristics", 2)
    rows = [["item", "value"]] + [[k, v if v not in (None, "", []) else "not given"] for k, v in info["items"]]
    rep.table(rows, widths=None)
    rep.heading("Mechanical structure", 2)
    rep.para(f"Structure: <b>{escape(str(info.get('structure')))}</b>. Joints drawn with rotational joints at zero and "
             "translational joints at mid-stroke, "
             "base frame (x, y, z at the base) and mechanical interface frame at the flange; each joint is marked "
             "with its type (R rotational, T translational) and number: the robot has "
             f"{info.get('dof')} degrees of freedom.")
    rep.figure(figures["structure"], 165)
    rep.page_break()
    rep.heading("Workspace", 2)
    rep.para(escape(info.get("workspace_text", "")))
    rep.figure(figures["workspace"], 170)
    rep.heading("Axes", 2)
    rep.table(info["axes"])
    return rep.build()
