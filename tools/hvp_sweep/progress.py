"""The sweep's progress: a bar redrawn in place on a terminal, a line a point when piped."""

import sys
import time

from .table import cell


class Progress:
    def __init__(self, total, reused, stream=sys.stderr):
        self.total, self.done, self.failed = total, reused, 0
        self.reused = reused
        self.stream = stream
        self.tty = stream.isatty()
        self.start = time.monotonic()
        if self.tty:
            self._draw()

    def point_done(self, point, row):
        self.done += 1
        if row["status"] != "ok":
            self.failed += 1
        if self.tty:
            self._draw()
        else:
            what = row["status"] + (f": {row['error']}" if row["status"] != "ok" else "")
            settings = " ".join(f"{n}={cell(v)}" for n, v in point.values.items())
            print(f"hvp-sweep: {self.done}/{self.total} {point.id} {point.pair[0]} {settings}: {what}",
                  file=self.stream, flush=True)

    def _draw(self):
        width = 30
        filled = width * self.done // max(self.total, 1)
        secs = int(time.monotonic() - self.start)
        self.stream.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total} points"
                          f" ({self.reused} reused, {self.failed} failed) {secs // 60}:{secs % 60:02d}")
        self.stream.flush()

    def close(self):
        if self.tty:
            self.stream.write("\n")
            self.stream.flush()
