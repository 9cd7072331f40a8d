"""`Chain`: one spatial arm as the derivation sees it, a serial chain of movable joints from a base
frame to a tip frame, every fixed joint already merged and every link's inertia expressed in the
frame of the joint that moves it.

This is the contract between the URDF reader (`coopdyn.model.spatial.urdf`, which builds a
`Chain` from a URDF file) and the spatial rigid-body algorithms (`coopdyn_derive.spatial.dynamics`,
which build the arm terms from it). Conventions:

- Frames are 4 x 4 homogeneous transforms (numpy float arrays), metres and radians.
- ``Joint.origin`` is the pose of joint i's frame in the frame of body i-1 (body -1 is the base
  frame, ``base_link``) at q_i = 0, as URDF's ``<joint><origin>``, fixed joints before it merged in.
- The joint moves about (revolute, continuous) or along (prismatic) ``Joint.axis``, a unit
  vector in its own frame.
- ``Body`` i is everything rigidly attached to joint i's child side up to the next movable joint:
  the mass, the centre of mass (in joint i's frame) and the inertia tensor about that centre (in
  joint i's frame), after merging fixed children and locked off-chain subtrees.
- ``tip`` is the pose of the tip frame (``tip_link``) in the frame of the last joint.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

JOINT_TYPES = ("revolute", "continuous", "prismatic")


@dataclass(frozen=True)
class Body:
    """The rigid body a joint moves: mass [kg], centre of mass com (3,) [m] and inertia (3, 3)
    [kg m^2] about the centre of mass, both in the moving joint's frame."""
    mass: float
    com: np.ndarray
    inertia: np.ndarray


@dataclass(frozen=True)
class Joint:
    """One movable joint of the chain.

    Attributes
    ----------
    name : str
        The URDF joint's name.
    type : str
        One of `JOINT_TYPES`.
    origin : ndarray, shape (4, 4)
        Joint frame in the previous body's frame at q = 0 (fixed joints before it merged in).
    axis : ndarray, shape (3,)
        Unit axis in the joint's frame.
    body : Body
        What the joint moves, up to the next movable joint.
    lower, upper : float
        Position limits [rad or m] (-inf, inf when the URDF gives none).
    effort : float
        Torque (force) limit [N m or N] of ``<limit effort>`` (inf when none).
    velocity : float
        Rate limit [rad/s or m/s] (inf when none).
    damping : float
        ``<dynamics damping>`` [N m s/rad or N s/m], 0 when none.
    """
    name: str
    type: str
    origin: np.ndarray
    axis: np.ndarray
    body: Body
    lower: float = -np.inf
    upper: float = np.inf
    effort: float = np.inf
    velocity: float = np.inf
    damping: float = 0.0


@dataclass(frozen=True)
class Chain:
    """A serial arm from ``base_link`` to ``tip_link``.

    Attributes
    ----------
    source : str
        The URDF file it was read from (for messages).
    base_link, tip_link : str
        The chain's end links.
    joints : tuple of Joint
        The movable joints, base to tip.
    tip : ndarray, shape (4, 4)
        The tip frame in the last joint's frame.
    base_body : Body
        What is fixed to the base (never moves; kept for completeness, carries no dynamics).
    locked : tuple of str
        Movable joints off the chain that were locked at zero and merged (a gripper's fingers).
    """
    source: str
    base_link: str
    tip_link: str
    joints: tuple
    tip: np.ndarray
    base_body: Body = field(default_factory=lambda: Body(0.0, np.zeros(3), np.zeros((3, 3))))
    locked: tuple = ()

    @property
    def n(self) -> int:
        """Number of movable joints."""
        return len(self.joints)
