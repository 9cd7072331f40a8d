"""`SimulationResult`: one object with named signals (time first), the parameters used and the
kernel stamp; saved as .npz (NumPy) or .mat (MATLAB, through SciPy) under the same names."""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .errors import CoopdynError

SIGNALS = {
    # name: (unit, description); shapes for T samples, n arms, nq = n_joints + 3 coordinates,
    # ni = 2n-3 virtual links + one internal moment per weld grasp
    "t": ("s", "(T,) sample times"),
    "q": ("rad, m", "(T, nq) coordinates theta_11, theta_12, ..., x, y, phi"),
    "qd": ("rad/s, m/s", "(T, nq) coordinate rates"),
    "qdd": ("rad/s^2, m/s^2", "(T, nq) accelerations under the torques applied over the step"),
    "tau": ("N m", "(T, n_joints) joint torques applied from this sample to the next"),
    "grasp_forces": ("N", "(T, n, 2) force of each end-effector on the object, world frame"),
    "internal_forces": ("N, N m", "(T, ni) virtual-link tensions (positive: pulling the grasps apart), "
                                  "then the internal moment of each weld"),
    "constraint_residual": ("m, rad", "(T,) max over rigid grasps of |end-effector - grasp point| "
                                      "(and of a weld's angle gap)"),
    "grasp_gap": ("m", "(T, n) |end-effector - grasp point| per arm (spring stretch if flexible)"),
    "energy": ("J", "(T,) kinetic (rotors included) + gravitational + grasp-spring energy"),
    "power": ("W", "(T,) power of torques, external wrench, grasp dampers and joint dampers (= dE/dt)"),
    "grasp_wrenches": ("N, N m", "(T, n, 3) force and moment of each end-effector on the object "
                                 "(moment 0 for point grasps)"),
}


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
    """Signals of one simulation (see SIGNALS for names, shapes and units) and its metadata.

    success is False when the run stopped early; message says when and why. `attrs` holds the
    system name, grasps, dt, parameters (by name), controller settings, coopdyn's kernel stamp
    (inputs_hash) and the system description, enough to reproduce the run without coopdyn.
    """
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    tau: np.ndarray
    grasp_forces: np.ndarray
    internal_forces: np.ndarray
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
            f = np.asarray(self.grasp_forces)
            self.grasp_wrenches = np.concatenate([f, np.zeros(f.shape[:-1] + (1,))], axis=-1)

    def __len__(self):
        return len(self.t)

    @property
    def coordinate_names(self):
        return tuple(self.attrs.get("coordinate_names", ()))

    def signal(self, name: str) -> np.ndarray:
        if name not in SIGNALS:
            raise CoopdynError(f"no signal '{name}'; signals: {', '.join(SIGNALS)}")
        return getattr(self, name)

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
                if k not in raw:
                    continue
                a = get(k)
                sig[k] = a.reshape(-1) if k in ("t", "constraint_residual", "energy", "power") else a
            return cls(**sig, success=bool(scalar("success")), message=str(scalar("message")),
                       attrs=json.loads(str(scalar("attrs_json"))))
        with np.load(path) as z:
            sig = {k: z[k] for k in SIGNALS if k in z.files}
            return cls(**sig, success=bool(z["success"]), message=str(z["message"]),
                       attrs=json.loads(str(z["attrs_json"])))

    def plot(self, path=None):
        """A 2x3 overview figure (object pose, joint angles, torques, grasp forces, internal
        forces, energy and constraint residual). Saves to `path` if given; returns the figure."""
        import matplotlib
        if path is not None:
            matplotlib.use("Agg", force=False)
        import matplotlib.pyplot as plt
        n = self.grasp_forces.shape[1]
        fig, ax = plt.subplots(2, 3, figsize=(15, 8), constrained_layout=True)
        t = self.t
        names = self.coordinate_names or [f"q{i}" for i in range(self.q.shape[1])]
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
            a.plot(t, self.grasp_forces[:, i, 0], label=f"f{i + 1}x")
            a.plot(t, self.grasp_forces[:, i, 1], "--", label=f"f{i + 1}y")
        a.set_title("grasp forces on the object [N]"); a.legend(fontsize=7, ncol=2)
        a = ax[1, 1]
        links = self.attrs.get("links", [])
        for j in range(self.internal_forces.shape[1]):
            lab = f"t{links[j][0]}{links[j][1]}" if j < len(links) else f"t{j}"
            a.plot(t, self.internal_forces[:, j], label=lab)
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
