"""The spatial closed chain in reduced coordinates (coopdyn_derive.spatial.reduced) against the
Pinocchio/NumPy reference (tests/spatial_kkt_reference.py) and physics: the recovered joints close
the grasps (tip poses from Pinocchio), the recovered rates satisfy A qd = 0 (A from the reference),
vdot is the reference's accelerations, and a torque-free run keeps the grasps closed, the
quaternion unit and the energy to RK4 accuracy.

Two Pandas welding a box (RR: one independent joint each), three UR5s point-grasping a plate
(RRR: three each), and mixed modes (RF, FRF). States and parameters from
tests/test_spatial_closed_chain.py's `sample`. The derivation runs with ``snap=0`` so that its
kinematics are the URDF's numbers, as Pinocchio's are (the UR5's snapped quarter turns differ by
1e-10 otherwise).
"""
from __future__ import annotations

import time

import casadi as ca
import numpy as np
import pinocchio as pin
import pytest

import spatial_kkt_reference as ref
import spatial_reference as sr
import test_spatial_closed_chain as tcc
from coopdyn.core.errors import SpecError
from coopdyn.model.spatial.spec import default_independent
from coopdyn_derive.spatial import closed_chain as cc
from coopdyn_derive.spatial import reduced as rd
from coopdyn_derive.spatial import so3

CASES = [("pandas_weld_box", "RR"), ("ur5s_point_plate", "RRR"), ("pandas_weld_box", "RF"),
         ("ur5s_point_plate", "FRF")]
_CACHE = {}


def settle(chains, cfn, q, P, T=3.0, h=2e-3):
    """The closed chain let down under gravity with every joint damped (5 N m s/rad) and the
    flexible grasps' dampers raised, T seconds of full-coordinate RK4 from rest: (q, qd) near a
    stable equilibrium, qd set to 0 (the run then starts at rest, close to the equilibrium)."""
    N = sum(ch.n for ch in chains)
    arms = [dict(a, damping=np.full(len(a["damping"]), 5.0), d=20.0, d_rot=1.0) for a in P["arms"]]
    flat = cc.pack_params(chains, P["gravity"], arms, P["object"])
    x = np.concatenate([q, np.zeros(N + 6)])
    x, _ = tcc.rk4(cfn, N, x, h, int(round(T / h)), np.zeros(N), np.zeros(6), flat)
    return x[:N + 7], np.zeros(N + 6)


def equilibrium(chains, grasps, modes, cfn, q0, flat):
    """The potential's minimum over closed configurations near q0 (Ipopt in full coordinates, the
    orientation as exp(sigma) times q0's): a stable equilibrium of the torque-free chain. The
    closure rows come from the reduced model's own residual; nothing checked depends on them
    (the runs are checked against Pinocchio)."""
    N = sum(ch.n for ch in chains)
    m = rd._Model(chains, grasps, modes, [None if md == "F" else tuple(range(ch.n - rd.ROWS[g]))
                                          for ch, g, md in zip(chains, grasps, modes)], 0.0)
    F = m.fields(ca.DM(flat))
    x = ca.SX.sym("x", N + 6)
    quat = rd._quat_mul(rd._quat_exp(x[N + 3:N + 6]), ca.DM(q0[N + 3:N + 7]))
    p = ca.DM(q0[N:N + 3]) + x[N:N + 3]
    q = ca.vertcat(ca.DM(q0[:N]) + x[:N], p, quat)
    V = cfn(q, ca.DM.zeros(N + 6), ca.DM.zeros(N), ca.DM.zeros(6), ca.DM(flat))[2]
    R = so3.quat_matrix(quat[0], quat[1:4])
    g = [m._residual(i, *m._kin(i, q[a["q"]], F)[:2], p, R, F) for i, a in m.L.rigid()]
    solver = ca.nlpsol("equilibrium", "ipopt", {"x": x, "f": V, "g": ca.vertcat(*g)},
                       {"ipopt.print_level": 0, "print_time": 0, "ipopt.tol": 1e-12, "ipopt.sb": "yes"})
    sol = solver(x0=np.zeros(N + 6), lbg=0, ubg=0)
    assert solver.stats()["success"], solver.stats()["return_status"]
    return np.array(ca.Function("q", [x], [q])(sol["x"])).reshape(-1)


def build(scenario, modes, seed=0, settled=False, at_rest=None, **sample_kw):
    """(dict of everything a test needs) for a sampled closed state of the scenario, or (settled)
    for the state `settle` reaches from it, closed again by the reduced model's recovery, or
    (at_rest = a speed) for the `equilibrium` near that state with random reduced velocities of
    that size; the independent joints chosen at the state (`default_independent`)."""
    s = tcc.SCENARIOS[scenario]
    chain, model, base, tip = sr.arm_chain(s["arm"])
    chains = [chain] * s["n_arms"]
    rarms = [ref.RefArm(model, base, tip, s["grasp"], m_) for m_ in modes]
    rng = np.random.default_rng(seed)
    q, qd, tau, wrench, P, flat = tcc.sample(s, chains, rarms, rng, **sample_kw)
    if settled:
        key = ("settled", scenario, modes, seed, at_rest is not None)
        if key not in _CACHE:
            cfn = cc.closed_chain(chains, [s["grasp"]] * len(chains), modes, snap=0.0)
            _CACHE[key] = settle(chains, cfn, q, P)
            if at_rest is not None:
                _CACHE[key] = (equilibrium(chains, [s["grasp"]] * len(chains), modes, cfn, _CACHE[key][0], flat),
                               _CACHE[key][1])
        q, qd = _CACHE[key]
    rows = 3 if s["grasp"] == "point" else 6
    independent, at = [], 0
    for i, a in enumerate(rarms):
        t = sr.reference_terms(a.model, a.base, a.tip, q[at:at + a.n], np.zeros(a.n), P["arms"][i]["base_pos"],
                               P["arms"][i]["base_rpy"], P["gravity"], np.zeros(a.n), np.zeros(a.n))
        independent.append(default_independent(t["J"][:rows])[0] if a.mode == "R" else None)
        at += a.n
    key = (scenario, modes, tuple(map(tuple, [x or () for x in independent])))
    if key not in _CACHE:
        grasps = [s["grasp"]] * len(chains)
        _CACHE[key] = (rd.reduced(chains, grasps, modes, independent, snap=0.0),
                       cc.closed_chain(chains, grasps, modes, snap=0.0))
    fns, cfn = _CACHE[key]
    if settled:  # the damped run's small constraint drift removed: the object's pose and twist kept
        z, v, dep = fns["layout"].reduce(q, qd)
        if at_rest is not None:
            v = at_rest * rng.normal(size=v.size)
        fs = num(fns["full_state"](z=z, v=v, qdep_warm=dep, params=flat))
        assert fs["ok"][0] == 1.0
        q, qd = fs["q"], fs["qd"]
    return dict(s=s, chains=chains, rarms=rarms, q=q, qd=qd, tau=tau, wrench=wrench, P=P, flat=flat,
                fns=fns, cfn=cfn, L=fns["layout"], N=sum(c.n for c in chains), rng=rng, independent=independent)


def num(out):
    return {k: np.array(v.full()).reshape(-1) for k, v in out.items()}


def grasp_residuals(c, q):
    """Per rigid arm (position error [m], orientation error [rad]) of the full joints q, from
    Pinocchio's tip pose."""
    N = c["N"]
    p, R = q[N:N + 3], ref.quat_to_matrix(q[N + 3:N + 7])
    out, at = [], 0
    for a, arm in zip(c["rarms"], c["P"]["arms"]):
        if a.mode == "R":
            pt, Rt = ref.tip_pose(a, q[at:at + a.n])
            M = pin.SE3(pin.rpy.rpyToMatrix(*arm["base_rpy"]), np.asarray(arm["base_pos"], float)) * pin.SE3(Rt, pt)
            s = p + R @ arm["grasp_pos"]
            e_p = np.linalg.norm(M.translation - s)
            e_r = np.linalg.norm(pin.log3(R @ pin.rpy.rpyToMatrix(*arm["grasp_rpy"]) @ M.rotation.T)) \
                if a.grasp == "weld" else 0.0
            out.append((e_p, e_r))
        at += a.n
    return out


@pytest.mark.parametrize("scenario,modes", CASES)
def test_recovery_converges_and_closes_the_grasps(scenario, modes):
    c = build(scenario, modes, seed=1 + CASES.index((scenario, modes)))
    L, fns = c["L"], c["fns"]
    z, v, dep = L.reduce(c["q"], c["qd"])
    assert dep.size == sum(3 if g == "point" else 6 for g, m in zip([c["s"]["grasp"]] * len(modes), modes) if m == "R")
    warm = dep + c["rng"].uniform(-1e-3, 1e-3, dep.size)
    out = num(fns["recover"](z=z, qdep_warm=warm, params=c["flat"]))
    print(f"{scenario} {modes}: residual {out['residual']}, pivot {out['pivot']}")
    assert out["ok"][0] == 1.0
    assert np.max(out["residual"]) < 1e-12
    assert np.max(np.abs(out["qdep"] - dep)) < 1e-10  # the sampled state's own dependent joints
    fs = num(fns["full_state"](z=z, v=v, qdep_warm=warm, params=c["flat"]))
    for e_p, e_r in grasp_residuals(c, fs["q"]):
        assert e_p < 1e-12 and e_r < 1e-12, (e_p, e_r)
    # velocity recovery: A qd = 0 with the reference's constraint Jacobian, and qd the sampled one
    A = ref.reference(c["rarms"], fs["q"], fs["qd"], np.zeros(c["N"]), np.zeros(6), c["P"])["A"]
    assert np.max(np.abs(A @ fs["qd"])) < 1e-12
    assert np.max(np.abs(fs["qd"] - c["qd"])) < 1e-10
    # the pivot bounds the dependent Jacobian's smallest singular value from above
    at = 0
    for k, (i, a) in enumerate(L.rigid()):
        qi = fs["q"][a["q"]]
        arm = c["P"]["arms"][i]
        t = sr.reference_terms(c["rarms"][i].model, c["rarms"][i].base, c["rarms"][i].tip, qi, np.zeros(a["n"]),
                               arm["base_pos"], arm["base_rpy"], c["P"]["gravity"], np.zeros(a["n"]), np.zeros(a["n"]))
        sv = np.linalg.svd(t["J"][:a["rows"], a["dep"]], compute_uv=False)[-1]
        print(f"  arm{i}: sigma_min {sv:.4f}, pivot {out['pivot'][k]:.4f}, ratio {out['pivot'][k] / sv:.2f}")
        assert sv <= out["pivot"][k] * (1 + 1e-12)


@pytest.mark.parametrize("scenario,modes", CASES)
def test_vdot_is_the_closed_chains_acceleration(scenario, modes):
    c = build(scenario, modes, seed=20 + CASES.index((scenario, modes)))
    L, fns = c["L"], c["fns"]
    z, v, dep = L.reduce(c["q"], c["qd"])
    warm = dep + c["rng"].uniform(-1e-3, 1e-3, dep.size)
    out = num(fns["vdot"](z=z, v=v, qdep_warm=warm, tau=c["tau"], wrench=c["wrench"], params=c["flat"]))
    assert out["ok"][0] == 1.0
    for qdd in (np.array(c["cfn"](c["q"], c["qd"], c["tau"], c["wrench"], c["flat"])[0]).reshape(-1),
                ref.reference(c["rarms"], c["q"], c["qd"], c["tau"], c["wrench"], c["P"])["qdd"]):
        want = L.reduce(np.zeros(c["N"] + 7), qdd)[1]  # qdd in v's layout
        err = tcc.rel_err(out["vdot"], want)
        assert err < 1e-10, err
    assert np.max(np.abs(out["vdot"])) > 1.0


def simulate(c, T, h=1e-3, check_every=1):
    """Torque-free RK4 steps; returns (max own residual, max Pinocchio residual, max |1 - |quat||,
    energy at start and end, seconds)."""
    L, fns, N = c["L"], c["fns"], c["N"]
    z, v, dep = L.reduce(c["q"], c["qd"])
    step = fns["step"]
    tau, wrench = np.zeros(N), np.zeros(6)

    def energy(z_, v_, d_):
        fs = num(fns["full_state"](z=z_, v=v_, qdep_warm=d_, params=c["flat"]))
        return c["cfn"](fs["q"], fs["qd"], tau, wrench, c["flat"])[2].full()[0, 0], fs["q"]

    E0, _ = energy(z, v, dep)
    own = pino = unit = 0.0
    t0 = time.perf_counter()
    n = int(round(T / h))
    for k in range(n):
        out = step(z, v, dep, tau, wrench, c["flat"], h)
        z, v, dep = (np.array(x.full()).reshape(-1) for x in out[:3])
        assert float(out[5]) == 1.0, (k, out[3], out[4])
        if dep.size:
            own = max(own, float(np.max(out[3].full())))
        unit = max(unit, abs(np.linalg.norm(z[3:7]) - 1))
        if check_every and (k + 1) % check_every == 0 and dep.size:
            fs = num(fns["full_state"](z=z, v=v, qdep_warm=dep, params=c["flat"]))
            pino = max(pino, max(max(e) for e in grasp_residuals(c, fs["q"])))
    secs = time.perf_counter() - t0
    E1, q1 = energy(z, v, dep)
    return own, pino, unit, E0, E1, secs, q1


# (scenario, modes, seed). The mixed case's torque-free flexible arms swing far (1.7 rad in 2 s):
# of seeds 41 to 44, 41 and 44 keep the rigid arm's dependent Jacobian regular for 2 s (42, 43
# reach pivots below 1e-4, where the run stops); the Pandas' RF kept it regular for seed 44 only.
SIM_CASES = [("pandas_weld_box", "RR", 40), ("ur5s_point_plate", "RRR", 40), ("ur5s_point_plate", "FRF", 44)]


@pytest.mark.parametrize("scenario,modes,seed", SIM_CASES)
def test_torque_free_run_keeps_the_grasps_closed(scenario, modes, seed):
    """2 s at h = 1 ms, gravity on, no damping, from near a stable equilibrium (`settle`): the
    grasps' residual below 1e-10 after every step (the step's own and Pinocchio's), the quaternion
    unit to 1e-14, the energy kept to RK4 accuracy.

    From the sampled states themselves a torque-free fall brings some arm's dependent Jacobian
    (for the independent joints chosen at the start) to a singularity within 0.3 to 4 s, and the
    step reports it (ok = 0): a run that long needs the motion to stay where the chosen joints
    can be recovered."""
    c = build(scenario, modes, seed=seed, settled=True, dissipation=False, loads=False)
    own, pino, unit, E0, E1, secs, q1 = simulate(c, 2.0, check_every=1)
    print(f"{scenario} {modes}: max residual {own:.2e} (Pinocchio {pino:.2e}), |q| - 1 max {unit:.1e}, "
          f"energy {E0:.6f} -> drift {E1 - E0:.2e} J ({(E1 - E0) / abs(E0):.1e} relative), {secs:.1f} s")
    assert own < 1e-10 and pino < 1e-10
    assert unit < 1e-14
    assert abs(E1 - E0) < 1e-7 * abs(E0)
    moved = np.max(np.abs(q1[:c["N"]] - c["q"][:c["N"]]))
    print(f"  largest joint change {moved:.3f} rad")
    assert moved > 1e-3


@pytest.mark.parametrize("scenario,modes", [("pandas_weld_box", "RR"), ("ur5s_point_plate", "RRR")])
def test_energy_drift_is_fourth_order(scenario, modes):
    """A large motion (joints moving over 0.8 to 1.3 rad in 0.25 s, gravity on, from the sampled
    state): the residual stays below 1e-10, and doubling h multiplies the energy error by about
    16 (RK4 with the RKMK orientation update)."""
    c = build(scenario, modes, seed=70, dissipation=False, loads=False)
    drifts = []
    for h in (1e-3, 2e-3):
        own, pino, _, E0, E1, _, q1 = simulate(c, 0.25, h=h, check_every=10)
        assert own < 1e-10 and pino < 1e-10
        drifts.append(abs(E1 - E0))
    moved = np.max(np.abs(q1[:c["N"]] - c["q"][:c["N"]]))
    print(f"{scenario} {modes}: energy drift over 0.25 s at h = 1, 2 ms: {drifts[0]:.2e}, {drifts[1]:.2e} J "
          f"(of {abs(E0):.1f}), ratio {drifts[1] / drifts[0]:.1f}, largest joint change {moved:.2f} rad")
    assert moved > 0.5
    assert drifts[0] < 1e-7 * abs(E0)
    assert 12 < drifts[1] / drifts[0] < 20, drifts


@pytest.mark.slow
@pytest.mark.parametrize("scenario,modes,gravity,speed", [("pandas_weld_box", "RR", True, 0.002),
                                                          ("ur5s_point_plate", "RRR", True, 0.002),
                                                          ("ur5s_point_plate", "RRR", False, 0.1)])
def test_forty_second_run_does_not_drift(scenario, modes, gravity, speed):
    """40 s at h = 1 ms, torque-free and undamped. With gravity: from a stable equilibrium (the
    settled state's `equilibrium`) with reduced velocities of `speed`; every equilibrium found
    has an arm close to a singularity (the Pandas' second arm: smallest singular value of its
    6 x 7 Jacobian 0.0026), so the swing must stay small there. Without gravity: the sampled state
    at 0.1 of its sampled velocities (the joints travel over 3 rad)."""
    if gravity:
        c = build(scenario, modes, seed=40, settled=True, at_rest=speed, dissipation=False, loads=False)
    else:
        c = build(scenario, modes, seed=60, gravity=False, dissipation=False, loads=False)
        c = dict(c, qd=speed * c["qd"])
    own, pino, unit, E0, E1, secs, q1 = simulate(c, 40.0, check_every=100)
    moved = np.max(np.abs(q1[:c["N"]] - c["q"][:c["N"]]))
    print(f"40 s {scenario} {modes} gravity {gravity}: max residual {own:.2e} (Pinocchio every 0.1 s {pino:.2e}), "
          f"|q| - 1 max {unit:.1e}, energy drift {E1 - E0:.2e} J ({(E1 - E0) / abs(E0):.1e} relative), "
          f"largest joint change {moved:.3f} rad, {secs:.1f} s")
    assert own < 1e-10 and pino < 1e-10
    assert unit < 1e-14
    assert abs(E1 - E0) < 1e-8 * abs(E0)
    assert moved > 1e-3


def test_unreachable_pose_reports_non_convergence():
    c = build("ur5s_point_plate", "RRR", seed=3)
    L, fns = c["L"], c["fns"]
    z, v, dep = L.reduce(c["q"], c["qd"])
    z_far = z.copy()
    z_far[0:3] += np.array([3.0, 0.0, 0.0])  # 3 m away: beyond a UR5's reach for the first arm at least
    out = num(fns["recover"](z=z_far, qdep_warm=dep, params=c["flat"]))
    assert out["ok"][0] == 0.0
    assert np.max(out["residual"]) > 1e-3
    with pytest.raises(rd.RecoveryError) as e:
        rd.check_recovery(out, L, c["chains"], where="t = 0")
    msg = str(e.value)
    assert msg.startswith("t = 0") and "loop-closure residual" in msg
    bad = [i for k, (i, _) in enumerate(L.rigid()) if out["residual"][k] > 1e-12]
    for i in bad:
        names = [c["chains"][i].joints[j].name for j in L.arms[i]["dep"]]
        assert f"arm{i}" in msg and all(nm in msg for nm in names)
    # the same pose reached: no error
    rd.check_recovery(num(fns["recover"](z=z, qdep_warm=dep, params=c["flat"])), L, c["chains"])


def test_bad_independent_joints_are_named():
    chain = sr.arm_chain("ur5")[0]
    with pytest.raises(SpecError) as e:
        rd.reduced([chain, chain], ["point", "point"], "RF", [(0, 1), (0, 1, 2)])
    msg = str(e.value)
    assert "independent[0]" in msg and "expected 3" in msg and "independent[1]" in msg
    with pytest.raises(SpecError, match="K"):
        rd.reduced([chain], ["point"], "R", [(0, 1, 2)], K=0)


if __name__ == "__main__":  # the measurement: instruction counts
    for scenario, modes in CASES:
        c = build(scenario, modes)
        sc = tcc.SCENARIOS[scenario]
        t0 = time.perf_counter()
        fns = rd.reduced(c["chains"], [sc["grasp"]] * len(modes), modes, c["independent"])
        dt = time.perf_counter() - t0
        counts = {k: f.n_instructions() for k, f in fns.items() if k != "layout"}
        print(f"{scenario:18s} {modes:4s} " + "  ".join(f"{k} {v:7d}" for k, v in counts.items())
              + f"  built in {dt:.1f} s")
