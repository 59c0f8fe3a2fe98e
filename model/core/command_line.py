"""The argument parser of every command line of the project (``python -m model``, the figure
scripts, the site's tools, the benchmarks): a usage error, and an input refused by the code it
reaches (`ParameterError`, through `Parser.checked`), is one line naming the argument with exit
status 2, like every other refused input (`model.core.errors`); ``--help`` still prints the
usage in full."""

import argparse
import re

from model.core.errors import ParameterError

# an argument starting with a minus and a digit is a value, never an option: "--curvature
# -20cm" and "--curvature -1e-3" as "--curvature=-20cm" (argparse took only -20 and -.5 as
# numbers before Python 3.13; no option of the project starts with a digit)
NEGATIVE_VALUE = re.compile(r"^-\.?\d")


class Parser(argparse.ArgumentParser):
    """`argparse.ArgumentParser` whose errors are one line (``PROG: error: MESSAGE``), and
    that reads an argument starting with a minus and a digit as a value (`NEGATIVE_VALUE`)."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = NEGATIVE_VALUE

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message}\n")

    def checked(self, function, *args):
        """``function(*args)``, or exit 2 with one line if it refused its input."""
        try:
            return function(*args)
        except ParameterError as err:
            self.error(str(err))
