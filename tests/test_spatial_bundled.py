"""The bundled spatial systems (runtime/systems/two_panda_box.toml, three_ur5_plate.toml).

* Each loads with `coopdyn.load_spec` and is listed by `bundled_systems`.
* Assembled to 1e-6 m and rad at its initial joints by Pinocchio's forward kinematics (the URDF
  read by Pinocchio, fingers locked by ``buildReducedModel``), the grasp targets composed with
  Pinocchio's SE3; the Pandas' joints are the benchmark's (tests/bench/spatial_peers.py), the
  UR5s' tools point straight down.
* Joints at least 0.3 rad inside the URDF's limits (read by Pinocchio); the default independent
  joints leave a dependent Jacobian (Pinocchio's) of smallest singular value above the bound
  the files state; the grasp layout is not degenerate.
* Static holding torques below 50 % of the limits, the arms' terms from Pinocchio and from the
  CasADi derivation agreeing; with those torques the rigid closed chain's exact KKT
  (`coopdyn_derive.spatial.closed_chain`) gives zero acceleration and the shared wrenches.
* The flexible grasps (the files' stiffness and damping): the fastest linearised mode's period
  above 25 steps of 1 ms and RK4 stable on every decaying mode; RK4 at 1 ms from the initial
  state holds the grasps' stretch to millimetres and dissipates energy.
"""
from __future__ import annotations

import dataclasses
import warnings
from functools import lru_cache
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import coopdyn
from coopdyn.model.spatial.urdf import LockedJointWarning
from coopdyn.model.system import bundled_systems
from spatial_assembly import closed_chain_params, flexible_modes, initial_state, rk4_gain, static_torques
from spatial_reference import arm_model, reference_terms

SYSTEMS = Path(__file__).resolve().parent.parent / "runtime" / "systems"
ARM_OF = {"panda.urdf": "panda", "ur5_robot.urdf": "ur5"}
# Smallest singular value of the default independent joints' dependent Jacobian, the bound each
# file's comment states (measured 0.112 and 0.275).
SV_BOUND = {"two_panda_box": 0.1, "three_ur5_plate": 0.25}
DT = 1e-3


@lru_cache(maxsize=None)
def load(name):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LockedJointWarning)
        return coopdyn.load_spec(SYSTEMS / f"{name}.toml")


@lru_cache(maxsize=None)
def pin_arm(arm):
    return arm_model(arm)


def pin_terms(spec):
    """terms(i, arm) -> (J, gravity torques) by Pinocchio (for `static_torques`)."""
    def terms(i, a):
        model, base, tip, _ = pin_arm(ARM_OF[Path(a.urdf).name])
        n = a.n_joints
        r = reference_terms(model, base, tip, np.asarray(a.initial_joints), np.zeros(n), a.base, a.base_rpy,
                            spec.gravity, np.zeros(n), np.zeros(n))
        return r["J"], r["C"]
    return terms


def pin_pose(spec, i):
    a = spec.arms[i]
    model, base, tip, _ = pin_arm(ARM_OF[Path(a.urdf).name])
    n = a.n_joints
    r = reference_terms(model, base, tip, np.asarray(a.initial_joints), np.zeros(n), a.base, a.base_rpy,
                        spec.gravity, np.zeros(n), np.zeros(n))
    return r["p"], r["R"], r["J"]


def pin_target(spec, i):
    g = spec.arms[i].grasp
    obj = pin.SE3(pin.rpy.rpyToMatrix(*spec.initial_rpy), np.asarray(spec.initial_position))
    M = obj * pin.SE3(pin.rpy.rpyToMatrix(*g.rpy), np.asarray(g.point))
    return M.translation, M.rotation


@pytest.fixture(params=["two_panda_box", "three_ur5_plate"])
def name(request):
    return request.param


def test_loads_and_is_bundled(name):
    spec = load(name)
    assert spec.name == name
    assert bundled_systems()[name].resolve() == (SYSTEMS / f"{name}.toml").resolve()
    assert all(a.grasp.type == "rigid" for a in spec.arms)
    want = {"two_panda_box": (2, "weld", 7, 3.0), "three_ur5_plate": (3, "point", 6, 2.0)}[name]
    assert (spec.n_arms, spec.arms[0].grasp.kind, spec.arms[0].n_joints, spec.object_mass) == want
    assert spec.gravity == (0.0, 0.0, -9.81)


def test_object_inertia_is_a_solid_cuboid(name):
    spec = load(name)
    m, (a, b, c) = spec.object_mass, {"two_panda_box": (0.20, 0.30, 0.20), "three_ur5_plate": (0.5, 0.5, 0.02)}[name]
    np.testing.assert_allclose(np.asarray(spec.object_inertia),
                               np.diag([b * b + c * c, a * a + c * c, a * a + b * b]) * m / 12, rtol=1e-12)


def test_assembled_by_pinocchio(name):
    spec = load(name)
    for i, a in enumerate(spec.arms):
        p, R, _ = pin_pose(spec, i)
        s, Rg = pin_target(spec, i)
        assert np.linalg.norm(p - s) < 1e-6, (a.name, p - s)
        if a.grasp.kind == "weld":
            assert np.linalg.norm(pin.log3(R.T @ Rg)) < 1e-6, a.name
        else:  # the tool points straight down onto the plate
            assert np.linalg.norm(R[:, 2] - np.array([0.0, 0.0, -1.0])) < 1e-6, a.name


def test_pandas_are_the_benchmark_scene():
    import sys
    sys.path.insert(0, str(Path(__file__).resolve().parent / "bench"))
    import spatial_peers as sp
    spec = load("two_panda_box")
    q = sp.assembled_configuration()
    for side, a in zip(sp.SIDES, spec.arms):
        np.testing.assert_allclose(a.initial_joints, q[side], atol=1e-9)
        R, p = sp.base_pose(side)
        np.testing.assert_allclose(a.base, p, atol=1e-15)
        np.testing.assert_allclose(pin.rpy.rpyToMatrix(*a.base_rpy), R, atol=1e-15)
        Rg, pg = sp.grip_pose(side)
        np.testing.assert_allclose(a.grasp.point, pg, atol=1e-15)
        np.testing.assert_allclose(pin.rpy.rpyToMatrix(*a.grasp.rpy), Rg, atol=1e-12)
    np.testing.assert_allclose(spec.initial_position, sp.BOX_CENTRE)
    np.testing.assert_allclose(np.diag(spec.object_inertia), sp.box_inertia(), rtol=1e-12)


def test_ur5_bases_120_degrees_apart_facing_the_plate():
    spec = load("three_ur5_plate")
    c = np.asarray(spec.initial_position)[:2]
    ang = []
    for a in spec.arms:
        d = np.asarray(a.base)[:2] - c
        ang.append(np.degrees(np.arctan2(d[1], d[0])) % 360)
        x = pin.rpy.rpyToMatrix(*a.base_rpy)[:2, 0]
        np.testing.assert_allclose(x, -d / np.linalg.norm(d), atol=1e-9)  # base x axis at the plate
    np.testing.assert_allclose(np.diff(np.sort(ang)), [120.0, 120.0], atol=1e-8)


def test_joints_inside_limits_with_margin(name):
    spec = load(name)
    for a in spec.arms:
        model = pin_arm(ARM_OF[Path(a.urdf).name])[0]
        q = np.asarray(a.initial_joints)
        margin = np.minimum(q - model.lowerPositionLimit, model.upperPositionLimit - q)
        assert margin.min() >= 0.3, (a.name, margin)


def test_default_independent_joints_well_conditioned(name):
    spec = load(name)
    for i, a in enumerate(spec.arms):
        assert not a.independent_given
        J = pin_pose(spec, i)[2][:a.grasp.n_constraints]
        dep = [j for j in range(a.n_joints) if j not in a.independent_joints]
        sv = np.linalg.svd(J[:, dep], compute_uv=False)
        assert sv[-1] > SV_BOUND[name], (a.name, sv[-1])
        assert len(dep) == a.grasp.n_constraints


def test_grasps_not_degenerate(name):
    from coopdyn_derive.spatial import grasp as gr
    spec = load(name)
    points = [a.grasp.point for a in spec.arms]
    kinds = [a.grasp.kind for a in spec.arms]
    assert gr.degeneracy(points, kinds) == []
    G = gr.grasp_map(points, kinds)[0]
    assert np.linalg.matrix_rank(G) == 6


def test_static_torques_within_limits(name):
    spec = load(name)
    ref = static_torques(spec, terms=pin_terms(spec))
    derived = static_torques(spec)
    for t_ref, t in zip(ref["tau"], derived["tau"]):
        np.testing.assert_allclose(t, t_ref, atol=1e-9)
    assert max(r.max() for r in ref["ratio"]) < 0.5
    assert max(r.max() for r in ref["ratio_min_norm"]) < 0.5


def test_static_torques_hold_the_rigid_closed_chain(name):
    """With the static torques the exact KKT of the rigid closed chain gives qdd = 0 and the grasp
    wrenches that were shared: a check of the sharing's sign conventions by the dynamics."""
    from coopdyn_derive.spatial import closed_chain as cc
    spec = load(name)
    st = static_torques(spec, terms=pin_terms(spec))
    fn = cc.closed_chain([a.chain for a in spec.arms], [a.grasp.kind for a in spec.arms], "R" * spec.n_arms)
    q, qd = initial_state(spec)
    out = fn(q=q, qd=qd, tau=np.concatenate(st["tau"]), wrench=np.zeros(6), params=closed_chain_params(spec))
    assert np.abs(np.array(out["qdd"].full())).max() < 1e-7
    np.testing.assert_allclose(np.array(out["grasp_wrenches"].full()).reshape(-1), st["wrench"], atol=1e-6)
    # without the holding torques the chain does not stay at rest (the check can fail)
    out0 = fn(q=q, qd=qd, tau=np.zeros(spec.n_joints), wrench=np.zeros(6), params=closed_chain_params(spec))
    assert np.abs(np.array(out0["qdd"].full())).max() > 1.0


def flexible(spec):
    return dataclasses.replace(spec, arms=tuple(dataclasses.replace(a, grasp=dataclasses.replace(a.grasp, type="flexible"))
                                                for a in spec.arms))


def test_flexible_grasps_stiff_but_integrable(name):
    spec = load(name)
    assert all(a.grasp.stiffness >= 1e4 and a.grasp.damping > 0 for a in spec.arms)
    lam = flexible_modes(spec, np.concatenate(static_torques(spec)["tau"]))
    fastest = np.abs(lam).max()
    assert 2 * np.pi / fastest > 25 * DT, fastest
    assert fastest > 100.0  # the grasps are stiff: their modes are far above the arms' (a few 1/s)
    decaying = lam[lam.real < -1e-9]
    assert rk4_gain(decaying * DT).max() <= 1.0


def _rk4_run(spec, seconds, dt=DT):
    """RK4 at dt of the all-flexible closed chain with the static torques held, from the initial
    state at rest.

    Returns
    -------
    x : ndarray, shape (2 N + 13,)
        The final state (q, qd).
    energy, power : ndarray, shape (steps + 1,)
        closed_chain's energy [J] and power [W] (torques and dampers) at every step.
    """
    from coopdyn_derive.spatial import closed_chain as cc
    N = spec.n_joints
    fn = cc.closed_chain([a.chain for a in spec.arms], [a.grasp.kind for a in spec.arms], "F" * spec.n_arms)
    P = closed_chain_params(spec)
    tau = np.concatenate(static_torques(spec)["tau"])

    def call(x):
        return fn(q=x[:N + 7], qd=x[N + 7:], tau=tau, wrench=np.zeros(6), params=P)

    def f(x):
        q, v = x[:N + 7], x[N + 7:]
        qdd = np.array(call(x)["qdd"].full()).reshape(-1)
        w, qv, om = q[N + 3], q[N + 4:], v[N + 3:]
        quat_dot = 0.5 * np.concatenate([[-om @ qv], w * om + np.cross(om, qv)])  # world angular velocity
        return np.concatenate([v[:N + 3], quat_dot, qdd])

    x = np.concatenate(initial_state(spec))
    energy, power = [], []
    steps = int(round(seconds / dt))
    for k in range(steps + 1):
        out = call(x)
        energy.append(float(out["energy"]))
        power.append(float(out["power"]))
        if k == steps:
            break
        k1 = f(x)
        k2 = f(x + 0.5 * dt * k1)
        k3 = f(x + 0.5 * dt * k2)
        k4 = f(x + dt * k3)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return x, np.array(energy), np.array(power)


def test_flexible_grasps_rk4_run(name):
    """0.2 s of RK4 at 1 ms with every grasp flexible: the same state as at 0.5 ms to 1e-6 (the
    step resolves the grasp modes), the grasps stretch by at most millimetres, and the energy
    changes by the work of the torques and dampers (the closed chain's power, trapezoidal rule)
    to within 1 % of the work's total magnitude. (The held static torques are no controller: the
    Pandas drift slowly off the initial posture, at 0.5 ms as at 1 ms.)"""
    spec = flexible(load(name))
    N = spec.n_joints
    x, energy, power = _rk4_run(spec, 0.2)
    x_half, _, _ = _rk4_run(spec, 0.2, dt=DT / 2)
    assert np.all(np.isfinite(x))
    assert np.abs(x - x_half).max() < 1e-6, np.abs(x - x_half).max()
    quat = x[N + 3:N + 7] / np.linalg.norm(x[N + 3:N + 7])
    R = pin.Quaternion(quat[0], *quat[1:]).toRotationMatrix()
    k = 0
    for a in spec.arms:
        p_t, _ = a.tip_pose(x[k:k + a.n_joints])
        s = x[N:N + 3] + R @ np.asarray(a.grasp.point)
        assert 1e-5 < np.linalg.norm(p_t - s) < 5e-3, (a.name, np.linalg.norm(p_t - s))
        k += a.n_joints
    work = np.sum(0.5 * (power[1:] + power[:-1])) * DT
    change = energy[-1] - energy[0]
    assert abs(change - work) < 0.01 * np.sum(np.abs(power)) * DT, (change, work)


def test_solver_reproduces_the_files_joints(name):
    """tests/spatial_assembly.py re-solves each file from its own joints to within the rounding
    of the degrees written (the files' joints are its fixed points)."""
    from spatial_assembly import solve_file
    spec = load(name)
    axis = (0.0, 0.0, -1.0) if name == "three_ur5_plate" else None
    for (nm, q, err), a in zip(solve_file(SYSTEMS / f"{name}.toml", axis), spec.arms):
        assert nm == a.name and err < 1e-12
        np.testing.assert_allclose(q, a.initial_joints, atol=1e-9)


def test_solver_from_a_distant_guess():
    """From a guess 0.2 rad off, the solver reaches a weld target that Pinocchio confirms."""
    from spatial_assembly import solve_joints
    spec = load("two_panda_box")
    a = spec.arms[0]
    s, Rg = pin_target(spec, 0)
    q, err = solve_joints(a.chain, np.asarray(a.initial_joints) + 0.2, s, Rg, base=a.base, base_rpy=a.base_rpy)
    assert err < 1e-12
    model, base, tip, _ = pin_arm("panda")
    r = reference_terms(model, base, tip, q, np.zeros(7), a.base, a.base_rpy, spec.gravity, np.zeros(7), np.zeros(7))
    assert np.linalg.norm(r["p"] - s) < 1e-10 and np.linalg.norm(pin.log3(r["R"].T @ Rg)) < 1e-10
    with pytest.raises(RuntimeError, match="inverse kinematics"):
        solve_joints(a.chain, a.initial_joints, s + np.array([0.0, 0.0, 5.0]), Rg, base=a.base, base_rpy=a.base_rpy,
                     max_iter=50)


def test_matrix_rpy_inverts_rpy():
    from spatial_assembly import matrix_rpy
    rng = np.random.default_rng(1)
    for rpy in list(rng.uniform(-3, 3, (20, 3)) * [1, 0.5, 1]) + [np.array([0.0, -np.pi / 2, -np.pi / 2])]:
        R = pin.rpy.rpyToMatrix(*rpy)
        np.testing.assert_allclose(pin.rpy.rpyToMatrix(*matrix_rpy(R)), R, atol=1e-12)
