import argparse

import pytest

from spine_mj.errors import InputError
from spine_mj.fe import levels, overrides


def test_apply_changes_a_copy_and_reports_the_new_values():
    table = levels.materials()
    before = table["fibres"]["outer_angle_deg"]
    out, changed = overrides.apply(
        table,
        [
            "fibres.outer_angle_deg=35",
            " annulus.cervical_c10_MPa = 0.4 ",
            "viscoelastic.ratio_1=0.3, 0.2",
            "viscoelastic.tau_s=0.1,1",
            "fibres.law=linear",
        ],
    )
    assert out["fibres"]["outer_angle_deg"] == 35.0
    assert out["annulus"]["cervical_c10_MPa"] == 0.4
    assert out["viscoelastic"]["ratio_1"] == [0.3, 0.2]
    assert out["fibres"]["law"] == "linear"
    assert changed == {
        "fibres.outer_angle_deg": 35.0,
        "annulus.cervical_c10_MPa": 0.4,
        "viscoelastic.ratio_1": [0.3, 0.2],
        "viscoelastic.tau_s": [0.1, 1.0],
        "fibres.law": "linear",
    }
    assert table["fibres"]["outer_angle_deg"] == before  # the input is not modified
    assert overrides.apply(table, []) == (table, {})


def test_a_changed_constant_reaches_the_disc():
    table, _ = overrides.apply(levels.materials(), ["annulus.cervical_c10_MPa=0.3"])
    soft = levels.build("C5-C6", viscous=False, n_layers=2, table=table)
    packaged = levels.build("C5-C6", viscous=False, n_layers=2)
    annulus = packaged.params.fibre_fraction > 0
    assert soft.params.c10[annulus] == pytest.approx(0.3e6)
    assert packaged.params.c10[annulus] == pytest.approx(0.586e6)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("fibres.outer_angle_deg", "expected SECTION.ENTRY=VALUE"),
        ("outer_angle_deg=30", "expected SECTION.ENTRY=VALUE"),
        ("fibre.outer_angle_deg=30", "has no section [fibre]; expected one of ['annulus'"),
        ("fibres.outer_angle=30", "[fibres] has no entry 'outer_angle'; expected one of"),
        ("fibres.source=Smith", "[fibres] source is a source text, not a constant"),
        ("fibres.outer_angle_deg=steep", "value 'steep' is not a number"),
        ("fibres.outer_angle_deg=nan", "expected a finite number, got 'nan'"),
        ("viscoelastic.tau_s=0.1,x", "value 'x' is not a number"),
        ("fibres.law=", "expected a non-empty text"),
    ],
)
def test_bad_assignments_name_the_assignment_and_what_was_expected(text, message):
    with pytest.raises(InputError) as err:
        overrides.apply(levels.materials(), [text])
    assert str(err.value).startswith(f"--set {text!r}: ")
    assert message in str(err.value)


def test_an_entry_given_twice_is_an_error():
    with pytest.raises(InputError, match="fibres.outer_angle_deg is given twice"):
        overrides.apply(
            levels.materials(), ["fibres.outer_angle_deg=30", "fibres.outer_angle_deg=35"]
        )


def test_set_option_collects_repeated_assignments():
    parser = argparse.ArgumentParser()
    overrides.add_set_argument(parser)
    assert parser.parse_args([]).set == []
    args = parser.parse_args(["--set", "a.b=1", "--set", "c.d=2"])
    assert args.set == ["a.b=1", "c.d=2"]
