"""Helpers shared by the tests: parameters in the reference model's layout, random states."""
from __future__ import annotations

import itertools

import numpy as np

import reference_model as ref

MODES3 = ["".join(m) for m in itertools.product("RF", repeat=3)]
MODES2 = ["".join(m) for m in itertools.product("RF", repeat=2)]


def grasps_of(mode):
    return tuple("rigid" if m == "R" else "flexible" for m in mode)


def ref_params(system) -> dict:
    """The System's run-time parameters in reference_model's dict layout."""
    P = system.param_dict()
    n = system.n_arms
    a = lambda i, k: P[f"arm{i + 1}.{k}"]  # noqa: E731
    return ref.make_params(
        bases=[(a(i, "base_x"), a(i, "base_y")) for i in range(n)],
        l=[(a(i, "l1"), a(i, "l2")) for i in range(n)],
        m=[(a(i, "m1"), a(i, "m2")) for i in range(n)],
        I=[(a(i, "I1"), a(i, "I2")) for i in range(n)],
        com=[[(a(i, "com1_a"), a(i, "com1_p")), (a(i, "com2_a"), a(i, "com2_p"))] for i in range(n)],
        m_obj=P["m_obj"], I_obj=P["I_obj"],
        grasp_points=[(a(i, "grasp_x"), a(i, "grasp_y")) for i in range(n)],
        k=[a(i, "k") for i in range(n)], d=[a(i, "d") for i in range(n)],
        gravity=(P["gravity_x"], P["gravity_y"]), links=list(system.links))


def random_state(system, mode, rng, flex_offset=0.01):
    """A random state near the initial pose: rigid grasps satisfied exactly, flexible arms
    displaced from their grasp points and moving relative to them."""
    q0, _ = system.initial_state()
    pose = q0[-3:] + rng.normal(0, [0.02, 0.02, 0.05])
    twist = rng.normal(0, [0.2, 0.2, 0.5])
    joints = [q0[o + np.asarray(a.independent_joints, dtype=int)] + rng.normal(0, 0.05, len(a.independent_joints))
              for a, o in zip(system.spec.arms, system.joint_offsets)]
    rates = [rng.normal(0, 0.2, len(a.independent_joints)) for a in system.spec.arms]
    q, qd = system.consistent_state(pose, twist, joints=joints, joint_rates=rates)
    for i, m in enumerate(mode):
        if m == "F":
            o, n = system.joint_offsets[i], system.spec.arms[i].n_links
            q[o:o + n] += rng.normal(0, flex_offset, n)
            qd[o:o + n] += rng.normal(0, 0.1, n)
    return q, qd


def perturbed(system, rng):
    """The same system with gravity in the plane and off-axis centres of mass, so that every
    term of the derivation is exercised (the bundled systems have neither)."""
    P = system.param_dict()
    new = {"gravity_x": 1.3, "gravity_y": -9.81}
    for i in range(system.n_arms):
        new[f"arm{i + 1}.com1_p"] = float(rng.normal(0, 0.05))
        new[f"arm{i + 1}.com2_p"] = float(rng.normal(0, 0.05))
        new[f"arm{i + 1}.com2_a"] = P[f"arm{i + 1}.com2_a"] * 0.8
    return system.with_params(new)


def perturbed_general(system, rng):
    """`perturbed`, plus joint damping and rotor inertia on every joint and off-axis centres of
    mass on every link."""
    new = {"gravity_x": 1.3, "gravity_y": -9.81}
    for i, a in enumerate(system.spec.arms):
        for j in range(a.n_links):
            new[f"arm{i + 1}.com{j + 1}_p"] = float(rng.normal(0, 0.05))
            new[f"arm{i + 1}.b{j + 1}"] = float(rng.uniform(0.1, 1.0))
            new[f"arm{i + 1}.Ir{j + 1}"] = float(rng.uniform(0.01, 0.1))
    return system.with_params(new)


def ref_general(system):
    """The System's spec and run-time parameters in the general reference model's dict ``S``
    (reference_model.params_from_system, numbers overwritten by the System's parameters)."""
    S = ref.params_from_system(system.spec.raw)
    P = system.param_dict()
    for i, a in enumerate(S["arms"]):
        g = lambda k: P[f"arm{i + 1}.{k}"]  # noqa: E731
        n = len(a["l"])
        a["base"] = np.array([g("base_x"), g("base_y")])
        a["l"] = np.array([g(f"l{j + 1}") for j in range(n)])
        a["m"] = np.array([g(f"m{j + 1}") for j in range(n)])
        a["I"] = np.array([g(f"I{j + 1}") for j in range(n)])
        a["com"] = np.array([[g(f"com{j + 1}_a"), g(f"com{j + 1}_p")] for j in range(n)])
        a["b"] = np.array([g(f"b{j + 1}") for j in range(n)])
        a["Ir"] = np.array([g(f"Ir{j + 1}") for j in range(n)])
        a["grasp_point"] = np.array([g("grasp_x"), g("grasp_y")])
        a["k"], a["d"] = g("k"), g("d")
        if a["kind"] == "weld":
            a["angle"], a["k_rot"], a["d_rot"] = g("angle"), g("k_rot"), g("d_rot")
    S["m_obj"], S["I_obj"] = P["m_obj"], P["I_obj"]
    S["gravity"] = np.array([P["gravity_x"], P["gravity_y"]])
    return S
