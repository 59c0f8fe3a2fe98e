"""The command-line arguments the benchmarks share, checked before any timing starts: a count
(`at_least`), the configuration (`config`: `model.core.config.load` and the sections the
benchmark reads) and an output path (`out`: `model.core.files.writable`). Bad input exits 2
with one line naming the argument."""

from __future__ import annotations

import argparse

from model.core import config as configuration
from model.core.errors import ParameterError
from model.core.files import writable


def at_least(least: int):
    """An argparse type: an integer ≥ ``least`` (a repeat count, a number of cores)."""

    def count(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
        if value < least:
            raise argparse.ArgumentTypeError(f"{value} must be at least {least}")
        return value

    return count


def refuse(parser: argparse.ArgumentParser, err: ParameterError):
    """Exit 2 with one line: the benchmark's name and ``err``."""
    parser.exit(2, f"{parser.prog}: error: {err}\n")


def config(parser: argparse.ArgumentParser, path: str, *sections: str) -> dict:
    """The validated configuration at ``path`` holding ``sections`` (else exit 2)."""
    try:
        cfg = configuration.load(path)
        for section in sections:
            configuration.entry(cfg, section)
    except ParameterError as err:
        refuse(parser, err)
    return cfg


def out(parser: argparse.ArgumentParser, path, flag: str = "--out"):
    """``path`` if a file can be written there (else exit 2); None stays None."""
    if path is None:
        return None
    try:
        return writable(path, flag)
    except ParameterError as err:
        refuse(parser, err)
