import json

import pytest

from spine_mj.cli import main
from spine_mj.errors import InputError
from spine_mj.protocols.fsu import fsu_anatomy, fsu_model
from spine_mj.protocols.rom import range_of_motion


@pytest.mark.parametrize(("level", "ligaments", "contacts"), [("C5-C6", 6, 3), ("L4-L5", 7, 3)])
def test_fsu_holds_only_the_level_elements(level, ligaments, contacts):
    spine = fsu_model(level)
    assert [s.name for s in spine.anatomy.segments] == level.split("-")
    assert spine.model.nv == 6
    assert len(spine.elements["ligaments"].names) == ligaments
    assert len(spine.elements["contacts"].names) == contacts
    assert spine.elements["bushings"].names == (level,)


def test_fsu_flexion_and_extension_are_signed(capsys):
    spine = fsu_model("L4-L5")
    flex = range_of_motion(spine, "flexion", 7.5, rate_tol_deg_s=0.5).levels_deg["L4-L5"]
    ext = range_of_motion(spine, "extension", 7.5, rate_tol_deg_s=0.5).levels_deg["L4-L5"]
    assert flex > 0 > ext
    assert main(["fsu", "--level", "C5-C6", "--mode", "flexion", "--moment", "1.6", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["rotation_deg"] > 0 and out["experiment_deg"] == 5.55


def test_unknown_level():
    with pytest.raises(InputError, match="level"):
        fsu_anatomy("C8-C9")
