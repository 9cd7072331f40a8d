"""The fast paths (check=False with ndarray inputs of the exact shapes) of forward_dynamics,
dynamics, grasp_forces and internal_forces give the checked path's numbers bit for bit; other
inputs still go the checked way and bad ones get field-named errors."""
import numpy as np
import pytest

from coopdyn import StateError


@pytest.mark.parametrize("mode", ["RRR", "RFR", "FFF"])
def test_fast_equals_checked(three_arm, mode):
    rng = np.random.default_rng(3)
    q0, _ = three_arm.initial_state()
    q, qd = three_arm.consistent_state(q0[-3:], (0.1, -0.2, 0.3))
    qd = qd + (0 if mode == "RRR" else 0.0)
    tau = rng.normal(0, 10, 6)
    w = np.array([1.0, -2.0, 0.5])
    a = three_arm.dynamics(q, qd, tau, w, grasps=mode)
    b = three_arm.dynamics(q, qd, tau, w, grasps=mode, check=False)
    for f in ("qdd", "f", "t", "K", "V", "energy", "power"):
        assert np.array_equal(getattr(a, f), getattr(b, f)), f
    assert np.array_equal(three_arm.forward_dynamics(q, qd, tau, grasps=mode),
                          three_arm.forward_dynamics(q, qd, tau, grasps=mode, check=False))
    out = np.empty(three_arm.nq)
    assert three_arm.forward_dynamics(q, qd, None, grasps=mode, check=False, out=out) is out
    assert np.array_equal(out, three_arm.forward_dynamics(q, qd, grasps=mode))
    assert np.array_equal(three_arm.grasp_forces(q, qd, tau, w, grasps=mode),
                          three_arm.grasp_forces(q, qd, tau, w, grasps=mode, check=False))
    f = a.f.reshape(-1)
    assert np.array_equal(three_arm.internal_forces(q, f), three_arm.internal_forces(q, f, check=False))
    # results are copies: a later call does not change them
    r1 = three_arm.forward_dynamics(q, qd, tau, grasps=mode, check=False)
    keep = r1.copy()
    three_arm.forward_dynamics(q, qd, -tau, grasps=mode, check=False)
    assert np.array_equal(r1, keep)


def test_other_inputs_take_the_checked_path(three_arm):
    q, qd = three_arm.initial_state()
    ref = three_arm.forward_dynamics(q, qd, [1.0] * 6)
    assert np.array_equal(three_arm.forward_dynamics(list(q), list(qd), [1.0] * 6, check=False), ref)
    with pytest.raises(StateError, match="argument 'tau'"):
        three_arm.forward_dynamics(q, qd, np.ones(5), check=False)
    with pytest.raises(StateError, match="argument 'q'"):
        three_arm.forward_dynamics(q[:4], qd)
    with pytest.raises(StateError, match="argument 'qd'.*NaN"):
        three_arm.forward_dynamics(q, np.full(q.size, np.nan))
    with pytest.raises(StateError, match="rigid grasp"):
        three_arm.forward_dynamics(q + 0.01, qd)
    # the fast path does not check: NaN in, NaN out
    assert np.isnan(three_arm.forward_dynamics(q, np.full(q.size, np.nan), check=False)).all()
