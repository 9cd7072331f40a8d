"""What the loop and study layers may ask of a model: the `Model` protocol and its `Layout`.

A model family (planar today, spatial next) implements `Model` in its own subpackage of
`coopdyn.model` (``coopdyn.model.planar.PlanarSystem``); everything above the model layer
(runs, batches, sweeps, sensitivities, tuning, linearisation, the stepper and environments,
reports) uses only what is written here, so a new family needs no edits there beyond what this
protocol cannot express. docs/architecture.md says how to add one.

The sizes of a family's coordinates are in its `Layout`:

=========================  =======================  ==================================
what                        planar                   spatial (the next family)
=========================  =======================  ==================================
object pose in q            3: x, y, phi             7: x, y, z, qw, qx, qy, qz
object twist in qd          3: vx, vy, omega         6: v (3), omega (3), world frame
q, qd sizes (nq, nv)        nj + 3, nj + 3           nj + 7, nj + 6
external wrench             3: fx, fy, mz            6: f (3), m (3)
grasp wrench rows           3: fx, fy, mz            6: f (3), m (3)
grasp force part            2                        3
constraints per grasp       point 2, weld 3          point 3, weld 6
internal forces             2n - 3 + n_weld          tensions + moments (virtual linkage)
=========================  =======================  ==================================
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np


@dataclass(frozen=True)
class Layout:
    """The sizes of one system's coordinates and wrenches (see the module's table).

    Attributes
    ----------
    family : str
        ``"planar"`` (or ``"spatial"``).
    nj : int
        Joints of all arms together.
    pose : tuple of str
        Names of the object's coordinates at the end of q (planar ``("x", "y", "phi")``).
    twist : tuple of str
        Names of the object's rates at the end of qd (planar ``("vx", "vy", "omega")``).
    wrench_size : int
        Components of a wrench on the object and of a grasp-wrench row (planar 3, spatial 6).
    force_size : int
        The force part of a grasp wrench (planar 2, spatial 3).
    grasp_rows : tuple of int
        Constraint equations (and stacked wrench components) of each arm's grasp, in arm order.
    n_internal : int
        Internal forces: virtual-link tensions, then internal moments at weld grasps.
    wrench_names : tuple of str
        Names of a wrench's components (planar ``("fx", "fy", "mz")``).
    """
    family: str
    nj: int
    pose: tuple
    twist: tuple
    wrench_size: int
    force_size: int
    grasp_rows: tuple
    n_internal: int
    wrench_names: tuple = ("fx", "fy", "mz")

    @property
    def pose_size(self) -> int:
        """Object coordinates in q (planar 3, spatial 7)."""
        return len(self.pose)

    @property
    def twist_size(self) -> int:
        """Object rates in qd (planar 3, spatial 6)."""
        return len(self.twist)

    @property
    def nq(self) -> int:
        """Size of q: the joints, then the object's pose."""
        return self.nj + self.pose_size

    @property
    def nv(self) -> int:
        """Size of qd and qdd: the joint rates, then the object's twist."""
        return self.nj + self.twist_size

    @property
    def nw(self) -> int:
        """Size of the stacked grasp wrench (the sum of `grasp_rows`)."""
        return sum(self.grasp_rows)


@runtime_checkable
class Model(Protocol):
    """The model interface: what a loaded system offers the layers above the model layer.

    Every method states its shapes in terms of the system's `Layout`; a family documents its
    coordinates (frames, units, orientation representation) on its own class.

    Attributes
    ----------
    name : str
        The system's name (a C identifier: the prefix of its kernels).
    spec : object
        The family's validated spec (``SystemSpec`` for planar systems): arms, grasps, structure.
    layout : Layout
        Coordinate and wrench sizes.
    n_arms, nj, nq, nw : int
        Arms, joints, the size of q and of the stacked grasp wrench.
    coordinate_names : tuple of str, (nq,)
        Joints ``theta_<arm><joint>``, then the object's pose names.
    param_names : tuple of str
        Run-time parameters by name (``"arm1.k"``, ``"m_obj"``, ...), the order of `params`.
    joint_offsets : tuple of int, (n_arms,)
        Index in q of each arm's first joint.
    torque_limits : ndarray, (nj,)
        N m (or N for prismatic joints).
    grasps : tuple of str, (n_arms,)
        The system file's ``"rigid"``/``"flexible"`` per arm.
    manifest, inputs_hash :
        The generated kernels' manifest and its stamp.
    n_pairs : int or None
        Contact pairs the kernels were generated for (None: the legacy single wall).
    """

    name: str
    layout: Layout
    n_arms: int
    nj: int
    nq: int
    nw: int
    coordinate_names: tuple
    param_names: tuple
    joint_offsets: tuple
    torque_limits: np.ndarray
    grasps: tuple

    @property
    def params(self) -> np.ndarray:
        """Parameter vector (len(param_names),), read-only."""

    def param_dict(self) -> dict:
        """Parameters by name."""

    def with_params(self, values: dict | None = None, **kw) -> "Model":
        """A copy with other parameters and the same kernels."""

    def with_contacts(self, n_pairs) -> "Model":
        """The same system with kernels for n_pairs contact pairs."""

    def mode(self, grasps=None) -> str:
        """Mode string, one letter per arm: ``R`` rigid, ``F`` flexible."""

    def kernels(self, mode: str) -> dict:
        """The bound kernels of one grasp mode (fd, rhs, step, state, outputs, ...)."""

    def batch_loop(self, mode: str):
        """The compiled SIMD batch loop of one mode."""

    def initial_state(self) -> tuple:
        """(q (nq,), qd (nv,)): the system file's configuration, assembled, at rest."""

    def consistent_state(self, pose, twist=..., joints=None, joint_rates=None) -> tuple:
        """(q, qd) on the grasps with the object at pose (pose_size,) moving with twist
        (twist_size,; the default: at rest)."""

    def recovered_joints(self, i: int) -> tuple:
        """(dependent q indices, independent q indices, grasp rows used) of arm i's state recovery."""

    def check_state(self, q, qd, mode: str, tol: float | None = 1e-6) -> tuple:
        """q, qd as float arrays; refuses a state off the rigid grasps of mode."""

    def forward_dynamics(self, q, qd, tau=None, wrench=None, grasps=None, constraint_tol=1e-6, *,
                         check: bool = True, out=None) -> np.ndarray:
        """qdd (nv,)."""

    def grasp_wrenches(self, q, qd, tau=None, wrench=None, grasps=None, constraint_tol=1e-6) -> np.ndarray:
        """(n_arms, wrench_size): what each end-effector applies on the object."""

    def internal_forces(self, q, f, *, check: bool = True) -> np.ndarray:
        """(n_internal,) from the grasp wrenches."""

    def energy(self, q, qd, grasps=None) -> float:
        """Kinetic + potential + grasp-spring energy, J."""

    def constraints(self, q, qd=None) -> tuple:
        """(phi (nw,), A (nw, nv), Adot qd (nw,)): the grasps as if rigid."""

    def wrench_rows(self, f) -> np.ndarray:
        """The stacked wrench (..., nw) as rows (..., n_arms, wrench_size)."""

    def z_indices(self, mode: str) -> list:
        """Indices in qd of the independent rates of mode."""

    def to_minimal(self, q, qd, mode: str) -> np.ndarray:
        """The compiled loops' minimal state y of mode."""
