"""`System`: an immutable cooperative-manipulation model bound to its compiled kernels.

Coordinates (docs/model.md, docs/errata.md): q = (theta_11, theta_12, ..., theta_1n1, theta_21, ..., x, y, phi),
shape (nq,) = (n_joints + 3,); theta_i1 absolute, theta_ij (j >= 2) relative to link j-1, radians;
(x, y, phi) the object's centre-of-mass pose. Torques tau, shape (n_joints,), in joint order. The
wrench (fx, fy, mz) acts on the object at its centre of mass, world frame. Grasp forces f, shape
(n, 2): the force end-effector i exerts on the object, world frame, N; grasp wrenches, shape (n, 3):
that force and the moment (N m, zero for a point grasp). Internal forces t, shape (2n-3 + n_weld,):
virtual-link tensions (positive pulling apart), then one internal moment per weld grasp.
"""
from __future__ import annotations

import math
import re
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

from . import build, geometry, stamp
from .errors import KernelError, SpecError, StateError
from .kernels import bind
from .spec import SystemSpec, arm_dyn_names, load_spec, param_names

DEFAULT_SYSTEM = "three_arm"
_NO_WRENCH = (0.0, 0.0, 0.0)  # the default wrench (identity-checked by the fast paths)
_POSITIVE = re.compile(r"^(l\d+|m\d+|I\d+|m_obj|I_obj)$")
_NONNEG = re.compile(r"^(k|d|k_rot|d_rot|b\d+|Ir\d+)$")


def bundled_systems() -> dict[str, Path]:
    d = resources.files("coopdyn") / "systems"
    return {Path(str(p)).stem: Path(str(p)) for p in d.iterdir() if str(p).endswith(".toml")}


def resolve_system_file(system) -> Path:
    if system is None:
        system = DEFAULT_SYSTEM
    p = Path(system)
    if p.suffix == ".toml" or p.exists():
        return p
    b = bundled_systems()
    if str(system) in b:
        return b[str(system)]
    raise SpecError(system, [f"no such system file or bundled system (bundled: {', '.join(sorted(b))})"])


def load_system(system=None, *, generated=None) -> "System":
    """Load a system file or a bundled system and bind its generated kernels.

    Parameters
    ----------
    system : str or path, optional
        A system ``.toml`` file, or the name of a bundled system (`bundled_systems`:
        ``"three_arm"``, the seed paper's, the default; ``"two_arm_bar"``, ``"three_arm_3r"``,
        ``"two_arm_weld"``, ``"four_arm"``).
    generated : path, optional
        An extra folder to search for generated kernels (e.g. the ``--out`` of
        ``coopdyn generate``).

    Returns
    -------
    System
        The immutable model: coordinates ``q`` (nq,) = (theta_11, theta_12, ..., x, y, phi)
        [rad, m], parameters by name, kernels compiled on first use.

    Raises
    ------
    SpecError
        The file is invalid; every problem is listed with its field.
    KernelError
        No generated kernels for this structure, or they are stale (the message says how to
        regenerate them).

    Examples
    --------
    >>> import coopdyn
    >>> system = coopdyn.load_system()
    >>> system.name, system.n_arms, system.coordinate_names[-3:]
    ('three_arm', 3, ('x', 'y', 'phi'))
    >>> q0, qd0 = system.initial_state()
    >>> q0.shape
    (9,)
    """
    spec = load_spec(resolve_system_file(system))
    return System(spec, generated=generated)


def _mode_of(grasps, default: tuple[str, ...], n: int, arms=None) -> str:
    if grasps is None:
        grasps = default
    if isinstance(grasps, str):
        grasps = tuple({"R": "rigid", "F": "flexible"}.get(c, c) for c in grasps) if len(grasps) == n \
            and set(grasps) <= {"R", "F"} else (grasps,)
    grasps = tuple(grasps)
    if len(grasps) != n or any(g not in ("rigid", "flexible") for g in grasps):
        raise StateError(f"argument 'grasps': expected {n} entries of 'rigid'/'flexible' (or a string like "
                         f"{'R' * n!r}), got {grasps!r}")
    mode = "".join("R" if g == "rigid" else "F" for g in grasps)
    for i, a in enumerate(arms or ()):
        if mode[i] == "R" and not a.can_be_rigid:
            raise StateError(f"argument 'grasps': arm {i + 1} has {a.n_links} joints and a {a.grasp.kind} grasp "
                             f"({a.grasp.n_constraints} constraint equations): it cannot be rigid (over-"
                             f"constrained); give 'F' for it")
    return mode


@dataclass(frozen=True)
class Dynamics:
    """Everything one forward-dynamics evaluation gives (shapes for n arms, nz independent coords)."""
    qdd: np.ndarray        # (nq,)
    f: np.ndarray          # (n, 2) grasp forces, end-effector on object, N
    t: np.ndarray          # (2n-3 + n_weld,) internal forces: tensions (N), then weld moments (N m)
    K: np.ndarray          # (nz, nz) reduced mass matrix, K zdd = V
    V: np.ndarray          # (nz,)
    energy: float          # J
    power: float           # W, of torques, wrench, grasp dampers and joint dampers
    wrench: np.ndarray = None  # (n, 3) grasp wrenches: force (N) and moment (N m) on the object


class System:
    """An immutable model: spec, run-time parameters and compiled kernels.

    Create with `coopdyn.load_system(...)`; `with_params` returns a copy with other numeric
    parameters and the same kernels (no regeneration, no recompilation).
    """

    def __init__(self, spec: SystemSpec, *, generated=None, params=None, _shared=None):
        self.spec = spec
        self.name = spec.name
        self.n_arms = n = spec.n_arms
        self.nj = spec.n_joints
        self.nq = self.nj + 3
        self.nw = spec.n_wrench
        self.joint_offsets = spec.joint_offsets
        self.param_names = param_names(spec.arms)
        p = spec.param_vector() if params is None else np.asarray(params, dtype=float).copy()
        p.setflags(write=False)
        self._p = p
        if _shared is None:
            folder, man = build.find_manifest(spec.structure_hash(), spec.name, generated)
            _shared = {"folder": folder, "manifest": man, "modes": {}, "common": None}
            entries = [e for e in man["kernels"] if e["file"] == f"{man['system']}.c"]
            lib = build.load_library(folder / f"{man['system']}.c")
            _shared["common"] = bind(lib, entries)
        self._shared = _shared
        man = _shared["manifest"]
        if man.get("manifest_version") != stamp.MANIFEST_VERSION or tuple(man["param_names"]) != self.param_names:
            raise KernelError(f"the kernels in {_shared['folder']} were generated by another coopdyn version "
                              f"(manifest version {man.get('manifest_version')}, parameter layout differs: "
                              f"{tuple(man['param_names']) != self.param_names}). Regenerate them: "
                              f"`make generate` in a checkout, else `coopdyn generate {spec.source}`.")
        self.manifest = man
        self.inputs_hash = man["inputs_hash"]
        self._kname = man["system"]
        self.coordinate_names = tuple(man["coordinate_names"])
        self.grasps = spec.grasps
        self.links = spec.links
        self.torque_limits = spec.torque_limits()
        self._fast_modes = {}

    # -- parameters -------------------------------------------------------------------------
    @property
    def params(self) -> np.ndarray:
        """Run-time parameter vector, shape (len(param_names),), read-only."""
        return self._p

    def param_dict(self) -> dict[str, float]:
        return dict(zip(self.param_names, map(float, self._p)))

    def with_params(self, values: dict | None = None, **kw) -> "System":
        """A copy with some parameters changed, e.g. `with_params({"arm1.m1": 12.0}, m_obj=4.0)`."""
        values = dict(values or {}, **kw)
        p = self._p.copy()
        idx = {nm: i for i, nm in enumerate(self.param_names)}
        unknown = [k for k in values if k not in idx]
        if unknown:
            raise StateError(f"unknown parameter(s) {unknown}; known: {', '.join(self.param_names)}")
        bad = []
        for k, v in values.items():
            try:
                v = float(v)
            except (TypeError, ValueError):
                bad.append(f"{k}: expected a number, got {v!r}")
                continue
            short = k.split(".")[-1]
            if not math.isfinite(v):
                bad.append(f"{k}: expected a finite number, got {v}")
            elif _POSITIVE.match(short) and v <= 0:
                bad.append(f"{k}: expected a number > 0, got {v}")
            elif _NONNEG.match(short) and v < 0:
                bad.append(f"{k}: expected a number >= 0, got {v}")
            elif short == "elbow" and v not in (-1.0, 1.0):
                bad.append(f"{k}: expected +1 or -1 (sign of the recovered elbow's sine), got {v}")
            p[idx[k]] = v
        if bad:
            raise StateError("with_params: " + "; ".join(bad))
        return System(self.spec, params=p, _shared=self._shared)

    # -- kernels ------------------------------------------------------------------------------
    def _common(self, name):
        return self._shared["common"][f"{self._kname}_{name}"]

    def kernels(self, mode: str) -> dict:
        """The bound kernels of one grasp mode (compiled on first use): fd, rhs, step, state,
        outputs (see the manifest for their arguments) and "_lib", the loaded library."""
        return self._mode_kernels(mode)

    def c_function(self, mode: str, suffix: str):
        """A raw C function of a mode's library, e.g. c_function("RRR", "simulate")."""
        return getattr(self._mode_kernels(mode)["_lib"], f"{self._kname}_{mode}_{suffix}")

    def batch_library(self, mode: str):
        """The loaded SIMD library of a mode (its batch loops and the lane stepper), compiled with
        build.SIMD_FLAGS on first use."""
        self._mode_kernels(mode)  # validates the mode
        lib = self._shared.setdefault("batch", {}).get(mode)
        if lib is None:
            files = self._shared["manifest"]["modes"][mode]["batch"]["sources"]
            lib = build.load_library([self._shared["folder"] / f for f in files], build.SIMD_FLAGS)
            self._shared["batch"][mode] = lib
        return lib

    def batch_function(self, mode: str, law: str):
        """The SIMD batch loop of a mode and law (`<system>_<mode>_<law>_batch`, compiled with
        build.SIMD_FLAGS on first use) and its lane count (members per SIMD vector)."""
        lib = self.batch_library(mode)
        return getattr(lib, f"{self._kname}_{mode}_{law}_batch"), int(getattr(lib, f"{self._kname}_{mode}_batch_lanes")())

    def _mode_kernels(self, mode: str) -> dict:
        mk = self._shared["modes"]
        if mode not in mk:
            man = self._shared["manifest"]
            if mode not in man["modes"]:
                raise KernelError(f"grasps {mode} were not generated for system '{self.name}' "
                                  f"(generated: {', '.join(sorted(man['modes']))})")
            files = man["modes"][mode]["sources"]
            lib = build.load_library([self._shared["folder"] / f for f in files])
            ks = bind(lib, [e for e in man["kernels"] if e["file"] in files])
            pre = f"{self._kname}_{mode}_"
            mk[mode] = {k[len(pre):] if k.startswith(pre) else k[len(self._kname) + 1:]: v
                        for k, v in ks.items()} | {"_lib": lib}
        return mk[mode]

    def build(self, modes="all", threads=2, batch=False) -> "System":
        """Compile the kernels of `modes` ("all" or a list of mode strings) now, in parallel;
        batch=True also compiles their SIMD batch loops (coopdyn.rollout)."""
        modes = sorted(self.manifest["modes"]) if modes == "all" else list(modes)
        folder = self._shared["folder"]
        sources = [[folder / f for f in self.manifest["modes"][m]["sources"]] for m in modes]
        shared = sorted({str(f) for s in sources for f in s[1:]})
        with ThreadPoolExecutor(max_workers=threads) as ex:
            list(ex.map(build._object, [Path(f) for f in shared]))  # common parts first, once
            list(ex.map(build.compile_source, sources))
            if batch:  # compiled in parallel (load_library would serialise them), loaded below
                bsrc = [[folder / f for f in self.manifest["modes"][m]["batch"]["sources"]] for m in modes]
                bshared = sorted({str(f) for src in bsrc for f in src[1:]})
                list(ex.map(lambda f: build._object(Path(f), build.SIMD_FLAGS), bshared))
                list(ex.map(lambda src: build.compile_source(src, build.SIMD_FLAGS), bsrc))
        if batch:
            for m in modes:
                self.batch_function(m, self.manifest["controllers"][0])
        for m in modes:
            self._mode_kernels(m)
        return self

    def mode(self, grasps=None) -> str:
        """Mode string (one letter per arm, R rigid / F flexible) of a `grasps` argument."""
        mode = _mode_of(grasps, self.grasps, self.n_arms, self.spec.arms)
        for i, m in enumerate(mode):
            if m == "F" and self._p[self.param_names.index(f"arm{i + 1}.k")] <= 0:
                raise StateError(f"arm {i + 1} is flexible but its grasp stiffness is not set: give "
                                 f"arms[{i}].grasp.stiffness in {self.spec.source} or with_params("
                                 f"{{'arm{i + 1}.k': ...}})")
        return mode

    # -- states ---------------------------------------------------------------------------------
    def initial_state(self) -> tuple[np.ndarray, np.ndarray]:
        """The system file's configuration assembled exactly onto the grasps, at rest: q, qd (2n+3,)."""
        try:
            pose, _ = geometry.assemble(self.spec)
        except ValueError as e:
            raise SpecError(self.spec.source, [str(e)]) from None
        return self.consistent_state(pose)

    def consistent_state(self, pose, twist=(0.0, 0.0, 0.0), joints=None,
                         joint_rates=None) -> tuple[np.ndarray, np.ndarray]:
        """A state on the grasp constraints: the object at `pose`, moving with `twist`.

        Parameters
        ----------
        pose : array_like, shape (3,)
            Object pose (x, y, phi), m and rad.
        twist : array_like, shape (3,)
            Object velocity (vx, vy, omega), m/s and rad/s.
        joints : sequence, optional
            Per arm, the values (rad) of its independent joints (`ArmSpec.independent_joints`;
            None or an empty entry keeps the system file's initial values). A flat list is taken
            for a single redundant arm system only when its length matches all of them together.
        joint_rates : sequence, optional
            Per arm, the rates (rad/s) of its independent joints (default 0).

        Returns
        -------
        q, qd : ndarray, shape (nq,)
            Every end-effector exactly on its grasp point (and angle, for welds) and moving with
            it; recovered joints on the system file's elbow branches and angle ranges.

        Raises
        ------
        StateError
            Wrong sizes, or a grasp point out of reach (naming the arm).
        """
        pose = np.asarray(pose, dtype=float).reshape(-1)
        twist = np.asarray(twist, dtype=float).reshape(-1)
        if pose.size != 3 or twist.size != 3:
            raise StateError(f"consistent_state: 'pose' and 'twist' need 3 values each, got {pose.size} and "
                             f"{twist.size}")
        ind = [a.independent_joints for a in self.spec.arms]
        joints = self._per_arm(joints, ind, "joints")
        rates = self._per_arm(joint_rates, ind, "joint_rates")
        P = self.param_dict()
        arms = [geometry.arm_geometry(a, {k.split(".", 1)[1]: v for k, v in P.items()
                                          if k.startswith(f"arm{i + 1}.")})
                for i, a in enumerate(self.spec.arms)]
        try:
            th = geometry.ik_all(arms, pose, joints)
        except ValueError as e:
            raise StateError(str(e)) from None
        q = np.r_[th, pose]
        A = self.constraints(q)[1]
        qd = np.zeros(self.nq)
        qd[self.nj:] = twist
        w_off = 0
        for i, a in enumerate(self.spec.arms):
            o, m = self.joint_offsets[i], a.grasp.n_constraints
            Ai = A[w_off:w_off + m]
            w_off += m
            if not a.can_be_rigid:
                continue
            dep = [o + j for j in a.dependent_joints]
            idx = [o + j for j in a.independent_joints]
            if rates[i] is not None:
                qd[idx] = rates[i]
            rhs = -Ai[:, self.nj:] @ twist - Ai[:, idx] @ qd[idx]
            qd[dep] = np.linalg.solve(Ai[:, dep], rhs)
        return q, qd

    def _per_arm(self, vals, ind, name):
        if vals is None:
            return [None] * self.n_arms
        vals = list(vals)
        if len(vals) != self.n_arms:
            raise StateError(f"consistent_state: argument '{name}': expected one entry per arm ({self.n_arms}), "
                             f"each with the values of that arm's independent joints, got {len(vals)} entries")
        out = []
        for i, (v, ix) in enumerate(zip(vals, ind)):
            if v is None or (np.size(v) == 0 and not ix):
                out.append(None)
                continue
            v = np.asarray(v, dtype=float).reshape(-1)
            if v.size != len(ix) or not np.all(np.isfinite(v)):
                raise StateError(f"consistent_state: argument '{name}[{i}]': arm {i + 1} has {len(ix)} independent "
                                 f"joint(s) {[j + 1 for j in ix]}, expected {len(ix)} finite values, got {v.tolist()}")
            out.append(v)
        return out

    def check_state(self, q, qd, mode: str, tol: float | None = 1e-6):
        """q, qd as float arrays (nq,), refused (StateError, residual per arm) if a rigid grasp
        of `mode` is violated by more than tol (m, m/s; rad, rad/s for a weld's angle)."""
        return self._check_state(q, qd, mode, tol)

    def _check_state(self, q, qd, mode, tol):
        q = _vec(q, self.nq, "q")
        qd = _vec(qd, self.nq, "qd")
        if tol is not None and "R" in mode:
            phi, A, _ = self.constraints(q)
            vel = A @ qd
            bad = []
            w_off = 0
            for i, m in enumerate(mode):
                nc = self.spec.arms[i].grasp.n_constraints
                rows = slice(w_off, w_off + nc)
                w_off += nc
                if m != "R":
                    continue
                pr = float(np.max(np.abs(phi[rows])))
                vr = float(np.max(np.abs(vel[rows])))
                if pr > tol or vr > tol:
                    u = " (m or rad)" if nc == 3 else ""
                    bad.append(f"arm {i + 1}: position residual {pr:.3e} m, velocity residual {vr:.3e} m/s{u}")
            if bad:
                raise StateError("the state violates the rigid grasp constraints (tolerance "
                                 f"{tol:g}): " + "; ".join(bad) + ". Build states with "
                                 "system.consistent_state(pose, twist) or system.initial_state().")
        return q, qd

    # -- dynamics -------------------------------------------------------------------------------
    def wrench_rows(self, f) -> np.ndarray:
        """The stacked grasp wrench (nw,) of the kernels as (n, 3): force and moment per arm
        (moment 0 for a point grasp)."""
        out = np.zeros((self.n_arms, 3))
        k = 0
        for i, a in enumerate(self.spec.arms):
            m = a.grasp.n_constraints
            out[i, :m] = f[k:k + m]
            k += m
        return out

    def _fast_fd(self, q, qd, tau, wrench, grasps):
        """The fd kernel's Fixed call with its outputs filled, for float64-convertible ndarrays of
        the exact shapes (q, qd (nq,), tau None or (NT,), wrench the default or (3,)); None if the
        inputs need the checked path. No validation: NaN in gives NaN out."""
        nq = self.nq
        if type(q) is not np.ndarray or type(qd) is not np.ndarray or q.shape != (nq,) or qd.shape != (nq,):
            return None
        try:
            mode = self._fast_modes[grasps]
        except (KeyError, TypeError):
            try:
                mode = self.mode(grasps)
                self._fast_modes[grasps] = mode
            except TypeError:
                return None
        fx = self._mode_kernels(mode)["fd"].fixed()
        x = fx.ins
        if tau is None:
            x[2].fill(0.0)
        elif type(tau) is np.ndarray and tau.shape == x[2].shape:
            x[2][:] = tau
        else:
            return None
        if wrench is _NO_WRENCH:
            x[3].fill(0.0)
        elif type(wrench) is np.ndarray and wrench.shape == (3,):
            x[3][:] = wrench
        else:
            return None
        x[0][:] = q
        x[1][:] = qd
        x[4][:] = self._p
        fx.call()
        return fx

    def dynamics(self, q, qd, tau=None, wrench=_NO_WRENCH, grasps=None, constraint_tol=1e-6, *,
                 check: bool = True) -> Dynamics:
        """Reduced forward dynamics at a full-coordinate state.

        Parameters
        ----------
        q, qd : array_like, shape (nq,)
            Full coordinates and rates (joints of every arm, then x, y, phi; rad, m; rad/s, m/s).
        tau : array_like, shape (n_joints,), optional
            Joint torques, N m (default zeros).
        wrench : array_like, shape (3,)
            External (fx, fy, mz) on the object at its centre of mass, world frame, N, N m.
        grasps : str or sequence, optional
            'rigid'/'flexible' per arm or a mode string like "RFR" (default: the file's).
        constraint_tol : float or None
            A state whose rigid grasps are violated by more than this (m, m/s) is refused;
            None skips the check.
        check : bool
            False takes the fast path when q, qd (and tau, wrench if given) are ndarrays of the
            exact shapes: no conversion and no checks at all (NaN in, NaN out; the grasps are
            not checked); other inputs go the checked way.

        Returns
        -------
        Dynamics
            qdd (nq,), f (n, 2), t (2n-3 + n_weld,), K (nz, nz), V (nz,), energy, power, wrench (n, 3).

        Raises
        ------
        StateError
            Wrong sizes, non-finite values, or a state off the rigid grasps (checked path).

        Notes
        -----
        Cost (medians of one `make bench` run on the 2-core reference machine, three_arm RRR,
        tests/bench/test_stepper_bench.py): the checked path converts, validates and checks the
        grasps, about 60 us per call; the fast path is one ctypes call into preallocated buffers
        and the copies of the outputs, about 3 us (dynamics, which copies all seven outputs, a
        few us more). Both give the same numbers bit for bit.
        """
        if not check and (fx := self._fast_fd(q, qd, tau, wrench, grasps)) is not None:
            qdd, f, t, K, V, E, P = (o.copy() for o in fx.outs)
        else:
            mode = self.mode(grasps)
            q, qd = self._check_state(q, qd, mode, constraint_tol)
            tau = np.zeros(self.nj) if tau is None else _vec(tau, self.nj, "tau")
            w = _vec(wrench, 3, "wrench")
            qdd, f, t, K, V, E, P = self._mode_kernels(mode)["fd"](q, qd, tau, w, self._p)
        nz = V.size
        wr = self.wrench_rows(f)
        return Dynamics(qdd, wr[:, :2].copy(), t, K.reshape(nz, nz), V, float(E[0]), float(P[0]), wr)

    def forward_dynamics(self, q, qd, tau=None, wrench=_NO_WRENCH, grasps=None, constraint_tol=1e-6, *,
                         check: bool = True, out=None):
        """Accelerations qdd, shape (nq,): independent and recovered dependent ones.

        Arguments as `dynamics`; out: an optional float64 (nq,) array to write qdd into (and
        return). Cost: checked path about 60 us; ``check=False`` with ndarray inputs of the exact
        shapes about 3 us (`make bench`: test_forward_dynamics_paths), the same numbers.
        """
        if not check and (fx := self._fast_fd(q, qd, tau, wrench, grasps)) is not None:
            if out is None:
                return fx.outs[0].copy()
            out[...] = fx.outs[0]
            return out
        qdd = self.dynamics(q, qd, tau, wrench, grasps, constraint_tol).qdd
        if out is None:
            return qdd
        out[...] = qdd
        return out

    def grasp_forces(self, q, qd, tau=None, wrench=_NO_WRENCH, grasps=None, constraint_tol=1e-6, *,
                     check: bool = True):
        """Force of each end-effector on the object, world frame, shape (n, 2), N.

        Arguments and costs as `dynamics` (``check=False``: the fast path, about 3 us)."""
        if not check and (fx := self._fast_fd(q, qd, tau, wrench, grasps)) is not None:
            if self.nw == 2 * self.n_arms:
                return fx.outs[1].reshape(self.n_arms, 2).copy()
            return self.wrench_rows(fx.outs[1])[:, :2].copy()
        return self.dynamics(q, qd, tau, wrench, grasps, constraint_tol).f

    def grasp_wrenches(self, q, qd, tau=None, wrench=(0.0, 0.0, 0.0), grasps=None, constraint_tol=1e-6):
        """Wrench of each end-effector on the object, shape (n, 3): (fx, fy) in N, world frame,
        and the moment in N m (0 for a point grasp). Arguments as `dynamics`."""
        return self.dynamics(q, qd, tau, wrench, grasps, constraint_tol).wrench

    def reduced_equations(self, q, qd, tau=None, wrench=(0.0, 0.0, 0.0), grasps=None, constraint_tol=1e-6):
        """K (nz, nz) and V (nz,) of K zdd = V, z = (x, y, phi, independent joints of the rigid
        arms, joints of the flexible arms)."""
        d = self.dynamics(q, qd, tau, wrench, grasps, constraint_tol)
        return d.K, d.V

    def energy(self, q, qd, grasps=None) -> float:
        """Kinetic (rotors included) + gravitational + grasp-spring energy, J."""
        return self.dynamics(q, qd, None, (0, 0, 0), grasps, None).energy

    def internal_forces(self, q, f, *, check: bool = True) -> np.ndarray:
        """Internal forces t = E_bar w, shape (2n-3 + n_weld,): virtual-link tensions (N), then one
        internal moment per weld (N m).

        f: grasp wrenches (n, 3), the stacked wrench (nw,), or, for point grasps only, the forces
        (n, 2) / (2n,). check=False with ndarrays q (nq,) and the stacked f (nw values) takes the
        fast path (no conversion or finiteness check: one ctypes call and a small matrix product,
        about 3 us; checked path about 19 us, measured once with timeit on three_arm); the same
        numbers.
        """
        if not check and type(q) is np.ndarray and type(f) is np.ndarray and q.shape == (self.nq,) \
                and f.size == self.nw:
            fx = self._common("grasp_map").fixed()
            fx.ins[0][0] = q[-1]
            fx.ins[1][:] = self._p
            fx.call()
            return fx.outs[2].reshape(self.nw - 3, self.nw) @ f.reshape(-1)
        q = _vec(q, self.nq, "q")
        arr = np.asarray(f, dtype=float)
        if arr.shape == (self.n_arms, 3):
            rows = [arr[i, :a.grasp.n_constraints] for i, a in enumerate(self.spec.arms)]
            arr = np.concatenate(rows)
        elif arr.size == 2 * self.n_arms and self.nw != 2 * self.n_arms:
            raise StateError(f"argument 'f': this system has weld grasps: give the wrenches, shape ({self.n_arms}, 3) "
                             f"or ({self.nw},), got shape {arr.shape}")
        f = _vec(arr, self.nw, "f")
        return self.grasp_map(q[-1])[2] @ f

    # -- primitives -----------------------------------------------------------------------------
    def arm_terms(self, i: int, q, qd=None) -> dict:
        """Arm i (0-based) at q (nq,) or its own joints (n_i,): ee (2,), J (2, n_i), Jdq (2,),
        H (n_i, n_i), C (n_i,) with H qdd + C = tau - J^T f (rotor inertia in H, joint damping in C)."""
        if not 0 <= i < self.n_arms:
            raise StateError(f"argument 'i': arm index 0..{self.n_arms - 1}, got {i}")
        n, o = self.spec.arms[i].n_links, self.joint_offsets[i]
        q = np.asarray(q, dtype=float).reshape(-1)
        qd = np.zeros_like(q) if qd is None else np.asarray(qd, dtype=float).reshape(-1)
        th = q[o:o + n] if q.size == self.nq else _vec(q, n, "q")
        thd = qd[o:o + n] if qd.size == self.nq else _vec(qd, n, "qd")
        P = self.param_dict()
        a = f"arm{i + 1}."
        dyn = [P[a + nm] for nm in arm_dyn_names(n)]
        ap = np.array(dyn + [P[f"{a}b{j + 1}"] for j in range(n)] + [P[f"{a}Ir{j + 1}"] for j in range(n)])
        g = self._p[self.param_names.index("gravity_x"):][:2]
        ee, J, Jdq, H, C = self._common("arm" + ("" if n == 2 else str(n)))(th, thd, ap, g)
        return {"ee": ee, "J": J.reshape(2, n), "Jdq": Jdq, "H": H.reshape(n, n), "C": C}

    def constraints(self, q, qd=None):
        """Grasp constraints of every arm as if rigid: phi (nw,), A (nw, nq), Adot qd (nw,);
        2 rows per point grasp (tip minus grasp point, m), 3 per weld (and the angle gap, rad)."""
        q = _vec(q, self.nq, "q")
        qd = np.zeros(self.nq) if qd is None else _vec(qd, self.nq, "qd")
        phi, A, Adq = self._common("constraints")(q, qd, self._p)
        return phi, A.reshape(self.nw, self.nq), Adq

    def mass_matrix(self, q, qd=None):
        """Unconstrained M (nq, nq) and c (nq,) with M qdd + c = (tau, wrench) + constraint forces."""
        q = _vec(q, self.nq, "q")
        qd = np.zeros(self.nq) if qd is None else _vec(qd, self.nq, "qd")
        M, c = self._common("mass")(q, qd, self._p)
        return M.reshape(self.nq, self.nq), c

    def grasp_map(self, phi: float):
        """G (3, nw), E (nw, ni), E_bar (ni, nw), W (nw, nw) at object orientation phi; nw = 2 per
        point grasp + 3 per weld, ni = nw - 3 (docs/model.md, "Internal forces")."""
        nw = self.nw
        G, E, Eb, W = self._common("grasp_map")([float(phi)], self._p)
        return G.reshape(3, nw), E.reshape(nw, nw - 3), Eb.reshape(nw - 3, nw), W.reshape(nw, nw)

    # -- minimal state ----------------------------------------------------------------------------
    def z_indices(self, mode: str) -> list[int]:
        """Indices in q of z = (x, y, phi, independent joints of the rigid arms, joints of the
        flexible arms), the independent coordinates of `mode`."""
        idx = [self.nj, self.nj + 1, self.nj + 2]
        for i, a in enumerate(self.spec.arms):
            if mode[i] == "R":
                idx += [self.joint_offsets[i] + j for j in a.independent_joints]
        for i, a in enumerate(self.spec.arms):
            if mode[i] == "F":
                idx += [self.joint_offsets[i] + j for j in range(a.n_links)]
        return idx

    def to_minimal(self, q, qd, mode: str) -> np.ndarray:
        """Minimal state y = (z, zdot), shape (2 nz,), z as `z_indices`."""
        idx = self.z_indices(mode)
        return np.r_[np.asarray(q)[idx], np.asarray(qd)[idx]]

    def __repr__(self):
        return (f"<coopdyn.System '{self.name}': {self.n_arms} arms, grasps {self.mode()}, "
                f"kernels {self.inputs_hash}>")


def _vec(a, n, name):
    arr = np.asarray(a, dtype=float).reshape(-1)
    if arr.size != n:
        raise StateError(f"argument '{name}': expected {n} values, got shape {np.shape(a)}")
    if not np.all(np.isfinite(arr)):
        raise StateError(f"argument '{name}': contains NaN or Inf: {arr}")
    return arr
