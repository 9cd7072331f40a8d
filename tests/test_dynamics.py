"""The reduced equations against two full-coordinate Lagrange-multiplier solves (Eq. 15-16):
one assembled from the generated primitives (M, c, A, Adot qd), one from the independent
reference model. Rigid, flexible and mixed grasps, with and without gravity."""
import numpy as np
import pytest

import coopdyn
import reference_model as ref
from support import MODES2, MODES3, grasps_of, perturbed, random_state, ref_params


def kkt_from_primitives(system, q, qd, tau, w, mode):
    """[[M, A_r^T], [A_r, 0]] [qdd; f_r] = [Q - c - A_f^T f_f; -Adot_r qd] with generated primitives."""
    n, nq = system.n_arms, system.nq
    M, c = system.mass_matrix(q, qd)
    gap, A, Adq = system.constraints(q, qd)
    P = system.param_dict()
    Q = np.r_[tau, w] - c
    f = np.zeros((n, 2))
    for i, m in enumerate(mode):
        if m == "F":
            rows = slice(2 * i, 2 * i + 2)
            f[i] = P[f"arm{i + 1}.k"] * gap[rows] + P[f"arm{i + 1}.d"] * (A[rows] @ qd)
            Q -= A[rows].T @ f[i]
    rows = [r for i, m in enumerate(mode) if m == "R" for r in (2 * i, 2 * i + 1)]
    Ar = A[rows]
    K = np.block([[M, Ar.T], [Ar, np.zeros((len(rows), len(rows)))]])
    sol = np.linalg.solve(K, np.r_[Q, -Adq[rows]])
    f[[i for i, m in enumerate(mode) if m == "R"]] = sol[nq:].reshape(-1, 2)
    return sol[:nq], f


def _check(system, mode, rng, n_states=6):
    P = ref_params(system)
    for _ in range(n_states):
        q, qd = random_state(system, mode, rng)
        tau = rng.normal(0, 30, 2 * system.n_arms)
        w = rng.normal(0, 10, 3)
        d = system.dynamics(q, qd, tau, w, grasps=mode)
        qdd_k, f_k = kkt_from_primitives(system, q, qd, tau, w, mode)
        qdd_r, f_r = ref.kkt_forward_dynamics(P, q, qd, tau, w, grasps_of(mode))
        scale_a = max(1.0, np.abs(qdd_k).max())
        scale_f = max(1.0, np.abs(f_k).max())
        assert np.abs(d.qdd - qdd_k).max() < 1e-9 * scale_a, mode
        assert np.abs(d.f - f_k).max() < 1e-9 * scale_f, mode
        assert np.abs(d.qdd - qdd_r).max() < 1e-9 * scale_a, mode
        assert np.abs(d.f - f_r).max() < 1e-9 * scale_f, mode
        # internal forces of the reduced solution = E_bar f from the independent model
        assert np.allclose(d.t, ref.internal_forces(P, q, f_r), atol=1e-9 * scale_f)
        # K zdd = V, K symmetric positive definite
        flex = [i for i, m in enumerate(mode) if m == "F"]
        zdd = np.r_[d.qdd[-3:], [d.qdd[j] for i in flex for j in (2 * i, 2 * i + 1)]]
        assert np.allclose(d.K @ zdd, d.V, atol=1e-9 * max(1, np.abs(d.V).max()))
        assert np.allclose(d.K, d.K.T, atol=1e-10) and np.all(np.linalg.eigvalsh(d.K) > 0)
        # rigid grasps: the accelerations keep the constraint (A qdd + Adot qd = 0)
        _, A, Adq = system.constraints(q, qd)
        for i, m in enumerate(mode):
            if m == "R":
                acc = A[2 * i:2 * i + 2] @ d.qdd + Adq[2 * i:2 * i + 2]
                assert np.abs(acc).max() < 1e-9 * scale_a


@pytest.mark.parametrize("mode", MODES3)
def test_reduced_equals_kkt_three_arms(three_arm, mode):
    rng = np.random.default_rng(sum(map(ord, mode)))
    _check(three_arm, mode, rng)
    _check(perturbed(three_arm, rng), mode, rng, n_states=3)


@pytest.mark.parametrize("mode", MODES2)
def test_reduced_equals_kkt_two_arms(two_arm, mode):
    rng = np.random.default_rng(7 + len(mode))
    _check(two_arm, mode, rng)
    _check(perturbed(two_arm, rng), mode, rng, n_states=3)


def test_rigid_object_pushed_by_one_arm_moves_the_way_it_is_pushed(three_arm):
    """Physical sign check, independent of any formula: a wrench on the object at rest, no
    torques, rigid grasps: the object accelerates along the wrench (against the arms' inertia)."""
    q, qd = three_arm.initial_state()
    for w in ([20.0, 0, 0], [0, -20.0, 0], [0, 0, 5.0]):
        qdd = three_arm.forward_dynamics(q, qd, np.zeros(6), w)
        assert np.dot(qdd[-3:], w) > 0
        # the arms hold the object back: less acceleration than the free object would have
        free = np.array(w) / np.array([3.0, 3.0, 0.5])
        assert np.linalg.norm(qdd[-3:]) < np.linalg.norm(free)


def test_paper_reduction_has_three_degrees_of_freedom(three_arm):
    q, qd = three_arm.initial_state()
    K, V = three_arm.reduced_equations(q, qd, np.ones(6))
    assert K.shape == (3, 3) and V.shape == (3,)
    K, V = three_arm.reduced_equations(q, qd, np.ones(6), grasps="RFF")
    assert K.shape == (7, 7)


def test_inconsistent_state_is_refused_with_residual_per_arm(three_arm):
    q, qd = three_arm.initial_state()
    q = q.copy()
    q[0] += 0.01
    with pytest.raises(coopdyn.StateError, match=r"arm 1: position residual [0-9.e-]+ m"):
        three_arm.forward_dynamics(q, qd, np.zeros(6))
    # the same state is fine when arm 1 is flexible (its joints are then independent)
    three_arm.forward_dynamics(q, qd, np.zeros(6), grasps="FRR")
    with pytest.raises(coopdyn.StateError, match="argument 'tau'"):
        three_arm.forward_dynamics(*three_arm.initial_state(), np.zeros(5))
    with pytest.raises(coopdyn.StateError, match="argument 'grasps'"):
        three_arm.forward_dynamics(*three_arm.initial_state(), np.zeros(6), grasps=("rigid", "glued", "rigid"))


def test_with_params_changes_dynamics_without_regeneration(three_arm):
    q, qd = three_arm.initial_state()
    tau = np.full(6, 5.0)
    heavier = three_arm.with_params({"m_obj": 6.0})
    assert heavier._shared is three_arm._shared  # same compiled kernels
    a1 = three_arm.forward_dynamics(q, qd, tau)
    a2 = heavier.forward_dynamics(q, qd, tau)
    assert not np.allclose(a1, a2)
    P = ref_params(heavier)
    assert np.allclose(a2, ref.kkt_forward_dynamics(P, q, qd, tau, None, ("rigid",) * 3)[0], atol=1e-9)
    with pytest.raises(coopdyn.StateError, match="unknown parameter"):
        three_arm.with_params(m_object=1.0)
