"""Plain-text helpers: aligned tables, colour only on a terminal."""

from __future__ import annotations

import os
import sys

_COLOURS = {"red": "31", "yellow": "33", "green": "32", "blue": "34", "bold": "1", "dim": "2"}


def use_colour(stream=None) -> bool:
    stream = stream or sys.stdout
    if os.environ.get("NO_COLOR") or os.environ.get("TERM") == "dumb":
        return False
    return hasattr(stream, "isatty") and stream.isatty()


def paint(text: str, colour: str, enabled: bool) -> str:
    if not enabled or colour not in _COLOURS:
        return text
    return f"\x1b[{_COLOURS[colour]}m{text}\x1b[0m"


def table(headers: list[str], rows: list[list], align: str | None = None) -> str:
    """An aligned table; ``align`` holds one of 'l'/'r' per column (numbers right by default)."""
    cells = [[str(h) for h in headers]] + [["" if c is None else str(c) for c in row] for row in rows]
    widths = [max(len(r[i]) for r in cells) for i in range(len(headers))]
    if align is None:
        align = "".join("r" if rows and all(_numeric(r[i]) for r in rows) else "l" for i in range(len(headers)))
    out = []
    for k, row in enumerate(cells):
        parts = [c.rjust(w) if a == "r" else c.ljust(w) for c, w, a in zip(row, widths, align)]
        out.append("  ".join(parts).rstrip())
        if k == 0:
            out.append("  ".join("-" * w for w in widths))
    return "\n".join(out)


def _numeric(v) -> bool:
    if isinstance(v, (int, float)):
        return True
    try:
        float(str(v).replace(",", ""))
        return True
    except ValueError:
        return False


def fmt(x: float, digits: int = 3) -> str:
    if abs(x) < 0.5 * 10 ** (-digits):
        x = 0.0
    return f"{x:.{digits}f}"


def clip(text: str, limit: int) -> str:
    """``text`` of at most about ``limit`` characters: its start and its end (a name's last part tells it from
    its neighbours) around how many characters are not shown, cut at spaces near the cuts or else where no
    number is split (never between two digits). A reason of 14,000 characters made a report unreadable; the
    JSON output keeps every character."""
    text = str(text)
    if len(text) <= limit:
        return text
    import re

    numbers = [m.span() for m in re.finditer(r"[-+\u2212]?\d+(?:[.,:]\d+)*", text)]

    def at(i: int, lo: int, hi: int, before: bool) -> int:
        """A cut near ``i`` (between lo and hi): at a space, else outside every number."""
        sp = text.rfind(" ", lo, hi) if before else text.find(" ", lo, hi)
        if sp >= 0:
            return sp if before else sp + 1
        for a, b in numbers:
            if a < i < b and b - a < limit // 4:  # inside a number (one longer than that is cut all the same)
                return a if before else b
        return i

    h = int(limit * 0.7)
    head = at(h, int(h * 0.8), h + 1, True)
    t = len(text) - (limit - h)
    tail = max(at(t, t, t + (limit - h) // 5, False), head)
    return (f"{text[:head].rstrip()} … [{tail - head:,} characters not shown: the JSON output has them all] … "
            f"{text[tail:].lstrip()}")


def shorten(text: str, limit: int) -> str:
    """``text`` of at most ``limit`` characters for a single line (a page footer, a figure's title): cut with an
    ellipsis, before a number rather than inside it."""
    text = str(text)
    if len(text) <= limit:
        return text
    cut = limit - 1
    start = cut
    while start > 0 and text[start - 1].isdigit() and text[start].isdigit():
        start -= 1
    if start > limit // 2:
        cut = start
    return text[:cut] + "…"
