"""Options shared by the probing tools: ``--set FIELD=VALUE`` for GuardConfig and
TakeoverConfig fields (``tools/trace_releases.py``, ``tools/probe_discharge.py``)."""

from __future__ import annotations

import ast


def set_value(text: str):
    """A --set value: a Python literal (3.0, True, (1, 2)), else the string itself."""
    try:
        return ast.literal_eval(text)
    except (ValueError, SyntaxError):
        return text


def set_options(pairs: list[str]) -> dict:
    """``["lane_end_s=0", "keep_up_accel=1.0"]`` → {"lane_end_s": 0, "keep_up_accel": 1.0};
    a pair without ``=`` is an error naming it."""
    options = {}
    for pair in pairs:
        if "=" not in pair:
            raise SystemExit(f"--set {pair!r}: expected FIELD=VALUE")
        key, value = pair.split("=", 1)
        options[key] = set_value(value)
    return options
