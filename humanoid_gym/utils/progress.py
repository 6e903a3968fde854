"""A progress line for long loops that print nothing else (play's video on a CPU: seconds a frame)."""

from __future__ import annotations

import sys
import time


def duration(seconds: float) -> str:
    """`42s`, `3m05s`, `1h02m`."""
    s = max(int(round(seconds)), 0)
    if s < 60:
        return f"{s}s"
    if s < 3600:
        return f"{s // 60}m{s % 60:02d}s"
    return f"{s // 3600}h{s % 3600 // 60:02d}m"


class Progress:
    """`update(done)` reports `label: done/total, time per item, ETA` at most every `every_s` seconds,
    and at once for the first item (which shows what one costs), or, with `quiet_s`, not before that
    many seconds have passed (a loop that is quick says nothing); `finish()` reports the last count
    (of a loop that reported at all, with `quiet_s`).

    On a terminal the report rewrites one line in place; anywhere else (a log file, a pipe, a CI
    log) each report is a plain line of its own, with no control characters.
    """

    def __init__(self, total: int, label: str, unit: str = "frames", every_s: float = 5.0, stream=None,
                 clock=time.monotonic, quiet_s: float | None = None) -> None:
        self.total, self.label, self.unit, self.every_s, self.quiet_s = total, label, unit, every_s, quiet_s
        self.stream = stream if stream is not None else sys.stdout
        self.clock = clock
        self.start = clock()
        self._last = None  # time of the last report
        self._inline = bool(getattr(self.stream, "isatty", lambda: False)())
        self._width = 0

    def line(self, done: int) -> str:
        elapsed = self.clock() - self.start
        text = f"{self.label}: {done}/{self.total} {self.unit}"
        if done > 0:
            per = elapsed / done
            text += f", {per:.2f} s each" if per < 60 else f", {duration(per)} each"
            if done < self.total:
                text += f", ETA {duration(per * (self.total - done))}"
            else:
                text += f", {duration(elapsed)} in all"
        return text

    def update(self, done: int) -> None:
        now = self.clock()
        if self._last is None and self.quiet_s is not None and now - self.start < self.quiet_s:
            return
        if self._last is not None and now - self._last < self.every_s:
            return
        self._last = now
        self._write(self.line(done))

    def finish(self, done: int | None = None) -> None:
        """The final count (`total` unless given), ending the in-place line."""
        if self.quiet_s is not None and self._last is None:
            return
        self._last = self.clock()
        self._write(self.line(self.total if done is None else done))
        self.end_line()

    def end_line(self) -> None:
        """End the in-place line (if any) without a report, so that other output starts clean."""
        if self._inline and self._last is not None:
            self.stream.write("\n")
            self.stream.flush()
        self._inline = False

    def _write(self, text: str) -> None:
        if self._inline:
            self.stream.write("\r" + text.ljust(self._width))
            self._width = len(text)
        else:
            self.stream.write(text + "\n")
        self.stream.flush()
