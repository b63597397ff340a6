import pytest

from spine_mj.errors import InputError
from spine_mj.fe import levels, overrides


def _table(*assignments):
    return overrides.apply(levels.materials(), list(assignments))[0]


def test_the_lumbar_prepressure_comes_from_the_tables():
    assert levels.lumbar_prepressure() == pytest.approx(70e3)
    table, _ = overrides.apply(levels.materials(), ["prepressure.lumbar_kPa=100"])
    assert levels.lumbar_prepressure(table) == pytest.approx(100e3)
    table, _ = overrides.apply(levels.materials(), ["prepressure.lumbar_kPa=-1"])
    with pytest.raises(InputError, match=r"\[prepressure\] lumbar_kPa = -1.0: expected >= 0"):
        levels.lumbar_prepressure(table)


@pytest.mark.parametrize(
    ("key", "name", "reason"),
    [
        ("annulus.c10_MPa", "C5-C6", "C5-C6 uses annulus.cervical_c10_MPa instead"),
        ("annulus.cervical_c10_MPa", "L4-L5", "L4-L5 is a lumbar level; cervical_c10_MPa is for"),
        ("fibres.inner_angle_deg", "L4-L5", "L4-L5 uses fibres.lumbar_inner_angle_deg instead"),
        ("fibres.outer_modulus_MPa", "C5-C6", "fibres.law is 'tabulated' at C5-C6"),
        ("viscoelastic.tau_s", "C5-C6", "quasi-static"),
        ("endplate.young_MPa", "C5-C6", "no endplate layers"),
        ("prepressure.lumbar_kPa", "L4-L5", "disc-tables --table compression"),
        ("cylinder.young_MPa", "C5-C6", "spine-mj cylinder"),
        ("fibres.spacing_mm", "L4-L5", "only documents the rebar"),
    ],
)
def test_entries_without_effect_say_why(key, name, reason):
    why = levels.unused_reason(levels.materials(), key, name, viscous=False, endplate=False)
    assert reason in why


@pytest.mark.parametrize(
    ("key", "name"),
    [
        ("annulus.c10_MPa", "L4-L5"),
        ("annulus.cervical_c10_MPa", "C5-C6"),
        ("fibres.inner_angle_deg", "C5-C6"),
        ("fibres.cervical_volume_fraction_1", "C6-C7"),
        ("fibres.volume_fraction_1", "L3-L4"),
        ("fibres.anterior_limit_deg", "L4-L5"),
        ("nucleus.cervical_bulk_modulus_MPa", "C5-C6"),
    ],
)
def test_entries_that_change_the_disc_have_no_reason(key, name):
    assert (
        levels.unused_reason(levels.materials(), key, name, viscous=False, endplate=False) is None
    )


def test_entries_read_only_by_some_solves():
    t = levels.materials()
    assert (
        levels.unused_reason(t, "viscoelastic.tau_s", "C5-C6", viscous=True, endplate=False) is None
    )
    assert (
        levels.unused_reason(t, "endplate.young_MPa", "C5-C6", viscous=False, endplate=True) is None
    )
    assert (
        levels.unused_reason(
            t, "prepressure.lumbar_kPa", "L4-L5", viscous=False, endplate=False, prepressure=True
        )
        is None
    )
    linear = _table("fibres.law=linear")
    assert (
        levels.unused_reason(
            linear, "fibres.outer_modulus_MPa", "C5-C6", viscous=False, endplate=False
        )
        is None
    )
    assert "'linear'" in levels.unused_reason(
        linear, "fibres.curves_file", "C5-C6", viscous=False, endplate=False
    )


def test_check_used_accepts_an_entry_used_by_one_of_the_levels():
    t = levels.materials()
    keys = ["annulus.cervical_c10_MPa"]
    levels.check_used(t, keys, ["L4-L5", "C5-C6"], viscous=False, endplate=False)
    with pytest.raises(InputError) as err:
        levels.check_used(t, keys, ["L4-L5"], viscous=False, endplate=False)
    assert str(err.value) == (
        "--set annulus.cervical_c10_MPa: has no effect here: L4-L5 is a lumbar level; "
        "cervical_c10_MPa is for the cervical levels"
    )
