"""The machine a number was timed on and the BLAS kernels it ran: OpenBLAS picks its kernels
for the CPU at load time (``OPENBLAS_CORETYPE`` overrides the choice; `scripts/setup-env`
selects SkylakeX on a CPU with AVX-512, where scipy-openblas would pick its AVX2 Haswell
kernels). Recorded in every benchmark row and on the site's pages."""

from __future__ import annotations

import ctypes
import functools
import os
from pathlib import Path

CORE_NAME = ("scipy_openblas_get_corename64_", "scipy_openblas_get_corename",
             "openblas_get_corename64_", "openblas_get_corename")  # fmt: skip


def _loaded_openblas() -> list[str]:
    """The OpenBLAS libraries mapped into this process (Linux: /proc/self/maps)."""
    try:
        lines = Path("/proc/self/maps").read_text().splitlines()
    except OSError:
        return []
    paths = {line.split()[-1] for line in lines if "openblas" in line.lower()}
    return sorted(p for p in paths if p.startswith("/"))


@functools.cache
def kernel() -> str:
    """The kernel set of the OpenBLAS that NumPy and SciPy load (e.g. "Haswell",
    "SkylakeX"; both named if they differ), or "unknown" (another BLAS, or not Linux)."""
    import numpy  # noqa: F401  (each loads its own OpenBLAS)
    import scipy.linalg  # noqa: F401

    names = []
    for path in _loaded_openblas():
        lib = ctypes.CDLL(path)
        for symbol in CORE_NAME:
            function = getattr(lib, symbol, None)
            if function is not None:
                function.restype = ctypes.c_char_p
                names.append(function().decode())
                break
    return "/".join(dict.fromkeys(names)) or "unknown"


@functools.cache
def machine() -> str:
    """The CPU model and the number of CPUs, e.g. "AMD EPYC, 2 CPUs"."""
    model = "unknown CPU"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} CPUs"
