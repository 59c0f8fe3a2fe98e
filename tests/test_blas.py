"""The BLAS kernels: scripts/setup-env selects OpenBLAS's AVX-512 (SkylakeX) kernels on a CPU
that has AVX-512 and leaves the choice to OpenBLAS elsewhere or when it is set; the kernels in
use are named (model.core.blas), for the benchmark rows and the site's provenance line."""

import subprocess
import sys
from pathlib import Path

import pytest

from model.core import blas

ROOT = Path(__file__).parents[1]
AVX2 = "flags\t\t: fpu sse4_2 avx avx2 fma"
AVX512 = AVX2 + " avx512f avx512dq avx512cd avx512bw avx512vl"


def coretype(tmp_path: Path, flags: str, preset: str | None = None) -> str:
    cpuinfo = tmp_path / "cpuinfo"
    cpuinfo.write_text(f"processor\t: 0\n{flags}\n")
    preset_line = f"export OPENBLAS_CORETYPE={preset}; " if preset else "unset OPENBLAS_CORETYPE; "
    done = subprocess.run(["bash", "-c", f"{preset_line}CPUINFO={cpuinfo} source "
                           "scripts/setup-env >/dev/null; echo \"${OPENBLAS_CORETYPE:-}\""],
                          cwd=ROOT, capture_output=True, text=True, check=True)  # fmt: skip
    return done.stdout.strip()


@pytest.mark.skipif(not (ROOT / ".venv").is_dir(), reason="no .venv: scripts/setup-env not run")
def test_setup_env_selects_the_avx512_kernels_where_the_cpu_has_them(tmp_path):
    assert coretype(tmp_path, AVX512) == "SkylakeX"
    assert coretype(tmp_path, AVX2) == ""
    assert coretype(tmp_path, AVX512.replace(" avx512bw", "")) == ""  # not all four
    assert coretype(tmp_path, AVX512, preset="Haswell") == "Haswell"


def test_the_kernels_in_use_are_named():
    if not Path("/proc/self/maps").exists():
        pytest.skip("not Linux: /proc/self/maps names the loaded libraries")
    name = blas.kernel()
    assert name and name != "unknown", name
    env_name = subprocess.run(
        [sys.executable, "-c", "from model.core import blas; print(blas.kernel())"],
        capture_output=True, text=True, check=True, cwd=ROOT,
        env={"OPENBLAS_CORETYPE": "Haswell", "PATH": "/usr/bin:/bin"}).stdout.strip()
    assert env_name == "Haswell"
    assert blas.machine().endswith(" CPUs")
