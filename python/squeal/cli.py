"""The ``squeal`` command line."""

from __future__ import annotations

import click

from squeal.errors import InputError


@click.group()
@click.version_option(package_name="squeal")
def cli() -> None:
    """squeal: railway curve-squeal prediction."""


def main() -> None:
    try:
        cli(standalone_mode=True)
    except InputError as e:  # one line, no traceback, non-zero exit
        click.echo(f"error: {e}", err=True)
        raise SystemExit(2) from None
