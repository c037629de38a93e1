"""Another commit's ``kigras_sumo`` importable beside this tree's, for timings paired in one
process (``paired_rounds.py --pair against --rev REV``): on this shared machine the speed
drifts by up to 2× within minutes, so two processes run one after the other compare the
host's moods as much as the code.

    from other_tree import package_at, converted
    old = package_at("a183251")          # → "kigras_at_a183251", on sys.path
    J = importlib.import_module(old + ".joint_guard")
    J.first_look(converted(ts, old), ...)  # this tree's dataclasses rebuilt as the other's
"""

from __future__ import annotations

import atexit
import dataclasses
import importlib
import io
import re
import shutil
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
_MADE: dict[str, str] = {}  # rev → package name


def package_at(rev: str, root: Path = ROOT) -> str:
    """The name under which the package as of commit ``rev`` is importable (its files from
    ``git archive``, its imports renamed, in a temporary folder put on ``sys.path`` and
    removed when the process ends)."""
    if rev in _MADE:
        return _MADE[rev]
    sha = subprocess.run(["git", "-C", str(root), "rev-parse", "--short", rev], check=True,
                         capture_output=True, text=True).stdout.strip()
    name = f"kigras_at_{sha}"
    folder = Path(tempfile.mkdtemp(prefix="kigras_at_"))
    atexit.register(shutil.rmtree, folder, True)  # gone when this process ends
    tar = subprocess.run(["git", "-C", str(root), "archive", sha, "kigras_sumo"], check=True,
                         capture_output=True).stdout
    with tarfile.open(fileobj=io.BytesIO(tar)) as t:
        t.extractall(folder, filter="data")
    (folder / "kigras_sumo").rename(folder / name)
    for path in (folder / name).rglob("*.py"):
        path.write_text(re.sub(r"\bkigras_sumo\b", name, path.read_text()))
    sys.path.insert(0, str(folder))
    importlib.invalidate_caches()
    _MADE[rev] = name
    return name


def converted(obj, package: str):
    """``obj``, a dataclass instance of this tree's package, as the same class of
    ``package`` (its fields as they are; None and non-dataclasses unchanged)."""
    if obj is None or not dataclasses.is_dataclass(obj):
        return obj
    module = importlib.import_module(type(obj).__module__.replace("kigras_sumo", package, 1))
    cls = getattr(module, type(obj).__name__)
    return cls(**{f.name: getattr(obj, f.name) for f in dataclasses.fields(obj)})
