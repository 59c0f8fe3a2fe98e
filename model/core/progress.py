"""Progress of a scan on standard error (logging): after each scene, "scene k of N", what it
was, how long it took and the time the rest will take at the mean pace so far."""

from __future__ import annotations

import logging
import time


class Progress:
    """``done(text)`` after each of ``total`` scenes of ``what`` logs one line to ``log``."""

    def __init__(self, what: str, total: int, log: logging.Logger):
        self.what, self.total, self.log = what, total, log
        self.count = 0
        self.start = self.last = time.perf_counter()

    def done(self, text: str = "") -> None:
        now = time.perf_counter()
        self.count += 1
        left = (now - self.start) / self.count * (self.total - self.count)
        self.log.info("%s: scene %d of %d%s in %.1f s; %s", self.what, self.count, self.total,
                      f" ({text})" if text else "", now - self.last,
                      f"about {left:.0f} s left" if self.count < self.total else "done")
        self.last = now
