"""The command line's progress bars: a log file gets an update every LOG_INTERVAL_S."""

import io
import sys

from kigras_sumo.progress import LOG_INTERVAL_S, progress_bar


def test_a_log_file_gets_few_updates(monkeypatch):
    monkeypatch.setattr(sys, "stderr", io.StringIO())  # not a terminal
    with progress_bar(total=10) as bar:
        assert bar.mininterval == LOG_INTERVAL_S
        for _ in range(10):
            bar.update(1)
    assert sys.stderr.getvalue().count("\r") <= 3  # the start and the end, not ten redraws
    with progress_bar(total=10, mininterval=0.5) as bar:
        assert bar.mininterval == 0.5  # the caller's own interval is kept


def test_a_terminal_keeps_tqdms_redraws(monkeypatch):
    class Terminal(io.StringIO):
        def isatty(self):
            return True

    monkeypatch.setattr(sys, "stderr", Terminal())
    with progress_bar(total=10) as bar:
        assert bar.mininterval == 0.1
