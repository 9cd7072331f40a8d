"""General planar arms: n-link and redundant arms, weld grasps, joint damping and rotor
inertia, checked by physics and by a second formulation:

* the reduced equations (velocity transformation, closed-form recovery) against a full-coordinate
  KKT solve assembled from the generated primitives M, c, A, Adot qd (A comes from CasADi's
  automatic Jacobian of the grasp gaps, not from the hand-built recovery);
* energy conservation without damping, power balance with it, constraint residual over 40 s,
  flexible -> rigid convergence for welds, self-equilibrium of the internal forces;
* the paper's systems unchanged: kernels equal the previous landing's numbers (tests/data).
"""
import json
from pathlib import Path

import numpy as np
import pytest

import coopdyn
from coopdyn.spec import spec_from_dict
from support import perturbed_general, random_state

DATA = Path(__file__).resolve().parent / "data"
GENERAL = {"three_arm_3r": ["RRR", "RFR", "FFF"], "two_arm_weld": ["RR", "RF", "FF"],
           "four_arm": ["RFRF", "RRRR", "FRFF"]}


def kkt_from_primitives(system, q, qd, tau, w, mode):
    """[[M, A_r^T], [A_r, 0]] [qdd; -f_r] = [Q - c - A_f^T f_f; -Adot_r qd] from the generated
    primitives. Returns qdd (nq,) and the stacked grasp wrenches (nw,)."""
    nq = system.nq
    M, c = system.mass_matrix(q, qd)
    gap, A, Adq = system.constraints(q, qd)
    P = system.param_dict()
    Q = np.r_[tau, w] - c
    f = np.zeros(system.nw)
    rows, k = [], 0
    for i, (a, m) in enumerate(zip(system.spec.arms, mode)):
        nc = a.grasp.n_constraints
        r = list(range(k, k + nc))
        k += nc
        if m == "F":
            v = A[r] @ qd
            fi = np.r_[P[f"arm{i + 1}.k"] * gap[r[:2]] + P[f"arm{i + 1}.d"] * v[:2]]
            if nc == 3:
                fi = np.r_[fi, P[f"arm{i + 1}.k_rot"] * gap[r[2]] + P[f"arm{i + 1}.d_rot"] * v[2]]
            f[r] = fi
            Q -= A[r].T @ fi
        else:
            rows += r
    Ar = A[rows]
    K = np.block([[M, Ar.T], [Ar, np.zeros((len(rows), len(rows)))]])
    sol = np.linalg.solve(K, np.r_[Q, -Adq[rows]])
    f[rows] = sol[nq:]
    return sol[:nq], f


def _stack(system, wrench):
    return np.concatenate([wrench[i, :a.grasp.n_constraints] for i, a in enumerate(system.spec.arms)])


def _check_kkt(system, mode, rng, n_states=4):
    for _ in range(n_states):
        q, qd = random_state(system, mode, rng)
        tau = rng.normal(0, 20, system.nj)
        w = rng.normal(0, 10, 3)
        d = system.dynamics(q, qd, tau, w, grasps=mode)
        qdd_k, f_k = kkt_from_primitives(system, q, qd, tau, w, mode)
        sa, sf = max(1.0, np.abs(qdd_k).max()), max(1.0, np.abs(f_k).max())
        assert np.abs(d.qdd - qdd_k).max() < 1e-9 * sa, mode
        assert np.abs(_stack(system, d.wrench) - f_k).max() < 1e-9 * sf, mode
        assert np.array_equal(d.f, d.wrench[:, :2])
        for i, a in enumerate(system.spec.arms):
            if a.grasp.kind == "point":
                assert d.wrench[i, 2] == 0.0
        # K zdd = V with z = (pose, independent joints of rigid arms, joints of flexible arms)
        zdd = d.qdd[system.z_indices(mode)]
        assert d.K.shape == (len(zdd), len(zdd))
        assert np.allclose(d.K @ zdd, d.V, atol=1e-9 * max(1, np.abs(d.V).max()))
        assert np.allclose(d.K, d.K.T, atol=1e-9) and np.all(np.linalg.eigvalsh(d.K) > 0)
        # rigid grasps: the accelerations keep the constraints
        _, A, Adq = system.constraints(q, qd)
        k = 0
        for a, m in zip(system.spec.arms, mode):
            nc = a.grasp.n_constraints
            if m == "R":
                assert np.abs(A[k:k + nc] @ d.qdd + Adq[k:k + nc]).max() < 1e-9 * sa
            k += nc
        # internal forces: E_bar of the wrenches, and what they describe is self-equilibrated
        G, E, Eb, W = system.grasp_map(q[-1])
        fw = _stack(system, d.wrench)
        assert np.allclose(d.t, Eb @ fw, atol=1e-9 * sf)
        assert np.allclose(system.internal_forces(q, d.wrench), d.t, atol=1e-9 * sf)
        assert np.abs(G @ E).max() < 1e-12
        assert np.allclose(np.linalg.solve(W, np.r_[G @ fw, d.t]), fw, atol=1e-8 * sf)


@pytest.mark.parametrize("name", sorted(GENERAL))
def test_reduced_equations_equal_kkt_of_the_full_coordinates(bundled, name):
    system = bundled(name)
    rng = np.random.default_rng(len(name))
    for mode in GENERAL[name]:
        _check_kkt(system, mode, rng)
        _check_kkt(perturbed_general(system, rng), mode, rng, n_states=2)


def test_weld_moment_and_redundant_coordinates_are_what_the_issue_names(bundled):
    s3 = bundled("three_arm_3r")
    q, qd = s3.initial_state()
    K, V = s3.reduced_equations(q, qd, np.zeros(9))
    assert K.shape == (6, 6)        # pose + one independent joint per arm
    K, V = s3.reduced_equations(q, qd, np.zeros(9), grasps="RFR")
    assert K.shape == (3 + 2 + 3, 3 + 2 + 3)
    assert s3.z_indices("RFR") == [9, 10, 11, 0, 6, 3, 4, 5]
    sw = bundled("two_arm_weld")
    q, qd = sw.initial_state()
    wr = sw.grasp_wrenches(q, qd, np.zeros(6))
    assert wr.shape == (2, 3)
    # released at rest under gravity with no torques the tray falls; the wrenches of the welds and
    # its weight give its acceleration (Newton-Euler of the object)
    G = sw.grasp_map(q[-1])[0]
    acc = sw.forward_dynamics(q, qd, np.zeros(6))
    assert acc[-2] < -1.0
    m_o = sw.param_dict()["m_obj"]
    F = G @ _stack(sw, wr)
    assert np.allclose(F + np.r_[0, -9.81 * m_o, 0], np.r_[m_o * acc[-3:-1], 0.12 * acc[-1]], atol=1e-9)


def test_consistent_state_takes_the_independent_joints(bundled):
    s = bundled("three_arm_3r")
    q0, _ = s.initial_state()
    joints = [[q0[0] + 0.1], [q0[3] - 0.05], None]
    rates = [[0.3], [0.0], [-0.2]]
    q, qd = s.consistent_state(q0[-3:], (0.05, -0.02, 0.1), joints=joints, joint_rates=rates)
    assert q[0] == joints[0][0] and q[3] == joints[1][0] and q[6] == q0[6]
    assert qd[0] == 0.3 and qd[6] == -0.2
    gap, A, _ = s.constraints(q)
    assert np.abs(gap).max() < 1e-12 and np.abs(A @ qd).max() < 1e-12
    with pytest.raises(coopdyn.StateError, match=r"joints\[1\].*1 independent joint"):
        s.consistent_state(q0[-3:], joints=[None, [0.1, 0.2], None])


def _free_run(system, mode, duration, twist, dt=1e-3):
    q0, _ = system.initial_state()
    q, qd = system.consistent_state(q0[-3:], twist)
    return coopdyn.simulate(system, duration, dt, grasps=mode, initial=(q, qd), kp=0.0, kd=0.0)


@pytest.mark.slow
@pytest.mark.parametrize("name,mode,duration,gravity", [
    ("three_arm_3r", "RRR", 10.0, True), ("three_arm_3r", "RFR", 10.0, True), ("four_arm", "RFRF", 10.0, True),
    ("two_arm_weld", "RR", 10.0, False), ("two_arm_weld", "FR", 10.0, False), ("two_arm_weld", "FF", 10.0, False),
    # with gravity the tray falls (no torques): 0.6 s of it (1.2 m) before the arms fold
    ("two_arm_weld", "RR", 0.6, True), ("two_arm_weld", "FF", 0.6, True)])
def test_energy_is_conserved_without_damping_and_balances_power_with_it(bundled, name, mode, duration, gravity):
    base = bundled(name)
    if not gravity:
        base = base.with_params({"gravity_y": 0.0})
    undamped = {f"arm{i + 1}.b{j + 1}": 0.0 for i, a in enumerate(base.spec.arms) for j in range(a.n_links)}
    undamped |= {f"arm{i + 1}.d": 0.0 for i in range(base.n_arms)}
    undamped |= {f"arm{i + 1}.d_rot": 0.0 for i, a in enumerate(base.spec.arms) if a.grasp.kind == "weld"}
    s = base.with_params(undamped)
    twist = (0.03, -0.02, 0.05)
    r = _free_run(s, mode, duration, twist)
    assert r.success
    E = r.energy
    assert np.abs(E - E[0]).max() < 1e-6 * max(1.0, np.abs(E).max()), (name, mode)
    # damped (the file's damping, and 0.3 N m s/rad per joint where it has none): the energy
    # change equals the integrated power of the dampers (trapezoid rule at 1 ms)
    damped = {k: 0.3 for k in undamped if ".b" in k} if name != "two_arm_weld" else {}
    s = base.with_params(damped)
    r = _free_run(s, mode, duration, twist)
    dE = r.energy - r.energy[0]
    work = np.r_[0, np.cumsum(0.5 * (r.power[1:] + r.power[:-1]) * np.diff(r.t))]
    assert dE[-1] < -1e-4 * max(1.0, np.abs(E).max())     # something really dissipates
    assert np.abs(dE - work).max() < 1e-4 * np.abs(dE).max(), (name, mode)


@pytest.mark.slow
@pytest.mark.parametrize("name", ["three_arm_3r", "two_arm_weld"])
def test_rigid_redundant_and_weld_grasps_do_not_drift_over_40_s(bundled, name):
    s = bundled(name)
    r = coopdyn.simulate(s, 40.0, grasps="R" * s.n_arms, wrench=(2.0, -1.0, 0.3), kp=30.0, kd=3.0,
                         record_every=10)
    assert r.success
    assert r.constraint_residual.max() < 1e-9
    assert np.ptp(r.q[:, -3]) > 1e-3  # the object really moved


@pytest.mark.slow
def test_flexible_weld_converges_to_the_rigid_weld(bundled):
    s = bundled("two_arm_weld")
    rigid = coopdyn.simulate(s, 0.5, grasps="RR", kp=30.0, kd=3.0)
    errs = []
    for k in (1e4, 1e5, 1e6):
        stiff = s.with_params({"arm1.k": k, "arm2.k": k, "arm1.k_rot": k / 10, "arm2.k_rot": k / 10,
                               "arm1.d": 2 * np.sqrt(k * 5), "arm2.d": 2 * np.sqrt(k * 5),
                               "arm1.d_rot": 2 * np.sqrt(k / 10 * 0.05), "arm2.d_rot": 2 * np.sqrt(k / 10 * 0.05)})
        flex = coopdyn.simulate(stiff, 0.5, dt=2e-5 if k >= 1e6 else 1e-4, grasps="FF", kp=30.0, kd=3.0,
                                record_every=50 if k >= 1e6 else 10)
        errs.append(np.abs(flex.q[-1, -3:] - rigid.q[-1, -3:]).max())
    assert errs[2] < errs[1] < errs[0]
    assert errs[2] < 2e-3


def test_singular_sub_chain_stops_with_time_arm_and_joints(bundled):
    s = bundled("three_arm_3r")
    # push the object away from arm 2 until its recovered sub-chain stretches out
    r = coopdyn.simulate(s, 10.0, grasps="RRR", wrench=(0.0, -60.0, 0.0), kp=0.0, kd=0.0,
                         raise_on_failure=False)
    assert not r.success
    assert "recovered joints" in r.message and "arm " in r.message and "t = " in r.message
    assert len(r.t) > 10  # what was computed is kept


def _three_r_dict():
    import tomllib
    from importlib import resources
    return tomllib.loads((resources.files("coopdyn") / "systems" / "three_arm_3r.toml").read_text())


@pytest.mark.parametrize("edit,pattern", [
    (lambda d: d["arms"][0].update(link_lengths=[1.0]), r"arms\[0\]\.link_lengths': expected at least 2 links"),
    (lambda d: d["arms"][0].update(link_masses=[7.0, 6.0]), r"arms\[0\]\.link_masses': expected a list of 3"),
    (lambda d: d["arms"][1].update(joint_damping=[0.1, -0.2, 0.0]), r"arms\[1\]\.joint_damping': expected 3 numbers >= 0"),
    (lambda d: d["arms"][1].update(rotor_inertias=[0.1, 0.1]), r"arms\[1\]\.rotor_inertias': expected a list of 3"),
    (lambda d: d["arms"][2].update(independent_joints=[4]), r"arms\[2\]\.independent_joints': expected distinct joint numbers in 1\.\.3"),
    (lambda d: d["arms"][2].update(independent_joints=[1, 2]), r"arms\[2\]\.independent_joints': expected 1 joint"),
    (lambda d: d["arms"][0]["grasp"].update(kind="glue"), r"arms\[0\]\.grasp\.kind': expected 'point' or 'weld'"),
    (lambda d: d["arms"][0]["grasp"].update(kind="weld"), r"arms\[0\]\.grasp\.angle_deg': missing"),
    (lambda d: d["arms"][0]["grasp"].update(rot_stiffness=3.0), r"only a weld grasp"),
])
def test_bad_general_arm_fields_are_named(edit, pattern):
    d = _three_r_dict()
    edit(d)
    with pytest.raises(coopdyn.SpecError, match=pattern):
        spec_from_dict(d, source="three_arm_3r.toml")


def test_weld_angle_is_taken_on_the_initial_joints_branch():
    """angle_deg = -180 is the same weld as +180: it is shifted by 2 pi onto the file's initial
    joints, so the constraint and the rotational spring start at zero."""
    import tomllib
    from importlib import resources
    d = tomllib.loads((resources.files("coopdyn") / "systems" / "two_arm_weld.toml").read_text())
    d["arms"][1]["grasp"]["angle_deg"] = -180.0
    spec = spec_from_dict(d)
    assert spec.arms[1].grasp.angle == pytest.approx(np.pi)
    s = coopdyn.System(spec)
    q, qd = s.initial_state()
    assert np.abs(s.constraints(q)[0]).max() < 1e-12
    assert np.abs(s.grasp_wrenches(q, qd, np.zeros(6), grasps="FF")[:, 2]).max() < 1e-9
    ref = coopdyn.load_system("two_arm_weld")
    assert s.energy(q, qd, grasps="FF") == pytest.approx(ref.energy(*ref.initial_state(), grasps="FF"))


def test_flexible_weld_needs_its_rotational_stiffness(bundled):
    s = bundled("two_arm_weld").with_params({"arm1.k_rot": 0.0})
    with pytest.raises(coopdyn.StateError, match=r"arm 1 is a flexible weld.*rot_stiffness"):
        s.mode("FR")
    assert s.mode("RR") == "RR"


def test_spec_messages_for_general_arms_are_single_and_named():
    d = _three_r_dict()
    d["arms"][0]["link_lengths"] = [1.0]
    with pytest.raises(coopdyn.SpecError) as e:
        spec_from_dict(d)
    assert str(e.value).count("arms[0]") == 1
    d = _three_r_dict()
    d["arms"][0]["grasp"]["kind"] = "Weld"
    with pytest.raises(coopdyn.SpecError) as e:
        spec_from_dict(d)
    assert "expected 'point' or 'weld'" in str(e.value) and "only a weld" not in str(e.value)
    d = _three_r_dict()
    d["arms"][1]["name"] = 5
    with pytest.raises(coopdyn.SpecError, match=r"arms\[1\]\.name': expected a string"):
        spec_from_dict(d)


def test_weld_specific_errors_are_named():
    import tomllib
    from importlib import resources
    base = tomllib.loads((resources.files("coopdyn") / "systems" / "two_arm_weld.toml").read_text())
    d = json.loads(json.dumps(base))
    d["arms"][0]["grasp"]["type"] = "flexible"
    del d["arms"][0]["grasp"]["rot_stiffness"]
    with pytest.raises(coopdyn.SpecError, match=r"arms\[0\]\.grasp\.rot_stiffness': missing \(required for a flexible weld\)"):
        spec_from_dict(d)
    d = json.loads(json.dumps(base))
    for key in ("link_lengths", "link_masses", "link_inertias", "torque_limits", "joint_damping", "rotor_inertias"):
        d["arms"][1][key] = d["arms"][1][key][:2]
    d["arms"][1]["initial_joints_deg"] = [60.0, 60.0]
    with pytest.raises(coopdyn.SpecError, match=r"arms\[1\]\.link_lengths': expected at least 3 links for a rigid weld"):
        spec_from_dict(d)
    d = json.loads(json.dumps(base))
    a = d["arms"][0]
    for key in ("link_lengths", "link_masses", "link_inertias", "torque_limits", "joint_damping", "rotor_inertias"):
        a[key] = a[key] + [a[key][-1]]
    a["initial_joints_deg"] = a["initial_joints_deg"] + [0.0]
    a["independent_joints"] = [4]   # a weld recovers its last joint: this sub-chain cannot close
    with pytest.raises(coopdyn.SpecError, match=r"arms\[0\]\.independent_joints': expected a list without the last joint"):
        spec_from_dict(d)
    d = json.loads(json.dumps(base))
    d["arms"][0]["grasp"]["angle_deg"] = 20.0
    with pytest.raises(coopdyn.SpecError, match=r"arms\[0\]\.grasp\.angle_deg'"):
        spec_from_dict(d)


def test_paper_systems_kernels_equal_the_previous_landing():
    """Inputs and outputs recorded with the code before general arms existed (scripts in the
    commit that added tests/data); the parameters new since then (joint damping, rotor inertia)
    are zero."""
    ref = json.loads((DATA / "regression_kernels.json").read_text())
    checked = 0
    for name in ("three_arm", "two_arm_bar"):
        s = coopdyn.load_system(name)
        P = ref[f"{name}/params"]
        assert set(P) <= set(s.param_names)
        s = s.with_params({k: P.get(k, 0.0) for k in s.param_names})
        nj = s.nj
        for key, v in ref.items():
            if not key.startswith(name + "/") or key.count("/") != 2:
                continue
            mode = key.split("/")[1]
            ks = s.kernels(mode)
            got = {"fd": ks["fd"](v["q"], v["qd"], v["tau"], v["w"], s.params),
                   "rhs": ks["rhs"](v["y"], v["tau"], v["w"], s.params),
                   "step": ks["step"](v["y"], v["tau"], v["w"], s.params, [1e-3]),
                   "state": ks["state"](v["y"], v["q"][:nj], s.params),
                   "outputs": ks["outputs"](v["y"], v["q"][:nj], v["tau"], v["w"], s.params)}
            for k, outs in got.items():
                for a, b in zip(outs, v[k]):
                    b = np.asarray(b)
                    assert np.allclose(a, b, rtol=1e-12, atol=1e-12 * max(1.0, np.abs(b).max())), (key, k)
                    checked += 1
        for nm, args in (("constraints", None), ("mass", None)):
            q0, qd0 = s.initial_state()
            for a, b in zip(s._common(nm)(q0, qd0, s.params), ref[f"{name}/{nm}"]):
                assert np.allclose(a, b, rtol=1e-12, atol=1e-12)
        for a, b in zip(s._common("grasp_map")([0.3], s.params), ref[f"{name}/grasp_map"]):
            assert np.allclose(a, b, rtol=1e-12, atol=1e-12)
    assert checked > 300


@pytest.mark.slow
def test_paper_simulations_and_scenarios_equal_the_previous_landing():
    sims = json.loads((DATA / "regression_simulate.json").read_text())
    for key, v in sims.items():
        name, mode = key.split("/")
        r = coopdyn.simulate(coopdyn.load_system(name), 2.0, grasps=mode, wrench=(3.0, -2.0, 0.5))
        for sig, arr in (("q", r.q), ("f", r.grasp_forces), ("t", r.internal_forces), ("energy", r.energy)):
            b = np.asarray(v[sig])
            assert np.allclose(arr[::100], b, rtol=1e-12, atol=1e-12 * max(1.0, np.abs(b).max())), (key, sig)
    scen = json.loads((DATA / "regression_scenarios.json").read_text())
    for nm, v in scen.items():
        r = coopdyn.run_scenario(nm)
        assert len(r.signals["q"]) == v["n"]
        for k, want in v["metrics"].items():
            got = r.metrics[k]
            if want is None:
                assert got != got, (nm, k)
            else:
                assert got == pytest.approx(want, rel=1e-9, abs=1e-12), (nm, k)
        assert np.allclose(r.signals["q"][-1], v["q_end"], rtol=1e-9, atol=1e-12)


REF_MODES = {"three_arm": None, "two_arm_bar": None, "three_arm_3r": None, "two_arm_weld": None,
             "four_arm": ["RRRR", "FFFF", "RFRF", "FRRF"]}


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(REF_MODES))
def test_generated_model_equals_the_independent_reference(bundled, name):
    """Accelerations, grasp wrenches, internal forces, energy and power against the independent
    NumPy model (its own derivation: link velocities, complex step, KKT), every grasp mode, with
    the bundled numbers and with gravity, joint damping, rotor inertia and off-axis centres of mass."""
    import reference_model as ref
    from support import ref_general
    base = bundled(name)
    rng = np.random.default_rng(3 + len(name))
    modes = REF_MODES[name] or list(base.manifest["modes"])
    for system in (base, perturbed_general(base, rng)):
        S = ref_general(system)
        for mode in modes:
            for _ in range(2):
                q, qd = random_state(system, mode, rng)
                tau = rng.normal(0, 20, system.nj)
                w = rng.normal(0, 10, 3)
                d = system.dynamics(q, qd, tau, w, grasps=mode)
                qdd_r, W_r = ref.forward_dynamics(S, q, qd, tau, w, types=mode)
                sa, sf = max(1.0, np.abs(qdd_r).max()), max(1.0, np.abs(W_r).max())
                assert np.abs(d.qdd - qdd_r).max() < 1e-9 * sa, (name, mode)
                assert np.abs(d.wrench - W_r).max() < 1e-9 * sf, (name, mode)
                t_r = ref.system_internal_forces(S, q[-1], W_r)
                assert np.abs(d.t - t_r).max() < 1e-9 * sf, (name, mode)
                E_r = ref.system_energy(S, q, qd, types=mode)
                assert d.energy == pytest.approx(E_r, rel=1e-9, abs=1e-9)
                P_r = ref.system_power(S, q, qd, tau, w, types=mode)
                assert d.power == pytest.approx(P_r, rel=1e-9, abs=1e-9)


OTHER = {"mixed": ["RR", "FR", "RF"], "weld4": ["RR", "FR"], "four": ["RFRF", "FFFF", "RFFR"]}


@pytest.fixture(scope="module")
def other_systems(tmp_path_factory):
    """The reference model's own test systems (tests/test_reference_model_general.py), generated and
    compiled here: non-default independent joints (a 4-link arm recovering joints 2 and 4 through a
    two-link virtual group), a redundant 4-link weld, a flexible weld on a 2-link arm (never rigid)."""
    pytest.importorskip("casadi")
    import tomllib  # noqa: F401  (the dicts are what a TOML file parses to)
    from coopdyn.spec import spec_from_dict
    from coopdyn_derive.emit import generate
    from test_reference_model_general import SYSTEMS
    out = tmp_path_factory.mktemp("generated")
    systems = {}
    for name in OTHER:
        spec = spec_from_dict(json.loads(json.dumps(SYSTEMS[name])), source=f"{name}.toml")
        generate(spec, out)
        systems[name] = coopdyn.System(spec, generated=out)
    return systems


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(OTHER))
def test_other_structures_equal_the_reference(other_systems, name):
    import reference_model as ref
    import test_reference_model_general  # noqa: F401
    from support import ref_general
    system = other_systems[name]
    if name == "four":
        assert "R" not in "".join(m[1] for m in system.manifest["modes"])  # arm 2: 2 links, weld
        assert not system.manifest["controllers"]
        with pytest.raises(coopdyn.StateError, match="cannot be rigid"):
            system.mode("RRRR")
        # its tip still moves with the grasp point in a consistent state (the point part)
        q0, _ = system.initial_state()
        q, qd = system.consistent_state(q0[-3:], (0.1, 0.05, 0.2))
        _, A, _ = system.constraints(q)
        assert np.abs(A @ qd)[[0, 1, 2, 3, 5, 6, 7, 8]].max() < 1e-12  # every point row; not the weld angle
        d = json.loads(json.dumps(test_reference_model_general.SYSTEMS["four"]))
        d["arms"][1]["independent_joints"] = []
        assert spec_from_dict(d).arms[1].independent_joints == ()
    rng = np.random.default_rng(len(name))
    for sysv in (system, perturbed_general(system, rng)):
        S = ref_general(sysv)
        for mode in OTHER[name]:
            for _ in range(2):
                q, qd = random_state(sysv, mode, rng)
                tau = rng.normal(0, 10, sysv.nj)
                w = rng.normal(0, 5, 3)
                d = sysv.dynamics(q, qd, tau, w, grasps=mode)
                qdd_r, W_r = ref.forward_dynamics(S, q, qd, tau, w, types=mode)
                sa, sf = max(1.0, np.abs(qdd_r).max()), max(1.0, np.abs(W_r).max())
                assert np.abs(d.qdd - qdd_r).max() < 1e-9 * sa, (name, mode)
                assert np.abs(d.wrench - W_r).max() < 1e-9 * sf, (name, mode)
                assert np.abs(d.t - ref.system_internal_forces(S, q[-1], W_r)).max() < 1e-9 * sf
                assert d.energy == pytest.approx(ref.system_energy(S, q, qd, types=mode), rel=1e-9, abs=1e-9)
    # the recovered joints keep the rigid grasps over a run (4-link arm: joints 2 and 4 recovered)
    mode = OTHER[name][0]
    r = coopdyn.simulate(system, 1.0, grasps=mode, kp=300.0, kd=30.0, wrench=(1.0, -1.0, 0.2), record_every=10)
    assert r.success and r.constraint_residual.max() < 1e-9
