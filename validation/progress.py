"""The progress line of the validation scripts, as the C++ commands print theirs
(src/yieldscale/campaign/progress.hpp): on a terminal one line rewritten in place ('\\r', at most
4 times a second); otherwise (a file, a pipe, a batch log) whole newline-terminated lines, never a
'\\r': the first at once, then at most one every 30 s (YS_PROGRESS_EVERY_S overrides it) or when
the fraction done has passed another 5 %, and the last.

    p = Progress(total, "robustness")
    p.tick(f"({setting})")   # one trial done
    p.finish()
"""
import math
import os
import sys
import time


def _every_s():
    try:
        v = float(os.environ.get("YS_PROGRESS_EVERY_S", "30"))
        return v if v >= 0 and math.isfinite(v) else 30.0
    except ValueError:
        return 30.0


class Progress:
    def __init__(self, total, label="", stream=sys.stderr, tty=None):
        self.total, self.label, self.stream = total, label, stream
        self.tty = stream.isatty() if tty is None else tty
        self.every = _every_s()
        self.done, self.t0, self.last, self.last_step, self.open = 0, time.time(), None, -1, False

    def line(self, extra=""):
        el = time.time() - self.t0
        rate = 60 * self.done / el if el > 0 else 0.0
        left = el / self.done * (self.total - self.done) if self.done else float("nan")
        head = f"{self.label}: " if self.label else ""
        return (f"{head}{self.done}/{self.total} trials{(' ' + extra) if extra else ''}, "
                f"{rate:.1f}/min, {left:.0f} s left")

    def tick(self, extra="", n=1):
        self.done += n
        now = time.time()
        step = math.floor(20 * self.done / self.total) if self.total else 0
        final = self.done >= self.total
        if self.tty:
            due = self.last is None or now - self.last >= 0.25 or final
        else:
            due = self.last is None or now - self.last >= self.every or step > self.last_step or final
        if not due:
            return
        self.last, self.last_step = now, step
        if self.tty:
            print("\r" + self.line(extra).ljust(100), end="", file=self.stream, flush=True)
            self.open = True
        else:
            print(self.line(extra), file=self.stream, flush=True)

    def finish(self):
        if self.tty and self.open:
            print(file=self.stream, flush=True)
            self.open = False
