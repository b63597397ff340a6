import numpy as np
import pytest

from spine_mj.errors import InputError
from spine_mj.protocols.loads import MODES, PureMoment


def test_ramp_and_axes():
    load = PureMoment("extension", 2.0, ramp_s=0.2)
    np.testing.assert_allclose(load.local_torque(0.1), [0, -1.0, 0])
    np.testing.assert_allclose(load.local_torque(1.0), [0, -2.0, 0])
    np.testing.assert_allclose(
        PureMoment("lateral-bending", 1.0, ramp_s=0).local_torque(0), [1, 0, 0]
    )
    np.testing.assert_allclose(PureMoment("axial-rotation", 1.0).local_torque(0.1), [0, 0, 1])
    assert set(MODES) == {"flexion", "extension", "lateral-bending", "axial-rotation"}


@pytest.mark.parametrize(
    "kwargs",
    [{"mode": "bend"}, {"moment_Nm": -1}, {"ramp_s": float("inf")}, {"compression_N": -3}],
)
def test_bad_loads_name_the_field(kwargs):
    args = {"mode": "flexion", "moment_Nm": 1.0} | kwargs
    with pytest.raises(InputError, match=next(iter(kwargs)).replace("_", ".")):
        PureMoment(**args)
