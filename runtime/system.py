"""`System`: an immutable cooperative-manipulation model bound to its compiled kernels.

Coordinates (docs/errata.md): q = (theta_11, theta_12, ..., theta_n1, theta_n2, x, y, phi), shape (2n+3,);
theta_i1 absolute, theta_i2 relative, radians; (x, y, phi) the object's centre-of-mass pose.
Torques tau, shape (2n,), in joint order. The wrench (fx, fy, mz) acts on the object at its centre
of mass, world frame. Grasp forces f, shape (n, 2): the force end-effector i exerts on the object,
world frame, N. Internal forces t, shape (2n-3,): virtual-link tensions, positive pulling apart.
"""
from __future__ import annotations

import math
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

from . import build, geometry, stamp
from .errors import KernelError, SpecError, StateError
from .kernels import bind
from .spec import SystemSpec, load_spec, param_names

DEFAULT_SYSTEM = "three_arm"
_POSITIVE = ("l1", "l2", "m1", "m2", "I1", "I2", "m_obj", "I_obj")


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
        ``"three_arm"``, the seed paper's, the default; ``"two_arm_bar"``).
    generated : path, optional
        An extra folder to search for generated kernels (e.g. the ``--out`` of
        ``coopdyn generate``).

    Returns
    -------
    System
        The immutable model: coordinates ``q`` (2n+3,) = (theta_11, theta_12, ..., x, y, phi)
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


def _mode_of(grasps, default: tuple[str, ...], n: int) -> str:
    if grasps is None:
        grasps = default
    if isinstance(grasps, str):
        grasps = tuple({"R": "rigid", "F": "flexible"}.get(c, c) for c in grasps) if len(grasps) == n \
            and set(grasps) <= {"R", "F"} else (grasps,)
    grasps = tuple(grasps)
    if len(grasps) != n or any(g not in ("rigid", "flexible") for g in grasps):
        raise StateError(f"argument 'grasps': expected {n} entries of 'rigid'/'flexible' (or a string like "
                         f"{'R' * n!r}), got {grasps!r}")
    return "".join("R" if g == "rigid" else "F" for g in grasps)


@dataclass(frozen=True)
class Dynamics:
    """Everything one forward-dynamics evaluation gives (shapes for n arms, nz independent coords)."""
    qdd: np.ndarray        # (2n+3,)
    f: np.ndarray          # (n, 2) grasp forces, end-effector on object
    t: np.ndarray          # (2n-3,) internal forces, tension positive
    K: np.ndarray          # (nz, nz) reduced mass matrix, K zdd = V
    V: np.ndarray          # (nz,)
    energy: float          # J
    power: float           # W, of torques, wrench and grasp dampers


class System:
    """An immutable model: spec, run-time parameters and compiled kernels.

    Create with `coopdyn.load_system(...)`; `with_params` returns a copy with other numeric
    parameters and the same kernels (no regeneration, no recompilation).
    """

    def __init__(self, spec: SystemSpec, *, generated=None, params=None, _shared=None):
        self.spec = spec
        self.name = spec.name
        self.n_arms = n = spec.n_arms
        self.nq = 2 * n + 3
        self.param_names = param_names(n)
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
            elif short in _POSITIVE and v <= 0:
                bad.append(f"{k}: expected a number > 0, got {v}")
            elif short in ("k", "d") and v < 0:
                bad.append(f"{k}: expected a number >= 0, got {v}")
            elif short == "elbow" and v not in (-1.0, 1.0):
                bad.append(f"{k}: expected +1 or -1 (sign of sin theta_i2), got {v}")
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

    def batch_function(self, mode: str, law: str):
        """The SIMD batch loop of a mode and law (`<system>_<mode>_<law>_batch`, compiled with
        build.SIMD_FLAGS on first use) and its lane count (members per SIMD vector)."""
        self._mode_kernels(mode)  # validates the mode
        lib = self._shared.setdefault("batch", {}).get(mode)
        if lib is None:
            files = self._shared["manifest"]["modes"][mode]["batch"]["sources"]
            lib = build.load_library([self._shared["folder"] / f for f in files], build.SIMD_FLAGS)
            self._shared["batch"][mode] = lib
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
        mode = _mode_of(grasps, self.grasps, self.n_arms)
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

    def consistent_state(self, pose, twist=(0.0, 0.0, 0.0)) -> tuple[np.ndarray, np.ndarray]:
        """q, qd (2n+3,) with the object at `pose` (x, y, phi) moving with `twist` (vx, vy, omega),
        every end-effector exactly on its grasp point and moving with it (elbow branches and angle
        ranges of the system file)."""
        pose = np.asarray(pose, dtype=float).reshape(-1)
        twist = np.asarray(twist, dtype=float).reshape(-1)
        if pose.size != 3 or twist.size != 3:
            raise StateError(f"consistent_state: 'pose' and 'twist' need 3 values each, got {pose.size} and "
                             f"{twist.size}")
        P = self.param_dict()
        arms = []
        for i in range(self.n_arms):
            a = f"arm{i + 1}."
            arms.append(((P[a + "base_x"], P[a + "base_y"]), (P[a + "l1"], P[a + "l2"]),
                         (P[a + "grasp_x"], P[a + "grasp_y"]), P[a + "elbow"], self.spec.arms[i].initial_joints))
        try:
            th = geometry.ik_all(arms, pose)
        except ValueError as e:
            raise StateError(str(e)) from None
        q = np.r_[th, pose]
        A = self.constraints(q)[1]
        qd = np.zeros(self.nq)
        qd[2 * self.n_arms:] = twist
        for i in range(self.n_arms):
            Ai = A[2 * i:2 * i + 2]
            Jq = Ai[:, 2 * i:2 * i + 2]
            qd[2 * i:2 * i + 2] = np.linalg.solve(Jq, -Ai[:, 2 * self.n_arms:] @ twist)
        return q, qd

    def check_state(self, q, qd, mode: str, tol: float | None = 1e-6):
        """q, qd as float arrays (2n+3,), refused (StateError, residual per arm) if a rigid grasp
        of `mode` is violated by more than tol (m, m/s)."""
        return self._check_state(q, qd, mode, tol)

    def _check_state(self, q, qd, mode, tol):
        q = _vec(q, self.nq, "q")
        qd = _vec(qd, self.nq, "qd")
        if tol is not None and "R" in mode:
            phi, A, _ = self.constraints(q)
            vel = A @ qd
            bad = []
            for i, m in enumerate(mode):
                if m != "R":
                    continue
                pr = float(np.linalg.norm(phi[2 * i:2 * i + 2]))
                vr = float(np.linalg.norm(vel[2 * i:2 * i + 2]))
                if pr > tol or vr > tol:
                    bad.append(f"arm {i + 1}: position residual {pr:.3e} m, velocity residual {vr:.3e} m/s")
            if bad:
                raise StateError("the state violates the rigid grasp constraints (tolerance "
                                 f"{tol:g}): " + "; ".join(bad) + ". Build states with "
                                 "system.consistent_state(pose, twist) or system.initial_state().")
        return q, qd

    # -- dynamics -------------------------------------------------------------------------------
    def dynamics(self, q, qd, tau=None, wrench=(0.0, 0.0, 0.0), grasps=None, constraint_tol=1e-6) -> Dynamics:
        """Reduced forward dynamics at a full-coordinate state; see `Dynamics` for the fields.

        q, qd: (2n+3,); tau: (2n,) N m (default zeros); wrench: (3,). A state whose rigid grasps are
        violated by more than constraint_tol (m, m/s) is refused; None skips the check.
        """
        mode = self.mode(grasps)
        q, qd = self._check_state(q, qd, mode, constraint_tol)
        tau = np.zeros(2 * self.n_arms) if tau is None else _vec(tau, 2 * self.n_arms, "tau")
        w = _vec(wrench, 3, "wrench")
        qdd, f, t, K, V, E, P = self._mode_kernels(mode)["fd"](q, qd, tau, w, self._p)
        nz = V.size
        return Dynamics(qdd, f.reshape(self.n_arms, 2), t, K.reshape(nz, nz), V, float(E[0]), float(P[0]))

    def forward_dynamics(self, q, qd, tau=None, wrench=(0.0, 0.0, 0.0), grasps=None, constraint_tol=1e-6):
        """Accelerations qdd, shape (2n+3,): independent and recovered dependent ones."""
        return self.dynamics(q, qd, tau, wrench, grasps, constraint_tol).qdd

    def grasp_forces(self, q, qd, tau=None, wrench=(0.0, 0.0, 0.0), grasps=None, constraint_tol=1e-6):
        """Force of each end-effector on the object, world frame, shape (n, 2), N."""
        return self.dynamics(q, qd, tau, wrench, grasps, constraint_tol).f

    def reduced_equations(self, q, qd, tau=None, wrench=(0.0, 0.0, 0.0), grasps=None, constraint_tol=1e-6):
        """K (nz, nz) and V (nz,) of K zdd = V, z = (x, y, phi, joints of the flexible arms)."""
        d = self.dynamics(q, qd, tau, wrench, grasps, constraint_tol)
        return d.K, d.V

    def energy(self, q, qd, grasps=None) -> float:
        """Kinetic + gravitational + grasp-spring energy, J."""
        return self.dynamics(q, qd, None, (0, 0, 0), grasps, None).energy

    def internal_forces(self, q, f) -> np.ndarray:
        """Virtual-link tensions t = E_bar f, shape (2n-3,), N; f is (n, 2) or (2n,)."""
        q = _vec(q, self.nq, "q")
        f = _vec(f, 2 * self.n_arms, "f")
        return self.grasp_map(q[-1])[2] @ f

    # -- primitives -----------------------------------------------------------------------------
    def arm_terms(self, i: int, q, qd=None) -> dict:
        """Arm i (0-based) at q (2n+3,) or its own (2,) joints: ee (2,), J (2,2), Jdq (2,), H (2,2), C (2,)."""
        if not 0 <= i < self.n_arms:
            raise StateError(f"argument 'i': arm index 0..{self.n_arms - 1}, got {i}")
        q = np.asarray(q, dtype=float).reshape(-1)
        qd = np.zeros_like(q) if qd is None else np.asarray(qd, dtype=float).reshape(-1)
        th = q[2 * i:2 * i + 2] if q.size == self.nq else _vec(q, 2, "q")
        thd = qd[2 * i:2 * i + 2] if qd.size == self.nq else _vec(qd, 2, "qd")
        k = self.param_names.index(f"arm{i + 1}.base_x")
        g = self._p[self.param_names.index("gravity_x"):][:2]
        ee, J, Jdq, H, C = self._common("arm")(th, thd, self._p[k:k + 12], g)
        return {"ee": ee, "J": J.reshape(2, 2), "Jdq": Jdq, "H": H.reshape(2, 2), "C": C}

    def constraints(self, q, qd=None):
        """Grasp constraints of every arm as if rigid: phi (2n,), A (2n, 2n+3), Adot qd (2n,)."""
        q = _vec(q, self.nq, "q")
        qd = np.zeros(self.nq) if qd is None else _vec(qd, self.nq, "qd")
        phi, A, Adq = self._common("constraints")(q, qd, self._p)
        return phi, A.reshape(2 * self.n_arms, self.nq), Adq

    def mass_matrix(self, q, qd=None):
        """Unconstrained M (2n+3, 2n+3) and c (2n+3,) with M qdd + c = (tau, wrench) + constraint forces."""
        q = _vec(q, self.nq, "q")
        qd = np.zeros(self.nq) if qd is None else _vec(qd, self.nq, "qd")
        M, c = self._common("mass")(q, qd, self._p)
        return M.reshape(self.nq, self.nq), c

    def grasp_map(self, phi: float):
        """G (3, 2n), E (2n, 2n-3), E_bar (2n-3, 2n), W (2n, 2n) at object orientation phi."""
        n, nl = self.n_arms, len(self.links)
        G, E, Eb, W = self._common("grasp_map")([float(phi)], self._p)
        return G.reshape(3, 2 * n), E.reshape(2 * n, nl), Eb.reshape(nl, 2 * n), W.reshape(2 * n, 2 * n)

    # -- minimal state ----------------------------------------------------------------------------
    def to_minimal(self, q, qd, mode: str) -> np.ndarray:
        """Minimal state y = (z, zdot), z = (x, y, phi, joints of the flexible arms)."""
        n = self.n_arms
        idx = [2 * n, 2 * n + 1, 2 * n + 2] + [j for i, m in enumerate(mode) if m == "F"
                                               for j in (2 * i, 2 * i + 1)]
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
