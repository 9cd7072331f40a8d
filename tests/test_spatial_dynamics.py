"""The spatial arm terms of coopdyn_derive.spatial.dynamics against Pinocchio (an independent
implementation of the same rigid-body algorithms) and against physics: finite differences of the
tip pose and of J qd, and the power of the Coriolis terms.

The bundled Panda (panda_link0 -> panda_hand, fingers locked) and UR5 (base_link -> tool0), a
Panda chain ending in a prismatic finger, and random arms with unaligned axes and no quarter turns
(every code path of the derivation), each at random q, qd, base poses and gravity directions.
"""
from __future__ import annotations

import dataclasses

import numpy as np
import pinocchio as pin
import pytest

import spatial_reference as sr
from coopdyn.core.errors import SpecError
from coopdyn_derive.spatial import dynamics as dyn

RTOL = 1e-10
STATE = ("q", "qd", "base_pos", "base_rpy", "gravity", "damping", "rotor")


def rel_err(got, ref):
    """max |got - ref| over max |ref| (the quantity's scale; entries near zero make an
    entry-wise relative error meaningless)."""
    got, ref = np.asarray(got), np.asarray(ref)
    assert got.shape == ref.shape
    return float(np.max(np.abs(got - ref)) / max(np.max(np.abs(ref)), 1e-300))


def assert_matches_pinocchio(fn, model, base, tip, inputs, rtol=RTOL):
    got = sr.evaluate(fn, inputs)
    ref = sr.reference_terms(model, base, tip, **{k: inputs[k] for k in STATE})
    errs = {k: rel_err(got[k], ref[k]) for k in ref}
    assert max(errs.values()) < rtol, errs


@pytest.fixture(scope="module", params=list(sr.ARMS))
def arm(request):
    return sr.arm_chain(request.param)


@pytest.mark.parametrize("params", dyn.PARAMS)
def test_bundled_arms_match_pinocchio(arm, params):
    chain, model, base, tip = arm
    fn = dyn.arm_terms(chain, params=params)
    rng = np.random.default_rng(11)
    for _ in range(5):
        inputs = sr.random_inputs(chain, rng)
        inputs["inertial"] = dyn.inertial_values(chain)
        assert_matches_pinocchio(fn, model, base, tip, inputs)


def test_unsnapped_constants_match_pinocchio_to_rounding(arm):
    """snap=0 keeps the file's numbers: the 1e-12 differences snapping allows for the UR5's
    1.57079632679 quarter turns are gone, only rounding is left."""
    chain, model, base, tip = arm
    fn = dyn.arm_terms(chain, snap=0.0)
    rng = np.random.default_rng(12)
    for _ in range(3):
        assert_matches_pinocchio(fn, model, base, tip, sr.random_inputs(chain, rng), rtol=1e-13)


def test_snapping_fewer_instructions_same_terms(arm):
    chain = arm[0]
    snapped, exact = dyn.arm_terms(chain), dyn.arm_terms(chain, snap=0.0)
    assert dyn.instruction_count(snapped) < dyn.instruction_count(exact)
    inputs = sr.random_inputs(chain, np.random.default_rng(13))
    a, b = sr.evaluate(snapped, inputs), sr.evaluate(exact, inputs)
    assert max(rel_err(a[k], b[k]) for k in dyn.OUTPUTS) < 1e-10


def test_symbolic_inertials_are_used(arm):
    """A payload on the last body and a lighter first body, given at run time, against
    Pinocchio's model changed the same way."""
    chain, model, base, tip = arm
    fn = dyn.arm_terms(chain, params="symbolic")
    changed = pin.Model(model)
    n = chain.n
    last, first = changed.inertias[n], changed.inertias[1]
    changed.inertias[n] = last + pin.Inertia(1.5, np.array([0.01, -0.02, 0.05]), np.diag([2e-3, 3e-3, 1e-3]))
    changed.inertias[1] = pin.Inertia(0.5 * first.mass, first.lever + 0.01, 0.7 * first.inertia)
    changed_chain = sr.chain_from_pinocchio(changed, tip, base, source="changed")
    rng = np.random.default_rng(14)
    for _ in range(3):
        inputs = sr.random_inputs(chain, rng)
        inputs["inertial"] = dyn.inertial_values(changed_chain)
        assert_matches_pinocchio(fn, changed, base, tip, inputs)
    # and the nominal inertials do not match the changed model
    inputs["inertial"] = dyn.inertial_values(chain)
    got = sr.evaluate(fn, inputs)
    ref = sr.reference_terms(changed, base, tip, **{k: inputs[k] for k in STATE})
    assert rel_err(got["H"], ref["H"]) > 1e-3


def test_panda_to_a_prismatic_finger_matches_pinocchio():
    """panda_link0 -> panda_leftfinger: seven revolute joints and the prismatic finger joint
    (the other finger locked)."""
    model = pin.buildModelFromUrdf(sr.urdf_path("panda.urdf"))
    model = pin.buildReducedModel(model, [model.getJointId("panda_finger_joint2")], pin.neutral(model))
    chain = sr.chain_from_pinocchio(model, "panda_leftfinger", "panda_link0", source="panda.urdf")
    assert [j.type for j in chain.joints] == ["revolute"] * 7 + ["prismatic"]
    fn = dyn.arm_terms(chain)
    rng = np.random.default_rng(15)
    for _ in range(3):
        inputs = sr.random_inputs(chain, rng)
        inputs["q"][-1] = rng.uniform(0, 0.04)
        assert_matches_pinocchio(fn, model, "panda_link0", "panda_leftfinger", inputs)


@pytest.mark.parametrize("seed", range(4))
def test_random_arms_match_pinocchio(seed):
    """Unaligned axes, prismatic joints, joint origins and tip without quarter turns, a base frame
    off the universe: the general paths (Rodrigues rotations, dense transforms)."""
    rng = np.random.default_rng(100 + seed)
    model, base, tip = sr.random_arm_model(rng, n=5 + seed % 3)
    chain = sr.chain_from_pinocchio(model, tip, base, source=f"random arm {seed}")
    for params in dyn.PARAMS:
        fn = dyn.arm_terms(chain, params=params)
        for _ in range(2):
            inputs = sr.random_inputs(chain, rng)
            inputs["inertial"] = dyn.inertial_values(chain)
            assert_matches_pinocchio(fn, model, base, tip, inputs)


def test_h_by_rnea_columns_matches_pinocchio_and_costs_more(arm):
    chain, model, base, tip = arm
    fn = dyn.arm_terms(chain, h_algorithm="rnea_columns")
    inputs = sr.random_inputs(chain, np.random.default_rng(16))
    assert_matches_pinocchio(fn, model, base, tip, inputs)
    crba = dyn.arm_terms(chain)
    assert dyn.instruction_count(crba, ["H"]) < dyn.instruction_count(fn, ["H"])


def test_continuous_joint_is_a_revolute_one(arm):
    chain = arm[0]
    cont = dataclasses.replace(chain, joints=(dataclasses.replace(chain.joints[0], type="continuous"),) + chain.joints[1:])
    inputs = sr.random_inputs(chain, np.random.default_rng(17))
    a, b = sr.evaluate(dyn.arm_terms(chain), inputs), sr.evaluate(dyn.arm_terms(cont), inputs)
    assert all(np.array_equal(a[k], b[k]) for k in dyn.OUTPUTS)


# --- physics: finite differences and power ---------------------------------------------------

def _vee(S):
    return 0.5 * np.array([S[2, 1] - S[1, 2], S[0, 2] - S[2, 0], S[1, 0] - S[0, 1]])


def test_jacobian_is_the_derivative_of_the_tip_pose(arm):
    """J[:3] = dp/dq, J[3:] = vee(dR/dq R^T), by central differences."""
    chain = arm[0]
    fn = dyn.arm_terms(chain)
    rng = np.random.default_rng(21)
    h = 1e-6
    for _ in range(3):
        inputs = sr.random_inputs(chain, rng)
        out = sr.evaluate(fn, inputs)
        J, R = out["J"], out["R"]
        fd = np.zeros_like(J)
        for k in range(chain.n):
            plus, minus = dict(inputs), dict(inputs)
            plus["q"] = inputs["q"] + h * np.eye(chain.n)[k]
            minus["q"] = inputs["q"] - h * np.eye(chain.n)[k]
            op, om = sr.evaluate(fn, plus), sr.evaluate(fn, minus)
            fd[:3, k] = (op["p"] - om["p"]) / (2 * h)
            fd[3:, k] = _vee((op["R"] - om["R"]) / (2 * h) @ R.T)
        assert rel_err(J, fd) < 1e-7


def test_jdot_qd_is_the_time_derivative_of_j_qd(arm):
    """Along q(t) = q + t qd (qdd = 0): d/dt (J(q(t)) qd) at t = 0, by central differences."""
    chain = arm[0]
    fn = dyn.arm_terms(chain)
    rng = np.random.default_rng(22)
    h = 1e-6
    for _ in range(3):
        inputs = sr.random_inputs(chain, rng)
        plus, minus = dict(inputs), dict(inputs)
        plus["q"], minus["q"] = inputs["q"] + h * inputs["qd"], inputs["q"] - h * inputs["qd"]
        fd = (sr.evaluate(fn, plus)["J"] - sr.evaluate(fn, minus)["J"]) @ inputs["qd"] / (2 * h)
        assert rel_err(sr.evaluate(fn, inputs)["Jdq"], fd) < 1e-7


def test_coriolis_power_is_half_qd_hdot_qd(arm):
    """qd . (C(q, qd) - C(q, 0) - b qd) = 1/2 qd . Hdot qd: the velocity terms do no work beyond
    the change of the kinetic energy's metric (Hdot by central differences along qd). Terms that
    do no work at all (the gyroscopic w x I w) escape this check; the Pinocchio tests catch them."""
    chain = arm[0]
    fn = dyn.arm_terms(chain)
    rng = np.random.default_rng(23)
    h = 1e-6
    for _ in range(3):
        inputs = sr.random_inputs(chain, rng)
        qd = inputs["qd"]
        still = dict(inputs, qd=np.zeros(chain.n))
        plus, minus = dict(inputs, q=inputs["q"] + h * qd), dict(inputs, q=inputs["q"] - h * qd)
        Hdot = (sr.evaluate(fn, plus)["H"] - sr.evaluate(fn, minus)["H"]) / (2 * h)
        C, G = sr.evaluate(fn, inputs)["C"], sr.evaluate(fn, still)["C"]
        lhs = qd @ (C - G - inputs["damping"] * qd)
        rhs = 0.5 * qd @ Hdot @ qd
        assert abs(lhs - rhs) < 1e-7 * max(abs(rhs), np.abs(C - G).max())


# --- the compiled C ---------------------------------------------------------------------------

@pytest.mark.slow
def test_compiled_c_matches_the_casadi_function(arm, tmp_path):
    chain = arm[0]
    fn = dyn.arm_terms(chain, name="arm_terms_check")
    inputs = sr.random_inputs(chain, np.random.default_rng(31))
    diff, _, _ = sr.compile_and_time(fn, inputs, iters=10, workdir=str(tmp_path))
    assert diff < 1e-12


# --- bad input --------------------------------------------------------------------------------

def test_bad_chain_is_reported_with_every_problem(arm):
    chain = arm[0]
    j0, j1 = chain.joints[0], chain.joints[1]
    bad = dataclasses.replace(chain, joints=(
        dataclasses.replace(j0, axis=np.array([0.0, 0.0, 2.0])),
        dataclasses.replace(j1, type="planar", body=dataclasses.replace(j1.body, mass=-1.0)),
    ) + chain.joints[2:])
    with pytest.raises(SpecError) as e:
        dyn.arm_terms(bad)
    msg = str(e.value)
    assert chain.source in msg and len(e.value.problems) == 3
    assert f"joint {j0.name!r}: axis expected a unit 3-vector" in msg
    assert f"joint {j1.name!r}: type expected one of" in msg and "'planar'" in msg
    assert f"joint {j1.name!r} body: mass expected" in msg


def test_bad_origin_is_reported(arm):
    chain = arm[0]
    T = np.array(chain.joints[0].origin)
    T[:3, :3] *= 1.1
    bad = dataclasses.replace(chain, joints=(dataclasses.replace(chain.joints[0], origin=T),) + chain.joints[1:])
    with pytest.raises(SpecError, match="origin: expected a proper rotation"):
        dyn.arm_terms(bad)


@pytest.mark.parametrize("kw, match", [({"params": "numeric"}, "params expected one of"),
                                       ({"snap": -1.0}, "snap expected a tolerance"),
                                       ({"h_algorithm": "aba"}, "h_algorithm expected one of")])
def test_bad_options_are_reported(arm, kw, match):
    with pytest.raises(ValueError, match=match):
        dyn.arm_terms(arm[0], **kw)


def test_interface(arm):
    chain = arm[0]
    n = chain.n
    fn = dyn.arm_terms(chain, params="symbolic")
    assert fn.name_in() == list(dyn.INPUTS) + ["inertial"] and fn.name_out() == list(dyn.OUTPUTS)
    assert [fn.size_in(i) for i in range(fn.n_in())] == [(n, 1), (n, 1), (3, 1), (3, 1), (3, 1), (n, 1), (n, 1), (10 * n, 1)]
    assert [fn.size_out(i) for i in range(fn.n_out())] == [(3, 1), (9, 1), (6, n), (6, 1), (n, n), (n, 1)]
    assert len(dyn.inertial_names(chain)) == 10 * n == len(dyn.inertial_values(chain))
    assert dyn.inertial_names(chain)[10] == f"{chain.joints[1].name}.mass"
    assert dyn.inertial_values(chain)[10] == chain.joints[1].body.mass


def test_nominal_inputs_are_the_chains_and_match_pinocchio(arm):
    """The base at the world origin, gravity down, the URDF's damping (the Panda's 0.003 N m s)."""
    chain, model, base, tip = arm
    nominal = dyn.nominal_inputs(chain)
    assert np.array_equal(nominal["damping"], model.damping)
    if chain.source == "panda.urdf":
        assert np.allclose(nominal["damping"], 0.003)
    fn = dyn.arm_terms(chain, params="symbolic")
    rng = np.random.default_rng(41)
    inputs = dict(nominal, q=rng.uniform(-2, 2, chain.n), qd=rng.normal(0, 1, chain.n))
    assert_matches_pinocchio(fn, model, base, tip, inputs)
    assert np.allclose(pin.Model(model).gravity.linear, nominal["gravity"])
