"""Atomic writes: all or nothing, and the file as readable as any other the process makes."""

import os

import pytest

from kigras_sumo.atomic import _umask, atomic_write


def test_a_write_is_whole_with_the_usual_permissions_and_a_failed_one_leaves_the_old(tmp_path):
    path = tmp_path / "summary.json"
    with atomic_write(path, "w") as f:
        f.write("old")
    assert path.read_text() == "old"
    assert path.stat().st_mode & 0o777 == 0o666 & ~_umask()  # not mkstemp's 0600
    with pytest.raises(RuntimeError), atomic_write(path, "w") as f:
        f.write("half")
        raise RuntimeError("interrupted")
    assert path.read_text() == "old" and os.listdir(tmp_path) == ["summary.json"]
