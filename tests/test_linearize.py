"""Linearised stability of the sampled closed loop (coopdyn.linearize): the generated
Jacobian of the one-period map against central finite differences of that map; the map against
one period of the compiled loop; the eigenvalues against the designated impedance and the
internal-force loop's own analysis; inert states; the spectral-radius map."""
import numpy as np
import pytest

import coopdyn
from coopdyn import linear as LZ

pytest.importorskip("casadi")  # the one-period map is generated on first use

NO_WALL = {"obstacle": {"enabled": False}}


@pytest.fixture(scope="module")
def rigid():
    """MIC on rigid grasps holding its start pose, no wall: the paper's gains and closed loop
    (Kt = 0.5, Kti = 20 /s)."""
    system = coopdyn.load_system("three_arm")
    lin = coopdyn.linearize("mic_rigid_contact", overrides=NO_WALL, system=system)
    return system, lin


def _plan(system, scenario, duration, **kw):
    s, args, ini = LZ._held(scenario, None, system, NO_WALL, duration)
    return coopdyn.control.plan_run(s, initial=ini, **{k: v for k, v in args.items() if k != "params"}, **kw)


def test_the_jacobian_equals_central_differences_of_the_map(rigid):
    """Step h = 1e-6 (1 + |x_j|) per state; agreement to 1e-7 of the largest entry of A."""
    system, lin = rigid
    plan = _plan(system, "mic_rigid_contact", 0.5)
    period = LZ._Period(plan.system, plan)
    args = LZ._inputs(plan)
    x = lin.x_star + np.random.default_rng(0).normal(0, 1e-4, lin.x_star.size)  # near, not at, the point
    _, A = period(x, **args)
    fd = np.empty_like(A)
    for j in range(x.size):
        h = 1e-6 * (1 + abs(x[j]))
        e = np.zeros_like(x)
        e[j] = h
        fd[:, j] = (period(x + e, **args)[0] - period(x - e, **args)[0]) / (2 * h)
    assert np.abs(fd - A).max() <= 1e-7 * np.abs(A).max()
    assert np.abs(A).max() > 0.5  # not a map of zeros


def test_the_map_is_one_period_of_the_compiled_loop(rigid):
    """Phi from (y0, zero states, zero torques) is what the compiled loop reaches in one control
    period from y0 (which starts with zero torques and integrals)."""
    system, _ = rigid
    plan = _plan(system, "mic_flexible", 1e-3)
    r = coopdyn.control.execute(plan, metrics=False)
    period = LZ._Period(plan.system, plan)
    x0 = np.r_[plan.y0, np.zeros(period.nx + period.nj)]
    x1, _ = period(x0, **LZ._inputs(plan))
    y = r.signals["y_final"]
    assert np.abs(x1[:y.size] - y).max() <= 1e-12 * max(1.0, np.abs(y).max())
    assert np.abs(x1[-period.nj:] - r.tau[-1]).max() <= 1e-9 * max(1.0, np.abs(r.tau[-1]).max())


def test_eigenvalues_are_the_designated_impedance_and_the_tension_loop(rigid):
    """Rigid grasps: the object's error obeys m_des e'' + Kd e' + Kp e = 0 in x, y and (times
    rho^2) phi, so exp(s T) appears three times for each root s; the sampled tension loop
    e_(k+1) = -(Kt + Kti T) e_k - Kti S_(k-1), S_k = S_(k-1) + T e_k (docs/controllers.md) gives
    the roots of z^2 + (Kt + Kti T - 1) z - (Kt + Kti T) + Kti T = 0, three times (one per tension)."""
    _, lin = rigid
    T, m, kd, kp, kt, kti = 1e-3, 10.0, 600.0, 3000.0, 0.5, 20.0
    ev = lin.eigenvalues
    s_slow, s_fast = sorted(np.roots([m, kd, kp]), key=abs)
    for z, tol in ((np.exp(s_slow * T), 1e-5), (np.exp(s_fast * T), 5e-3)):  # the ZOH delays the fast pole
        close = np.abs(ev - z) < tol * abs(z)
        assert close.sum() == 3, (z, ev)
    a = kt + kti * T
    for z in np.roots([1.0, a - 1.0, -a + kti * T]):
        assert (np.abs(ev - z) < 1e-6).sum() == 3, (z, ev)
    assert lin.stable and lin.spectral_radius == pytest.approx(np.exp(s_slow * T), rel=1e-5)
    assert lin.residual < 1e-9 and not lin.saturated and lin.control_dt == T


def test_an_open_internal_force_loop_has_inert_integrals(bundled):
    """With the open loop the tension integral neither changes nor acts: reported as inert and
    left out of the spectrum (its eigenvalue 1 is not marginal stability)."""
    lin = coopdyn.linearize("mic_internal_open", overrides=NO_WALL, system=bundled("three_arm"))
    assert lin.attrs["inert_states"] == ["t_int[0]", "t_int[1]", "t_int[2]"]
    assert lin.stable and lin.spectral_radius < 1.0


def test_stability_map_is_the_spectral_radius_of_linearize_over_a_grid(rigid):
    system, _ = rigid
    grid = {"Kp": [300.0, 3000.0], "Kd": [60.0, 600.0, 6000.0]}
    m = coopdyn.stability_map("mic_rigid_contact", grid, overrides=NO_WALL, system=system)
    assert m["spectral_radius"].shape == (2, 3) and m["stable"].all()
    one = coopdyn.linearize("mic_rigid_contact", overrides=NO_WALL, system=system, params={"Kp": 300.0, "Kd": 6000.0})
    assert m["spectral_radius"][0, 2] == pytest.approx(one.spectral_radius, rel=1e-9)
    with pytest.raises(coopdyn.StateError, match=r"\['Kq'\] are not parameters of law 'mic'"):
        coopdyn.stability_map("mic_rigid_contact", {"Kq": [1.0]}, overrides=NO_WALL, system=system)


def test_stability_map_over_the_tension_loop_gains_matches_its_analysis(rigid):
    """Kt x Kti of the built-in loop (given as internal gains): the spectral radius is at least the
    larger root modulus of the sampled tension loop's characteristic polynomial, and the map says
    unstable exactly where that root leaves the unit circle (Kt >= 1 here)."""
    system, _ = rigid
    kts, ktis = np.array([0.2, 0.6, 0.95, 1.05, 1.3]), np.array([5.0, 20.0])
    m = coopdyn.stability_map("mic_rigid_contact", {"Kt": kts, "Kti": ktis}, overrides=NO_WALL, system=system)
    T = 1e-3
    for i, kt in enumerate(kts):
        for j, kti in enumerate(ktis):
            a = kt + kti * T
            root = np.abs(np.roots([1.0, a - 1.0, -a + kti * T])).max()
            assert m["spectral_radius"][i, j] >= root - 1e-9
            assert bool(m["stable"][i, j]) == (root < 1.0), (kt, kti)
