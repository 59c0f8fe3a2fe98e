"""The command-line arguments the benchmarks share, checked before any timing starts: a count
(`at_least`), the configuration (`config`: `model.core.config.load` and the sections the
benchmark reads) and an output path (`out`: `model.core.files.writable`). Bad input exits 2
with one line naming the argument (`model.core.command_line.Parser.checked`)."""

from __future__ import annotations

import argparse

from model.core import config as configuration
from model.core.command_line import Parser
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


def config(parser: Parser, path: str, *sections: str) -> dict:
    """The validated configuration at ``path`` holding ``sections`` (else exit 2)."""

    def load() -> dict:
        cfg = configuration.load(path)
        for section in sections:
            configuration.entry(cfg, section)
        return cfg

    return parser.checked(load)


def out(parser: Parser, path, flag: str = "--out"):
    """``path`` if a file can be written there (else exit 2); None stays None."""
    return None if path is None else parser.checked(writable, path, flag)
