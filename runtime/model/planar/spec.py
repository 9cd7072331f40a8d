"""The planar family's system file: parse, validate, and freeze it into a `SystemSpec`.

A `SystemSpec` is the one object that crosses from `derive/` (which generates kernels for its
*structure*) to the runtime (which feeds its *parameters* to the kernels). Structure is the number
of arms and the internal-force links; everything numeric is a run-time parameter, packed by
`SystemSpec.param_vector()` in the order `param_names(n_arms)` gives.
"""
from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass, field

import numpy as np

from ...core.errors import SpecError
from ..fields import Fields
from ..loops import SINGULAR_SIN  # |sin| of a recovered elbow below this is a singularity (the loops' default)
from ..naming import arm_links as _arm_links, joint_name

GRASP_TYPES = ("rigid", "flexible")
GRASP_KINDS = ("point", "weld")
N_CONSTRAINTS = {"point": 2, "weld": 3}   # grasp constraint equations (and wrench components) per kind

# Per-arm run-time parameters of an arm with n links, in kernel order (arm_param_names(n, kind)).
# Lengths in m, masses in kg, inertias in kg m^2, stiffness N/m, damping N s/m; com = centre of
# mass of a link in that link's frame (a = along the link from its proximal joint, p =
# perpendicular, positive to the left); b_j joint damping (N m s/rad), Ir_j rotor inertia
# reflected to joint j (kg m^2); elbow = sign of the sine of the recovered elbow (+1/-1).
# A weld grasp adds angle (rad: absolute angle of the last link minus phi), k_rot (N m/rad) and
# d_rot (N m s/rad). For n = 2 the first 17 names are the 2-link layout of the paper's systems.
ARM_PARAMS = (
    "base_x", "base_y", "l1", "l2", "m1", "m2", "I1", "I2",
    "com1_a", "com1_p", "com2_a", "com2_p",
    "grasp_x", "grasp_y", "k", "d", "elbow",
)
WELD_PARAMS = ("angle", "k_rot", "d_rot")
GLOBAL_PARAMS = ("m_obj", "I_obj", "gravity_x", "gravity_y")


def arm_dyn_names(n_links: int) -> tuple[str, ...]:
    """The arm parameters the SymPy Lagrangian of an n-link arm takes, in order (2 + 5n)."""
    r = range(1, n_links + 1)
    return (("base_x", "base_y") + tuple(f"l{j}" for j in r) + tuple(f"m{j}" for j in r)
            + tuple(f"I{j}" for j in r) + tuple(f"com{j}_{c}" for j in r for c in "ap"))


def arm_param_names(n_links: int = 2, kind: str = "point") -> tuple[str, ...]:
    """Run-time parameter names of one arm (without the `armI.` prefix), kernel order."""
    r = range(1, n_links + 1)
    return (arm_dyn_names(n_links) + ("grasp_x", "grasp_y", "k", "d", "elbow")
            + tuple(f"b{j}" for j in r) + tuple(f"Ir{j}" for j in r)
            + (WELD_PARAMS if kind == "weld" else ()))


def _arm_shapes(arms):
    """(n_links, kind) per arm from an int (2-link point arms), structures or ArmSpecs."""
    if isinstance(arms, int):
        return [(2, "point")] * arms
    out = []
    for a in arms:
        if isinstance(a, ArmSpec):
            out.append((a.n_links, a.grasp.kind))
        elif isinstance(a, dict):
            out.append((int(a["n_links"]), a["kind"]))
        else:
            out.append((int(a[0]), a[1]))
    return out


def param_names(arms) -> tuple[str, ...]:
    """Names of the run-time parameter vector, e.g. ("arm1.base_x", ...).

    arms: the number of arms (2-link point-grasp arms) or, per arm, (n_links, kind), an
    `ArmSpec` or a structure dict (`SystemSpec.structure()["arms"]`).
    """
    names = [f"arm{i + 1}.{p}" for i, (n, kind) in enumerate(_arm_shapes(arms))
             for p in arm_param_names(n, kind)]
    return tuple(names) + GLOBAL_PARAMS


def coordinate_names(links) -> list[str]:
    """The names of the coordinates q: each arm's joints, then x, y, phi.

    A joint is ``theta_<i><j>`` (arm i, joint j, 1-based) while every arm and joint number has
    one digit, as in every bundled system. In a system with more than 9 arms or an arm of more
    than 9 links every joint is ``theta_<i>_<j>``: ``theta_110`` could be arm 1's joint 10 or arm
    11's joint 0, ``theta_111`` arm 1's joint 11 or arm 11's joint 1.

    Parameters
    ----------
    links : int or sequence of int
        The number of 2-link arms, or the number of links of each arm.

    Returns
    -------
    list of str, (n_joints + 3,)
        E.g. ``["theta_11", "theta_12", "theta_21", "theta_22", "x", "y", "phi"]``.
    """
    links = _arm_links(links)
    return [joint_name(i, j, links) for i, n in enumerate(links) for j in range(n)] + ["x", "y", "phi"]


def default_links(n_arms: int) -> tuple[tuple[int, int], ...] | None:
    """Virtual links (0-based pairs) when the system file names none: all pairs for n <= 3."""
    if n_arms == 2:
        return ((0, 1),)
    if n_arms == 3:
        return ((0, 1), (0, 2), (1, 2))
    return None


@dataclass(frozen=True)
class GraspSpec:
    point: tuple[float, float]          # in the object frame, m
    type: str                           # "rigid" or "flexible"
    stiffness: float | None = None      # N/m, flexible grasps
    damping: float | None = None        # N s/m, flexible grasps
    kind: str = "point"                 # "point" (pin) or "weld" (orientation fixed too)
    angle: float = 0.0                  # rad, weld: absolute angle of the last link minus phi
    rot_stiffness: float | None = None  # N m/rad, flexible weld
    rot_damping: float | None = None    # N m s/rad, flexible weld

    @property
    def n_constraints(self) -> int:
        return N_CONSTRAINTS[self.kind]


@dataclass(frozen=True)
class ArmSpec:
    """One arm: n >= 2 revolute links (every per-link tuple has n entries)."""
    name: str
    base: tuple[float, float]
    link_lengths: tuple[float, ...]
    link_masses: tuple[float, ...]
    link_inertias: tuple[float, ...]
    com: tuple[tuple[float, float], ...]
    torque_limits: tuple[float, ...]
    initial_joints: tuple[float, ...]    # rad (the file holds degrees)
    grasp: GraspSpec
    joint_damping: tuple[float, ...] = ()   # N m s/rad per joint (empty: zeros)
    rotor_inertias: tuple[float, ...] = ()  # kg m^2 per joint (empty: zeros)
    independent: tuple[int, ...] | None = None  # 0-based surplus joints (None: the default)

    @property
    def n_links(self) -> int:
        return len(self.link_lengths)

    @property
    def independent_joints(self) -> tuple[int, ...]:
        """0-based joints that stay coordinates under a rigid grasp (default: the first
        n - 2 for a point grasp, n - 3 for a weld)."""
        if self.independent is not None:
            return tuple(self.independent)
        return tuple(range(self.n_links - self.grasp.n_constraints))

    @property
    def dependent_joints(self) -> tuple[int, ...]:
        """0-based joints a rigid grasp determines (recovered in closed form), ascending."""
        ind = set(self.independent_joints)
        return tuple(j for j in range(self.n_links) if j not in ind)

    @property
    def can_be_rigid(self) -> bool:
        """A rigid grasp needs at least as many joints as constraint equations."""
        return self.n_links >= self.grasp.n_constraints

    def elbow_sign(self) -> float:
        """Sign of the recovered elbow's sine at the file's initial joints (+1 or -1)."""
        from .geometry import elbow_sine
        if not self.can_be_rigid:  # assembled as a point grasp (geometry.arm_geometry)
            return 1.0 if math.sin(self.initial_joints[-1]) >= 0 else -1.0
        return 1.0 if elbow_sine(self, self.initial_joints) >= 0 else -1.0


@dataclass(frozen=True)
class SystemSpec:
    name: str
    description: str
    arms: tuple[ArmSpec, ...]
    object_mass: float
    object_inertia: float
    initial_phi: float                       # rad
    initial_position: tuple[float, float] | None
    assembly_tolerance: float                # m
    links: tuple[tuple[int, int], ...]       # 0-based pairs of grasp indices
    gravity: tuple[float, float] = (0.0, 0.0)
    source: str = "<dict>"
    raw: dict = field(default_factory=dict, compare=False, repr=False)

    @property
    def n_arms(self) -> int:
        return len(self.arms)

    @property
    def grasps(self) -> tuple[str, ...]:
        return tuple(a.grasp.type for a in self.arms)

    @property
    def n_joints(self) -> int:
        """Joints of all arms (the length of tau; q has n_joints + 3 entries)."""
        return sum(a.n_links for a in self.arms)

    @property
    def joint_offsets(self) -> tuple[int, ...]:
        """Index in q of each arm's first joint."""
        out, k = [], 0
        for a in self.arms:
            out.append(k)
            k += a.n_links
        return tuple(out)

    @property
    def n_wrench(self) -> int:
        """Components of the stacked grasp wrench: 2 per point grasp, 3 per weld."""
        return sum(a.grasp.n_constraints for a in self.arms)

    def arm_structure(self) -> list[dict]:
        return [{"n_links": a.n_links, "kind": a.grasp.kind, "independent": list(a.independent_joints)}
                for a in self.arms]

    def structure(self) -> dict:
        """What the generated code depends on (nothing numeric)."""
        return {"n_arms": self.n_arms, "links": [list(l) for l in self.links], "arms": self.arm_structure()}

    def structure_hash(self) -> str:
        return hashlib.sha256(json.dumps(self.structure(), sort_keys=True).encode()).hexdigest()[:16]

    def param_vector(self) -> np.ndarray:
        """Run-time parameters, shape (len(param_names(arms)),), in kernel order."""
        vals = []
        for a in self.arms:
            n = a.n_links
            vals += [*a.base, *a.link_lengths, *a.link_masses, *a.link_inertias,
                     *(x for c in a.com for x in c), *a.grasp.point,
                     a.grasp.stiffness or 0.0, a.grasp.damping or 0.0, a.elbow_sign(),
                     *(a.joint_damping or (0.0,) * n), *(a.rotor_inertias or (0.0,) * n)]
            if a.grasp.kind == "weld":
                vals += [a.grasp.angle, a.grasp.rot_stiffness or 0.0, a.grasp.rot_damping or 0.0]
        vals += [self.object_mass, self.object_inertia, *self.gravity]
        return np.asarray(vals, dtype=float)

    def torque_limits(self) -> np.ndarray:
        """Shape (n_joints,), N m, joint order."""
        return np.asarray([t for a in self.arms for t in a.torque_limits], dtype=float)

    def initial_joints(self) -> np.ndarray:
        """Joint angles of the file (rad), shape (n_joints,), before assembly."""
        return np.asarray([t for a in self.arms for t in a.initial_joints], dtype=float)

    def content_hash(self) -> str:
        """Hash of the whole description (numbers included); results record it."""
        return hashlib.sha256(json.dumps(self.to_dict() | {"source": None}, sort_keys=True).encode()).hexdigest()[:16]

    def to_dict(self) -> dict:
        """A JSON-able description (degrees as in the file), used in manifests and result files."""
        return {
            "name": self.name, "description": self.description, "source": self.source,
            "gravity": list(self.gravity),
            "object": {"mass": self.object_mass, "inertia": self.object_inertia},
            "initial": {"phi_deg": math.degrees(self.initial_phi),
                        "position": list(self.initial_position) if self.initial_position else None,
                        "assembly_tolerance": self.assembly_tolerance},
            "internal_forces": {"links": [[i + 1, j + 1] for i, j in self.links]},
            "arms": [{
                "name": a.name, "base": list(a.base), "link_lengths": list(a.link_lengths),
                "link_masses": list(a.link_masses), "link_inertias": list(a.link_inertias),
                "com": [list(c) for c in a.com], "torque_limits": list(a.torque_limits),
                "initial_joints_deg": [math.degrees(t) for t in a.initial_joints],
                "joint_damping": list(a.joint_damping) or [0.0] * a.n_links,
                "rotor_inertias": list(a.rotor_inertias) or [0.0] * a.n_links,
                "independent_joints": [j + 1 for j in a.independent_joints],
                "grasp": {"point": list(a.grasp.point), "type": a.grasp.type, "kind": a.grasp.kind,
                          "stiffness": a.grasp.stiffness, "damping": a.grasp.damping}
                | ({"angle_deg": math.degrees(a.grasp.angle), "rot_stiffness": a.grasp.rot_stiffness,
                    "rot_damping": a.grasp.rot_damping} if a.grasp.kind == "weld" else {}),
            } for a in self.arms],
        }


# ----------------------------------------------------------------------------------------------
# Parsing and validation: every problem is collected (`Fields`), then raised once.

ARM_KEYS = ("name", "base", "link_lengths", "link_masses", "link_inertias", "com",
            "torque_limits", "initial_joints_deg", "joint_damping", "rotor_inertias",
            "independent_joints", "grasp")
ARM_REQUIRED = ("base", "link_lengths", "link_masses", "link_inertias", "initial_joints_deg", "grasp")
GRASP_KEYS = ("point", "type", "kind", "angle_deg", "stiffness", "damping", "rot_stiffness", "rot_damping")


def spec_from_dict(data: dict, source: str = "<dict>") -> SystemSpec:
    ck = Fields(source)
    top = ck.table(data, "", ("name", "description", "gravity", "object", "arms", "initial",
                              "internal_forces"), ("name", "object", "arms", "initial"))
    name = top.get("name", "system")
    if not (isinstance(name, str) and name.isidentifier() and name.isascii()):
        ck.add("name", "a C identifier (letters, digits, underscores)", name)
        name = "system"
    description = top.get("description", "")
    if not isinstance(description, str):
        ck.add("description", "a string", description)
    gravity = ck.vector(top, "gravity", "", 2, default=(0.0, 0.0)) or (0.0, 0.0)

    obj = ck.table(top.get("object", {}), "object", ("mass", "inertia"), ("mass", "inertia"))
    m_obj = ck.number(obj, "mass", "object", positive=True)
    I_obj = ck.number(obj, "inertia", "object", positive=True)

    arms_raw = top.get("arms", [])
    if not isinstance(arms_raw, list) or len(arms_raw) < 2:
        ck.add("arms", "at least 2 [[arms]] tables", arms_raw if not isinstance(arms_raw, list)
               else f"{len(arms_raw)} arm(s)")
        arms_raw = arms_raw if isinstance(arms_raw, list) else []
    arms = [_arm(ck, i, a) for i, a in enumerate(arms_raw)]

    ini = ck.table(top.get("initial", {}), "initial", ("phi_deg", "position", "assembly_tolerance"),
                   ("phi_deg",))
    phi = ck.number(ini, "phi_deg", "initial")
    pos = ck.vector(ini, "position", "initial", 2)
    tol = ck.number(ini, "assembly_tolerance", "initial", positive=True, default=0.01, required=False)

    n = len(arms_raw)
    links = None
    if "internal_forces" in top:
        itf = ck.table(top["internal_forces"], "internal_forces", ("links",), ("links",))
        raw_links = itf.get("links")
        if raw_links is not None:
            ok = isinstance(raw_links, list) and all(
                isinstance(l, list) and len(l) == 2
                and all(isinstance(x, int) and not isinstance(x, bool) and 1 <= x <= n for x in l)
                and l[0] != l[1] for l in raw_links)
            if not ok:
                ck.add("internal_forces.links", f"a list of [i, j] pairs of arm numbers 1..{n}", raw_links)
            elif len(raw_links) != 2 * n - 3:
                ck.add("internal_forces.links", f"{2 * n - 3} links (2n-3 internal forces for n={n} grasps)",
                       f"{len(raw_links)} links")
            else:
                links = tuple(tuple(sorted((l[0] - 1, l[1] - 1))) for l in raw_links)
                if len(set(links)) != len(links):
                    ck.add("internal_forces.links", "distinct pairs", raw_links)
                    links = None
    elif n >= 2:
        links = default_links(n)
        if links is None:
            ck.problems.append(f"field 'internal_forces.links': missing: with {n} grasps name the "
                               f"{2 * n - 3} virtual links that form a rigid truss")

    if ck.problems or None in arms or None in (m_obj, I_obj, phi, tol):
        raise SpecError(source, ck.problems or ["invalid values (see above)"])

    arms = [_weld_branch(a, math.radians(phi)) for a in arms]
    spec = SystemSpec(name=name, description=str(description), arms=tuple(arms), object_mass=m_obj,
                      object_inertia=I_obj, initial_phi=math.radians(phi), initial_position=pos,
                      assembly_tolerance=tol, links=links, gravity=gravity, source=source, raw=data)
    _check_geometry(spec, ck)
    if ck.problems:
        raise SpecError(source, ck.problems)
    return spec


def _weld_branch(a: ArmSpec, phi: float) -> ArmSpec:
    """A weld's angle shifted by the multiple of 2 pi that puts the file's initial joints on it
    (psi - phi - angle within pi of 0): the grasp is the same, and the constraint and the
    rotational spring, which use the difference unwrapped, start at their zero."""
    if a.grasp.kind != "weld":
        return a
    k = round((sum(a.initial_joints) - phi - a.grasp.angle) / (2 * math.pi))
    if k == 0:
        return a
    from dataclasses import replace
    return replace(a, grasp=replace(a.grasp, angle=a.grasp.angle + 2 * math.pi * k))


def _arm(ck: Fields, i: int, a) -> ArmSpec | None:
    """One [[arms]] table, validated (problems go to ck); None if it is unusable."""
    w = f"arms[{i}]"
    a = ck.table(a, w, ARM_KEYS, ARM_REQUIRED)
    base = ck.vector(a, "base", w, 2)
    raw_ll = a.get("link_lengths")
    n = len(raw_ll) if isinstance(raw_ll, list) else 2
    if isinstance(raw_ll, list) and n < 2:
        ck.add(f"{w}.link_lengths", "at least 2 links (a list of n >= 2 lengths; every per-link list "
               "has one entry per link)", raw_ll)
        return None
    ll = ck.vector(a, "link_lengths", w, n, positive=True)
    lm = ck.vector(a, "link_masses", w, n, positive=True)
    li = ck.vector(a, "link_inertias", w, n, positive=True)
    tl = ck.vector(a, "torque_limits", w, n, positive=True, default=(math.inf,) * n)
    q0 = ck.vector(a, "initial_joints_deg", w, n)
    jd = ck.vector(a, "joint_damping", w, n, nonneg=True, default=(0.0,) * n)
    ri = ck.vector(a, "rotor_inertias", w, n, nonneg=True, default=(0.0,) * n)
    com = None
    if "com" in a:
        c = a["com"]
        if (isinstance(c, list) and len(c) == n and all(isinstance(r, list) and len(r) == 2 for r in c)
                and all(isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)
                        for r in c for x in r)):
            com = tuple(tuple(map(float, r)) for r in c)
        else:
            ck.add(f"{w}.com", f"[[along, perp], ...] in m, one pair per link ({n} links)", c)
    elif ll is not None:
        com = tuple((l / 2, 0.0) for l in ll)
    g = ck.table(a.get("grasp", {}), f"{w}.grasp", GRASP_KEYS, ("point", "type"))
    gp = ck.vector(g, "point", f"{w}.grasp", 2)
    gt = g.get("type")
    if "type" in g and gt not in GRASP_TYPES:
        ck.add(f"{w}.grasp.type", "'rigid' or 'flexible'", gt)
    kind = g.get("kind", "point")
    if kind not in GRASP_KINDS:
        ck.add(f"{w}.grasp.kind", "'point' or 'weld'", kind)
        kind = None
    k = ck.number(g, "stiffness", f"{w}.grasp", positive=True, required=False)
    d = ck.number(g, "damping", f"{w}.grasp", nonneg=True, required=False)
    kr = ck.number(g, "rot_stiffness", f"{w}.grasp", positive=True, required=False)
    dr = ck.number(g, "rot_damping", f"{w}.grasp", nonneg=True, required=False)
    ang = ck.number(g, "angle_deg", f"{w}.grasp", default=0.0, required=False)
    if gt == "flexible":
        need = ("stiffness", "damping") + (("rot_stiffness", "rot_damping") if kind == "weld" else ())
        for key in need:
            if key not in g:
                ck.problems.append(f"field '{w}.grasp.{key}': missing (required for a flexible "
                                   f"{'weld' if kind == 'weld' else 'grasp'})")
    if kind == "point":
        for key in ("angle_deg", "rot_stiffness", "rot_damping"):
            if key in g:
                ck.problems.append(f"field '{w}.grasp.{key}': only a weld grasp (kind = 'weld') takes it; "
                                   f"this grasp is a point grasp")
    elif kind == "weld" and "angle_deg" not in g:
        ck.problems.append(f"field '{w}.grasp.angle_deg': missing (required for a weld: the last link's "
                           f"absolute angle minus phi, deg)")
    m = N_CONSTRAINTS.get(kind, 2)
    ind = None
    if kind is not None and gt == "rigid" and n < m:
        ck.add(f"{w}.link_lengths", f"at least {m} links for a rigid {kind} grasp ({m} constraint "
               f"equations; with fewer joints the arm is over-constrained)", raw_ll)
        kind = None
    if "independent_joints" in a:
        ij = a["independent_joints"]
        want = max(n - m, 0)
        ok = (isinstance(ij, list) and all(isinstance(x, int) and not isinstance(x, bool) for x in ij))
        if not ok:
            ck.add(f"{w}.independent_joints", "a list of joint numbers (1-based)", ij)
        elif any(not 1 <= x <= n for x in ij) or len(set(ij)) != len(ij):
            ck.add(f"{w}.independent_joints", f"distinct joint numbers in 1..{n}", ij)
        elif len(ij) != want:
            ck.add(f"{w}.independent_joints", f"{want} joint(s): {n} joints minus {m} {kind or 'grasp'} "
                   f"constraints", ij)
        elif kind == "weld" and n in ij:
            ck.add(f"{w}.independent_joints", f"a list without the last joint ({n}): a weld recovers the "
                   f"last joint from the grasp angle, so that sub-chain cannot close in closed form", ij)
        else:
            ind = tuple(sorted(x - 1 for x in ij))
    nm = a.get("name", f"arm{i + 1}")
    if not isinstance(nm, str):
        ck.add(f"{w}.name", "a string", nm)
        nm = None
    if None in (base, ll, lm, li, tl, q0, com, gp, jd, ri, kind, nm) or gt not in GRASP_TYPES \
            or ("independent_joints" in a and ind is None):
        return None
    return ArmSpec(str(nm), base, ll, lm, li, com, tl, tuple(math.radians(x) for x in q0),
                   GraspSpec(gp, gt, k, d, kind, math.radians(ang or 0.0), kr, dr), jd, ri, ind)


def _check_geometry(spec: SystemSpec, ck: Fields):
    """Grasp map rank, closure of the initial configuration and reachability of every grasp point."""
    from .geometry import assemble, elbow_sine, grasp_map

    pts = np.array([a.grasp.point for a in spec.arms])
    _, _, _, W = grasp_map(pts, spec.links, 0.0, [a.grasp.kind for a in spec.arms])
    sv = np.linalg.svd(W, compute_uv=False)
    scale = max(1.0, float(np.abs(pts).max()))
    if sv[-1] < 1e-6 * scale * sv[0]:
        ck.problems.append(
            "field 'arms[*].grasp.point' / 'internal_forces.links': the grasp points "
            f"{pts.tolist()} make W = [G; E_bar] singular (collinear points, coincident points or a "
            f"non-rigid truss; smallest/largest singular value {sv[-1]:.2e}/{sv[0]:.2e}): the "
            "internal forces are not determined by the grasp forces. Move a grasp point off the line.")
        return
    try:
        _, q = assemble(spec)
    except ValueError as e:
        ck.problems.append(str(e))
        return
    for i, (a, off) in enumerate(zip(spec.arms, spec.joint_offsets)):
        if not a.can_be_rigid:
            continue
        th = q[off:off + a.n_links]
        s2 = elbow_sine(a, th)
        if abs(s2) < SINGULAR_SIN:
            j, k = a.dependent_joints[:2]
            ck.problems.append(
                f"field 'arms[{i}].initial_joints_deg': arm {i + 1} starts at the singularity of its "
                f"recovered joints {j + 1} and {k + 1} (elbow sine {s2:.1e}, |sin| < {SINGULAR_SIN}; "
                f"{joint_name(i, k, [b.n_links for b in spec.arms])} = {math.degrees(th[k]):.3f} deg): the "
                f"sub-chain is stretched or folded and cannot hold a rigid grasp. Move the object or the base.")
