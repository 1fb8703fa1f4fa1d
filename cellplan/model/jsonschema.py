"""The JSON Schema (draft 2020-12) of cell files, from the pydantic models."""

from __future__ import annotations

from .schema import Cell

SCHEMA_ID = "https://cellplan.dev/schema/cell.json"


def cell_schema() -> dict:
    schema = Cell.model_json_schema(by_alias=True, mode="validation")
    out = {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": SCHEMA_ID,
        "title": "cellplan cell file",
        "description": "A robot cell for cellplan. Lengths default to mm and angles to deg; a value may "
        "carry its own unit (\"0.85 m\"). See docs/cell-format.md.",
    }
    out.update({k: v for k, v in schema.items() if k not in ("title", "description")})
    return out
