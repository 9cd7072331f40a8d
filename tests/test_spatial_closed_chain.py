"""The spatial closed chain in full coordinates (coopdyn_derive.spatial.closed_chain) against an
independent NumPy + Pinocchio reference (tests/spatial_kkt_reference.py) and against physics:
the rigid grasps' acceleration residual, d(energy)/dt = power along the flow, energy kept by RK4
when nothing dissipates, the integrated power equal to the energy change when something does, and
stiff flexible welds tending to the rigid ones.

Two Pandas welding a box, three UR5s point-grasping a plate; bases placed where the grasps close at
random joints (flexible arms' bases then moved a little, so the springs are stretched), random
velocities projected onto the rigid grasps' constraint manifold, perturbed parameters.
"""
from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import spatial_kkt_reference as ref
import spatial_reference as sr
from coopdyn.core.errors import SpecError
from coopdyn_derive.spatial import closed_chain as cc

RTOL = 1e-9


def rel_err(got, want):
    got, want = np.asarray(got, dtype=float), np.asarray(want, dtype=float)
    assert got.shape == want.shape
    return float(np.max(np.abs(got - want)) / max(np.max(np.abs(want)), 1e-300))


def box_inertia(m, a, b, c):
    return m / 12 * np.diag([b * b + c * c, a * a + c * c, a * a + b * b])


SCENARIOS = {
    # arm, grasp, nominal joints, object mass, I_b, grasp points and rpy (object frame)
    "pandas_weld_box": dict(
        arm="panda", grasp="weld", n_arms=2, q0=np.array([0.0, -0.4, 0.0, -2.2, 0.0, 1.9, 0.8]), m=1.5,
        I_b=box_inertia(1.5, 0.4, 0.2, 0.15),
        grasp_pos=[np.array([0.2, 0.0, 0.0]), np.array([-0.2, 0.0, 0.0])],
        grasp_rpy=[np.array([0.0, np.pi / 2, 0.0]), np.array([0.0, -np.pi / 2, 0.0])]),
    "ur5s_point_plate": dict(
        arm="ur5", grasp="point", n_arms=3, q0=np.array([0.0, -1.2, 1.5, -1.9, -1.57, 0.0]), m=2.0,
        I_b=box_inertia(2.0, 0.6, 0.6, 0.02),
        grasp_pos=[0.25 * np.array([np.cos(a), np.sin(a), 0.0]) for a in (0.0, 2.1, 4.2)],
        grasp_rpy=[np.zeros(3)] * 3),
}


@pytest.fixture(scope="module")
def arms_of():
    cache = {}

    def get(name):
        if name not in cache:
            cache[name] = sr.arm_chain(name)
        return cache[name]
    return get


_FN_CACHE = {}


def setup(arms_of, scenario, modes):
    """(scenario dict, chains, reference arms, Function)."""
    s = SCENARIOS[scenario]
    chain, model, base, tip = arms_of(s["arm"])
    chains = [chain] * s["n_arms"]
    rarms = [ref.RefArm(model, base, tip, s["grasp"], m_) for m_ in modes]
    key = (scenario, modes)
    if key not in _FN_CACHE:
        _FN_CACHE[key] = cc.closed_chain(chains, [s["grasp"]] * s["n_arms"], modes)
    return s, chains, rarms, _FN_CACHE[key]


def sample(s, chains, rarms, rng, gravity=True, dissipation=True, loads=True, stretch=0.01):
    """A random closed state and parameters: (q, qd, tau, wrench, P dict, flat params)."""
    n_arms = len(chains)
    qs = [s["q0"] + rng.normal(0, 0.15, len(s["q0"])) for _ in range(n_arms)]
    p = np.array([0.0, 0.0, 0.5]) + rng.normal(0, 0.1, 3)
    R = pin.rpy.rpyToMatrix(*rng.uniform(-np.pi, np.pi, 3))
    gp = [g + rng.normal(0, 0.01, 3) for g in s["grasp_pos"]]
    gr = [g + rng.normal(0, 0.05, 3) for g in s["grasp_rpy"]]
    bases = ref.closing_bases(rarms, qs, p, R, gp, gr)
    arms = []
    for i, (arm, (bp, br)) in enumerate(zip(rarms, bases)):
        if arm.mode == "F":
            bp, br = bp + rng.normal(0, stretch, 3), br + rng.normal(0, 3 * stretch, 3)
        n = chains[i].n
        urdf = np.array([j.damping for j in chains[i].joints])
        arms.append(dict(base_pos=bp, base_rpy=br,
                         damping=(urdf * rng.uniform(0.5, 1.5, n) + rng.uniform(0.1, 1.0, n)) if dissipation else np.zeros(n),
                         rotor=rng.uniform(0.0, 0.2, n), grasp_pos=gp[i], grasp_rpy=gr[i],
                         k=rng.uniform(500, 2000), d=rng.uniform(5, 20) if dissipation else 0.0,
                         k_rot=rng.uniform(20, 80), d_rot=rng.uniform(0.5, 2) if dissipation else 0.0))
    Ib = s["I_b"] * rng.uniform(0.8, 1.2) + 0.002 * np.array([[0, 1, -1], [1, 0, 0.5], [-1, 0.5, 0]]) * rng.uniform(0.5, 1)
    obj = dict(m=s["m"] * rng.uniform(0.8, 1.2), I_b=Ib)
    gvec = rng.normal(size=3)
    g = 9.81 * gvec / np.linalg.norm(gvec) if gravity else np.zeros(3)
    P = dict(gravity=g, arms=arms, object=obj)
    q = np.concatenate(qs + [p, ref.matrix_to_quat(R)])
    N = sum(c.n for c in chains)
    qd = np.concatenate([rng.normal(0, 0.5, N), rng.normal(0, 0.2, 6)])
    A = ref.reference(rarms, q, np.zeros(N + 6), np.zeros(N), np.zeros(6), P)["A"]
    qd = ref.project_velocity(A, qd)
    tau = rng.normal(0, 5, N) if loads else np.zeros(N)
    wrench = rng.normal(0, 3, 6) if loads else np.zeros(6)
    flat = cc.pack_params(chains, g, arms, obj)
    return q, qd, tau, wrench, P, flat


def evaluate(fn, q, qd, tau, wrench, flat):
    out = fn(q=q, qd=qd, tau=tau, wrench=wrench, params=flat)
    return {k: np.array(v.full()).reshape(-1) for k, v in out.items()}


def rk4(fn, N, x, h, steps, tau, wrench, flat, renormalise=True):
    """RK4 steps; returns the final state and the integral of the power (RK4 on the same stages)."""
    def f(x_):
        q, qd = x_[:N + 7], x_[N + 7:]
        out = evaluate(fn, q, qd, tau, wrench, flat)
        qdot = np.concatenate([qd[:N + 3], ref.quat_rate(q[N + 3:N + 7], qd[N + 3:N + 6])])
        return np.concatenate([qdot, out["qdd"]]), out["power"][0]
    W = 0.0
    for _ in range(steps):
        k1, p1 = f(x)
        k2, p2 = f(x + 0.5 * h * k1)
        k3, p3 = f(x + 0.5 * h * k2)
        k4, p4 = f(x + h * k3)
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        W += h / 6 * (p1 + 2 * p2 + 2 * p3 + p4)
        if renormalise:
            x[N + 3:N + 7] /= np.linalg.norm(x[N + 3:N + 7])
    return x, W


def energy(fn, N, x, flat):
    return evaluate(fn, x[:N + 7], x[N + 7:], np.zeros(N), np.zeros(6), flat)["energy"][0]


CASES = [("pandas_weld_box", "RR"), ("pandas_weld_box", "FF"), ("pandas_weld_box", "RF"),
         ("ur5s_point_plate", "RRR"), ("ur5s_point_plate", "FFF"), ("ur5s_point_plate", "FRF")]


@pytest.mark.parametrize("scenario,modes", CASES)
def test_matches_reference(arms_of, scenario, modes):
    s, chains, rarms, fn = setup(arms_of, scenario, modes)
    rng = np.random.default_rng(100 + CASES.index((scenario, modes)))
    for _ in range(3):
        q, qd, tau, wrench, P, flat = sample(s, chains, rarms, rng)
        got = evaluate(fn, q, qd, tau, wrench, flat)
        want = ref.reference(rarms, q, qd, tau, wrench, P)
        errs = {k: rel_err(got[k], np.atleast_1d(want[k])) for k in cc.OUTPUTS}
        assert max(errs.values()) < RTOL, errs
        # the rigid grasps' acceleration residual A qdd + Adot qd
        A, b = want["A"], want["Adq"]
        if A.shape[0]:
            scale = np.max(np.abs(A)) * np.max(np.abs(got["qdd"])) + np.max(np.abs(b))
            assert np.max(np.abs(A @ got["qdd"] + b)) < 1e-11 * scale
        # the state is a real test: the springs are stretched, the rigid grasps carry forces
        assert np.max(np.abs(got["grasp_wrenches"])) > 1.0


def energy_rate(fn, N, x0, tau, wrench, flat, h=1e-4):
    """d(energy)/dt along the flow by the fourth-order central difference, the states at
    +-h and +-2h from single RK4 steps (their O(h^5) error is below the stencil's O(h^4))."""
    def E(t):
        return energy(fn, N, rk4(fn, N, x0, t, 1, tau, wrench, flat, renormalise=False)[0], flat)
    return (8 * (E(h) - E(-h)) - (E(2 * h) - E(-2 * h))) / (12 * h)


@pytest.mark.parametrize("scenario,modes", [("pandas_weld_box", "RF"), ("ur5s_point_plate", "FRF")])
def test_unsnapped_matches_reference_to_rounding(arms_of, scenario, modes):
    """snap=0 keeps the URDF's numbers: the 1e-10 differences the UR5's snapped 1.57079632679
    quarter turns make through the grasp springs are gone."""
    s, chains, rarms, _ = setup(arms_of, scenario, modes)
    fn = cc.closed_chain(chains, [s["grasp"]] * len(chains), modes, snap=0.0)
    q, qd, tau, wrench, P, flat = sample(s, chains, rarms, np.random.default_rng(11))
    got = evaluate(fn, q, qd, tau, wrench, flat)
    want = ref.reference(rarms, q, qd, tau, wrench, P)
    errs = {k: rel_err(got[k], np.atleast_1d(want[k])) for k in cc.OUTPUTS}
    assert max(errs.values()) < 1e-12, errs


@pytest.mark.parametrize("stretch", [1e-3, 3e-5, 1e-6])
def test_small_weld_misalignments_match_reference(arms_of, stretch):
    """Rotation vectors from 3e-3 rad down to 3e-6 rad, where the log map's closed form gives way
    to its series (sin^2 of the angle below 1e-8)."""
    s, chains, rarms, fn = setup(arms_of, "pandas_weld_box", "FF")
    rng = np.random.default_rng(9)
    q, qd, tau, wrench, P, flat = sample(s, chains, rarms, rng, stretch=stretch)
    got = evaluate(fn, q, qd, tau, wrench, flat)
    want = ref.reference(rarms, q, qd, tau, wrench, P)
    errs = {k: rel_err(got[k], np.atleast_1d(want[k])) for k in cc.OUTPUTS}
    assert max(errs.values()) < RTOL, errs


def test_quaternion_scale_does_not_matter(arms_of):
    """The rotation is built from the quaternion divided by its norm (RK4's stages leave it
    off unit length)."""
    s, chains, rarms, fn = setup(arms_of, "pandas_weld_box", "RF")
    N = sum(c.n for c in chains)
    q, qd, tau, wrench, P, flat = sample(s, chains, rarms, np.random.default_rng(10))
    q2 = q.copy()
    q2[N + 3:] *= 1.7
    a, b = evaluate(fn, q, qd, tau, wrench, flat), evaluate(fn, q2, qd, tau, wrench, flat)
    assert max(rel_err(a[k], b[k]) for k in cc.OUTPUTS) < 1e-13


@pytest.mark.parametrize("scenario,modes", [("pandas_weld_box", "RF"), ("ur5s_point_plate", "FRF"),
                                            ("ur5s_point_plate", "RRR")])
def test_energy_rate_is_the_power(arms_of, scenario, modes):
    """d(energy)/dt along the flow against the power, with torques, the wrench, gravity and
    every damper on (the second-order difference converges as h^2 to the same number: 4e-5
    relative at h = 1e-4, 4e-7 at 1e-5)."""
    s, chains, rarms, fn = setup(arms_of, scenario, modes)
    N = sum(c.n for c in chains)
    rng = np.random.default_rng(5)
    q, qd, tau, wrench, P, flat = sample(s, chains, rarms, rng)
    dE = energy_rate(fn, N, np.concatenate([q, qd]), tau, wrench, flat)
    power = evaluate(fn, q, qd, tau, wrench, flat)["power"][0]
    assert abs(power) > 1.0
    assert abs(dE - power) < 1e-8 * abs(power), (dE, power)


@pytest.mark.parametrize("scenario,modes", [("pandas_weld_box", "RF"), ("ur5s_point_plate", "FRF")])
def test_conservative_flow_keeps_its_energy(arms_of, scenario, modes):
    """Torque-free, gravity-free, undamped: power 0, d(energy)/dt 0 by central differences, and
    RK4 over 0.3 s (h = 1 ms, quaternion renormalised) keeps the energy to 1e-6."""
    s, chains, rarms, fn = setup(arms_of, scenario, modes)
    N = sum(c.n for c in chains)
    rng = np.random.default_rng(6)
    q, qd, tau, wrench, P, flat = sample(s, chains, rarms, rng, gravity=False, dissipation=False, loads=False)
    x0 = np.concatenate([q, qd])
    E0 = energy(fn, N, x0, flat)
    assert abs(evaluate(fn, q, qd, tau, wrench, flat)["power"][0]) < 1e-12 * E0
    assert abs(energy_rate(fn, N, x0, tau, wrench, flat)) < 1e-8 * E0
    x, _ = rk4(fn, N, x0, 1e-3, 300, tau, wrench, flat)
    assert abs(energy(fn, N, x, flat) - E0) < 1e-6 * E0, (energy(fn, N, x, flat), E0)
    assert np.max(np.abs(x[:N] - x0[:N])) > 0.01  # it moved


@pytest.mark.parametrize("scenario,modes", [("pandas_weld_box", "FR"), ("ur5s_point_plate", "FFR")])
def test_integrated_power_is_the_energy_change(arms_of, scenario, modes):
    s, chains, rarms, fn = setup(arms_of, scenario, modes)
    N = sum(c.n for c in chains)
    rng = np.random.default_rng(7)
    q, qd, tau, wrench, P, flat = sample(s, chains, rarms, rng)
    x0 = np.concatenate([q, qd])
    E0 = energy(fn, N, x0, flat)
    x, W = rk4(fn, N, x0, 1e-3, 300, tau, wrench, flat)
    dE = energy(fn, N, x, flat) - E0
    assert abs(W) > 0.1
    assert abs(dE - W) < 1e-6 * max(abs(W), abs(E0)), (dE, W)


def test_stiff_flexible_welds_tend_to_the_rigid_ones(arms_of):
    """At a rigid state with the rigid grasps' wrenches, flexible welds whose grasp points and
    orientations are moved by the spring stretch those wrenches need (-F / k, -M / k_rot) give the
    rigid accelerations to O(1 / k)."""
    s, chains, rarms, fn_r = setup(arms_of, "pandas_weld_box", "RR")
    _, _, rarms_f, fn_f = setup(arms_of, "pandas_weld_box", "FF")
    N = sum(c.n for c in chains)
    rng = np.random.default_rng(8)
    q, qd, tau, wrench, P, flat = sample(s, chains, rarms, rng)
    rigid = evaluate(fn_r, q, qd, tau, wrench, flat)
    R = ref.quat_to_matrix(q[N + 3:N + 7])
    errs = []
    for k in (1e4, 1e6, 1e8):
        arms = []
        for i, a in enumerate(P["arms"]):
            F, M = rigid["grasp_wrenches"][6 * i:6 * i + 3], rigid["grasp_wrenches"][6 * i + 3:6 * i + 6]
            k_rot = k / 10
            Rg = R @ pin.rpy.rpyToMatrix(*a["grasp_rpy"])
            Rg_new = pin.exp3(-M / k_rot) @ Rg
            arms.append(dict(a, k=k, k_rot=k_rot, grasp_pos=a["grasp_pos"] + R.T @ (-F / k),
                             grasp_rpy=pin.rpy.matrixToRpy(R.T @ Rg_new)))
        flat_f = cc.pack_params(chains, P["gravity"], arms, P["object"])
        flex = evaluate(fn_f, q, qd, tau, wrench, flat_f)
        errs.append(rel_err(flex["qdd"], rigid["qdd"]))
        assert rel_err(flex["grasp_wrenches"], rigid["grasp_wrenches"]) < 100 / k
    assert errs[2] < 1e-5, errs
    assert errs[0] / errs[1] > 30 and errs[1] / errs[2] > 30, errs


def test_bad_arguments_name_the_problem(arms_of):
    chain = arms_of("ur5")[0]
    with pytest.raises(SpecError) as e:
        cc.closed_chain([chain, chain], ["point", "glue"], "RX")
    msg = str(e.value)
    assert "grasps[1]" in msg and "'glue'" in msg and "modes" in msg and "'RX'" in msg
    with pytest.raises(ValueError, match=r"arm0.k: missing"):
        cc.pack_params([chain], np.zeros(3), [dict(base_pos=np.zeros(3))], dict(m=1.0, I_b=np.eye(3)))


def test_param_names_follow_the_layout(arms_of):
    chain = arms_of("ur5")[0]
    names = cc.param_names([chain, chain])
    assert len(names) == 3 + 2 * (16 + 2 * 6) + 7
    assert names[:4] == ["gravity[0]", "gravity[1]", "gravity[2]", "arm0.base_pos[0]"]
    assert names[-8:] == ["arm1.d_rot", "object.m"] + [f"object.I_b[{j}]" for j in range(6)]


if __name__ == "__main__":  # the measurement: instruction counts of the Function
    import time
    for scenario, modes in CASES:
        sc = SCENARIOS[scenario]
        chains = [sr.arm_chain(sc["arm"])[0]] * sc["n_arms"]
        t0 = time.perf_counter()
        fn = cc.closed_chain(chains, [sc["grasp"]] * sc["n_arms"], modes)
        print(f"{scenario:18s} {modes:4s} {fn.n_instructions():6d} instructions, built in {time.perf_counter() - t0:.2f} s")
