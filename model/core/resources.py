"""Memory estimated before it is taken: a solve whose grid would not fit in the memory this
machine has available is refused up front (a `ParameterError`, exit 2, naming the grid and the
estimate), not after minutes of work in a MemoryError traceback or the system's OOM killer.

The estimates are the peak memory of one solve, from the grid sizes, in bytes: the dominant
arrays of each solver counted, their constants measured (the peak resident set of single
solves on the small configuration's scenes, one BLAS thread, over each direction refined
alone; `tests/test_resources.py` holds every estimate above a measured peak and within a
factor of it):

- membrane (`model.membrane.solver`), N = 2 n₁' n₂ unknowns (n₁' = (n₁ + 1)/2 on the
  symmetric half), plus 24 MiB whatever the grid: second-order differences, sparse LU fill
  ≈ 700 N log₂ N (measured 440–560 N log₂ N on 65×33 … 513×257); fourth order, 250 N^1.5
  (measured 180–185); Chebyshev collocation, seven dense N × N float64 arrays (the Jacobian,
  its LU, the symmetric rows: measured 5.2–6.2); the estimate 1.3–3.0 times the measured
  peak on these grids;
- foundation (`model.foundation.reduction`), grid (N_x, N_θ, N_r), ω̄ of n_x' × n_θ' nodes
  (n_x' = n_x_contact + 1, n_θ' = n_theta_contact + 1), n_s loads per θ-node (3 n_x', or
  about half with the x-symmetric solve), N_θ/2 + 1 θ-modes: the θ-grid's dense N_θ × N_θ
  eigenvectors (complex, six arrays), the synthesis weights n_θ'² × modes (complex, and
  their real stack), the mode responses, the synthesis Y (n_θ'² × 12 n_x' × n_s), the
  reduced map Z (12 n_x' n_θ' × n_s n_θ') and the dense Newton matrix with its copy and LU
  (3 (n_s n_θ')²), and the sparse LU of the (x, r) mode systems, ≈ 150 n_x''^1.5 N_r²
  (n_x'' the x-nodes solved; measured 80–110); the sum × 1.25 plus 24 MiB (the estimate
  1.25–3.1 times the measured peak over N_θ = 33 … 1025, N_r = 9 … 1600, N_x = 9 … 129);
- the bootstrap of ``infer`` (`model.experiment.inference`): resamples × repeats indices and
  their values, 24 bytes each.

A grid fits when its estimate is at most `MARGIN` of the memory available now (psutil's
``available``, and the cgroup's limit less its use where one is set), so that the rest of the
process, the other jobs of a workflow and the system keep the remainder."""

from __future__ import annotations

import math
from pathlib import Path

import psutil

from model.core.errors import ParameterError

MARGIN = 0.8  # a solve may take at most this fraction of the memory available
GiB = 2.0**30
OVERHEAD = 24 * 2.0**20  # what a solve takes whatever its grid (grids, operators, caches)
FOUNDATION_SAFETY = 1.25  # the foundation's count of its arrays, rounded up (measured below)


def available() -> int:
    """Bytes of memory available to this process now: psutil's ``available``, capped by the
    cgroup (v2) limit less its current use where a limit is set."""
    free = psutil.virtual_memory().available
    limit, used = Path("/sys/fs/cgroup/memory.max"), Path("/sys/fs/cgroup/memory.current")
    try:
        text = limit.read_text().strip()
        if text != "max":
            free = min(free, int(text) - int(used.read_text()))
    except (OSError, ValueError):
        pass
    return max(int(free), 0)


def require(what: str, estimate: float, hint: str = "") -> float:
    """``estimate`` (bytes) if it is at most `MARGIN` of the `available` memory, else a
    ParameterError naming ``what`` (the grid), the estimate and what is available."""
    free = available()
    if estimate > MARGIN * free:
        raise ParameterError(f"{what}: needs about {size(estimate)} of memory, more than "
                             f"{MARGIN:.0%} of the {size(free)} available"
                             + (f"; {hint}" if hint else ""))  # fmt: skip
    return estimate


def size(nbytes: float) -> str:
    """``nbytes`` in MiB, GiB or TiB, two significant figures."""
    for unit, scale in (("TiB", 2.0**40), ("GiB", GiB), ("MiB", 2.0**20)):
        if nbytes >= scale or unit == "MiB":
            value = nbytes / scale
            return f"{value:.2g} {unit}" if value < 100 else f"{value:,.0f} {unit}"
    raise AssertionError  # pragma: no cover


def membrane_bytes(n1: int, n2: int, accuracy, symmetric: bool) -> float:
    """Peak bytes of one 2-D membrane solve on the n₁ × n₂ grid (module docstring)."""
    n = 2 * ((int(n1) + 1) // 2 if symmetric else int(n1)) * int(n2)
    if accuracy == "spectral":
        return OVERHEAD + 7 * 8.0 * n * n
    if int(accuracy) == 4:
        return OVERHEAD + 250.0 * n**1.5
    return OVERHEAD + 700.0 * n * math.log2(max(n, 2))


def foundation_bytes(shape: tuple[int, int, int], n_x_contact: int, n_theta_contact: int,
                     symmetric: bool) -> float:
    """Peak bytes of one foundation solve on the grid ``shape`` = (N_x, N_θ, N_r) with the
    contact region's ``n_x_contact`` × ``n_theta_contact`` intervals (module docstring)."""
    n_x, n_theta, n_r = (int(v) for v in shape)
    x_omega, t_omega = int(n_x_contact) + 1, int(n_theta_contact) + 1
    x_solved = x_omega // 2 + 1 if symmetric else x_omega
    loads = 3 * x_solved if symmetric else 3 * x_omega
    modes = n_theta // 2 + 1
    rows = loads * t_omega
    theta = 6 * 16.0 * n_theta**2
    weights = 32.0 * t_omega**2 * modes
    responses = 32.0 * modes * (12 * x_solved + 3 * (n_x // 2 + 1)) * loads
    synthesis = 8.0 * t_omega**2 * 12 * x_solved * loads
    reduced = 8.0 * 12 * x_omega * t_omega * rows + 3 * 8.0 * rows**2
    mode_lu = 150.0 * (n_x // 2 + 1 if symmetric else n_x) ** 1.5 * n_r**2
    arrays = theta + weights + responses + synthesis + reduced + mode_lu
    return OVERHEAD + FOUNDATION_SAFETY * arrays


def bootstrap_bytes(resamples: int, repeats: int) -> float:
    """Peak bytes of the bootstrap: the resampled indices and their values."""
    return 24.0 * int(resamples) * int(repeats)


def require_membrane(numerics) -> float:
    """`require` for a membrane solve with ``numerics`` (`model.membrane.scene.Numerics`)."""
    n1, n2, accuracy = int(numerics.n1), int(numerics.n2), numerics.accuracy
    return require(f"membrane grid {n1} x {n2} (accuracy {accuracy})",
                   membrane_bytes(n1, n2, accuracy, numerics.symmetric),
                   "use fewer nodes (membrane.numerics.grids)")  # fmt: skip


def require_foundation(shape: tuple[int, int, int], numerics) -> float:
    """`require` for a foundation solve on ``shape`` with ``numerics``
    (`model.foundation.scene.Numerics`)."""
    return require(f"foundation grid {' x '.join(map(str, shape))} (n_x_contact "
                   f"{numerics.n_x_contact}, n_theta_contact {numerics.n_theta_contact}, "
                   f"n_r {shape[2]})", foundation_bytes(shape, numerics.n_x_contact,
                   numerics.n_theta_contact, numerics.x_symmetric),
                   "use fewer nodes (foundation.numerics)")  # fmt: skip
