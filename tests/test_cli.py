import json
import subprocess
import sys

import pytest

from spine_mj.cli import main


def run_cli(*args):
    return subprocess.run(
        [sys.executable, "-m", "spine_mj.cli", *args], capture_output=True, text=True, timeout=300
    )


@pytest.mark.parametrize(
    ("args", "field"),
    [
        (["rom", "--region", "thoracic"], "region"),
        (["rom", "--mode", "twist"], "mode"),
        (["rom", "--moment", "-2"], "moment_Nm"),
        (["simulate", "--duration", "nan"], "--duration"),
        (["simulate", "--duration", "-1"], "duration_s"),
        (["simulate", "--moment", "abc"], "--moment"),
        (["info", "--region", "sacral"], "region"),
        (["frobnicate"], "invalid choice"),
        (["view", "/nonexistent/folder"], "no recording"),
        (["simulate", "--fe-disc", "C5-C6", "--fe-backend", "mumps"], "backend"),
        (["fsu", "--fe-disc", "--fe-backend", "mumps"], "backend"),
        (["simulate", "--fe-set", "annulus.c10_MPa=1"], "--fe-set: applies with --fe-disc"),
        (["rom", "--fe-disc", "C5-C6", "--fe-set", "annulus.c10_MPa=1"], "has no effect here"),
        (["fsu", "--fe-set", "annulus.cervical_c10_MPa=1"], "--fe-set: applies with --fe-disc"),
        (["fsu", "--fe-disc", "--fe-set", "annulus.c10=1"], "no entry 'c10'"),
    ],
)
def test_bad_input_exits_2_with_one_line(args, field):
    proc = run_cli(*args)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and field in lines[0], proc.stderr
    assert "Traceback" not in proc.stderr


def test_info_reports_counts(capsys):
    assert main(["info", "--region", "cervical", "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["bodies"]["count"] == 9 and info["discs"]["count"] == 8
    assert info["dofs"] == 48
    assert "C5_C6_sup" in info["sites"]["names"] and "C5_C6_inf" in info["sites"]["names"]


def test_rom_json_shape(capsys):
    assert (
        main(
            [
                "rom",
                "--region",
                "lumbar",
                "--mode",
                "lateral-bending",
                "--moment",
                "4",
                "--json",
                "--tolerance",
                "1",
            ]
        )
        == 0
    )
    out = json.loads(capsys.readouterr().out)
    assert out["region"] == "lumbar" and out["mode"] == "lateral-bending"
    assert out["moment_Nm"] == 4.0
    assert list(out["levels"]) == ["L1-L2", "L2-L3", "L3-L4", "L4-L5", "L5-S1"]
    assert all(v > 0 for v in out["levels"].values())


def test_simulate_writes_summary_timeseries_and_recording(tmp_path, capsys):
    out = tmp_path / "run"
    code = main(
        [
            "simulate",
            "--region",
            "lumbar",
            "--mode",
            "flexion",
            "--moment",
            "4",
            "--duration",
            "0.05",
            "--out",
            str(out),
            "--quiet",
        ]
    )
    assert code == 0
    printed = capsys.readouterr().out
    assert "L4-L5" in printed and "summary.json" in printed
    summary = json.loads((out / "summary.json").read_text())
    assert summary["mode"] == "flexion" and summary["steps"] == 500
    assert (out / "timeseries.csv").read_text().startswith("time_s,L1-L2_rx_deg")
    assert (out / "run.rrd").stat().st_size > 10_000


def test_simulate_records_the_fe_constants_it_changed(tmp_path, capsys):
    out = tmp_path / "run"
    argv = ["simulate", "--region", "lumbar", "--fe-disc", "L4-L5", "--duration", "0.004"]
    argv += ["--no-ligaments", "--no-contacts", "--quiet", "--out", str(out)]
    assert main([*argv, "--fe-set", "annulus.c10_MPa=0.35"]) == 0
    capsys.readouterr()
    changed = json.loads((out / "summary.json").read_text())
    assert changed["fe_materials_set"] == {"annulus.c10_MPa": 0.35}
    assert main(argv) == 0
    packaged = json.loads((out / "summary.json").read_text())
    assert "fe_materials_set" not in packaged
    stress = [s["fe_discs"]["L4-L5"]["peak_von_mises_MPa"] for s in (changed, packaged)]
    assert stress[0] != pytest.approx(stress[1], rel=1e-6)


def test_view_without_display_explains(tmp_path, capsys, monkeypatch):
    (tmp_path / "run.rrd").write_bytes(b"x")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert main(["view", str(tmp_path)]) == 0
    assert "rerun" in capsys.readouterr().out
