"""Read one arm of a URDF file into a `Chain`.

`read_chain` takes the serial chain of movable joints from a base link to a tip link and folds
everything else into the bodies of that chain: fixed joints are merged (their transforms into the
next movable joint's origin or into the tip frame, their links' inertia into the body they hang
from, by the parallel-axis theorem), and movable joints off the chain (a gripper's fingers) are
locked at zero and merged the same way, with one `LockedJointWarning`. Every problem found is
collected and raised at once as a `coopdyn.core.errors.SpecError`.

The file is parsed with the standard library's ElementTree: the reader needs a dozen attributes of
``<link>`` and ``<joint>``, and the URDF libraries on PyPI bring mesh and scene-graph stacks along
(yourdfpy requires ``trimesh[easy]``), none of which the generator uses.

Conventions are those of `coopdyn.model.spatial.chain`; in particular a URDF ``<origin xyz rpy>``
is the transform with translation xyz and rotation R = Rz(yaw) Ry(pitch) Rx(roll).
"""
from __future__ import annotations

import math
import warnings
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ...core.errors import SpecError

from .chain import JOINT_TYPES, Body, Chain, Joint

# Every joint type of the URDF specification; only JOINT_TYPES and "fixed" may lie on the chain.
URDF_JOINT_TYPES = ("revolute", "continuous", "prismatic", "fixed", "floating", "planar")
_INERTIA_FIELDS = ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")
# Relative tolerance of the positive semi-definiteness check: the six inertia numbers of a URDF are
# usually printed to a few digits, so a zero eigenvalue may come out as -1e-17 or so.
_PSD_RTOL = 1e-10


class LockedJointWarning(UserWarning):
    """Movable joints off the chain (a gripper's fingers) were locked at their zero position and
    their subtrees merged into a body of the chain. The message names the joints and the body."""


def rpy_matrix(rpy) -> np.ndarray:
    """The rotation of a URDF ``rpy`` triple.

    Parameters
    ----------
    rpy : array_like, shape (3,)
        Roll, pitch, yaw [rad] about the fixed x, y, z axes.

    Returns
    -------
    ndarray, shape (3, 3)
        R = Rz(yaw) Ry(pitch) Rx(roll).
    """
    r, p, y = (float(a) for a in rpy)
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def origin_transform(xyz, rpy) -> np.ndarray:
    """The 4 x 4 homogeneous transform of a URDF ``<origin xyz rpy>``.

    Parameters
    ----------
    xyz : array_like, shape (3,)
        Translation [m].
    rpy : array_like, shape (3,)
        Roll, pitch, yaw [rad] (see `rpy_matrix`).

    Returns
    -------
    ndarray, shape (4, 4)
    """
    T = np.eye(4)
    T[:3, :3] = rpy_matrix(rpy)
    T[:3, 3] = np.asarray(xyz, dtype=float)
    return T


def merge_bodies(parts) -> Body:
    """One rigid body from several, all expressed in the same frame (parallel-axis theorem).

    Parameters
    ----------
    parts : iterable of Body
        Masses [kg], centres of mass (3,) [m] and inertias (3, 3) [kg m^2] about each centre of
        mass, all in one frame.

    Returns
    -------
    Body
        The total mass, its centre of mass and the inertia about it, in that frame. A massless
        total has its centre of mass at the origin (the inertias, if any, are then summed as they
        are: with no mass the reference point does not matter).
    """
    parts = list(parts)
    mass = float(sum(b.mass for b in parts))
    com = sum((b.mass * b.com for b in parts), np.zeros(3)) / mass if mass > 0 else np.zeros(3)
    inertia = np.zeros((3, 3))
    for b in parts:
        d = b.com - com
        inertia += b.inertia + b.mass * (d @ d * np.eye(3) - np.outer(d, d))
    return Body(mass, com, inertia)


def transform_body(T, body: Body) -> Body:
    """A body given in frame B, expressed in frame A.

    Parameters
    ----------
    T : ndarray, shape (4, 4)
        Frame B in frame A.
    body : Body
        Mass, centre of mass and inertia about it, in frame B.

    Returns
    -------
    Body
        The same body in frame A.
    """
    R = T[:3, :3]
    return Body(body.mass, R @ body.com + T[:3, 3], R @ body.inertia @ R.T)


@dataclass
class _Link:
    name: str
    body: Body | None  # None: no <inertial> (massless)
    problems: list = field(default_factory=list)


@dataclass
class _UJoint:
    element: ET.Element
    name: str
    type: str
    parent: str
    child: str
    origin: np.ndarray
    problems: list = field(default_factory=list)


class _Reader:
    """Parses a URDF tree, collecting problems instead of stopping at the first."""

    def __init__(self):
        self.problems: list[str] = []

    def floats(self, el, attr, n, where, problems, default=None):
        """Attribute `attr` of element `el` as n floats; None (and a problem) when it is bad."""
        text = el.get(attr) if el is not None else None
        if text is None:
            if default is None:
                problems.append(f"{where}: attribute '{attr}' missing (expected {n} number{'s' if n > 1 else ''})")
            return None if default is None else np.array(default, dtype=float)
        try:
            vals = [float(t) for t in text.split()]
        except ValueError:
            vals = None
        if vals is None or len(vals) != n:
            problems.append(f"{where}: attribute {attr}={text!r} is not {n} number{'s' if n > 1 else ''}")
            return None
        if not all(math.isfinite(v) for v in vals):
            problems.append(f"{where}: attribute {attr}={text!r} is not finite")
            return None
        return np.array(vals)

    def origin(self, parent_el, where, problems):
        """The transform of the <origin> child of `parent_el` (identity when absent)."""
        el = parent_el.find("origin")
        if el is None:
            return np.eye(4)
        xyz = self.floats(el, "xyz", 3, f"{where}<origin>", problems, default=(0.0, 0.0, 0.0))
        rpy = self.floats(el, "rpy", 3, f"{where}<origin>", problems, default=(0.0, 0.0, 0.0))
        if xyz is None or rpy is None:
            return np.eye(4)
        return origin_transform(xyz, rpy)

    def link(self, el, index) -> _Link | None:
        name = el.get("name")
        if not name:
            self.problems.append(f"<link> number {index + 1}: attribute 'name' missing")
            return None
        link = _Link(name, None)
        inertial = el.find("inertial")
        if inertial is None:
            return link
        where = f"link '{name}' <inertial>"
        T = self.origin(inertial, where, link.problems)
        mass_el = inertial.find("mass")
        mass = None
        if mass_el is None:
            link.problems.append(f"{where}: <mass> missing")
        else:
            m = self.floats(mass_el, "value", 1, f"{where}<mass>", link.problems)
            if m is not None:
                mass = float(m[0])
                if mass < 0:
                    link.problems.append(f"{where}<mass>: value {mass!r} is negative (expected a mass >= 0 kg)")
        inertia_el = inertial.find("inertia")
        inertia = None
        if inertia_el is None:
            link.problems.append(f"{where}: <inertia> missing (expected {', '.join(_INERTIA_FIELDS)})")
        else:
            vals = [self.floats(inertia_el, a, 1, f"{where}<inertia>", link.problems) for a in _INERTIA_FIELDS]
            if all(v is not None for v in vals):
                xx, xy, xz, yy, yz, zz = (float(v[0]) for v in vals)
                inertia = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
                eig = np.linalg.eigvalsh(inertia)
                if eig[0] < -_PSD_RTOL * max(abs(eig[0]), abs(eig[-1])):
                    link.problems.append(
                        f"{where}<inertia>: the tensor is not positive semi-definite (eigenvalues "
                        f"{', '.join(f'{e:.6g}' for e in eig)} kg m^2; expected all >= 0)")
        if mass is not None and inertia is not None and not link.problems:
            # The <inertial><origin> places the centre of mass and turns the tensor into the link frame.
            link.body = transform_body(T, Body(mass, np.zeros(3), inertia))
        return link

    def joint(self, el, index) -> _UJoint | None:
        name = el.get("name")
        if not name:
            self.problems.append(f"<joint> number {index + 1}: attribute 'name' missing")
            return None
        problems = []
        jtype = el.get("type")
        if jtype is None:
            problems.append(f"joint '{name}': attribute 'type' missing (expected one of {', '.join(URDF_JOINT_TYPES)})")
        elif jtype not in URDF_JOINT_TYPES:
            problems.append(f"joint '{name}': type {jtype!r} is not a URDF joint type "
                            f"(expected one of {', '.join(URDF_JOINT_TYPES)})")
        ends = {}
        for tag in ("parent", "child"):
            e = el.find(tag)
            ends[tag] = e.get("link") if e is not None else None
            if not ends[tag]:
                # Without its ends the joint cannot be placed in the tree at all.
                self.problems.append(f"joint '{name}': <{tag} link=...> missing")
        if not ends["parent"] or not ends["child"]:
            return None
        return _UJoint(el, name, jtype or "", ends["parent"], ends["child"],
                       self.origin(el, f"joint '{name}' ", problems), problems)

    def motion(self, j: _UJoint, problems) -> dict:
        """Axis, limits and damping of a movable joint on the chain."""
        el, where = j.element, f"joint '{j.name}'"
        axis_el = el.find("axis")
        axis = self.floats(axis_el, "xyz", 3, f"{where} <axis>", problems, default=(1.0, 0.0, 0.0))
        if axis is not None:
            norm = float(np.linalg.norm(axis))
            if norm == 0.0:
                problems.append(f"{where} <axis>: xyz={axis_el.get('xyz')!r} has zero length (expected a direction)")
                axis = None
            else:
                axis = axis / norm
        out = {"axis": axis}
        lim = el.find("limit")
        if lim is not None:
            for attr in ("lower", "upper", "effort", "velocity"):
                if lim.get(attr) is not None:
                    v = self.floats(lim, attr, 1, f"{where} <limit>", problems)
                    if v is not None:
                        out[attr] = float(v[0])
            for attr in ("effort", "velocity"):
                if out.get(attr, 0.0) < 0:
                    problems.append(f"{where} <limit>: {attr}={out[attr]!r} is negative (expected >= 0)")
            if j.type == "continuous":
                out.pop("lower", None)
                out.pop("upper", None)
            elif out.get("lower", -np.inf) > out.get("upper", np.inf):
                problems.append(f"{where} <limit>: lower={out['lower']!r} is above upper={out['upper']!r}")
        dyn = el.find("dynamics")
        if dyn is not None and dyn.get("damping") is not None:
            v = self.floats(dyn, "damping", 1, f"{where} <dynamics>", problems)
            if v is not None:
                if v[0] < 0:
                    problems.append(f"{where} <dynamics>: damping={float(v[0])!r} is negative (expected >= 0)")
                out["damping"] = float(v[0])
        if el.find("mimic") is not None:
            problems.append(f"{where}: has <mimic>; a mimic joint on the chain is not supported "
                            f"(its motion is not independent)")
        return out


def _parse(path: Path):
    """The <robot> element of the file, or a SpecError naming why not."""
    if not path.is_file():
        raise SpecError(path, [f"file not found (looked for {path})"], "URDF file")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        raise SpecError(path, [f"not valid XML: {e}"], "URDF file") from None
    if root.tag != "robot":
        raise SpecError(path, [f"the root element is <{root.tag}> (expected <robot>)"], "URDF file")
    return root


def read_chain(path, base_link=None, tip_link=None, *, where="arms[0]") -> Chain:
    """Read the serial chain from `base_link` to `tip_link` of a URDF file.

    Parameters
    ----------
    path : str or Path
        The URDF file.
    base_link : str, optional
        The link the chain starts from (its frame is the base frame). Default: the URDF's root link.
    tip_link : str
        The link whose frame is the chain's tip.
    where : str, optional
        Where the caller took `base_link` and `tip_link` from (a system file's ``arms[0]``), to
        name them in messages.

    Returns
    -------
    Chain
        The movable joints from base to tip with their bodies (every fixed joint merged, every
        movable joint off the chain locked at zero and merged), the tip frame in the last joint's
        frame, and what is fixed to the base. Links not below `base_link` are not part of it.

    Raises
    ------
    SpecError
        Listing every problem, each naming the link, the joint or the field: the file is missing
        or not a URDF; `base_link` or `tip_link` is not in it, or the tip is not below the base; a
        joint on the chain is floating, planar, of no URDF type, or a mimic joint; a link's mass
        is negative or its inertia tensor not positive semi-definite; a joint's axis has zero
        length; a number does not parse.

    Warns
    -----
    LockedJointWarning
        Once, when movable joints off the chain were locked: names them and the bodies they were
        merged into.
    """
    path = Path(path)
    source = str(path)
    root = _parse(path)
    rd = _Reader()

    links = {}
    for i, el in enumerate(root.findall("link")):
        link = rd.link(el, i)
        if link is None:
            continue
        if link.name in links:
            rd.problems.append(f"link '{link.name}': defined twice")
        links[link.name] = link
    joints, parent_joint, children = {}, {}, {name: [] for name in links}
    for i, el in enumerate(root.findall("joint")):
        j = rd.joint(el, i)
        if j is None:
            continue
        if j.name in joints:
            rd.problems.append(f"joint '{j.name}': defined twice")
        joints[j.name] = j
        for end in (j.parent, j.child):
            if end not in links:
                rd.problems.append(f"joint '{j.name}': link '{end}' is not defined in the file")
        if j.child in parent_joint:
            rd.problems.append(f"link '{j.child}': child of two joints ('{parent_joint[j.child].name}' "
                               f"and '{j.name}'; a URDF is a tree)")
            continue
        parent_joint[j.child] = j
        children.setdefault(j.parent, []).append(j)

    roots = [name for name in links if name not in parent_joint]
    problems = rd.problems
    if not links:
        problems.append("no <link> in the file")
    elif not roots:
        problems.append("no root link: every link is the child of a joint (the joints form a loop)")

    base_ok = tip_ok = True
    if base_link is None:
        if len(roots) > 1:
            problems.append(f"{where}.base_link not given and the URDF has {len(roots)} root links "
                            f"({', '.join(roots)}): name one")
            base_ok = False
        elif roots:
            base_link = roots[0]
        else:
            base_ok = False
    elif base_link not in links:
        problems.append(f"{where}.base_link: link '{base_link}' is not in the URDF "
                        f"(links: {', '.join(links)})")
        base_ok = False
    if tip_link is None:
        leaves = [name for name in links if not children.get(name)]
        problems.append(f"{where}.tip_link: not given (expected a link of the URDF, e.g. a leaf: {', '.join(leaves)})")
        tip_ok = False
    elif tip_link not in links:
        problems.append(f"{where}.tip_link: link '{tip_link}' is not in the URDF (links: {', '.join(links)})")
        tip_ok = False

    # The path tip -> base, as the joints on it (tip last once reversed).
    path_joints = None
    if base_ok and tip_ok:
        path_joints, seen, link = [], set(), tip_link
        while link != base_link:
            if link in seen or link not in parent_joint:
                problems.append(f"no chain from {where}.base_link '{base_link}' to {where}.tip_link "
                                f"'{tip_link}': the tip is not below the base (going up from the tip "
                                f"reaches '{link}', " + ("a loop)" if link in seen else "the root)"))
                path_joints = None
                break
            seen.add(link)
            path_joints.append(parent_joint[link])
            link = parent_joint[link].parent
    if path_joints is None:
        # Without a chain, report what can be seen: every element's own problems.
        for item in list(links.values()) + list(joints.values()):
            problems.extend(item.problems)
        raise SpecError(source, problems, "URDF file")
    path_joints.reverse()
    on_path = {j.name for j in path_joints}

    # Walk the subtree below the base: each link goes to a body (-1 the base, k the body of the
    # k-th movable joint) with its frame in that body's frame.
    movable = {}  # joint name -> index of the movable joints on the chain
    unsupported = False
    for j in path_joints:
        if j.type in JOINT_TYPES:
            movable[j.name] = len(movable)
        elif j.type != "fixed":
            unsupported = True
            if j.type in URDF_JOINT_TYPES:  # a type that is no URDF type is reported with the joint
                problems.append(f"joint '{j.name}' (on the chain from '{base_link}' to '{tip_link}'): type "
                                f"{j.type!r} is not supported on the chain (expected one of "
                                f"{', '.join(JOINT_TYPES)} or fixed)")
    if not movable and not unsupported:
        problems.append(f"no movable joint between {where}.base_link '{base_link}' and {where}.tip_link "
                        f"'{tip_link}' (expected at least one of {', '.join(JOINT_TYPES)})")

    parts = {k: [] for k in range(-1, len(movable))}
    origins, motions = {}, {}
    locked = []  # (joint name, body index)
    tip = None
    stack, visited = [(base_link, -1, np.eye(4))], set()
    while stack:
        name, k, T = stack.pop()
        if name in visited:
            problems.append(f"link '{name}': reached twice going down from '{base_link}' (the joints form a loop)")
            break
        visited.add(name)
        link = links[name]
        problems.extend(link.problems)
        if link.body is not None:
            parts[k].append(transform_body(T, link.body))
        if name == tip_link:
            tip = T
        for j in reversed(children.get(name, [])):
            problems.extend(j.problems)
            if j.name in movable:
                k_child = movable[j.name]
                origins[j.name] = T @ j.origin
                motions[j.name] = rd.motion(j, problems)
                stack.append((j.child, k_child, np.eye(4)))
                continue
            if j.type != "fixed" and j.name not in on_path:
                locked.append((j.name, k))
            stack.append((j.child, k, T @ j.origin))
    if problems:
        raise SpecError(source, problems, "URDF file")

    names = list(movable)
    bodies = {k: merge_bodies(p) for k, p in parts.items()}
    chain_joints = []
    for j in path_joints:
        if j.name not in movable:
            continue
        mo = motions[j.name]
        chain_joints.append(Joint(
            name=j.name, type=j.type, origin=origins[j.name], axis=mo["axis"], body=bodies[movable[j.name]],
            lower=mo.get("lower", -np.inf), upper=mo.get("upper", np.inf), effort=mo.get("effort", np.inf),
            velocity=mo.get("velocity", np.inf), damping=mo.get("damping", 0.0)))

    locked.sort(key=lambda jk: list(joints).index(jk[0]))
    if locked:
        groups = {}
        for jn, k in locked:
            groups.setdefault(k, []).append(jn)
        into = "; ".join(
            f"{', '.join(js)} into "
            + (f"the base body (link '{base_link}')" if k == -1
               else f"the body of joint '{names[k]}' (link '{joints[names[k]].child}')")
            for k, js in groups.items())
        warnings.warn(LockedJointWarning(
            f"{source} ({where}): movable joints off the chain from '{base_link}' to '{tip_link}' "
            f"locked at 0 and merged: {into}"), stacklevel=2)

    return Chain(source=source, base_link=base_link, tip_link=tip_link, joints=tuple(chain_joints),
                 tip=tip, base_body=bodies[-1], locked=tuple(jn for jn, _ in locked))
