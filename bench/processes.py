"""What the benches that time whole `cellplan` processes share: the package byte-compiled first, and the CPU
seconds of one process.

    from processes import cli_cpu, compiled   # bench/ is the script's folder, first on sys.path
"""

from __future__ import annotations

import resource
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def compiled() -> None:
    """Byte-compile the package first, as an installed wheel has it (pip compiles on install): with
    PYTHONDONTWRITEBYTECODE set, as on this machine, every process would otherwise compile cellplan's
    modules again (about 0.4 s of CPU per process, which no user pays)."""
    import compileall

    compileall.compile_dir(str(ROOT / "cellplan"), quiet=1)


def cli_cpu(args) -> tuple[float, subprocess.CompletedProcess]:
    """CPU seconds (user + system) of one whole `python -m cellplan.cli ARGS` process, and the process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    p = subprocess.run([sys.executable, "-m", "cellplan.cli", *map(str, args)], capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime, p
