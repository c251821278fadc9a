"""progress=True: a progress line written with Python's sys.stderr (so that a notebook, whose stderr
is not the process's, shows it), redrawn at most twice a second and ended by a line break."""

import contextlib
import sys
import time


def _clock(seconds):
    seconds = int(seconds)
    return f"{seconds // 3600}:{seconds // 60 % 60:02d}:{seconds % 60:02d}" if seconds >= 3600 else \
        f"{seconds // 60}:{seconds % 60:02d}"


class ProgressLine:
    """A callable for the jobs' progress: (done, total) or (phase, done, total).

    Counts are shown as "done/total (percent)  ETA m:ss"; a DEM bed's simulated seconds as
    "sim time done s (limit total s)". `stream` defaults to sys.stderr at call time.
    """

    def __init__(self, label, stream=None, every_s=0.5):
        self.label = label
        self.stream = stream
        self.every_s = every_s
        self._start = time.monotonic()
        self._last = -1.0
        self._phase = None
        self._text = ""

    def __call__(self, *args):
        phase, done, total = (None, *args) if len(args) == 2 else args
        if phase != self._phase:
            self.finish()
            self._phase, self._start = phase, time.monotonic()
        now = time.monotonic()
        if now - self._last < self.every_s and done < total:
            return
        self._last = now
        self._draw(self._line(phase, done, total))

    def _line(self, phase, done, total):
        name = self.label if phase is None or phase == "cases" else phase
        elapsed = time.monotonic() - self._start
        if phase is not None and phase != "cases":
            return f"{name}  sim time {done:.4g} s (limit {total:.4g} s)  elapsed {_clock(elapsed)}"
        if total <= 0:
            return f"{name}  {done:g}"
        line = f"{name}  {done:g}/{total:g} ({100.0 * done / total:.1f}%)"
        if 0 < done < total:
            line += f"  ETA {_clock(elapsed * (total - done) / done)}"
        return line

    def _draw(self, text):
        stream = self.stream or sys.stderr
        pad = " " * max(0, len(self._text) - len(text))
        stream.write("\r" + text + pad)
        stream.flush()
        self._text = text

    def finish(self):
        """End the current line (called when a phase changes and when the job returns)."""
        if self._text:
            stream = self.stream or sys.stderr
            stream.write("\n")
            stream.flush()
            self._text = ""


@contextlib.contextmanager
def progress_reporting(progress, label):
    """Yields the callable for a job's `progress` argument; with progress=True a ProgressLine, ended
    when the job returns or raises (the job reports its final state before it returns)."""
    callback, line = progress_callback(progress, label)
    try:
        yield callback
    finally:
        if line:
            line.finish()


def progress_callback(progress, label):
    """(callable or None, ProgressLine or None) for a job's `progress` argument."""
    if progress is True:
        line = ProgressLine(label)
        return line, line
    return (progress if callable(progress) else None), None
