"""The spatial family's system file: arms read from URDF files holding one object in 3-D, parsed,
validated and frozen into a `SpatialSpec`.

The file (TOML, read into a dict by `coopdyn.model.spec.load_spec`)::

    name = "two_ur5_bar"
    gravity = [0.0, 0.0, -9.81]            # m/s^2, world frame
    [object]
    mass = 3.0                              # kg
    inertia = [[0.01, 0, 0], [0, 0.25, 0], [0, 0, 0.25]]  # kg m^2, about the centre of mass, object frame
    [initial]
    position = [0.5, 0.0, 0.45]             # centre of mass (object frame origin), world frame, m
    rpy_deg = [0.0, 0.0, 0.0]               # optional (default 0): R = Rz(y) Ry(p) Rx(r), as URDF
    assembly_tolerance = 0.001              # optional (default 0.01), m
    [[arms]]
    name = "left"                           # optional (default "armI")
    urdf = "ur5_robot.urdf"                 # relative to the system file's folder
    base_link = "base_link"                 # optional, default the URDF's root link
    tip_link = "tool0"
    base = [0.0, 0.45, 0.0]                 # base_link frame in the world, m
    base_rpy_deg = [0.0, 0.0, 0.0]          # optional (default 0)
    initial_joints_deg = [...]              # one per movable joint (deg; prismatic joints in m)
    torque_limits = [...]                   # optional, default the URDF's <limit effort> (else inf)
    joint_damping = [...]                   # optional, default the URDF's <dynamics damping> (else 0)
    rotor_inertias = [...]                  # optional, default 0
    independent_joints = [...]              # optional, 1-based (default: `default_independent`)
    grasp = {point = [0.0, 0.3, 0.0], kind = "weld", rpy_deg = [90.0, 0.0, 0.0], type = "rigid",
             stiffness = 2e4, damping = 100.0, rot_stiffness = 200.0, rot_damping = 2.0}

Grasp target of arm i: position s_i = p + R g_i (g_i = ``grasp.point``, object frame), orientation
R_gi = R R(``grasp.rpy_deg``). The tip frame (``tip_link``) is (p_ti, R_ti). A point grasp holds
p_ti = s_i (3 constraint rows), a weld also R_ti = R_gi (6 rows). ``grasp.kind`` defaults to
"point"; a weld needs ``rpy_deg``, a point grasp refuses it and the rotational spring. A flexible
grasp needs ``stiffness`` and ``damping`` (and ``rot_stiffness``, ``rot_damping`` for a weld).

Coordinates: q = (joints of arm 1 in chain order, ..., arm n, then the object's x, y, z, qw, qx, qy,
qz), size n_joints + 7; qd = (joint rates, the object's centre-of-mass velocity and angular
velocity, both world frame), size n_joints + 6.

A table is spatial when ``gravity`` has three entries and every arm names a ``urdf``
(`is_spatial`).
"""
from __future__ import annotations

import hashlib
import itertools
import json
import math
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from ...core.errors import SpecError
from ..fields import Fields
from ..naming import joint_name
from .chain import Chain
from .kinematics import rotation_angle, rpy_quaternion, tip_jacobian, tip_pose
from .urdf import read_chain, rpy_matrix

GRASP_TYPES = ("rigid", "flexible")
GRASP_KINDS = ("point", "weld")
N_CONSTRAINTS = {"point": 3, "weld": 6}   # constraint rows (and wrench components) per grasp kind
OBJECT_COORDINATES = ("x", "y", "z", "qw", "qx", "qy", "qz")

# A weld's orientation must close within this at the initial state (the position within
# [initial].assembly_tolerance).
ASSEMBLY_ANGLE_DEG = 1.0
# Below this smallest singular value the dependent columns of a rigid arm's tip Jacobian are
# taken as singular (the joints a rigid grasp determines could not be recovered).
SINGULAR_SV = 1e-6
# An object inertia tensor is symmetric when |I - I^T| <= this times max |I|.
_SYMMETRY_RTOL = 1e-9

GLOBAL_PARAMS = ("m_obj", "I_obj.xx", "I_obj.yy", "I_obj.zz", "I_obj.xy", "I_obj.xz", "I_obj.yz",
                 "gravity_x", "gravity_y", "gravity_z")
ARM_PARAMS = ("base_x", "base_y", "base_z", "base_roll", "base_pitch", "base_yaw",
              "grasp_x", "grasp_y", "grasp_z", "grasp_roll", "grasp_pitch", "grasp_yaw",
              "k", "d", "k_rot", "d_rot")


def arm_param_names(n_joints: int) -> tuple[str, ...]:
    """The run-time parameters of one arm of `n_joints` joints, without the ``armI.`` prefix.

    Parameters
    ----------
    n_joints : int

    Returns
    -------
    tuple of str
        `ARM_PARAMS`, then ``joint_damping[j]`` and ``rotor_inertia[j]``, j = 1 .. n_joints.
    """
    r = range(1, n_joints + 1)
    return ARM_PARAMS + tuple(f"joint_damping[{j}]" for j in r) + tuple(f"rotor_inertia[{j}]" for j in r)


def param_names(arms) -> tuple[str, ...]:
    """The names of the run-time parameter vector (`SpatialSpec.param_vector`'s order).

    Parameters
    ----------
    arms : sequence of int, SpatialArm or dict
        Per arm its joint count, its `SpatialArm`, or its structure dict
        (``SpatialSpec.structure()["arms"]``, key ``n_joints``).

    Returns
    -------
    tuple of str
        `GLOBAL_PARAMS` (object mass [kg], the six inertia tensor entries [kg m^2] about the centre
        of mass in the object frame, gravity [m/s^2]), then per arm ``armI.`` + `arm_param_names`
        (base position [m] and roll, pitch, yaw [rad]; grasp point [m] and roll, pitch, yaw [rad];
        grasp stiffness [N/m], damping [N s/m], rotational stiffness [N m/rad] and damping
        [N m s/rad]; per joint damping [N m s/rad or N s/m] and rotor inertia [kg m^2 or kg]).
    """
    names = list(GLOBAL_PARAMS)
    for i, a in enumerate(arms):
        n = a.n_joints if isinstance(a, SpatialArm) else int(a["n_joints"]) if isinstance(a, dict) else int(a)
        names += [f"arm{i + 1}.{p}" for p in arm_param_names(n)]
    return tuple(names)


def coordinate_names(joint_counts) -> list[str]:
    """The names of q: each arm's joints (``theta_<arm><joint>``, `coopdyn.model.naming.joint_name`),
    then x, y, z, qw, qx, qy, qz.

    Parameters
    ----------
    joint_counts : sequence of int
        Joints of each arm.

    Returns
    -------
    list of str, (sum(joint_counts) + 7,)
    """
    counts = [int(n) for n in joint_counts]
    return [joint_name(i, j, counts) for i, n in enumerate(counts) for j in range(n)] + list(OBJECT_COORDINATES)


def is_spatial(data) -> bool:
    """Whether a system file's table is of the spatial family: ``gravity`` has three entries and
    every arm (at least one) names a ``urdf``.

    Parameters
    ----------
    data : dict
        The parsed TOML.

    Returns
    -------
    bool
    """
    if not isinstance(data, dict):
        return False
    g, arms = data.get("gravity"), data.get("arms")
    return (isinstance(g, list) and len(g) == 3 and isinstance(arms, list) and len(arms) > 0
            and all(isinstance(a, dict) and "urdf" in a for a in arms))


def constraint_rows(kind: str) -> slice:
    """The rows of the (6, n) tip Jacobian a grasp of `kind` constrains: 3 position rows for a point
    grasp, all 6 for a weld."""
    return slice(0, N_CONSTRAINTS[kind])


def dependent_sv(J: np.ndarray, independent) -> float:
    """Smallest singular value of the dependent columns (those not in `independent`) of `J`.

    Parameters
    ----------
    J : ndarray, shape (rows, n)
        The constrained rows of a tip Jacobian.
    independent : iterable of int
        0-based independent joints (n - rows of them).

    Returns
    -------
    float
        In the Jacobian's units (m/rad, m/m, rad/rad per column).
    """
    ind = set(independent)
    dep = [j for j in range(J.shape[1]) if j not in ind]
    return float(np.linalg.svd(J[:, dep], compute_uv=False)[-1])


def default_independent(J: np.ndarray) -> tuple[tuple[int, ...], float]:
    """The best-conditioned choice of independent joints of a rigid arm.

    Exhaustive: every combination of n - rows of the n joints is tried (in lexicographic order;
    the first of equals wins), and the one whose complementary (dependent) columns have the largest
    smallest singular value is kept. With n == rows there is nothing to choose (no independent joint).

    Parameters
    ----------
    J : ndarray, shape (rows, n)
        The constrained rows of the tip Jacobian at the initial state (3 for a point grasp, 6 for a
        weld), rows <= n.

    Returns
    -------
    independent : tuple of int
        0-based joints, ascending.
    sv : float
        The smallest singular value of the dependent columns.
    """
    rows, n = J.shape
    best, best_sv = (), -1.0
    for ind in itertools.combinations(range(n), n - rows):
        sv = dependent_sv(J, ind)
        if sv > best_sv:
            best, best_sv = ind, sv
    return tuple(best), best_sv


@dataclass(frozen=True)
class SpatialGrasp:
    """How one arm holds the object.

    Attributes
    ----------
    point : tuple of 3 float
        Grasp point g in the object frame [m].
    type : str
        "rigid" or "flexible".
    kind : str
        "point" (position held, 3 rows) or "weld" (position and orientation, 6 rows).
    rpy : tuple of 3 float
        Grasp orientation in the object frame [rad] (R_g = R R(rpy)); zeros for a point grasp.
    stiffness, damping : float or None
        Translational spring [N/m] and damper [N s/m] (flexible grasps).
    rot_stiffness, rot_damping : float or None
        Rotational spring [N m/rad] and damper [N m s/rad] (flexible welds).
    """
    point: tuple
    type: str
    kind: str = "point"
    rpy: tuple = (0.0, 0.0, 0.0)
    stiffness: float | None = None
    damping: float | None = None
    rot_stiffness: float | None = None
    rot_damping: float | None = None

    @property
    def n_constraints(self) -> int:
        """Constraint rows: 3 for a point grasp, 6 for a weld."""
        return N_CONSTRAINTS[self.kind]


@dataclass(frozen=True)
class SpatialArm:
    """One arm of a spatial system.

    Attributes
    ----------
    name : str
    urdf : str
        The ``urdf`` field as written (relative to the system file's folder).
    urdf_sha256 : str
        sha256 of the URDF file's bytes (hex).
    chain : Chain
        The chain read from it (not compared: its arrays are covered by ``urdf_sha256``).
    base : tuple of 3 float
        Base frame position in the world [m].
    base_rpy : tuple of 3 float
        Base frame roll, pitch, yaw [rad].
    initial_joints : tuple of float
        Initial joint positions [rad; m for prismatic joints], chain order.
    torque_limits : tuple of float
        [N m or N] per joint.
    joint_damping : tuple of float
        [N m s/rad or N s/m] per joint.
    rotor_inertias : tuple of float
        [kg m^2 or kg] per joint, added to the mass matrix's diagonal.
    grasp : SpatialGrasp
    independent_joints : tuple of int
        0-based joints that stay coordinates under a rigid grasp, ascending (empty when the arm
        has no more joints than constraint rows). Chosen for a flexible grasp too (by the same
        rule), for a run that makes the grasp rigid; only a rigid grasp refuses a singular choice.
    independent_given : bool
        Whether the file named them (else `default_independent` chose them).
    """
    name: str
    urdf: str
    urdf_sha256: str
    chain: Chain = field(compare=False, repr=False)
    base: tuple = (0.0, 0.0, 0.0)
    base_rpy: tuple = (0.0, 0.0, 0.0)
    initial_joints: tuple = ()
    torque_limits: tuple = ()
    joint_damping: tuple = ()
    rotor_inertias: tuple = ()
    grasp: SpatialGrasp | None = None
    independent_joints: tuple = ()
    independent_given: bool = False

    @property
    def base_link(self) -> str:
        return self.chain.base_link

    @property
    def tip_link(self) -> str:
        return self.chain.tip_link

    @property
    def n_joints(self) -> int:
        return self.chain.n

    @property
    def can_be_rigid(self) -> bool:
        """A rigid grasp needs at least as many joints as constraint rows."""
        return self.n_joints >= self.grasp.n_constraints

    @property
    def dependent_joints(self) -> tuple[int, ...]:
        """0-based joints a rigid grasp determines, ascending."""
        ind = set(self.independent_joints)
        return tuple(j for j in range(self.n_joints) if j not in ind)

    def tip_pose(self, q=None):
        """(p (3,) [m], R (3, 3)) of the tip frame in the world at joints `q` (default: initial)."""
        return tip_pose(self.chain, self.initial_joints if q is None else q, self.base, self.base_rpy)

    def tip_jacobian(self, q=None) -> np.ndarray:
        """(6, n) world-frame tip Jacobian (linear rows, then angular) at `q` (default: initial)."""
        return tip_jacobian(self.chain, self.initial_joints if q is None else q, self.base, self.base_rpy)


@dataclass(frozen=True)
class SpatialSpec:
    """A validated, immutable spatial system file.

    Attributes
    ----------
    name, description : str
    arms : tuple of SpatialArm
    object_mass : float
        [kg].
    object_inertia : tuple of 3 tuples of 3 float
        [kg m^2] about the centre of mass, object frame (symmetric positive definite).
    initial_position : tuple of 3 float
        Object centre of mass in the world [m].
    initial_rpy : tuple of 3 float
        Object orientation [rad] (R = Rz(yaw) Ry(pitch) Rx(roll)).
    assembly_tolerance : float
        [m].
    gravity : tuple of 3 float
        [m/s^2], world frame.
    source : str
        The file (for messages).
    """
    name: str
    description: str
    arms: tuple
    object_mass: float
    object_inertia: tuple
    initial_position: tuple
    initial_rpy: tuple
    assembly_tolerance: float
    gravity: tuple
    source: str = "<dict>"
    raw: dict = field(default_factory=dict, compare=False, repr=False)

    @property
    def n_arms(self) -> int:
        return len(self.arms)

    @property
    def n_joints(self) -> int:
        """Joints of all arms (the length of tau; q has n_joints + 7 entries, qd n_joints + 6)."""
        return sum(a.n_joints for a in self.arms)

    @property
    def nq(self) -> int:
        return self.n_joints + 7

    @property
    def nv(self) -> int:
        return self.n_joints + 6

    @property
    def joint_offsets(self) -> tuple[int, ...]:
        """Index in q of each arm's first joint."""
        return tuple(int(k) for k in np.cumsum([0] + [a.n_joints for a in self.arms])[:-1])

    @property
    def grasps(self) -> tuple[str, ...]:
        """Grasp type ("rigid" or "flexible") of each arm."""
        return tuple(a.grasp.type for a in self.arms)

    @property
    def n_wrench(self) -> int:
        """Components of the stacked grasp wrench: 3 per point grasp, 6 per weld."""
        return sum(a.grasp.n_constraints for a in self.arms)

    def param_names(self) -> tuple[str, ...]:
        """See the module-level `param_names`."""
        return param_names(self.arms)

    def param_vector(self) -> np.ndarray:
        """The run-time parameters, shape (len(param_names()),), in `param_names`' order and units."""
        I = self.object_inertia
        vals = [self.object_mass, I[0][0], I[1][1], I[2][2], I[0][1], I[0][2], I[1][2], *self.gravity]
        for a in self.arms:
            g = a.grasp
            vals += [*a.base, *a.base_rpy, *g.point, *g.rpy, g.stiffness or 0.0, g.damping or 0.0,
                     g.rot_stiffness or 0.0, g.rot_damping or 0.0, *a.joint_damping, *a.rotor_inertias]
        return np.asarray(vals, dtype=float)

    def structure(self) -> dict:
        """What generated code depends on (nothing numeric but the URDF's content): JSON-able.

        Returns
        -------
        dict
            ``family`` ("spatial"), ``n_arms``, and per arm ``urdf_sha256``, ``base_link``,
            ``tip_link``, ``n_joints``, ``kind`` and ``independent`` (0-based joints).
        """
        return {"family": "spatial", "n_arms": self.n_arms,
                "arms": [{"urdf_sha256": a.urdf_sha256, "base_link": a.base_link, "tip_link": a.tip_link,
                          "n_joints": a.n_joints, "kind": a.grasp.kind,
                          "independent": list(a.independent_joints)} for a in self.arms]}

    def structure_hash(self) -> str:
        return hashlib.sha256(json.dumps(self.structure(), sort_keys=True).encode()).hexdigest()[:16]

    def content_hash(self) -> str:
        """Hash of the whole description (numbers and URDF contents included; not the source path)."""
        return hashlib.sha256(json.dumps(self.to_dict() | {"source": None}, sort_keys=True).encode()).hexdigest()[:16]

    def torque_limits(self) -> np.ndarray:
        """Shape (n_joints,) [N m or N], q's joint order."""
        return np.asarray([t for a in self.arms for t in a.torque_limits], dtype=float)

    def initial_joints(self) -> np.ndarray:
        """Shape (n_joints,) [rad or m]: the file's initial joints."""
        return np.asarray([t for a in self.arms for t in a.initial_joints], dtype=float)

    def initial_pose(self) -> np.ndarray:
        """Shape (7,): the object's initial position [m] and orientation quaternion (qw, qx, qy, qz)."""
        return np.concatenate([np.asarray(self.initial_position, dtype=float), rpy_quaternion(self.initial_rpy)])

    def initial_q(self) -> np.ndarray:
        """Shape (n_joints + 7,): `initial_joints` then `initial_pose`."""
        return np.concatenate([self.initial_joints(), self.initial_pose()])

    def coordinate_names(self) -> list[str]:
        """The names of q (see the module-level `coordinate_names`)."""
        return coordinate_names([a.n_joints for a in self.arms])

    def grasp_target(self, i: int, position=None, rpy=None):
        """(s (3,) [m], R_g (3, 3)): arm i's grasp target in the world for an object pose
        (default: the initial one)."""
        p = np.asarray(self.initial_position if position is None else position, dtype=float)
        R = rpy_matrix(self.initial_rpy if rpy is None else rpy)
        g = self.arms[i].grasp
        return p + R @ np.asarray(g.point, dtype=float), R @ rpy_matrix(g.rpy)

    def to_dict(self) -> dict:
        """A JSON-able description in the file's form (degrees; every default filled in), with
        each URDF's sha256."""
        deg = lambda v: [math.degrees(x) for x in v]  # noqa: E731
        arms = []
        for a in self.arms:
            g = a.grasp
            grasp = {"point": list(g.point), "type": g.type, "kind": g.kind,
                     "stiffness": g.stiffness, "damping": g.damping}
            if g.kind == "weld":
                grasp |= {"rpy_deg": deg(g.rpy), "rot_stiffness": g.rot_stiffness, "rot_damping": g.rot_damping}
            arms.append({
                "name": a.name, "urdf": a.urdf, "urdf_sha256": a.urdf_sha256, "base_link": a.base_link,
                "tip_link": a.tip_link, "base": list(a.base), "base_rpy_deg": deg(a.base_rpy),
                "initial_joints_deg": _joints_to_file(a.chain, a.initial_joints),
                "torque_limits": list(a.torque_limits), "joint_damping": list(a.joint_damping),
                "rotor_inertias": list(a.rotor_inertias),
                "independent_joints": [j + 1 for j in a.independent_joints], "grasp": grasp})
        return {"name": self.name, "description": self.description, "source": self.source,
                "gravity": list(self.gravity),
                "object": {"mass": self.object_mass, "inertia": [list(r) for r in self.object_inertia]},
                "initial": {"position": list(self.initial_position), "rpy_deg": deg(self.initial_rpy),
                            "assembly_tolerance": self.assembly_tolerance},
                "arms": arms}


def _joints_to_file(chain: Chain, q) -> list[float]:
    return [x if j.type == "prismatic" else math.degrees(x) for j, x in zip(chain.joints, q)]


# ----------------------------------------------------------------------------------------------
# Parsing and validation: every problem is collected (`Fields`), then raised once.

TOP_KEYS = ("name", "description", "gravity", "object", "initial", "arms")
TOP_REQUIRED = ("name", "gravity", "object", "initial", "arms")
ARM_KEYS = ("name", "urdf", "base_link", "tip_link", "base", "base_rpy_deg", "initial_joints_deg",
            "torque_limits", "joint_damping", "rotor_inertias", "independent_joints", "grasp")
ARM_REQUIRED = ("urdf", "tip_link", "base", "initial_joints_deg", "grasp")
GRASP_KEYS = ("point", "kind", "rpy_deg", "type", "stiffness", "damping", "rot_stiffness", "rot_damping")
PLANAR_ARM_KEYS = ("link_lengths", "link_masses", "link_inertias", "com")


def spec_from_dict(data: dict, source: str = "<dict>", base_dir=None) -> SpatialSpec:
    """`spatial_spec_from_dict` with `base_dir` defaulting to the folder of `source`."""
    return spatial_spec_from_dict(data, source, base_dir)


def spatial_spec_from_dict(data: dict, source: str = "<dict>", base_dir=None) -> SpatialSpec:
    """Validate a spatial system file's table into a `SpatialSpec`.

    Parameters
    ----------
    data : dict
        The parsed TOML (see the module docstring for the fields).
    source : str
        The file it came from, named in every message.
    base_dir : str or Path, optional
        The folder the arms' ``urdf`` paths are relative to. Default: the folder of `source`.

    Returns
    -------
    SpatialSpec

    Raises
    ------
    SpecError
        Every problem found, each naming its field: unknown or missing fields; numbers that are not
        finite or out of range; position and rpy fields of the wrong length; an object inertia that
        is not a symmetric positive definite 3 x 3 matrix; a planar arm (``link_lengths``) beside a
        spatial one; a URDF that is missing or invalid (read_chain's problems, prefixed with
        ``arms[i].urdf``); per-joint lists of the wrong length; a rigid grasp on an arm with fewer
        joints than its constraint rows; ``independent_joints`` not distinct, out of range, of the
        wrong count, or (on a rigid grasp) leaving a singular dependent Jacobian (smallest singular
        value <= 1e-6), or a rigid arm starting where every choice does; and, once all that passes, an initial state that does not assemble (a tip farther than
        ``assembly_tolerance`` from its grasp target, or a weld's orientation more than 1 deg off),
        naming the arm and the residual.
    """
    source = str(source)
    base_dir = Path(source).parent if base_dir is None else Path(base_dir)
    ck = Fields(source)
    top = ck.table(data, "", TOP_KEYS, TOP_REQUIRED)
    name = top.get("name", "system")
    if not (isinstance(name, str) and name.isidentifier() and name.isascii()):
        ck.add("name", "a C identifier (letters, digits, underscores)", name)
    description = top.get("description", "")
    if not isinstance(description, str):
        ck.add("description", "a string", description)
    gravity = ck.vector(top, "gravity", "", 3)

    obj = ck.table(top.get("object", {}), "object", ("mass", "inertia"), ("mass", "inertia"))
    m_obj = ck.number(obj, "mass", "object", positive=True)
    I_obj = _inertia(ck, obj) if "inertia" in obj else None

    ini = ck.table(top.get("initial", {}), "initial", ("position", "rpy_deg", "assembly_tolerance"),
                   ("position",))
    pos = ck.vector(ini, "position", "initial", 3)
    rpy = ck.vector(ini, "rpy_deg", "initial", 3, default=(0.0, 0.0, 0.0))
    tol = ck.number(ini, "assembly_tolerance", "initial", positive=True, default=0.01, required=False)

    arms_raw = top.get("arms", [])
    if not isinstance(arms_raw, list) or not arms_raw:
        ck.add("arms", "at least 1 [[arms]] table", arms_raw)
        arms_raw = []
    _check_family(ck, arms_raw)
    arms = [_arm(ck, i, a, base_dir) for i, a in enumerate(arms_raw)]

    if ck.problems or None in arms or None in (gravity, m_obj, I_obj, pos, rpy, tol):
        raise SpecError(source, ck.problems or ["invalid values (see above)"])
    spec = SpatialSpec(name=name, description=description, arms=tuple(arms), object_mass=m_obj,
                       object_inertia=I_obj, initial_position=pos,
                       initial_rpy=tuple(math.radians(x) for x in rpy), assembly_tolerance=tol,
                       gravity=gravity, source=source, raw=data)
    arms = _check_assembly(spec, ck)
    if ck.problems:
        raise SpecError(source, ck.problems)
    return replace(spec, arms=arms)


def _inertia(ck: Fields, obj) -> tuple | None:
    v = obj["inertia"]
    ok = (isinstance(v, list) and len(v) == 3 and all(isinstance(r, list) and len(r) == 3 for r in v)
          and all(isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for r in v for x in r))
    if not ok:
        ck.add("object.inertia", "a 3 x 3 matrix [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]] of finite "
               "numbers (kg m^2, about the centre of mass, object frame)", v)
        return None
    I = np.array(v, dtype=float)
    scale = float(np.abs(I).max())
    if np.abs(I - I.T).max() > _SYMMETRY_RTOL * scale:
        ck.add("object.inertia", "a symmetric matrix (I[i][j] == I[j][i])", v)
        return None
    eig = np.linalg.eigvalsh(I)
    if eig[0] <= 0:
        ck.add("object.inertia", "a positive definite matrix (eigenvalues "
               f"{', '.join(f'{e:.6g}' for e in eig)} kg m^2; expected all > 0)", v)
        return None
    return tuple(tuple(float(x) for x in r) for r in I)


def _check_family(ck: Fields, arms_raw):
    """A planar arm (link_lengths, ...) beside a spatial one (urdf) is refused."""
    spatial = [i for i, a in enumerate(arms_raw) if isinstance(a, dict) and "urdf" in a]
    for i, a in enumerate(arms_raw):
        if not isinstance(a, dict):
            continue
        planar = [k for k in PLANAR_ARM_KEYS if k in a]
        if planar and "urdf" not in a and spatial:
            ck.problems.append(
                f"field 'arms[{i}].{planar[0]}': a planar arm ({', '.join(planar)}) beside spatial arms "
                f"(arms[{spatial[0]}].urdf): every arm of a spatial system is read from a URDF (urdf = ...); "
                f"a system's arms are all planar or all spatial")
        elif planar and "urdf" in a:
            ck.problems.append(
                f"field 'arms[{i}].{planar[0]}': a planar arm's field in a spatial arm (it names a urdf, "
                f"whose links define the arm)")


def _read_urdf(ck: Fields, w: str, a: dict, base_dir: Path):
    """(chain, sha256) of the arm's URDF, or (None, None) with its problems added."""
    urdf = a.get("urdf")
    if not isinstance(urdf, str) or not urdf:
        ck.add(f"{w}.urdf", "a path to a URDF file (relative to the system file's folder)", urdf)
        return None, None
    names = {}
    for key in ("base_link", "tip_link"):
        v = a.get(key)
        if v is not None and not (isinstance(v, str) and v):
            ck.add(f"{w}.{key}", "a link name (a string)", v)
            return None, None
        names[key] = v
    if names["tip_link"] is None:
        return None, None  # reported as missing by table()
    path = base_dir / urdf
    try:
        chain = read_chain(path, names["base_link"], names["tip_link"], where=w)
    except SpecError as e:
        ck.problems += [f"field '{w}.urdf' ({urdf}): {p}" for p in e.problems]
        return None, None
    return chain, hashlib.sha256(path.read_bytes()).hexdigest()


def _joint_values(ck: Fields, a: dict, key: str, w: str, n: int, default, **kw):
    """A per-joint list with its length checked against the chain's joint count."""
    if key in a and isinstance(a[key], list) and len(a[key]) != n:
        ck.add(f"{w}.{key}", f"{n} numbers (one per movable joint of the chain)", a[key])
        return None
    return ck.vector(a, key, w, n, default=default, **kw)


def _arm(ck: Fields, i: int, a, base_dir: Path) -> SpatialArm | None:
    """One [[arms]] table, validated (problems go to ck); None if it is unusable."""
    w = f"arms[{i}]"
    if not isinstance(a, dict):
        ck.add(w, "a table", a)
        return None
    a = ck.table(a, w, ARM_KEYS, ARM_REQUIRED)
    nm = a.get("name", f"arm{i + 1}")
    if not isinstance(nm, str):
        ck.add(f"{w}.name", "a string", nm)
        nm = None
    base = ck.vector(a, "base", w, 3)
    base_rpy = ck.vector(a, "base_rpy_deg", w, 3, default=(0.0, 0.0, 0.0))
    grasp = _grasp(ck, w, a.get("grasp", {}))
    chain, sha = _read_urdf(ck, w, a, base_dir) if "urdf" in a else (None, None)
    if chain is None:
        return None
    n = chain.n
    q0 = _joint_values(ck, a, "initial_joints_deg", w, n, None)
    tl = _joint_values(ck, a, "torque_limits", w, n, tuple(j.effort for j in chain.joints), positive=True)
    jd = _joint_values(ck, a, "joint_damping", w, n, tuple(j.damping for j in chain.joints), nonneg=True)
    ri = _joint_values(ck, a, "rotor_inertias", w, n, (0.0,) * n, nonneg=True)
    ind = None
    if grasp is not None:
        rows = grasp.n_constraints
        if grasp.type == "rigid" and n < rows:
            ck.add(f"{w}.grasp.type", f"'flexible': a rigid {grasp.kind} grasp has {rows} constraint rows and "
                   f"the chain from '{chain.base_link}' to '{chain.tip_link}' has {n} joint(s), too few to hold "
                   f"it rigidly", grasp.type)
            grasp = None
        elif "independent_joints" in a:
            ind = _given_independent(ck, w, a["independent_joints"], n, rows, grasp.kind)
            if ind is None:
                return None
    if None in (nm, base, base_rpy, grasp, q0, tl, jd, ri):
        return None
    q0 = tuple(x if j.type == "prismatic" else math.radians(x) for j, x in zip(chain.joints, q0))
    return SpatialArm(name=nm, urdf=a["urdf"], urdf_sha256=sha, chain=chain, base=base,
                      base_rpy=tuple(math.radians(x) for x in base_rpy), initial_joints=q0, torque_limits=tl,
                      joint_damping=jd, rotor_inertias=ri, grasp=grasp,
                      independent_joints=ind if ind is not None else (), independent_given=ind is not None)


def _given_independent(ck: Fields, w: str, ij, n: int, rows: int, kind: str):
    """The file's independent joints, 0-based and sorted, or None (with the problem added). Their
    Jacobian check waits for the whole spec (`_check_assembly`)."""
    want = max(n - rows, 0)
    if not (isinstance(ij, list) and all(isinstance(x, int) and not isinstance(x, bool) for x in ij)):
        ck.add(f"{w}.independent_joints", "a list of joint numbers (1-based)", ij)
    elif any(not 1 <= x <= n for x in ij) or len(set(ij)) != len(ij):
        ck.add(f"{w}.independent_joints", f"distinct joint numbers in 1..{n}", ij)
    elif len(ij) != want:
        ck.add(f"{w}.independent_joints", f"{want} joint(s): {n} joints minus {min(rows, n)} {kind} "
               f"constraint rows", ij)
    else:
        return tuple(sorted(x - 1 for x in ij))
    return None


def _grasp(ck: Fields, w: str, g) -> SpatialGrasp | None:
    wg = f"{w}.grasp"
    g = ck.table(g, wg, GRASP_KEYS, ("point", "type"))
    point = ck.vector(g, "point", wg, 3)
    gt = g.get("type")
    if "type" in g and gt not in GRASP_TYPES:
        ck.add(f"{wg}.type", "'rigid' or 'flexible'", gt)
    kind = g.get("kind", "point")
    if kind not in GRASP_KINDS:
        ck.add(f"{wg}.kind", "'point' or 'weld'", kind)
        kind = None
    rpy = ck.vector(g, "rpy_deg", wg, 3, default=(0.0, 0.0, 0.0))
    k = ck.number(g, "stiffness", wg, positive=True, required=False)
    d = ck.number(g, "damping", wg, nonneg=True, required=False)
    kr = ck.number(g, "rot_stiffness", wg, positive=True, required=False)
    dr = ck.number(g, "rot_damping", wg, nonneg=True, required=False)
    if gt == "flexible":
        for key in ("stiffness", "damping") + (("rot_stiffness", "rot_damping") if kind == "weld" else ()):
            if key not in g:
                ck.problems.append(f"field '{wg}.{key}': missing (required for a flexible "
                                   f"{'weld' if kind == 'weld' else 'grasp'})")
    if kind == "point":
        for key in ("rpy_deg", "rot_stiffness", "rot_damping"):
            if key in g:
                ck.problems.append(f"field '{wg}.{key}': only a weld grasp (kind = 'weld') takes it; "
                                   f"this grasp is a point grasp")
    elif kind == "weld" and "rpy_deg" not in g:
        ck.problems.append(f"field '{wg}.rpy_deg': missing (required for a weld: the tip frame's orientation "
                           f"in the object frame, fixed-axis roll, pitch, yaw in deg)")
    if None in (point, kind, rpy) or gt not in GRASP_TYPES:
        return None
    return SpatialGrasp(point=point, type=gt, kind=kind, rpy=tuple(math.radians(x) for x in rpy),
                        stiffness=k, damping=d, rot_stiffness=kr, rot_damping=dr)


def _check_assembly(spec: SpatialSpec, ck: Fields) -> tuple:
    """Closure of every grasp at the initial state, then each arm's independent joints: checked when
    the file names them, chosen (`default_independent`) when it does not; returns the arms with
    their independent joints. A singular dependent Jacobian is refused on a rigid grasp only: a
    flexible arm keeps its joints as coordinates (the choice serves a run that makes it rigid)."""
    arms = list(spec.arms)
    for i, a in enumerate(arms):
        p, R = a.tip_pose()
        s, Rg = spec.grasp_target(i)
        r = p - s
        dist = float(np.linalg.norm(r))
        label = f"arm {i + 1} ('{a.name}')"
        if dist > spec.assembly_tolerance:
            ck.problems.append(
                f"field 'arms[{i}].initial_joints_deg': {label} does not assemble: its tip '{a.tip_link}' is "
                f"{dist:.6g} m from its grasp target (tip - target = [{', '.join(f'{x:.6g}' for x in r)}] m, "
                f"world frame; tolerance initial.assembly_tolerance = {spec.assembly_tolerance:g} m). Move "
                f"the joints, the base, the object or the grasp point so that the tip is on the target.")
        if a.grasp.kind == "weld":
            ang = math.degrees(rotation_angle(R.T @ Rg))
            if ang > ASSEMBLY_ANGLE_DEG:
                ck.problems.append(
                    f"field 'arms[{i}].initial_joints_deg': {label} does not assemble: its tip '{a.tip_link}' "
                    f"is turned {ang:.6g} deg from its weld's orientation R rpy(grasp.rpy_deg) (tolerance "
                    f"{ASSEMBLY_ANGLE_DEG:g} deg). Turn the joints, the base or grasp.rpy_deg to match.")
        rows = a.grasp.n_constraints
        if a.n_joints < rows:
            continue  # a flexible grasp: no joint is recovered
        J = a.tip_jacobian()[constraint_rows(a.grasp.kind)]
        if a.independent_given:
            sv = dependent_sv(J, a.independent_joints)
            if sv <= SINGULAR_SV and a.grasp.type == "rigid":
                ind = [j + 1 for j in a.independent_joints]
                dep = [j + 1 for j in a.dependent_joints]
                ck.problems.append(
                    f"field 'arms[{i}].independent_joints': {label} with independent joints {ind} leaves the "
                    f"dependent joints {dep} singular at the initial state (smallest singular value of their "
                    f"{rows}-row tip Jacobian {sv:.3g}, expected > {SINGULAR_SV:g}): choose other joints, or "
                    f"leave the field out for the best-conditioned choice")
        else:
            ind, sv = default_independent(J)
            if sv <= SINGULAR_SV and a.grasp.type == "rigid":
                ck.problems.append(
                    f"field 'arms[{i}].initial_joints_deg': {label} starts at a singularity: no choice of "
                    f"{a.n_joints - rows} independent joint(s) leaves the dependent joints' {rows}-row tip "
                    f"Jacobian regular (best smallest singular value {sv:.3g}, expected > {SINGULAR_SV:g})")
            arms[i] = replace(a, independent_joints=ind)
    return tuple(arms)
