import numpy as np
import pytest

from spine_mj.anatomy import load_anatomy
from spine_mj.anatomy.lumbar import slice_semi_axes
from spine_mj.anatomy.segments import inertia_elliptic_cylinder
from spine_mj.errors import InputError


def sagittal_angle(rot):
    return np.degrees(np.arctan2(rot[0, 2], rot[2, 2]))


@pytest.mark.parametrize(
    ("region", "names", "levels"),
    [
        (
            "cervical",
            ["head", "C1", "C2", "C3", "C4", "C5", "C6", "C7", "T1"],
            ["C0-C1", "C1-C2", "C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7", "C7-T1"],
        ),
        (
            "lumbar",
            ["L1", "L2", "L3", "L4", "L5", "S1"],
            ["L1-L2", "L2-L3", "L3-L4", "L4-L5", "L5-S1"],
        ),
    ],
)
def test_segments_and_levels_are_ordered_top_down(region, names, levels):
    a = load_anatomy(region)
    assert [s.name for s in a.segments] == names
    assert [d.name for d in a.discs] == levels
    z = [s.origin[2] for s in a.segments]
    assert all(np.diff(z) < 0), "vertebrae must be stacked top (first) to bottom (last)"
    assert a.segments[-1].inferior is None
    for upper, lower in zip(a.segments, a.segments[1:]):
        assert upper.inferior == lower.name


@pytest.mark.parametrize(("region", "low", "high"), [("cervical", 5, 40), ("lumbar", 45, 57)])
def test_lordosis_sign_and_size(region, low, high):
    """The top vertebra is extended relative to the base: a lordotic curve."""
    a = load_anatomy(region)
    lordosis = sagittal_angle(a.segments[0 if region == "lumbar" else 2].rotation) - sagittal_angle(
        a.segments[-1].rotation
    )
    assert -high < lordosis < -low


def test_lumbar_lordosis_matches_the_remus_endplates():
    # L1 superior endplate to S1 superior endplate: 51 deg in the Remus model (literature.md 1.4)
    a = load_anatomy("lumbar")
    l1, s1 = a.segment("L1"), a.segment("S1")

    def plate_angle(seg):
        lm = seg.landmarks
        d = seg.rotation @ (
            lm["anterior-superior vertebral body"] - lm["posterior-superior vertebral body"]
        )
        return np.degrees(np.arctan2(d[2], d[0]))

    assert plate_angle(l1) - plate_angle(s1) == pytest.approx(51.0, abs=0.1)


def test_frames_follow_the_paper():
    """Origin at the posterior mid-height of the body, z along the posterior wall, x anterior."""
    for region in ("cervical", "lumbar"):
        for seg in load_anatomy(region).segments:
            if seg.name == "head":
                continue
            lm = seg.landmarks
            pi, ps = (
                lm["posterior-inferior vertebral body"],
                lm["posterior-superior vertebral body"],
            )
            np.testing.assert_allclose(0.5 * (pi + ps), 0.0, atol=1e-12)
            assert abs((ps - pi)[0]) < 1e-12 and (ps - pi)[2] > 0
            assert lm["anterior-inferior vertebral body"][0] > 0.01
            np.testing.assert_allclose(seg.rotation.T @ seg.rotation, np.eye(3), atol=1e-12)


def test_cervical_neck_mass_is_the_de_jager_1_63_kg():
    a = load_anatomy("cervical")
    neck = sum(s.mass for s in a.segments if s.name.startswith("C"))
    assert neck == pytest.approx(1.63)
    assert a.segment("head").mass == pytest.approx(4.69)


def test_inertia_eq_1_to_3_against_hand_values():
    # M = 2 kg, Lx = 0.1, Ly = 0.15, Lz = 0.04 m
    i = inertia_elliptic_cylinder(2.0, 0.1, 0.15, 0.04)
    assert i[0] == pytest.approx(2 / 12 * (3 * 0.15**2 + 0.04**2))
    assert i[1] == pytest.approx(2 / 12 * (3 * 0.1**2 + 0.04**2))
    assert i[2] == pytest.approx(2 / 4 * (0.1**2 + 0.15**2))
    assert i[0] == pytest.approx(0.01151666666)


def test_lumbar_inertia_is_eq_1_to_3_with_christophy_slices():
    a = load_anatomy("lumbar")
    l5 = a.segment("L5")
    # Christophy L5 (OpenSim axes): Ixx 0.01219 (AP), Iyy 0.01765 (vertical), Izz 0.00546 (lateral)
    assert l5.mass == pytest.approx(1.824)
    assert l5.inertia[2] == pytest.approx(0.01765)  # vertical: reproduced exactly
    assert l5.inertia[0] - l5.inertia[1] == pytest.approx(0.01219 - 0.00546)
    lx, ly = slice_semi_axes(1.824, 0.01219, 0.00546, 0.01765)
    assert (lx, ly) == pytest.approx((0.10940, 0.16353), rel=1e-3)
    np.testing.assert_allclose(l5.com, 0.0)  # lumped at the frame origin (paper)


def test_slice_without_real_semi_axes_is_rejected():
    with pytest.raises(InputError, match="no elliptic slice"):
        slice_semi_axes(1.0, 0.01, 0.5, 0.01)


def test_disc_spaces_have_sites_in_the_disc_frame():
    a = load_anatomy("lumbar")
    d = a.discs[3]
    assert d.name == "L4-L5" and d.site_names == ("L4_L5_sup", "L4_L5_inf")
    axis = d.rotation[:, 2]
    height = np.dot(d.sup_point - d.inf_point, axis)
    assert height == pytest.approx(0.0129, abs=2e-4)  # Remus central height 12.9 mm
    assert 0.5 * (d.height_anterior + d.height_posterior) == pytest.approx(0.0129, abs=5e-4)
    assert d.depth == pytest.approx(0.0351, abs=1e-3)


def test_unknown_region_is_an_input_error():
    with pytest.raises(InputError, match="region"):
        load_anatomy("thoracic")
