"""What each page states about the results it shows: the commit of the code that made them,
the hash of the configuration, the date of the newest results file the page reads, and the
BLAS kernels of the environment that built it (`model.core.blas`; the workflow's jobs run in
the same one)."""

import datetime
import hashlib
import json
import subprocess
from pathlib import Path

from model.core.blas import kernel as blas_kernel  # noqa: F401 (a provenance of the pages)

ROOT = Path(__file__).resolve().parents[1]


def config_hash(config: dict) -> str:
    """The first 12 hex digits of the SHA-256 of the configuration as canonical JSON."""
    text = json.dumps(config, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:12]


def commit(root: Path = ROOT) -> str:
    """The checked-out commit, marked when tracked files differ from it ("unknown" outside a
    git checkout)."""

    def git(*args):
        return subprocess.run(["git", *args], cwd=root, capture_output=True, text=True)

    head = git("rev-parse", "--short=12", "HEAD")
    if head.returncode != 0:
        return "unknown (not a git checkout)"
    dirty = git("status", "--porcelain", "--untracked-files=no").stdout.strip()
    return head.stdout.strip() + (" with uncommitted changes" if dirty else "")


def newest(paths: list[Path]) -> str:
    """The modification time of the newest existing file (or directory) among ``paths``, in
    UTC to the minute."""
    times = [p.stat().st_mtime for p in paths if p.exists()]
    if not times:
        return "unknown"
    stamp = datetime.datetime.fromtimestamp(max(times), datetime.UTC)
    return stamp.strftime("%Y-%m-%d %H:%M UTC")
