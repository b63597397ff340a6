import json

import numpy as np
import pytest

from spine_mj.calibration import fit
from spine_mj.cli import main


def _one_scale(targets, values):
    return np.array([t.moment_Nm / values["disc_stiffness_scale"] for t in targets])


def test_table_weights_reach_the_fit_and_its_report(monkeypatch, capsys):
    seen = {}
    real = fit.calibrate

    def fake(*args, **kwargs):
        seen.update(kwargs)
        return real(*args, **{**kwargs, "model": _one_scale})

    monkeypatch.setattr(fit, "calibrate", fake)
    args = ["calibrate", "--region", "lumbar", "--tables", "table4,table5"]
    assert (
        main([*args, "--parameters", "disc_stiffness_scale", "--weight", "table5=3", "--json"]) == 0
    )
    out = json.loads(capsys.readouterr().out)
    assert seen["weights"] == {"table5": 3.0}
    assert out["tables"]["table5"]["weight"] == 3.0 and out["tables"]["table4"]["weight"] == 1.0
    assert main([*args, "--parameters", "disc_stiffness_scale", "--weight", "table5=3"]) == 0
    assert "table5: MAE" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("weight", "match"),
    [("table5", "expected TABLE=W"), ("table5=x", "expected TABLE=W"), ("=2", "expected TABLE=W"),
     ("table3=2", "no target of that table"), ("table5=-1", "finite number > 0")],
)  # fmt: skip
def test_a_bad_weight_is_one_line_and_exit_code_2(weight, match, monkeypatch, capsys):
    monkeypatch.setattr(fit, "predict", _one_scale)  # never reached for a bad weight
    args = ["calibrate", "--region", "lumbar", "--tables", "table4,table5", "--weight", weight]
    assert main(args) == 2
    err = capsys.readouterr().err.strip()
    assert match in err and "\n" not in err
