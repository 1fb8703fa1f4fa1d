"""File input and output shared by every command.

Outputs are written atomically (a temporary file in the same folder, then a
rename) with the user's umask, or the mode of the file they replace; ``-``
means standard output; a symlink is followed (the link stays); a device or
FIFO is written through, never replaced by a regular file. Inputs are read
only from regular files (never a FIFO or a device), with a size limit.
"""

from __future__ import annotations

import os
import stat
import sys
import tempfile

from .errors import InputError, OutputError


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_atomic(path: str | os.PathLike, data: str | bytes) -> None:
    """Write ``data`` to ``path`` (``-``: standard output) without ever leaving a half-written file."""
    path = os.fspath(path)
    raw = data if isinstance(data, bytes) else data.encode("utf-8")
    try:
        if path == "-":
            out = sys.stdout.buffer if hasattr(sys.stdout, "buffer") else None
            if out is not None:
                out.write(raw)
                out.flush()
            else:  # a captured text stream (tests)
                sys.stdout.write(raw.decode("utf-8", errors="replace"))
                sys.stdout.flush()
            return
        real = os.path.realpath(path)
        try:
            st = os.stat(real)
        except FileNotFoundError:
            st = None
        if st is not None and not stat.S_ISREG(st.st_mode):
            if stat.S_ISDIR(st.st_mode):
                raise OutputError(f"{path}: is a folder; give a file name")
            with open(real, "wb") as fh:  # a device or FIFO: write through, never replace the node
                fh.write(raw)
            return
        folder = os.path.dirname(real)
        if not os.path.isdir(folder):
            raise OutputError(f"{path}: the folder {folder} does not exist; create it first")
        mode = stat.S_IMODE(st.st_mode) if st is not None else 0o666 & ~_umask()
        fd, tmp = tempfile.mkstemp(prefix=".cellplan-", suffix=".tmp", dir=folder)
        try:
            with os.fdopen(fd, "wb") as fh:
                fh.write(raw)
                fh.flush()
                os.fsync(fh.fileno())
            os.chmod(tmp, mode)
            os.replace(tmp, real)
        except BaseException:
            try:
                os.unlink(tmp)
            except OSError:
                pass
            raise
    except OSError as exc:
        raise OutputError(f"{path}: cannot write: {exc.strerror or exc}") from None


def check_regular(path: str | os.PathLike, what: str = "file") -> os.stat_result:
    """The stat of ``path`` if it is a readable regular file; else :class:`InputError` saying why."""
    path = os.fspath(path)
    try:
        st = os.stat(path)
    except FileNotFoundError:
        raise InputError(f"{path}: cannot read: no such {what}") from None
    except OSError as exc:
        raise InputError(f"{path}: cannot read: {exc.strerror or exc}") from None
    if stat.S_ISDIR(st.st_mode):
        raise InputError(f"{path}: is a folder, not a {what}")
    if not stat.S_ISREG(st.st_mode):
        raise InputError(f"{path}: is not a regular file (a device, FIFO or socket); cellplan reads regular files only")
    return st


def read_bytes(path: str | os.PathLike, limit: int, what: str = "file") -> bytes:
    """The bytes of a regular file of at most ``limit`` bytes (a larger file is an error, never cut)."""
    st = check_regular(path, what)
    if st.st_size > limit:
        raise InputError(f"{os.fspath(path)}: {st.st_size / 1e6:.1f} MB is larger than the {limit / 1e6:.0f} MB "
                         f"limit for a {what}")
    try:
        with open(path, "rb") as fh:
            data = fh.read(limit + 1)
    except OSError as exc:
        raise InputError(f"{os.fspath(path)}: cannot read: {exc.strerror or exc}") from None
    if len(data) > limit:
        raise InputError(f"{os.fspath(path)}: larger than the {limit / 1e6:.0f} MB limit for a {what}")
    return data


MAX_TABLE_BYTES = 256 * 1024 * 1024  # a CSV input (poses, measurements) may be this large


def file_sha256(path: str | os.PathLike) -> str:
    """The SHA-256 (hex) of the file at ``path``, read in 1 MiB chunks."""
    import hashlib

    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def csv_delimiter(head: str) -> str:
    """``;`` or tab when the header uses them more than commas (European spreadsheets), else ``,``."""
    return ";" if head.count(";") > head.count(",") else ("\t" if "\t" in head else ",")


def csv_rows(text: str):
    """(header, rows, error): rows as (line number, fields) from CSV text; ``error`` is a
    (line, message) for a row that is not CSV (a stray quote), after which reading stops."""
    import csv

    csv.field_size_limit(1 << 20)
    lines = text.splitlines()
    if not lines:
        return [], [], None
    reader = csv.reader(lines, delimiter=csv_delimiter(lines[0]))
    rows, error = [], None
    try:
        for raw in reader:
            rows.append((reader.line_num, raw))
    except csv.Error as exc:
        error = (reader.line_num, f"not a CSV row ({exc}); check for a stray quote")
    if not rows:
        return [], [], error
    return [h.strip().lower() for h in rows[0][1]], rows[1:], error


def read_text_table(path: str, what: str) -> str:
    """A CSV input file as text: a regular file, at most :data:`MAX_TABLE_BYTES`, UTF-8 (a BOM is dropped)."""
    from .yamlio import read_text

    return read_text(path, MAX_TABLE_BYTES, what)


MAX_POSES = 50_000  # rows of an `ik --poses` file (docs/limits.md): about 1.3 GB and 20 s CPU for a 6-axis arm
MAX_POSES_BYTES = 8 * 1024 * 1024  # its size: 160 bytes a row at the row limit (a row in mm and deg is ~45)


def read_poses_csv(path: str):
    """(names, (N, 4, 4) world poses) from a CSV with name,x_mm,y_mm,z_mm,roll_deg,pitch_deg,yaw_deg: at most
    :data:`MAX_POSES` rows in at most :data:`MAX_POSES_BYTES` (else :class:`InputError`, exit 2, before any IK),
    parsed row by row so that memory follows the rows read, never the file's size."""
    import csv
    import io
    import math

    import numpy as np

    from .transforms import pose_to_matrix
    from .yamlio import read_text

    text = read_text(path, min(MAX_POSES_BYTES, MAX_TABLE_BYTES), "poses file")
    need = ["name", "x_mm", "y_mm", "z_mm", "roll_deg", "pitch_deg", "yaw_deg"]
    if not text.strip():
        raise InputError(f"{path}:1:1: empty file; expected a header " + ",".join(need))
    csv.field_size_limit(1 << 20)
    reader = csv.reader(io.StringIO(text, newline=None), delimiter=csv_delimiter(text.split("\n", 1)[0]))
    names, poses, errors, idx, rows = [], [], [], None, 0
    try:
        for raw in reader:
            n = reader.line_num
            if idx is None:
                header = [h.strip().lower() for h in raw]
                missing = [h for h in need if h not in header]
                if missing:
                    raise InputError(f"{path}:1:1: missing column(s) {', '.join(missing)}; the header must name "
                                     + ",".join(need))
                idx = [header.index(h) for h in need]
                continue
            if not any(c.strip() for c in raw):
                continue
            rows += 1
            if rows > MAX_POSES:
                raise InputError(f"{path}:{n}:1: more than {MAX_POSES:,} poses; `ik --poses` takes at most "
                                 f"{MAX_POSES:,} (docs/limits.md): split the file and run ik on each part")
            try:
                cells = [raw[i].strip() for i in idx]
                vals = [float(c.replace(",", ".")) for c in cells[1:]]
                if not all(math.isfinite(v) and abs(v) < 1e6 for v in vals):
                    raise ValueError("not finite")
            except (IndexError, ValueError):
                errors.append(f"{path}:{n}:1: row {n} needs a name and six finite numbers (mm, deg)")
                continue
            names.append(cells[0] or f"row{n}")
            poses.append(pose_to_matrix([v * 1e-3 for v in vals[:3]], [math.radians(v) for v in vals[3:]]))
    except csv.Error as exc:
        errors.append(f"{path}:{reader.line_num}:1: not a CSV row ({exc}); check for a stray quote")
    if errors:
        raise InputError(f"{path}: {len(errors)} bad row(s):\n  " + "\n  ".join(errors[:20])
                         + (f"\n  ... and {len(errors) - 20} more" if len(errors) > 20 else ""))
    if not poses:
        raise InputError(f"{path}: no poses in the file")
    return names, np.array(poses)
