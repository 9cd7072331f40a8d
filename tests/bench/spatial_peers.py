"""The peers of the spatial benchmark: two Franka Pandas rigidly welded
to a 3 kg box, built in MuJoCo (from the bundled URDF with MjSpec) and in Pinocchio (a closed chain
for ``pin.constraintDynamics`` with two 6-D rigid constraints), at one assembled configuration.

The scene, shared by both builders:

- each Panda is ``runtime/systems/urdf/panda.urdf`` read unchanged from disk; in memory its meshes
  (visual and collision) are dropped and its two finger joints are locked at zero, so the hand and
  the fingers ride on panda_link7 (MuJoCo fuses the fixed children into it; Pinocchio's
  ``buildReducedModel`` merges them), as coopdyn's URDF reader does;
- the arms' bases stand at y = -/+ `BASE_Y` on the floor, facing each other (base x axes along +y
  and -y); arm "l" is the one at -y;
- the box (`BOX_MASS`, a solid cuboid of `BOX_SIZE`) is free, centred at `BOX_CENTRE`, world
  aligned at assembly; each hand frame (panda_hand) lies on the middle of the box face towards its
  base, the hand's approach axis z pointing into the box and its x axis straight up;
- gravity -9.81 m/s^2 along z, time step 1 ms, joint damping from the URDF, no contacts (no geoms).

The assembled configuration is solved by inverse kinematics on Pinocchio's model of one arm
(`assembled_configuration`); the weld frames on the box are where the hands must be, so the welds
hold exactly at assembly once both libraries agree on the arm's kinematics.

Order of the coordinates (both libraries): arm l's 7 joints, arm r's 7 joints, the box's free joint
(MuJoCo qpos: position, quaternion w x y z; Pinocchio q: position, quaternion x y z w).

Run as a script, it prints the non-timed measurement (`weld_openings`).
"""
from __future__ import annotations

import os
import sys
import xml.etree.ElementTree as ET
from functools import lru_cache
from importlib import resources

import numpy as np

if __package__ in (None, ""):  # run as a script: spatial_reference lives one folder up
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import spatial_reference as sr  # noqa: E402
from coopdyn.model.spatial.kinematics import rotation_angle  # noqa: E402

ARM = "panda"
SIDES = ("l", "r")
BASE_Y = 0.60                   # m, |y| of each base
BOX_MASS = 3.0                  # kg
BOX_SIZE = (0.20, 0.30, 0.20)   # m, full extents along x, y, z
BOX_CENTRE = (0.0, 0.0, 0.80)   # m
DT = 1e-3                       # s
GRAVITY = (0.0, 0.0, -9.81)     # m/s^2
FALL_SECONDS = 0.5
# Start of the inverse kinematics: the elbow up, the wrist bent so that the hand points ahead. With
# the hand horizontal the wrist (panda_joint6) is near its upper limit 3.75 rad unless the hand is
# high: the box at 0.8 m leaves every joint 0.5 rad or more inside its limits.
Q_GUESS = (0.0, -0.4, 0.0, -2.0, 0.0, 3.2, 0.785)
IK_TOL = 1e-13


def _rz(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _ry(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def box_inertia(mass=BOX_MASS, size=BOX_SIZE):
    """Principal moments of a solid cuboid about its centre.

    Parameters
    ----------
    mass : float
        [kg].
    size : sequence of 3 floats
        Full extents a, b, c along x, y, z [m].

    Returns
    -------
    ndarray, shape (3,)
        (Ixx, Iyy, Izz) [kg m^2] = m / 12 (b^2 + c^2, a^2 + c^2, a^2 + b^2).
    """
    a, b, c = (float(s) for s in size)
    return mass / 12.0 * np.array([b * b + c * c, a * a + c * c, a * a + b * b])


def base_pose(side):
    """World pose of an arm's base (panda_link0).

    Parameters
    ----------
    side : {"l", "r"}

    Returns
    -------
    (R, p) : ndarray (3, 3), ndarray (3,)
        Rotation and position [m]; arm l at y = -BASE_Y facing +y, arm r at +BASE_Y facing -y.
    """
    if side not in SIDES:
        raise ValueError(f"spatial_peers: side {side!r}, expected one of {SIDES}")
    sign = -1.0 if side == "l" else 1.0
    return _rz(-sign * np.pi / 2), np.array([0.0, sign * BASE_Y, 0.0])


def grip_pose(side):
    """Pose of an arm's weld frame in the box frame: where its hand frame must be.

    Returns
    -------
    (R, p) : ndarray (3, 3), ndarray (3,)
        The middle of the box face towards the arm, the hand's z axis into the box, its x axis
        up (the base's Ry(pi/2) Rz(pi) turned into the box frame, which is world aligned at
        assembly).
    """
    R_base, _ = base_pose(side)
    sign = -1.0 if side == "l" else 1.0
    return R_base @ _ry(np.pi / 2) @ _rz(np.pi), np.array([0.0, sign * BOX_SIZE[1] / 2, 0.0])


def _se3(R, p):
    import pinocchio as pin
    return pin.SE3(np.asarray(R, dtype=float), np.asarray(p, dtype=float))


@lru_cache(maxsize=None)
def _arm():
    model, base, tip, _ = sr.arm_model(ARM)
    return model, base, tip


@lru_cache(maxsize=None)
def assembled_configuration():
    """Joint angles of each arm that put its hand frame on its weld frame, the box at rest at
    `BOX_CENTRE` (damped least squares on Pinocchio's arm model from `Q_GUESS`).

    Returns
    -------
    dict
        side -> ndarray (7,) [rad].

    Raises
    ------
    RuntimeError
        If the iteration does not reach `IK_TOL` (the pose error's log, m and rad) or ends outside
        the URDF's joint limits.
    """
    import pinocchio as pin
    model, _, tip = _arm()
    data = model.createData()
    fid = model.getFrameId(tip)
    out = {}
    for side in SIDES:
        R_b, p_b = base_pose(side)
        R_g, p_g = grip_pose(side)
        target = _se3(R_b, p_b).inverse() * _se3(R_g, np.asarray(BOX_CENTRE) + p_g)  # in the base frame
        q = np.array(Q_GUESS, dtype=float)
        err = np.inf
        for _ in range(200):
            pin.framesForwardKinematics(model, data, q)
            iMd = data.oMf[fid].actInv(target)
            e = pin.log6(iMd).vector
            err = float(np.max(np.abs(e)))
            if err < IK_TOL:
                break
            J = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL)
            J = -pin.Jlog6(iMd.inverse()) @ J
            dq = -J.T @ np.linalg.solve(J @ J.T + 1e-12 * np.eye(6), e)
            q = pin.integrate(model, q, dq)
        if err >= IK_TOL:
            raise RuntimeError(f"spatial_peers: arm {side}: inverse kinematics ended at pose error {err:.3g}, "
                               f"expected below {IK_TOL:g}")
        lo, hi = model.lowerPositionLimit, model.upperPositionLimit
        if np.any(q <= lo) or np.any(q >= hi):
            raise RuntimeError(f"spatial_peers: arm {side}: assembled joints {np.round(q, 4)} outside the limits "
                               f"[{np.round(lo, 4)}, {np.round(hi, 4)}]")
        out[side] = q
    return out


# -- MuJoCo ----------------------------------------------------------------------------------------

def _panda_urdf_for_mujoco():
    """The bundled Panda URDF text with its visuals and collisions dropped (their meshes are not
    bundled) and the finger joints made fixed (locked at zero), in memory."""
    _, _, _, locked = sr.ARMS[ARM]
    root = ET.fromstring((resources.files("coopdyn.systems") / "urdf" / sr.ARMS[ARM][0]).read_text())
    for link in root.iter("link"):
        for tag in ("visual", "collision"):
            for e in link.findall(tag):
                link.remove(e)
    found = set()
    for j in root.iter("joint"):
        if j.get("name") in locked:
            found.add(j.get("name"))
            j.set("type", "fixed")
            for tag in ("limit", "dynamics", "axis", "mimic"):
                for e in j.findall(tag):
                    j.remove(e)
    if found != set(locked):
        raise ValueError(f"{sr.ARMS[ARM][0]}: joints to lock {sorted(set(locked) - found)} not found")
    return ET.tostring(root, encoding="unicode")


def _quat_wxyz(R):
    import pinocchio as pin
    x, y, z, w = pin.Quaternion(np.asarray(R, dtype=float)).coeffs()
    return np.array([w, x, y, z])


def two_panda_box_spec(integrator="Euler"):
    """The MjSpec of the scene (module docstring): two Pandas attached from the URDF, the free box,
    two weld equalities between sites (hand frame, weld frame on the box), a motor on every arm
    joint (ctrlrange = the URDF's effort limit), and a keyframe "assembled".

    Parameters
    ----------
    integrator : {"Euler", "RK4"}
        MuJoCo's integrator.

    Returns
    -------
    mujoco.MjSpec

    Raises
    ------
    ValueError
        For another integrator.
    """
    import mujoco
    kinds = {"Euler": mujoco.mjtIntegrator.mjINT_EULER, "RK4": mujoco.mjtIntegrator.mjINT_RK4}
    if integrator not in kinds:
        raise ValueError(f"spatial_peers: integrator {integrator!r}, expected one of {sorted(kinds)}")
    spec = mujoco.MjSpec()
    spec.modelname = "two_panda_box"
    spec.option.timestep = DT
    spec.option.gravity = GRAVITY
    spec.option.integrator = kinds[integrator]
    # As MuJoCo's URDF import does by default: the fixed links (link0, link8, hand, fingers) fused into
    # their parents, so that MuJoCo steps 15 bodies rather than 27 (the hand sites move with them).
    spec.compiler.fusestatic = True
    urdf = _panda_urdf_for_mujoco()
    _, _, tip = _arm()
    for side in SIDES:
        child = mujoco.MjSpec.from_string(urdf)
        child.body(tip).add_site(name="hand")  # fused into panda_link7 with the hand at compile
        R, p = base_pose(side)
        frame = spec.worldbody.add_frame(pos=p, quat=_quat_wxyz(R))
        spec.attach(child, prefix=f"{side}_", frame=frame)
    box = spec.worldbody.add_body(name="box", pos=BOX_CENTRE)
    box.add_freejoint(name="box_free")
    box.explicitinertial = True
    box.mass = BOX_MASS
    box.inertia = box_inertia()
    box.ipos = (0.0, 0.0, 0.0)  # without it to_xml drops the <inertial>
    for side in SIDES:
        R, p = grip_pose(side)
        box.add_site(name=f"{side}_grip", pos=p, quat=_quat_wxyz(R))
        spec.add_equality(name=f"{side}_weld", type=mujoco.mjtEq.mjEQ_WELD, objtype=mujoco.mjtObj.mjOBJ_SITE,
                          name1=f"{side}_hand", name2=f"{side}_grip")
    model, _, _ = _arm()
    for side in SIDES:
        for i in range(1, model.njoints):
            lim = float(model.effortLimit[model.idx_vs[i]])
            spec.add_actuator(name=f"{side}_{model.names[i]}_motor", target=f"{side}_{model.names[i]}",
                              trntype=mujoco.mjtTrn.mjTRN_JOINT, ctrllimited=True, ctrlrange=[-lim, lim])
    spec.add_key(name="assembled", qpos=list(assembled_qpos()))
    return spec


def assembled_qpos():
    """MuJoCo's qpos at assembly, shape (21,): arm l, arm r, box position and quaternion (w x y z)."""
    q = assembled_configuration()
    return np.concatenate([q["l"], q["r"], BOX_CENTRE, [1.0, 0.0, 0.0, 0.0]])


def two_panda_box_mjcf(integrator="Euler"):
    """The scene as an MJCF string (`two_panda_box_spec`'s ``to_xml``).

    Parameters
    ----------
    integrator : {"Euler", "RK4"}

    Returns
    -------
    str
    """
    spec = two_panda_box_spec(integrator)
    spec.compile()
    return spec.to_xml()


def two_panda_box_mujoco(integrator="Euler"):
    """The compiled scene and a data at the assembled configuration, at rest, after ``mj_forward``.

    Parameters
    ----------
    integrator : {"Euler", "RK4"}

    Returns
    -------
    (mujoco.MjModel, mujoco.MjData)
    """
    import mujoco
    m = two_panda_box_spec(integrator).compile()
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, m.key("assembled").id)
    mujoco.mj_forward(m, d)
    return m, d


def mujoco_weld_residual(m, d):
    """Opening of each weld from the site frames of d (after kinematics).

    Returns
    -------
    (position, angle) : float, float
        Largest distance [m] and largest rotation angle [rad] between a hand site and its grip site.
    """
    pos, ang = 0.0, 0.0
    for side in SIDES:
        a, b = m.site(f"{side}_hand").id, m.site(f"{side}_grip").id
        pos = max(pos, float(np.linalg.norm(d.site_xpos[a] - d.site_xpos[b])))
        Ra, Rb = d.site_xmat[a].reshape(3, 3), d.site_xmat[b].reshape(3, 3)
        ang = max(ang, rotation_angle(Ra.T @ Rb))
    return pos, ang


def mujoco_fall(integrator="Euler", seconds=FALL_SECONDS):
    """Torque-free fall from the assembled configuration at rest, ``mj_step`` with zero controls.

    Parameters
    ----------
    integrator : {"Euler", "RK4"}
    seconds : float
        Length of the fall [s].

    Returns
    -------
    dict
        position, angle : largest weld opening [m], [rad] over the fall (after every step);
        first_limit : time [s] of the first step with a joint limit active (None if none);
        position_before_limit, angle_before_limit : the largest opening before that step.
    """
    import mujoco
    m, d = two_panda_box_mujoco(integrator)
    out = {"position": 0.0, "angle": 0.0, "first_limit": None}
    for k in range(int(round(seconds / DT))):
        mujoco.mj_step(m, d)
        if out["first_limit"] is None and np.any(d.efc_type[:d.nefc] == mujoco.mjtConstraint.mjCNSTR_LIMIT_JOINT):
            out["first_limit"] = k * DT  # the limit row was made at the start of step k
            out["position_before_limit"], out["angle_before_limit"] = out["position"], out["angle"]
        mujoco.mj_kinematics(m, d)  # site frames at the new qpos
        p, a = mujoco_weld_residual(m, d)
        out["position"], out["angle"] = max(out["position"], p), max(out["angle"], a)
    if out["first_limit"] is None:
        out["position_before_limit"], out["angle_before_limit"] = out["position"], out["angle"]
    return out


# -- Pinocchio ------------------------------------------------------------------------------------

class PinocchioScene:
    """The same closed chain in Pinocchio: both arms (fingers merged) and the box on a free-flyer
    joint in one model, and two 6-D `RigidConstraintModel` s between each arm's last joint (at the
    hand frame) and the box (at the weld frame), in the LOCAL frame.

    Attributes
    ----------
    model, data : pinocchio.Model, pinocchio.Data
    constraints, constraint_datas : pinocchio.StdVec_RigidConstraintModel / ...Data
    q0 : ndarray, shape (21,)
        The assembled configuration.
    damping : ndarray, shape (20,)
        Joint damping [N m s/rad] of the arms (0 on the box), applied as tau = -damping * v.
    """

    def __init__(self):
        import pinocchio as pin
        arm, _, tip = _arm()
        ftip = arm.frames[arm.getFrameId(tip)]
        model = pin.Model()
        model.gravity = pin.Motion(np.array(GRAVITY), np.zeros(3))
        hands, damping = {}, []
        for side in SIDES:
            parent = 0
            R, p = base_pose(side)
            for i in range(1, arm.njoints):
                placement = arm.jointPlacements[i] if i > 1 else _se3(R, p) * arm.jointPlacements[i]
                parent = model.addJoint(parent, arm.joints[i], placement, f"{side}_{arm.names[i]}")
                model.appendBodyToJoint(parent, arm.inertias[i], pin.SE3.Identity())
                damping.append(float(arm.damping[arm.idx_vs[i]]))
            hands[side] = (parent, ftip.placement)
        box = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "box_free")
        I = box_inertia()
        model.appendBodyToJoint(box, pin.Inertia(BOX_MASS, np.zeros(3), np.diag(I)), pin.SE3.Identity())
        self.model, self.data = model, model.createData()
        self.constraints = pin.StdVec_RigidConstraintModel()
        for side in SIDES:
            j, placement = hands[side]
            self.constraints.append(pin.RigidConstraintModel(pin.ContactType.CONTACT_6D, model, j, placement, box,
                                                             _se3(*grip_pose(side)), pin.ReferenceFrame.LOCAL))
        self.constraint_datas = pin.StdVec_RigidConstraintData()
        for c in self.constraints:
            self.constraint_datas.append(c.createData())
        pin.initConstraintDynamics(model, self.data, self.constraints, self.constraint_datas)
        self.damping = np.concatenate([damping, np.zeros(6)])
        qa = assembled_configuration()
        self.q0 = np.concatenate([qa["l"], qa["r"], BOX_CENTRE, [0.0, 0.0, 0.0, 1.0]])

    def acceleration(self, q, v, tau):
        """``pin.constraintDynamics`` (default proximal settings), shape (20,) [rad/s^2, m/s^2]."""
        import pinocchio as pin
        return pin.constraintDynamics(self.model, self.data, q, v, tau, self.constraints, self.constraint_datas)

    def residual(self, q):
        """Opening of each constraint at q: largest distance [m] and rotation angle [rad] between
        the two frames of a constraint."""
        import pinocchio as pin
        pin.forwardKinematics(self.model, self.data, q)
        pos, ang = 0.0, 0.0
        for c in self.constraints:
            M1 = self.data.oMi[c.joint1_id] * c.joint1_placement
            M2 = self.data.oMi[c.joint2_id] * c.joint2_placement
            M = M1.inverse() * M2
            pos = max(pos, float(np.linalg.norm(M1.translation - M2.translation)))
            ang = max(ang, rotation_angle(M.rotation))
        return pos, ang

    def fall(self, seconds=FALL_SECONDS, dt=DT):
        """Torque-free fall from the assembled configuration at rest, semi-implicit Euler
        (v += dt a(q, v); q = q (+) dt v), no constraint stabilisation.

        Parameters
        ----------
        seconds : float
            Length of the fall [s].
        dt : float
            Step [s].

        Returns
        -------
        (position, angle) : float, float
            Largest constraint opening [m], [rad] over the fall (after every step).
        """
        import pinocchio as pin
        q, v = self.q0.copy(), np.zeros(self.model.nv)
        pos, ang = 0.0, 0.0
        for _ in range(int(round(seconds / dt))):
            v = v + dt * self.acceleration(q, v, -self.damping * v)
            q = pin.integrate(self.model, q, dt * v)
            p, a = self.residual(q)
            pos, ang = max(pos, p), max(ang, a)
        return pos, ang


def weld_openings(seconds=FALL_SECONDS):
    """The non-timed measurement: the largest weld opening over a torque-free fall.

    Returns
    -------
    dict
        "mujoco_euler", "mujoco_rk4": `mujoco_fall`'s dict; "pinocchio_semi_implicit_euler":
        {"position": m, "angle": rad} of `PinocchioScene.fall` (Pinocchio has no joint limits).
    """
    pos, ang = PinocchioScene().fall(seconds)
    return {"mujoco_euler": mujoco_fall("Euler", seconds), "mujoco_rk4": mujoco_fall("RK4", seconds),
            "pinocchio_semi_implicit_euler": {"position": pos, "angle": ang}}


def format_openings(openings, seconds=FALL_SECONDS):
    """One line per peer of `weld_openings`' result."""
    lines = []
    for name, r in openings.items():
        line = f"{name}: weld opening over {seconds:g} s: {r['position']:.3g} m, {r['angle']:.3g} rad"
        if "first_limit" in r:
            at = "none" if r["first_limit"] is None else f"{r['first_limit']:.3f} s"
            line += (f"; first joint limit at {at}, before it {r['position_before_limit']:.3g} m, "
                     f"{r['angle_before_limit']:.3g} rad")
        lines.append(line)
    return lines


if __name__ == "__main__":
    print("\n".join(format_openings(weld_openings())))
