"""Validation findings as text, JSON, JUnit XML and GitHub annotations."""

from __future__ import annotations

import json
import os
from collections.abc import Callable

from ..errors import Severity, visible
from .text import clip, paint


GROUP_AFTER = 10  # text output: after this many findings of one code in a file, the rest are counted
TEXT_CHARS = 1000  # text output: a finding's line at most (docs/limits.md); --format json has the message whole


def file_ok(findings, strict: bool) -> bool:
    bad = {Severity.ERROR, Severity.WARNING} if strict else {Severity.ERROR}
    return not any(f.severity in bad for f in findings)


def as_text(results, strict: bool, colour: bool = False, meta: dict | None = None) -> str:
    """``meta`` (check): what configuration and comments suppressed, and the configuration files that applied."""
    lines = []
    colours = {Severity.ERROR: "red", Severity.WARNING: "yellow", Severity.INFO: "blue"}
    n_err = n_warn = 0
    for path, findings in results:
        shown: dict = {}
        hidden: dict = {}
        for f in findings:
            n = shown.get(f.code, 0)
            if n < GROUP_AFTER:
                shown[f.code] = n + 1
                lines.append(paint(clip(f.text(), TEXT_CHARS), colours[f.severity], colour))
            else:
                hidden.setdefault(f.code, []).append(f)
        for code, rest in hidden.items():
            where = ", ".join(str(f.line) for f in rest[:8] if f.line is not None)
            lines.append(paint(f"{path}: ... and {len(rest)} more {rest[0].severity.value}[{code}] like the above"
                               + (f" (lines {where}{', ...' if len(rest) > 8 else ''})" if where else "")
                               + "; --format json lists every one", colours[rest[0].severity], colour))
        n_err += sum(f.severity is Severity.ERROR for f in findings)
        n_warn += sum(f.severity is Severity.WARNING for f in findings)
        if not findings:
            lines.append(f"{path}: ok")
    bad = sum(not file_ok(f, strict) for _, f in results)
    summary = f"{len(results)} file(s) checked: {n_err} error(s), {n_warn} warning(s)"
    if bad:
        summary += f"; {bad} file(s) failed" + (" (--strict: warnings fail)" if strict and n_warn else "")
    lines.append(paint(summary, "red" if bad else "green", colour))
    if meta and meta.get("stages"):
        ran = ", ".join(f"{s['stage']} ({s['ran']})" for s in meta["stages"] if s["ran"])
        not_run = "; ".join(f"{s['stage']}: {n['reason']} ({n['files']})" for s in meta["stages"] for n in s["not_run"])
        lines.append(f"stages run (files): {ran or 'none'}" + (f"; not run: {not_run}" if not_run else ""))
    if meta and (meta["suppressed_by_configuration"] or meta["suppressed_by_comments"] or meta["configuration_files"]):
        lines.append(f"suppressed: {meta['suppressed_by_configuration']} by configuration"
                     + (f" ({', '.join(meta['configuration_files'])})" if meta["configuration_files"] else "")
                     + f", {meta['suppressed_by_comments']} by `# cellplan: ignore[...]` comments")
    return "\n".join(lines)


def as_json(results, strict: bool, meta: dict | None = None, figures: list | None = None) -> str:
    """``figures`` (check): per file of ``results``, its figures (render.check_json.check_figures)."""
    files = [{"path": path, "ok": file_ok(findings, strict), "findings": [f.as_dict() for f in findings]}
             for path, findings in results]
    for entry, fig in zip(files, figures or ()):
        entry["figures"] = fig
    return json.dumps({"files": files, **(meta or {})}, indent=2, allow_nan=False)


def as_junit(results, strict: bool, command: str = "validate", stages: list | None = None) -> str:
    """JUnit XML: one test case per file (``cellplan COMMAND``), a failure holding its problems. With ``stages``
    (check; per file of ``results``: (the stages run and why not, as (stage, reason or None); the stage of each
    finding; the file's figures)), one test case per stage of each file (classname ``cellplan.check.STAGE``):
    a failure holding the stage's problems, skipped with its reason when it did not run, its figures as
    properties (render.check_json.stage_properties)."""
    # (classname, name, findings, skipped reason, properties)
    cases: list[tuple[str, str, list, str | None, list[tuple[str, str]]]] = []
    for k, (path, findings) in enumerate(results):
        got = stages[k] if stages is not None else None
        if got is None:
            cases.append((f"cellplan.{command}", path, findings, None, []))
            continue
        runs, of, fig = got
        from .check_json import stage_properties

        props = stage_properties(fig) if fig is not None else {}
        order = {s: n for n, s in enumerate(("validate", "reach", "assembly", "simulate", "requirements"))}
        runs = sorted(dict(runs).items(), key=lambda r: order.get(r[0], len(order))) or [("validate", None)]
        for stage, why in runs:
            mine = [f for f, s in zip(findings, of) if s == stage or (stage == "validate" and s not in dict(runs))]
            cases.append((f"cellplan.{command}.{stage}", path, mine, why, props.get(stage, [])))
    from xml.sax.saxutils import escape, quoteattr  # here: it loads urllib (20 ms of every command's start)

    failures = sum(not file_ok(f, strict) for _, _, f, _, _ in cases)
    skipped = sum(why is not None and file_ok(f, strict) for _, _, f, why, _ in cases)
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           f'<testsuites name="cellplan {command}" tests="{len(cases)}" failures="{failures}">',
           f'  <testsuite name="cellplan {command}" tests="{len(cases)}" failures="{failures}" errors="0"'
           + (f' skipped="{skipped}">' if stages is not None else ">")]
    for classname, path, findings, why, properties in cases:
        out.append(f'    <testcase classname={quoteattr(visible(classname))} name={quoteattr(visible(path))}>')
        if properties:
            out.append("      <properties>")
            out += [f"        <property name={quoteattr(visible(n))} value={quoteattr(visible(v))}/>"
                    for n, v in properties]
            out.append("      </properties>")
        if not file_ok(findings, strict):
            bad = [f for f in findings if f.severity is Severity.ERROR or (strict and f.severity is Severity.WARNING)]
            msg = f"{len(bad)} problem(s)"
            body = "\n".join(f.text() for f in bad)
            out.append(f"      <failure message={quoteattr(msg)} type=\"{command}\">{escape(body)}</failure>")
        elif why is not None:
            out.append(f"      <skipped message={quoteattr(visible(why))}/>")
        others = [f.text() for f in findings if file_ok([f], strict)]
        if others:
            out.append(f"      <system-out>{escape(chr(10).join(others))}</system-out>")
        out.append("    </testcase>")
    out += ["  </testsuite>", "</testsuites>"]
    return "\n".join(out)


def _gh_escape(s: str, prop: bool = False) -> str:
    s = s.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")
    if prop:
        s = s.replace(":", "%3A").replace(",", "%2C")
    return s


def as_github(results, strict: bool) -> str:
    level = {Severity.ERROR: "error", Severity.WARNING: "warning", Severity.INFO: "notice"}
    out = []
    for path, findings in results:
        for f in findings:
            props = [f"file={_gh_escape(path, True)}"]
            if f.line is not None:
                props.append(f"line={f.line}")
            if f.column is not None:
                props.append(f"col={f.column}")
            props.append(f"title={_gh_escape(f.code, True)}")
            msg = f.message + (f"; {f.hint}" if f.hint else "") + "".join(
                f" [{what} at {p}:{line}]" for p, line, _, what in f.related if line is not None)
            out.append(f"::{level[f.severity]} {','.join(props)}::{_gh_escape(msg)}")
    return "\n".join(out)


def _rule(code: str) -> dict:
    """A SARIF rule: the code, its meaning (codes.CODES) and default level."""
    from ..codes import CODES

    severity, meaning = CODES.get(code, ("error", code))
    level = {"error": "error", "warning": "warning", "info": "note"}.get(severity.split(" / ")[0], "warning")
    return {"id": code, "shortDescription": {"text": meaning}, "defaultConfiguration": {"level": level}}


def as_sarif(results, strict: bool, tool: str = "cellplan", version: str = "") -> str:
    """SARIF 2.1.0: one run, a rule per code, a result per finding with its file, line and column."""
    level = {Severity.ERROR: "error", Severity.WARNING: "warning", Severity.INFO: "note"}
    codes = sorted({f.code for _, fs in results for f in fs})
    res = []
    for path, findings in results:
        for f in findings:
            region = {}
            if f.line is not None:
                region["startLine"] = f.line
                if f.column is not None:
                    region["startColumn"] = f.column
            loc = {"physicalLocation": {"artifactLocation": {"uri": path.replace(os.sep, "/")}}}
            if region:
                loc["physicalLocation"]["region"] = region
            item = {"ruleId": f.code, "level": level[f.severity],
                    "message": {"text": f.message + (f"; {f.hint}" if f.hint else "")}, "locations": [loc]}
            related = [{"id": n, "message": {"text": what},
                        "physicalLocation": {"artifactLocation": {"uri": p.replace(os.sep, "/")},
                                             "region": {"startLine": line, "startColumn": col or 1}}}
                       for n, (p, line, col, what) in enumerate(f.related) if line is not None]
            if related:
                item["relatedLocations"] = related
            res.append(item)
    doc = {"$schema": "https://json.schemastore.org/sarif-2.1.0.json", "version": "2.1.0",
           "runs": [{"tool": {"driver": {"name": tool, "version": version or "0",
                                         "informationUri": "https://github.com/cellplan/cellplan",
                                         "rules": [_rule(c) for c in codes]}},
                     "results": res}]}
    return json.dumps(doc, indent=2)


FORMATS: dict[str, Callable[..., str]] = {"json": as_json, "junit": as_junit, "github": as_github, "sarif": as_sarif}
