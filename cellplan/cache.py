"""The on-disk cache of expensive results (workspace models), shared by every command.

Where: ``$CELLPLAN_CACHE_DIR``, else ``$XDG_CACHE_HOME/cellplan``, else
``~/.cache/cellplan``; when the home folder is unset or missing, a folder in
the system's temporary directory (with a note, never a new tree under ``/``).

An entry is a header line and the payload: the header holds the entry's kind,
its full key and the SHA-256 of the payload, so an entry that was planted,
truncated or corrupted is detected and rebuilt, never trusted. The decoder
also checks shapes and ranges. Writing is atomic; a read-only cache folder
only costs time.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from pathlib import Path
from typing import Callable, TypeVar

T = TypeVar("T")
MAGIC = b"cellplan-cache 1\n"
MAX_ENTRY = 512 * 1024 * 1024  # bytes on disk; a larger entry is not read


def cache_dir() -> tuple[Path, str | None]:
    """(folder, note): the cache folder and, when it had to fall back, why."""
    env = os.environ.get("CELLPLAN_CACHE_DIR") or os.environ.get("CELLPLAN_CACHE")
    if env:
        return Path(env), None
    xdg = os.environ.get("XDG_CACHE_HOME")
    if xdg and os.path.isabs(xdg):
        return Path(xdg) / "cellplan", None
    home = os.environ.get("HOME", "")
    if home and os.path.isabs(home) and os.path.isdir(home):
        return Path(home) / ".cache" / "cellplan", None
    uid = os.getuid() if hasattr(os, "getuid") else "user"
    tmp = Path(tempfile.gettempdir()) / f"cellplan-cache-{uid}"
    return tmp, (f"HOME is {'unset' if not home else repr(home) + ', not a folder'}: caching in {tmp} "
                 "(set CELLPLAN_CACHE_DIR to choose)")


def _entry(kind: str, key: str) -> Path:
    folder, _ = cache_dir()
    return folder / f"{kind}-{hashlib.sha256(key.encode()).hexdigest()[:24]}.bin"


def read_entry(kind: str, key: str) -> bytes | None:
    """The payload stored for (kind, key), or None when missing, foreign or damaged."""
    path = _entry(kind, key)
    try:
        if not path.is_file() or path.stat().st_size > MAX_ENTRY:
            return None
        data = path.read_bytes()
    except OSError:
        return None
    if not data.startswith(MAGIC):
        return None
    end = data.find(b"\n", len(MAGIC))
    if end < 0:
        return None
    try:
        head = json.loads(data[len(MAGIC):end])
    except ValueError:
        return None
    payload = data[end + 1:]
    if (not isinstance(head, dict) or head.get("kind") != kind or head.get("key") != key
            or head.get("size") != len(payload) or head.get("sha256") != hashlib.sha256(payload).hexdigest()):
        return None
    return payload


def write_entry(kind: str, key: str, payload: bytes) -> bool:
    """Store a payload; False when the cache folder cannot be written."""
    from .io import write_atomic
    from .errors import OutputError

    head = json.dumps({"kind": kind, "key": key, "size": len(payload),
                       "sha256": hashlib.sha256(payload).hexdigest()}, sort_keys=True).encode()
    path = _entry(kind, key)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        write_atomic(path, MAGIC + head + b"\n" + payload)
    except (OSError, OutputError):
        return False
    return True


def load_or_build(kind: str, key: str, build: Callable[[], T], encode: Callable[[T], bytes],
                  decode: Callable[[bytes], T], use_cache: bool = True) -> tuple[T, bool]:
    """(value, cached?): the decoded entry when it is intact and passes ``decode``'s checks, else built anew."""
    if use_cache:
        payload = read_entry(kind, key)
        if payload is not None:
            try:
                return decode(payload), True
            except (ValueError, KeyError, OSError, EOFError):
                pass  # wrong shapes or ranges: rebuild
    value = build()
    if use_cache:
        write_entry(kind, key, encode(value))
    return value, False


def cached_workspace(chain, settings, progress=None, use_cache: bool = True):
    """(model, cached?): the workspace model of a TCP chain from the cache, or built and stored.

    An entry is trusted only when its header, checksum, shapes and ranges check out
    (:meth:`cellplan.reach.workspace.Workspace.from_bytes` against the chain's reach bound).
    """
    from .reach import workspace as W
    from .reach.workspace_build import build

    bound = chain.reach_bound()
    return load_or_build("workspace", W.cache_key(chain, settings), lambda: build(chain, settings, progress),
                         lambda ws: ws.to_bytes(), lambda data: W.Workspace.from_bytes(data, settings, bound), use_cache)


def mesh_pieces(key: str, build):
    """The covering convex pieces of a mesh ([C3]) stored under ``key`` (method and the file's SHA-256), or
    built and stored: the store that :func:`cellplan.safety.bodies.use_store` takes."""
    from .safety import convex

    return load_or_build("mesh-pieces", key, build, convex.to_bytes, convex.from_bytes)[0]
