"""The URDF reader of the spatial family (`coopdyn.model.spatial.urdf.read_chain`).

* Against Pinocchio's URDF parser as the independent reference, on the bundled Panda and UR5
  and on a small hand-written arm: joints, placements, axes, bodies (mass, centre of mass,
  inertia), the base body and the tip frame, to 1e-12. Pinocchio merges fixed joints itself;
  the Panda's fingers are locked with `buildReducedModel`, which merges them as the reader must.
* Limits and damping against the URDF's own numbers, read here with ElementTree.
* A merged body computed by hand (parallel-axis theorem) on the hand-written arm.
* Refusals: one small URDF per defect (tests/data/urdf), the message naming the link or field.
"""
from __future__ import annotations

import warnings
import xml.etree.ElementTree as ET
from importlib import resources
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from coopdyn.core.errors import SpecError
from coopdyn.model.spatial.urdf import LockedJointWarning, read_chain

DATA = Path(__file__).resolve().parent / "data" / "urdf"
BUNDLED = resources.files("coopdyn.systems") / "urdf"
PANDA = Path(str(BUNDLED / "panda.urdf"))
UR5 = Path(str(BUNDLED / "ur5_robot.urdf"))
FINGERS = ("panda_finger_joint1", "panda_finger_joint2")
TOL = 1e-12

# (file, base, tip, joints Pinocchio must lock)
CASES = {
    "panda_hand": (PANDA, "panda_link0", "panda_hand", FINGERS),
    "panda_link8": (PANDA, "panda_link0", "panda_link8", FINGERS),
    "ur5_tool0": (UR5, "base_link", "tool0", ()),
    "two_link_fixed": (DATA / "two_link_fixed.urdf", "base", "tool", ()),
}


def read_quietly(path, base, tip, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LockedJointWarning)
        return read_chain(path, base, tip, **kw)


def pin_model(path, lock):
    model = pin.buildModelFromUrdf(str(path))
    if lock:
        model = pin.buildReducedModel(model, [model.getJointId(n) for n in lock], np.zeros(model.nq))
    return model


@pytest.mark.parametrize("case", CASES)
def test_chain_matches_pinocchio(case):
    path, base, tip, lock = CASES[case]
    chain = read_quietly(path, base, tip)
    model = pin_model(path, lock)
    data = model.createData()
    assert chain.n == model.njoints - 1
    assert [j.name for j in chain.joints] == list(model.names)[1:]
    # Pinocchio's joint 1 and body 0 are placed in its root frame; the chain's in base_link's.
    base_in_root = model.frames[model.getFrameId(base)].placement
    assert model.frames[model.getFrameId(base)].parentJoint == 0

    pin.computeJointJacobians(model, data, pin.neutral(model))
    for i, joint in enumerate(chain.joints, start=1):
        placement = model.jointPlacements[i]
        if i == 1:
            placement = base_in_root.actInv(placement)
        np.testing.assert_allclose(joint.origin, placement.homogeneous, rtol=0, atol=TOL, err_msg=joint.name)
        # The joint's motion subspace in its own frame: [linear; angular] of its Jacobian column.
        S = pin.getJointJacobian(model, data, i, pin.LOCAL)[:, model.joints[i].idx_v]
        axis, other = (S[3:], S[:3]) if joint.type in ("revolute", "continuous") else (S[:3], S[3:])
        np.testing.assert_allclose(joint.axis, axis, rtol=0, atol=TOL, err_msg=joint.name)
        np.testing.assert_allclose(other, 0, rtol=0, atol=TOL)
        ref = model.inertias[i]
        assert joint.body.mass == pytest.approx(ref.mass, rel=0, abs=TOL), joint.name
        np.testing.assert_allclose(joint.body.com, ref.lever, rtol=0, atol=TOL, err_msg=joint.name)
        np.testing.assert_allclose(joint.body.inertia, ref.inertia, rtol=0, atol=TOL, err_msg=joint.name)

    ref0 = base_in_root.actInv(model.inertias[0])
    assert chain.base_body.mass == pytest.approx(ref0.mass, rel=0, abs=TOL)
    np.testing.assert_allclose(chain.base_body.com, ref0.lever, rtol=0, atol=TOL)
    np.testing.assert_allclose(chain.base_body.inertia, ref0.inertia, rtol=0, atol=TOL)

    frame = model.frames[model.getFrameId(tip)]
    assert frame.parentJoint == model.njoints - 1
    np.testing.assert_allclose(chain.tip, frame.placement.homogeneous, rtol=0, atol=TOL)


def _urdf_joints(path):
    return {j.get("name"): j for j in ET.parse(path).getroot().findall("joint")}


@pytest.mark.parametrize("case", CASES)
def test_limits_and_damping_are_the_urdfs(case):
    path, base, tip, _ = CASES[case]
    chain = read_quietly(path, base, tip)
    urdf = _urdf_joints(path)
    for joint in chain.joints:
        limit, dyn = urdf[joint.name].find("limit"), urdf[joint.name].find("dynamics")
        assert (joint.lower, joint.upper, joint.effort, joint.velocity) == tuple(
            float(limit.get(a)) for a in ("lower", "upper", "effort", "velocity")), joint.name
        assert joint.damping == (float(dyn.get("damping")) if dyn is not None else 0.0), joint.name
    if case.startswith("panda"):
        assert {j.damping for j in chain.joints} == {0.003}  # the values exist: the check is not vacuous


@pytest.mark.parametrize("tip", ["panda_hand", "panda_link8"])
def test_panda_locks_the_fingers_once_and_loses_no_mass(tip):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        chain = read_chain(PANDA, "panda_link0", tip)
    locked = [w for w in caught if issubclass(w.category, LockedJointWarning)]
    assert len(locked) == 1, [str(w.message) for w in caught]
    message = str(locked[0].message)
    for name in FINGERS + ("panda_joint7",):
        assert name in message
    assert chain.locked == FINGERS

    urdf_mass = sum(float(m.get("value")) for m in ET.parse(PANDA).getroot().iter("mass"))
    chain_mass = chain.base_body.mass + sum(j.body.mass for j in chain.joints)
    assert urdf_mass > 17  # the Panda's links weigh about 18 kg: the sum did find them
    assert chain_mass == pytest.approx(urdf_mass, rel=0, abs=TOL)


def test_ur5_locks_nothing():
    with warnings.catch_warnings():
        warnings.simplefilter("error", LockedJointWarning)
        chain = read_chain(UR5, "base_link", "tool0")
    assert chain.locked == ()
    assert chain.source == str(UR5) and (chain.base_link, chain.tip_link) == ("base_link", "tool0")


def test_default_base_is_the_root_link():
    assert read_chain(UR5, tip_link="tool0").base_link == "world"
    assert read_quietly(PANDA, None, "panda_hand").base_link == "panda_link0"


def test_merged_body_by_hand():
    """two_link_fixed.urdf: l1 (2 kg, com (0.1, 0, 0), diag(0.01, 0.02, 0.03) turned by yaw 90 deg)
    and, through the fixed joint 'mid' (x + 0.4, roll 90 deg), l1b (1 kg, com (0, 0.1, 0) in its
    frame, diag(0.004, 0.005, 0.006)) make the body of j1; all below in j1's frame."""
    chain = read_chain(DATA / "two_link_fixed.urdf", "base", "tool")
    j1, j2 = chain.joints
    # yaw 90 deg swaps the x and y moments of l1; roll 90 deg swaps the y and z moments of l1b,
    # and takes l1b's com (0, 0.1, 0) to (0, 0, 0.1), so (0.4, 0, 0.1) in l1's frame.
    m1, c1, I1 = 2.0, np.array([0.1, 0, 0]), np.diag([0.02, 0.01, 0.03])
    m2, c2, I2 = 1.0, np.array([0.4, 0, 0.1]), np.diag([0.004, 0.006, 0.005])
    com = np.array([0.2, 0, 0.1 / 3])  # (2 (0.1, 0, 0) + (0.4, 0, 0.1)) / 3
    # m (|d|^2 E - d d^T) for d = (dx, 0, dz): [[dz^2, 0, -dx dz], [0, dx^2 + dz^2, 0], [-dx dz, 0, dx^2]]
    d1x, d1z = -0.1, -1 / 30
    d2x, d2z = 0.2, 1 / 15
    shift1 = m1 * np.array([[d1z**2, 0, -d1x * d1z], [0, d1x**2 + d1z**2, 0], [-d1x * d1z, 0, d1x**2]])
    shift2 = m2 * np.array([[d2z**2, 0, -d2x * d2z], [0, d2x**2 + d2z**2, 0], [-d2x * d2z, 0, d2x**2]])
    assert j1.body.mass == pytest.approx(3.0, rel=0, abs=TOL)
    np.testing.assert_allclose(j1.body.com, com, rtol=0, atol=TOL)
    np.testing.assert_allclose(j1.body.inertia, I1 + I2 + shift1 + shift2, rtol=0, atol=TOL)
    np.testing.assert_allclose(c1 * m1 + c2 * m2, 3.0 * com, atol=TOL)  # the hand numbers agree

    np.testing.assert_allclose(j1.origin, [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.5], [0, 0, 0, 1]], atol=TOL)
    # j2 after 'mid': x + 0.4 and roll 90 deg, then z + 0.2 in the rolled frame, i.e. -y.
    np.testing.assert_allclose(j2.origin, [[1, 0, 0, 0.4], [0, 0, -1, -0.2], [0, 1, 0, 0], [0, 0, 0, 1]], atol=TOL)
    np.testing.assert_allclose(j2.axis, [0, 0, 1], atol=TOL)  # <axis xyz="0 0 2">, normalised
    assert (j2.body.mass, j2.type) == (0.5, "prismatic")
    np.testing.assert_allclose(j2.body.com, [0, 0, 0.05], atol=TOL)
    np.testing.assert_allclose(chain.tip, [[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0.1], [0, 0, 0, 1]], atol=TOL)
    assert chain.base_body.mass == 0.0  # the base has no <inertial>
    assert (j1.lower, j1.upper, j1.effort, j1.velocity, j1.damping) == (-1.5, 1.25, 10.0, 2.0, 0.1)
    assert (j2.lower, j2.upper, j2.effort, j2.velocity, j2.damping) == (0.0, 0.3, 50.0, 0.5, 0.0)


def refusal(path, base="base", tip="l2", **kw):
    with pytest.raises(SpecError) as e:
        read_chain(path, base, tip, **kw)
    assert Path(path).name in str(e.value)  # the message names the file
    return e.value.problems


def one_problem_with(path, *words, base="base", tip="l2"):
    problems = refusal(path, base, tip)
    assert len(problems) == 1, problems
    for w in words:
        assert w in problems[0], problems[0]
    return problems[0]


def test_refuses_a_missing_file(tmp_path):
    one_problem_with(tmp_path / "absent.urdf", "file not found")


def test_refuses_malformed_xml():
    one_problem_with(DATA / "malformed.urdf", "not valid XML", "line")


def test_refuses_a_negative_mass():
    one_problem_with(DATA / "negative_mass.urdf", "link 'l1'", "<mass>", "negative")


def test_refuses_an_inertia_not_positive_semidefinite():
    one_problem_with(DATA / "inertia_not_psd.urdf", "link 'l2'", "<inertia>", "positive semi-definite", "-1")


def test_refuses_a_zero_axis():
    one_problem_with(DATA / "zero_axis.urdf", "joint 'j2'", "<axis>", "zero length")


@pytest.mark.parametrize("kind", ["floating", "planar"])
def test_refuses_an_unsupported_joint_on_the_chain(kind):
    one_problem_with(DATA / f"{kind}_on_chain.urdf", "joint 'j1'", repr(kind), "not supported")


def test_refuses_a_joint_type_urdf_does_not_define():
    one_problem_with(DATA / "unknown_joint_type.urdf", "joint 'j1'", "'ball'", "not a URDF joint type")


def test_refuses_base_and_tip_not_in_the_urdf():
    problems = refusal(DATA / "two_link_fixed.urdf", "nope", "nada", where="arms[1]")
    assert len(problems) == 2, problems
    assert "arms[1].base_link" in problems[0] and "'nope'" in problems[0]
    assert "arms[1].tip_link" in problems[1] and "'nada'" in problems[1]


def test_refuses_a_tip_not_below_the_base():
    one_problem_with(DATA / "two_link_fixed.urdf", "no chain", "'l2'", "'l1'", "not below", base="l2", tip="l1")
    # Siblings: the fingers hang from the hand side by side.
    one_problem_with(PANDA, "not below", base="panda_leftfinger", tip="panda_rightfinger")


def test_refuses_a_chain_without_movable_joints():
    one_problem_with(DATA / "two_link_fixed.urdf", "no movable joint", base="l2", tip="tool")


def test_refuses_a_mimic_joint_on_the_chain():
    one_problem_with(PANDA, "joint 'panda_finger_joint2'", "<mimic>", base="panda_hand", tip="panda_rightfinger")


def test_collects_every_problem():
    problems = refusal(DATA / "several_problems.urdf")
    assert len(problems) == 4, problems
    text = "\n".join(problems)
    for words in [("link 'l1'", "<mass>"), ("link 'l2'", "<inertia>"), ("joint 'j1'", "<axis>"),
                  ("joint 'j2'", "<origin>", "'0.4 zero 0'")]:
        assert any(all(w in p for w in words) for p in problems), (words, text)
