"""Emit the C kernels of a spatial system into generated/<name>/, with a manifest and an input stamp.

Layout written for a spatial system `S` with grasp modes m (one letter per arm, R rigid / F flexible):

    generated/S/S.c          common kernels: grasp map, constraints, mass matrix, tip frames
    generated/S/S_<m>.c      per mode: forward dynamics (full coordinates, exact KKT), state
                             recovery, the RKMK4 step, the recorded outputs and the time loop
    generated/S/manifest.json

Every kernel takes the run-time parameter vector ``p`` in the order of
`coopdyn.model.spatial.spec.param_names` (the names users give to ``with_params``); it is mapped
inside the kernel onto the derivation's layout (`closed_chain.param_names`), an index shuffle
that costs nothing at run time. Coordinates (the contract of the system file):

    q  (nj + 7,)   joints of every arm in chain order, then the object's x, y, z [m] and its
                   scalar-first unit quaternion qw, qx, qy, qz
    qd (nj + 6,)   joint rates, then the object's centre-of-mass velocity and angular velocity,
                   both world frame
    y  (nz + nvz,) the minimal state (z, v) of `reduced`: z = (pose (7), kept joints), v =
                   (twist (6), kept joint rates); kept joints = the independent joints of the
                   rigid arms and every joint of the flexible arms, arm by arm
"""
from __future__ import annotations

import json
import shutil
import tempfile
from pathlib import Path

import casadi as ca

from coopdyn.model import stamp
from coopdyn.model.spatial import spec as sspec

from ..codegen import simd
from ..codegen.kernel import Kernel, finish
from . import closed_chain as cc
from . import dynamics as dyn
from . import grasp as gr
from . import reduced as rd
from . import so3

DERIVE_DIR = Path(__file__).resolve().parent.parent
TEMPLATES = Path(__file__).resolve().parent / "templates"
# Newton steps of the recoveries: from the user's guess (recover, called again until it converges),
# at the start of a step from the last step's converged joints, and per RK4 stage from the joints
# the dependent rates predict (reduced.py, predict=True; the step's end takes one).
K_RECOVER, K_START, K_STAGE = 8, 1, 2
NEWTON_TOL = 1e-12    # m, rad: the largest accepted loop-closure residual after a recovery
SNAP = 1e-9


def modes_for(spec) -> list[str]:
    own = "".join("R" if g == "rigid" else "F" for g in spec.grasps)
    return stamp.modes_for(spec.n_arms, own, [a.can_be_rigid for a in spec.arms])


def inputs_hash(spec) -> str:
    return stamp.inputs_hash(spec.name, spec.structure(), modes_for(spec), DERIVE_DIR, stamp.tool_versions())


def _stamp(h: str, what: str) -> str:
    return (f"/* coopdyn {stamp.__version__} generated file: DO NOT EDIT. {what}\n"
            f" * inputs hash {h}; `make generate` rebuilds it from derive/ and the system file. */\n")


def _codegen(kernels, c_name: str) -> str:
    cg = ca.CodeGenerator(c_name, {"with_header": False, "casadi_real": "double", "casadi_int": "long long int"})
    for k in kernels:
        cg.add(k.fn)
    with tempfile.TemporaryDirectory() as d:
        cg.generate(d + "/")
        return simd.patch_scalar((Path(d) / c_name).read_text())


def _entry(k: Kernel, file: str) -> dict:
    fn = k.fn
    return {"name": k.name, "file": file, "doc": k.doc,
            "inputs": [{"name": fn.name_in(i), "size": int(fn.nnz_in(i))} for i in range(fn.n_in())],
            "outputs": [{"name": fn.name_out(i), "size": int(fn.nnz_out(i))} for i in range(fn.n_out())],
            "n_instructions": int(fn.n_instructions()), "n_nodes": int(fn.n_nodes()),
            "work": {"arg": int(fn.sz_arg()), "res": int(fn.sz_res()), "iw": int(fn.sz_iw()), "w": int(fn.sz_w())}}


class _Plant:
    """The spec's chains, grasp kinds and the run-time -> derivation parameter map (SX)."""

    def __init__(self, spec):
        self.spec = spec
        self.chains = [a.chain for a in spec.arms]
        self.kinds = [a.grasp.kind for a in spec.arms]
        self.ns = [c.n for c in self.chains]
        self.nj = sum(self.ns)
        self.names = list(sspec.param_names(spec.arms))
        self.p = ca.SX.sym("p", len(self.names))
        self.P = self.cc_params(self.p)
        self.F = {f: self.P[a:a + s] for f, a, s in cc._layout(self.chains)}

    def cc_params(self, p):
        """The derivation's parameter vector (`closed_chain` layout) from the run-time one."""
        at = {nm: i for i, nm in enumerate(self.names)}
        g = lambda nm: p[at[nm]]  # noqa: E731
        parts = [g("gravity_x"), g("gravity_y"), g("gravity_z")]
        for i, n in enumerate(self.ns):
            a = f"arm{i + 1}."
            parts += [g(a + k) for k in ("base_x", "base_y", "base_z", "base_roll", "base_pitch", "base_yaw")]
            parts += [g(f"{a}joint_damping[{j + 1}]") for j in range(n)]
            parts += [g(f"{a}rotor_inertia[{j + 1}]") for j in range(n)]
            parts += [g(a + k) for k in ("grasp_x", "grasp_y", "grasp_z", "grasp_roll", "grasp_pitch", "grasp_yaw",
                                         "k", "d", "k_rot", "d_rot")]
        parts += [g("m_obj")] + [g(f"I_obj.{c}") for c in ("xx", "xy", "xz", "yy", "yz", "zz")]
        return ca.vertcat(*parts)

    def arm(self, i, qi, qdi):
        F = self.F
        terms = dyn.arm_terms(self.chains[i], snap=SNAP, name=f"arm{i}_terms")
        pt, Rt, J, Jdq, H, C = terms(qi, qdi, F[f"arm{i}.base_pos"], F[f"arm{i}.base_rpy"], F["gravity"],
                                     F[f"arm{i}.damping"], F[f"arm{i}.rotor"])
        return pt, ca.reshape(Rt, 3, 3).T, J, Jdq, H, C

    def object(self, q, qd):
        N = self.nj
        p, quat = q[N:N + 3], q[N + 3:N + 7]
        R = so3.quat_matrix(quat[0], quat[1:4])
        return p, R, qd[N:N + 3], qd[N + 3:N + 6]

    def grasp_points(self):
        return ca.vertcat(*[self.F[f"arm{i}.grasp_pos"] for i in range(len(self.ns))])


def _rowmajor(M):
    return ca.vec(M.T)


def common_kernels(name: str, pl: _Plant) -> list[Kernel]:
    spec, p = pl.spec, pl.p
    nj, nq, nv = pl.nj, pl.nj + 7, pl.nj + 6
    q, qd = ca.SX.sym("q", nq), ca.SX.sym("qd", nv)
    pose = ca.SX.sym("pose", 7)
    ks = []
    G, E, Eb, W, s = gr.grasp_expressions(pl.kinds, pose[0:3], pose[3:7], pl.grasp_points())
    ks.append(Kernel(f"{name}_grasp_map", finish(
        f"{name}_grasp_map", [pose, p], [_rowmajor(G), _rowmajor(E), _rowmajor(Eb), _rowmajor(W), _rowmajor(s.T)],
        ["pose", "p"], ["G", "E", "E_bar", "W", "s"]),
        "Grasp map G (6 x nw), internal-force basis E (nw x ni), E_bar (ni x nw) with t = E_bar w, "
        "W = [G; E_bar] and the grasp points s (n x 3, world) of an object pose; row-major."))

    pos, R, v, w = pl.object(q, qd)
    phis, rows_A, adq, tips_p, tips_R, Ms, cs = [], [], [], [], [], [], []
    at = 0
    for i, (n, kind) in enumerate(zip(pl.ns, pl.kinds)):
        qi, qdi = q[at:at + n], qd[at:at + n]
        pt, Rt, J, Jdq, H, C = pl.arm(i, qi, qdi)
        r = ca.mtimes(R, pl.F[f"arm{i}.grasp_pos"])
        phi = pt - (pos + r)
        A = ca.SX.zeros(6, nv)
        A[:, at:at + n] = J
        A[0:3, nj:nj + 3] = -ca.SX.eye(3)
        A[0:3, nj + 3:nj + 6] = so3.skew(r)
        A[3:6, nj + 3:nj + 6] = -ca.SX.eye(3)
        b = Jdq - ca.vertcat(so3.cross(w, so3.cross(w, r)), ca.SX.zeros(3))
        if kind == "weld":
            Rg = ca.mtimes(R, so3.rpy_matrix(pl.F[f"arm{i}.grasp_rpy"]))
            phi = ca.vertcat(phi, so3.log_rotation(ca.mtimes(Rt, Rg.T)))
        rows = 6 if kind == "weld" else 3
        phis.append(phi)
        rows_A.append(A[:rows, :])
        adq.append(b[:rows])
        tips_p.append(pt)
        tips_R.append(_rowmajor(Rt))
        Ms.append(H)
        cs.append(C)
        at += n
    ks.append(Kernel(f"{name}_constraints", finish(
        f"{name}_constraints", [q, qd, p], [ca.vertcat(*phis), _rowmajor(ca.vertcat(*rows_A)), ca.vertcat(*adq)],
        ["q", "qd", "p"], ["phi", "A", "Adot_qd"]),
        "Grasp constraints of every arm as if rigid: phi (nw) = tip minus grasp point [m] (and for a "
        "weld log(R_t R_g^T) [rad]), A (nw x nv) with A qd the velocity residual, Adot qd (nw)."))
    m = pl.F["object.m"]
    ib = pl.F["object.I_b"]
    Ib = ca.vertcat(ca.horzcat(ib[0], ib[1], ib[2]), ca.horzcat(ib[1], ib[3], ib[4]), ca.horzcat(ib[2], ib[4], ib[5]))
    I = ca.mtimes(ca.mtimes(R, Ib), R.T)
    M = ca.diagcat(*Ms, m * ca.SX.eye(3), I)
    c = ca.vertcat(*cs, -m * pl.F["gravity"], so3.cross(w, ca.mtimes(I, w)))
    ks.append(Kernel(f"{name}_mass", finish(f"{name}_mass", [q, qd, p], [_rowmajor(M), c], ["q", "qd", "p"], ["M", "c"]),
                     "Unconstrained mass matrix M (nv x nv: the arms' H with rotor inertias, the object's "
                     "m 1 and world-frame inertia) and c (nv) with M qdd + c = (tau, wrench) + constraint forces."))
    ks.append(Kernel(f"{name}_tips", finish(f"{name}_tips", [q, p], [ca.vertcat(*tips_p), ca.vertcat(*tips_R)],
                                            ["q", "p"], ["pos", "R"]),
                     "Tip frames: positions (n x 3) [m] and rotation matrices (n x 9, row-major), world frame."))
    return ks


def mode_kernels(name: str, pl: _Plant, mode: str) -> tuple[list[Kernel], rd.Layout, dict]:
    spec, p = pl.spec, pl.p
    nj, nq, nv = pl.nj, pl.nj + 7, pl.nj + 6
    pre = f"{name}_{mode}"
    independent = [a.independent_joints if m == "R" else None for a, m in zip(spec.arms, mode)]
    red = {K: rd.reduced(pl.chains, pl.kinds, mode, independent, K=K, K_stage=K_STAGE, tol=NEWTON_TOL,
                         snap=SNAP, prefix=f"{pre}_r{K}", predict=True, with_step=K == K_START)
           for K in (K_RECOVER, K_START)}
    L = red[K_RECOVER]["layout"]
    fd = cc.closed_chain(pl.chains, pl.kinds, mode, name=f"{pre}_cc", snap=SNAP)
    q, qd, tau, wrench = ca.SX.sym("q", nq), ca.SX.sym("qd", nv), ca.SX.sym("tau", nj), ca.SX.sym("wrench", 6)
    z, v = ca.SX.sym("z", 7 + L.Z), ca.SX.sym("v", 6 + L.Z)
    qdep, h = ca.SX.sym("qdep_warm", L.D), ca.SX.sym("h")
    P = pl.P
    ks = []

    qdd, gw, energy, power = fd(q, qd, tau, wrench, P)
    quat = q[nj + 3:nj + 7]
    G, E, Eb, W, s = gr.grasp_expressions(pl.kinds, q[nj:nj + 3], quat, pl.grasp_points())
    t = ca.mtimes(Eb, gw)
    ks.append(Kernel(f"{pre}_fd", finish(f"{pre}_fd", [q, qd, tau, wrench, p], [qdd, gw, t, energy, power],
                                         ["q", "qd", "tau", "wrench", "p"], ["qdd", "f", "t", "energy", "power"]),
                     "Forward dynamics in full coordinates (exact KKT): qdd (nv), the stacked grasp wrenches "
                     "f (nw, arm on object, world frame; force then moment about the grasp point), the "
                     "internal forces t (ni), energy [J] and power [W]."))
    r8 = red[K_RECOVER]
    d, res, piv, ok = r8["recover"](z, qdep, P)
    ks.append(Kernel(f"{pre}_recover", finish(f"{pre}_recover", [z, qdep, p], [d, res, piv, ok],
                                              ["z", "qdep_warm", "p"], ["qdep", "residual", "pivot", "ok"]),
                     f"{K_RECOVER} Newton steps of the rigid arms' dependent joints from qdep_warm: qdep (D), "
                     f"residual and smallest QR pivot per rigid arm, ok."))
    for K, kname in ((K_RECOVER, "full_state"), (K_START, "start_state")):
        outs = red[K]["full_state"](z, v, qdep, P)
        ks.append(Kernel(f"{pre}_{kname}", finish(f"{pre}_{kname}", [z, v, qdep, p], list(outs),
                                                  ["z", "v", "qdep_warm", "p"],
                                                  ["q", "qd", "qdep", "residual", "pivot", "ok"]),
                         f"Full (q, qd) of a minimal state after {K} Newton step(s) from qdep_warm, with "
                         f"the recovered qdep, residual, pivot and ok."))
    outs = red[K_START]["step"](z, v, qdep, tau, wrench, P, h)
    ks.append(Kernel(f"{pre}_step", finish(f"{pre}_step", [z, v, qdep, tau, wrench, p, h], list(outs),
                                           ["z", "v", "qdep_warm", "tau", "wrench", "p", "h"],
                                           ["z_next", "v_next", "qdep", "residual", "pivot", "ok"]),
                     "One RKMK4 step of h [s], torques and wrench held: the next minimal state, the "
                     "dependent joints at its end, the worst residual and pivot of its recoveries, ok."))

    def record(q_, qd_):
        """What a time loop records at a full state: the dynamics, the grasps' residual, each tip's gap."""
        qdd_, gw_, energy_, power_ = fd(q_, qd_, tau, wrench, P)
        pos, R = q_[nj:nj + 3], so3.quat_matrix(q_[nj + 3], q_[nj + 4:nj + 7])
        _, _, Eb_, _, _ = gr.grasp_expressions(pl.kinds, pos, q_[nj + 3:nj + 7], pl.grasp_points())
        phis, gaps, at = [], [], 0
        for i, (n, kind) in enumerate(zip(pl.ns, pl.kinds)):
            pt, Rt, *_ = pl.arm(i, q_[at:at + n], qd_[at:at + n])
            gap = pt - (pos + ca.mtimes(R, pl.F[f"arm{i}.grasp_pos"]))
            gaps.append(ca.norm_2(gap))
            if mode[i] == "R":
                phis.append(ca.mmax(ca.fabs(gap)))
                if kind == "weld":
                    Rg = ca.mtimes(R, so3.rpy_matrix(pl.F[f"arm{i}.grasp_rpy"]))
                    phis.append(ca.mmax(ca.fabs(so3.log_rotation(ca.mtimes(Rt, Rg.T)))))
            at += n
        resid_ = ca.mmax(ca.vertcat(*phis)) if phis else ca.SX(0)
        return [qdd_, gw_, ca.mtimes(Eb_, gw_), resid_, energy_, power_, ca.vertcat(*gaps)]

    rec_names = ["qdd", "f", "t", "residual", "energy", "power", "gap"]
    ks.append(Kernel(f"{pre}_outputs", finish(f"{pre}_outputs", [q, qd, tau, wrench, p], record(q, qd),
                                              ["q", "qd", "tau", "wrench", "p"], rec_names),
                     "What the time loop records: qdd, grasp wrenches f, internal forces t, the rigid grasps' "
                     "largest residual [m or rad] recomputed from q, energy, power and each tip's distance "
                     "from its grasp point [m]."))
    adv = red[K_START]["advance"](z, v, qdep, tau, wrench, P, h)
    ks.append(Kernel(f"{pre}_advance", finish(
        f"{pre}_advance", [z, v, qdep, tau, wrench, p, h], list(adv[:6]) + list(adv[8:10]) + record(adv[6], adv[7]),
        ["z", "v", "qdep_warm", "tau", "wrench", "p", "h"],
        ["z_next", "v_next", "qdep", "residual", "pivot", "ok", "q_next", "qd_next"] + [f"start_{x}" for x in rec_names]),
        "The time loop's step: `step` from a start whose qdep_warm is converged (its first stage "
        "checks it), the full state at the step's end (q_next, qd_next), and `outputs` at its start "
        "(sharing the first stage's dynamics)."))
    return ks, L, {"nz": 7 + L.Z, "nvz": 6 + L.Z, "nd": L.D, "n_rigid": len(L.rigid())}


def simulate_args(nj, nq, nv, nw, ni, n, ny, n_params) -> list:
    """The joint-PD loop's arguments (templates/loop.c), as `coopdyn.model.loops.Loop` binds them."""
    return [["y0", "f64*", ny], ["qref0", "f64*", nj], ["p", "f64*", n_params], ["w_ext", "f64*", 6],
            ["tau_bias", "f64*", nj], ["kp", "f64*", nj], ["kd", "f64*", nj], ["q_hold", "f64*", nj],
            ["tau_max", "f64*", nj], ["dt", "f64", 1], ["n_steps", "i64", 1], ["every", "i64", 1],
            ["sing_tol", "f64", 1], ["rec_t", "f64*", "rows"], ["rec_q", "f64*", f"rows*{nq}"],
            ["rec_qd", "f64*", f"rows*{nv}"], ["rec_qdd", "f64*", f"rows*{nv}"], ["rec_tau", "f64*", f"rows*{nj}"],
            ["rec_f", "f64*", f"rows*{nw}"], ["rec_int", "f64*", f"rows*{ni}"], ["rec_res", "f64*", "rows"],
            ["rec_energy", "f64*", "rows"], ["rec_power", "f64*", "rows"], ["rec_gap", "f64*", f"rows*{n}"],
            ["y_final", "f64*", ny], ["info", "i64*", 4], ["fail", "f64*", 2]]


def generate(spec, out_root: Path, replace: bool = True) -> Path:
    """Write generated/<name>/ for a spatial spec and return that directory (deterministic).

    Parameters
    ----------
    spec : SpatialSpec
    out_root : path
        The folder that holds one folder per system.
    replace : bool
        False keeps a folder another process put there first.

    Returns
    -------
    Path
        ``out_root / spec.name``.
    """
    name = spec.name
    h = inputs_hash(spec)
    pl = _Plant(spec)
    n, nj = spec.n_arms, pl.nj
    nq, nv = nj + 7, nj + 6
    nw = sum(sspec.N_CONSTRAINTS[k] for k in pl.kinds)
    ni = len(gr.internal_names(pl.kinds))
    out = Path(out_root) / name
    Path(out_root).mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{name}.", suffix=".tmp", dir=out_root))
    entries = []
    common = common_kernels(name, pl)
    fname = f"{name}.c"
    (tmp / fname).write_text(_stamp(h, f"Common kernels of spatial system '{name}'.") + _codegen(common, fname))
    entries += [_entry(k, fname) for k in common]
    template = (TEMPLATES / "loop.c").read_text()
    modes = {}
    for mode in modes_for(spec):
        ks, L, sz = mode_kernels(name, pl, mode)
        pre = f"{name}_{mode}"
        fname = f"{pre}.c"
        work = {key: max(getattr(k.fn, f"sz_{key}")() for k in ks) for key in ("arg", "res", "iw", "w")}
        dep_index = [a["q"].start + j for a in L.arms for j in a["dep"]]
        kept_index = [a["q"].start + j for a in L.arms for j in a["kept"]]
        subs = {"@PRE@": pre, "@NA@": n, "@NJ@": nj, "@NQ@": nq, "@NV@": nv, "@NF@": nw, "@NL@": ni,
                "@NZ@": sz["nz"], "@NVZ@": sz["nvz"], "@ND@": sz["nd"], "@NR@": sz["n_rigid"],
                "@DEPIDX@": ", ".join(map(str, dep_index)) or "0",
                "@RIGIDARM@": ", ".join(str(i) for i, _ in L.rigid()) or "0",
                "@TOL@": repr(NEWTON_TOL),
                "@WORK_W@": max(work["w"], 1), "@WORK_IW@": work["iw"],
                "@WORK_ARG@": max(work["arg"], 9), "@WORK_RES@": max(work["res"], 9)}
        loop = template
        for key, val in subs.items():
            loop = loop.replace(key, str(val))
        (tmp / fname).write_text(_stamp(h, f"Kernels of spatial system '{name}', grasps {mode}.")
                                 + _codegen(ks, fname) + "\n" + loop)
        entries += [_entry(k, fname) for k in ks]
        ny = sz["nz"] + sz["nvz"]
        modes[mode] = {"file": fname, "sources": [fname], "nz": sz["nz"], "nvz": sz["nvz"], "nd": sz["nd"],
                       "flexible_arms": [i for i, m in enumerate(mode) if m == "F"],
                       "kept_index": kept_index, "dep_index": dep_index,
                       "rigid_arms": [i for i, _ in L.rigid()],
                       "simulate": f"{pre}_simulate",
                       "simulate_loop": {"symbol": f"{pre}_simulate",
                                         "args": simulate_args(nj, nq, nv, nw, ni, n, ny, len(pl.names))},
                       "run": None, "batch": None, "stepper": None}
    manifest = {
        "manifest_version": stamp.MANIFEST_VERSION,
        "coopdyn_version": stamp.__version__,
        "family": "spatial",
        "system": name,
        "n_pairs": None,
        "base_inputs_hash": h,
        "inputs_hash": h,
        "structure": spec.structure(),
        "structure_hash": spec.structure_hash(),
        "system_file": Path(spec.source).name,
        "param_names": pl.names,
        "coordinate_names": spec.coordinate_names(),
        "links": [list(x) for x in gr.truss_lines(n)],
        "internal_names": list(gr.internal_names(pl.kinds)),
        "controllers": [],
        "laws": {},
        "newton": {"tol": NEWTON_TOL, "K_recover": K_RECOVER, "K_start": K_START, "K_stage": K_STAGE},
        "modes": modes,
        "kernels": entries,
        "tools": stamp.tool_versions(),
        "conventions": {
            "matrices": "row-major flattened",
            "q": "joints of every arm in chain order, then x, y, z, qw, qx, qy, qz (scalar-first unit quaternion)",
            "qd": "joint rates, then the object's centre-of-mass velocity and angular velocity, world frame",
            "y": "minimal state (z, v): z = (pose (7), kept joints), v = (twist (6), kept joint rates); kept "
                 "joints: the independent joints of the rigid arms, every joint of the flexible arms",
            "f": "wrench of arm i on the object, world frame: force (3), then for a weld the moment about the "
                 "grasp point (3)",
            "t": "internal forces (virtual linkage): tensions of the truss lines (positive pulling apart), then "
                 "internal moments at the welds",
        },
    }
    (tmp / "manifest.json").write_text(json.dumps(manifest, indent=1, sort_keys=True) + "\n")
    if replace:
        shutil.rmtree(out, ignore_errors=True)
    try:
        tmp.rename(out)
    except OSError:
        shutil.rmtree(tmp, ignore_errors=True)
        if not (out / "manifest.json").is_file():
            raise
    return out
