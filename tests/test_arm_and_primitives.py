"""Symbolic H_i and C_i against an independent kinetic energy; every generated Jacobian against
finite differences; grasp map identities."""
import re

import numpy as np
import pytest

import reference_model as ref
from support import perturbed, random_state, ref_params


@pytest.mark.parametrize("gravity_and_offsets", [False, True])
def test_mass_matrix_and_bias_match_independent_kinetic_energy(any_system, gravity_and_offsets):
    rng = np.random.default_rng(1)
    s = perturbed(any_system, rng) if gravity_and_offsets else any_system
    P = ref_params(s)
    for _ in range(5):
        q = s.initial_state()[0] + rng.normal(0, 0.3, s.nq)
        qd = rng.normal(0, 1.0, s.nq)
        M, c = s.mass_matrix(q, qd)
        M_ref = ref.mass_matrix_numeric(P, q)
        c_ref = ref.bias_numeric(P, q, qd)
        assert np.abs(M - M_ref).max() < 1e-9 * max(1, np.abs(M_ref).max())
        assert np.abs(c - c_ref).max() < 1e-9 * max(1, np.abs(c_ref).max())
        for i in range(s.n_arms):  # the per-arm kernel is the same derivation, bound separately
            t = s.arm_terms(i, q, qd)
            assert np.allclose(t["H"], M[2 * i:2 * i + 2, 2 * i:2 * i + 2], rtol=0, atol=1e-12)
            assert np.allclose(t["C"], c[2 * i:2 * i + 2], rtol=0, atol=1e-12)
            assert np.all(np.linalg.eigvalsh(t["H"]) > 0)


def test_arm_jacobian_and_drift_by_finite_differences(any_system):
    rng = np.random.default_rng(2)
    h = 1e-6
    for i in range(any_system.n_arms):
        th, thd = rng.normal(0, 1.5, 2), rng.normal(0, 1.0, 2)
        t = any_system.arm_terms(i, th, thd)
        J_fd = np.column_stack([(any_system.arm_terms(i, th + h * e)["ee"] - any_system.arm_terms(i, th - h * e)["ee"])
                                / (2 * h) for e in np.eye(2)])
        assert np.abs(t["J"] - J_fd).max() < 1e-8
        # Jdot qd = d/ds [J(th + s thd) thd] at s = 0
        Jdq_fd = (any_system.arm_terms(i, th + h * thd)["J"] @ thd
                  - any_system.arm_terms(i, th - h * thd)["J"] @ thd) / (2 * h)
        assert np.abs(t["Jdq"] - Jdq_fd).max() < 1e-7


def test_constraint_jacobian_and_drift_by_finite_differences(any_system):
    rng = np.random.default_rng(3)
    q, qd = random_state(any_system, "R" * any_system.n_arms, rng)
    q = q + rng.normal(0, 0.05, q.size)  # off the constraint manifold: A is defined everywhere
    phi, A, Adq = any_system.constraints(q, qd)
    h = 1e-6
    A_fd = np.column_stack([(any_system.constraints(q + h * e)[0] - any_system.constraints(q - h * e)[0]) / (2 * h)
                            for e in np.eye(q.size)])
    assert np.abs(A - A_fd).max() < 1e-8
    Adq_fd = (any_system.constraints(q + h * qd)[1] @ qd - any_system.constraints(q - h * qd)[1] @ qd) / (2 * h)
    assert np.abs(Adq - Adq_fd).max() < 1e-7
    # and against the independent model's gap and its complex-step Jacobian
    P = ref_params(any_system)
    assert np.allclose(phi, ref.gap(P, q), atol=1e-13)
    assert np.allclose(A, ref.gap_jacobian(P, q), atol=1e-12)
    assert np.allclose(Adq, ref.gap_drift(P, q, qd), atol=1e-9)


def test_paper_constraint_jacobian_has_the_structure_of_eq_8(three_arm):
    q, _ = three_arm.initial_state()
    phi, A, _ = three_arm.constraints(q)
    assert A.shape == (6, 9)
    assert np.abs(phi).max() < 1e-12
    for i in range(3):  # arm i's rows touch only its own joints and the object
        others = [j for j in range(6) if j // 2 != i]
        assert np.all(A[2 * i:2 * i + 2, others] == 0)
        assert np.linalg.matrix_rank(A[2 * i:2 * i + 2, 2 * i:2 * i + 2]) == 2


def test_grasp_map_identities(any_system):
    rng = np.random.default_rng(4)
    P = ref_params(any_system)
    n, nl = any_system.n_arms, 2 * any_system.n_arms - 3
    for phi in rng.uniform(-np.pi, np.pi, 4):
        G, E, Eb, W = any_system.grasp_map(phi)
        assert G.shape == (3, 2 * n) and E.shape == (2 * n, nl) and W.shape == (2 * n, 2 * n)
        assert np.abs(G @ E).max() < 1e-12          # internal forces produce no net wrench
        assert np.abs(Eb @ E - np.eye(nl)).max() < 1e-12
        assert np.linalg.cond(W) < 1e6
        assert np.allclose(G, ref.grasp_matrix(P, phi), atol=1e-14)
        assert np.allclose(Eb, ref.internal_force_map(P, phi)[1], atol=1e-12)
        # W^-1 = [G^+, E]: commanded wrench and tensions are recovered exactly
        wrench, tens = rng.normal(0, 10, 3), rng.normal(0, 10, nl)
        F = np.linalg.solve(W, np.r_[wrench, tens])
        assert np.allclose(G @ F, wrench, atol=1e-10) and np.allclose(Eb @ F, tens, atol=1e-10)


def test_tension_sign_convention(three_arm):
    """Pulling grasps 1 and 2 apart along their line is a positive t12 and nothing else."""
    q, _ = three_arm.initial_state()
    phi = q[-1]
    e12 = np.array([np.cos(phi), np.sin(phi)])  # g1 = (-0.3, 0) -> g2 = (0.3, 0): along the object x axis
    f = np.zeros((3, 2))
    f[0], f[1] = -5.0 * e12, 5.0 * e12
    t = three_arm.internal_forces(q, f)
    assert np.allclose(t, [5.0, 0.0, 0.0], atol=1e-12)


def test_bundled_three_arm_numbers_are_the_papers(three_arm):
    """The system file against docs/errata.md, through the independent model's own parameter set."""
    mine, paper = ref_params(three_arm), ref.three_arm_params()
    for key in ("bases", "l", "m", "I", "com", "grasp_points", "k", "d", "gravity"):
        assert np.array_equal(mine[key], paper[key]), key
    assert mine["m_obj"] == paper["m_obj"] and mine["I_obj"] == paper["I_obj"]
    assert [tuple(l) for l in mine["links"]] == [tuple(l) for l in paper["links"]]
    assert np.array_equal(three_arm.torque_limits, np.full(6, 100.0))


def test_arm_kernel_matches_the_sympy_expressions(three_arm):
    """The compiled per-arm kernel against the SymPy derivation evaluated by NumPy (lambdify),
    i.e. across the SymPy -> CasADi -> C translation."""
    sp = pytest.importorskip("sympy")
    from coopdyn_derive.planar.arm import derive_arm
    m = derive_arm()
    names = list(m.params)
    args = list(m.trig) + list(m.rates) + [m.params[k] for k in names] + list(m.gravity)
    f = sp.lambdify(args, [m.ee, m.J, m.Jdq, m.H, m.C], "numpy")
    rng = np.random.default_rng(5)
    s = three_arm.with_params({"gravity_x": 0.7, "gravity_y": -9.81, "arm2.com2_p": 0.04})
    P = s.param_dict()
    for i in range(3):
        th, thd = rng.normal(0, 1.5, 2), rng.normal(0, 1.0, 2)
        trig = [np.cos(th[0]), np.sin(th[0]), np.cos(th.sum()), np.sin(th.sum())]
        vals = [P[f"arm{i + 1}.{k}"] for k in names]
        ee, J, Jdq, H, C = (np.asarray(v, dtype=float) for v in f(*trig, *thd, *vals, 0.7, -9.81))
        t = s.arm_terms(i, th, thd)
        assert np.allclose(t["ee"], ee.ravel(), atol=1e-13) and np.allclose(t["J"], J, atol=1e-13)
        assert np.allclose(t["Jdq"], Jdq.ravel(), atol=1e-12) and np.allclose(t["H"], H, atol=1e-12)
        assert np.allclose(t["C"], C.ravel(), atol=1e-11)


def test_with_params_validates(three_arm):
    import coopdyn
    for bad, msg in (({"arm1.m1": -1.0}, "> 0"), ({"I_obj": 0.0}, "> 0"), ({"arm2.elbow": 0.5}, "+1 or -1"),
                     ({"arm3.d": -2.0}, ">= 0"), ({"m_obj": float("nan")}, "finite"), ({"arm1.l1": "x"}, "number")):
        with pytest.raises(coopdyn.StateError, match=re.escape(msg)):
            three_arm.with_params(bad)


@pytest.mark.parametrize("n", [2, 3, 4])
def test_recursive_arm_terms_equal_the_sympy_lagrangian(n):
    """Two formulations of one n-link arm: the SymPy Lagrangian (derive/planar/arm.py) and recursive
    kinematics with Newton-Euler (derive/planar/arm_recursive.py, used for n >= 3), at random trig values,
    rates, parameters (off-axis centres of mass) and gravity."""
    casadi = pytest.importorskip("casadi")  # noqa: F841
    from coopdyn_derive.planar import model as M
    from coopdyn_derive.planar.arm_recursive import arm_terms_recursive
    rng = np.random.default_rng(n)
    lagrange, recursive = M.sympy_arm_to_casadi(n), arm_terms_recursive(n)
    for _ in range(5):
        a = np.cumsum(rng.uniform(-3, 3, n))
        trig = np.ravel(np.c_[np.cos(a), np.sin(a)])
        ap = np.r_[rng.normal(0, 1, 2), rng.uniform(0.3, 1.5, 3 * n), rng.normal(0.3, 0.2, 2 * n)]
        args = (trig, rng.normal(0, 2, n), ap, rng.normal(0, 9.81, 2))
        for name, x, y in zip(["ee", "J", "Jdq", "H", "C", "T", "V"], lagrange(*args), recursive(*args)):
            x, y = np.array(x), np.array(y)
            assert np.allclose(x, y, rtol=1e-12, atol=1e-12 * max(1.0, np.abs(x).max())), (n, name)
    assert recursive.n_instructions() < lagrange.n_instructions()
