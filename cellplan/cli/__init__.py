"""The `cellplan` command line: one module per command group, each parse → call → render → exit code.

Heavy modules are imported inside the commands that need them, so that
``--help`` and ``validate`` start fast.
"""

from __future__ import annotations

import click

from .. import __version__


@click.group(context_settings={"help_option_names": ["-h", "--help"], "max_content_width": 100})
@click.version_option(__version__, prog_name="cellplan")
def cli():
    """Plan and test industrial robot cells described in YAML.

    \b
    Exit codes: 0 all good; 1 the command ran and found problems;
    2 the input could not be loaded or the arguments are wrong;
    3 an internal error (a bug in cellplan).
    """


from . import assembly, check, export, init, iso, iso_virtual, kinematics, reach, simulate, sweep, validate  # noqa: E402,F401 - registers the commands


def main():  # console-script entry point
    cli(prog_name="cellplan")


if __name__ == "__main__":  # pragma: no cover
    main()
