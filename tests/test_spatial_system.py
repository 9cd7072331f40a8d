"""Physics checks of the runtime `SpatialSystem` (runtime/model/spatial/system.py) on the two bundled
spatial systems, two_panda_box (grasp modes RR, FF) and three_ur5_plate (RRR, FFF, RFR):

1. forward_dynamics, grasp_wrenches, energy and power equal the independent NumPy + Pinocchio KKT
   (tests/spatial_kkt_reference.py) at consistent states with random poses, twists, torques and
   wrenches, with the file's parameters and with perturbed ones (`with_params`);
2. internal_forces: t = E_bar w, G E = 0, W = [G; E_bar] square and invertible, a virtual link's
   tension read back, the maps equal to `coopdyn_derive.spatial.grasp.grasp_map` and G to one
   written here;
3. consistent_state closes the rigid grasps (position and velocity residuals below 1e-12) and says
   what is wrong with bad input;
4. energy: kept by torque-free, gravity-free, undamped runs (rigid to 1e-10; flexible: RK4's own
   O(h^5) dissipation of the spring modes, shown by halving the step); with dampers and PD torques
   the energy change equals the trapezoid integral of the recorded power to the trapezoid's O(h^2)
   error (estimated from the same samples; halving the step divides the mismatch by 4);
5. flexible welds converge to the rigid ones as the stiffness grows (error about 1/k);
6. 40 s PD-held runs keep the rigid grasps closed to 1e-10 and the quaternion at unit norm;
7. the Python callback loop equals the compiled loop bit for bit; a stopped run raises
   `SimulationError` naming the arm, its recovered joints and the pivot, or keeps its samples.

Every mode compiles once per session (about 15-35 s each on first use; cached on disk after).
The measured numbers are in the docstrings of the tests.
"""
from __future__ import annotations

import re
import warnings

import numpy as np
import pinocchio as pin
import pytest

import coopdyn
import spatial_kkt_reference as ref
import spatial_reference as sr
from coopdyn.core.errors import SimulationError, StateError
from coopdyn_derive.spatial import grasp as dgrasp

ARM_OF = {"panda.urdf": "panda", "ur5_robot.urdf": "ur5"}
CASES = [("two_panda_box", "RR"), ("two_panda_box", "FF"), ("three_ur5_plate", "RRR"),
         ("three_ur5_plate", "FFF"), ("three_ur5_plate", "RFR")]
RTOL = 1e-9
SNAP_RTOL = 1e-12  # against the reference with the URDFs' quarter turns snapped as the derivation's


def _load(name):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the Panda's locked finger joints
        return coopdyn.load_system(name)


@pytest.fixture(scope="module")
def systems():
    return {name: _load(name) for name in ("two_panda_box", "three_ur5_plate")}


_PIN = {}


def snapped(model, tol=1e-9):
    """A copy of a Pinocchio model with the rotation entries of its joint and frame placements
    within `tol` of 0 or +-1 set to them: the URDF's 1.57079632679 quarter turns made exact, as the
    derivation's ``snap`` does (derive/spatial/dynamics.py)."""
    def snap(M):
        R = np.array(M.rotation)
        R[np.abs(R) < tol] = 0.0
        one = np.abs(np.abs(R) - 1.0) < tol
        R[one] = np.sign(R[one])
        return pin.SE3(R, np.array(M.translation))
    model = pin.Model(model)
    for i in range(len(model.jointPlacements)):
        model.jointPlacements[i] = snap(model.jointPlacements[i])
    for i in range(model.nframes):
        frame = model.frames[i]
        frame.placement = snap(frame.placement)
        model.frames[i] = frame
    return model


def ref_arms(system, mode, snap=False):
    """The reference's arms: the bundled URDF read by Pinocchio (fingers locked), one per arm;
    `snap`: with its quarter turns made exact (`snapped`)."""
    out = []
    for a, m in zip(system.spec.arms, mode):
        arm = ARM_OF[a.urdf.rsplit("/", 1)[-1]]
        if (arm, snap) not in _PIN:
            model, base, tip, _ = sr.arm_model(arm)
            _PIN[arm, snap] = (snapped(model) if snap else model), base, tip
        model, base, tip = _PIN[arm, snap]
        assert (base, tip) == (a.base_link, a.tip_link)
        out.append(ref.RefArm(model, base, tip, a.grasp.kind, m))
    return out


def ref_params(system):
    """The runtime's named parameters (`param_dict`) in the reference's dict."""
    d = system.param_dict()

    def inertia(a, b):
        return d.get(f"I_obj.{a}{b}", d.get(f"I_obj.{b}{a}"))
    arms = []
    for i, a in enumerate(system.spec.arms):
        def g(*keys):
            return np.array([d[f"arm{i + 1}.{k}"] for k in keys])
        n = range(1, a.n_joints + 1)
        arms.append(dict(base_pos=g("base_x", "base_y", "base_z"), base_rpy=g("base_roll", "base_pitch", "base_yaw"),
                         grasp_pos=g("grasp_x", "grasp_y", "grasp_z"),
                         grasp_rpy=g("grasp_roll", "grasp_pitch", "grasp_yaw"),
                         k=d[f"arm{i + 1}.k"], d=d[f"arm{i + 1}.d"], k_rot=d[f"arm{i + 1}.k_rot"],
                         d_rot=d[f"arm{i + 1}.d_rot"], damping=g(*[f"joint_damping[{j}]" for j in n]),
                         rotor=g(*[f"rotor_inertia[{j}]" for j in n])))
    return dict(gravity=np.array([d["gravity_x"], d["gravity_y"], d["gravity_z"]]), arms=arms,
                object=dict(m=d["m_obj"], I_b=np.array([[inertia(a, b) for b in "xyz"] for a in "xyz"])))


def rel_err(got, want):
    got, want = np.asarray(got, dtype=float), np.asarray(want, dtype=float)
    assert got.shape == want.shape
    return float(np.max(np.abs(got - want)) / max(np.max(np.abs(want)), 1e-300))


def kept_joints(system, mode, i):
    a = system.spec.arms[i]
    return list(a.independent_joints) if mode[i] == "R" else list(range(a.n_joints))


def random_state(system, mode, rng, move=0.02, twist_sd=0.2, rate_sd=0.3, stretch=0.003):
    """A state on the rigid grasps of `mode` near the initial pose: the pose moved by about `move`
    (m, rad), a random twist and joint rates, the rigid arms' independent joints moved by `move`, the
    flexible arms' joints by `stretch` rad (so their springs are stretched)."""
    pose0 = system.spec.initial_pose()
    Q = pin.Quaternion(*pose0[3:]) * pin.Quaternion(pin.exp3(rng.normal(0, move, 3)))
    pose = np.r_[pose0[:3] + rng.normal(0, move, 3), Q.w, Q.x, Q.y, Q.z]
    joints, rates = [], []
    for i, a in enumerate(system.spec.arms):
        ix = kept_joints(system, mode, i)
        joints.append(np.asarray(a.initial_joints)[ix] + rng.normal(0, move if mode[i] == "R" else stretch, len(ix)))
        rates.append(rng.normal(0, rate_sd, len(ix)))
    return system.consistent_state(pose, rng.normal(0, twist_sd, 6), joints=joints, joint_rates=rates, grasps=mode)


def perturbed(system, rng):
    """`with_params` of every kind of parameter: object mass and inertia (off-diagonal terms too),
    gravity, joint dampings, rotor inertias, grasp stiffnesses and dampings, base poses, grasp points
    and orientations."""
    d = system.param_dict()
    new = {"m_obj": d["m_obj"] * rng.uniform(0.7, 1.4), "I_obj.xx": d["I_obj.xx"] * rng.uniform(0.8, 1.2),
           "I_obj.yy": d["I_obj.yy"] * rng.uniform(0.8, 1.2), "I_obj.xy": 0.1 * d["I_obj.zz"] * rng.uniform(-1, 1),
           "I_obj.yz": 0.1 * d["I_obj.zz"] * rng.uniform(-1, 1), "gravity_x": rng.normal(0, 1.0),
           "gravity_y": rng.normal(0, 1.0), "gravity_z": -9.81 * rng.uniform(0.5, 1.5)}
    for i, a in enumerate(system.spec.arms):
        p = f"arm{i + 1}."
        for j in range(1, a.n_joints + 1):
            new[f"{p}joint_damping[{j}]"] = rng.uniform(0.0, 1.0)
            new[f"{p}rotor_inertia[{j}]"] = rng.uniform(0.0, 0.2)
        new |= {p + "k": rng.uniform(1e4, 3e4), p + "d": rng.uniform(10, 80), p + "k_rot": rng.uniform(50, 200),
                p + "d_rot": rng.uniform(0.1, 1.0)}
        for k in ("base_x", "base_y", "base_z", "grasp_x", "grasp_y", "grasp_z"):
            new[p + k] = d[p + k] + rng.normal(0, 0.005)
        for k in ("base_roll", "base_pitch", "base_yaw", "grasp_roll", "grasp_pitch", "grasp_yaw"):
            new[p + k] = d[p + k] + rng.normal(0, 0.01)
    return system.with_params(new)


# -- 1. dynamics against the independent reference ------------------------------------------------

@pytest.mark.parametrize("params", ["file", "perturbed"])
@pytest.mark.parametrize("name,mode", CASES)
def test_dynamics_match_the_reference(systems, name, mode, params):
    """Measured (3 states each; the larger of the file's and the perturbed parameters): relative
    errors of qdd, grasp wrenches, energy, power: RR 1.5e-15, 3.5e-15, 3e-16, 1.5e-14; FF 5.4e-14,
    2.3e-14, 1.6e-15, 4.7e-16; RRR 2.0e-12, 1.5e-11, 9.5e-13, 8.9e-14; FFF 2.3e-10, 1.8e-10,
    3.0e-11, 5.3e-12; RFR 3.0e-10, 2.8e-10, 8.6e-12, 5.5e-12. The UR5's larger ones are the
    derivation's snapping of the URDF's 1.57079632679 quarter turns (a model change below 5e-12):
    against the reference with them snapped too (`snapped`) every error is below SNAP_RTOL
    (measured at most 5.3e-14)."""
    system = systems[name]
    seed = 10 * CASES.index((name, mode)) + (params == "perturbed")
    rng = np.random.default_rng(seed)
    if params == "perturbed":
        system = perturbed(system, rng)
    arms, P = ref_arms(system, mode), ref_params(system)
    errs, snap_errs = [], []
    for _ in range(3):
        q, qd = random_state(system, mode, rng)
        tau, wrench = rng.normal(0, 5, system.nj), rng.normal(0, 3, 6)
        want = ref.reference(arms, q, qd, tau, wrench, P)
        d = system.dynamics(q, qd, tau, wrench, grasps=mode)
        e = {"qdd": rel_err(system.forward_dynamics(q, qd, tau, wrench, grasps=mode), want["qdd"]),
             "qdd (dynamics)": rel_err(d.qdd, want["qdd"]),
             "grasp_wrenches": rel_err(system.stack_wrenches(system.grasp_wrenches(q, qd, tau, wrench, grasps=mode)),
                                       want["grasp_wrenches"]),
             "energy": rel_err(system.energy(q, qd, grasps=mode), want["energy"]),
             "power": rel_err(system.power(q, qd, tau, wrench, grasps=mode), want["power"])}
        errs.append(e)
        assert max(e.values()) < RTOL, e
        exact = ref.reference(ref_arms(system, mode, snap=True), q, qd, tau, wrench, P)
        e_snap = {"qdd": rel_err(d.qdd, exact["qdd"]),
                  "grasp_wrenches": rel_err(system.stack_wrenches(d.wrench), exact["grasp_wrenches"]),
                  "energy": rel_err(d.energy, exact["energy"]), "power": rel_err(d.power, exact["power"])}
        snap_errs.append(max(e_snap.values()))
        assert snap_errs[-1] < SNAP_RTOL, e_snap
        # a real test: the grasps carry forces (the flexible springs stretched), the state moves
        assert np.abs(want["grasp_wrenches"]).max() > 5.0 and abs(want["power"]) > 1e-3
        # a point grasp's moment row is 0
        W = system.grasp_wrenches(q, qd, tau, wrench, grasps=mode)
        for i, a in enumerate(system.spec.arms):
            if a.grasp.kind == "point":
                assert np.all(W[i, 3:] == 0.0)
    print(name, mode, params, {k: f"{max(e[k] for e in errs):.1e}" for k in errs[0]},
          f"snapped reference {max(snap_errs):.1e}")


def test_reference_sees_a_changed_parameter(systems):
    """The comparison can fail: the runtime with one parameter changed (the box 1 % heavier) differs
    from the reference at the file's parameters by far more than RTOL."""
    system = systems["two_panda_box"]
    rng = np.random.default_rng(99)
    q, qd = random_state(system, "RR", rng)
    tau, wrench = rng.normal(0, 5, system.nj), rng.normal(0, 3, 6)
    want = ref.reference(ref_arms(system, "RR"), q, qd, tau, wrench, ref_params(system))
    heavier = system.with_params(m_obj=system.param_dict()["m_obj"] * 1.01)
    assert rel_err(heavier.forward_dynamics(q, qd, tau, wrench, grasps="RR"), want["qdd"]) > 1e-4


# -- 2. internal forces --------------------------------------------------------------------------

def grasp_matrix(s, p, kinds):
    """G written out: a force f at s_i gives (f, (s_i - p) x f) about the centre of mass, a weld's
    moment m gives (0, m)."""
    cols = []
    for si, k in zip(s, kinds):
        r = si - p
        cols.append(np.vstack([np.eye(3), ref.hat(r)]))
        if k == "weld":
            cols.append(np.vstack([np.zeros((3, 3)), np.eye(3)]))
    return np.hstack(cols)


@pytest.mark.parametrize("name,mode", [("two_panda_box", "RR"), ("three_ur5_plate", "RRR")])
def test_internal_forces(systems, name, mode):
    system = systems[name]
    rng = np.random.default_rng(3)
    kinds = [a.grasp.kind for a in system.spec.arms]
    points = np.array([a.grasp.point for a in system.spec.arms])
    for _ in range(3):
        q, qd = random_state(system, mode, rng, move=0.1)
        pose = q[system.nj:]
        gm = system.grasp_map(pose)
        G, E, Eb, W, s = gm["G"], gm["E"], gm["E_bar"], gm["W"], gm["s"]
        nw, ni = system.nw, system.layout.n_internal
        assert W.shape == (nw, nw) and ni == nw - 6
        R = ref.quat_to_matrix(pose[3:])
        np.testing.assert_allclose(s, pose[:3] + points @ R.T, atol=1e-14)
        np.testing.assert_allclose(G, grasp_matrix(s, pose[:3], kinds), atol=1e-14)
        assert np.abs(G @ E).max() < 1e-13
        np.testing.assert_allclose(Eb @ E, np.eye(ni), atol=1e-12)
        np.testing.assert_allclose(W, np.vstack([G, Eb]), atol=0)
        assert np.linalg.cond(W) < 1e3
        Gp = G.T @ np.linalg.inv(G @ G.T)
        np.testing.assert_allclose(W @ np.hstack([Gp, E]), np.eye(nw), atol=1e-12)
        # the derivation's NumPy grasp map at the same pose and points
        for got, want in zip((G, E, Eb, W), dgrasp.grasp_map(points, kinds, quat=pose[3:], pos=pose[:3])):
            np.testing.assert_allclose(got, want, atol=1e-13)
        # t = E_bar w of the dynamics' grasp wrenches, and w rebuilt from (G w, t)
        wr = system.grasp_wrenches(q, qd, rng.normal(0, 5, system.nj), rng.normal(0, 3, 6), grasps=mode)
        w = system.stack_wrenches(wr)
        t = system.internal_forces(q, wr)
        np.testing.assert_allclose(t, Eb @ w, rtol=1e-13, atol=1e-12)
        np.testing.assert_allclose(system.internal_forces(q, w, check=False), t, rtol=1e-14, atol=1e-13)
        np.testing.assert_allclose(np.linalg.solve(W, np.r_[G @ w, t]), w, rtol=1e-11, atol=1e-10)
        # a pure squeeze along the virtual link (i, j): +T pulls the grasp points apart
        for line, (i, j) in enumerate(system.links):
            u = (s[i] - s[j]) / np.linalg.norm(s[i] - s[j])
            rows = np.zeros((system.n_arms, 6))
            rows[i, :3], rows[j, :3] = 7.0 * u, -7.0 * u
            sq = system.stack_wrenches(rows)
            assert np.abs(G @ sq).max() < 1e-13
            np.testing.assert_allclose(system.internal_forces(q, rows), 7.0 * np.eye(ni)[line], atol=1e-12)


# -- 3. consistent_state --------------------------------------------------------------------------

@pytest.mark.parametrize("name,mode", [("two_panda_box", "RR"), ("three_ur5_plate", "RRR"),
                                       ("three_ur5_plate", "RFR")])
def test_consistent_state_closes_the_grasps(systems, name, mode):
    """Measured: position residuals up to 4.6e-16 (m, rad), velocity residuals up to 7.8e-16
    (m/s, rad/s)."""
    system = systems[name]
    rng = np.random.default_rng(4)
    worst = [0.0, 0.0]
    for _ in range(5):
        q, qd = random_state(system, mode, rng, move=0.05, twist_sd=0.3)
        assert abs(np.linalg.norm(q[system.nj + 3:]) - 1.0) < 1e-15
        phi, A, _ = system.constraints(q, qd)
        rows = np.concatenate([np.arange(o, o + a.grasp.n_constraints)
                               for o, a, m in zip(np.cumsum([0] + [a.grasp.n_constraints for a in system.spec.arms]),
                                                  system.spec.arms, mode) if m == "R"])
        worst = [max(worst[0], np.abs(phi[rows]).max()), max(worst[1], np.abs((A @ qd)[rows]).max())]
        assert worst[0] < 1e-12 and worst[1] < 1e-12, worst
        if "F" in mode:  # the flexible arm's grasp is open (its joints were moved): not forced shut
            assert np.abs(np.delete(phi, rows)).max() > 1e-4
    print(name, mode, "residuals", worst)


def test_consistent_state_errors(systems):
    box, plate = systems["two_panda_box"], systems["three_ur5_plate"]
    pose = box.spec.initial_pose()
    with pytest.raises(StateError, match=r"'pose' needs 7 finite values.*got 6 and 6"):
        box.consistent_state(pose[:6])
    with pytest.raises(StateError, match=r"'twist' 6.*got 7 and 5"):
        box.consistent_state(pose, np.zeros(5))
    with pytest.raises(StateError, match=r"zero quaternion"):
        box.consistent_state(np.r_[pose[:3], 0, 0, 0, 0])
    with pytest.raises(StateError, match=r"argument 'joints': expected one entry per arm \(2\).*got 3"):
        box.consistent_state(pose, joints=[None, None, None])
    with pytest.raises(StateError, match=r"'joints\[1\]': arm 2 keeps 1 joint\(s\) \['theta_25'\].*got \[0.1, 0.2\]"):
        box.consistent_state(pose, joints=[None, [0.1, 0.2]])
    with pytest.raises(StateError, match=r"'joint_rates\[0\]': arm 1 keeps 3 joint"):
        plate.consistent_state(plate.spec.initial_pose(), joint_rates=[[1.0], None, None])
    far = pose.copy()
    far[:3] = [0.0, -1.5, 0.8]  # 0.15 m from the first Panda's base, 2.1 m from the second's
    with pytest.raises(StateError) as e:
        box.consistent_state(far)
    msg = str(e.value)
    assert "arm 2 (recovered joints theta_21, theta_22, theta_23, theta_24, theta_26, theta_27)" in msg, msg
    assert "loop-closure residual" in msg and "pivot" in msg
    far = plate.spec.initial_pose()
    far[:3] = [1.5, 0.0, 0.25]
    with pytest.raises(StateError, match=r"arm 2 \(recovered joints theta_21, theta_22, theta_23\)"):
        plate.consistent_state(far)


# -- 4. energy ------------------------------------------------------------------------------------

def undamped(system, gravity=True):
    kw = {f"arm{i + 1}.joint_damping[{j}]": 0.0 for i, a in enumerate(system.spec.arms)
          for j in range(1, a.n_joints + 1)}
    kw |= {f"arm{i + 1}.{k}": 0.0 for i in range(system.n_arms) for k in ("d", "d_rot")}
    return system.with_params(kw, **({} if gravity else {"gravity_z": 0.0}))


def slow_state(system, mode, seed):
    # slow: free runs of the Pandas reach joint 2 = 0 (axes 1 and 3 in line) within 2 s at 0.05 rad/s
    return random_state(system, mode, np.random.default_rng(seed), move=0.0, twist_sd=0.02, rate_sd=0.02)


@pytest.mark.parametrize("name,mode", CASES)
def test_energy_kept_without_torques_gravity_and_damping(systems, name, mode):
    """2 s at dt = 1 ms, torque-free (kp = kd = 0), gravity-free, every damper 0. Measured relative
    drift max |E - E0| / E0: RR 3.7e-15, RRR 3.6e-15 (rigid: tolerance 1e-10; the files' joint
    dampers alone, 0.003 N m s/rad on the Pandas, 0.1 on the UR5s, take 3.6 % and 35 % of E0 in
    the same runs); FF 7.4e-4, FFF 8.6e-4, RFR 3.1e-4, at dt = 0.5 ms 2.3e-5, 2.7e-5, 9.7e-6:
    RK4's dissipation of the spring modes, |R(i w h)|^2 = 1 - (w h)^6 / 72 per step, O(h^5) over a
    fixed time (ratio 32). Flexible: the energy only falls, by less than 3e-3, and 32 +- 8 times
    less at half the step (a model error would not shrink with the step)."""
    system = undamped(systems[name], gravity=False)
    init = slow_state(system, mode, 1)
    drift = {}
    for dt in (1e-3, 5e-4):
        r = coopdyn.simulate(system, 2.0, dt, grasps=mode, initial=init, kp=0.0, kd=0.0)
        assert np.all(r.tau == 0.0) and np.abs(r.power).max() < 1e-13 * r.energy[0]
        assert np.abs(r.q[-1, :system.nj] - r.q[0, :system.nj]).max() > 0.03  # it moved
        drift[dt] = (r.energy - r.energy[0]) / r.energy[0]
        if "F" not in mode:
            break
    print(name, mode, {dt: f"{np.abs(d).max():.2e}" for dt, d in drift.items()})
    if "F" not in mode:
        assert np.abs(drift[1e-3]).max() < 1e-10
    else:
        assert drift[1e-3].max() < 1e-12 and drift[5e-4].max() < 1e-12  # never gains
        assert np.abs(drift[1e-3]).max() < 3e-3
        assert 24 < np.abs(drift[1e-3]).max() / np.abs(drift[5e-4]).max() < 40


def energy_balance(r, dt):
    """(max_t |E(t) - E(0) - W(t)|, the trapezoid's error estimate, the scale int |P| dt): W the
    trapezoid integral of the recorded power, the torques held over each step (the power at a
    step's end with the step's torques); the estimate (h^2 / 12) int |P''| dt from the samples'
    second differences."""
    E, P, tau, qd = r.energy, r.power, r.tau, r.qd[:, :r.tau.shape[1]]
    P_end = P[1:] - np.sum((tau[1:] - tau[:-1]) * qd[1:], axis=1)
    W = np.concatenate([[0.0], np.cumsum(0.5 * dt * (P[:-1] + P_end))])
    est = dt / 12 * np.sum(np.abs(P[2:] - 2 * P[1:-1] + P[:-2]))
    return np.max(np.abs(E - E[0] - W)), est, np.sum(np.abs(P)) * dt


@pytest.mark.parametrize("name,mode", CASES)
@pytest.mark.parametrize("load", ["dampers", "pd"])
def test_energy_change_is_the_integrated_power(systems, name, mode, load):
    """2 s, record_every = 1: dampers = the file's joint (and grasp) dampers, torque- and
    gravity-free; pd = gravity and a joint PD kp = 100, kd = 1 on every joint, no bias (a planar
    kd = 40 would make the held torques of the light wrist joints flip sign every step at
    dt = 1 ms). RK4's own energy error is below 1e-14 (rigid) / 1e-3 (flexible,
    undamped, see above) of E; the trapezoid's O(h^2) error dominates: measured mismatch / int |P|
    at dt = 1 ms: dampers RR 7.8e-9, FF 1.2e-3, RRR 4.4e-8, FFF 8.8e-4, RFR 1.4e-3 (the spring
    modes' fast oscillation); pd RR 6.1e-7, FF 1.2e-5, RRR 2.3e-7, FFF 1.4e-6, RFR 1.2e-6; each
    3.93 to 4.05 times less at dt = 0.5 ms; the estimate (h^2 / 12) int |P''| is 1.0 to 4.2
    times the mismatch for the dampers, 4.8 to 33 times for pd. Asserted: the mismatch below 1.5
    times the estimate, the ratio in [3, 5.5] (a wrong term in the energy or the power leaves a
    mismatch of the order of int |P| that does not shrink with the step)."""
    system = systems[name] if load == "pd" else systems[name].with_params(gravity_z=0.0)
    init = random_state(system, mode, np.random.default_rng(3), move=0.0, twist_sd=0.05, rate_sd=0.05)
    kw = dict(kp=100.0, kd=1.0, tau_bias=0.0) if load == "pd" else dict(kp=0.0, kd=0.0)
    out = []
    for dt in (1e-3, 5e-4):
        r = coopdyn.simulate(system, 2.0, dt, grasps=mode, initial=init, record_every=1, **kw)
        out.append(energy_balance(r, dt))
    (e1, est1, scale), (e2, _, _) = out
    print(name, mode, load, f"mismatch/scale {e1 / scale:.2e} (dt/2 {e2 / scale:.2e}, ratio {e1 / e2:.2f}), "
          f"estimate/scale {est1 / scale:.2e}, scale {scale:.3g} J")
    assert scale > 1e-4  # J (the Pandas' joint dampers are weak: 0.003 N m s/rad)
    assert e1 < 1.5 * est1 + 1e-12 * scale
    assert 3.0 < e1 / e2 < 5.5


# -- 5. flexible tends to rigid -------------------------------------------------------------------

def test_stiff_flexible_welds_tend_to_the_rigid_ones(systems):
    """two_panda_box from its initial state, gravity on, joint PD kp = 100, kd = 1, 0.5 s at dt = 0.2
    ms (the fastest mode, |lambda| about 2000 1/s at 100 k, stays accurate): the object's
    trajectory under FF with k, k_rot scaled by 1, 10, 100 against RR. Measured max position
    errors 2.6e-2, 2.9e-3, 3.0e-4 m (ratios 9.1, 9.7: 1/k), orientation 2.3e-3, 1.3e-4, 8.5e-6 rad
    (ratios 17.8, 15.4: a little faster than 1/k)."""
    box = systems["two_panda_box"]
    kw = dict(duration=0.5, dt=2e-4, kp=100.0, kd=1.0, tau_bias=0.0, record_every=10)
    rigid = coopdyn.simulate(box, grasps="RR", **kw)
    errs = []
    d = box.param_dict()
    for scale in (1, 10, 100):
        stiff = box.with_params({f"arm{i}.{k}": d[f"arm{i}.{k}"] * scale for i in (1, 2) for k in ("k", "k_rot")})
        flex = coopdyn.simulate(stiff, grasps="FF", **kw)
        dp = np.abs(flex.q[:, box.nj:box.nj + 3] - rigid.q[:, box.nj:box.nj + 3]).max()
        dR = max(np.linalg.norm(pin.log3(ref.quat_to_matrix(a).T @ ref.quat_to_matrix(b)))
                 for a, b in zip(flex.q[:, box.nj + 3:], rigid.q[:, box.nj + 3:]))
        errs.append((dp, dR))
    print("FF vs RR, position and angle errors", errs)
    assert errs[0][0] > 1e-4  # the flexible run differs visibly at the file's stiffness
    for (p1, a1), (p2, a2) in zip(errs, errs[1:]):
        assert 5 < p1 / p2 < 20 and 5 < a1 / a2 < 30, errs


# -- 6. drift -------------------------------------------------------------------------------------

@pytest.mark.parametrize("name,mode", [("two_panda_box", "RR"), ("three_ur5_plate", "RRR")])
def test_drift_of_a_long_pd_run(systems, name, mode):
    """40 s at dt = 1 ms with the default joint PD (holding torques as the bias, gains scaled by
    each joint's inertia: SpatialSystem.default_pd_gains), gravity on, from a moving state.
    Measured: constraint residual at most 5.6e-16 (RR), 4.4e-16 (RRR); |quaternion| - 1 at most
    1.1e-16. No joint's torque reaches its limit (a planar 400/40 pair kept the light wrist joints
    at their limits, chattering: kd dt / H_jj = 40e-3 / 0.0067 for panda_joint7)."""
    system = systems[name]
    init = random_state(system, mode, np.random.default_rng(6), move=0.0, twist_sd=0.05, rate_sd=0.05)
    r = coopdyn.simulate(system, 40.0, 1e-3, grasps=mode, initial=init)
    assert r.success and len(r.t) == 40001
    nq = np.linalg.norm(r.q[:, system.nj + 3:], axis=1)
    at_limit = np.mean(np.abs(r.tau) >= system.torque_limits - 1e-9, axis=0)
    print(name, mode, f"residual max {r.constraint_residual.max():.2e}, |quat|-1 max {np.abs(nq - 1).max():.2e}, "
          f"fraction of steps at the torque limit per joint {np.round(at_limit, 2).tolist()}")
    assert r.constraint_residual.max() < 1e-10
    assert np.abs(nq - 1.0).max() < 1e-14
    assert at_limit.max() == 0.0   # the default gains do not chatter
    # the residual signal is the grasps' own: recompute it at the last sample
    phi, A, _ = system.constraints(r.q[-1], r.qd[-1])
    assert max(np.abs(phi).max(), np.abs(A @ r.qd[-1]).max()) < 1e-10


# -- 7. the callback path -------------------------------------------------------------------------

@pytest.mark.parametrize("name,mode", [("two_panda_box", "RR"), ("two_panda_box", "FF"), ("three_ur5_plate", "RFR")])
def test_callback_equals_compiled_loop_bit_for_bit(systems, name, mode):
    system = systems[name]
    init = random_state(system, mode, np.random.default_rng(7), move=0.0, twist_sd=0.05, rate_sd=0.05)
    nj, kp, kd = system.nj, 400.0, 40.0
    q_hold = init[0][:nj].copy()

    def pd(t, q, qd):
        return 0.0 + kp * (q_hold - q[:nj]) - kd * qd[:nj]
    a = coopdyn.simulate(system, 0.3, 1e-3, grasps=mode, initial=init, kp=kp, kd=kd, tau_bias=0.0)
    b = coopdyn.simulate(system, 0.3, 1e-3, grasps=mode, initial=init, torques=pd)
    for key in ("t", "q", "qd", "qdd", "tau", "f_grasp", "grasp_wrenches", "internal", "constraint_residual",
                "energy", "power", "grasp_gap"):
        x, y = getattr(a, key), getattr(b, key)
        assert x.shape == y.shape and np.array_equal(x, y), (key, np.abs(x - y).max())
    assert np.abs(a.q[-1] - a.q[0]).max() > 1e-3  # it moved


@pytest.mark.parametrize("use_callback", [False, True])
def test_a_stopped_run_names_the_arm_and_the_pivot(systems, use_callback):
    box = systems["two_panda_box"]
    kw = dict(torques=lambda t, q, qd: np.zeros(box.nj)) if use_callback else {}
    with pytest.raises(SimulationError) as e:
        coopdyn.simulate(box, 0.1, 1e-3, sing_tol=1e3, **kw)
    msg = str(e.value)
    assert "stopped at t = 0 s (step 0) (arm 1, recovered joints theta_11, theta_12, theta_13, theta_14, " \
           "theta_16, theta_17)" in msg, msg
    assert "lost rank" in msg, msg
    # the pivot named: min |r_jj| of the QR of arm 1's dependent Jacobian (Pinocchio's) at the
    # initial state, 0.3077 (smallest singular value 0.1123)
    piv = float(re.search(r"\(pivot ([-+0-9.e]+)\)", msg).group(1))
    q0, _ = box.initial_state()
    a = box.spec.arms[0]
    model, base, tip, _ = sr.arm_model("panda")
    J = sr.reference_terms(model, base, tip, q0[:7], np.zeros(7), a.base, a.base_rpy, np.zeros(3), np.zeros(7),
                           np.zeros(7))["J"][:, list(a.dependent_joints)]
    want = np.abs(np.diag(np.linalg.qr(J)[1])).min()
    assert piv == pytest.approx(want, rel=1e-3) and piv >= np.linalg.svd(J, compute_uv=False)[-1]
    assert e.value.result is not None and not e.value.result.success and len(e.value.result.t) == 0
    # a run that stops on the way keeps its samples: a free Panda pair reaching a singularity
    system = undamped(box, gravity=False)
    init = random_state(system, "RR", np.random.default_rng(0), move=0.0, twist_sd=0.3, rate_sd=0.3)
    if use_callback:
        kw = dict(torques=lambda t, q, qd: np.zeros(box.nj))
    else:
        kw = dict(kp=0.0, kd=0.0)
    r = coopdyn.simulate(system, 2.0, 1e-3, grasps="RR", initial=init, raise_on_failure=False, **kw)
    assert not r.success
    print("stopped run:", r.message)
    assert "arm 2, recovered joints theta_21" in r.message and "pivot" in r.message
    n = len(r.t)
    assert n > 100 and r.t[-1] == pytest.approx((n - 1) * 1e-3)
    assert r.constraint_residual.max() < 1e-10
    # the Panda's singularity: joint 2 near 0 puts the axes of joints 1 and 3 in line
    print("theta_22 at the stop", r.q[-1, 8])
    assert abs(r.q[-1, 8]) < 0.05
    whole = coopdyn.simulate(system, (n - 1) * 1e-3, 1e-3, grasps="RR", initial=init, **kw)
    assert np.array_equal(whole.q, r.q)
