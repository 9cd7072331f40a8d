"""The spatial family behind the generic API: what a `SpatialSystem` is, what it refuses and how
its runs report a stop (the physics is checked in test_spatial_system.py)."""
from __future__ import annotations

import re
import warnings

import numpy as np
import pytest

import coopdyn
from coopdyn.core.errors import KernelError, SimulationError, StateError

warnings.filterwarnings("ignore", category=UserWarning, module="coopdyn.model.spatial.spec")


@pytest.fixture(scope="module")
def box():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return coopdyn.load_system("two_panda_box")


def test_the_spatial_layout_and_names(box):
    assert type(box).__name__ == "SpatialSystem" and isinstance(box, coopdyn.System)
    assert (box.nj, box.nq, box.nv, box.nw) == (14, 21, 20, 12)
    assert box.coordinate_names[-7:] == ("x", "y", "z", "qw", "qx", "qy", "qz")
    assert box.layout.wrench_size == 6 and box.layout.force_size == 3 and box.layout.grasp_rows == (6, 6)
    # two welds: one tension, two bending moments per weld, one twist (the virtual linkage)
    assert box.layout.n_internal == len(box.internal_names) == 6
    assert "arm2.joint_damping[3]" in box.param_names and "arm1.k_rot" in box.param_names
    assert sorted(box.manifest["modes"]) == ["FF", "FR", "RF", "RR"]


def test_parameters_by_name_are_checked(box):
    b = box.with_params({"arm2.k": 5e4, "m_obj": 4.0})
    assert b.param_dict()["arm2.k"] == 5e4 and box.param_dict()["m_obj"] == 3.0
    with pytest.raises(StateError) as e:
        box.with_params({"m_obj": -1.0, "arm1.joint_damping[2]": -0.1, "arm1.nope": 1.0})
    assert "unknown parameter" in str(e.value) and "arm1.nope" in str(e.value)
    with pytest.raises(StateError) as e:
        box.with_params({"m_obj": -1.0, "arm1.joint_damping[2]": -0.1})
    assert "m_obj: expected a number > 0" in str(e.value) and "joint_damping[2]: expected a number >= 0" in str(e.value)


def test_states_are_checked_with_the_field_named(box):
    q, qd = box.initial_state()
    bad = q.copy()
    bad[-4:] *= 1.01
    with pytest.raises(StateError, match="quaternion.*norm"):
        box.forward_dynamics(bad, qd)
    with pytest.raises(StateError, match="'qd': expected 20 values"):
        box.forward_dynamics(q, np.zeros(21))
    off = q.copy()
    off[0] += 0.01
    with pytest.raises(StateError, match="arm 1: position residual"):
        box.forward_dynamics(off, qd)
    with pytest.raises(StateError, match="'pose' needs 7 finite values"):
        box.consistent_state(q[-7:-1])
    with pytest.raises(StateError, match="zero quaternion"):
        box.consistent_state(np.r_[q[-7:-4], 0.0, 0.0, 0.0, 0.0])
    far = q[-7:].copy()
    far[0] += 3.0   # 3 m away: beyond both arms' reach
    with pytest.raises(StateError, match="arm 1 \\(recovered joints"):
        box.consistent_state(far)


def test_the_control_tools_say_they_are_not_there_yet_for_spatial_systems(box):
    with pytest.raises(KernelError, match="coopdyn.run.*spatial system.*coopdyn.simulate"):
        coopdyn.run(box, "mic", duration=0.01)
    with pytest.raises(KernelError, match="coopdyn.Stepper.*spatial system"):
        coopdyn.Stepper(box)
    with pytest.raises(NotImplementedError, match="reduced_equations"):
        box.reduced_equations(*box.initial_state())


def test_a_stopped_run_names_the_arm_its_recovered_joints_and_the_pivot_and_keeps_its_samples(box):
    # a pivot tolerance no dependent Jacobian meets: the first recovery stops the run
    with pytest.raises(SimulationError) as e:
        coopdyn.simulate(box, duration=0.01, dt=1e-3, sing_tol=10.0)
    msg = str(e.value)
    assert "arm 1" in msg and "recovered joints theta_1" in msg and "lost rank" in msg
    assert re.search(r"\(pivot \d\.\d{3}e[+-]\d\d\)", msg), msg   # the value that stopped it
    assert "stopped at t = 0 s" in msg
    r = coopdyn.simulate(box, duration=0.01, dt=1e-3, sing_tol=10.0, raise_on_failure=False)
    assert not r.success and r.attrs["failed_arm"] == 1
    # a stop after some steps keeps them: a torques callback that fails at t = 5 ms
    def torques(t, q, qd):
        if t > 0.0045:
            raise RuntimeError("controller crashed")
        return np.zeros(14)
    r = coopdyn.simulate(box, duration=0.01, dt=1e-3, torques=torques, raise_on_failure=False)
    assert not r.success and len(r.t) == 5 and "controller crashed" in r.message
    assert r.q.shape == (5, 21) and r.grasp_wrenches.shape == (5, 2, 6)


def test_control_tools_taking_a_system_refuse_it_with_the_same_message(box):
    with pytest.raises(KernelError, match="a control law.*spatial system"):
        coopdyn.sensitivity("aoc_flexible", params=("m_obj",), objective={"pose_err_sq": 1.0}, system=box)
    with pytest.raises(KernelError, match="a controlled run.*spatial system"):
        coopdyn.linearize("aoc_flexible", system=box)
    with pytest.raises(KernelError, match="with_contacts.*spatial system"):
        box.with_contacts(1)


def test_a_degenerate_grasp_layout_is_warned_about_and_named():
    from coopdyn.model.spatial.system import GraspLayoutWarning
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        plate = coopdyn.load_system("three_ur5_plate")
    assert plate.grasp_degeneracy is None
    p = plate.param_dict()
    mid = {"arm3.grasp_x": (p["arm1.grasp_x"] + p["arm2.grasp_x"]) / 2,
           "arm3.grasp_y": (p["arm1.grasp_y"] + p["arm2.grasp_y"]) / 2}
    with pytest.warns(GraspLayoutWarning, match="rank 5 < 6.*one line"):
        line = plate.with_params(mid)
    assert "cannot be held rigidly" in line.grasp_degeneracy


def test_the_default_hold_keeps_the_start_at_rest_at_several_steps(box):
    q, qd = box.initial_state()
    tau = box.holding_torques()
    assert np.abs(box.forward_dynamics(q, qd, tau=tau)).max() < 1e-9   # it holds the closed chain
    assert np.abs(box.forward_dynamics(q, qd)).max() > 1.0             # without it the box falls
    for dt in (1e-3, 1e-2):
        kp, kd = box.default_pd_gains(dt)
        assert np.all(kp > 0) and np.all(kd > 0)
        r = coopdyn.simulate(box, duration=0.5, dt=dt)
        assert r.success and np.abs(r.qd).max() < 1e-6 and r.attrs["controller"]["tau_bias"] == pytest.approx(tau)
