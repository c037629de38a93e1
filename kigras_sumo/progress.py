"""Progress bars of the command line: tqdm's, redrawn every 0.1 s on a terminal; where
stderr is not one (a log file under ``nohup``, CI) one update every
``LOG_INTERVAL_S`` instead — a freeway hour wrote ~280 kB of redraws to its log before."""

from __future__ import annotations

import sys

LOG_INTERVAL_S = 30.0  # seconds between updates written to a log file


def progress_bar(**kwargs):
    """``tqdm(**kwargs)`` on stderr, with ``mininterval`` = LOG_INTERVAL_S where stderr
    is not a terminal (unless ``kwargs`` set it)."""
    from tqdm import tqdm

    if not sys.stderr.isatty():
        kwargs.setdefault("mininterval", LOG_INTERVAL_S)
    return tqdm(**kwargs)
