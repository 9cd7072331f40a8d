"""`SimulationResult`: one object with named signals (time first), the parameters used and the
kernel stamp; saved as .npz (NumPy) or .mat (MATLAB, through SciPy) under the same names.

One vocabulary for both result types (`SimulationResult` and `coopdyn.RunResult`): the grasp
forces are ``f_grasp`` and the virtual-link tensions ``internal``. The older names
``grasp_forces`` and ``internal_forces`` (see :data:`ALIASES`) still read the same arrays.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..core.errors import CoopdynError, StateError
from . import signals
from ..model.naming import OBJECT_TAILS, joint_indices, joint_name

SIGNALS = {
    # name: (unit, description); shapes for T samples, n arms, nq = n_joints + 3 coordinates,
    # ni = 2n-3 virtual links + one internal moment per weld grasp
    "t": ("s", "(T,) sample times"),
    "q": ("rad, m", "(T, nq) coordinates theta_11, theta_12, ..., x, y, phi"),
    "qd": ("rad/s, m/s", "(T, nq) coordinate rates"),
    "qdd": ("rad/s^2, m/s^2", "(T, nq) accelerations under the torques applied over the step"),
    "tau": ("N m", "(T, n_joints) joint torques applied from this sample to the next"),
    "f_grasp": ("N", "(T, n, 2) force of each end-effector on the object, world frame"),
    "internal": ("N, N m", "(T, ni) virtual-link tensions (positive: pulling the grasps apart), "
                           "then the internal moment of each weld"),
    "constraint_residual": ("m, rad", "(T,) max over rigid grasps of |end-effector - grasp point| "
                                      "(and of a weld's angle gap)"),
    "grasp_gap": ("m", "(T, n) |end-effector - grasp point| per arm (spring stretch if flexible)"),
    "energy": ("J", "(T,) kinetic (rotors included) + gravitational + grasp-spring energy"),
    "power": ("W", "(T,) power of torques, external wrench, grasp dampers and joint dampers (= dE/dt)"),
    "grasp_wrenches": ("N, N m", "(T, n, 3) force and moment of each end-effector on the object "
                                 "(moment 0 for point grasps)"),
}


# Older names of signals, kept as aliases of the canonical ones (read-only; files written before
# the rename, with these names, still load).
ALIASES = {"grasp_forces": "f_grasp", "internal_forces": "internal"}

_AXES = {"x": 0, "y": 1}
_POSE = ("x", "y", "phi")


PAIR_SIGNALS = ("f_contact", "contact_point", "penetration")  # one entry per (wall, point) pair


def pair_labels(contact_pairs, n: int) -> list[str]:
    """Column labels of n contact pairs: ``wall<i>,p<j>`` from `coopdyn.environment.pair_names`'
    ``wall<i>/point<j>`` (``none`` for the inactive pair of a run without walls); ``pair<k>``
    (1-based) for results without the names."""
    pairs = list(contact_pairs or ())
    if len(pairs) != n:
        return [f"pair{k + 1}" for k in range(n)]
    return [p.replace("/point", ",p") for p in pairs]


def _component_names(name: str, shape: tuple, coords=(), links=(), n_arms=None, welds=None,
                     contact_pairs=None) -> list[str]:
    """Column names of one signal's components (its shape without the time axis)."""
    if shape == ():
        return [name]
    # per (wall, point) pair: (c, 2) and (c,); the single legacy wall records (2,) and ()
    if name in PAIR_SIGNALS and len(shape) == (1 if name == "penetration" else 2):
        labels = pair_labels(contact_pairs, shape[0])
        if name == "penetration":
            return [f"{name}[{p}]" for p in labels]
        return [f"{name}[{p}].{c}" for p in labels for c in "xy"]
    if len(shape) == 1:
        k = shape[0]
        if name in ("q", "qd", "qdd") and len(coords) == k:
            return [f"{name}[{c}]" for c in coords]
        if name in ("tau", "tau_cmd", "saturated") and len(coords) >= k:
            return [f"{name}[{c}]" for c in coords[:k]]
        if name in ("pose", "pose_des", "vel_des", "acc_des") and k == 3:
            return [f"{name}.{c}" for c in _POSE]
        if name in ("f_contact", "contact_point") and k == 2:
            return [f"{name}.{c}" for c in "xy"]
        if name.startswith("internal") and len(links) == k:
            return [f"{name}[{i}-{j}]" for i, j in links]
        if name.startswith("internal") and welds is not None and len(links) + len(welds) == k:
            return [f"{name}[{i}-{j}]" for i, j in links] + [f"{name}[m{i}]" for i in welds]
        if name == "grasp_gap" and n_arms == k:
            return [f"{name}[arm{i + 1}]" for i in range(k)]
        return [f"{name}[{i}]" for i in range(k)]
    if len(shape) == 2 and shape[1] == 2:
        return [f"{name}[arm{i + 1}].{c}" for i in range(shape[0]) for c in "xy"]
    if len(shape) == 2 and shape[1] == 3 and name == "grasp_wrenches":
        return [f"{name}[arm{i + 1}].{c}" for i in range(shape[0]) for c in ("x", "y", "m")]
    import itertools
    return [f"{name}[{']['.join(map(str, ix))}]" for ix in itertools.product(*map(range, shape))]


def arm_joint_columns(coordinate_names, n_arms: int) -> list[list[int]]:
    """Column indices of each arm's joints in q / tau, from the coordinate names (either spelling
    of `coopdyn.spec.joint_indices`: ``theta_<arm><joint>`` or ``theta_<arm>_<joint>``); 2 per arm
    for results recorded without names."""
    names = list(coordinate_names or ())
    if not names:
        return [[2 * i, 2 * i + 1] for i in range(n_arms)]
    cols = [[] for _ in range(n_arms)]
    for j, (arm, _) in enumerate(joint_indices(names)):
        if arm >= n_arms:
            raise StateError(f"coordinate names: {names[j]!r} names a joint of arm {arm + 1}, but the result has "
                             f"{n_arms} arms")
        cols[arm].append(j)
    return cols


def current_coordinate_names(names) -> tuple:
    """`names` (a coordinate list: joints, then the object's coordinates) in today's spelling
    (`coopdyn.model.naming.joint_name`), so a result written before systems of more than 9 arms or
    links had names of their own (``theta_110``) reads as a new one (``theta_1_10``); anything else
    is returned as given."""
    names = tuple(names or ())
    tail = next((t for t in OBJECT_TAILS if len(names) >= len(t) and names[-len(t):] == t), None)
    if tail is None:
        return names
    try:
        idx = joint_indices(names)
    except StateError:
        return names
    links = [sum(1 for a, _ in idx if a == i) for i in range(idx[-1][0] + 1)] if idx else []
    return tuple(joint_name(i, j, links) for i, n in enumerate(links) for j in range(n)) + tail


def signals_dataframe(signals: dict, coordinate_names=(), links=(), n_arms=None, welds=None, contact_pairs=None):
    """A pandas DataFrame of time-first signals: index ``t`` [s], one column per component.

    Parameters
    ----------
    signals : dict of str to ndarray
        ``t`` of shape (T,) and signals of shape (T, ...); arrays without that time axis are left out.
    coordinate_names : sequence of str, optional
        Names of the coordinates (``q`` columns become ``q[theta_11]``, ..., ``q[phi]``; names of
        either spelling, written in today's: `current_coordinate_names`).
    links : sequence of (int, int), optional
        Virtual links, 1-based (``internal`` columns become ``internal[1-2]``, ...).
    n_arms : int, optional
        Number of arms.
    welds : sequence of int, optional
        1-based arms with weld grasps: their internal moments follow the tensions as columns
        ``internal[m<arm>]`` [N m].
    contact_pairs : sequence of str, optional
        The run's (wall, point) pairs as `coopdyn.environment.pair_names` labels them
        (``wall<i>/point<j>``): per-pair signals become ``f_contact[wall<i>,p<j>].x``,
        ``contact_point[wall<i>,p<j>].y``, ``penetration[wall<i>,p<j>]`` (`pair_labels`).

    Returns
    -------
    pandas.DataFrame
        Columns such as ``f_grasp[arm2].y``, ``pose.phi``, ``tau[theta_11]``, ``f_contact[wall2,p3].x``.
    """
    import pandas as pd
    t = np.asarray(signals["t"])
    coords = current_coordinate_names(coordinate_names)
    cols = {}
    for name, v in signals.items():
        v = np.asarray(v)
        if name == "t" or v.ndim == 0 or v.shape[0] != t.shape[0] or v.dtype.kind not in "biuf":
            continue
        shape = v.shape[1:]
        if shape == () and name.startswith("internal") and len(links) == 1:
            shape = (1,)  # one virtual link: the same column name as a (T, 1) record has
        flat = v.reshape(len(t), -1)
        for j, c in enumerate(_component_names(name, shape, coords, [tuple(l) for l in links], n_arms, welds,
                                               contact_pairs)):
            cols[c] = flat[:, j]
    return pd.DataFrame(cols, index=pd.Index(t, name="t"))


def save_arrays(path, arrays: dict) -> Path:
    """Write named arrays as .npz (default) or .mat (SciPy); returns the path written."""
    path = Path(path)
    if path.suffix not in (".npz", ".mat", ""):
        raise CoopdynError(f"result file '{path}': expected a .npz or .mat name, got '{path.suffix}'")
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.suffix == ".mat":
        from scipy.io import savemat
        savemat(path, arrays, do_compression=True)
        return path
    path = path.with_suffix(".npz")
    np.savez_compressed(path, **arrays)
    return path


@dataclass
class SimulationResult:
    """Signals of one simulation (joint-PD or torque callback) and its metadata.

    Attributes
    ----------
    t : ndarray, shape (T,)
        Sample times [s].
    q, qd, qdd : ndarray, shape (T, nq)
        Coordinates theta_11, theta_12, ..., x, y, phi [rad, m], their rates and accelerations
        (nq = n_joints + 3).
    tau : ndarray, shape (T, n_joints)
        Joint torques applied from this sample to the next [N m].
    f_grasp : ndarray, shape (T, n, 2)
        Force of each end-effector on the object, world frame [N]. Alias: ``grasp_forces``.
    internal : ndarray, shape (T, 2n-3 + n_weld)
        Virtual-link tensions, positive pulling the grasps apart [N], then one internal moment
        per weld grasp [N m]. Alias: ``internal_forces``.
    constraint_residual : ndarray, shape (T,)
        Max over rigid grasps of ``|end-effector - grasp point|`` [m].
    grasp_gap : ndarray, shape (T, n)
        ``|end-effector - grasp point|`` per arm [m].
    energy, power : ndarray, shape (T,)
        Kinetic (rotors included) + potential + grasp-spring energy [J] and its rate [W].
    grasp_wrenches : ndarray, shape (T, n, 3)
        Force [N] and moment [N m] of each end-effector on the object (moment 0 for a point
        grasp; built from f_grasp for files written before weld grasps existed).
    success : bool
        False when the run stopped early; `message` says when and why.
    attrs : dict
        System name, grasps, dt, parameters (by name), controller settings, coopdyn's kernel stamp
        (inputs_hash) and the system description, enough to reproduce the run without coopdyn.

    See Also
    --------
    SIGNALS : names, units and shapes of the signals.
    coopdyn.RunResult : the result of a controlled run, with the same names.
    """
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    tau: np.ndarray
    f_grasp: np.ndarray
    internal: np.ndarray
    constraint_residual: np.ndarray
    grasp_gap: np.ndarray
    energy: np.ndarray
    power: np.ndarray
    grasp_wrenches: np.ndarray = None
    success: bool = True
    message: str = "completed"
    attrs: dict = field(default_factory=dict)

    def __post_init__(self):
        if self.grasp_wrenches is None:  # files written before weld grasps existed
            f = np.asarray(self.f_grasp)
            self.grasp_wrenches = np.concatenate([f, np.zeros(f.shape[:-1] + (1,))], axis=-1)

    def __len__(self):
        return len(self.t)

    @property
    def grasp_forces(self) -> np.ndarray:
        """Alias of :attr:`f_grasp` (the older name), shape (T, n, 2) [N]."""
        return self.f_grasp

    @property
    def internal_forces(self) -> np.ndarray:
        """Alias of :attr:`internal` (the older name), shape (T, 2n-3) [N]."""
        return self.internal

    @property
    def coordinate_names(self):
        """Names of the coordinates, e.g. ("theta_11", ..., "x", "y", "phi")."""
        return tuple(self.attrs.get("coordinate_names", ()))

    def signal(self, name: str) -> np.ndarray:
        """One signal by name (a canonical name of SIGNALS or an alias of ALIASES)."""
        name = ALIASES.get(name, name)
        if name not in SIGNALS:
            raise CoopdynError(f"no signal '{name}'; signals: {', '.join(SIGNALS)} (aliases: {', '.join(ALIASES)})")
        return getattr(self, name)

    def to_dataframe(self):
        """The signals as a pandas DataFrame: index ``t`` [s], one column per component.

        Returns
        -------
        pandas.DataFrame
            Columns ``q[theta_11]`` ... ``q[phi]``, ``f_grasp[arm1].x``, ``internal[1-2]``,
            ``grasp_gap[arm1]``, ``energy``, ... (units as in :data:`SIGNALS`).

        Examples
        --------
        >>> import coopdyn
        >>> system = coopdyn.load_system()
        >>> df = coopdyn.simulate(system, duration=0.01, wrench=(5.0, 0.0, 0.0)).to_dataframe()
        >>> df.index.name, len(df), list(df.columns[:2]), "f_grasp[arm2].y" in df
        ('t', 11, ['q[theta_11]', 'q[theta_12]'], True)
        """
        return signals_dataframe({k: getattr(self, k) for k in SIGNALS}, self.coordinate_names,
                                 self.attrs.get("links", ()), self.f_grasp.shape[1], self.attrs.get("welds"))

    def to_dict(self) -> dict:
        d = {k: getattr(self, k) for k in SIGNALS}
        d["success"] = np.asarray(self.success)
        d["message"] = np.asarray(self.message)
        d["attrs_json"] = np.asarray(json.dumps(self.attrs, sort_keys=True))
        return d

    def save(self, path) -> Path:
        """Write .npz (default) or .mat; the same names in both. Returns the path."""
        return save_arrays(path, self.to_dict())

    @classmethod
    def load(cls, path) -> "SimulationResult":
        path = Path(path)
        if path.suffix == ".mat":
            from scipy.io import loadmat
            raw = loadmat(path, squeeze_me=False)
            get = lambda k: np.asarray(raw[k])  # noqa: E731
            scalar = lambda k: np.asarray(raw[k]).reshape(-1)[0]  # noqa: E731
            sig = {}
            for k in SIGNALS:
                if _stored_name(raw, k) not in raw:
                    continue
                a = get(_stored_name(raw, k))
                sig[k] = a.reshape(-1) if k in ("t", "constraint_residual", "energy", "power") else a
            return cls(**sig, success=bool(scalar("success")), message=str(scalar("message")),
                       attrs=json.loads(str(scalar("attrs_json"))))
        with np.load(path) as z:
            sig = {k: z[_stored_name(z.files, k)] for k in SIGNALS if _stored_name(z.files, k) in z.files}
            return cls(**sig, success=bool(z["success"]), message=str(z["message"]),
                       attrs=json.loads(str(z["attrs_json"])))

    def plot(self, path=None):
        """A 2x3 overview figure (object pose, joint angles, torques, grasp forces, internal
        forces, energy and constraint residual). Saves to `path` if given; returns the figure."""
        import matplotlib.pyplot as plt
        n = self.f_grasp.shape[1]
        fig, ax = plt.subplots(2, 3, figsize=(15, 8), constrained_layout=True)
        t = self.t
        names = current_coordinate_names(self.coordinate_names) or [f"q{i}" for i in range(self.q.shape[1])]
        a = ax[0, 0]
        a.plot(t, self.q[:, -3], label="x [m]")
        a.plot(t, self.q[:, -2], label="y [m]")
        a.plot(t, np.degrees(self.q[:, -1]), label="phi [deg]")
        a.set_title("object pose"); a.legend()
        a = ax[0, 1]
        nj = self.q.shape[1] - 3
        for j in range(nj):
            a.plot(t, np.degrees(self.q[:, j]), label=names[j])
        a.set_title("joint angles [deg]"); a.legend(fontsize=7, ncol=2)
        a = ax[0, 2]
        for j in range(nj):
            a.plot(t, self.tau[:, j], label="tau" + names[j][len("theta"):] if names[j].startswith("theta")
                   else f"tau{j}")
        a.set_title("joint torques [N m]"); a.legend(fontsize=7, ncol=2)
        a = ax[1, 0]
        for i in range(n):
            a.plot(t, self.f_grasp[:, i, 0], label=f"f{i + 1}x")
            a.plot(t, self.f_grasp[:, i, 1], "--", label=f"f{i + 1}y")
        a.set_title("grasp forces on the object [N]"); a.legend(fontsize=7, ncol=2)
        a = ax[1, 1]
        links = self.attrs.get("links", [])
        r_welds = self.attrs.get("welds") or []
        for j in range(self.internal.shape[1]):
            lab = (f"t{links[j][0]}{links[j][1]}" if j < len(links)
                   else f"m{r_welds[j - len(links)]} [N m]" if j - len(links) < len(r_welds) else f"t{j}")
            a.plot(t, self.internal[:, j], label=lab)
        a.set_title("internal forces (tension > 0) [N]"); a.legend(fontsize=7)
        a = ax[1, 2]
        a.plot(t, self.energy - self.energy[0], label="E - E(0) [J]")
        a.set_title("energy change; constraint residual"); a.legend(loc="upper left")
        b = a.twinx()
        b.semilogy(t, np.maximum(self.constraint_residual, 1e-18), "r:", label="residual [m]")
        b.legend(loc="upper right")
        for a in ax.flat:
            a.set_xlabel("t [s]"); a.grid(alpha=0.3)
        title = f"{self.attrs.get('system', '')} grasps {self.attrs.get('grasps', '')}"
        if not self.success:
            title += f" (stopped: {self.message})"
        fig.suptitle(title)
        if path is not None:
            fig.savefig(path, dpi=110)
            plt.close(fig)
        return fig


def _stored_name(names, k: str) -> str:
    """The name signal k has in a file: k, or its older alias in files written before the rename."""
    if k in names:
        return k
    old = [a for a, c in ALIASES.items() if c == k and a in names]
    return old[0] if old else k


# ---------------------------------------------------------------------------------------------
# Controlled runs (coopdyn.run)

@dataclass
class RunResult:
    """Signals of a controlled run (`coopdyn.run`, `coopdyn.run_scenario`) and its metadata.

    Every signal is an attribute (``result.pose``) and an entry of ``result.signals``, time first;
    names, shapes and units are in :data:`RUN_SIGNALS`. The names are those of
    `SimulationResult` where both have the quantity: ``f_grasp`` (alias ``grasp_forces``) and
    ``internal`` (alias ``internal_forces``).

    Attributes
    ----------
    signals : dict of str to ndarray
        ``t`` (T,) [s], ``pose`` (T, 3), ``f_grasp`` (T, n, 2) [N], ``internal`` (T, ni) [N, N m]
        (2n-3 tensions, then one moment per weld), ...
        (:data:`RUN_SIGNALS`), plus the per-run ``saturation_time`` (n_joints,) [s] and ``y_final``.
    success : bool
        False when the run stopped early; `message` says when and why.
    attrs : dict
        Scenario, controller, gains, parameters, kernel stamp.
    metrics : dict
        Metrics accumulated in the compiled loop (:func:`coopdyn.metrics.metric_names`).
    """
    signals: dict
    success: bool = True
    message: str = "completed"
    attrs: dict = field(default_factory=dict)
    metrics: dict = field(default_factory=dict)  # accumulated in the compiled loop (coopdyn.metrics)

    def __getattr__(self, name):
        sig = self.__dict__.get("signals", {})
        if name in sig:
            return sig[name]
        if name in ALIASES and ALIASES[name] in sig:
            return sig[ALIASES[name]]
        raise AttributeError(f"RunResult has no signal '{name}'; signals: {', '.join(sig)}")

    def __len__(self):
        return len(self.signals["t"])

    def signal(self, name: str) -> np.ndarray:
        """One recorded signal by name (a name of RUN_SIGNALS, or an alias such as grasp_forces)."""
        key = ALIASES.get(name, name)
        if key not in self.signals:
            raise StateError(f"RunResult.signal: no signal '{name}'; signals: {', '.join(self.signals)} "
                             f"(aliases: {', '.join(ALIASES)})")
        return self.signals[key]

    def to_dataframe(self):
        """The recorded signals as a pandas DataFrame: index ``t`` [s], one column per component.

        Returns
        -------
        pandas.DataFrame
            Columns such as ``pose.x``, ``f_grasp[arm2].y``, ``internal[1-2]``, ``tau[theta_11]``,
            ``penetration`` (units as in :data:`RUN_SIGNALS`); with ``[[obstacles]]`` one set per
            (wall, point) pair, named by both: ``f_contact[wall2,p3].x``, ``contact_point[wall2,p3].y``,
            ``penetration[wall2,p3]`` (the pairs of ``attrs["contact_pairs"]``). Per-run values
            (``saturation_time``, ``y_final``) are not columns: they stay in ``signals``.

        Examples
        --------
        >>> import coopdyn
        >>> r = coopdyn.run_scenario("mic_flexible_contact", duration=0.02)
        >>> df = r.to_dataframe()
        >>> df.index.name, df["f_grasp[arm2].y"].shape
        ('t', (21,))
        """
        n = self.signals["f_grasp"].shape[1] if "f_grasp" in self.signals else None
        coords = self.attrs.get("coordinate_names", ())
        sig = {k: v for k, v in self.signals.items() if k not in RUN_FINALS}
        return signals_dataframe(sig, coords, self.attrs.get("links", ()), n, self.attrs.get("welds"),
                                 self.attrs.get("contact_pairs"))

    def save(self, path) -> Path:
        """Write .npz (default) or .mat with the signals' names; returns the path."""
        d = dict(self.signals)
        d.update(success=np.asarray(self.success), message=np.asarray(self.message),
                 attrs_json=np.asarray(json.dumps(self.attrs, sort_keys=True, default=_json)))
        return save_arrays(path, d)

    @classmethod
    def load(cls, path) -> "RunResult":
        path = Path(path)
        if path.suffix == ".mat":
            from scipy.io import loadmat
            raw = {k: v for k, v in loadmat(path).items() if not k.startswith("__")}
            meta = {k: np.asarray(raw.pop(k)).reshape(-1)[0] for k in ("success", "message", "attrs_json")}
            attrs = json.loads(str(meta["attrs_json"]))
            shapes = attrs.get("signal_shapes", {})
            sig = {k: np.asarray(v).reshape([-1] + shapes.get(k, [])) if k in shapes else v for k, v in raw.items()}
            for k in RUN_FINALS:  # per-run vectors: MATLAB stores them as 1 x n
                if k in sig:
                    sig[k] = np.asarray(sig[k]).reshape(-1)
            return cls(sig, bool(meta["success"]), str(meta["message"]), attrs)
        with np.load(path) as z:
            sig = {k: z[k] for k in z.files if k not in ("success", "message", "attrs_json")}
            return cls(sig, bool(z["success"]), str(z["message"]), json.loads(str(z["attrs_json"])))


def _json(o):
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    raise TypeError(type(o))


# name: "(T, ...) unit: description" of every per-sample signal (declared in coopdyn.signals)
RUN_SIGNALS = signals.run_signal_docs()
# Per run, not per sample (no time axis): also in RunResult.signals.
RUN_FINALS = dict(signals.FINALS)
