"""`System`: an immutable cooperative-manipulation model bound to its compiled kernels, the part
every model family shares (the `coopdyn.model.interface.Model` protocol, less what only a
family knows: the planar family's is `coopdyn.model.planar.system.PlanarSystem`).

What is shared: parameters by name (`with_params`), the generated kernels of each grasp mode and
their compile cache, contact-pair variants (`with_contacts`), grasp modes, state checks, the
forward dynamics and grasp wrenches from the kernels, energy, the stacked-wrench layout and the
minimal state. Sizes come from the family's `Layout` (``system.layout``): q (nq,) = (joints,
object pose), torques tau (nj,), the wrench on the object (wrench_size,), grasp wrenches
(n_arms, wrench_size), internal forces (n_internal,).
"""
from __future__ import annotations

import importlib
import inspect
import math
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

from . import build, stamp
from ..core.errors import KernelError, SpecError, StateError
from .kernels import bind
from .interface import Layout
from .spec import load_spec

DEFAULT_SYSTEM = "three_arm"
# spec class -> the System subclass of its family (System.register_family); kept across a reload
_FAMILIES: dict = globals().get("_FAMILIES", {})
_MIXED: dict = globals().get("_MIXED", {})  # (a user's System subclass, family) -> their combined class
# family name -> the module that registers its System class when imported (System.register_family_module)
_FAMILY_MODULES: dict = globals().get("_FAMILY_MODULES", {})
_NO_WRENCH = (0.0, 0.0, 0.0)  # the default wrench (identity-checked by the fast paths)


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
        The immutable model (a `PlanarSystem` or a `SpatialSystem`, by the file's family):
        coordinates ``q`` (nq,) = (joints, the object's pose: planar x, y, phi; spatial x, y, z,
        qw, qx, qy, qz) [rad, m], parameters by name, kernels compiled on first use.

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
            raise StateError(f"argument 'grasps': arm {i + 1} has {getattr(a, 'n_links', None) or a.n_joints} joints and a {a.grasp.kind} grasp "
                             f"({a.grasp.n_constraints} constraint equations): it cannot be rigid (over-"
                             f"constrained); give 'F' for it")
    return mode


@dataclass(frozen=True)
class Dynamics:
    """Everything one forward-dynamics evaluation gives (returned by ``System.dynamics``).

    Shapes are for ``n_arms`` arms and ``nz`` independent coordinates z = (the object's pose,
    independent joints of the rigid arms, joints of the flexible arms) of the grasp mode
    (``System.z_indices``); the sizes of the family are in ``System.layout`` (planar: a pose of
    3, wrenches of 3, forces of 2, 2n-3 + n_weld internal forces).

    Attributes
    ----------
    qdd : ndarray, shape (nv,)
        Accelerations: joints, then the object (planar: theta_11, ..., x, y, phi), independent
        and recovered dependent ones, rad/s^2 and m/s^2.
    f : ndarray, shape (n_arms, force_size)
        Grasp forces: the force each end-effector exerts on the object, world frame, N.
    t : ndarray, shape (n_internal,)
        Internal forces: the virtual-link tensions (N, positive pulling apart), then the
        internal moments at weld grasps (N m).
    K : ndarray, shape (nz, nz)
        Reduced mass matrix of K zdd = V.
    V : ndarray, shape (nz,)
        Right-hand side of K zdd = V.
    energy : float
        Kinetic (rotors included) + gravitational + grasp-spring energy, J.
    power : float
        Power of the torques, the wrench, the grasp dampers and the joint dampers, W.
    wrench : ndarray, shape (n_arms, wrench_size)
        Grasp wrenches: the force (N) and moment (N m, 0 for a point grasp) each end-effector
        exerts on the object, world frame.
    """
    qdd: np.ndarray        # (nv,)
    f: np.ndarray          # (n, force_size) grasp forces, end-effector on object, N
    t: np.ndarray          # (n_internal,) internal forces: tensions (N), then weld moments (N m)
    K: np.ndarray          # (nz, nz) reduced mass matrix, K zdd = V
    V: np.ndarray          # (nz,)
    energy: float          # J
    power: float           # W, of torques, wrench, grasp dampers and joint dampers
    wrench: np.ndarray = None  # (n, wrench_size) grasp wrenches: force (N) and moment (N m) on the object


class System:
    """An immutable model: spec, run-time parameters and compiled kernels.

    Create with ``coopdyn.load_system(...)``; ``with_params`` returns a copy with other numeric
    parameters and the same kernels (no regeneration, no recompilation). ``System(spec)`` gives
    the class of the spec's family (a planar spec: `coopdyn.model.planar.system.PlanarSystem`,
    whose docstring gives its coordinates). Sizes are in ``layout``: q (nq,) = (joints, the
    object's pose), torques tau (nj,), N m; grasp forces and wrenches are what each end-effector
    exerts on the object, world frame.

    Parameters
    ----------
    spec : SystemSpec
        The validated system file (``coopdyn.load_spec``) of a registered family.
    generated : path, optional
        An extra folder to search for generated kernels.
    params : array_like, shape (len(param_names),), optional
        Run-time parameter vector (default: the system file's values).

    Raises
    ------
    KernelError
        No generated kernels for this structure, or they were generated by another coopdyn
        version (the message says how to regenerate them).
    """

    def __new__(cls, spec=None, *args, **kw):
        family = cls if cls.layout_of.__func__ is not System.layout_of.__func__ else None
        if family is None:  # System itself, or a user's subclass of it: the spec's family decides
            fam = None
            if type(spec) not in _FAMILIES and hasattr(spec, "structure"):
                fam = spec.structure().get("family")
                if fam in _FAMILY_MODULES:  # a family registered by name: its module registers its class
                    importlib.import_module(_FAMILY_MODULES[fam])
            try:
                family = _FAMILIES[type(spec)]
            except KeyError:
                if fam:
                    raise KernelError(f"{getattr(spec, 'source', spec)}: a {fam} system; this version reads and "
                                      f"checks its file (coopdyn.load_spec) but has no {fam} model to simulate it "
                                      f"yet") from None
                raise TypeError(f"System: no model family takes a {type(spec).__name__} (known: "
                                f"{', '.join(c.__name__ for c in _FAMILIES) or 'none'}); load "
                                f"systems with coopdyn.load_system(file)") from None
            if cls is not System:  # class My(coopdyn.System): My(spec) is My on the family's class
                key = (cls, family)
                if key not in _MIXED:
                    _MIXED[key] = type(cls.__name__, (cls, family), {"__module__": cls.__module__,
                                                                     "__qualname__": cls.__qualname__})
                family = _MIXED[key]
        if not issubclass(family, System):  # this module was reloaded, the family's was not
            raise TypeError(f"System: the {family.__name__} registered for {type(spec).__name__} subclasses an "
                            f"older System (was coopdyn.model.system reloaded?); reload {family.__module__} too")
        return super().__new__(family)

    @staticmethod
    def register_family(spec_class, system_class) -> None:
        """Make ``System(spec)`` of a `spec_class` build a `system_class` (a family's subclass)."""
        _FAMILIES[spec_class] = system_class

    # Whether the family's kernels include the controlled loops (laws, tasks, contacts, batches,
    # the stepper) that runs, rollouts, sweeps, sensitivities, tuning, linearisation and the
    # environments are built on; a family without them says so through `require_control`.
    HAS_CONTROL = True

    def require_control(self, tool: str) -> None:
        """Refuse `tool` (e.g. ``"coopdyn.run"``) on a family whose kernels have no controlled loops.

        Raises
        ------
        KernelError
            Naming the tool, the system and what runs it instead.
        """
        if not self.HAS_CONTROL:
            raise KernelError(f"{tool}: system '{self.name}' is a {self.layout.family} system, and this version "
                              f"has no controlled loops (laws, tasks, contacts, batches, the stepper) for "
                              f"{self.layout.family} systems yet; coopdyn.simulate runs it (joint PD or a "
                              f"torques callback)")

    @staticmethod
    def register_family_module(family: str, module: str) -> None:
        """Import `module` (which calls `register_family`) when a spec of `family` (its
        ``structure()["family"]``) first asks for a System: a family costs nothing at import."""
        _FAMILY_MODULES[family] = module

    # -- what a family provides ---------------------------------------------------------------
    @classmethod
    def layout_of(cls, spec) -> Layout:
        """The family's coordinate and wrench sizes of `spec` (`coopdyn.model.interface.Layout`)."""
        raise NotImplementedError(f"{cls.__name__} does not say its layout")

    @classmethod
    def param_names_of(cls, spec) -> tuple:
        """The run-time parameter names of `spec`, in the kernels' order."""
        raise NotImplementedError(f"{cls.__name__} does not name its parameters")

    @staticmethod
    def param_problem(name: str, value: float) -> str | None:
        """Why `value` is refused for the parameter `name` (e.g. ``"expected a number > 0"``), or None."""
        return None

    def _grasp_map_input(self, q) -> list:
        """The grasp_map kernel's first input taken from q (the object's orientation)."""
        raise NotImplementedError(f"{type(self).__name__} has no grasp map")

    def __init__(self, spec, *, generated=None, params=None, _shared=None, _n_pairs=None):
        self.spec = spec
        self.name = spec.name
        self.layout = layout = self.layout_of(spec)
        self.n_arms = spec.n_arms
        self.nj = layout.nj
        self.nq = layout.nq
        self.nv = layout.nv
        self.nw = layout.nw
        self.joint_offsets = spec.joint_offsets
        # where each stacked wrench component goes in the (n_arms, wrench_size) rows: (arm, component, index)
        pairs = [(i, c) for i, nc in enumerate(layout.grasp_rows) for c in range(nc)]
        self._wrench_map = (np.array([i for i, _ in pairs]), np.array([c for _, c in pairs]),
                            np.arange(len(pairs)))
        self.param_names = self.param_names_of(spec)
        p = spec.param_vector() if params is None else np.asarray(params, dtype=float).copy()
        p.setflags(write=False)
        self._p = p
        if _shared is None:
            folder, man = build.find_manifest(spec.structure_hash(), spec.name, generated, _n_pairs)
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
        self.links = getattr(spec, "links", ())
        self.torque_limits = spec.torque_limits()
        self._fast_modes = {}

    # -- parameters -------------------------------------------------------------------------
    @property
    def params(self) -> np.ndarray:
        """Run-time parameter vector, shape (len(param_names),), read-only.

        Returns
        -------
        ndarray, shape (len(param_names),)
            The values in the order of ``param_names`` (SI units: m, kg, kg m^2, N/m, N s/m, ...);
            the array is not writeable: change parameters with ``with_params``.
        """
        return self._p

    def param_dict(self) -> dict[str, float]:
        """Run-time parameters by name.

        Returns
        -------
        dict of str to float
            ``{name: value}`` in the order of ``param_names`` (e.g. ``"arm1.l1"``, m;
            ``"m_obj"``, kg), a fresh copy.
        """
        return dict(zip(self.param_names, map(float, self._p)))

    def with_params(self, values: dict | None = None, **kw) -> "System":
        """A copy with some parameters changed, e.g. ``with_params({"arm1.m1": 12.0}, m_obj=4.0)``.

        The copy shares the compiled kernels (no regeneration, no recompilation).

        Parameters
        ----------
        values : dict of str to float, optional
            New values by parameter name (``param_names``; SI units).
        **kw : float
            More new values by name (for names that are Python identifiers, e.g. ``m_obj``).

        Returns
        -------
        System
            A new system with those parameters; this one is unchanged.

        Raises
        ------
        StateError
            An unknown name (the known ones are listed), a value that is not a finite number, a
            length, mass or inertia <= 0, a stiffness, damping, joint damping or rotor inertia < 0,
            or an ``elbow`` other than +1 or -1; every problem is listed.
        """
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
            if not math.isfinite(v):
                bad.append(f"{k}: expected a finite number, got {v}")
            elif (why := self.param_problem(k, v)) is not None:
                bad.append(f"{k}: {why}, got {v}")
            p[idx[k]] = v
        if bad:
            raise StateError("with_params: " + "; ".join(bad))
        return type(self)(self.spec, params=p, _shared=self._shared)

    @property
    def n_pairs(self):
        """Contact pairs of these kernels: None for the single legacy wall, else the number of
        wall/object-point pairs with friction (`with_contacts`)."""
        return self.manifest.get("n_pairs")

    def with_contacts(self, n_pairs) -> "System":
        """This system (same parameters) with kernels for `n_pairs` wall/object-point contact pairs
        with Coulomb friction (docs/contacts.md); None: the single legacy wall (this system).

        The kernels are generated on first use into the compile cache (needs
        ``pip install coopdyn[derive]``) and shared by every System of this structure.

        Parameters
        ----------
        n_pairs : int or None
            Number of (wall, contact point) pairs, >= 1.

        Returns
        -------
        System

        Raises
        ------
        KernelError
            The kernels are not generated yet and coopdyn_derive is not installed, or they fail to build.
        """
        if n_pairs == self.n_pairs:
            return self
        self.require_control("with_contacts")
        if n_pairs is None:
            base = self._shared.get("base")
            return type(self)(self.spec, params=self._p, _shared=base) if base else type(self)(self.spec, params=self._p)
        n_pairs = int(n_pairs)
        if n_pairs < 1:
            raise StateError(f"with_contacts: expected a number of contact pairs >= 1, got {n_pairs}")
        variants = self._shared.setdefault("variants", {}) if self.n_pairs is None else None
        if variants is not None and n_pairs in variants:
            return type(self)(self.spec, params=self._p, _shared=variants[n_pairs])
        base_hash = self.manifest.get("base_inputs_hash", self.inputs_hash)
        root = build.cache_dir() / "generated"
        root.mkdir(parents=True, exist_ok=True)
        import fcntl
        with open(root / f".{self.name}_contacts{n_pairs}.lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)  # one process generates, the others wait and load it
            try:
                other = type(self)(self.spec, params=self._p, _n_pairs=n_pairs)
                fresh = other.manifest.get("base_inputs_hash") == base_hash
            except KernelError:
                other, fresh = None, False
            if not fresh:  # missing, or generated for other kernels (another coopdyn): (re)generate
                try:
                    from coopdyn_derive import emit
                except ImportError as e:
                    raise KernelError(f"{n_pairs} contact pairs need kernels generated for them: pip install "
                                      f"'coopdyn[derive]' ({e})") from None
                emit.generate(self.spec, root, n_pairs)
                other = type(self)(self.spec, params=self._p, _n_pairs=n_pairs)
        if variants is not None:
            variants[n_pairs] = other._shared
            other._shared["base"] = self._shared
        return other

    # -- kernels ------------------------------------------------------------------------------
    def _common(self, name):
        return self._shared["common"][f"{self._kname}_{name}"]

    def kernels(self, mode: str) -> dict:
        """The bound kernels of one grasp mode, compiled on first use.

        Parameters
        ----------
        mode : str
            Mode string, one letter per arm (``"R"`` rigid, ``"F"`` flexible), e.g. ``"RRR"``.

        Returns
        -------
        dict
            Kernel name to bound kernel: among them fd, rhs, step, state, outputs (see the manifest
            for their arguments), and ``"_lib"``, the loaded library.

        Raises
        ------
        KernelError
            The mode was not generated for this system (the generated ones are listed), or its
            library fails to build.
        """
        return self._mode_kernels(mode)

    def c_function(self, mode: str, suffix: str):
        """A raw C function of a mode's library, e.g. ``c_function("RRR", "simulate")``.

        Parameters
        ----------
        mode : str
            Mode string, one letter per arm (``"R"`` rigid, ``"F"`` flexible).
        suffix : str
            The function's name after ``<system>_<mode>_``.

        Returns
        -------
        ctypes function
            ``<system>_<mode>_<suffix>`` of the mode's loaded library (no argument types set).

        Raises
        ------
        KernelError
            The mode was not generated for this system, or its library fails to build.
        AttributeError
            The library has no such function.
        """
        return getattr(self._mode_kernels(mode)["_lib"], f"{self._kname}_{mode}_{suffix}")

    def batch_library(self, mode: str):
        """The loaded SIMD library of a mode (its batch loops and the lane stepper).

        Compiled with ``build.SIMD_FLAGS`` on first use.

        Parameters
        ----------
        mode : str
            Mode string, one letter per arm (``"R"`` rigid, ``"F"`` flexible).

        Returns
        -------
        ctypes.CDLL
            The loaded library.

        Raises
        ------
        KernelError
            The mode was not generated for this system, or the library fails to build.
        """
        self._mode_kernels(mode)  # validates the mode
        lib = self._shared.setdefault("batch", {}).get(mode)
        if lib is None:
            files = self._shared["manifest"]["modes"][mode]["batch"]["sources"]
            lib = build.load_library([self._shared["folder"] / f for f in files], build.SIMD_FLAGS)
            self._shared["batch"][mode] = lib
        return lib

    def batch_loop(self, mode: str):
        """The SIMD batch loop of a mode (any law: it takes the law's lane kernel), and its lane count.

        The loop is ``<system>_<mode>_law_batch``, compiled with ``build.SIMD_FLAGS`` on first use
        and bound with the argument types of the manifest (`coopdyn.loops.Loop`).

        Parameters
        ----------
        mode : str
            Mode string, one letter per arm (``"R"`` rigid, ``"F"`` flexible).

        Returns
        -------
        loop : coopdyn.loops.Loop
            The batch loop, called by argument name.
        lanes : int
            Members per SIMD vector.

        Raises
        ------
        KernelError
            The mode was not generated for this system, it has no control loop (an arm cannot hold
            its grasp rigidly), or the library fails to build.
        """
        from .loops import Loop
        cache = self._shared.setdefault("batch_loops", {})
        if mode not in cache:
            lib = self.batch_library(mode)
            desc = self._shared["manifest"]["modes"][mode]["batch"]
            if not desc:
                raise KernelError(f"system '{self.name}' has no compiled control loop (grasps {mode})")
            cache[mode] = (Loop(lib, desc), int(getattr(lib, desc["lanes"])()))
        return cache[mode]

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
        """Compile the kernels of some grasp modes now, in parallel.

        Parameters
        ----------
        modes : "all" or sequence of str
            ``"all"`` (every generated mode) or a list of mode strings like ``"RFR"``.
        threads : int
            Number of compiler processes run at once.
        batch : bool
            Also compile the modes' SIMD batch loops (``coopdyn.rollout``).

        Returns
        -------
        System
            This system (its kernels now loaded), for chaining.

        Raises
        ------
        KernelError
            No C compiler, or a compilation fails (the compiler's message is included).
        """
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
                self.batch_loop(m)
        for m in modes:
            self._mode_kernels(m)
        return self

    def mode(self, grasps=None) -> str:
        """Mode string (one letter per arm, R rigid / F flexible) of a ``grasps`` argument.

        Parameters
        ----------
        grasps : str or sequence of str, optional
            ``"rigid"``/``"flexible"`` per arm, a mode string like ``"RFR"``, or one of
            ``"rigid"``/``"flexible"`` for a single-arm system (default: the system file's grasps).

        Returns
        -------
        str
            n_arms letters, e.g. ``"RRR"``.

        Raises
        ------
        StateError
            Not one valid entry per arm; a rigid arm that cannot be rigid (over-constrained: a weld
            on a 2-link arm); or a flexible arm whose grasp stiffness is not set (k <= 0).
        """
        mode = _mode_of(grasps, self.grasps, self.n_arms, self.spec.arms)
        for i, m in enumerate(mode):
            if m == "F" and self._p[self.param_names.index(f"arm{i + 1}.k")] <= 0:
                raise StateError(f"arm {i + 1} is flexible but its grasp stiffness is not set: give "
                                 f"arms[{i}].grasp.stiffness in {self.spec.source} or with_params("
                                 f"{{'arm{i + 1}.k': ...}})")
            if m == "F" and self.spec.arms[i].grasp.kind == "weld" and \
                    self._p[self.param_names.index(f"arm{i + 1}.k_rot")] <= 0:
                raise StateError(f"arm {i + 1} is a flexible weld but its rotational stiffness is not set: "
                                 f"give arms[{i}].grasp.rot_stiffness in {self.spec.source} or "
                                 f"with_params({{'arm{i + 1}.k_rot': ...}})")
        return mode

    def check_state(self, q, qd, mode: str, tol: float | None = 1e-6):
        """Convert q, qd to float arrays and refuse a state off the rigid grasps of ``mode``.

        Parameters
        ----------
        q, qd : array_like, shapes (nq,) and (nv,)
            Full coordinates and rates (rad, m; rad/s, m/s).
        mode : str
            Mode string, one letter per arm (``"R"`` rigid, ``"F"`` flexible); only the rigid
            arms' grasps are checked.
        tol : float or None
            Largest allowed residual: m and m/s (rad and rad/s for a weld's angle). None skips the
            grasp check (sizes and finiteness are still checked).

        Returns
        -------
        q, qd : ndarray, shape (nq,)
            Float arrays.

        Raises
        ------
        StateError
            Wrong sizes, NaN or Inf, or a rigid grasp violated by more than ``tol`` (the position
            and velocity residual of every such arm is listed).
        """
        return self._check_state(q, qd, mode, tol)

    def _check_state(self, q, qd, mode, tol):
        q = _vec(q, self.nq, "q")
        qd = _vec(qd, self.nv, "qd")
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
                    u = " (m or rad)" if nc > self.layout.force_size else ""
                    bad.append(f"arm {i + 1}: position residual {pr:.3e} m, velocity residual {vr:.3e} m/s{u}")
            if bad:
                raise StateError("the state violates the rigid grasp constraints (tolerance "
                                 f"{tol:g}): " + "; ".join(bad) + ". Build states with "
                                 "system.consistent_state(pose, twist) or system.initial_state().")
        return q, qd

    # -- dynamics -------------------------------------------------------------------------------
    def wrench_rows(self, f) -> np.ndarray:
        """The stacked grasp wrench of the kernels as one row per arm.

        Parameters
        ----------
        f : array_like, shape (..., nw)
            The stacked wrench: ``layout.grasp_rows`` components per arm in arm order (planar 2
            per point grasp, 3 per weld; spatial 3 and 6); N and N m. Leading dimensions (e.g.
            time) are kept.

        Returns
        -------
        ndarray, shape (..., n_arms, wrench_size)
            Force (N) and moment (N m) per arm, moment 0 for a point grasp.
        """
        f = np.asarray(f, dtype=float)
        out = np.zeros(f.shape[:-1] + (self.n_arms, self.layout.wrench_size))
        rows, cols, src = self._wrench_map
        out[..., rows, cols] = f[..., src]
        return out

    def stack_wrenches(self, w) -> np.ndarray:
        """The inverse of `wrench_rows`: (..., n_arms, wrench_size) -> the stacked (..., nw)."""
        rows, cols, _ = self._wrench_map
        return np.asarray(w, dtype=float)[..., rows, cols]

    def _fast_fd(self, q, qd, tau, wrench, grasps):
        """The fd kernel's Fixed call with its outputs filled, for float64-convertible ndarrays of
        the exact shapes (q, qd (nq,), tau None or (NT,), wrench the default or (wrench_size,)); None if the
        inputs need the checked path. No validation: NaN in gives NaN out."""
        if type(q) is not np.ndarray or type(qd) is not np.ndarray or q.shape != (self.nq,) or qd.shape != (self.nv,):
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
        elif type(wrench) is np.ndarray and wrench.shape == (self.layout.wrench_size,):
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
        q, qd : array_like, shapes (nq,) and (nv,)
            Full coordinates and rates: joints of every arm, then the object's pose (planar x, y,
            phi; spatial x, y, z and a unit quaternion) and twist; rad, m; rad/s, m/s.
        tau : array_like, shape (n_joints,), optional
            Joint torques, N m (default zeros).
        wrench : array_like, shape (wrench_size,)
            External wrench on the object at its centre of mass, world frame, N and N m (planar
            (fx, fy, mz), spatial (fx, fy, fz, mx, my, mz)).
        grasps : str or sequence, optional
            ``"rigid"``/``"flexible"`` per arm or a mode string like ``"RFR"`` (default: the file's).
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
            qdd (nv,), f (n_arms, force_size), t (n_internal,), K (nz, nz), V (nz,), energy (J),
            power (W), wrench (n_arms, wrench_size); see ``Dynamics`` (planar sizes: force 2,
            wrench 3).

        Raises
        ------
        StateError
            Wrong sizes, non-finite values, a state off the rigid grasps, or an invalid ``grasps``
            (checked path).
        KernelError
            The grasp mode was not generated for this system.

        Notes
        -----
        Cost (medians of one ``make bench`` run on the 2-core reference machine, three_arm RRR,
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
            ws = self.layout.wrench_size
            w = np.zeros(ws) if wrench is _NO_WRENCH else _vec(wrench, ws, "wrench")
            qdd, f, t, K, V, E, P = self._mode_kernels(mode)["fd"](q, qd, tau, w, self._p)
        nz = V.size
        wr = self.wrench_rows(f)
        fs = self.layout.force_size
        return Dynamics(qdd, wr[:, :fs].copy(), t, K.reshape(nz, nz), V, float(E[0]), float(P[0]), wr)

    def forward_dynamics(self, q, qd, tau=None, wrench=_NO_WRENCH, grasps=None, constraint_tol=1e-6, *,
                         check: bool = True, out=None):
        """Accelerations qdd, shape (nq,): independent and recovered dependent ones.

        Parameters
        ----------
        q, qd : array_like, shapes (nq,) and (nv,)
            Full coordinates and rates (rad, m; rad/s, m/s).
        tau : array_like, shape (n_joints,), optional
            Joint torques, N m (default zeros).
        wrench : array_like, shape (wrench_size,)
            External wrench on the object at its centre of mass, world frame, N and N m (planar
            (fx, fy, mz), spatial (fx, fy, fz, mx, my, mz)).
        grasps : str or sequence, optional
            ``"rigid"``/``"flexible"`` per arm or a mode string like ``"RFR"`` (default: the file's).
        constraint_tol : float or None
            As ``dynamics``: the rigid-grasp tolerance (m, m/s); None skips the check.
        check : bool
            As ``dynamics``: False takes the fast path for ndarray inputs of the exact shapes (no
            conversion, no checks; NaN in, NaN out).
        out : ndarray, shape (nq,), optional
            A float64 array to write qdd into (and return).

        Returns
        -------
        ndarray, shape (nq,)
            qdd (qd's layout), rad/s^2 for the joints, m/s^2 and rad/s^2 for the object; ``out`` if
            given.

        Raises
        ------
        StateError
            Wrong sizes, non-finite values, a state off the rigid grasps, or an invalid ``grasps``
            (checked path).
        KernelError
            The grasp mode was not generated for this system.

        Notes
        -----
        Cost: checked path about 60 us; ``check=False`` with ndarray inputs of the exact shapes
        about 3 us (``make bench``: test_forward_dynamics_paths), the same numbers.

        Examples
        --------
        >>> import coopdyn
        >>> import numpy as np
        >>> system = coopdyn.load_system()
        >>> q0, qd0 = system.initial_state()
        >>> tau = np.ones(system.nj)                # 1 N m at each of the 6 joints
        >>> qdd = system.forward_dynamics(q0, qd0, tau=tau)
        >>> qdd.round(3).tolist()
        [0.059, 0.057, 0.043, 0.272, -0.087, 0.279, -0.068, -0.126, -0.578]
        >>> fast = system.forward_dynamics(q0, qd0, tau=tau, check=False)   # the fast path
        >>> bool(np.array_equal(fast, qdd))
        True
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
        """Force of each end-effector on the object, world frame, shape (n_arms, force_size), N.

        Parameters
        ----------
        q, qd : array_like, shapes (nq,) and (nv,)
            Full coordinates and rates (rad, m; rad/s, m/s).
        tau : array_like, shape (n_joints,), optional
            Joint torques, N m (default zeros).
        wrench : array_like, shape (wrench_size,)
            External wrench on the object at its centre of mass, world frame, N and N m (planar
            (fx, fy, mz), spatial (fx, fy, fz, mx, my, mz)).
        grasps : str or sequence, optional
            ``"rigid"``/``"flexible"`` per arm or a mode string like ``"RFR"`` (default: the file's).
        constraint_tol : float or None
            As ``dynamics``: the rigid-grasp tolerance (m, m/s); None skips the check.
        check : bool
            As ``dynamics``; ``check=False``: the fast path, about 3 us.

        Returns
        -------
        ndarray, shape (n_arms, force_size)
            The force per arm, N (planar (fx, fy), spatial (fx, fy, fz); a weld's moment is left
            out: see ``grasp_wrenches``).

        Raises
        ------
        StateError
            Wrong sizes, non-finite values, a state off the rigid grasps, or an invalid ``grasps``
            (checked path).
        KernelError
            The grasp mode was not generated for this system.
        """
        if not check and (fx := self._fast_fd(q, qd, tau, wrench, grasps)) is not None:
            fs = self.layout.force_size
            if self.nw == fs * self.n_arms:
                return fx.outs[1].reshape(self.n_arms, fs).copy()
            return self.wrench_rows(fx.outs[1])[:, :fs].copy()
        return self.dynamics(q, qd, tau, wrench, grasps, constraint_tol).f

    def grasp_wrenches(self, q, qd, tau=None, wrench=_NO_WRENCH, grasps=None, constraint_tol=1e-6):
        """Wrench of each end-effector on the object, shape (n_arms, wrench_size).

        Parameters
        ----------
        q, qd : array_like, shapes (nq,) and (nv,)
            Full coordinates and rates (rad, m; rad/s, m/s).
        tau : array_like, shape (n_joints,), optional
            Joint torques, N m (default zeros).
        wrench : array_like, shape (wrench_size,)
            External wrench on the object at its centre of mass, world frame, N and N m (planar
            (fx, fy, mz), spatial (fx, fy, fz, mx, my, mz)).
        grasps : str or sequence, optional
            ``"rigid"``/``"flexible"`` per arm or a mode string like ``"RFR"`` (default: the file's).
        constraint_tol : float or None
            As ``dynamics``: the rigid-grasp tolerance (m, m/s); None skips the check.

        Returns
        -------
        ndarray, shape (n_arms, wrench_size)
            Per arm the force in N, world frame, then the moment in N m (about the grasp point;
            0 for a point grasp): planar (fx, fy, mz), spatial (fx, fy, fz, mx, my, mz).

        Raises
        ------
        StateError
            Wrong sizes, non-finite values, a state off the rigid grasps, or an invalid ``grasps``.
        KernelError
            The grasp mode was not generated for this system.

        Examples
        --------
        >>> import coopdyn
        >>> system = coopdyn.load_system()
        >>> q0, qd0 = system.initial_state()
        >>> w = system.grasp_wrenches(q0, qd0, wrench=(0.0, -9.81, 0.0))   # 9.81 N along -y on the object
        >>> w.round(2).tolist()                     # three point grasps: moments 0
        [[0.74, 1.79, 0.0], [-2.69, 2.28, 0.0], [2.39, 4.03, 0.0]]
        >>> system.internal_forces(q0, w).round(2).tolist()   # tensions of links 1-2, 1-3, 2-3, N
        [-2.53, 2.34, -0.3]
        """
        return self.dynamics(q, qd, tau, wrench, grasps, constraint_tol).wrench

    def reduced_equations(self, q, qd, tau=None, wrench=_NO_WRENCH, grasps=None, constraint_tol=1e-6):
        """The reduced equations K zdd = V of the independent coordinates z.

        z = (x, y, phi, independent joints of the rigid arms, joints of the flexible arms), in the
        order of ``z_indices``.

        Parameters
        ----------
        q, qd : array_like, shapes (nq,) and (nv,)
            Full coordinates and rates (rad, m; rad/s, m/s).
        tau : array_like, shape (n_joints,), optional
            Joint torques, N m (default zeros).
        wrench : array_like, shape (wrench_size,)
            External wrench on the object at its centre of mass, world frame, N and N m (planar
            (fx, fy, mz), spatial (fx, fy, fz, mx, my, mz)).
        grasps : str or sequence, optional
            ``"rigid"``/``"flexible"`` per arm or a mode string like ``"RFR"`` (default: the file's).
        constraint_tol : float or None
            As ``dynamics``: the rigid-grasp tolerance (m, m/s); None skips the check.

        Returns
        -------
        K : ndarray, shape (nz, nz)
            Reduced mass matrix.
        V : ndarray, shape (nz,)
            Right-hand side.

        Raises
        ------
        StateError
            Wrong sizes, non-finite values, a state off the rigid grasps, or an invalid ``grasps``.
        KernelError
            The grasp mode was not generated for this system.
        """
        d = self.dynamics(q, qd, tau, wrench, grasps, constraint_tol)
        return d.K, d.V

    def energy(self, q, qd, grasps=None) -> float:
        """Kinetic (rotors included) + gravitational + grasp-spring energy, J.

        Parameters
        ----------
        q, qd : array_like, shapes (nq,) and (nv,)
            Full coordinates and rates (rad, m; rad/s, m/s); the grasp constraints are not checked.
        grasps : str or sequence, optional
            ``"rigid"``/``"flexible"`` per arm or a mode string like ``"RFR"`` (default: the file's).

        Returns
        -------
        float
            The energy, J.

        Raises
        ------
        StateError
            Wrong sizes, non-finite values or an invalid ``grasps``.
        KernelError
            The grasp mode was not generated for this system.
        """
        return self.dynamics(q, qd, None, _NO_WRENCH, grasps, None).energy

    def power(self, q, qd, tau=None, wrench=_NO_WRENCH, grasps=None) -> float:
        """Power of the torques, the external wrench, the grasp dampers and the joint dampers, W.

        In a run it is the rate of change of ``energy``: the two are checked against each other.

        Parameters
        ----------
        q : array_like, shape (nq,)
            Full coordinates (rad, m); the grasp constraints are not checked.
        qd : array_like, shape (nv,)
            Full rates (rad/s, m/s).
        tau : array_like, shape (n_joints,), optional
            Joint torques, N m (default zeros).
        wrench : array_like, shape (wrench_size,)
            External wrench on the object at its centre of mass, world frame (default zeros).
        grasps : str or sequence, optional
            ``"rigid"``/``"flexible"`` per arm or a mode string (default: the file's).

        Returns
        -------
        float
            The power, W.

        Raises
        ------
        StateError
            Wrong sizes, non-finite values or an invalid ``grasps``.
        KernelError
            The grasp mode was not generated for this system.
        """
        return self.dynamics(q, qd, tau, wrench, grasps, None).power

    def internal_forces(self, q, f, *, check: bool = True) -> np.ndarray:
        """Internal forces t = E_bar w, shape (n_internal,) (planar 2n-3 + n_weld).

        The virtual-link tensions (N, positive pulling apart, in the order of ``links``), then one
        internal moment per weld (N m).

        Parameters
        ----------
        q : array_like, shape (nq,)
            Full coordinates (only the object's orientation is used), rad and m.
        f : array_like
            The grasp wrenches (n_arms, wrench_size), the stacked wrench (nw,) (``layout.grasp_rows``
            components per arm), or, for point grasps only, the forces (n_arms, force_size) /
            (force_size n_arms,); what the
            end-effectors exert on the object, N and N m.
        check : bool
            False with ndarrays q (nq,) and the stacked f (nw values) takes the fast path (no
            conversion or finiteness check: one ctypes call and a small matrix product); other
            inputs go the checked way.

        Returns
        -------
        ndarray, shape (2 n_arms - 3 + n_weld,)
            Tensions (N), then weld moments (N m).

        Raises
        ------
        StateError
            Wrong sizes or non-finite values; forces (n_arms, force_size) given for a system with weld
            grasps (checked path).

        Notes
        -----
        Cost: fast path about 3 us, checked path about 19 us (measured once with timeit on
        three_arm); the same numbers.
        """
        if not check and type(q) is np.ndarray and type(f) is np.ndarray and q.shape == (self.nq,) \
                and f.size == self.nw:
            fx = self._common("grasp_map").fixed()
            fx.ins[0][:] = self._grasp_map_input(q)
            fx.ins[1][:] = self._p
            fx.call()
            return fx.outs[2].reshape(self.layout.n_internal, self.nw) @ f.reshape(-1)
        q = _vec(q, self.nq, "q")
        arr = np.asarray(f, dtype=float)
        ws, fs = self.layout.wrench_size, self.layout.force_size
        if arr.shape == (self.n_arms, ws):
            arr = self.stack_wrenches(arr)
        elif arr.size == fs * self.n_arms and self.nw != fs * self.n_arms:
            raise StateError(f"argument 'f': this system has weld grasps: give the wrenches, shape ({self.n_arms}, {ws}) "
                             f"or ({self.nw},), got shape {arr.shape}")
        f = _vec(arr, self.nw, "f")
        nw, ni = self.nw, self.layout.n_internal
        Eb = self._common("grasp_map")(self._grasp_map_input(q), self._p)[2]
        return Eb.reshape(ni, nw) @ f

    def constraints(self, q, qd=None):
        """Grasp constraints of every arm as if rigid.

        ``layout.grasp_rows`` rows per arm, in arm order: the tip minus the grasp point (m), and for
        a weld the orientation gap (rad): planar 2 rows per point grasp and 3 per weld (the angle
        gap), spatial 3 and 6 (log(R_tip R_grasp^T)).

        Parameters
        ----------
        q : array_like, shape (nq,)
            Full coordinates, rad and m.
        qd : array_like, shape (nv,), optional
            Full rates, rad/s and m/s (default zeros).

        Returns
        -------
        phi : ndarray, shape (nw,)
            Residuals, m (rad for a weld's angle gap).
        A : ndarray, shape (nw, nv)
            Constraint Jacobian: A qd is the velocity residual.
        Adot_qd : ndarray, shape (nw,)
            Adot qd.

        Raises
        ------
        StateError
            Wrong sizes or non-finite values.
        """
        q = _vec(q, self.nq, "q")
        qd = np.zeros(self.nv) if qd is None else _vec(qd, self.nv, "qd")
        phi, A, Adq = self._common("constraints")(q, qd, self._p)
        return phi, A.reshape(self.nw, self.nv), Adq

    def mass_matrix(self, q, qd=None):
        """Unconstrained M and c with M qdd + c = (tau, wrench) + constraint forces.

        Parameters
        ----------
        q : array_like, shape (nq,)
            Full coordinates, rad and m.
        qd : array_like, shape (nv,), optional
            Full rates, rad/s and m/s (default zeros).

        Returns
        -------
        M : ndarray, shape (nv, nv)
            Mass matrix of the free arms and the free object.
        c : ndarray, shape (nv,)
            Velocity, gravity and damping terms.

        Raises
        ------
        StateError
            Wrong sizes or non-finite values.
        """
        q = _vec(q, self.nq, "q")
        qd = np.zeros(self.nv) if qd is None else _vec(qd, self.nv, "qd")
        M, c = self._common("mass")(q, qd, self._p)
        return M.reshape(self.nv, self.nv), c

    # -- minimal state ----------------------------------------------------------------------------
    def z_indices(self, mode: str) -> list[int]:
        """Indices in q of the independent coordinates z of ``mode``.

        z = (x, y, phi, independent joints of the rigid arms, joints of the flexible arms).

        Parameters
        ----------
        mode : str
            Mode string, one letter per arm (``"R"`` rigid, ``"F"`` flexible).

        Returns
        -------
        list of int
            nz indices into q (nq,).
        """
        idx = list(range(self.nj, self.layout.nv))
        for i, a in enumerate(self.spec.arms):
            if mode[i] == "R":
                idx += [self.joint_offsets[i] + j for j in a.independent_joints]
        for i, a in enumerate(self.spec.arms):
            if mode[i] == "F":
                idx += [self.joint_offsets[i] + j for j in range(a.n_links)]
        return idx

    def to_minimal(self, q, qd, mode: str) -> np.ndarray:
        """Minimal state y = (z, zdot), z as ``z_indices``.

        Parameters
        ----------
        q, qd : array_like, shapes (nq,) and (nv,)
            Full coordinates and rates (rad, m; rad/s, m/s); not checked.
        mode : str
            Mode string, one letter per arm (``"R"`` rigid, ``"F"`` flexible).

        Returns
        -------
        ndarray, shape (2 nz,)
            z then zdot.
        """
        idx = self.z_indices(mode)
        return np.r_[np.asarray(q)[idx], np.asarray(qd)[idx]]

    def __repr__(self):
        return (f"<coopdyn.System '{self.name}': {self.n_arms} arms, grasps {self.mode()}, "
                f"kernels {self.inputs_hash}>")


# help(), IDEs and the API docs show __init__'s parameters, not __new__'s
System.__signature__ = inspect.Signature([p for n, p in inspect.signature(System.__init__).parameters.items()
                                          if n != "self"])


def _vec(a, n, name):
    arr = np.asarray(a, dtype=float).reshape(-1)
    if arr.size != n:
        raise StateError(f"argument '{name}': expected {n} values, got shape {np.shape(a)}")
    if not np.all(np.isfinite(arr)):
        raise StateError(f"argument '{name}': contains NaN or Inf: {arr}")
    return arr
