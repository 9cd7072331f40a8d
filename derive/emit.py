"""Emit the C kernels of a system into generated/<name>/, with a manifest and an input stamp.

Layout written for a system `S` with grasp modes m (one letter per arm, R rigid / F flexible):
    generated/S/S.c          common kernels (arm terms, constraints, mass matrix, grasp map)
    generated/S/S_<m>.c      per-mode kernels (fd, rhs, step, state, outputs) and the time loop
    generated/S/manifest.json
Every file carries the inputs hash: structure of the spec, the sources of derive/ and the tool
versions (never an absolute path), so a stale file is detectable.
"""
from __future__ import annotations

import json
import shutil
import tempfile
from pathlib import Path

import casadi as ca

from coopdyn.loop import signals
from coopdyn.model import stamp
from coopdyn.model.planar.spec import SystemSpec, coordinate_names, param_names

from .laws import emit_law
from .planar import kernels as K
from .laws import law as L
from .codegen import simd
from .codegen.simd import BATCH_PREAMBLE
from .codegen import stepper
from .planar.contact import PAIR_PARAMS
from .planar.task import PATH_PARAMS, WALL_PARAMS

DERIVE_DIR = Path(__file__).resolve().parent


# Kernels the batch loop needs in lane form (by name suffix).
BATCH_KERNELS = ("state", "cstep", "fmeas", "crecord")
def modes_for(spec: SystemSpec) -> list[str]:
    own = "".join("R" if g == "rigid" else "F" for g in spec.grasps)
    return stamp.modes_for(spec.n_arms, own, [a.can_be_rigid for a in spec.arms])


def laws_apply(spec: SystemSpec) -> bool:
    """The built-in laws (runtime/laws/*.py) need every arm able to hold its grasp rigidly (at
    least as many joints as grasp equations); other systems get the plant kernels and the
    joint-PD loop only."""
    return all(a.can_be_rigid for a in spec.arms)


def variant_name(name: str, n_pairs=None) -> str:
    """Folder and C prefix of a system's kernels: the system's name for the single legacy wall,
    `<name>_contacts<n>` for n wall/point pairs with friction (generated on demand)."""
    return name if n_pairs is None else f"{name}_contacts{int(n_pairs)}"


def inputs_hash(spec: SystemSpec, n_pairs=None) -> str:
    return stamp.inputs_hash(variant_name(spec.name, n_pairs), spec.structure(), modes_for(spec), DERIVE_DIR,
                             stamp.tool_versions())


def _stamp(h: str, what: str) -> str:
    return (f"/* coopdyn {stamp.__version__} generated file: DO NOT EDIT. {what}\n"
            f" * inputs hash {h}; `make generate` rebuilds it from derive/ and the system file. */\n")


def _codegen(kernels: list[K.Kernel], c_name: str) -> str:
    cg = ca.CodeGenerator(c_name, {"with_header": False, "casadi_real": "double",
                                    "casadi_int": "long long int"})
    for k in kernels:
        cg.add(k.fn)
    with tempfile.TemporaryDirectory() as d:
        cg.generate(d + "/")
        return simd.patch_scalar((Path(d) / c_name).read_text())


def _io(fn: ca.Function):
    ins = [{"name": fn.name_in(i), "size": int(fn.nnz_in(i))} for i in range(fn.n_in())]
    outs = [{"name": fn.name_out(i), "size": int(fn.nnz_out(i))} for i in range(fn.n_out())]
    return ins, outs


def _kernel_entry(k: K.Kernel, file: str) -> dict:
    ins, outs = _io(k.fn)
    return {"name": k.name, "file": file, "inputs": ins, "outputs": outs, "doc": k.doc,
            "n_instructions": int(k.fn.n_instructions()), "n_nodes": int(k.fn.n_nodes()),
            "work": {"arg": int(k.fn.sz_arg()), "res": int(k.fn.sz_res()),
                     "iw": int(k.fn.sz_iw()), "w": int(k.fn.sz_w())}}


def generate(spec: SystemSpec, out_root: Path, n_pairs=None, replace: bool = True) -> Path:
    """Write generated/<name>/ and return that directory (deterministic): name = the system's, or
    with n_pairs wall/point contact pairs (derive/planar/contact.py) `<system>_contacts<n_pairs>`.
    The files are written into a fresh temporary folder and renamed into place; replace=False keeps
    a folder another process put there first."""
    n, links = spec.n_arms, spec.links
    arms = spec.structure()["arms"]
    laws = laws_apply(spec)
    controllers = list(L.BUILTIN_LAWS) if laws else []
    h = inputs_hash(spec, n_pairs)
    name = variant_name(spec.name, n_pairs)
    nwp = K.contact_model(n_pairs)[0]
    out = Path(out_root) / name
    Path(out_root).mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{name}.", suffix=".tmp", dir=out_root))
    entries = []

    common = K.common_kernels(name, arms, links)
    fname = f"{name}.c"
    (tmp / fname).write_text(_stamp(h, f"Common kernels of system '{name}'.") + _codegen(common, fname))
    entries += [_kernel_entry(k, fname) for k in common]

    ctrl = K.control_kernels(name, arms, links, n_pairs) if laws else []
    ctrl_file = f"{name}_control.c"
    if laws:
        (tmp / ctrl_file).write_text(_stamp(h, f"Task environment and controllers of system '{name}'.")
                                     + _codegen(ctrl, ctrl_file))
    entries += [_kernel_entry(k, ctrl_file) for k in ctrl]
    layout = K.record_layout(arms, len(links), n_pairs)
    # the loop templates write the control part of the record row in this order (control_loop.c,
    # batch_loop.c): a reordered declaration (coopdyn.signals) must reorder them too
    want = ["pose_des", "vel_des", "acc_des", "ee_pos_des", "internal_des", "tau_cmd", "tau", "saturated"]
    if [nm for nm, _ in K.RECORD_CTRL] != want:
        raise RuntimeError(f"coopdyn.signals orders the record's control part {[nm for nm, _ in K.RECORD_CTRL]}; "
                           f"templates/control_loop.c and batch_loop.c write {want}: change them together")
    n_plant = sum(sz for nm, sz in layout[:len(K.RECORD_PLANT)])

    tdir = stepper.TEMPLATES
    common_t, template = (tdir / "run_common.c").read_text(), (tdir / "loop.c").read_text()
    ctemplate, btemplate = (tdir / "control_loop.c").read_text(), (tdir / "batch_loop.c").read_text()
    # lane versions of the task and law kernels: one file shared by every mode's batch library,
    # as <sys>_control.c is for the scalar ones
    ctrl_sx = [k for k in ctrl if k.fn.is_a("SXFunction")]
    ctrl_batch_file = f"{name}_control_batch.c"
    if laws:
        (tmp / ctrl_batch_file).write_text(
        _stamp(h, f"SIMD lane versions of the task and law kernels of system '{name}'.") + BATCH_PREAMBLE
        + "".join(simd.vector_kernel(k.fn, f"{k.name}_v", static=False) for k in ctrl_sx))
    ctrl_v = (f"/* Lane kernels of {ctrl_batch_file} (linked into the same library). */\n"
              + "".join(simd.vector_prototype(f"{k.name}_v", static=False) + ";\n" for k in ctrl_sx))
    P = K.M.Params(arms)
    ni = len(links) + len(P.welds)
    law_entries = {}
    for law in controllers:  # the built-in laws, as any law: a kernel file and a lane file each
        law_entries[law] = emit_law.generate_law(L.load_law_file(L.builtin_path(law)), name, arms, links,
                                                  tmp, h, builtin=True, batch_preamble=BATCH_PREAMBLE)
    sample_t = (tdir / "stepper_law_batch.c").read_text()
    modes = {}
    for mode in modes_for(spec):
        ks = K.mode_kernels(name, arms, links, mode) + K.contact_mode_kernels(name, arms, links, mode, n_pairs)
        pre = f"{name}_{mode}"
        fname = f"{pre}.c"
        work = {key: max(getattr(k.fn, f"sz_{key}")() for k in ks + ctrl) for key in ("arg", "res", "iw", "w")}
        subs = {"@PRE@": pre, "@SYS@": name, "@NA@": n, "@NQ@": P.nq, "@NZ@": K.nz_of(mode, P),
                "@NJ@": P.nj, "@NF@": P.nw,
                "@ARMOF@": ", ".join(str(i) for i, a in enumerate(P.arms) for _ in range(a.n)),
                "@WOFF@": ", ".join(str(a.w_off) for a in P.arms),
                "@NL@": ni, "@NP@": len(param_names(arms)),
                "@RIGID@": ", ".join("1" if m == "R" else "0" for m in mode),
                "@NREC@": sum(sz for _, sz in layout), "@NPLANT@": n_plant, "@NMET@": len(K.metric_names(n)),
                "@NSCH@": 2 + 2 * ni, "@NPP@": len(PATH_PARAMS), "@NWP@": nwp, "@NPAIR@": n_pairs or 1,
                "@WORK_W@": max(work["w"], 1), "@WORK_IW@": work["iw"],
                "@WORK_ARG@": max(work["arg"], 9), "@WORK_RES@": max(work["res"], 9),
                "@TASK_EVAL@": (tdir / "task_eval.c").read_text() if laws else "",
                "@RECORD_DEFS@": signals.c_defines(pre, layout)}
        protos = "".join(f"int {k.name}(const casadi_real** arg, casadi_real** res, casadi_int* iw, "
                         f"casadi_real* w, int mem);\n" for k in ctrl)
        loops = common_t + template
        if laws:
            loops += "\n/* Kernels of " + ctrl_file + " (compiled into the same library). */\n" + protos + ctemplate
        loops += stepper.scalar(ks)  # coopdyn.Stepper (derive/codegen/stepper.py)
        for key, val in subs.items():
            loops = loops.replace(key, str(val))
        (tmp / fname).write_text(_stamp(h, f"Kernels of system '{name}', grasps {mode}.")
                                 + _codegen(ks, fname) + "\n" + loops)
        entries += [_kernel_entry(k, fname) for k in ks]
        nz = K.nz_of(mode, P)
        flex = K.flex_arms(mode)
        step = {"sizes": stepper.sizes(ks), "init": f"{pre}_stepper_init", "step": f"{pre}_stepper_step",
                "observe": f"{pre}_stepper_observe"}
        sim = {"symbol": f"{pre}_simulate", "args": simulate_args(P, nz, ni)}
        if not laws:
            modes[mode] = {"file": fname, "sources": [fname], "nz": nz, "flexible_arms": flex,
                           "simulate": f"{pre}_simulate", "simulate_loop": sim, "run": None, "batch": None,
                           "stepper": step}
            continue
        bname = f"{pre}_batch.c"
        batch = BATCH_PREAMBLE + "".join(simd.vector_kernel(k.fn, f"{k.name}_v") for k in ks
                                         if k.name.split("_")[-1] in BATCH_KERNELS) + ctrl_v + common_t
        batch += btemplate
        batch += stepper.lanes(ks) + stepper.law_sample(ks, sample_t)  # coopdyn.Stepper over lanes
        batch += f"\nCASADI_SYMBOL_EXPORT int {pre}_batch_lanes(void) {{ return CD_LANES; }}\n"
        for key, val in subs.items():
            batch = batch.replace(key, str(val))
        (tmp / bname).write_text(_stamp(h, f"SIMD batch loops of system '{name}', grasps {mode}.") + batch)
        modes[mode] = {"file": fname, "sources": [fname, ctrl_file], "nz": nz,
                       "flexible_arms": flex, "simulate": f"{pre}_simulate", "simulate_loop": sim,
                       "stepper": step | {"init_v": f"{pre}_stepper_init_v", "step_v": f"{pre}_stepper_step_v",
                                          "observe_v": f"{pre}_stepper_observe_v",
                                          "law_sample_v": f"{pre}_law_sample_v"},
                       "task_eval": f"{pre}_task_eval",
                       "run": {"symbol": f"{pre}_law_run", "args": loop_args("run", P, nz, layout, nwp)},
                       "batch": {"sources": [bname, ctrl_batch_file], "lanes": f"{pre}_batch_lanes",
                                 "symbol": f"{pre}_law_batch", "args": loop_args("batch", P, nz, layout, nwp)}}

    manifest = {
        "manifest_version": stamp.MANIFEST_VERSION,
        "coopdyn_version": stamp.__version__,
        "system": name,
        "n_pairs": n_pairs,
        "base_inputs_hash": inputs_hash(spec) if n_pairs is not None else h,
        "inputs_hash": h,
        "structure": spec.structure(),
        "structure_hash": spec.structure_hash(),
        "system_file": Path(spec.source).name,
        "param_names": list(param_names(arms)),
        "coordinate_names": coordinate_names([a["n_links"] for a in arms]),
        "controllers": controllers,
        "laws": law_entries,
        "schedule_names": ["t_switch", "t_ramp"] + [f"t_des_a{k + 1}" for k in range(ni)]
                          + [f"t_des_b{k + 1}" for k in range(ni)],
        "path_param_names": list(PATH_PARAMS),
        "wall_param_names": (list(WALL_PARAMS) if n_pairs is None else
                             [f"{nm}{k + 1}" for k in range(n_pairs) for nm in PAIR_PARAMS]),
        "record_layout": [[nm, sz] for nm, sz in layout],
        "metric_names": K.metric_names(n),
        "modes": modes,
        "kernels": entries,
        "tools": stamp.tool_versions(),
        "conventions": {
            "matrices": "row-major flattened",
            "q": "theta_i1 (absolute), theta_ij (relative to link j-1) per arm, then x, y, phi",
            "y": "minimal state (z, zdot), z = (x, y, phi, independent joints of rigid arms, joints of "
                 "flexible arms)",
            "f": "wrench of end-effector i on the object, world frame: (fx, fy) per point grasp, "
                 "(fx, fy, m) per weld",
            "t": "internal forces: virtual-link tensions (positive pulling apart), then one internal "
                 "moment per weld",
        },
    }
    (tmp / "manifest.json").write_text(json.dumps(manifest, indent=1, sort_keys=True) + "\n")
    if replace:
        shutil.rmtree(out, ignore_errors=True)
    try:
        tmp.rename(out)
    except OSError:  # replace=False and another process's folder is there: keep it
        shutil.rmtree(tmp, ignore_errors=True)
        if not (out / "manifest.json").is_file():
            raise
    return out


# The compiled loops' arguments (bound by coopdyn.loops with these types, checked once at load):
# name, C type, and the number of values an array holds per run (per member in a batch; strings are
# resolved at run time: "law.nlp" the law's parameters, "rows" record rows, "rows*nrec" the record,
# nrec = the manifest's record_layout plus the law's signals).
def loop_args(kind: str, P, nz: int, layout, nwp: int) -> list:
    nl = dict(layout)["internal"]
    run = [["law", "law", 1], ["y0", "f64*", 2 * nz], ["qref0", "f64*", P.nj], ["p", "f64*", P.p.numel()],
           ["lp", "f64*", "law.nlp"], ["sched", "f64*", 2 + 2 * nl], ["task_data", "f64*", "ntask"],
           ["wp", "f64*", nwp], ["w_ext", "f64*", 3], ["tau_max", "f64*", P.nj]]
    if kind == "run":
        return run + [["dt", "f64", 1], ["n_steps", "i64", 1], ["n_sub", "i64", 1], ["every", "i64", 1],
                      ["sing_tol", "f64", 1], ["measure_forces", "i64", 1], ["rec_t", "f64*", "rows"],
                      ["rec", "f64*", "rows*nrec"], ["sat_time", "f64*", P.nj], ["y_final", "f64*", 2 * nz],
                      ["info", "i64*", 4], ["mpar", "f64*", 6], ["metrics", "f64*", len(K.metric_names(P.n))],
                      ["sens", "sens", 1]]
    return ([["law", "law", 1], ["n_mem", "i64", 1]] + run[1:6] + [["ntask", "i64", 1]] + run[6:]
            + [["measure", "i64*", 1], ["mpar", "f64*", 6], ["dt", "f64", 1], ["n_steps", "i64", 1],
               ["n_sub", "i64", 1], ["every", "i64", 1], ["sing_tol", "f64", 1], ["rec_rows", "i64", 1],
               ["rec_t", "f64*", "rows"], ["rec", "f64*", "rows*nrec"], ["sat_time", "f64*", P.nj],
               ["y_final", "f64*", 2 * nz], ["info", "i64*", 4], ["metrics", "f64*", len(K.metric_names(P.n))],
               ["sens", "sens", 1]])


def simulate_args(P, nz: int, ni: int) -> list:
    """The joint-PD loop's arguments (templates/loop.c), as loop_args."""
    nj, nq = P.nj, P.nq
    return [["y0", "f64*", 2 * nz], ["qref0", "f64*", nj], ["p", "f64*", P.p.numel()], ["w_ext", "f64*", 3],
            ["tau_bias", "f64*", nj], ["kp", "f64*", nj], ["kd", "f64*", nj], ["q_hold", "f64*", nj],
            ["tau_max", "f64*", nj], ["dt", "f64", 1], ["n_steps", "i64", 1], ["every", "i64", 1],
            ["sing_tol", "f64", 1], ["rec_t", "f64*", "rows"], ["rec_q", "f64*", f"rows*{nq}"],
            ["rec_qd", "f64*", f"rows*{nq}"], ["rec_qdd", "f64*", f"rows*{nq}"], ["rec_tau", "f64*", f"rows*{nj}"],
            ["rec_f", "f64*", f"rows*{P.nw}"], ["rec_int", "f64*", f"rows*{ni}"], ["rec_res", "f64*", "rows"],
            ["rec_energy", "f64*", "rows"], ["rec_power", "f64*", "rows"], ["rec_gap", "f64*", f"rows*{P.n}"],
            ["y_final", "f64*", 2 * nz], ["info", "i64*", 4]]
