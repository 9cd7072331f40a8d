"""Control laws written in CasADi (docs/laws.md): a law file's declarations, the controller's view
`c` of the measured system at a control sample, and the law's CasADi function with the fixed
signature the compiled loops call.

A law file defines ``PARAMS`` (name: default), optionally ``STATES`` and ``SIGNALS`` (name: size,
or a table with ``size`` and, for states, ``anti_windup`` / for signals ``unit`` and
``description``) and ``control(c)``, which returns ``{"tau": ..., "states": {...},
"signals": {...}}`` and optionally the law's own targets (TARGETS: ``pose_des``, ``twist_des``,
``accel_des``, ``t_des``), which the loop records instead of the task's and the schedule's. Sizes
are whole numbers or one of SIZE_NAMES (sizes of the system the law is generated for).
"""
from __future__ import annotations

import contextlib
import linecache
import math
import numbers
import sys
import threading
import traceback
from dataclasses import dataclass, field
from pathlib import Path

import casadi as ca

from coopdyn.core.errors import LawError
from coopdyn.loop.law_sources import local_modules, sources_hash
from coopdyn.loop.signals import FINALS, run_signal_docs
from coopdyn.model.stamp import LAWS_DIR  # the built-in laws, in a checkout and in an installed package

from ..planar import model as M

# The law kernel's arguments, in order, and their sizes (SIZE keys resolved per system):
# t, dt [s]; measured q, qd; contact wrench F_c; grasp wrenches f_meas (zeros when not measuring);
# measuring (1 or 0); the law's states; plant parameters p; the law's parameters; the task's
# desired pose, velocity and acceleration (9); the desired internal-force schedule (t_switch,
# t_ramp, t_des_a (ni), t_des_b (ni)); the joints at the run's start q0 (n_joints).
LAW_INPUTS = ("t", "dt", "q", "qd", "F_c", "f_meas", "measuring", "states", "p", "params", "task", "sched", "q0")
# Its results: torques (n_joints) before saturation; the states' next values; what the loop records
# as the desired grasp points (2 per arm), internal forces (ni) and object pose, velocity and
# acceleration (task_des, 9): the law's targets, by default the task's and the schedule's.
LAW_OUTPUTS = ("tau", "states_next", "ee_des", "t_des", "signals", "task_des")
# What control(c) may return besides tau, states and signals: the targets it tracks, each (name,
# size, what), the default being the attribute of c of that name.
TARGETS = (("pose_des", 3, "3 values (x, y [m], phi [rad])"),
           ("twist_des", 3, "3 values (vx, vy [m/s], omega [rad/s])"),
           ("accel_des", 3, "3 values (ax, ay [m/s^2], alpha [rad/s^2])"),
           ("t_des", "n_internal", "internal forces (one tension [N] per virtual link, then one moment [N m] per weld)"))
SIZE_NAMES = ("n_arms", "n_joints", "n_internal", "n_wrench", "n_coords")
# Names a law's SIGNALS may not take: the signals every controlled run records (coopdyn.signals: the
# per-sample and per-run ones, the aliases) and what a saved RunResult keeps beside them.
RESERVED_SIGNALS = tuple(sorted(set(run_signal_docs()) | set(FINALS) | {"grasp_forces", "internal_forces"}
                               | {"success", "message", "attrs_json", "signals", "attrs", "metrics"}))
BUILTIN_LAWS = ("mic", "aoc", "oic")


@dataclass(frozen=True)
class Decl:
    """One declared state or signal: name, size (int or a SIZE_NAMES entry), and its options."""
    name: str
    size: object
    anti_windup: bool = False
    unit: str = ""
    description: str = ""


@dataclass
class LawFile:
    """A loaded law file: its declarations, its `control` function and the local modules it
    imports (name: file; source_hash covers them, coopdyn.law.sources_hash)."""
    name: str
    path: Path
    source_hash: str
    params: dict
    states: list
    signals: list
    control: object = field(repr=False)
    modules: dict = field(default_factory=dict)


def law_name(path: Path) -> str:
    stem = "".join(ch if ch.isalnum() else "_" for ch in Path(path).stem).strip("_") or "law"
    return stem if stem[0].isalpha() else "law_" + stem


def builtin_path(name: str) -> Path:
    return LAWS_DIR / f"{name}.py"


def load_law_file(path) -> LawFile:
    """Read and check a law file's declarations (not yet its control function's output).

    Raises
    ------
    LawError
        The file is missing, does not run (with the line), or a declaration is wrong.
    """
    path = Path(path)
    if not path.is_file():
        raise LawError(f"{path}: law file not found")
    text = path.read_text()
    ns = {"__name__": f"coopdyn_law_{law_name(path)}", "__file__": str(path)}
    modules = local_modules(path)
    try:
        code = compile(text, str(path), "exec")
        with local_imports(path, modules):
            exec(code, ns)
    except SyntaxError as e:
        raise LawError(f"{path}:{e.lineno}: the law file is not valid Python: {e.msg}") from None
    except Exception as e:  # noqa: BLE001 - the user's code: report where it failed
        raise LawError(f"{path}: the law file raised {type(e).__name__}: {e}{_where(e, path)}") from None
    problems = []
    params = ns.get("PARAMS", {})
    if not isinstance(params, dict):
        problems.append(f"PARAMS: expected a dict of name: default value, got {type(params).__name__}")
        params = {}
    for k, v in params.items():
        if not isinstance(k, str) or not k.isidentifier():
            problems.append(f"PARAMS: parameter names must be identifiers, got {k!r}")
        elif isinstance(v, bool) or not isinstance(v, numbers.Real) or not math.isfinite(v):
            problems.append(f"PARAMS[{k!r}]: the default must be a finite number, got {v!r}")
    states = _decls(ns.get("STATES", {}), "STATES", ("size", "anti_windup"), problems)
    signals = _decls(ns.get("SIGNALS", {}), "SIGNALS", ("size", "unit", "description"), problems)
    clash = [d.name for d in signals if d.name in RESERVED_SIGNALS]
    if clash:
        problems.append(f"SIGNALS: {clash} are names of signals every run records; choose other names "
                        f"(reserved: {', '.join(RESERVED_SIGNALS)})")
    seen = set(params)
    for d in states + signals:
        if d.name in seen:
            problems.append(f"{d.name!r}: declared twice (PARAMS, STATES and SIGNALS share one namespace)")
        seen.add(d.name)
    ctrl = ns.get("control")
    if not callable(ctrl):
        problems.append("control: the law file must define a function control(c) returning {'tau': ...}")
    if problems:
        raise LawError(f"{path}: " + "; ".join(problems))
    return LawFile(law_name(path), path, sources_hash(path), {k: float(v) for k, v in params.items()}, states,
                   signals, ctrl, modules)


# sys.path and sys.modules belong to the process: one law at a time runs with its folder on them.
_IMPORTS = threading.RLock()


@contextlib.contextmanager
def local_imports(path: Path, modules: dict):
    """Run the law's code with its folder first on sys.path, as ``python my_law.py`` would, and
    its local modules (`modules`, coopdyn.law.local_modules) imported afresh: a module edited since
    it was last imported in this process is not taken from sys.modules. sys.path and sys.modules
    are restored afterwards. Threads that load or generate laws take turns here."""
    tops = {m.split(".")[0] for m in modules}

    def local(name):
        return name.split(".")[0] in tops

    with _IMPORTS:
        saved = {k: sys.modules.pop(k) for k in [k for k in sys.modules if local(k)]}
        folder = str(Path(path).resolve().parent)
        sys.path.insert(0, folder)
        try:
            yield
        finally:
            if folder in sys.path:
                sys.path.remove(folder)
            for k in [k for k in sys.modules if local(k)]:
                del sys.modules[k]
            sys.modules.update(saved)


def _decls(table, what, keys, problems) -> list[Decl]:
    if not isinstance(table, dict):
        problems.append(f"{what}: expected a dict of name: size, got {type(table).__name__}")
        return []
    out = []
    for k, v in table.items():
        if not isinstance(k, str) or not k.isidentifier():
            problems.append(f"{what}: names must be identifiers, got {k!r}")
            continue
        opts = dict(v) if isinstance(v, dict) else {"size": v}
        bad = [x for x in opts if x not in keys]
        if bad:
            problems.append(f"{what}[{k!r}]: unknown keys {bad} (known: {', '.join(keys)})")
        size = opts.get("size")
        if not ((isinstance(size, int) and not isinstance(size, bool) and size >= 1) or size in SIZE_NAMES):
            problems.append(f"{what}[{k!r}]: size must be a whole number >= 1 or one of {', '.join(SIZE_NAMES)}, "
                            f"got {size!r}")
            continue
        aw = opts.get("anti_windup", False)
        if not isinstance(aw, bool):
            problems.append(f"{what}[{k!r}].anti_windup: expected true or false, got {aw!r}")
        out.append(Decl(k, size, bool(aw), str(opts.get("unit", "")), str(opts.get("description", ""))))
    return out


def _where(e: BaseException, path: Path) -> str:
    """' (line N: <source>)' of the deepest frame of the traceback that is in the law file."""
    frames = [f for f in traceback.extract_tb(e.__traceback__) if Path(f.filename) == path]
    if not frames:
        return ""
    f = frames[-1]
    line = (f.line or linecache.getline(str(path), f.lineno)).strip()
    return f" (line {f.lineno}: {line})"


def sizes_of(P: M.Params, links) -> dict:
    ni = len(links) + len(P.welds)
    return {"n_arms": P.n, "n_joints": P.nj, "n_internal": ni, "n_wrench": P.nw, "n_coords": P.nq}


def resolve(d: Decl, sizes: dict) -> int:
    return sizes[d.size] if isinstance(d.size, str) else int(d.size)


class _Named:
    """Read-only mapping of a law's parameters or states; an undeclared name is an error."""

    def __init__(self, what, values: dict, path):
        self._what, self._values, self._path = what, values, path

    def __getitem__(self, k):
        if k not in self._values:
            raise LawError(f"{self._path}: {self._what}[{k!r}] is used but not declared in "
                           f"{'PARAMS' if self._what == 'c.p' else 'STATES'} (declared: "
                           f"{', '.join(self._values) or 'none'})")
        return self._values[k]

    def __contains__(self, k):
        return k in self._values

    def keys(self):
        return self._values.keys()

    def __iter__(self):
        return iter(self._values)

    def __len__(self):
        return len(self._values)


class _PerArm:
    """A per-arm term computed on first use: c.Lambda[i] (or c.Lambda(i)), i = 0 .. n-1."""

    def __init__(self, fn, n, name):
        self._fn, self._n, self._name, self._cache = fn, n, name, {}

    def __getitem__(self, i):
        if not isinstance(i, int) or not -self._n <= i < self._n:
            raise IndexError(f"c.{self._name}[{i!r}]: expected an arm index 0..{self._n - 1}")
        i %= self._n
        if i not in self._cache:
            self._cache[i] = self._fn(i)
        return self._cache[i]

    __call__ = __getitem__

    def __len__(self):
        return self._n

    def __iter__(self):
        return (self[i] for i in range(self._n))


class Context:
    """The controller's view of the measured system at one control sample (CasADi SX).

    Sizes: n arms, nj joints, nq = nj + 3 coordinates, nw stacked grasp-wrench components (2 per
    point grasp, 3 per weld), ni internal forces (2n-3 virtual-link tensions, then one moment per
    weld), m_i = 2 (point) or 3 (weld) task dimensions of arm i. World frame throughout.
    Attributes and helpers: docs/laws.md (the full reference).
    """

    def __init__(self, P: M.Params, links, sym: dict, law: LawFile, sizes: dict):
        self._P, self._links, self._law = P, links, law
        n, nj = P.n, P.nj
        self.n_arms, self.n_joints, self.n_internal, self.n_wrench = n, nj, sizes["n_internal"], P.nw
        self.n_coords = P.nq
        self.t, self.dt = sym["t"], sym["dt"]
        self.q, self.qd = sym["q"], sym["qd"]
        self.pose, self.twist = self.q[nj:nj + 3], self.qd[nj:nj + 3]
        self.F_c, self.f_meas, self.measuring = sym["F_c"], sym["f_meas"], sym["measuring"]
        task = sym["task"]
        self.pose_des, self.twist_des, self.accel_des = task[0:3], task[3:6], task[6:9]
        self.q0 = sym["q0"]
        pv = sym["params"]
        self.p = _Named("c.p", {k: pv[i] for i, k in enumerate(law.params)}, law.path)
        xs, off, st = sym["states"], 0, {}
        for d in law.states:
            sz = resolve(d, sizes)
            st[d.name] = xs[off:off + sz]
            off += sz
        self.states = _Named("c.states", st, law.path)
        self.plant = sym["p"]

        # object, grasp map, internal forces
        self._obj = obj = M.Object(P, self.pose, self.twist)
        m_o, I_o = P.g("m_obj"), P.g("I_obj")
        self.m_o, self.I_o = m_o, I_o
        self.M_o = ca.diag(ca.vertcat(m_o, m_o, I_o))
        self.b_o = -ca.vertcat(m_o * P.gravity, 0)
        self.radius_of_gyration = ca.sqrt(I_o / m_o)
        self.gravity = P.gravity
        self.G, self.E, self.E_bar = M.internal_map(P, obj, links)
        self.W = ca.vertcat(self.G, self.E_bar)
        self.grasp_map_pinv = self.G.T @ M.ldl_solve(self.G @ self.G.T, ca.SX.eye(3))
        self.t_meas = self.E_bar @ self.f_meas
        sch = sym["sched"]
        ni = self.n_internal
        t_switch, t_ramp = sch[0], sch[1]
        t_a, t_b = sch[2:2 + ni], sch[2 + ni:2 + 2 * ni]
        ramp = ca.if_else(t_ramp > 0, ca.fmin(ca.fmax((self.t - t_switch) / t_ramp, 0), 1),
                          ca.if_else(self.t < t_switch, 0, 1))
        self.t_des = t_a + ramp * (t_b - t_a)

        # arms: measured terms, desired grasp-point motion
        x_des, v_des, a_des = self.pose_des, self.twist_des, self.accel_des
        cd, sd = ca.cos(x_des[2]), ca.sin(x_des[2])
        self.arms = []
        self.ee, self.ee_vel, self.psi, self.J, self.Jdot_qd, self.H, self.C = [], [], [], [], [], [], []
        self.ee_des, self.ee_vel_des, self.ee_acc_des, self.GT, self.grasp_acc_bias = [], [], [], [], []
        self.m_task, self.is_weld, self.redundant = [], [], []
        self.joints, self.joint_rates = [], []
        for i, ai in enumerate(P.arms):
            th = [self.q[ai.q_off + j] for j in range(ai.n)]
            a = M.arm_from_angles(P, i, th, P.joints(i, self.qd))
            self.arms.append(a)
            self.joints.append(P.joints(i, self.q))
            self.joint_rates.append(a.qd)
            self.ee.append(a.ee)
            self.ee_vel.append(a.J @ a.qd)
            self.psi.append(a.psi)
            self.J.append(a.Jc)
            self.Jdot_qd.append(a.Jdqc)
            self.H.append(a.H)
            self.C.append(a.C)
            r = self._grasp_offset(i, cd, sd)
            self.ee_des.append(x_des[0:2] + r)
            self.ee_vel_des.append(v_des[0:2] + v_des[2] * M.perp(r))
            self.ee_acc_des.append(a_des[0:2] + a_des[2] * M.perp(r) - v_des[2] ** 2 * r)
            self.GT.append(obj.GiT(i))
            self.grasp_acc_bias.append(obj.grasp_acc_bias(i))
            self.m_task.append(ai.m)
            self.is_weld.append(ai.kind == "weld")
            self.redundant.append(ai.n > ai.m)
        self._lam = {}
        for nm in ("x_task", "v_task", "task_des", "Lambda", "J_bar_T", "null_T", "mu"):
            setattr(self, nm, _PerArm(getattr(self, "_" + nm), n, nm))

    def _grasp_offset(self, i, cd, sd):
        """Arm i's grasp point relative to the object's centre of mass (2,) [m], the object turned
        by the angle whose cosine and sine are cd, sd."""
        gx, gy = self._P.arm(i, "grasp_x"), self._P.arm(i, "grasp_y")
        return ca.vertcat(cd * gx - sd * gy, sd * gx + cd * gy)

    def grasp_points(self, pose):
        """The grasp points (one (2,) vector [m] per arm) of the object at `pose` (3,) (x, y [m],
        phi [rad]), world frame: ``c.ee_des`` is ``c.grasp_points(c.pose_des)``."""
        cd, sd = ca.cos(pose[2]), ca.sin(pose[2])
        return [pose[0:2] + self._grasp_offset(i, cd, sd) for i in range(self.n_arms)]

    # -- task-space terms of each arm ---------------------------------------------------------
    def _x_task(self, i):
        """Arm i's task position (m_i,): its end-effector, and for a weld the last link's angle."""
        return ca.vertcat(self.ee[i], self.psi[i]) if self.is_weld[i] else self.ee[i]

    def _v_task(self, i):
        """Arm i's task velocity J_i qd_i (m_i,)."""
        return self.J[i] @ self.joint_rates[i]

    def _task_des(self, i):
        """Desired task position, velocity, acceleration of arm i (m_i each): its grasp point on
        the desired object path, and for a weld the object's desired angle plus the grasp angle."""
        if not self.is_weld[i]:
            return self.ee_des[i], self.ee_vel_des[i], self.ee_acc_des[i]
        ang = self._P.arm(i, "angle")
        return (ca.vertcat(self.ee_des[i], self.pose_des[2] + ang), ca.vertcat(self.ee_vel_des[i], self.twist_des[2]),
                ca.vertcat(self.ee_acc_des[i], self.accel_des[2]))

    def _terms(self, i):
        """(Lambda, J_bar^T, N^T) of arm i: square arms Lambda = J^-T H J^-1 (J_bar^T = J^-T,
        N^T None); redundant arms the dynamically consistent ones."""
        if i not in self._lam:
            a = self.arms[i]
            if not self.redundant[i]:
                Jinv, _ = M.inv_small(a.Jc)
                self._lam[i] = (Jinv.T @ a.H @ Jinv, Jinv.T, None, Jinv)
            else:
                X = M.ldl_solve(a.H, a.Jc.T)
                Lam, _ = M.inv_small(a.Jc @ X)
                JbT = Lam @ X.T
                NT = ca.SX.eye(self._P.arms[i].n) - a.Jc.T @ JbT
                self._lam[i] = (Lam, JbT, NT, None)
        return self._lam[i]

    def _Lambda(self, i):
        """Arm i's task-space inertia (m_i x m_i): (J H^-1 J^T)^-1."""
        return self._terms(i)[0]

    def _J_bar_T(self, i):
        """Transpose of arm i's dynamically consistent inverse, Lambda J H^-1 (m_i x n_i)."""
        return self._terms(i)[1]

    def _null_T(self, i):
        """Arm i's null-space projector of torques N^T = I - J^T J_bar^T (n_i x n_i); only for a
        redundant arm (more joints than task dimensions)."""
        if not self.redundant[i]:
            raise LawError(f"{self._law.path}: c.null_T({i}): arm {i + 1} is not redundant "
                           f"(check c.redundant[{i}] first)")
        return self._terms(i)[2]

    def _mu(self, i):
        """Arm i's task-space bias mu = J_bar^T C - Lambda Jdot qd (m_i,): with it,
        Lambda xdd + mu = J_bar^T tau - f."""
        Lam, JbT, _, Jinv = self._terms(i)
        a = self.arms[i]
        if Jinv is not None:
            return Jinv.T @ a.C - Lam @ a.Jdqc
        return JbT @ a.C - Lam @ a.Jdqc

    def posture_torque(self, i, Kp, Kd):
        """Joint-space posture impedance of arm i: Kp (q0_i - q_i) - Kd qd_i (n_i,) [N m], q0 the
        joints at the run's start."""
        ai = self._P.arms[i]
        post = self.q0[ai.q_off:ai.q_off + ai.n]
        return Kp * (post - self.joints[i]) - Kd * self.joint_rates[i]

    def task_torque(self, i, acc, f, tau_null=None):
        """Torques (n_i,) that give arm i the task acceleration `acc` (m_i,) while its end-effector
        applies the wrench `f` (m_i,) on the object: H J^-1 (acc - Jdot qd) + C + J^T f for a
        square arm; C + J^T (Lambda (acc - Jdot qd) + f) + N^T tau_null for a redundant one
        (tau_null (n_i,), e.g. posture_torque; required there)."""
        a = self.arms[i]
        Lam, _, NT, Jinv = self._terms(i)
        if Jinv is not None:
            return a.H @ (Jinv @ (acc - a.Jdqc)) + a.C + a.Jc.T @ f
        if tau_null is None:
            raise LawError(f"{self._law.path}: c.task_torque({i}, ...): arm {i + 1} is redundant; pass "
                           f"tau_null (e.g. c.posture_torque({i}, Kp, Kd))")
        return a.C + a.Jc.T @ (Lam @ (acc - a.Jdqc) + f) + NT @ tau_null

    def arm_wrench(self, F, i):
        """Arm i's part (m_i,) of a stacked grasp-wrench vector F (nw,)."""
        o = self._P.arms[i].w_off
        return F[o:o + self._P.arms[i].m]

    def jacobian_transpose_times(self, f):
        """J_i^T f_i for every arm, stacked (n_joints,): the torques that apply the stacked grasp
        wrenches f (nw,) on the object."""
        return ca.vertcat(*[self.J[i].T @ self.arm_wrench(f, i) for i in range(self.n_arms)])


def law_function(fn_name: str, law: LawFile, structure, links) -> tuple[ca.Function, dict]:
    """The law's CasADi function (inputs LAW_INPUTS, outputs LAW_OUTPUTS) for one system, and
    its layout {sizes, states: [(name, size, anti_windup)], signals: [(name, size, unit, desc)]}.

    Raises
    ------
    LawError
        control() fails (with the law file's line), returns no 'tau', or a size or a name is
        wrong, or the output depends on a symbol the law may not use.
    """
    P = M.Params(structure)
    sizes = sizes_of(P, links)
    ni = sizes["n_internal"]
    nx = sum(resolve(d, sizes) for d in law.states)
    dims = {"t": 1, "dt": 1, "q": P.nq, "qd": P.nq, "F_c": 3, "f_meas": P.nw, "measuring": 1, "states": nx,
            "p": P.p.numel(), "params": len(law.params), "task": 9, "sched": 2 + 2 * ni, "q0": P.nj}
    sym = {k: (P.p if k == "p" else ca.SX.sym(k, v)) for k, v in dims.items()}
    c = Context(P, links, sym, law, sizes)
    try:
        with local_imports(law.path, law.modules):
            out = law.control(c)
    except LawError:
        raise
    except Exception as e:  # noqa: BLE001 - the user's code
        raise LawError(f"{law.path}: control(c) raised {type(e).__name__}: {e}{_where(e, law.path)}") from None
    known = ("tau", "states", "signals") + tuple(nm for nm, *_ in TARGETS)
    if not isinstance(out, dict) or "tau" not in out:
        raise LawError(f"{law.path}: control(c) must return a dict with 'tau' (and optionally "
                       f"{', '.join(repr(k) for k in known[1:])}), got {type(out).__name__}"
                       + (f" with keys {sorted(out)}" if isinstance(out, dict) else ""))
    bad = [k for k in out if k not in known]
    if bad:
        raise LawError(f"{law.path}: control(c) returned unknown keys {bad} (known: {', '.join(known)})")
    tau = _vector(out["tau"], P.nj, law, "'tau'", f"{P.nj} joint torques (one per joint, arm by arm)")
    st_out = out.get("states", {}) or {}
    if not isinstance(st_out, dict):
        raise LawError(f"{law.path}: control(c)['states'] must be a dict of state name: next value")
    unknown = [k for k in st_out if k not in {d.name for d in law.states}]
    if unknown:
        raise LawError(f"{law.path}: control(c)['states'] updates {unknown}, not declared in STATES "
                       f"(declared: {', '.join(d.name for d in law.states) or 'none'})")
    nxt = []
    for d in law.states:
        sz = resolve(d, sizes)
        nxt.append(_vector(st_out[d.name], sz, law, f"state {d.name!r}", f"{sz} values (STATES)")
                   if d.name in st_out else c.states[d.name])
    sg_out = out.get("signals", {}) or {}
    if not isinstance(sg_out, dict):
        raise LawError(f"{law.path}: control(c)['signals'] must be a dict of signal name: value")
    unknown = [k for k in sg_out if k not in {d.name for d in law.signals}]
    if unknown:
        raise LawError(f"{law.path}: control(c)['signals'] returns {unknown}, not declared in SIGNALS "
                       f"(declared: {', '.join(d.name for d in law.signals) or 'none'})")
    missing = [d.name for d in law.signals if d.name not in sg_out]
    if missing:
        raise LawError(f"{law.path}: SIGNALS declares {missing} but control(c)['signals'] does not return them")
    sigs = [_vector(sg_out[d.name], resolve(d, sizes), law, f"signal {d.name!r}", f"{resolve(d, sizes)} values (SIGNALS)")
            for d in law.signals]
    target = {}
    for nm, size, want in TARGETS:  # the law's own targets, else the task's and the schedule's
        sz = sizes.get(size, size)
        target[nm] = (_vector(out[nm], sz, law, repr(nm), f"{sz} {want}" if isinstance(size, str) else want)
                      if nm in out else getattr(c, nm))
    ee_des = ca.vertcat(*(c.grasp_points(target["pose_des"]) if "pose_des" in out else c.ee_des))
    task_des = ca.vertcat(target["pose_des"], target["twist_des"], target["accel_des"])
    outs = [tau, M.stack(nxt) if nxt else ca.SX(0, 1), ee_des, target["t_des"], M.stack(sigs) if sigs else ca.SX(0, 1),
            task_des]
    outs = [ca.densify(o) for o in outs]
    ins = [sym[k] for k in LAW_INPUTS]
    free = [str(s) for s in ca.symvar(ca.vertcat(*outs)) if not any(ca.depends_on(s, v) for v in ins if v.numel())]
    if free:
        raise LawError(f"{law.path}: the law's output depends on symbols that are not inputs of the law: {free} "
                       f"(create no ca.SX.sym in control(); use c.p[...] for parameters)")
    try:
        outs = ca.cse(outs)
    except AttributeError:
        pass
    fn = ca.Function(fn_name, ins, outs, list(LAW_INPUTS), list(LAW_OUTPUTS))
    layout = {"sizes": dims | {"tau": P.nj, "states_next": nx, "ee_des": 2 * P.n, "t_des": ni,
                               "signals": sum(resolve(d, sizes) for d in law.signals), "task_des": 9},
              "states": [[d.name, resolve(d, sizes), d.anti_windup] for d in law.states],
              "signals": [[d.name, resolve(d, sizes), d.unit, d.description] for d in law.signals],
              "uses_f_meas": bool(P.nw and ca.depends_on(ca.vertcat(*outs), sym["f_meas"]))}
    return fn, layout


def _vector(v, size, law, what, want):
    if isinstance(v, ca.MX):
        raise LawError(f"{law.path}: {what} is a CasADi MX expression; write the law with the SX values of c")
    if isinstance(v, (list, tuple)) and v and all(isinstance(x, (ca.SX, ca.DM)) for x in v):
        v = ca.vertcat(*[ca.vec(ca.SX(x)) for x in v])
    try:
        x = v if isinstance(v, ca.SX) else ca.SX(v)
    except (NotImplementedError, TypeError, RuntimeError, ValueError):
        raise LawError(f"{law.path}: {what} must be a CasADi SX expression or numbers, got {type(v).__name__}") from None
    if x.numel() != size or (x.shape[1] != 1 and x.shape[0] != 1):
        raise LawError(f"{law.path}: {what} has shape {x.shape[0]}x{x.shape[1]}, expected {want}")
    return ca.vec(x)
