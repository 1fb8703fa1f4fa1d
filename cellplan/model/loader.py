"""Load a cell file: YAML -> located findings + an immutable :class:`Cell` in SI units."""

from __future__ import annotations

import difflib
import os
import typing
from dataclasses import dataclass, field
from pathlib import Path

from pydantic import BaseModel, ValidationError

from .. import units as U
from ..errors import CellError, Finding, Severity
from .. import yamlio
from . import schema as S

if typing.TYPE_CHECKING:
    from pydantic_core import ErrorDetails


def templates_root() -> Path:
    """The repository's templates/ (a checkout, an editable install) or the copy inside the wheel."""
    for d in (Path(__file__).resolve().parents[2] / "templates", Path(__file__).resolve().parents[1] / "templates"):
        if (d / "robots").is_dir():
            return d
    return Path(__file__).resolve().parents[1] / "templates"


TEMPLATE_DIRS = [templates_root() / "robots"]


@dataclass
class LoadResult:
    path: str
    cell: S.Cell | None
    findings: list[Finding] = field(default_factory=list)
    document: yamlio.Document | None = None

    @property
    def errors(self) -> list[Finding]:
        return [f for f in self.findings if f.severity is Severity.ERROR]

    @property
    def warnings(self) -> list[Finding]:
        return [f for f in self.findings if f.severity is Severity.WARNING]

    @property
    def ok(self) -> bool:
        return self.cell is not None and not self.errors


# --------------------------------------------------------------------------- #
# pydantic errors -> located findings


def _unwrap(tp):
    """Model classes reachable directly from an annotation (through Optional, tuple, Annotated)."""
    origin = typing.get_origin(tp)
    if origin is typing.Annotated:
        return _unwrap(typing.get_args(tp)[0])
    if isinstance(tp, type) and issubclass(tp, BaseModel):
        return [tp]
    out = []
    for arg in typing.get_args(tp):
        if arg is Ellipsis:
            continue
        out.extend(_unwrap(arg))
    return out


def _model_at(root: type[BaseModel], data, loc: tuple) -> type[BaseModel] | None:
    """The model class that validated the mapping at data path ``loc``."""
    candidates = [root]
    node = data
    for part in loc:
        if isinstance(part, int):
            node = node[part] if isinstance(node, list) and part < len(node) else None
            continue
        nxt = []
        for model in candidates:
            f = model.model_fields.get(part)
            if f is None:
                for info in model.model_fields.values():
                    if info.alias == part:
                        f = info
            if f is not None:
                nxt.extend(_unwrap(f.annotation))
        candidates = nxt
        node = node.get(part) if isinstance(node, dict) else None
    if not candidates:
        return None
    if isinstance(node, dict) and len(candidates) > 1:
        # the candidate that knows most of the keys given
        candidates.sort(key=lambda m: -sum(1 for k in node if k in _keys_of(m)))
    return candidates[0]


def _keys_of(model: type[BaseModel]) -> list[str]:
    return [info.alias or name for name, info in model.model_fields.items()]


def _clean_loc(data, loc: tuple) -> tuple:
    """Drop pydantic's union tags from ``loc`` so it is a path into the data."""
    out = []
    node = data
    for i, part in enumerate(loc):
        if isinstance(node, dict) and part in node:
            out.append(part)
            node = node[part]
        elif isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node):
            out.append(part)
            node = node[part]
        elif isinstance(node, dict) and i == len(loc) - 1 and isinstance(part, str) and not _is_tag(part):
            out.append(part)  # a missing key
            node = None
        else:
            continue
    return tuple(out)


def _is_tag(part: str) -> bool:
    return "[" in part or part in {"str", "int", "float", "bool", "tuple", "list", "dict"} or part[:1].isupper()


def _describe(value) -> str:
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
    if value is None:
        return "nothing (null)"
    return repr(value)


def _kind(value) -> str:
    """What a value is, without a character of it: for a file that holds no cell (a credentials file, a key)."""
    if isinstance(value, str):
        return f"a string of {len(value)} characters"
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, (int, float)):
        return "a number"
    return _describe(value) if isinstance(value, (dict, list)) or value is None else f"a {type(value).__name__}"


def _schema_findings(exc: ValidationError, doc: yamlio.Document, root_model) -> list[Finding]:
    data = doc.data
    raw = exc.errors(include_url=False)
    grouped: dict[tuple, list[ErrorDetails]] = {}
    for err in raw:
        grouped.setdefault(_clean_loc(data, err["loc"]), []).append(err)

    # Unions: keep the branch that matches the kind of value given.
    def is_type_error(e):
        return e["type"].endswith("_type") or e["type"] in {"model_attributes_type", "dict_type"}

    kept: list[tuple[tuple, ErrorDetails]] = []
    # every proper prefix of an error's path: "a deeper error exists" in O(1) (was quadratic in the errors)
    prefixes = {p[:k] for p in grouped for k in range(len(p))}
    for path, errs in grouped.items():
        deeper = path in prefixes
        specific = [e for e in errs if not is_type_error(e)]
        if deeper and all(is_type_error(e) for e in errs):
            continue  # a deeper error explains the value better
        if deeper:
            # "should have at least 1 item after validation": its items failed, said deeper
            errs = [e for e in errs if not (e["type"] == "too_short" and "after validation" in e["msg"])]
            specific = [e for e in errs if not is_type_error(e)]
            if not errs:
                continue
        chosen = specific or errs
        seen = set()
        for e in chosen:
            if e["msg"] in seen:
                continue
            seen.add(e["msg"])
            kept.append((path, e))

    findings = []
    for path, err in kept:
        findings.append(_finding_for(err, path, doc, root_model))
    return findings


def _finding_for(err: ErrorDetails, path: tuple, doc: yamlio.Document, root_model) -> Finding:
    etype = err["type"]
    key = yamlio.dotted(path)
    hint = ""
    code = "CP010"
    data = doc.data
    if etype == "extra_forbidden":
        code = "CP011"
        name = path[-1] if path else "?"
        line, col = doc.locate_key(path)
        model = _model_at(root_model, data, path[:-1])
        valid = _keys_of(model) if model else []
        close = difflib.get_close_matches(str(name), valid, n=1, cutoff=0.6)
        message = f"unknown key `{name}`"
        if close:
            hint = f"did you mean `{close[0]}`?"
        elif valid:
            hint = "valid keys here: " + ", ".join(valid)
        return Finding(Severity.ERROR, code, message, doc.path, line, col, key, hint)
    if etype == "missing":
        code = "CP012"
        line, col = doc.locate(path[:-1])
        return Finding(Severity.ERROR, code, f"missing required key `{path[-1]}`", doc.path, line, col, key,
                       f"add `{path[-1]}:` here")
    line, col = doc.locate(path)
    msg = err["msg"]
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, "):]
    elif msg.startswith("Assertion failed, "):
        msg = msg[len("Assertion failed, "):]
    value = yamlio.value_at(data, path)
    if etype == "literal_error":
        expected = [s.strip(" '") for s in str(err.get("ctx", {}).get("expected", "")).replace(" or ", ",").split(",")]
        expected = [e for e in expected if e]
        close = difflib.get_close_matches(str(value), expected, n=1, cutoff=0.5)
        msg = f"{_describe(value)} is not allowed; expected one of: {', '.join(expected)}"
        if close:
            hint = f"did you mean `{close[0]}`?"
    elif etype.endswith("_type") or etype.endswith("_parsing"):
        msg = f"{msg[0].lower() + msg[1:]}, got {_describe(value)}"
    elif etype in {"too_short", "too_long"}:
        msg = f"{msg[0].lower() + msg[1:]}"
    if key:
        msg = f"`{path[-1]}`: {msg}" if not isinstance(path[-1], int) else f"item {path[-1] + 1}: {msg}"
    return Finding(Severity.ERROR, code, msg, doc.path, line, col, key, hint)


# --------------------------------------------------------------------------- #
# loading


def _context(doc: yamlio.Document) -> dict:
    units = {"length": "mm", "angle": "deg"}
    data = doc.data if isinstance(doc.data, dict) else {}
    info = data.get("cell")
    raw_units = info.get("units") if isinstance(info, dict) else None
    if raw_units is not None:
        try:
            u = S.Units.model_validate(raw_units)
            units = {"length": u.length, "angle": u.angle}
        except ValidationError:
            pass  # reported by the full validation
    return {
        "units": U.defaults_for(units["length"], units["angle"]),
        "base_dir": os.path.dirname(os.path.abspath(doc.path)),
        "follow_links": isinstance(info, dict) and info.get("follow_links") is True,
    }


def find_template(ref: str, base_dir: str) -> Path | None:
    """A robot template by name (templates/robots/NAME.yaml) or by a path to a ``.yaml`` file.

    A path resolves relative to the cell file and must name a regular ``.yaml`` /
    ``.yml`` file (never a device, a FIFO or a file such as /etc/passwd); a name
    resolves inside the template folders only.
    """
    import re
    import stat

    if "/" in ref or os.sep in ref or ref.endswith((".yaml", ".yml")):
        if not ref.endswith((".yaml", ".yml")) or len(ref) > 4096:
            return None
        p = Path(ref)
        if not p.is_absolute():
            p = Path(base_dir) / p
        try:
            return p if stat.S_ISREG(p.stat().st_mode) else None
        except OSError:
            return None
    if len(ref) > 200 or not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9_.-]*", ref):
        return None  # no template has such a name (and the file system would refuse it)
    for d in TEMPLATE_DIRS:
        p = d / f"{ref}.yaml"
        try:
            if p.is_file():
                return p
        except OSError:
            return None
    return None


def template_names() -> list[str]:
    names = []
    for d in TEMPLATE_DIRS:
        names.extend(sorted(p.stem for p in d.glob("*.yaml")))
    return names


_template_cache: dict[str, tuple[S.RobotTemplate | None, list[Finding]]] = {}


def load_template(path: Path) -> tuple[S.RobotTemplate | None, list[Finding]]:
    key = str(path.resolve())
    if key in _template_cache:
        return _template_cache[key]
    doc = yamlio.load(path)
    findings = list(doc.findings)
    template = None
    if doc.data is not None and not findings:
        data = doc.data
        if not isinstance(data, dict) or "robot" not in data:
            findings.append(Finding(Severity.ERROR, "CP013", "a robot template holds one `robot:` mapping",
                                    str(path), 1, 1))
        else:
            ctx = _context(doc)
            units = data.get("units")
            if isinstance(units, dict):
                ctx["units"] = U.defaults_for(units.get("length", "mm"), units.get("angle", "deg"))
            sub = yamlio.Document(path=doc.path, data=data["robot"],
                                  values={k[1:]: v for k, v in doc.values.items() if k[:1] == ("robot",)},
                                  keys={k[1:]: v for k, v in doc.keys.items() if k[:1] == ("robot",)})
            template = _through_cell(data["robot"], ctx)
            if template is None:  # its findings as ever: the template's own schema
                try:
                    template = S.RobotTemplate.model_validate(data["robot"], context=ctx)
                except ValidationError as exc:
                    findings.extend(_schema_findings(exc, sub, S.RobotTemplate))
    _template_cache[key] = (template, findings)
    return template, findings


def _through_cell(raw, ctx: dict) -> S.RobotTemplate | None:
    """A template's robot validated by the cell's validator, built already (start-up, #38: a RobotTemplate validator
    of its own is a second build of the robot schema, about 20 ms): the same robot (the robot schema is the same;
    `maker_geometry` by its own small model); None where that does not go (the template's schema then says why)."""
    if not isinstance(raw, dict):
        return None
    raw = dict(raw)
    mg = raw.pop("maker_geometry", None)
    named = "name" in raw
    raw.setdefault("name", "template")
    try:
        robot = S.CellCore.model_validate({"robots": [raw]}, context=ctx).robots[0]
        maker = None if mg is None else S.MakerGeometry.model_validate(mg, context=ctx)
    except ValidationError:
        return None
    values: dict[str, typing.Any] = {k: getattr(robot, k) for k in S.Robot.model_fields}
    fields = set(robot.model_fields_set) - ({"name"} if not named else set())
    if maker is not None:
        values["maker_geometry"] = maker
        fields.add("maker_geometry")
    return S.RobotTemplate.model_construct(_fields_set=fields, **values)


def _apply_templates(cell: S.Cell, doc: yamlio.Document, ctx: dict, findings: list[Finding]) -> S.Cell:
    robots = []
    changed = False
    for i, robot in enumerate(cell.robots):
        if robot.model is None:
            robots.append(robot)
            continue
        line, col = doc.locate(("robots", i, "model"))
        path = find_template(robot.model, ctx["base_dir"])
        if path is None:
            names = template_names()
            close = difflib.get_close_matches(robot.model, names, n=1)
            findings.append(Finding(
                Severity.ERROR, "CP101", f"robot model `{robot.model}` not found", doc.path, line, col,
                f"robots[{i}].model",
                (f"did you mean `{close[0]}`? " if close else "") + "templates: " + ", ".join(names),
            ))
            robots.append(robot)
            continue
        template, tfind = load_template(path)
        findings.extend(tfind)
        if template is None:
            findings.append(Finding(Severity.ERROR, "CP013", f"robot template {path} has errors (listed above)",
                                    doc.path, line, col, f"robots[{i}].model"))
            robots.append(robot)
            continue
        if template.maker_geometry is not None:  # the maker's meshes from the user's description packages (#41)
            from .template_geometry import description_folders, maker_geometry

            template, missing = maker_geometry(template, description_folders(cell.robot_descriptions))
            if missing and "links" not in robot.model_fields_set:
                findings.append(Finding(Severity.WARNING, "CP316", f"robot `{robot.name}`: {missing[0]}", doc.path,
                                        line, col, f"robots[{i}].model", missing[1], robot=robot.name))
        update = {k: getattr(robot, k) for k in robot.model_fields_set}
        findings.extend(_template_links(template, update, robot, i, doc))
        robots.append(template.model_copy(update=update))
        changed = True
    if not changed:
        return cell
    merged = tuple(_as_robot(r) for r in robots)
    return cell.model_copy(update={"robots": merged})


def _template_links(template, update: dict, robot, i: int, doc) -> list[Finding]:
    """The template's link shapes only with the template's kinematics: else ``update`` takes its links without
    shapes (skeleton capsules) and a CP316 at the cell's `kinematics` says which parameters differ."""
    from .template_geometry import fitted_links

    links, diff = fitted_links(template, update)
    if links is None:
        return []
    update["links"] = links
    line, col = doc.locate(("robots", i, "kinematics"))
    return [Finding(Severity.WARNING, "CP316",
                    f"robot `{robot.name}`: its kinematics differ from the template `{robot.model}`'s ("
                    + "; ".join(diff[:6]) + (f"; {len(diff) - 6} more" if len(diff) > 6 else "")
                    + "): the template's link meshes fit only its own kinematics and are not used; the links are "
                    "checked as capsules on the kinematic skeleton, which the certified check does not cover",
                    doc.path, line, col, f"robots[{i}].kinematics",
                    "give these links' geometry under `links:` (shapes that enclose them), or keep the template's "
                    "kinematics", robot=robot.name)]


def _as_robot(r) -> S.Robot:
    if type(r) is S.Robot:
        return r
    # a RobotTemplate merged with the cell's fields: same fields, already in SI
    return S.Robot.model_construct(_fields_set=r.model_fields_set, **{k: getattr(r, k) for k in S.Robot.model_fields})


def parse_cell(text: str, path: str = "<input>") -> LoadResult:
    """Validate cell text (see :func:`load_cell`)."""
    return _validate(yamlio.parse(text, path))


def load_cell(path: str | os.PathLike) -> LoadResult:
    """Read, parse and validate a cell file; every problem becomes a located finding.

    Raises :class:`cellplan.errors.InputError` only when the file cannot be read
    at all (missing, a directory, too large, not text).
    """
    return _validate(yamlio.load(path))


def _validate(doc: yamlio.Document) -> LoadResult:
    findings = list(doc.findings)
    if (doc.data is None or doc.data == {}) and not any(f.severity is Severity.ERROR for f in findings):
        findings.append(Finding(Severity.ERROR, "CP007", "the file holds no cell (it is empty)", doc.path, 1, 1, "",
                                "start with e.g. `robots:` (cellplan init writes a cell to start from)"))
    if doc.data is None or any(f.severity is Severity.ERROR for f in findings):
        return LoadResult(doc.path, None, findings, doc)
    if not isinstance(doc.data, dict):
        findings.append(Finding(Severity.ERROR, "CP010",
                                f"a cell file is a mapping of sections (cell, robots, ...), got {_kind(doc.data)}",
                                doc.path, 1, 1, "", "start with e.g. `robots:`"))
        return LoadResult(doc.path, None, findings, doc)
    ctx = _context(doc)
    from .overrides import merge_overrides

    data = merge_overrides(doc, ctx["base_dir"], findings)
    if any(f.severity is Severity.ERROR for f in findings):
        return LoadResult(doc.path, None, findings, doc)
    try:
        safety = data.get("safety") if isinstance(data, dict) else None
        core = safety is None or (isinstance(safety, dict) and not any(k in safety for k in S.CORE_ABSENT))
        cell = (S.CellCore if core else S.Cell).model_validate(data, context=ctx)
    except ValidationError as exc:
        from .rawchecks import raw_reference_findings

        schema = _schema_findings(exc, doc, S.Cell)
        findings.extend(schema)
        at = {(f.line, f.column) for f in schema}
        findings.extend(f for f in raw_reference_findings(doc) if (f.line, f.column) not in at)
        findings.sort(key=lambda f: (f.line or 0, f.column or 0))
        return LoadResult(doc.path, None, findings, doc)
    cell = _apply_templates(cell, doc, ctx, findings)
    from .checks import check_cell

    findings.extend(check_cell(cell, doc))
    findings.sort(key=lambda f: (f.path != doc.path, f.line or 0, f.column or 0, f.code))
    return LoadResult(doc.path, cell, findings, doc)


def require_cell(path: str | os.PathLike) -> S.Cell:
    """Load a cell for analysis; raise :class:`CellError` (exit 2) if it has errors."""
    return ensure_ok(load_cell(path), path)


def ensure_ok(result: LoadResult, path) -> S.Cell:
    """The cell of a load result; :class:`CellError` (exit 2) with every error when it has any."""
    cell = result.cell
    if cell is None or not result.ok:  # an ok result has a cell: `cell is None` says so to the type checker
        errs = result.errors
        raise CellError(f"{path}: {len(errs)} error(s); run `cellplan validate {path}` for details", errs)
    return cell
