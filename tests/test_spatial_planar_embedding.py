"""The spatial derivation reproduces the planar model when the system is planar.

The seed paper's system (runtime/systems/three_arm.toml: three 2-link arms, point grasps, a 3 kg
object in the horizontal plane) is written for the spatial family: each arm is
tests/data/urdf/planar_2link_arm.urdf (joints about z, links along x, the planar masses, centres
of mass and centroidal inertias as izz) at its planar base with z = 0, the grasp points (gx, gy, 0),
the object's izz the planar inertia. The spatial full-coordinate KKT model
(`coopdyn_derive.spatial.closed_chain`, CasADi, recursive Newton-Euler) and the spatial grasp map
and virtual linkage (`coopdyn_derive.spatial.grasp`) are compared with the planar runtime
(`coopdyn.load_system`: SymPy Lagrangian, closed-form planar kernels, reduced equations): an
independent derivation, so each side checks the other.

The embedding: the URDF's joints are relative, as the planar theta_i2; with the base unrotated its
first joint is the planar absolute theta_i1, so the joint angles carry over unchanged. The object's
(x, y, phi) is the spatial (x, y, 0) with the quaternion (cos phi/2, 0, 0, sin phi/2); the planar
twist (vx, vy, omega) the spatial (vx, vy, 0; 0, 0, omega); the planar wrench (fx, fy, mz) the
spatial (fx, fy, 0; 0, 0, mz).

Compared, to 1e-9 absolute (N, N m, J, W, rad/s^2, m/s^2; the quantities reach 44 rad/s^2, 540 J and,
for the tensions, 4.5e3 N):
in-plane accelerations, grasp forces, energy and power equal the planar model's; the out-of-plane
accelerations (z, and the rotations about x and y) and grasp forces (z) are zero. States: the
planar initial state and random consistent states (`consistent_state`) with random twists, joint
torques and wrenches; the flexible arms' joints moved off their grasp, so their springs are
stretched; with and without an in-plane gravity, joint damping and rotor inertias. Out-of-plane
gravity on the rigid system is checked against statics (the z forces hold the object's weight and
no moment about x or y). One negative control shows that the comparison sees a wrong joint-angle
convention. Pinocchio, reading the same URDF, gives the planar arm kernel's H, bias torques and tip
position: the file is the planar arm independently of the spatial derivation.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import coopdyn
from coopdyn.core.errors import StateError
from coopdyn.model.spatial.urdf import read_chain
from coopdyn_derive.spatial import closed_chain as cc
from coopdyn_derive.spatial import grasp as sgrasp

URDF = Path(__file__).parent / "data" / "urdf" / "planar_2link_arm.urdf"
TOL = 1e-9
N_ARMS = 3
NJ = 2 * N_ARMS
# spatial qdd (N + 6,) = (joints, a_x, a_y, a_z, alpha_x, alpha_y, alpha_z)
IN_PLANE = list(range(NJ)) + [NJ, NJ + 1, NJ + 5]     # <-> planar (joints, x, y, phi)
OUT_OF_PLANE = [NJ + 2, NJ + 3, NJ + 4]
MODES = ("RRR", "FFF", "RFR", "FRF")
KINDS = ("file", "gravity", "dissipative")   # parameter variants, see `variant`
# object inertia off the plane: any positive values, ixz = iyz = 0 (a body symmetric about the
# plane), ixy nonzero to show that it does not enter the plane either
I_XX, I_XY, I_YY = 0.21, 0.04, 0.33


@pytest.fixture(scope="module")
def planar():
    return coopdyn.load_system("three_arm")


@pytest.fixture(scope="module")
def chain():
    return read_chain(URDF, tip_link="tip")


_FNS = {}


def spatial_fn(chain, mode):
    if mode not in _FNS:
        _FNS[mode] = cc.closed_chain([chain] * N_ARMS, ["point"] * N_ARMS, mode)
    return _FNS[mode]


def spatial_params(chain, system, gravity_z=0.0):
    """The spatial parameter vector of a planar system's parameters (bases and grasp points at
    z = 0, the planar damping, rotors, stiffness and damping of the grasps, object mass and izz)."""
    P = system.param_dict()
    arms = []
    for i in range(N_ARMS):
        a = f"arm{i + 1}."
        arms.append(dict(base_pos=[P[a + "base_x"], P[a + "base_y"], 0.0], base_rpy=np.zeros(3),
                         damping=[P[a + "b1"], P[a + "b2"]], rotor=[P[a + "Ir1"], P[a + "Ir2"]],
                         grasp_pos=[P[a + "grasp_x"], P[a + "grasp_y"], 0.0], grasp_rpy=np.zeros(3),
                         k=P[a + "k"], d=P[a + "d"], k_rot=0.0, d_rot=0.0))
    I_b = np.array([[I_XX, I_XY, 0.0], [I_XY, I_YY, 0.0], [0.0, 0.0, P["I_obj"]]])
    g = [P["gravity_x"], P["gravity_y"], gravity_z]
    return cc.pack_params([chain] * N_ARMS, g, arms, dict(m=P["m_obj"], I_b=I_b))


def embed(q, qd, wrench):
    """Planar (q, qd, wrench) -> spatial (q, qd, wrench)."""
    phi = q[-1]
    qs = np.r_[q[:NJ], q[NJ], q[NJ + 1], 0.0, np.cos(phi / 2), 0.0, 0.0, np.sin(phi / 2)]
    qds = np.r_[qd[:NJ], qd[NJ], qd[NJ + 1], 0.0, 0.0, 0.0, qd[NJ + 2]]
    ws = np.array([wrench[0], wrench[1], 0.0, 0.0, 0.0, wrench[2]])
    return qs, qds, ws


def evaluate(fn, q, qd, tau, wrench, params):
    out = fn(q=q, qd=qd, tau=tau, wrench=wrench, params=params)
    return {k: np.array(v.full()).reshape(-1) for k, v in out.items()}


def variant(planar, kind):
    """The planar system with the parameters of `kind`: "file" (gravity 0, no damping or rotors),
    "gravity" (an in-plane gravity), "dissipative" (gravity, joint dampers and rotor inertias)."""
    if kind == "file":
        return planar
    vals = {"gravity_x": 1.7, "gravity_y": -9.81}
    if kind == "dissipative":
        rng = np.random.default_rng(7)
        for i in range(1, N_ARMS + 1):
            for j in (1, 2):
                vals[f"arm{i}.b{j}"] = rng.uniform(0.1, 2.0)
                vals[f"arm{i}.Ir{j}"] = rng.uniform(0.01, 0.3)
    return planar.with_params(vals)


def states(system, mode, rng, n_random=4):
    """(label, q, qd, tau, wrench): the initial state at rest (no load, then a random load), and
    random consistent states; the flexible arms' joints moved off their grasps."""
    q0, qd0 = system.initial_state()
    out = [("initial, no load", q0, qd0, np.zeros(NJ), np.zeros(3)),
           ("initial, loaded", q0, qd0, rng.normal(0, 5, NJ), rng.normal(0, 3, 3))]
    for k in range(n_random):
        for _ in range(100):   # arm 3 is near full stretch at the initial pose: draw again out of reach
            pose = q0[NJ:] + np.r_[rng.normal(0, 0.05, 2), rng.normal(0, 0.15)]
            try:
                q, qd = system.consistent_state(pose, twist=np.r_[rng.normal(0, 0.3, 2), rng.normal(0, 0.5)])
                break
            except StateError:
                continue
        else:
            raise AssertionError("no reachable pose in 100 draws")
        for i, m in enumerate(mode):
            if m == "F":
                q[2 * i:2 * i + 2] += rng.normal(0, 0.02, 2)
                qd[2 * i:2 * i + 2] += rng.normal(0, 0.3, 2)
        out.append((f"random {k}", q, qd, rng.normal(0, 5, NJ), rng.normal(0, 3, 3)))
    return out


def test_urdf_is_the_planar_arm(planar, chain):
    """The URDF's arm is every arm of the planar file: lengths, masses, centres of mass, izz."""
    P = planar.param_dict()
    assert chain.n == 2 and all(j.type in ("revolute", "continuous") for j in chain.joints)
    for j in chain.joints:
        np.testing.assert_array_equal(j.axis, [0.0, 0.0, 1.0])
        np.testing.assert_array_equal(j.origin[:3, :3], np.eye(3))
    lengths = [chain.joints[1].origin[0, 3], chain.tip[0, 3]]
    np.testing.assert_array_equal(chain.joints[1].origin[1:3, 3], [0.0, 0.0])
    np.testing.assert_array_equal(chain.tip[:3, :3], np.eye(3))
    np.testing.assert_array_equal(chain.tip[1:3, 3], [0.0, 0.0])
    for i in range(1, N_ARMS + 1):
        for j, (jt, length) in enumerate(zip(chain.joints, lengths), start=1):
            b = jt.body
            assert length == P[f"arm{i}.l{j}"]
            assert b.mass == P[f"arm{i}.m{j}"]
            np.testing.assert_array_equal(b.com, [P[f"arm{i}.com{j}_a"], P[f"arm{i}.com{j}_p"], 0.0])
            assert b.inertia[2, 2] == P[f"arm{i}.I{j}"]
            assert b.inertia[0, 2] == b.inertia[1, 2] == 0.0  # nothing couples the plane to z
            assert np.all(np.linalg.eigvalsh(b.inertia) > 0)


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("mode", MODES)
def test_forward_dynamics_matches_planar(planar, chain, mode, kind):
    system = variant(planar, kind)
    fn = spatial_fn(chain, mode)
    params = spatial_params(chain, system)
    rng = np.random.default_rng(10 * MODES.index(mode) + KINDS.index(kind))
    for label, q, qd, tau, w in states(system, mode, rng):
        d = system.dynamics(q, qd, tau, w, grasps=mode)
        qs, qds, ws = embed(q, qd, w)
        out = evaluate(fn, qs, qds, tau, ws, params)
        gw = out["grasp_wrenches"].reshape(N_ARMS, 3)
        errs = {"qdd in plane": np.abs(out["qdd"][IN_PLANE] - d.qdd).max(),
                "qdd out of plane": np.abs(out["qdd"][OUT_OF_PLANE]).max(),
                "grasp force in plane": np.abs(gw[:, :2] - d.f).max(),
                "grasp force z": np.abs(gw[:, 2]).max(),
                "energy": abs(out["energy"][0] - d.energy),
                "power": abs(out["power"][0] - d.power)}
        for k, e in errs.items():
            assert e <= TOL, f"{mode} {kind} {label}: {k} differs by {e:.3e} (qdd planar {d.qdd})"


def test_energy_agrees_off_the_grasps(planar, chain):
    """The flexible model's energy (springs stretched) at states far off the grasps."""
    system = variant(planar, "gravity")
    fn = spatial_fn(chain, "FFF")
    params = spatial_params(chain, system)
    rng = np.random.default_rng(3)
    q0, _ = system.initial_state()
    for _ in range(5):
        q = q0 + rng.normal(0, 0.1, q0.size)
        qd = rng.normal(0, 0.5, q0.size)
        qs, qds, _ = embed(q, qd, np.zeros(3))
        E = evaluate(fn, qs, qds, np.zeros(NJ), np.zeros(6), params)["energy"][0]
        assert abs(E - system.energy(q, qd, grasps="FFF")) <= TOL


def test_out_of_plane_gravity_rigid(planar, chain):
    """Rigid grasps with a gravity off the plane: the arms' joints (about z) feel none of it, the
    in-plane motion is the planar one with the in-plane gravity, nothing leaves the plane, and the
    grasps' z forces are the statics of the object's weight (no moment about x or y)."""
    system = variant(planar, "gravity")
    gz = -4.0
    fn = spatial_fn(chain, "RRR")
    params = spatial_params(chain, system, gravity_z=gz)
    P = system.param_dict()
    g_obj = np.array([[P[f"arm{i}.grasp_x"], P[f"arm{i}.grasp_y"]] for i in range(1, N_ARMS + 1)])
    rng = np.random.default_rng(11)
    for label, q, qd, tau, w in states(system, "RRR", rng):
        d = system.dynamics(q, qd, tau, w, grasps="RRR")
        qs, qds, ws = embed(q, qd, w)
        out = evaluate(fn, qs, qds, tau, ws, params)
        assert np.abs(out["qdd"][IN_PLANE] - d.qdd).max() <= TOL, label
        assert np.abs(out["qdd"][OUT_OF_PLANE]).max() <= TOL, label
        gw = out["grasp_wrenches"].reshape(N_ARMS, 3)
        assert np.abs(gw[:, :2] - d.f).max() <= TOL, label
        c, s = np.cos(q[-1]), np.sin(q[-1])
        r = g_obj @ np.array([[c, s], [-s, c]])      # R(phi) g_i, row by row
        # sum f_z = -m g_z; moments of the z forces about the centre: sum r_y f_z = sum r_x f_z = 0
        A = np.vstack([np.ones(N_ARMS), r[:, 1], r[:, 0]])
        fz = np.linalg.solve(A, [-P["m_obj"] * gz, 0.0, 0.0])
        assert np.abs(gw[:, 2] - fz).max() <= TOL, label


@pytest.mark.parametrize("phi", [0.0, np.deg2rad(5.0), 0.7, -2.0, 3.0])
def test_grasp_map_and_internal_forces(planar, phi):
    """The spatial G, E, E_bar of three point grasps at (gx, gy, 0) restricted to the plane are the
    planar ones (the spatial truss is the planar triangle, same lines, same order), their
    out-of-plane blocks are zero, and the tensions of random in-plane wrenches agree."""
    P = planar.param_dict()
    pts = np.array([[P[f"arm{i}.grasp_x"], P[f"arm{i}.grasp_y"], 0.0] for i in range(1, N_ARMS + 1)])
    kinds = ["point"] * N_ARMS
    assert sgrasp.truss_lines(N_ARMS) == tuple(tuple(link) for link in planar.spec.links)
    G, E, E_bar, W = planar.grasp_map(phi)
    Gs, Es, Es_bar, Ws = sgrasp.grasp_map(pts, kinds, quat=[np.cos(phi / 2), 0.0, 0.0, np.sin(phi / 2)])
    ip = [0, 1, 3, 4, 6, 7]          # (fx, fy) of each grasp in the stacked spatial wrench
    oop = [2, 5, 8]                  # fz
    plane_rows, off_rows = [0, 1, 5], [2, 3, 4]   # (Fx, Fy, Mz), (Fz, Mx, My) of the net wrench
    assert np.abs(Gs[np.ix_(plane_rows, ip)] - G).max() <= TOL
    assert np.abs(Gs[np.ix_(off_rows, ip)]).max() <= TOL
    assert np.abs(Gs[np.ix_(plane_rows, oop)]).max() <= TOL
    assert np.abs(Es[ip] - E).max() <= TOL and np.abs(Es[oop]).max() <= TOL
    assert np.abs(Es_bar[:, ip] - E_bar).max() <= TOL and np.abs(Es_bar[:, oop]).max() <= TOL
    assert np.abs(Ws[np.ix_(plane_rows + [6, 7, 8], ip)] - W).max() <= TOL
    rng = np.random.default_rng(int(1000 * (phi + 4)))
    q = np.zeros(planar.nq)
    q[-1] = phi
    for _ in range(5):
        w = rng.normal(0, 5, 6)
        ws = np.zeros(9)
        ws[ip] = w
        t_spatial = Es_bar @ ws
        t_planar = planar.internal_forces(q, w)
        assert np.abs(t_spatial - t_planar).max() <= TOL


@pytest.mark.parametrize("mode", ["RRR", "RFR"])
def test_internal_forces_of_the_dynamics(planar, chain, mode):
    """End to end: the spatial model's grasp wrenches through the spatial virtual linkage give the
    planar model's tensions of its own grasp wrenches."""
    system = variant(planar, "gravity")
    fn = spatial_fn(chain, mode)
    params = spatial_params(chain, system)
    P = system.param_dict()
    pts = np.array([[P[f"arm{i}.grasp_x"], P[f"arm{i}.grasp_y"], 0.0] for i in range(1, N_ARMS + 1)])
    rng = np.random.default_rng(5)
    for label, q, qd, tau, w in states(system, mode, rng):
        wr = system.grasp_wrenches(q, qd, tau, w, grasps=mode)
        t_planar = system.internal_forces(q, wr)
        qs, qds, ws = embed(q, qd, w)
        gw = evaluate(fn, qs, qds, tau, ws, params)["grasp_wrenches"]
        _, _, Es_bar, _ = sgrasp.grasp_map(pts, ["point"] * N_ARMS, quat=qs[NJ + 3:])
        assert np.abs(Es_bar @ gw - t_planar).max() <= TOL, label


def test_wrong_joint_convention_is_seen(planar, chain):
    """Negative control: giving the spatial arm the planar absolute angle a_i2 = theta_i1 +
    theta_i2 for its (relative) second joint puts the tips elsewhere, and the comparison fails by
    far more than the tolerance (here through the flexible grasps, whose springs then stretch)."""
    system = planar
    fn = spatial_fn(chain, "FFF")
    params = spatial_params(chain, system)
    q, qd = system.initial_state()
    qs, qds, ws = embed(q, qd, np.zeros(3))
    for i in range(N_ARMS):
        qs[2 * i + 1] += qs[2 * i]
    out = evaluate(fn, qs, qds, np.zeros(NJ), ws, params)
    d = system.dynamics(q, qd, grasps="FFF")
    assert np.abs(out["qdd"][IN_PLANE] - d.qdd).max() > 1e3 * TOL
    assert abs(out["energy"][0] - d.energy) > 1e3 * TOL


def test_pinocchio_reads_the_urdf_as_the_planar_arm(planar):
    """A third source for the URDF itself: Pinocchio's joint-space inertia, bias torques and tip
    position of the file equal the planar arm kernel's (each arm at its own joints, gravity in
    the plane), so the URDF is the planar arm independently of the spatial derivation."""
    model = pin.buildModelFromUrdf(str(URDF))
    data = model.createData()
    tip = model.getFrameId("tip")
    system = variant(planar, "gravity")
    P = system.param_dict()
    model.gravity.linear[:] = [P["gravity_x"], P["gravity_y"], 0.0]
    rng = np.random.default_rng(2)
    for _ in range(5):
        th, thd = rng.uniform(-np.pi, np.pi, 2), rng.normal(0, 1.0, 2)
        for i in range(N_ARMS):
            t = system.arm_terms(i, th, thd)
            base = np.array([P[f"arm{i + 1}.base_x"], P[f"arm{i + 1}.base_y"]])
            # continuous joints: Pinocchio's configuration is (cos, sin) per joint
            qp = np.r_[np.cos(th[0]), np.sin(th[0]), np.cos(th[1]), np.sin(th[1])]
            H = pin.crba(model, data, qp)
            H = np.triu(H) + np.triu(H, 1).T
            assert np.abs(H - t["H"]).max() <= TOL
            assert np.abs(pin.nonLinearEffects(model, data, qp, thd) - t["C"]).max() <= TOL
            pin.framesForwardKinematics(model, data, qp)
            assert np.abs(data.oMf[tip].translation - np.r_[t["ee"] - base, 0.0]).max() <= TOL
