"""The argument parser of every command line of the project (``python -m model``, the figure
scripts, the site's tools, the benchmarks): a usage error, and an input refused by the code it
reaches (`ParameterError`, through `Parser.checked`), is one line naming the argument with exit
status 2, like every other refused input (`model.core.errors`); ``--help`` still prints the
usage in full."""

import argparse

from model.core.errors import ParameterError


class Parser(argparse.ArgumentParser):
    """`argparse.ArgumentParser` whose errors are one line (``PROG: error: MESSAGE``)."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message}\n")

    def checked(self, function, *args):
        """``function(*args)``, or exit 2 with one line if it refused its input."""
        try:
            return function(*args)
        except ParameterError as err:
            self.error(str(err))
