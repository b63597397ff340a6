import mujoco
import numpy as np

from spine_mj.binding.balance import balancing_wrench
from spine_mj.model import ModelRecipe, assemble


def test_the_balancing_wrench_cancels_the_load_on_every_slave_joint():
    """Applied at each pair's point (and oppositely on its master), it cancels ``load`` there."""
    spine = assemble(ModelRecipe("lumbar"))
    model, pairs = spine.model, spine.elements["bushings"].pairs
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    load = np.random.default_rng(3).normal(size=model.nv)
    wrench = balancing_wrench(model, data, pairs, load)
    pose = pairs.pose(data, velocities=False)
    n, bodies = len(pairs.names), pairs.sites.body
    for i in range(n):
        qfrc = np.zeros(model.nv)
        f, t = pose.frame[i] @ wrench[i, :3], pose.frame[i] @ wrench[i, 3:]
        mujoco.mj_applyFT(model, data, f, t, pose.point[i], int(bodies[i]), qfrc)
        mujoco.mj_applyFT(model, data, -f, -t, pose.point[i], int(bodies[n + i]), qfrc)
        start = model.body_dofadr[bodies[i]]
        dofs = np.arange(start, start + model.body_dofnum[bodies[i]])
        np.testing.assert_allclose(qfrc[dofs], -load[dofs], rtol=1e-9, atol=1e-9)
