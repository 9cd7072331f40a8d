"""The spatial system file (`coopdyn.model.spatial.spec`) and the NumPy kinematics it uses
(`coopdyn.model.spatial.kinematics`).

* Kinematics: tip pose and world-frame Jacobian against Pinocchio (the bundled Panda and UR5 as
  read by the URDF reader, and random arms with unaligned and prismatic joints), and the Jacobian
  against central differences of the tip pose.
* The two-UR5 test system (tests/data/spatial/two_ur5_bar.toml) loads; its grasps close by
  Pinocchio's forward kinematics; the defaults come from the URDF (read here with Pinocchio).
* Every refusal, with its message: URDF missing or invalid, wrong lengths, a bad object inertia,
  a rigid grasp on too few joints, planar beside spatial arms, unknown fields, an initial state
  that does not assemble, bad or singular independent joints.
* Default independent joints: the best-conditioned choice, by an exhaustive search over
  Pinocchio's Jacobian (Panda weld: 7 joints, 6 rows; UR5 point grasp: 6 joints, 3 rows).
* param_names / param_vector: the contract's names, one value each, the file's numbers at them.
"""
from __future__ import annotations

import copy
import hashlib
import itertools
import json
import math
import tomllib
import warnings
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from coopdyn.core.errors import SpecError
from coopdyn.model.spatial import kinematics as kin
from coopdyn.model.spatial.spec import (SpatialSpec, is_spatial, param_names, spatial_spec_from_dict,
                                        spec_from_dict)
from coopdyn.model.spatial.urdf import LockedJointWarning, read_chain
from spatial_reference import arm_model, chain_from_pinocchio, random_arm_model, reference_terms

DATA = Path(__file__).resolve().parent / "data"
SYSTEM = DATA / "spatial" / "two_ur5_bar.toml"
URDF_FROM_TESTS = "../../../runtime/systems/urdf/"  # the bundled URDFs, relative to tests/data/spatial


def load(path=SYSTEM):
    with open(path, "rb") as f:
        return tomllib.load(f)


def build(data, source=SYSTEM):
    return spatial_spec_from_dict(data, str(source))


def problems_of(data, source=SYSTEM):
    with pytest.raises(SpecError) as e:
        build(data, source)
    assert e.value.source == str(source)
    return e.value.problems


def one_problem(data, *fragments):
    """The single problem of `data`, checked to contain every fragment."""
    probs = problems_of(data)
    assert len(probs) == 1, probs
    for f in fragments:
        assert f in probs[0], (f, probs[0])
    return probs[0]


def read(arm):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LockedJointWarning)
        model, base, tip, path = arm_model(arm)
        return read_chain(path, base, tip), model, base, tip


# ---- kinematics ---------------------------------------------------------------------------------

@pytest.mark.parametrize("arm", ["panda", "ur5"])
def test_tip_pose_and_jacobian_match_pinocchio_on_bundled_arms(arm):
    chain, model, base, tip = read(arm)
    rng = np.random.default_rng(1)
    for _ in range(5):
        q = rng.uniform(-np.pi, np.pi, chain.n)
        bp, br = rng.normal(0, 1, 3), rng.uniform(-np.pi, np.pi, 3)
        ref = reference_terms(model, base, tip, q, np.zeros(chain.n), bp, br, np.zeros(3),
                              np.zeros(chain.n), np.zeros(chain.n))
        p, R = kin.tip_pose(chain, q, bp, br)
        np.testing.assert_allclose(p, ref["p"], atol=1e-12)
        np.testing.assert_allclose(R, ref["R"], atol=1e-12)
        np.testing.assert_allclose(kin.tip_jacobian(chain, q, bp, br), ref["J"], atol=1e-12)


def test_tip_pose_and_jacobian_match_pinocchio_on_random_arms():
    rng = np.random.default_rng(2)
    kinds = set()
    for _ in range(6):
        model, base, tip = random_arm_model(rng, n=int(rng.integers(3, 8)))
        chain = chain_from_pinocchio(model, tip, base)
        kinds |= {j.type for j in chain.joints}
        q = rng.uniform(-1.5, 1.5, chain.n)
        bp, br = rng.normal(0, 1, 3), rng.uniform(-np.pi, np.pi, 3)
        z = np.zeros(chain.n)
        ref = reference_terms(model, base, tip, q, z, bp, br, np.zeros(3), z, z)
        p, R = kin.tip_pose(chain, q, bp, br)
        np.testing.assert_allclose(p, ref["p"], atol=1e-11)
        np.testing.assert_allclose(R, ref["R"], atol=1e-11)
        np.testing.assert_allclose(kin.tip_jacobian(chain, q, bp, br), ref["J"], atol=1e-11)
    assert kinds == {"revolute", "prismatic"}


def test_jacobian_is_the_derivative_of_the_tip_pose():
    rng = np.random.default_rng(3)
    model, base, tip = random_arm_model(rng, n=7)
    for chain in (chain_from_pinocchio(model, tip, base), read("panda")[0]):
        q = rng.uniform(-1, 1, chain.n)
        bp, br = rng.normal(0, 1, 3), rng.uniform(-np.pi, np.pi, 3)
        J = kin.tip_jacobian(chain, q, bp, br)
        h = 1e-6
        for i in range(chain.n):
            dq = np.zeros(chain.n)
            dq[i] = h
            (pp, Rp), (pm, Rm) = kin.tip_pose(chain, q + dq, bp, br), kin.tip_pose(chain, q - dq, bp, br)
            _, R = kin.tip_pose(chain, q, bp, br)
            W = (Rp - Rm) / (2 * h) @ R.T  # the skew matrix of the angular velocity
            np.testing.assert_allclose((pp - pm) / (2 * h), J[:3, i], atol=1e-8)
            np.testing.assert_allclose([W[2, 1], W[0, 2], W[1, 0]], J[3:, i], atol=1e-8)


def test_kinematics_refuses_wrong_sizes():
    chain = read("ur5")[0]
    with pytest.raises(ValueError, match="q has 5 entries, expected 6"):
        kin.tip_pose(chain, np.zeros(5))
    with pytest.raises(ValueError, match="3 entries each"):
        kin.tip_jacobian(chain, np.zeros(6), [0.0, 0.0])


def test_rpy_quaternion_and_rotation_angle_against_pinocchio():
    rng = np.random.default_rng(4)
    for _ in range(20):
        rpy = rng.uniform(-np.pi, np.pi, 3)
        R = pin.rpy.rpyToMatrix(*rpy)
        quat = pin.Quaternion(R)
        ref = np.array([quat.w, quat.x, quat.y, quat.z])
        ref = ref if ref[0] >= 0 else -ref
        np.testing.assert_allclose(kin.rpy_quaternion(rpy), ref, atol=1e-12)
        R2 = pin.rpy.rpyToMatrix(*rng.uniform(-np.pi, np.pi, 3))
        assert math.isclose(kin.rotation_angle(R.T @ R2), np.linalg.norm(pin.log3(R.T @ R2)), abs_tol=1e-9)


# ---- the valid file -------------------------------------------------------------------------------

def test_two_ur5_file_loads_and_its_grasps_close_by_pinocchio():
    data = load()
    assert is_spatial(data)
    spec = build(data)
    assert isinstance(spec, SpatialSpec)
    assert (spec.n_arms, spec.n_joints, spec.joint_offsets, spec.grasps) == (2, 12, (0, 6), ("rigid", "flexible"))
    model, base, tip, _ = arm_model("ur5")
    p_obj = np.array(data["initial"]["position"])
    R_obj = pin.rpy.rpyToMatrix(*np.radians(data["initial"]["rpy_deg"]))
    for a_raw, a in zip(data["arms"], spec.arms):
        q = np.radians(a_raw["initial_joints_deg"])
        z = np.zeros(6)
        ref = reference_terms(model, base, tip, q, z, a_raw["base"], np.radians(a_raw.get("base_rpy_deg", [0, 0, 0])),
                              np.zeros(3), z, z)
        g = a_raw["grasp"]
        np.testing.assert_allclose(ref["p"], p_obj + R_obj @ np.array(g["point"]), atol=1e-4)
        Rg = R_obj @ pin.rpy.rpyToMatrix(*np.radians(g["rpy_deg"]))
        assert np.linalg.norm(pin.log3(ref["R"].T @ Rg)) < 1e-5
        assert a.independent_joints == ()  # 6 joints, 6 weld rows
        assert a.urdf_sha256 == hashlib.sha256((SYSTEM.parent / a_raw["urdf"]).read_bytes()).hexdigest()
    # the right arm names no base_link: the URDF's root link
    assert spec.arms[1].base_link == "world" and spec.arms[0].base_link == "base_link"
    # defaults from the URDF: torque limits of <limit effort> (Pinocchio's), no damping in the UR5
    np.testing.assert_allclose(spec.arms[0].torque_limits, model.effortLimit)
    assert spec.arms[1].joint_damping == (0.0,) * 6 and spec.arms[1].rotor_inertias == (0.0,) * 6
    np.testing.assert_allclose(spec.torque_limits(), np.r_[model.effortLimit, [100.0] * 3, [20.0] * 3])
    np.testing.assert_allclose(spec.initial_joints(),
                               np.radians(data["arms"][0]["initial_joints_deg"] + data["arms"][1]["initial_joints_deg"]))
    assert spec.coordinate_names() == [f"theta_{i}{j}" for i in (1, 2) for j in range(1, 7)] + \
        ["x", "y", "z", "qw", "qx", "qy", "qz"]
    np.testing.assert_allclose(spec.initial_pose(), [0.5, 0.0, 0.45, 1.0, 0.0, 0.0, 0.0])
    assert (spec.nq, spec.nv, spec.initial_q().shape) == (19, 18, (19,))


def test_spec_is_frozen_and_json_able_with_hashes():
    data = load()
    spec = build(data)
    with pytest.raises(AttributeError):
        spec.object_mass = 1.0
    with pytest.raises(AttributeError):
        spec.arms[0].grasp.kind = "point"
    st = spec.structure()
    assert json.loads(json.dumps(st)) == st and st["family"] == "spatial"
    assert [a["n_joints"] for a in st["arms"]] == [6, 6] and [a["kind"] for a in st["arms"]] == ["weld", "weld"]
    json.dumps(spec.to_dict())
    # the description is the file's form (plus the source and each URDF's hash): it reads back
    desc = json.loads(json.dumps(spec.to_dict()))
    assert desc.pop("source") == str(SYSTEM)
    for a in desc["arms"]:
        assert len(a.pop("urdf_sha256")) == 64
    again = build(desc)
    assert again.content_hash() == spec.content_hash()
    np.testing.assert_allclose(again.param_vector(), spec.param_vector())
    # a number changes the content, not the structure; a grasp kind changes both
    d2 = copy.deepcopy(data)
    d2["object"]["mass"] = 4.0
    s2 = build(d2)
    assert s2.structure_hash() == spec.structure_hash() and s2.content_hash() != spec.content_hash()
    d3 = copy.deepcopy(data)
    d3["arms"][1]["grasp"] = {"point": [0.0, -0.3, 0.0], "type": "flexible", "stiffness": 1e4, "damping": 50.0}
    s3 = build(d3)
    assert s3.structure_hash() != spec.structure_hash()
    assert spec_from_dict(data, str(SYSTEM)) == spec  # the family's entry point, base_dir from the source


# ---- refusals -------------------------------------------------------------------------------------

def test_missing_urdf_is_named_with_the_arm_field():
    d = load()
    d["arms"][1]["urdf"] = "no_such_file.urdf"
    one_problem(d, "field 'arms[1].urdf'", "no_such_file.urdf", "file not found")


def test_invalid_urdf_and_missing_tip_link_are_reported_with_the_arm_field():
    d = load()
    d["arms"][0]["urdf"] = "../urdf/malformed.urdf"
    one_problem(d, "field 'arms[0].urdf'", "not valid XML")
    d = load()
    d["arms"][0]["tip_link"] = "no_such_link"
    one_problem(d, "field 'arms[0].urdf'", "arms[0].tip_link: link 'no_such_link' is not in the URDF")
    d = load()
    del d["arms"][0]["tip_link"]
    one_problem(d, "field 'arms[0].tip_link': missing")


def test_wrong_lengths_are_each_named():
    d = load()
    d["arms"][0]["initial_joints_deg"] = [0.0] * 5
    d["arms"][1]["joint_damping"] = [0.1] * 7
    d["initial"]["position"] = [0.5, 0.0]
    d["initial"]["rpy_deg"] = [0.0, 0.0, 0.0, 0.0]
    d["arms"][0]["base"] = [0.0, 0.45]
    d["arms"][1]["base_rpy_deg"] = [0.0]
    d["arms"][0]["grasp"]["rpy_deg"] = [180.0, 0.0]
    d["arms"][1]["grasp"]["point"] = [0.0, -0.3]
    probs = problems_of(d)
    expected = {"arms[0].initial_joints_deg": "6 numbers (one per movable joint", "arms[1].joint_damping": "6 numbers",
                "initial.position": "a list of 3", "initial.rpy_deg": "a list of 3", "arms[0].base": "a list of 3",
                "arms[1].base_rpy_deg": "a list of 3", "arms[0].grasp.rpy_deg": "a list of 3",
                "arms[1].grasp.point": "a list of 3"}
    assert len(probs) == len(expected), probs
    for fld, what in expected.items():
        hits = [p for p in probs if p.startswith(f"field '{fld}'")]
        assert len(hits) == 1 and what in hits[0], (fld, probs)


@pytest.mark.parametrize("inertia, fragment", [
    ([[0.25, 0.01, 0.0], [0.0, 0.01, 0.0], [0.0, 0.0, 0.25]], "a symmetric matrix"),
    ([[0.25, 0.0, 0.0], [0.0, -0.01, 0.0], [0.0, 0.0, 0.25]], "a positive definite matrix (eigenvalues -0.01"),
    ([[1.0, 1.0, 0.0], [1.0, 1.0, 0.0], [0.0, 0.0, 1.0]], "a positive definite matrix (eigenvalues 0,"),
    ([0.25, 0.01, 0.25], "a 3 x 3 matrix"),
])
def test_object_inertia_must_be_symmetric_positive_definite(inertia, fragment):
    d = load()
    d["object"]["inertia"] = inertia
    one_problem(d, "field 'object.inertia'", fragment)


def _two_link_system(grasp_type, kind="point"):
    """One arm of tests/data/urdf/two_link_fixed.urdf (a revolute and a prismatic joint) holding an
    object whose grasp point sits on its tip (placed by Pinocchio's forward kinematics)."""
    path = DATA / "urdf" / "two_link_fixed.urdf"
    model = pin.buildModelFromUrdf(str(path))
    data = model.createData()
    q = np.array([0.3, 0.1])
    pin.framesForwardKinematics(model, data, q)
    tip = data.oMf[model.getFrameId("tool")]
    grasp = {"point": [0.1, 0.0, 0.0], "type": grasp_type, "kind": kind, "stiffness": 1e3, "damping": 10.0}
    if kind == "weld":
        grasp |= {"rpy_deg": np.degrees(pin.rpy.matrixToRpy(tip.rotation)).tolist(), "rot_stiffness": 10.0,
                  "rot_damping": 1.0}
    return {"name": "one_two_link", "gravity": [0.0, 0.0, -9.81],
            "object": {"mass": 1.0, "inertia": [[0.01, 0, 0], [0, 0.01, 0], [0, 0, 0.01]]},
            "initial": {"position": (tip.translation - [0.1, 0.0, 0.0]).tolist(), "assembly_tolerance": 1e-6},
            "arms": [{"urdf": "../urdf/two_link_fixed.urdf", "tip_link": "tool", "base": [0.0, 0.0, 0.0],
                      "initial_joints_deg": [math.degrees(q[0]), q[1]], "grasp": grasp}]}


def test_rigid_grasp_needs_as_many_joints_as_rows_flexible_is_allowed():
    one_problem(_two_link_system("rigid"), "field 'arms[0].grasp.type'", "a rigid point grasp has 3 constraint rows",
                "has 2 joint(s), too few to hold it rigidly")
    one_problem(_two_link_system("rigid", "weld"), "field 'arms[0].grasp.type'", "rigid weld grasp has 6")
    for kind in ("point", "weld"):
        spec = build(_two_link_system("flexible", kind))
        a = spec.arms[0]
        assert not a.can_be_rigid and a.independent_joints == ()
        # the prismatic joint's initial value is in metres, not degrees
        assert a.initial_joints == pytest.approx((0.3, 0.1))
        assert spec.to_dict()["arms"][0]["initial_joints_deg"] == pytest.approx([math.degrees(0.3), 0.1])


def test_planar_arm_beside_spatial_arms_is_refused():
    d = load()
    d["arms"].append({"base": [1.0, 0.0], "link_lengths": [0.5, 0.5], "link_masses": [1.0, 1.0],
                      "link_inertias": [0.1, 0.1], "initial_joints_deg": [0.0, 0.0],
                      "grasp": {"point": [0.1, 0.0], "type": "rigid"}})
    probs = problems_of(d)
    assert any(p.startswith("field 'arms[2].link_lengths': a planar arm") and "all planar or all spatial" in p
               for p in probs), probs
    assert not is_spatial(d)


def test_unknown_fields_are_named_at_every_level():
    d = load()
    d["colour"] = "red"
    d["arms"][0]["gear_ratio"] = 100
    d["arms"][1]["grasp"]["angle_deg"] = 3.0
    d["initial"]["phi_deg"] = 0.0
    probs = problems_of(d)
    for fld in ("colour", "arms[0].gear_ratio", "arms[1].grasp.angle_deg", "initial.phi_deg"):
        assert any(p.startswith(f"field '{fld}': unknown field") for p in probs), (fld, probs)
    assert len(probs) == 4, probs


def test_point_grasp_refuses_weld_fields_and_weld_needs_rpy():
    d = load()
    d["arms"][0]["grasp"]["kind"] = "point"
    d["arms"][1]["grasp"].pop("rpy_deg")
    probs = problems_of(d)
    assert sum("only a weld grasp (kind = 'weld') takes it" in p for p in probs) == 3, probs
    assert any(p.startswith("field 'arms[1].grasp.rpy_deg': missing (required for a weld") for p in probs), probs


def test_unassembled_position_names_the_arm_and_the_residual():
    d = load()
    d["initial"]["position"] = [0.5, 0.0, 0.46]
    probs = problems_of(d)
    assert len(probs) == 2, probs
    for i, nm in ((0, "left"), (1, "right")):
        p = [p for p in probs if p.startswith(f"field 'arms[{i}].initial_joints_deg'")][0]
        assert f"arm {i + 1} ('{nm}') does not assemble" in p and "tolerance initial.assembly_tolerance = 0.001 m" in p
        # the tip is 0.01 m below the target: residual tip - target = (0, 0, -0.01)
        dist = float(p.split("' is ")[1].split(" m from")[0])
        assert dist == pytest.approx(0.01, abs=2e-5)
        res = [float(x) for x in p.split("tip - target = [")[1].split("]")[0].split(",")]
        np.testing.assert_allclose(res, [0.0, 0.0, -0.01], atol=2e-5)


def test_weld_orientation_must_close_within_one_degree():
    d = load()
    d["arms"][0]["grasp"]["rpy_deg"] = [180.5, 0.0, 0.0]
    build(d)  # half a degree: assembles
    d["arms"][0]["grasp"]["rpy_deg"] = [180.0, 0.0, 2.0]
    one_problem(d, "field 'arms[0].initial_joints_deg'", "arm 1 ('left') does not assemble", "turned 2 deg",
                    "tolerance 1 deg")


def _ur5_point_system():
    d = load()
    for a in d["arms"]:
        a["grasp"] = {"point": a["grasp"]["point"], "type": "rigid"}
    return d


def test_given_independent_joints_are_checked():
    cases = [([1, 2, 7], "distinct joint numbers in 1..6"), ([1, 1, 2], "distinct joint numbers in 1..6"),
             ([1, 2], "3 joint(s): 6 joints minus 3 point constraint rows"), ("1,2,3", "a list of joint numbers")]
    for ij, fragment in cases:
        d = _ur5_point_system()
        d["arms"][0]["independent_joints"] = ij
        one_problem(d, "field 'arms[0].independent_joints'", fragment)
    d = load()
    d["arms"][0]["independent_joints"] = [1]
    one_problem(d, "field 'arms[0].independent_joints'", "0 joint(s): 6 joints minus 6 weld constraint rows")


def test_singular_given_independent_joints_are_refused_with_the_value():
    # independent 1, 2, 3 leaves the wrist to hold the tool0 point: joint 6 turns about an axis
    # through tool0, so its position column is zero and the dependent block is singular.
    d = _ur5_point_system()
    d["arms"][0]["independent_joints"] = [1, 2, 3]
    p = one_problem(d, "field 'arms[0].independent_joints'", "arm 1 ('left') with independent joints [1, 2, 3]",
                    "dependent joints [4, 5, 6] singular", "expected > 1e-06")
    sv = float(p.split("tip Jacobian ")[1].split(",")[0])
    assert sv < 1e-12
    d["arms"][0]["independent_joints"] = [4, 5, 6]
    assert build(d).arms[0].independent_joints == (3, 4, 5)


def test_rigid_arm_starting_at_a_singularity_is_refused():
    # a UR5 with wrist 2 at 0 has wrist 1 and wrist 3 axes parallel: the 6 x 6 Jacobian is singular
    model, base, tip, _ = arm_model("ur5")
    q = np.radians([10.0, -80.0, 70.0, -60.0, 0.0, 30.0])
    z = np.zeros(6)
    ref = reference_terms(model, base, tip, q, z, np.zeros(3), np.zeros(3), np.zeros(3), z, z)
    d = load()
    d["arms"] = d["arms"][:1]
    a = d["arms"][0]
    a.update(base=[0.0, 0.0, 0.0], base_rpy_deg=[0.0, 0.0, 0.0], initial_joints_deg=np.degrees(q).tolist())
    a["grasp"]["point"] = [0.0, 0.0, 0.0]
    a["grasp"]["rpy_deg"] = np.degrees(pin.rpy.matrixToRpy(ref["R"])).tolist()
    d["initial"]["position"] = ref["p"].tolist()
    one_problem(d, "field 'arms[0].initial_joints_deg'", "arm 1 ('left') starts at a singularity")
    a["grasp"]["type"] = "flexible"  # a flexible weld keeps its joints as coordinates
    build(d)


def test_several_problems_are_reported_at_once():
    d = load()
    d["object"]["mass"] = -1.0
    d["arms"][0]["urdf"] = "missing.urdf"
    d["arms"][1]["grasp"]["type"] = "sticky"
    d["gravity"] = [0.0, -9.81]
    probs = problems_of(d)
    for fld in ("object.mass", "arms[0].urdf", "arms[1].grasp.type", "gravity"):
        assert any(p.startswith(f"field '{fld}'") for p in probs), (fld, probs)


# ---- default independent joints ---------------------------------------------------------------------

def _best_by_pinocchio(J, n_ind):
    """(smallest singular value of the dependent columns) per choice of independent joints."""
    n = J.shape[1]
    return {ind: np.linalg.svd(np.delete(J, ind, axis=1), compute_uv=False)[-1]
            for ind in itertools.combinations(range(n), n_ind)}


def test_default_independent_joint_of_a_panda_weld_is_the_best_conditioned():
    model, base, tip, _ = arm_model("panda")
    q = np.radians([20.0, -40.0, 15.0, -130.0, 10.0, 95.0, 40.0])
    bp, br = np.array([0.0, 0.5, 0.0]), np.radians([0.0, 0.0, -30.0])
    z = np.zeros(7)
    ref = reference_terms(model, base, tip, q, z, bp, br, np.zeros(3), z, z)
    svs = _best_by_pinocchio(ref["J"], 1)
    ranked = sorted(svs, key=svs.get, reverse=True)
    assert svs[ranked[0]] > 1.05 * svs[ranked[1]]  # a clear winner, so the test can tell
    R_obj = pin.rpy.rpyToMatrix(0.1, -0.2, 0.3)
    g = np.array([0.0, 0.2, 0.05])
    data = {"name": "panda_weld", "gravity": [0.0, 0.0, -9.81],
            "object": {"mass": 2.0, "inertia": [[0.02, 0, 0], [0, 0.02, 0], [0, 0, 0.02]]},
            "initial": {"position": (ref["p"] - R_obj @ g).tolist(),
                        "rpy_deg": np.degrees([0.1, -0.2, 0.3]).tolist(), "assembly_tolerance": 1e-6},
            "arms": [{"urdf": URDF_FROM_TESTS + "panda.urdf", "base_link": "panda_link0", "tip_link": "panda_hand",
                      "base": bp.tolist(), "base_rpy_deg": np.degrees(br).tolist(),
                      "initial_joints_deg": np.degrees(q).tolist(),
                      "grasp": {"point": g.tolist(), "type": "rigid", "kind": "weld",
                                "rpy_deg": np.degrees(pin.rpy.matrixToRpy(R_obj.T @ ref["R"])).tolist()}}]}
    with pytest.warns(LockedJointWarning):
        spec = build(data)
    a = spec.arms[0]
    assert a.independent_joints == ranked[0] and not a.independent_given
    assert spec.to_dict()["arms"][0]["independent_joints"] == [ranked[0][0] + 1]
    assert spec.structure()["arms"][0]["independent"] == list(ranked[0])
    # damping from the Panda's <dynamics damping> (Pinocchio's reading)
    np.testing.assert_allclose(a.joint_damping, model.damping)


def test_default_independent_joints_of_a_ur5_point_grasp_are_the_best_conditioned():
    d = _ur5_point_system()
    spec = build(d)
    model, base, tip, _ = arm_model("ur5")
    for a_raw, a in zip(d["arms"], spec.arms):
        z = np.zeros(6)
        ref = reference_terms(model, base, tip, np.radians(a_raw["initial_joints_deg"]), z, a_raw["base"],
                              np.radians(a_raw.get("base_rpy_deg", [0, 0, 0])), np.zeros(3), z, z)
        svs = _best_by_pinocchio(ref["J"][:3], 3)
        best = max(svs.values())
        assert len(a.independent_joints) == 3
        assert svs[a.independent_joints] == pytest.approx(best, rel=1e-9)


# ---- parameters -----------------------------------------------------------------------------------

def test_param_names_follow_the_contract_and_match_the_vector():
    data = load()
    spec = build(data)
    names, vec = spec.param_names(), spec.param_vector()
    assert len(names) == len(set(names)) == vec.shape[0] == 10 + 2 * (16 + 12)
    assert names[:10] == ("m_obj", "I_obj.xx", "I_obj.yy", "I_obj.zz", "I_obj.xy", "I_obj.xz", "I_obj.yz",
                          "gravity_x", "gravity_y", "gravity_z")
    arm2 = [n for n in names if n.startswith("arm2.")]
    assert arm2[:16] == [f"arm2.{p}" for p in ("base_x", "base_y", "base_z", "base_roll", "base_pitch", "base_yaw",
                                                "grasp_x", "grasp_y", "grasp_z", "grasp_roll", "grasp_pitch",
                                                "grasp_yaw", "k", "d", "k_rot", "d_rot")]
    assert arm2[16:] == [f"arm2.joint_damping[{j}]" for j in range(1, 7)] + \
        [f"arm2.rotor_inertia[{j}]" for j in range(1, 7)]
    assert param_names(spec.structure()["arms"]) == names == param_names([6, 6])
    v = dict(zip(names, vec))
    left, right = data["arms"]
    expect = {"m_obj": 3.0, "I_obj.xx": 0.25, "I_obj.yy": 0.01, "I_obj.xy": 0.0, "gravity_z": -9.81,
              "arm1.base_y": 0.45, "arm2.base_y": -0.45, "arm1.grasp_y": 0.3, "arm2.grasp_y": -0.3,
              "arm1.grasp_roll": math.pi, "arm1.grasp_yaw": 0.0, "arm1.k": 2e4, "arm1.d": 100.0,
              "arm2.k_rot": 200.0, "arm2.d_rot": 2.0}
    expect |= {f"arm1.joint_damping[{j + 1}]": x for j, x in enumerate(left["joint_damping"])}
    expect |= {f"arm1.rotor_inertia[{j + 1}]": x for j, x in enumerate(left["rotor_inertias"])}
    expect |= {f"arm2.joint_damping[{j + 1}]": 0.0 for j in range(6)}
    for k, x in expect.items():
        assert v[k] == pytest.approx(x, abs=1e-15), k
    # an off-diagonal inertia entry and a base orientation land where their names say
    d = copy.deepcopy(data)
    d["object"]["inertia"] = [[0.25, 0.001, -0.002], [0.001, 0.01, 0.003], [-0.002, 0.003, 0.25]]
    v = dict(zip(names, build(d).param_vector()))
    assert (v["I_obj.xy"], v["I_obj.xz"], v["I_obj.yz"]) == (0.001, -0.002, 0.003)
