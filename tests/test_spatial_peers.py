"""Fast checks of the spatial benchmark's peers (tests/bench/spatial_peers.py): the MuJoCo scene
built from the bundled Panda URDF and the Pinocchio closed chain describe the same two arms, box
and welds. MuJoCo and Pinocchio are checked against each other, and the assembly against both;
no timings here (tests/bench/test_spatial_peers_bench.py has them)."""
from __future__ import annotations

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco")
pin = pytest.importorskip("pinocchio")

from bench import spatial_peers as sp  # noqa: E402


@pytest.fixture(scope="module")
def scene():
    return sp.two_panda_box_mujoco("Euler")


@pytest.fixture(scope="module")
def pinocchio_scene():
    return sp.PinocchioScene()


def test_mjcf_loads_with_two_seven_joint_arms_and_the_box():
    m = mujoco.MjModel.from_xml_string(sp.two_panda_box_mjcf("RK4"))
    assert m.opt.integrator == mujoco.mjtIntegrator.mjINT_RK4
    assert m.opt.timestep == pytest.approx(1e-3)
    assert np.allclose(m.opt.gravity, [0.0, 0.0, -9.81])
    for side in sp.SIDES:
        names = [m.joint(i).name for i in range(m.njnt) if m.joint(i).name.startswith(f"{side}_")]
        assert names == [f"{side}_panda_joint{k}" for k in range(1, 8)]
        assert all(m.jnt_type[m.joint(nm).id] == mujoco.mjtJoint.mjJNT_HINGE for nm in names)
    assert m.nq == 2 * 7 + 7 and m.nv == 2 * 7 + 6 and m.nu == 14
    assert m.nbody == 1 + 2 * 7 + 1  # world, the arms' moving links (the fixed ones fused), the box
    box = m.body("box").id
    assert m.body_mass[box] == pytest.approx(3.0)
    a, b, c = sp.BOX_SIZE
    assert np.allclose(m.body_inertia[box], 3.0 / 12 * np.array([b * b + c * c, a * a + c * c, a * a + b * b]))
    weld = [m.eq(i) for i in range(m.neq)]
    assert len(weld) == 2 and all(e.type[0] == mujoco.mjtEq.mjEQ_WELD for e in weld)


def test_fingers_locked_their_mass_carried(scene):
    """No finger joint; each arm's moving mass is the URDF's links 1 to 7, hand and fingers
    (summed here from the file's <mass> values, not from either builder)."""
    import xml.etree.ElementTree as ET
    from importlib import resources
    m, _ = scene
    assert not any("finger" in m.joint(i).name for i in range(m.njnt))
    root = ET.fromstring((resources.files("coopdyn.systems") / "urdf" / "panda.urdf").read_text())
    mass = {ln.get("name"): float(ln.find("inertial/mass").get("value")) for ln in root.iter("link")
            if ln.find("inertial/mass") is not None}
    arm = sum(v for k, v in mass.items() if k != "panda_link0")
    moving = m.body_mass[m.body_weldid != 0].sum()
    assert moving == pytest.approx(2 * arm + 3.0, rel=1e-12)


def test_welds_hold_at_the_assembled_configuration(scene, pinocchio_scene):
    m, d = scene
    pos, ang = sp.mujoco_weld_residual(m, d)
    assert pos < 1e-9 and ang < 1e-9
    eq = d.efc_type[:d.nefc] == mujoco.mjtConstraint.mjCNSTR_EQUALITY
    assert eq.sum() == 12 and np.max(np.abs(d.efc_pos[:d.nefc][eq])) < 1e-9
    pos, ang = pinocchio_scene.residual(pinocchio_scene.q0)
    assert pos < 1e-9 and ang < 1e-9


def test_assembled_hands_on_opposite_box_faces():
    """Independent of the welds: the hand frames by coopdyn's URDF reader and NumPy kinematics."""
    import warnings
    from importlib import resources

    from coopdyn.model.spatial.kinematics import tip_pose
    from coopdyn.model.spatial.urdf import LockedJointWarning, read_chain
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LockedJointWarning)
        chain = read_chain(resources.files("coopdyn.systems") / "urdf" / "panda.urdf", "panda_link0", "panda_hand")
    q = sp.assembled_configuration()
    centre = np.array(sp.BOX_CENTRE)
    for side, sign in (("l", -1.0), ("r", 1.0)):
        R_b, p_b = sp.base_pose(side)
        rpy = [np.arctan2(R_b[2, 1], R_b[2, 2]), -np.arcsin(R_b[2, 0]), np.arctan2(R_b[1, 0], R_b[0, 0])]
        p, R = tip_pose(chain, q[side], p_b, rpy)
        assert np.allclose(p, centre + [0.0, sign * sp.BOX_SIZE[1] / 2, 0.0], atol=1e-9)
        assert np.allclose(R[:, 2], [0.0, -sign, 0.0], atol=1e-9)  # approach axis into the box


def test_mujoco_and_pinocchio_agree_on_mass_and_inertia(scene, pinocchio_scene):
    """Total moving mass, joint-space mass matrix and gravity torques at assembly (the box world
    aligned, where MuJoCo's free-joint velocity (world linear, local angular) and Pinocchio's (local,
    local) coincide)."""
    m, d = scene
    S = pinocchio_scene
    assert m.body_mass[m.body_weldid != 0].sum() == pytest.approx(pin.computeTotalMass(S.model), rel=1e-12)
    M = np.zeros((m.nv, m.nv))
    mujoco.mj_fullM(m, d, M)
    Mp = pin.crba(S.model, S.data, S.q0)
    Mp = np.triu(Mp) + np.triu(Mp, 1).T
    assert np.allclose(M, Mp, rtol=0, atol=1e-10)
    g = pin.computeGeneralizedGravity(S.model, S.data, S.q0)
    assert np.allclose(d.qfrc_bias, g, rtol=0, atol=1e-9)


def test_pinocchio_constraint_dynamics_keeps_the_welds(pinocchio_scene):
    """The constrained acceleration makes the constraint acceleration zero, checked by central
    differences of the weld frames' relative motion (a state with velocity)."""
    S = pinocchio_scene
    rng = np.random.default_rng(0)
    model, data = S.model, S.data
    # a velocity that keeps the welds: project a random one on the constraint Jacobian's null space
    J = np.zeros((12, model.nv))
    pin.computeJointJacobians(model, data, S.q0)
    for k, c in enumerate(S.constraints):
        J1 = pin.getFrameJacobian(model, data, c.joint1_id, c.joint1_placement, pin.LOCAL_WORLD_ALIGNED)
        J2 = pin.getFrameJacobian(model, data, c.joint2_id, c.joint2_placement, pin.LOCAL_WORLD_ALIGNED)
        J[6 * k:6 * k + 6] = J1 - J2
    v = rng.normal(size=model.nv)
    v -= np.linalg.pinv(J) @ (J @ v)
    a = S.acceleration(S.q0, v, np.zeros(model.nv))
    assert np.all(np.isfinite(a))

    def gap_rate(t):
        q = pin.integrate(model, S.q0, t * v + 0.5 * t * t * a)
        pin.computeJointJacobians(model, data, q)
        rates = []
        for c in S.constraints:
            pin.forwardKinematics(model, data, q)
            J1 = pin.getFrameJacobian(model, data, c.joint1_id, c.joint1_placement, pin.LOCAL_WORLD_ALIGNED)
            J2 = pin.getFrameJacobian(model, data, c.joint2_id, c.joint2_placement, pin.LOCAL_WORLD_ALIGNED)
            rates.append((J1 - J2) @ (v + t * a))
        return np.concatenate(rates)
    h = 1e-5
    assert np.max(np.abs(gap_rate(0.0))) < 1e-12
    assert np.max(np.abs((gap_rate(h) - gap_rate(-h)) / (2 * h))) < 1e-5


def test_free_fall_opening_finite_and_positive():
    r = sp.mujoco_fall("Euler", seconds=0.05)
    assert np.isfinite(r["position"]) and np.isfinite(r["angle"])
    assert 0.0 < r["position"] < 0.01 and 0.0 < r["angle"] < 0.1
    pos, ang = sp.PinocchioScene().fall(seconds=0.05)
    assert np.isfinite(pos) and np.isfinite(ang) and 0.0 < pos < 0.01 and 0.0 < ang < 0.1


def test_pinocchio_fall_drift_is_the_integrators(pinocchio_scene):
    """The constraints hold at the acceleration level, so the residual of the semi-implicit Euler
    fall is the integrator's first-order error: it halves with the step."""
    S = pinocchio_scene
    coarse = S.fall(seconds=0.1, dt=2e-3)
    fine = S.fall(seconds=0.1, dt=1e-3)
    for c, f in zip(coarse, fine):
        assert 1.8 < c / f < 2.2
