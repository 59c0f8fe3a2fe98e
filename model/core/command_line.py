"""The argument parser of every command line of the project (``python -m model``, the figure
scripts, the site's tools, the benchmarks): a usage error is one line naming the argument,
with exit status 2, like every other refused input (`model.core.errors`); ``--help`` still
prints the usage in full."""

import argparse


class Parser(argparse.ArgumentParser):
    """`argparse.ArgumentParser` whose errors are one line (``PROG: error: MESSAGE``)."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message}\n")
