"""Generate the key reference of docs/cell-format.md from the schema models.

    python -m cellplan.model.docs            # print the reference
    python -m cellplan.model.docs --write    # update docs/cell-format.md between its markers
"""

from __future__ import annotations

import sys
import typing
from pathlib import Path

from pydantic import BaseModel, Discriminator
from pydantic_core import PydanticUndefined

from .. import units as U
from . import schema as S
from .types import Dim

BEGIN = "<!-- BEGIN GENERATED KEY REFERENCE (python -m cellplan.model.docs --write) -->"
END = "<!-- END GENERATED KEY REFERENCE -->"
DOC = Path(__file__).resolve().parents[2] / "docs" / "cell-format.md"


def _type_name(tp) -> str:
    origin = typing.get_origin(tp)
    args = typing.get_args(tp)
    if origin is typing.Annotated:
        for meta in args[1:]:
            if isinstance(meta, Dim):
                return f"{meta.dimension.replace('_', ' ')} ({U.BASE_DEFAULTS[meta.dimension]})"
        base = args[0]
        if any(isinstance(m, Discriminator) for m in args[1:]):  # a tagged union: its members
            return _type_name(base)
        if base == tuple[float, float, float]:
            return "direction (x, -z, [x, y, z])"
        if base is str:
            from pydantic import AfterValidator

            return "text" if any(isinstance(m, AfterValidator) for m in args[1:]) else "file path"
        if typing.get_origin(base) is typing.Union or isinstance(base, type(int | str)):
            return "number or \"number unit\" (deg for R, mm for T)"
        return _type_name(base)
    if origin is typing.Literal:
        return " \\| ".join(f"`{a}`" for a in args)
    if origin in (typing.Union, type(int | str)) or str(origin) == "<class 'types.UnionType'>":
        names = [_type_name(a) for a in args if a is not type(None)]
        return " or ".join(names)
    if origin is tuple:
        if len(args) == 2 and args[1] is Ellipsis:
            return f"list of {_type_name(args[0])}"
        inner = {_type_name(a) for a in args}
        if len(inner) == 1:
            return f"[{len(args)} × {inner.pop()}]"
        return "[" + ", ".join(_type_name(a) for a in args) + "]"
    if isinstance(tp, type) and issubclass(tp, BaseModel):
        return f"[{tp.__name__}](#{tp.__name__.lower()})"
    if tp is str:
        return "text"
    if tp is int:
        return "integer"
    if tp is float:
        return "number"
    if tp is bool:
        return "true/false"
    return str(tp)


def _dim(info) -> str | None:
    for meta in info.metadata:
        if isinstance(meta, Dim):
            return meta.dimension
    return None


def _default(info) -> str:
    if info.is_required():
        return "**required**"
    d = info.default
    dim = _dim(info)
    if dim is not None and isinstance(d, float):
        unit = U.BASE_DEFAULTS[dim]
        return f"`{d / U.UNITS[unit][1]:.6g} {unit}`"
    f = info.default_factory
    f = getattr(f, "__self__", f)  # a section's default is made by its model_construct (schema: no validator built)
    if d is PydanticUndefined and isinstance(f, type) and issubclass(f, BaseModel):  # a section made when left out
        return "see section"
    if d is PydanticUndefined or d is None:
        return "—"
    if isinstance(d, BaseModel):
        return "see section"
    if isinstance(d, tuple) and not d:
        return "[]"
    return f"`{d}`"


def _models() -> list[type[BaseModel]]:
    seen: list[type[BaseModel]] = []

    def walk(m):
        if m in seen:
            return
        seen.append(m)
        for info in m.model_fields.values():
            for sub in _submodels(info.annotation):
                walk(sub)

    walk(S.Cell)
    return seen


def _submodels(tp):
    if isinstance(tp, type) and issubclass(tp, BaseModel):
        return [tp]
    out = []
    for a in typing.get_args(tp):
        out.extend(_submodels(a))
    return out


def reference() -> str:
    lines = [BEGIN, ""]
    for m in _models():
        lines.append(f"### {m.__name__}")
        lines.append("")
        doc = (m.__doc__ or "").strip().splitlines()
        if doc and not doc[0].startswith("Usage docs"):
            lines.append(doc[0])
            lines.append("")
        lines.append("| key | type (default unit) | default | meaning |")
        lines.append("|---|---|---|---|")
        for name, info in m.model_fields.items():
            key = info.alias or name
            desc = (info.description or "").replace("|", "\\|")
            dim = _dim(info)
            tname = (f"{dim.replace('_', ' ')} ({U.BASE_DEFAULTS[dim]})" if dim else _type_name(info.annotation))
            if typing.get_origin(info.annotation) in (typing.Union, type(int | str)) and dim:
                tname += " or null"
            lines.append(f"| `{key}` | {tname} | {_default(info)} | {desc} |")
        lines.append("")
    lines.append(END)
    return "\n".join(lines)


def updated(text: str) -> str:
    a, b = text.index(BEGIN), text.index(END) + len(END)
    return text[:a] + reference() + text[b:]


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if "--write" in argv:
        DOC.write_text(updated(DOC.read_text(encoding="utf-8")), encoding="utf-8")
    else:
        print(reference())
    return 0


if __name__ == "__main__":
    sys.exit(main())
