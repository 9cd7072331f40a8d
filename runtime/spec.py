"""The system file: parse, validate, and freeze it into a `SystemSpec`.

A `SystemSpec` is the one object that crosses from `derive/` (which generates kernels for its
*structure*) to the runtime (which feeds its *parameters* to the kernels). Structure is the number
of arms and the internal-force links; everything numeric is a run-time parameter, packed by
`SystemSpec.param_vector()` in the order `param_names(n_arms)` gives.
"""
from __future__ import annotations

import hashlib
import json
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .errors import SpecError

GRASP_TYPES = ("rigid", "flexible")
SINGULAR_SIN = 1e-3  # |sin theta_i2| below this is an elbow singularity (also simulate's default)

# Per-arm run-time parameters, in kernel order. Lengths in m, masses in kg, inertias in kg m^2,
# stiffness N/m, damping N s/m. com = centre of mass of a link in that link's frame
# (a = along the link from its proximal joint, p = perpendicular, positive to the left).
ARM_PARAMS = (
    "base_x", "base_y", "l1", "l2", "m1", "m2", "I1", "I2",
    "com1_a", "com1_p", "com2_a", "com2_p",
    "grasp_x", "grasp_y", "k", "d", "elbow",
)
GLOBAL_PARAMS = ("m_obj", "I_obj", "gravity_x", "gravity_y")


def param_names(n_arms: int) -> tuple[str, ...]:
    """Names of the run-time parameter vector of an `n_arms` system, e.g. ("arm1.base_x", ...)."""
    names = [f"arm{i + 1}.{p}" for i in range(n_arms) for p in ARM_PARAMS]
    return tuple(names) + GLOBAL_PARAMS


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


@dataclass(frozen=True)
class ArmSpec:
    name: str
    base: tuple[float, float]
    link_lengths: tuple[float, float]
    link_masses: tuple[float, float]
    link_inertias: tuple[float, float]
    com: tuple[tuple[float, float], tuple[float, float]]
    torque_limits: tuple[float, float]
    initial_joints: tuple[float, float]  # rad (the file holds degrees)
    grasp: GraspSpec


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

    def structure(self) -> dict:
        """What the generated code depends on (nothing numeric)."""
        return {"n_arms": self.n_arms, "links": [list(l) for l in self.links]}

    def structure_hash(self) -> str:
        return hashlib.sha256(json.dumps(self.structure(), sort_keys=True).encode()).hexdigest()[:16]

    def param_vector(self) -> np.ndarray:
        """Run-time parameters, shape (len(param_names(n_arms)),), in kernel order."""
        vals = []
        for a in self.arms:
            s2 = math.sin(a.initial_joints[1])
            vals += [*a.base, *a.link_lengths, *a.link_masses, *a.link_inertias,
                     *a.com[0], *a.com[1], *a.grasp.point,
                     a.grasp.stiffness or 0.0, a.grasp.damping or 0.0,
                     1.0 if s2 >= 0 else -1.0]
        vals += [self.object_mass, self.object_inertia, *self.gravity]
        return np.asarray(vals, dtype=float)

    def torque_limits(self) -> np.ndarray:
        """Shape (2 n_arms,), N m, joint order."""
        return np.asarray([t for a in self.arms for t in a.torque_limits], dtype=float)

    def initial_joints(self) -> np.ndarray:
        """Joint angles of the file (rad), shape (2 n_arms,), before assembly."""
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
                "grasp": {"point": list(a.grasp.point), "type": a.grasp.type,
                          "stiffness": a.grasp.stiffness, "damping": a.grasp.damping},
            } for a in self.arms],
        }


# ----------------------------------------------------------------------------------------------
# Parsing and validation: every problem is collected, then raised once.

class _Checker:
    def __init__(self, source):
        self.source = source
        self.problems: list[str] = []

    def add(self, where, expected, found):
        self.problems.append(f"field '{where}': expected {expected}, found {found!r}")

    def table(self, d, where, known, required):
        if not isinstance(d, dict):
            self.add(where or "<top level>", "a table", d)
            return {}
        for k in d:
            if k not in known:
                self.problems.append(
                    f"field '{where + '.' if where else ''}{k}': unknown field (known: {', '.join(known)})")
        for k in required:
            if k not in d:
                self.problems.append(f"field '{where + '.' if where else ''}{k}': missing (required)")
        return d

    def number(self, d, key, where, *, positive=False, nonneg=False, default=None, required=True):
        full = f"{where}.{key}" if where else key
        if key not in d:
            if required and default is None:
                return None  # reported as missing by table()
            return default
        v = d[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            self.add(full, "a finite number", v)
            return None
        if positive and v <= 0:
            self.add(full, "a number > 0", v)
            return None
        if nonneg and v < 0:
            self.add(full, "a number >= 0", v)
            return None
        return float(v)

    def vector(self, d, key, where, n, *, positive=False, nonneg=False, default=None):
        full = f"{where}.{key}" if where else key
        if key not in d:
            return default
        v = d[key]
        if not isinstance(v, list) or len(v) != n or any(
                isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x) for x in v):
            self.add(full, f"a list of {n} finite numbers", v)
            return None
        if positive and any(x <= 0 for x in v):
            self.add(full, f"{n} numbers > 0", v)
            return None
        if nonneg and any(x < 0 for x in v):
            self.add(full, f"{n} numbers >= 0", v)
            return None
        return tuple(float(x) for x in v)


ARM_KEYS = ("name", "base", "link_lengths", "link_masses", "link_inertias", "com",
            "torque_limits", "initial_joints_deg", "grasp")
ARM_REQUIRED = ("base", "link_lengths", "link_masses", "link_inertias", "initial_joints_deg", "grasp")
GRASP_KEYS = ("point", "type", "stiffness", "damping")


def load_spec(path) -> SystemSpec:
    """Read and validate a TOML system file. Raises `SpecError` listing every problem."""
    path = Path(path)
    if not path.is_file():
        raise SpecError(path, [f"file not found (looked for {path})"])
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as e:
        raise SpecError(path, [f"not valid TOML: {e}"]) from None
    return spec_from_dict(data, source=str(path))


def spec_from_dict(data: dict, source: str = "<dict>") -> SystemSpec:
    ck = _Checker(source)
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
    arms = []
    for i, a in enumerate(arms_raw):
        w = f"arms[{i}]"
        a = ck.table(a, w, ARM_KEYS, ARM_REQUIRED)
        base = ck.vector(a, "base", w, 2)
        ll = ck.vector(a, "link_lengths", w, 2, positive=True)
        lm = ck.vector(a, "link_masses", w, 2, positive=True)
        li = ck.vector(a, "link_inertias", w, 2, positive=True)
        tl = ck.vector(a, "torque_limits", w, 2, positive=True, default=(math.inf, math.inf))
        q0 = ck.vector(a, "initial_joints_deg", w, 2)
        com = None
        if "com" in a:
            c = a["com"]
            if (isinstance(c, list) and len(c) == 2 and all(isinstance(r, list) and len(r) == 2 for r in c)
                    and all(isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)
                            for r in c for x in r)):
                com = (tuple(map(float, c[0])), tuple(map(float, c[1])))
            else:
                ck.add(f"{w}.com", "[[along, perp], [along, perp]] in m, one pair per link", c)
        elif ll is not None:
            com = ((ll[0] / 2, 0.0), (ll[1] / 2, 0.0))
        g = ck.table(a.get("grasp", {}), f"{w}.grasp", GRASP_KEYS, ("point", "type"))
        gp = ck.vector(g, "point", f"{w}.grasp", 2)
        gt = g.get("type")
        if "type" in g and gt not in GRASP_TYPES:
            ck.add(f"{w}.grasp.type", "'rigid' or 'flexible'", gt)
        k = ck.number(g, "stiffness", f"{w}.grasp", positive=True, required=False)
        d = ck.number(g, "damping", f"{w}.grasp", nonneg=True, required=False)
        if gt == "flexible":
            for key, v in (("stiffness", k), ("damping", d)):
                if key not in g:
                    ck.problems.append(f"field '{w}.grasp.{key}': missing (required for a flexible grasp)")
        nm = a.get("name", f"arm{i + 1}")
        if None in (base, ll, lm, li, tl, q0, com, gp) or gt not in GRASP_TYPES:
            arms.append(None)
            continue
        arms.append(ArmSpec(str(nm), base, ll, lm, li, com, tl, tuple(math.radians(x) for x in q0),
                            GraspSpec(gp, gt, k, d)))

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

    spec = SystemSpec(name=name, description=str(description), arms=tuple(arms), object_mass=m_obj,
                      object_inertia=I_obj, initial_phi=math.radians(phi), initial_position=pos,
                      assembly_tolerance=tol, links=links, gravity=gravity, source=source, raw=data)
    _check_geometry(spec, ck)
    if ck.problems:
        raise SpecError(source, ck.problems)
    return spec


def _check_geometry(spec: SystemSpec, ck: _Checker):
    """Grasp map rank, closure of the initial configuration and reachability of every grasp point."""
    from .geometry import assemble, grasp_map

    pts = np.array([a.grasp.point for a in spec.arms])
    _, _, _, W = grasp_map(pts, spec.links, 0.0)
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
    for i, a in enumerate(spec.arms):
        s2 = math.sin(q[2 * i + 1])
        if abs(s2) < SINGULAR_SIN:
            ck.problems.append(
                f"field 'arms[{i}].initial_joints_deg': arm {i + 1} starts at its elbow singularity "
                f"(theta_{i + 1}2 = {math.degrees(q[2 * i + 1]):.3f} deg, |sin| = {abs(s2):.1e} < {SINGULAR_SIN}): "
                f"the arm is stretched or folded and cannot hold a rigid grasp. Move the object or the base.")
