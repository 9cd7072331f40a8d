"""Test support for the spatial family: the bundled arms as Pinocchio models, a `Chain` built from
a Pinocchio model (until the URDF reader exists), and the arm terms computed by Pinocchio as the
independent reference of `coopdyn_derive.spatial.dynamics`.

Run as a script it prints the measurement of the derivation (instruction counts for both
parameter modes, and the time of one call of the compiled C):

    .venv/bin/python tests/spatial_reference.py
"""
from __future__ import annotations

import ctypes
import os
import subprocess
import sys
import tempfile
import time
from importlib import resources

import numpy as np
import pinocchio as pin

from coopdyn.model.spatial.chain import Body, Chain, Joint

# The bundled arms: URDF file, base link, tip frame, joints locked (at zero) off the chain.
ARMS = {
    "panda": ("panda.urdf", "panda_link0", "panda_hand", ("panda_finger_joint1", "panda_finger_joint2")),
    "ur5": ("ur5_robot.urdf", "base_link", "tool0", ()),
}


def urdf_path(file_name):
    """The bundled URDF file (runtime/systems/urdf), as a path string."""
    return str(resources.files("coopdyn.systems") / "urdf" / file_name)


def arm_model(arm):
    """(model, base_frame, tip_frame, source): the bundled arm as a Pinocchio model, off-chain
    joints locked at zero with ``pin.buildReducedModel``."""
    file_name, base, tip, locked = ARMS[arm]
    path = urdf_path(file_name)
    model = pin.buildModelFromUrdf(path)
    if locked:
        ids = [model.getJointId(nm) for nm in locked]
        model = pin.buildReducedModel(model, ids, pin.neutral(model))
    return model, base, tip, path


def chain_from_pinocchio(model, tip_frame_name, base_frame_name=None, source="pinocchio model", locked=()):
    """A `Chain` read off a Pinocchio model of a serial arm (fixed base, one-dof joints).

    Assumptions (checked where possible): the joints form a single chain 1 -> n (joint i's parent
    is i - 1); every joint is one-dof revolute or prismatic (not a continuous joint, which
    Pinocchio models with nq = 2), its axis being read from its motion subspace; Pinocchio's joint
    frame is the URDF joint's frame (true of ``buildModelFromUrdf``), so ``jointPlacements`` are
    the Chain's ``origin``s with fixed joints merged in; ``model.inertias[i]`` (mass, lever = com
    in joint i's frame, rotational inertia about the com in joint i's axes) is everything joint i
    moves up to the next movable joint, with ``buildReducedModel``'s merge of the locked joints'
    bodies standing in for the URDF reader's; the base frame is fixed to the universe; the tip frame
    hangs off the last joint.

    Parameters
    ----------
    model : pinocchio.Model
    tip_frame_name : str
        Frame of the tip (its parent joint must be the last joint).
    base_frame_name : str, optional
        Frame of ``base_link`` (default: the universe itself).
    source : str
        Recorded as ``Chain.source``.
    locked : tuple of str
        Recorded as ``Chain.locked``.

    Returns
    -------
    Chain

    Raises
    ------
    ValueError
        When one of the checked assumptions does not hold.
    """
    n = model.njoints - 1
    problems = [f"joint {model.names[i]!r}: parent {model.parents[i]}, expected {i - 1}"
                for i in range(1, n + 1) if model.parents[i] != i - 1]
    problems += [f"joint {model.names[i]!r}: nq = {model.joints[i].nq}, nv = {model.joints[i].nv}, expected 1, 1"
                 for i in range(1, n + 1) if (model.joints[i].nq, model.joints[i].nv) != (1, 1)]
    if not model.existFrame(tip_frame_name):
        problems.append(f"tip frame {tip_frame_name!r} not in the model")
    if base_frame_name is not None and not model.existFrame(base_frame_name):
        problems.append(f"base frame {base_frame_name!r} not in the model")
    if problems:
        raise ValueError(f"{source}: " + "; ".join(problems))
    tip_frame = model.frames[model.getFrameId(tip_frame_name)]
    if tip_frame.parentJoint != n:
        raise ValueError(f"{source}: tip frame {tip_frame_name!r} hangs off joint {tip_frame.parentJoint}, expected {n}")
    oMb = pin.SE3.Identity()
    if base_frame_name is not None:
        base_frame = model.frames[model.getFrameId(base_frame_name)]
        if base_frame.parentJoint != 0:
            raise ValueError(f"{source}: base frame {base_frame_name!r} moves (joint {base_frame.parentJoint})")
        oMb = base_frame.placement
    data = model.createData()
    pin.forwardKinematics(model, data, pin.neutral(model))
    joints = []
    for i in range(1, n + 1):
        S = np.asarray(data.joints[i].S).reshape(6)  # Pinocchio's order: linear, angular
        if np.allclose(S[:3], 0) and np.isclose(np.linalg.norm(S[3:]), 1):
            kind, axis = "revolute", S[3:]
        elif np.allclose(S[3:], 0) and np.isclose(np.linalg.norm(S[:3]), 1):
            kind, axis = "prismatic", S[:3]
        else:
            raise ValueError(f"{source}: joint {model.names[i]!r} has motion subspace {S}, expected a pure rotation or translation")
        placement = model.jointPlacements[i] if i > 1 else oMb.inverse() * model.jointPlacements[i]
        inert = model.inertias[i]
        body = Body(float(inert.mass), np.array(inert.lever, dtype=float), np.array(inert.inertia, dtype=float))
        iq, iv = model.idx_qs[i], model.idx_vs[i]
        joints.append(Joint(name=model.names[i], type=kind, origin=np.array(placement.homogeneous), axis=np.array(axis),
                            body=body, lower=float(model.lowerPositionLimit[iq]), upper=float(model.upperPositionLimit[iq]),
                            effort=float(model.effortLimit[iv]), velocity=float(model.velocityLimit[iv]),
                            damping=float(model.damping[iv])))
    return Chain(source=source, base_link=base_frame_name or model.names[0], tip_link=tip_frame_name,
                 joints=tuple(joints), tip=np.array(tip_frame.placement.homogeneous), locked=tuple(locked))


def arm_chain(arm):
    """(chain, model, base_frame, tip_frame) of a bundled arm."""
    model, base, tip, path = arm_model(arm)
    chain = chain_from_pinocchio(model, tip, base, source=os.path.basename(path), locked=ARMS[arm][3])
    return chain, model, base, tip


def random_arm_model(rng, n=6):
    """A Pinocchio model of a serial arm with random joint placements (no quarter turns), joint
    types drawn from coordinate-axis and unaligned revolute and prismatic joints, random inertias,
    a base frame off the universe's origin and a tip frame off the last joint.

    Returns
    -------
    (model, base_frame, tip_frame)
    """
    def placement(scale=0.3):
        return pin.SE3(pin.rpy.rpyToMatrix(*rng.uniform(-np.pi, np.pi, 3)), rng.normal(0, scale, 3))

    def unit():
        a = rng.normal(size=3)
        return a / np.linalg.norm(a)

    kinds = [lambda: pin.JointModelRX(), lambda: pin.JointModelRY(), lambda: pin.JointModelRZ(),
             lambda: pin.JointModelRevoluteUnaligned(*unit()), lambda: pin.JointModelPX(),
             lambda: pin.JointModelPrismaticUnaligned(*unit())]
    model = pin.Model()
    parent = 0
    for i in range(n):
        # revolute joints mostly, a prismatic one now and then
        k = int(rng.choice(len(kinds), p=[0.2, 0.2, 0.2, 0.2, 0.1, 0.1]))
        parent = model.addJoint(parent, kinds[k](), placement(), f"joint{i + 1}")
        A = rng.normal(size=(3, 3))
        model.appendBodyToJoint(parent, pin.Inertia(float(rng.uniform(0.5, 3.0)), rng.normal(0, 0.1, 3),
                                                    0.05 * (A @ A.T) + 0.01 * np.eye(3)), pin.SE3.Identity())
    model.addFrame(pin.Frame("base", 0, placement(), pin.FrameType.OP_FRAME))
    model.addFrame(pin.Frame("tip", parent, placement(), pin.FrameType.OP_FRAME))
    return model, "base", "tip"


def reference_terms(model, base_frame, tip_frame, q, qd, base_pos, base_rpy, gravity, damping, rotor):
    """The arm terms by Pinocchio, with the base placed in the world by transforming its results.

    Pinocchio works in its universe frame, in which ``base_frame`` sits at ``oMb``; the user's world
    holds base_link at (``rpyToMatrix(base_rpy)``, ``base_pos``), so the universe sits at
    ``M_wo = M_wb oMb^-1`` in the world: poses are premultiplied by ``M_wo``, the world-aligned
    Jacobian and acceleration rows turned by its rotation, and gravity handed to Pinocchio in
    universe axes.

    Returns
    -------
    dict
        p (3,), R (3, 3), J (6, n), Jdq (6,), H (n, n), C (n,), in the module docstring's meaning.
    """
    model = pin.Model(model)  # gravity is set on a copy
    data = model.createData()
    fb, ft = model.getFrameId(base_frame), model.getFrameId(tip_frame)
    pin.framesForwardKinematics(model, data, q)
    M_wb = pin.SE3(pin.rpy.rpyToMatrix(*base_rpy), np.asarray(base_pos, dtype=float))
    M_wo = M_wb * data.oMf[fb].inverse()
    Rwo = M_wo.rotation
    model.gravity = pin.Motion(Rwo.T @ np.asarray(gravity, dtype=float), np.zeros(3))
    data = model.createData()
    nv = model.nv
    H = pin.crba(model, data, q)
    H = np.triu(H) + np.triu(H, 1).T + np.diag(rotor)
    C = pin.rnea(model, data, q, qd, np.zeros(nv)) + np.asarray(damping) * qd
    pin.forwardKinematics(model, data, q, qd, np.zeros(nv))
    pin.updateFramePlacements(model, data)
    M = M_wo * data.oMf[ft]
    Jl = pin.computeFrameJacobian(model, data, q, ft, pin.LOCAL_WORLD_ALIGNED)
    J = np.vstack([Rwo @ Jl[:3], Rwo @ Jl[3:]])
    a = pin.getFrameClassicalAcceleration(model, data, ft, pin.LOCAL_WORLD_ALIGNED)
    Jdq = np.concatenate([Rwo @ a.linear, Rwo @ a.angular])
    return {"p": np.array(M.translation), "R": np.array(M.rotation), "J": J, "Jdq": Jdq, "H": H, "C": C}


def random_inputs(chain, rng):
    """Random q, qd, a non-trivial base pose, a gravity direction, damping and rotor inertias."""
    n = chain.n
    g = rng.normal(size=3)
    return {"q": rng.uniform(-np.pi, np.pi, n), "qd": rng.normal(0, 1.5, n),
            "base_pos": rng.normal(0, 1.0, 3), "base_rpy": rng.uniform(-np.pi, np.pi, 3),
            "gravity": 9.81 * g / np.linalg.norm(g), "damping": rng.uniform(0, 2, n), "rotor": rng.uniform(0, 0.5, n)}


def evaluate(fn, inputs):
    """fn's outputs at named inputs, as numpy arrays (R as 3 x 3)."""
    out = fn(**{k: v for k, v in inputs.items() if k in fn.name_in()})
    res = {k: np.array(v.full()) for k, v in out.items()}
    res = {k: (v.reshape(-1) if v.shape[1] == 1 else v) for k, v in res.items()}
    res["R"] = res["R"].reshape(3, 3)
    return res


# --- the measurement (not a test) -----------------------------------------------------------

_BENCH_C = r"""
#include <time.h>
double bench_arm(long iters, const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w) {
  struct timespec t0, t1;
  casadi_real *q = (casadi_real *)arg[0];
  volatile casadi_real sink = 0;
  clock_gettime(CLOCK_MONOTONIC, &t0);
  for (long k = 0; k < iters; ++k) {
    q[0] += 1e-9;  /* a new input each call */
    ARM(arg, res, iw, w, 0);
    sink += res[4][0];
  }
  clock_gettime(CLOCK_MONOTONIC, &t1);
  (void)sink;
  return (t1.tv_sec - t0.tv_sec) + 1e-9 * (t1.tv_nsec - t0.tv_nsec);
}
"""


def compile_and_time(fn, inputs, iters=200000, workdir=None):
    """Generate fn's C, compile it with ``cc -O3 -march=native`` into a shared library, check one
    call (through ctypes) against fn and time ``iters`` calls in a C loop (best of three).

    Parameters
    ----------
    fn : casadi.Function
    inputs : dict
        Values of fn's inputs by name.
    iters : int
        Calls per timing.
    workdir : str, optional
        Where the C and the library go (a new temporary folder by default).

    Returns
    -------
    (max_abs_diff, microseconds_per_call, compile_seconds)
    """
    workdir = workdir or tempfile.mkdtemp(prefix="coopdyn_rbd_")
    name = fn.name()
    cg = ca_codegen(fn, workdir)
    src = os.path.join(workdir, name + "_bench.c")
    with open(cg) as f:
        code = f.read()
    with open(src, "w") as f:
        f.write(code + _BENCH_C.replace("ARM", name))
    lib = os.path.join(workdir, name + ".so")
    t0 = time.perf_counter()
    subprocess.run(["cc", "-O3", "-march=native", "-shared", "-fPIC", src, "-o", lib, "-lm"], check=True)
    t_compile = time.perf_counter() - t0
    so = ctypes.CDLL(lib)
    dbl = ctypes.c_double
    args = [np.ascontiguousarray(np.asarray(inputs[k], dtype=float).reshape(-1, order="F")) for k in fn.name_in()]
    ress = [np.zeros(fn.size_out(i)[0] * fn.size_out(i)[1]) for i in range(fn.n_out())]
    arg_p = (ctypes.POINTER(dbl) * max(fn.sz_arg(), len(args)))(*[a.ctypes.data_as(ctypes.POINTER(dbl)) for a in args])
    res_p = (ctypes.POINTER(dbl) * max(fn.sz_res(), len(ress)))(*[r.ctypes.data_as(ctypes.POINTER(dbl)) for r in ress])
    iw = (ctypes.c_longlong * max(1, fn.sz_iw()))()
    w = (dbl * max(1, fn.sz_w()))()
    getattr(so, name).restype = ctypes.c_int
    getattr(so, name)(arg_p, res_p, iw, w, 0)
    ref = fn.call([a.reshape(fn.size_in(i), order="F") for i, a in enumerate(args)])
    diff = max(float(np.max(np.abs(r - np.array(x.full()).reshape(-1, order="F")))) for r, x in zip(ress, ref))
    so.bench_arm.restype = dbl
    so.bench_arm.argtypes = [ctypes.c_long, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p]
    so.bench_arm(iters // 10, arg_p, res_p, iw, w)  # warm up
    seconds = min(so.bench_arm(iters, arg_p, res_p, iw, w) for _ in range(3))
    return diff, 1e6 * seconds / iters, t_compile


def ca_codegen(fn, workdir):
    """fn's C source (CasADi's code generator, casadi_int as long long), path of the file written."""
    import casadi as ca
    cg = ca.CodeGenerator(fn.name() + ".c", {"casadi_int": "long long", "with_header": False})
    cg.add(fn)
    cwd = os.getcwd()
    try:
        os.chdir(workdir)
        cg.generate()
    finally:
        os.chdir(cwd)
    return os.path.join(workdir, fn.name() + ".c")


def main(argv=None):
    from coopdyn_derive.spatial import dynamics as dyn
    rng = np.random.default_rng(0)
    print("instructions: casadi Function.n_instructions() after ca.cse, inputs and outputs included")
    subset = ("H", "C", "J", "Jdq")
    for arm in ARMS:
        chain = arm_chain(arm)[0]
        for params in dyn.PARAMS:
            for snap in (1e-9, 0.0):
                t0 = time.perf_counter()
                fn = dyn.arm_terms(chain, params=params, snap=snap, name=f"{arm}_{params}")
                t_build = time.perf_counter() - t0
                print(f"{arm:6s} params={params:9s} snap={snap:g}: {dyn.instruction_count(fn)} instructions "
                      f"(H, C, J, Jdq only: {dyn.instruction_count(fn, subset)}; H only: "
                      f"{dyn.instruction_count(fn, ['H'])}), built in {t_build:.2f} s")
            fn = dyn.arm_terms(chain, params=params, h_algorithm="rnea_columns")
            print(f"{arm:6s} params={params:9s} H by RNEA columns: {dyn.instruction_count(fn)} instructions "
                  f"(H only: {dyn.instruction_count(fn, ['H'])})")
        for params in dyn.PARAMS:
            fn = dyn.arm_terms(chain, params=params, name=f"{arm}_{params}")
            inputs = random_inputs(chain, rng)
            inputs["inertial"] = dyn.inertial_values(chain)
            diff, us, tc = compile_and_time(fn, inputs)
            print(f"{arm:6s} params={params:9s} compiled (cc -O3 -march=native, {tc:.1f} s): {us:.3f} us per call, "
                  f"|C - SX| = {diff:.2g}")


if __name__ == "__main__":
    sys.exit(main())
