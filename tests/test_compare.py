"""kigras-sumo compare end to end on the shipped intersection scenario (real libsumo)."""

import json

import torch

from kigras_sumo.model import KigrasModel, ModelConfig
from kigras_sumo.sumo.compare import ssm_summary


def test_compare_runs_every_driver_end_to_end(tmp_path):
    from kigras_sumo.cli import main
    from kigras_sumo.train import export_model

    torch.manual_seed(0)
    tiny = KigrasModel(ModelConfig(d_model=16, heads=2, fusion_layers=1, temporal_layers=1,
                                   max_steps=6))
    export_model(tmp_path / "m.pt", tiny, {})
    out = tmp_path / "cmp"
    assert main(["compare", "intersection", "--seeds", "1", "--end", "40", "--workers", "2",
                 "--model", str(tmp_path / "m.pt"), "--out", str(out)]) == 0
    runs = json.loads((out / "results.json").read_text())["runs"]
    drivers = ["kigras", "kigras_guard", "krauss", "idm", "eidm"]
    assert [r["driver"] for r in runs] == drivers
    for r in runs:
        assert "error" not in r and r["simulated_s"] >= 39.9
        assert sum(r["histograms"]["speed"]) > 100 and (out / f"{r['driver']}_s0/ssm.xml").exists()
    assert runs[0]["kigras"]["driven"] > 0 and runs[1]["kigras"]["guarded"] >= 0
    assert runs[2]["kigras"] is None
    report = (out / "report.md").read_text()
    assert all(f"| {d} |" in report for d in drivers)
    assert (out / "distributions.png").stat().st_size > 0


def test_ssm_conflicts_are_counted_by_threshold(tmp_path):
    f = tmp_path / "ssm.xml"
    f.write_text('<SSMLog><conflict><minTTC time="1" value="1.2"/><maxDRAC value="4.0"/>'
                 '<PET value="NA"/></conflict><conflict><minTTC value="2.5"/>'
                 '<maxDRAC value="1.0"/><PET value="0.5"/></conflict></SSMLog>')
    assert ssm_summary(f) == {"conflicts": 2, "ttc_below_1_5s": 1, "drac_above_3_4": 1,
                              "pet_below_1s": 1}
