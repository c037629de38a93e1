"""tools/ablation_table.py: the ladder's table over rungs and seeds."""

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
from ablation_table import collect, main, table  # noqa: E402


def _summary(root: Path, rung: str, seed: int, ce: float) -> None:
    run = root / rung / f"seed{seed}" / "run"
    run.mkdir(parents=True)
    val = {"val_ce": ce, "val_ce/Lanker": ce - 1, "val_ce/Peach": ce + 1, "val_ce/US101": ce}
    run.joinpath("summary.json").write_text(json.dumps({"steps": 100 + seed,
                                                        "seconds": 60.0, "val": val}))


def test_rungs_are_averaged_over_their_seeds_and_the_range_shown(tmp_path):
    _summary(tmp_path, "base", 0, 4.0)
    _summary(tmp_path, "base", 1, 4.2)
    _summary(tmp_path, "u_embedding", 0, 3.5)
    rows = collect(tmp_path)
    assert set(rows) == {"base", "u_embedding"}
    assert abs(rows["base"]["mean"]["val_ce"] - 4.1) < 1e-12
    text = table(rows)
    assert "| base | 2 | 100/101 | 3.100 (3.000–3.200) |" in text
    assert "| + U-embedding (the full model) | 1 | 100 | 2.500 | 4.500 | 3.500 | 3.500 | 1.786 |" \
        in text
    assert "temporal" not in text  # a rung without runs has no row


def test_the_json_is_written_and_an_empty_folder_is_an_error(tmp_path, capsys):
    assert main([str(tmp_path)]) == 1
    assert "no <rung>/seed<N>/run/summary.json" in capsys.readouterr().err
    _summary(tmp_path, "temporal", 0, 3.9)
    assert main([str(tmp_path)]) == 0
    data = json.loads((tmp_path / "ablation.json").read_text())
    assert data["temporal"]["seeds"]["0"]["val_ce"] == 3.9
    assert not (tmp_path / "ablation.json.tmp").exists()
