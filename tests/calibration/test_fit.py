import dataclasses

import numpy as np
import pytest

from spine_mj.anatomy.parameters import load_parameters
from spine_mj.calibration.fit import calibrate, parameters_table, values_path
from spine_mj.calibration.predict import predict
from spine_mj.calibration.targets import load_targets
from spine_mj.errors import InputError


def _synthetic(targets, values):
    """A smooth stand-in: rotations fall with the disc scale, extension also with the facets."""
    s, k = values.get("disc_stiffness_scale", 1.0), values.get("facet_stiffness_N_per_m1p5", 1e6)
    return np.array([t.moment_Nm / s * (1.0 + 1e6 / k * (t.mode == "extension")) for t in targets])


def test_recovers_known_parameters_of_a_synthetic_model():
    targets = [
        dataclasses.replace(t, experiment_deg=float(v))
        for t, v in zip(
            load_targets("lumbar"),
            _synthetic(
                load_targets("lumbar"),
                {"disc_stiffness_scale": 1.1, "facet_stiffness_N_per_m1p5": 2e6},
            ),
        )
    ]
    fit = calibrate(
        "lumbar",
        ["disc_stiffness_scale", "facet_stiffness_N_per_m1p5"],
        targets=targets,
        model=_synthetic,
    )
    assert fit.values["disc_stiffness_scale"] == pytest.approx(1.1, rel=1e-4)
    assert fit.values["facet_stiffness_N_per_m1p5"] == pytest.approx(2e6, rel=1e-3)
    assert fit.summary()["tables"]["table4"]["mae_deg"] < 1e-4
    assert fit.at_bound("disc_stiffness_scale") is None


def test_a_target_beyond_the_range_ends_on_the_bound_and_says_so():
    targets = [dataclasses.replace(t, experiment_deg=100.0) for t in load_targets("lumbar")]
    fit = calibrate("lumbar", ["disc_stiffness_scale"], targets=targets, model=_synthetic)
    assert fit.at_bound("disc_stiffness_scale") == "lower"  # softest allowed
    text = parameters_table([fit], "spine-mj calibrate --region lumbar")
    row = next(line for line in text.splitlines() if line.startswith("lumbar,disc_stiffness"))
    assert "at the lower bound" in row and row.split(",")[2] == "0.8"
    assert "cervical,capsule_slack_mm" in text  # unfitted rows kept


def test_real_model_fit_recovers_a_disc_scale_on_a_motion_segment():
    (target,) = [t for t in load_targets("lumbar", ("table5",)) if t.mode == "flexion"]
    made = predict([target], {"disc_stiffness_scale": 0.9})[0]
    fit = calibrate(
        "lumbar",
        ["disc_stiffness_scale"],
        targets=[dataclasses.replace(target, experiment_deg=float(made))],
        max_evaluations=20,
    )
    assert fit.values["disc_stiffness_scale"] == pytest.approx(0.9, abs=2e-3)


def test_unknown_parameter_is_an_input_error():
    with pytest.raises(InputError, match=r"\['stiffness'\] unknown for lumbar"):
        calibrate("lumbar", ["stiffness"])


def test_unfitted_rows_come_from_the_table_as_it_is_when_written(tmp_path):
    # A cervical fit started before a lumbar fit wrote its values must keep the lumbar values
    # now on disk, not the ones its process read at the start (the parameters are cached).
    load_parameters("lumbar")  # the cache is filled
    table = values_path().read_text().splitlines()
    i = next(k for k, line in enumerate(table) if line.startswith("lumbar,capsule_slack_1,"))
    table[i] = 'lumbar,capsule_slack_1,0.123456,"fitted meanwhile by another process"'
    current = tmp_path / "model_parameters.csv"
    current.write_text("\n".join(table) + "\n")
    targets = load_targets("cervical", ("table3",))
    fit = calibrate("cervical", ["disc_stiffness_scale"], targets=targets, model=_synthetic)
    text = parameters_table([fit], "spine-mj calibrate --region cervical", current)
    assert "lumbar,capsule_slack_1,0.123456,fitted meanwhile by another process" in text
    assert (
        "cervical,disc_stiffness_scale," in text and "spine-mj calibrate --region cervical" in text
    )


def _one_scale(targets, values):
    """Every rotation is the moment over the disc scale: one parameter for two tables."""
    return np.array([t.moment_Nm / values["disc_stiffness_scale"] for t in targets])


@pytest.mark.parametrize("w", [1.0, 3.0])
def test_a_tables_weight_pulls_the_fit_towards_it(w):
    t4, t5 = load_targets("lumbar", ("table4",))[0], load_targets("lumbar", ("table5",))[0]
    a = dataclasses.replace(t4, moment_Nm=1.0, experiment_deg=1.0 / 0.9)  # wants s = 0.9
    b = dataclasses.replace(t5, moment_Nm=1.0, experiment_deg=1.0 / 1.1)  # wants s = 1.1
    fit = calibrate(
        "lumbar", ["disc_stiffness_scale"], targets=[a, b], model=_one_scale,
        weights={"table5": w},
    )  # fmt: skip
    # least squares of (1/s - 1/0.9) and w (1/s - 1/1.1): 1/s = (1/0.9 + w^2/1.1) / (1 + w^2)
    expected = (1 + w**2) / (1 / 0.9 + w**2 / 1.1)
    assert fit.values["disc_stiffness_scale"] == pytest.approx(expected, rel=1e-5)
    s = fit.values["disc_stiffness_scale"]  # rotations reported unweighted
    np.testing.assert_allclose(fit.model_deg, [1 / s, 1 / s], rtol=1e-12)
    assert fit.summary()["tables"]["table5"]["weight"] == w


@pytest.mark.parametrize(
    ("weights", "match"),
    [({"table3": 2.0}, "no target of that table"), ({"table5": 0.0}, "finite number > 0"),
     ({"table5": float("nan")}, "finite number > 0")],
)  # fmt: skip
def test_bad_table_weights(weights, match):
    with pytest.raises(InputError, match=match):
        calibrate("lumbar", tables=("table4", "table5"), model=_one_scale, weights=weights)
