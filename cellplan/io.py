"""File output: every file cellplan writes is written atomically."""

from __future__ import annotations

import os
import tempfile


def write_atomic(path: str | os.PathLike, data: str | bytes) -> None:
    """Write ``data`` to ``path`` via a temporary file in the same folder and a rename."""
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    mode = "wb" if isinstance(data, bytes) else "w"
    fd, tmp = tempfile.mkstemp(prefix=".cellplan-", suffix=".tmp", dir=folder)
    try:
        with os.fdopen(fd, mode, **({} if isinstance(data, bytes) else {"encoding": "utf-8"})) as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def read_poses_csv(path: str):
    """(names, (N, 4, 4) world poses) from a CSV with name,x_mm,y_mm,z_mm,roll_deg,pitch_deg,yaw_deg."""
    import csv

    import math

    from .errors import InputError
    from .transforms import pose_to_matrix

    try:
        with open(path, newline="", encoding="utf-8-sig") as fh:
            text = fh.read(8 * 1024 * 1024)
    except OSError as exc:
        raise InputError(f"{path}: cannot read: {exc.strerror or exc}") from None
    first = text.splitlines()[0] if text else ""
    rows = list(csv.reader(text.splitlines(), delimiter=";" if first.count(";") > first.count(",") else ","))
    if not rows:
        raise InputError(f"{path}:1:1: empty file; expected a header name,x_mm,y_mm,z_mm,roll_deg,pitch_deg,yaw_deg")
    header = [h.strip().lower() for h in rows[0]]
    need = ["name", "x_mm", "y_mm", "z_mm", "roll_deg", "pitch_deg", "yaw_deg"]
    missing = [h for h in need if h not in header]
    if missing:
        raise InputError(f"{path}:1:1: missing column(s) {', '.join(missing)}; the header must name "
                         + ",".join(need))
    idx = [header.index(h) for h in need]
    names, poses, errors = [], [], []
    for n, row in enumerate(rows[1:], start=2):
        if not any(c.strip() for c in row):
            continue
        try:
            cells = [row[i].strip() for i in idx]
            vals = [float(c.replace(",", ".")) for c in cells[1:]]
            if not all(map(math.isfinite, vals)):
                raise ValueError("not finite")
        except (IndexError, ValueError):
            errors.append(f"{path}:{n}:1: row {n} needs a name and six numbers")
            continue
        names.append(cells[0] or f"row{n}")
        xyz = [v * 1e-3 for v in vals[:3]]
        rpy = [math.radians(v) for v in vals[3:]]
        poses.append(pose_to_matrix(xyz, rpy))
    if errors:
        raise InputError(f"{path}: {len(errors)} bad row(s):\n  " + "\n  ".join(errors[:20]))
    if not poses:
        raise InputError(f"{path}: no poses in the file")
    import numpy as np

    return names, np.array(poses)
