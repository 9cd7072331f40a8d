"""Exact gradients through the compiled closed loop (coopdyn.sensitivity).

Every gradient is checked against central finite differences of the compiled simulation (step
h = 1e-4 of the parameter's value; the simulation's own rounding limits smaller steps to about
1e-7 relative, larger ones see the curvature) to 1e-5 relative on smooth runs: gains, tension
gains, plant parameters and wall parameters (in persistent contact), one run and in the batch
engine. Where the derivative does not exist in the classical sense (saturated torques, anti-windup
holds, contact onset) the returned gradient is that of the run's own switching pattern: checked
against finite differences whose step leaves the pattern unchanged, and the saturated peak
torque's derivative is exactly zero. The sensitivity run's trajectory is the plain run's bit for
bit, and the integral costs equal the compiled metrics and an independent NumPy sum. The tangent
kernels' nominal step is the loop's own RK4 step bit for bit, their tangents are its derivatives
(central differences of the compiled step), and a direction's gradient has the same bits whatever
the lane count it ran at.
"""
import ctypes
import importlib
import subprocess
from pathlib import Path

import numpy as np
import pytest

import coopdyn
from coopdyn.errors import StateError
from coopdyn.sensitivity import COST_TERMS

pytest.importorskip("casadi")  # the tangent kernels are generated on first use

H = 1e-4      # relative step of the central differences
TOL = 1e-5    # relative agreement required on smooth runs
# A fast S path (2 s) with softer gains than the paper's: errors and torques large enough that
# every cost has a well-conditioned derivative in a 3 s run.
FAST = {"duration": 3.0, "path": {"L": 0.2, "A": 0.1, "T": 2.0}, "gains": {"Kp": 300.0, "Kd": 60.0}}
# Persistent contact: a soft, well-damped wall 2 mm into the object's leading point at the start,
# a straight push of 5 cm into it (penetration stays between 0.3 and 2 mm: no onset, no release).
CONTACT = {**FAST, "path": {"L": 0.05, "A": 0.0, "T": 2.0},
           "obstacle": {"point": [0.6053, 0.0], "stiffness": 1.0e4, "damping": 2000.0}}
# Saturating: the paper's Kp with a 1 s path: 100 N m limits reached for about 0.2 s.
SATURATING = {"duration": 2.0, "path": {"L": 0.3, "A": 0.1, "T": 1.0}, "gains": {"Kp": 3000.0, "Kd": 300.0}}
ALL = {k: 1.0 for k in COST_TERMS}


def _fd(scenario, name, value, overrides, terms=COST_TERMS + ("torque_peak",), h=H, values=None, step=None, **kw):
    d = step or h * abs(value)
    sp = coopdyn.sensitivity(scenario, [], ALL, values={**(values or {}), name: value + d}, overrides=overrides, **kw)
    sm = coopdyn.sensitivity(scenario, [], ALL, values={**(values or {}), name: value - d}, overrides=overrides, **kw)
    return {t: (sp.terms[t] - sm.terms[t]) / (2 * d) for t in terms}, sp, sm


def _agree(g, fd, tol=TOL, floor=0.0):
    return abs(g - fd) <= tol * abs(fd) + floor


@pytest.fixture(scope="module")
def fast():
    names = ["Kp", "Kd", "m_des", "Kt", "Kti", "arm1.k", "arm2.d", "m_obj", "I_obj"]
    return names, coopdyn.sensitivity("mic_flexible", names, ALL, overrides=FAST, store=True)


def test_gradients_equal_central_differences_of_the_compiled_run(fast):
    names, s = fast
    assert s.success and s.terms["pose_err_sq"] > 1e-4 and s.terms["torque_sq"] > 1e3
    for j, k in enumerate(names):
        fd, _, _ = _fd("mic_flexible", k, s.values[j], FAST)
        for t in COST_TERMS:
            if t == "contact_force_sq":  # no wall here: zero, and so are its derivatives
                assert s.terms[t] == 0.0 and s.term_gradients[t][j] == 0.0 and fd[t] == 0.0
                continue
            assert _agree(s.term_gradients[t][j], fd[t]), (k, t, s.term_gradients[t][j], fd[t])
        # the peak torque is smooth where its sample does not change: it does not here
        assert _agree(s.term_gradients["torque_peak"][j], fd["torque_peak"], 1e-4), (k, fd["torque_peak"])


def test_the_objective_is_the_weighted_sum_and_its_gradient_too(fast):
    names, s = fast
    w = {"pose_err_sq": 1.0, "ee_err_sq": 0.1, "internal_err_sq": 10.0, "torque_sq": 1e-6}
    o = coopdyn.sensitivity("mic_flexible", names, w, overrides=FAST)
    assert o.value == pytest.approx(sum(v * s.terms[k] for k, v in w.items()), rel=1e-14)
    np.testing.assert_allclose(o.gradient, sum(v * s.term_gradients[k] for k, v in w.items()), rtol=1e-13)
    assert o.names == names and o.values.shape == (len(names),) and o.n_simulations == 1


def test_the_trajectory_is_the_plain_runs_bit_for_bit(fast):
    names, s = fast
    plain = coopdyn.run_scenario("mic_flexible", **FAST)
    for k in ("q", "qd", "tau", "internal", "ee_pos", "f_grasp", "t"):
        assert np.array_equal(s.result.signals[k], plain.signals[k]), k
    for k, v in plain.metrics.items():
        assert s.metrics[k] == v or (v != v and s.metrics[k] != s.metrics[k]), k


def test_the_costs_equal_the_compiled_metrics_and_a_numpy_sum(fast):
    names, s = fast
    for t in COST_TERMS:
        assert s.terms[t] == pytest.approx(s.metrics[t], rel=1e-12, abs=1e-300), t
    assert s.terms["torque_peak"] == s.metrics["torque_peak"]
    # a window: the left rectangle sum over the control samples in [0.5, 1.5) s, from the record
    w = coopdyn.sensitivity("mic_flexible", names, {"pose_err_sq": 1.0}, overrides=FAST, window=(0.5, 1.5))
    r = s.result
    t = r.t
    e = r.signals["pose_des"] - r.pose
    P = r.attrs["params"]
    rho2 = P["I_obj"] / P["m_obj"]  # the built-in MIC's rho is the radius of gyration (rho = 0 given)
    inside = (t >= 0.5 - 1e-12) & (t < 1.5 - 1e-12)
    ref = float(np.sum((e[inside, 0] ** 2 + e[inside, 1] ** 2 + rho2 * e[inside, 2] ** 2)) * 1e-3)
    assert w.terms["pose_err_sq"] == pytest.approx(ref, rel=1e-9)
    assert 0 < w.terms["pose_err_sq"] < s.terms["pose_err_sq"]
    fd, _, _ = _fd("mic_flexible", "Kd", s.values[1], FAST, terms=COST_TERMS, window=(0.5, 1.5))
    assert _agree(w.gradient[1], fd["pose_err_sq"])


def test_wall_parameters_in_persistent_contact():
    names = ["wall_K", "wall_D", "Kp", "arm3.k"]
    s = coopdyn.sensitivity("mic_flexible_contact", names, ALL, overrides=CONTACT, store=True)
    assert s.success and s.result.signals["penetration"].min() > 1e-4  # never leaves the wall
    assert s.terms["contact_force_sq"] > 10.0
    assert s.terms["torque_peak"] == -s.result.tau.min()  # a negative peak: its subgradient's sign
    for j, k in enumerate(names):
        fd, _, _ = _fd("mic_flexible_contact", k, s.values[j], CONTACT)
        for t in COST_TERMS + ("torque_peak",):  # the peak is at t = 0: only the wall moves it
            assert _agree(s.term_gradients[t][j], fd[t], floor=1e-12), (k, t, s.term_gradients[t][j], fd[t])


def test_saturation_the_gradient_of_the_runs_own_switching_pattern():
    names = ["Kp", "Kd", "m_des", "Kti"]
    s = coopdyn.sensitivity("mic_flexible", names, ALL, overrides=SATURATING, store=True)
    sat = s.result.signals["saturated"]
    assert s.metrics["saturation_time_max"] > 0.1 and s.terms["torque_peak"] == 100.0
    # the peak is a clipped torque: it does not respond to anything
    assert np.all(s.term_gradients["torque_peak"] == 0.0)
    for j, k in enumerate(names):
        # a step small enough that no sample changes side of the limit: the map is smooth there
        fd, sp, sm = _fd("mic_flexible", k, s.values[j], SATURATING, store=True)
        assert np.array_equal(sp.result.signals["saturated"], sat) and np.array_equal(sm.result.signals["saturated"], sat)
        for t in ("pose_err_sq", "ee_err_sq", "internal_err_sq", "torque_sq"):
            assert _agree(s.term_gradients[t][j], fd[t]), (k, t, s.term_gradients[t][j], fd[t])


def test_anti_windup_holds_are_differentiated_as_held():
    # MIC's tension integral t_int is an anti-windup state: held at every saturated sample. Its
    # gain Kti acts only through it; the saturating run holds it for about 0.2 s.
    s = coopdyn.sensitivity("mic_flexible", ["Kti"], {"internal_err_sq": 1.0}, overrides=SATURATING)
    fd, _, _ = _fd("mic_flexible", "Kti", s.values[0], SATURATING, terms=("internal_err_sq",))
    assert _agree(s.gradient[0], fd["internal_err_sq"])
    assert s.metrics["saturation_time_max"] > 0.1  # the holds happened
    assert ("t_int", 3, True) in coopdyn.load_law("mic", coopdyn.load_system("three_arm")).states


def test_contact_onset_the_gradient_keeps_the_onset_sample():
    # the fast path into a wall placed 3 cm ahead: contact begins at about 1 s
    ov = {**FAST, "path": {"L": 0.1, "A": 0.0, "T": 2.0},
          "obstacle": {"point": [0.6373, 0.0], "stiffness": 1.0e4, "damping": 200.0}}
    s = coopdyn.sensitivity("mic_flexible_contact", ["wall_K", "Kp"], ALL, overrides=ov)
    t_on = s.metrics["contact_start"]
    assert 0.3 < t_on < 2.5
    for j, k in enumerate(("wall_K", "Kp")):
        fd, sp, sm = _fd("mic_flexible_contact", k, s.values[j], ov, h=1e-6)
        assert sp.metrics["contact_start"] == sm.metrics["contact_start"] == t_on
        for t in ("pose_err_sq", "contact_force_sq", "torque_sq"):
            assert _agree(s.term_gradients[t][j], fd[t], 1e-4), (k, t, s.term_gradients[t][j], fd[t])


def test_rigid_grasps_and_the_batch_engine():
    ov = {**FAST, "internal": {"Kt": 0.5, "Kti": 20.0}}
    names = ["Kp", "Kd", "m_des", "m_obj"]
    s = coopdyn.sensitivity("mic_rigid_contact", names, ALL, overrides={**ov, "obstacle": {"enabled": False}})
    assert s.success
    # central differences from the SIMD batch engine: all 2p perturbed runs in one rollout
    cols = {k: np.full(2 * len(names), s.values[j]) for j, k in enumerate(names)}
    for j, k in enumerate(names):
        cols[k][2 * j] += H * abs(s.values[j])
        cols[k][2 * j + 1] -= H * abs(s.values[j])
    b = coopdyn.rollout("mic_rigid_contact", params=cols, overrides={**ov, "obstacle": {"enabled": False}},
                        engine="simd")
    assert b.metrics["success"].all()
    for j, k in enumerate(names):
        for t in ("pose_err_sq", "ee_err_sq", "internal_err_sq", "torque_sq"):
            m = b.metrics[t].to_numpy()
            fd = (m[2 * j] - m[2 * j + 1]) / (2 * H * abs(s.values[j]))
            assert _agree(s.term_gradients[t][j], fd), (k, t, s.term_gradients[t][j], fd)
    # sensitivities of several members, in the SIMD lanes or on threads: each equals its single run bit for bit
    members = [{"Kp": 250.0}, {"Kp": 350.0, "Kd": 50.0}, {"m_obj": 4.0}]
    for layout in ("members", "directions"):
        batch = coopdyn.sensitivity_batch("mic_rigid_contact", names, ALL, members=members, threads=2, layout=layout,
                                          overrides={**ov, "obstacle": {"enabled": False}})
        for m, got in zip(members, batch):
            one = coopdyn.sensitivity("mic_rigid_contact", names, ALL, values=m,
                                      overrides={**ov, "obstacle": {"enabled": False}})
            assert got.value == one.value and np.array_equal(got.gradient, one.gradient), layout
            assert np.array_equal(got.values, one.values) and got.attrs["layout"] == layout


def _same(a, b):
    return a == b or (a != a and b != b)


def test_batched_sensitivities_equal_single_runs_bit_for_bit():
    """sensitivity_batch with members in the batch loop's SIMD lanes (or one single run each, its
    directions in lanes) gives every member its single run's value, terms, gradients and
    metrics bit for bit: through torque saturation and anti-windup holds, a control period of two
    steps, a member that diverges mid-run (its costs stop where the run stopped), and the spare
    lanes of the last block. The batched gradients are central differences of the simulation."""
    ov = {**SATURATING, "control_dt": 0.002}
    names = ["Kp", "Kd", "Kti", "arm1.k"]
    members = [{"Kp": 3000.0}, {"Kp": 2500.0, "Kd": 250.0}, {"arm1.k": 1e9}, {"m_obj": 4.0}, {"Kti": 30.0},
               {"Kp": 2000.0, "m_des": 20.0}]
    singles = [coopdyn.sensitivity("mic_flexible", names, ALL, values=m, overrides=ov) for m in members]
    assert [s.success for s in singles] == [True, True, False, True, True, True]  # arm1.k = 1e9 diverges
    assert 0 < singles[2].metrics["saturation_time_max"] and singles[0].metrics["saturation_time_max"] > 0.1
    for layout in ("members", "directions"):
        batch = coopdyn.sensitivity_batch("mic_flexible", names, ALL, members=members, overrides=ov, layout=layout)
        for i, (got, one) in enumerate(zip(batch, singles)):
            assert got.attrs["layout"] == layout and got.success == one.success and got.message == one.message
            assert got.value == one.value or (not one.success and _same(got.value, one.value)), (layout, i)
            for t in COST_TERMS + ("torque_peak",):
                assert _same(got.terms[t], one.terms[t]), (layout, i, t)
                assert np.array_equal(got.term_gradients[t], one.term_gradients[t], equal_nan=True), (layout, i, t)
            assert set(got.metrics) == set(one.metrics)
            assert all(_same(got.metrics[k], v) for k, v in one.metrics.items()), (layout, i)
    assert 0 < singles[2].terms["torque_sq"] < singles[0].terms["torque_sq"]  # summed until it stopped
    # the batched gradient is the derivative of the simulation (a saturating run: steps that keep
    # every sample on its side of the limits)
    for j, k in enumerate(names[:2]):
        fd, _, _ = _fd("mic_flexible", k, singles[1].values[j], ov, values={"Kp": 2500.0, "Kd": 250.0})
        for t in ("pose_err_sq", "ee_err_sq", "internal_err_sq", "torque_sq"):
            assert _agree(batch[1].term_gradients[t][j], fd[t]), (k, t, batch[1].term_gradients[t][j], fd[t])


def test_the_batch_layout_is_chosen_by_the_shape():
    """Members in lanes once they fill the lanes of every thread, directions in lanes for a lone
    member; an unknown layout is refused naming the choices."""
    sens = importlib.import_module("coopdyn.sensitivity")
    plan, names, seed = sens._setup("mic_flexible", ["Kp", "Kd"], None, None, FAST)[:3]
    tg = sens._tangents(plan, sens._kinds(plan, seed))
    assert sens._layout(tg, 1, 2, 4, 2, 1) == "directions"
    assert sens._layout(tg, 16, 2, 4, 2, 1) == "members"
    assert sens._layout(tg, 64, 3, 8, 2, 1) == "members"
    assert sens._layout(tg, 4, 8, 4, 2, 1) == "directions"  # few members with many directions each
    one = coopdyn.sensitivity_batch("mic_flexible", ["Kp"], ALL, members=[{}], overrides=FAST)
    assert one[0].attrs["layout"] == "directions"
    with pytest.raises(StateError, match="layout: expected one of auto, members, directions"):
        coopdyn.sensitivity_batch("mic_flexible", ["Kp"], ALL, members=[{}], overrides=FAST, layout="lanes")


@pytest.mark.filterwarnings("ignore:gains")  # the base scenario's m_des: not this law's
def test_a_users_law():
    law = Path(__file__).resolve().parent.parent / "examples" / "laws" / "object_pd.py"
    ov = {**FAST, "controller": str(law), "internal": {"mode": "open", "Kt": 0.0, "Kti": 0.0},
          "gains": {}, "params": {"Kp": 400.0, "Kd": 80.0}}
    names = ["Kp", "Kd", "arm1.k", "m_obj"]
    s = coopdyn.sensitivity("mic_flexible", names, ALL, overrides=ov)
    assert s.success and s.attrs["law"] == "object_pd"
    for j, k in enumerate(names):
        fd, _, _ = _fd("mic_flexible", k, s.values[j], ov)
        for t in ("pose_err_sq", "ee_err_sq", "internal_err_sq", "torque_sq"):
            assert _agree(s.term_gradients[t][j], fd[t]), (k, t, s.term_gradients[t][j], fd[t])


def _tangent_step(tmp_path, step, lanes, tag=""):
    """The step's tangent kernel (derive/codegen/simd.py tangent_kernel) compiled at `lanes` lanes:
    call(y, tau, w, p, wp, dt, dy (ny, lanes), dtau (nj, lanes), dth (nth, lanes)) -> (y_next, dy_next)."""
    from coopdyn_derive.codegen import simd
    from coopdyn_derive.emit import BATCH_PREAMBLE
    from coopdyn_derive.studies.sensitivity import STEP_INPUTS, STEP_SEEDS
    code = BATCH_PREAMBLE + simd.tangent_kernel(step, "kern", {STEP_INPUTS.index(k) for k in STEP_SEEDS}, {1},
                                                 static=False)
    code += ("void call(const double* const* narg, const double* const* targ, double* const* nres, "
             "double* const* tres) { kern(narg, (const cdv* const*)targ, nres, (cdv* const*)tres); }\n")
    src, so = tmp_path / f"step{tag}{lanes}.c", tmp_path / f"step{tag}{lanes}.so"  # one path per library
    src.write_text(code)
    subprocess.run([coopdyn.build._compiler(), *coopdyn.build.SIMD_FLAGS, f"-DCD_LANES={lanes}", "-Wno-psabi", "-shared", "-o",
                    str(so), str(src), "-lm"], check=True)
    lib = ctypes.CDLL(str(so))
    ny = step.nnz_out(0)

    def aligned(a):  # the kernels load their lanes as SIMD vectors: 64-byte aligned
        raw = np.zeros(a.size + 8)
        off = (-raw.ctypes.data % 64) // 8
        out = raw[off:off + a.size].reshape(a.shape)
        out[...] = a
        return out

    def call(*nominal_and_seeds):
        nom = [np.ascontiguousarray(a, dtype=float) for a in nominal_and_seeds[:6]]
        seeds = [aligned(np.asarray(a, dtype=float)) for a in nominal_and_seeds[6:]]
        y_next, dy = np.zeros(ny), aligned(np.zeros((ny, lanes)))
        vp = ctypes.c_void_p
        lib.call((vp * 9)(*[a.ctypes.data for a in nom], None, None, None),
                 (vp * 9)(*([None] * 6), *[a.ctypes.data for a in seeds]),
                 (vp * 2)(y_next.ctypes.data, None), (vp * 2)(None, dy.ctypes.data))
        return y_next, dy.copy()
    return call


@pytest.mark.slow  # five compiles of the three-arm step's tangent kernel
def test_the_tangent_step_is_the_loops_step_and_its_derivative_at_every_lane_count(tmp_path):
    """One kernel gives the RK4 step and its tangents (the loop takes its next state from it): the
    step is the compiled cstep bit for bit, the tangents are its central differences, and a
    direction's tangent has the same bits at 1, 4 and 8 lanes, in any lane. Generated for the law's
    parameters alone, the plant's and wall's seeds are not read."""
    from coopdyn_derive.laws import law as L
    from coopdyn_derive.studies import sensitivity as D
    from coopdyn.scenario import scenario_args
    system, kw = scenario_args("mic_flexible_contact", **CONTACT)  # 2 mm into the wall at the start
    plan = coopdyn.control.plan_run(system, **kw)
    arms, links = system.spec.structure()["arms"], system.spec.links
    mic = L.load_law_file(L.builtin_path("mic"))
    _, step, m = D.tangent_functions(system.name, mic, arms, links, plan.mode, None)
    _, step_law, _ = D.tangent_functions(system.name, mic, arms, links, plan.mode, None, ("law",))
    cstep = system.kernels(plan.mode)["cstep"]
    rng = np.random.default_rng(3)
    y = plan.y0 + rng.normal(0, 1e-4, plan.y0.size)
    nom = (y, rng.normal(0, 20.0, m["nj"]), np.array([1.0, -2.0, 0.3]), system.params, plan.wp, np.array([1e-3]))
    stiffer = plan.wp.copy()
    stiffer[system.manifest["wall_param_names"].index("K")] *= 1.1
    assert not np.array_equal(cstep(*nom[:4], stiffer, nom[5])[0], cstep(*nom)[0])  # in contact: the wall acts
    ref = cstep(*nom)[0]
    nd = 8
    dy, dtau, dth = rng.normal(size=(m["ny"], nd)), rng.normal(size=(m["nj"], nd)), rng.normal(size=(m["nth"], nd))
    dth[m["np"]:m["np"] + m["nlp"]] = 0.0  # the step does not depend on the law's parameters
    by_lanes = {}
    for lanes in (1, 4, 8):
        call = _tangent_step(tmp_path, step, lanes)
        cols = []
        for b in range(nd // lanes):
            sl = slice(b * lanes, (b + 1) * lanes)
            y_next, t = call(*nom, dy[:, sl], dtau[:, sl], dth[:, sl])
            assert np.array_equal(y_next, ref), lanes  # the loop's step, bit for bit
            cols.append(t)
        by_lanes[lanes] = np.concatenate(cols, axis=1)
    assert np.array_equal(by_lanes[1], by_lanes[4]) and np.array_equal(by_lanes[4], by_lanes[8])
    # the derivative of the compiled step (central differences, h = 1e-6 along each direction)
    npar = m["np"]
    for j in range(nd):
        def moved(h):
            p = system.params + h * dth[:npar, j]
            wp = plan.wp + h * dth[npar + m["nlp"]:, j]
            return cstep(y + h * dy[:, j], nom[1] + h * dtau[:, j], nom[2], p, wp, nom[5])[0]
        fd = (moved(1e-6) - moved(-1e-6)) / 2e-6
        np.testing.assert_allclose(by_lanes[8][:, j], fd, rtol=1e-5, atol=1e-8 * np.abs(fd).max())
    # kinds: the law's alone ignores the plant's and wall's seeds, and is the full kernel's there
    call = _tangent_step(tmp_path, step_law, 4, "law")
    _, t_law = call(*nom, dy[:, :4], dtau[:, :4], dth[:, :4])
    _, t_full = _tangent_step(tmp_path, step, 4)(*nom, dy[:, :4], dtau[:, :4], np.zeros_like(dth[:, :4]))
    np.testing.assert_allclose(t_law, t_full, rtol=1e-13, atol=1e-13 * np.abs(t_full).max())
    assert not np.allclose(t_law, by_lanes[4][:, :4])  # the plant's and wall's seeds did move the full one


def test_a_gradient_has_the_same_bits_at_any_lane_count():
    """A direction's gradient does not depend on how many directions ran beside it: at 1, 4 or 8
    lanes, or in the second block of 8 (nine directions), the same bits; with the plant's seeds
    in the kernels too (structurally zero for a gain), the same to rounding."""
    plant = ["arm1.k", "arm2.k", "arm3.k", "arm1.d", "arm2.d", "arm3.d", "m_obj", "I_obj"]
    runs = {k: coopdyn.sensitivity("mic_flexible", names, ALL, overrides=FAST)
            for k, names in {"one": ["Kd"], "four": ["Kp", "Kd"], "eight": ["Kt", "Kp", "m_des", "Kti", "Kd"],
                             "plant_four": ["arm1.k", "Kd"], "plant_nine": plant + ["Kd"]}.items()}
    assert [runs[k].attrs["lanes"] for k in runs] == [1, 4, 8, 4, 8]
    assert runs["one"].attrs["kinds"] == ["law"] and runs["plant_nine"].attrs["kinds"] == ["plant", "law"]
    for k, ref in (("four", "one"), ("eight", "one"), ("plant_nine", "plant_four")):
        j, i = runs[k].names.index("Kd"), runs[ref].names.index("Kd")
        for t in COST_TERMS + ("torque_peak",):
            assert runs[k].term_gradients[t][j] == runs[ref].term_gradients[t][i], (k, t)
    assert np.array_equal(runs["plant_nine"].gradient[:1], runs["plant_four"].gradient[:1])  # arm1.k
    for t in COST_TERMS:
        assert _agree(runs["plant_four"].term_gradients[t][1], runs["one"].term_gradients[t][0], 1e-12, 1e-300), t
    assert runs["plant_four"].value == runs["one"].value


GEOMETRY = ["arm1.l1", "arm2.base_x", "arm3.grasp_y", "arm1.grasp_x"]
RIGID = {**FAST, "internal": {"Kt": 0.5, "Kti": 20.0}, "obstacle": {"enabled": False}}


def _fd_any(scenario, name, value, overrides, h=H, **kw):
    """_fd with a step of h * max(|value|, 1): a length, a position or an angle that may be 0."""
    return _fd(scenario, name, value, overrides, step=h * max(abs(value), 1.0), **kw)


def test_geometric_parameters_move_the_start_and_are_differentiated():
    """Link lengths, bases and grasp points move the run's start (the closed chain closes
    elsewhere: the start's joints by inverse kinematics). The start's tangent is the central
    difference of the planned start, and the gradients are central differences of the
    simulation, with flexible and with rigid grasps, one run and batched."""
    sens = importlib.import_module("coopdyn.sensitivity")
    plan, names, seed, _, own, (dy0, dq0) = sens._setup("mic_flexible", GEOMETRY, None, None, FAST)
    for j, k in enumerate(GEOMETRY):
        d = 1e-6
        ends = [sens._setup("mic_flexible", [], {k: own[j] + e}, None, FAST)[0] for e in (d, -d)]
        np.testing.assert_allclose(dy0[j], (ends[0].y0 - ends[1].y0) / (2 * d), rtol=1e-6, atol=1e-9)
        np.testing.assert_allclose(dq0[j], (ends[0].qref - ends[1].qref) / (2 * d), rtol=1e-6, atol=1e-9)
        assert np.abs(dy0[j]).max() > 1e-3, k  # the flexible arms' joints move with it
    s = coopdyn.sensitivity("mic_flexible", GEOMETRY, ALL, overrides=FAST)
    assert s.success and s.attrs["kinds"] == ["plant"]
    for j, k in enumerate(GEOMETRY):
        fd, _, _ = _fd("mic_flexible", k, s.values[j], FAST)
        for t in ("pose_err_sq", "ee_err_sq", "internal_err_sq", "torque_sq", "torque_peak"):
            assert _agree(s.term_gradients[t][j], fd[t]), (k, t, s.term_gradients[t][j], fd[t])
    rigid = coopdyn.sensitivity("mic_rigid_contact", ["arm1.l1", "arm3.grasp_y", "Kp"], ALL, overrides=RIGID)
    for j, k in enumerate(["arm1.l1", "arm3.grasp_y"]):  # the start's pose is the file's: y0 stays, q0 moves
        fd, _, _ = _fd("mic_rigid_contact", k, rigid.values[j], RIGID)
        for t in ("pose_err_sq", "ee_err_sq", "internal_err_sq", "torque_sq", "torque_peak"):
            assert _agree(rigid.term_gradients[t][j], fd[t]), (k, t, rigid.term_gradients[t][j], fd[t])
    members = [{}, {"arm1.l1": 1.05}, {"Kp": 250.0, "arm3.grasp_y": 0.18}]
    for layout in ("members", "directions"):
        batch = coopdyn.sensitivity_batch("mic_flexible", GEOMETRY, ALL, members=members, overrides=FAST,
                                          layout=layout)
        for m, got in zip(members, batch):
            one = coopdyn.sensitivity("mic_flexible", GEOMETRY, ALL, values=m, overrides=FAST)
            assert got.value == one.value and np.array_equal(got.gradient, one.gradient), (layout, m)
    with pytest.raises(StateError, match=r"\['arm1.elbow'\] move the run's initial state without a derivative"):
        coopdyn.sensitivity("mic_flexible", ["arm1.elbow"], ALL, overrides=FAST)


@pytest.mark.slow  # generates the tangent kernels of two more systems
def test_geometric_parameters_of_welds_and_redundant_arms():
    """A weld's grasp angle and its third link (three equations per arm, a flexible and a rigid
    weld), and the links of redundant 3-link arms (the independent joint kept, the law's posture
    reference moving with the start): gradients equal central differences (steps that keep the
    saturation pattern of the saturating run)."""
    weld = {"duration": 2.0, "path": {"L": 0.1, "A": 0.0, "t0": 0.0, "T": 1.5}, "gains": {"Kp": 300.0, "Kd": 60.0},
            "grasps": "FR"}
    names = ["arm1.angle", "arm2.angle", "arm1.l3"]
    s = coopdyn.sensitivity("mic_weld_carry", names, ALL, overrides=weld)
    for j, k in enumerate(names):
        fd, _, _ = _fd_any("mic_weld_carry", k, s.values[j], weld)
        for t in ("pose_err_sq", "ee_err_sq", "internal_err_sq", "torque_sq", "torque_peak"):
            assert _agree(s.term_gradients[t][j], fd[t]), (k, t, s.term_gradients[t][j], fd[t])
    r3 = {"duration": 2.0, "path": {"L": 0.1, "A": 0.05, "T": 1.5}, "obstacle": {"enabled": False},
          "gains": {"Kp": 300.0, "Kd": 60.0, "Kp_null": 50.0, "Kd_null": 20.0}, "internal": {"Kt": 0.5, "Kti": 20.0}}
    names = ["arm1.l2", "arm2.l3", "arm3.base_y"]
    s = coopdyn.sensitivity("mic_3r_contact", names, ALL, overrides=r3, store=True)
    assert s.metrics["saturation_time_max"] > 0.1
    for j, k in enumerate(names):
        fd, sp, sm = _fd("mic_3r_contact", k, s.values[j], r3, h=1e-6, store=True)
        assert np.array_equal(sp.result.signals["saturated"], s.result.signals["saturated"])
        assert np.array_equal(sm.result.signals["saturated"], s.result.signals["saturated"])
        for t in ("pose_err_sq", "ee_err_sq", "internal_err_sq", "torque_sq"):
            assert _agree(s.term_gradients[t][j], fd[t]), (k, t, s.term_gradients[t][j], fd[t])


def test_bad_input_is_refused_with_the_fix():
    with pytest.raises(StateError, match="Kq"):
        coopdyn.sensitivity("mic_flexible", ["Kq"], ALL, overrides=FAST)
    with pytest.raises(StateError, match="elbow branch"):
        coopdyn.sensitivity("mic_flexible", ["arm2.elbow"], ALL, overrides=FAST)
    with pytest.raises(StateError, match="not integral cost terms"):
        coopdyn.sensitivity("mic_flexible", ["Kp"], {"torque_peak": 1.0}, overrides=FAST)
    with pytest.raises(StateError, match="window"):
        coopdyn.sensitivity("mic_flexible", ["Kp"], ALL, overrides=FAST, window=(2.0, 1.0))
    with pytest.raises(StateError, match="wall_K"):
        coopdyn.sensitivity("mic_flexible", ["wall_K"], ALL, overrides=FAST)  # no obstacle
    with pytest.raises(StateError, match="desired internal forces"):
        coopdyn.sensitivity("mic_flexible", ["t_des1"], ALL, overrides=FAST)
    with pytest.raises(StateError, match="twice"):
        coopdyn.sensitivity("mic_flexible", ["Kp", "Kp"], ALL, overrides=FAST)


# A PD on a target offset from the task by dx along x, published as the law's pose_des.
OFFSET_LAW = '''
import casadi as ca
PARAMS = {"Kp": 400.0, "Kd": 80.0, "dx": 0.0}


def control(c):
    target = c.pose_des + ca.vertcat(c.p["dx"], 0, 0)
    F = c.p["Kp"] * (target - c.pose) + c.p["Kd"] * (c.twist_des - c.twist) + c.b_o
    f = c.grasp_map_pinv @ F + c.E @ c.t_des
    return {"tau": c.jacobian_transpose_times(f) + ca.vertcat(*c.C), "pose_des": target}
'''


@pytest.mark.filterwarnings("ignore:gains")  # the base scenario's m_des: not this law's
def test_a_law_publishing_its_own_target_pose(tmp_path):
    """pose_err_sq is measured against the pose target the law publishes, in the tangent kernels
    as in the compiled loop's metric; its gradient in the target's offset (which moves the target
    and, through the law, the object) equals central differences."""
    law = tmp_path / "offset_pd.py"
    law.write_text(OFFSET_LAW)
    ov = {**FAST, "controller": str(law), "internal": {"mode": "open", "Kt": 0.0, "Kti": 0.0},
          "gains": {}, "params": {"dx": 0.01}}
    names = ["dx", "Kp"]
    s = coopdyn.sensitivity("mic_flexible", names, ALL, overrides=ov, store=True)
    assert s.success and s.attrs["law"] == "offset_pd"
    r = s.result
    assert np.allclose(r.pose_des[:, 0] - 0.01, coopdyn.run_scenario("mic_flexible", **FAST).pose_des[:, 0],
                       rtol=0, atol=1e-15)
    for t in COST_TERMS:
        assert s.terms[t] == pytest.approx(s.metrics[t], rel=1e-12, abs=1e-300), t
    for j, k in enumerate(names):
        fd, _, _ = _fd("mic_flexible", k, s.values[j], ov)
        for t in ("pose_err_sq", "ee_err_sq"):
            assert _agree(s.term_gradients[t][j], fd[t]), (k, t, s.term_gradients[t][j], fd[t])
