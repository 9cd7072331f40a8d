"""Control laws as files (coopdyn.load_law, docs/laws.md): the built-ins on the law API give the
paper's numbers exactly; a user's law runs in the compiled loop, the SIMD batch, sweeps,
scenarios and the stepper, with its parameters, states and signals; a wrong law file is refused
with its file, line and what is wrong."""
import textwrap
from pathlib import Path

import numpy as np
import pytest

import coopdyn
from coopdyn.control import run

DATA = Path(__file__).resolve().parent / "data"
pytest.importorskip("casadi")  # generating a user's law needs the generator

# A PD law on the object pose through the grasp map's pseudo-inverse and J^T, with an integral of
# the pose error (a state), the commanded wrench as a signal, and gravity compensation of arms
# and object: simple enough to check its numbers by hand from the record.
PD_LAW = '''
import casadi as ca
PARAMS = {"Kp": 400.0, "Kd": 80.0, "Ki": 0.0}
STATES = {"integral": 3}
SIGNALS = {"wrench_cmd": {"size": 3, "unit": "N, N m", "description": "commanded object wrench"}}


def control(c):
    e = c.pose_des - c.pose
    F = c.p["Kp"] * e + c.p["Kd"] * (c.twist_des - c.twist) + c.p["Ki"] * c.states["integral"] + c.b_o
    f = c.grasp_map_pinv @ F + c.E @ c.t_des
    tau = c.jacobian_transpose_times(f) + ca.vertcat(*[c.C[i] for i in range(c.n_arms)])
    return {"tau": tau, "states": {"integral": c.states["integral"] + e * c.dt}, "signals": {"wrench_cmd": F}}
'''


def _law(tmp_path, text, name="my_law.py"):
    p = tmp_path / name
    p.write_text(textwrap.dedent(text))
    return p


def test_paper_scenarios_give_the_numbers_of_the_laws_before_the_law_api():
    """Every bundled scenario, every recorded signal (every 2000th sample) and the per-run values:
    equal to the numbers the hand-written MIC/AOC/OIC kernels gave before the built-ins became law
    files (tests/data/regression_signals.npz, recorded with commit c9776d3), to 1e-12 relative."""
    ref = np.load(DATA / "regression_signals.npz")
    names = sorted({k.split("/")[0] for k in ref.files})
    assert set(names) == set(coopdyn.bundled_scenarios())
    for nm in names:
        r = coopdyn.run_scenario(nm)
        for key in (k for k in ref.files if k.startswith(nm + "/")):
            sig = key.split("/", 1)[1]
            want = ref[key]
            got = r.signals[sig] if sig in ("saturation_time", "y_final") else r.signals[sig][::2000]
            assert got.shape == want.shape, (nm, sig)
            fin = np.isfinite(want)
            assert np.array_equal(fin, np.isfinite(got)), (nm, sig)
            scale = max(np.abs(want[fin]).max(initial=0.0), 1e-300)
            assert np.abs(got[fin] - want[fin]).max(initial=0.0) <= 1e-12 * scale, (nm, sig)


def test_builtin_law_declarations(three_arm):
    law = coopdyn.load_law("mic", three_arm)
    assert law.builtin and law.params == ("m_des", "Kp", "Kd", "rho", "Kt", "Kti", "Kp_null", "Kd_null")
    assert law.states == [("t_int", 3, True)] and law.signals[0][:2] == ("internal_meas", 3)
    assert [nm for nm, _ in law.record_layout(three_arm)][-1] == "internal_meas"
    assert coopdyn.load_law(law, three_arm) is law
    with pytest.raises(coopdyn.LawError, match="no built-in law 'pid'"):
        coopdyn.load_law("pid", three_arm)


def test_a_copy_of_mic_as_a_user_law_equals_the_builtin(three_arm, tmp_path):
    """The same law file loaded as a user's law (own generated files, own library) gives the
    built-in's run bit for bit: one code path for every law."""
    src = Path(coopdyn.__file__).parent / "laws" / "mic.py"
    p = _law(tmp_path, src.read_text(), "mic_copy.py")
    kw = dict(duration=3.0, grasps="FFF", internal={"mode": "closed", "Kt": 2.0, "Kti": 20.0, "t_des": [1.0, -2.0, 0.5]},
              path={"L": 0.2, "A": 0.05, "T": 3.0})
    a = run(three_arm, "mic", **kw)
    b = run(three_arm, str(p), **kw)
    assert not b.attrs["law_file"] is None and b.attrs["controller"] == "mic_copy"
    for k, v in a.signals.items():
        assert np.array_equal(v, b.signals[k], equal_nan=True), k


def test_user_law_runs_with_its_parameters_states_and_signals(three_arm, tmp_path):
    p = _law(tmp_path, PD_LAW)
    law = coopdyn.load_law(p, three_arm)
    assert law.params == ("Kp", "Kd", "Ki") and law.states == [("integral", 3, False)]
    assert not law.uses_f_meas
    q0, _ = three_arm.initial_state()
    start = q0[-3:] + np.array([0.01, -0.01, 0.02])
    ini = three_arm.consistent_state(start)
    r = run(three_arm, law, duration=2.0, grasps="FFF", initial=ini, params={"Kp": 300.0, "Kd": 60.0},
            path={"L": 0.0, "A": 0.0, "start": q0[-3:].tolist()}, record_every=1)
    assert r.success and r.wrench_cmd.shape == (len(r), 3)
    assert r.attrs["law_params"] == {"Kp": 300.0, "Kd": 60.0, "Ki": 0.0}
    # the recorded command is the law's formula on the recorded pose and twist (+ gravity term 0)
    e, ed = r.pose_des - r.pose, r.vel_des - r.qd[:, -3:]
    assert np.allclose(r.wrench_cmd, 300.0 * e + 60.0 * ed, atol=1e-9)
    # the pose error decays (PD on a flexibly held object)
    assert np.abs(e[-1]).max() < 0.3 * np.abs(e[0]).max()
    # undeclared parameters are refused, naming the law and its parameters
    with pytest.raises(coopdyn.StateError, match="has no parameter 'Kq'.*Kp, Kd, Ki"):
        run(three_arm, law, duration=0.1, params={"Kq": 1.0})
    with pytest.warns(UserWarning, match=r"\['m_des'\] are not parameters of law 'my_law'"):
        run(three_arm, law, duration=0.1, gains={"m_des": 3.0})


def test_state_integrates_and_anti_windup_holds_it_while_saturated(three_arm, tmp_path):
    """A state s' = s + e dt recorded as a signal: it is the running sum of the recorded errors;
    declared anti-windup, it stops while a joint saturates (torque limit forced by a huge gain)."""
    law_text = PD_LAW.replace('STATES = {"integral": 3}', 'STATES = {"integral": {"size": 3, "anti_windup": AW}}')
    law_text = law_text.replace('SIGNALS = {"wrench_cmd": {"size": 3, "unit": "N, N m", "description": "commanded object wrench"}}',
                                'SIGNALS = {"wrench_cmd": 3, "integral_now": 3}')
    law_text = law_text.replace('"signals": {"wrench_cmd": F}', '"signals": {"wrench_cmd": F, "integral_now": c.states["integral"]}')
    q0, _ = three_arm.initial_state()
    ini = three_arm.consistent_state(q0[-3:] + np.array([0.01, 0.0, 0.0]))
    out = {}
    for aw in (False, True):
        p = _law(tmp_path, law_text.replace("AW", str(aw)), f"pd_aw_{aw}.py")
        out[aw] = run(three_arm, str(p), duration=0.5, grasps="FFF", initial=ini, record_every=1,
                      params={"Kp": 3e4, "Kd": 600.0} if aw else {"Kp": 300.0},
                      path={"L": 0.0, "A": 0.0, "start": q0[-3:].tolist()})
    r = out[False]
    e = r.pose_des - r.pose
    # integral_now at sample k is the sum of e * dt over the samples before k
    want = np.vstack([np.zeros(3), np.cumsum(e[:-1] * 1e-3, axis=0)])
    assert np.allclose(r.integral_now, want, atol=1e-15)
    r = out[True]
    sat = r.saturated.any(axis=1)
    assert sat.any() and not sat.all()
    e = r.pose_des - r.pose
    steps = np.diff(r.integral_now, axis=0)
    held = sat[:-1]
    assert np.array_equal(steps[held], np.zeros_like(steps[held]))
    assert np.allclose(steps[~held], e[:-1][~held] * 1e-3, atol=1e-15)


@pytest.mark.filterwarnings("ignore:.*are not parameters of law:UserWarning")
@pytest.mark.filterwarnings("ignore:.*does not declare them:UserWarning")
def test_user_law_in_batch_equals_single_runs_and_sweeps_by_name(three_arm, tmp_path):
    p = _law(tmp_path, PD_LAW)
    sc = tmp_path / "pd.toml"
    sc.write_text(textwrap.dedent(f'''
        name = "pd"
        base = "mic_flexible"
        controller = "{p.name}"
        duration = 1.0
        [params]
        Kp = 250.0
    '''))
    single = coopdyn.run_scenario(sc, record_every=10)
    assert single.attrs["law_params"]["Kp"] == 250.0 and single.attrs["controller"] == "my_law"
    b = coopdyn.rollout(sc, params={"Kp": [250.0, 500.0], "arm2.k": [120.0, 150.0]}, record=10)
    assert list(b.metrics["Kp"]) == [250.0, 500.0] and b.metrics["success"].all()
    for k, v in single.signals.items():
        assert np.array_equal(v, b.signals[0].signals[k], equal_nan=True), k
    s = coopdyn.rollout(sc, params={"Kp": [250.0, 500.0], "arm2.k": [120.0, 150.0]}, record=10,
                        engine="scalar")
    for x, y in zip(b.signals, s.signals):
        for k, v in x.signals.items():
            assert np.array_equal(v, y.signals[k], equal_nan=True), k
    with pytest.raises(coopdyn.StateError, match="law 'my_law'"):
        coopdyn.rollout(sc, params={"m_des": [1.0, 2.0]})
    # a sweep file over the law's gains
    sw = tmp_path / "pd_sweep.toml"
    sw.write_text(textwrap.dedent(f'''
        name = "pd_sweep"
        scenario = "{sc.name}"
        [grid]
        Kp = [100.0, 400.0]
        Kd = [40.0, 80.0]
    '''))
    from coopdyn.sweep import load_sweep, read_sweep, run_sweep
    d = load_sweep(sw)
    assert d["n_members"] == 4
    table = read_sweep(run_sweep(sw, tmp_path / "out", progress=False))
    assert len(table) == 4 and table["success"].all() and sorted(set(table["Kd"])) == [40.0, 80.0]


BAD_LAWS = [
    ("PARAMS = {}\n", "must define a function control"),
    ("PARAMS = {'Kp': 'high'}\ndef control(c):\n    return {'tau': 0}\n", "default must be a finite number"),
    ("PARAMS = {}\ndef control(c):\n    return {'tau': [1.0, 2.0]}\n", "'tau' has shape 2x1, expected 6 joint torques"),
    ("PARAMS = {}\ndef control(c):\n    return {'torque': 0}\n", "must return a dict with 'tau'"),
    ("PARAMS = {}\ndef control(c):\n    return {'tau': c.p['Kp'] * c.q[:6]}\n", "c.p\\['Kp'\\] is used but not declared in PARAMS"),
    ("PARAMS = {}\nSTATES = {'s': 2}\ndef control(c):\n    return {'tau': c.q[:6], 'states': {'s': c.q[:3]}}\n",
     "state 's' has shape 3x1, expected 2 values"),
    ("PARAMS = {}\nSTATES = {'s': 2}\ndef control(c):\n    return {'tau': c.q[:6], 'states': {'u': c.q[:2]}}\n",
     "updates \\['u'\\], not declared in STATES"),
    ("PARAMS = {}\nSIGNALS = {'w': 3}\ndef control(c):\n    return {'tau': c.q[:6]}\n", "declares \\['w'\\] but"),
    ("PARAMS = {}\ndef control(c):\n    x = 1\n    y = x / 0\n    return {'tau': c.q[:6]}\n",
     "ZeroDivisionError: division by zero \\(line 4: y = x / 0\\)"),
    ("PARAMS = {}\ndef control(c):\n    import casadi as ca\n    return {'tau': ca.SX.sym('k', 6)}\n",
     "depends on symbols that are not inputs"),
    ("PARAMS = {}\nSTATES = {'s': 'n_bogus'}\ndef control(c):\n    return {'tau': c.q[:6]}\n", "size must be"),
    ("PARAMS = {}\ndef control(c)\n    return 1\n", "not valid Python"),
    ("import nosuchmodule\n", "ModuleNotFoundError"),
    ("PARAMS = {}\nSIGNALS = {'energy': 1}\ndef control(c):\n    return {'tau': c.q[:6]}\n",
     "\\['energy'\\] are names of signals every run records"),
    ("PARAMS = {}\ndef control(c):\n    return {'tau': c.q[:6], 'pose_des': c.pose[:2]}\n",
     "'pose_des' has shape 2x1, expected 3 values \\(x, y \\[m\\], phi \\[rad\\]\\)"),
    ("PARAMS = {}\ndef control(c):\n    return {'tau': c.q[:6], 't_des': [1.0, 2.0]}\n",
     "'t_des' has shape 2x1, expected 3 internal forces"),
    ("PARAMS = {}\ndef control(c):\n    return {'tau': c.q[:6], 'ee_des': c.q[:6]}\n",
     "unknown keys \\['ee_des'\\] \\(known: tau, states, signals, pose_des, twist_des, accel_des, t_des\\)"),
]


@pytest.mark.parametrize("text,match", BAD_LAWS, ids=[m[:30] for _, m in BAD_LAWS])
def test_wrong_law_files_are_refused_with_file_and_reason(three_arm, tmp_path, text, match):
    p = _law(tmp_path, text, "bad_law.py")
    with pytest.raises(coopdyn.LawError, match=match) as e:
        coopdyn.load_law(p, three_arm)
    assert "bad_law.py" in str(e.value)


def test_a_law_file_that_is_missing_is_named(three_arm, tmp_path):
    with pytest.raises(coopdyn.LawError, match="nope.py: law file not found"):
        coopdyn.load_law(tmp_path / "nope.py", three_arm)
    sc = tmp_path / "s.toml"
    sc.write_text('name = "s"\nbase = "mic_flexible"\ncontroller = "gone.py"\n')
    with pytest.raises(coopdyn.SpecError, match="controller.*gone.py does not exist"):
        coopdyn.load_scenario(sc)


def test_a_user_laws_own_kt_default_is_kept_and_its_signals_are_sweep_series(three_arm, tmp_path):
    """A law declaring Kt keeps its PARAMS default unless internal.Kt is given; a sweep's [series]
    may record the law's own signals."""
    p = _law(tmp_path, PD_LAW.replace('PARAMS = {"Kp": 400.0, "Kd": 80.0, "Ki": 0.0}',
                                      'PARAMS = {"Kp": 400.0, "Kd": 80.0, "Ki": 0.0, "Kt": 0.25}'))
    r = run(three_arm, str(p), duration=0.05, grasps="FFF", path={"L": 0.0, "A": 0.0})
    assert r.attrs["law_params"]["Kt"] == 0.25
    r = run(three_arm, str(p), duration=0.05, grasps="FFF", path={"L": 0.0, "A": 0.0},
            internal={"mode": "closed", "Kt": 0.5, "Kti": 1.0})
    assert r.attrs["law_params"]["Kt"] == 0.5
    sc = tmp_path / "pd.toml"
    sc.write_text(f'name = "pd"\nbase = "mic_flexible"\ncontroller = "{p.name}"\nduration = 0.2\n'
                  f'[gains]\n[internal]\nmode = "open"\nKt = 0.0\nKti = 0.0\n')
    sw = tmp_path / "sw.toml"
    sw.write_text('name = "sw"\nscenario = "pd.toml"\n[grid]\nKp = [100.0, 200.0]\n'
                  '[series]\nevery = 10\nsignals = ["pose", "wrench_cmd"]\n')
    from coopdyn.sweep import load_sweep, read_series, run_sweep
    assert load_sweep(sw)["series"]["signals"] == ["pose", "t", "wrench_cmd"]
    out = run_sweep(sw, tmp_path / "out", progress=False)
    assert read_series(out, 1)["wrench_cmd"].shape == (21, 3)
    sw.write_text(sw.read_text().replace('"wrench_cmd"', '"wrench_cmdx"'))
    with pytest.raises(coopdyn.SpecError, match="unknown \\['wrench_cmdx'\\].*law 'my_law''s signals wrench_cmd"):
        load_sweep(sw)


def test_compiled_loops_are_bound_from_the_manifest_and_check_their_arguments(three_arm):
    """Every loop entry point (controlled run, SIMD batch, joint-PD simulate) is bound once with
    the argument types and sizes the manifest describes; a call by name with a missing, wrongly
    typed or too short argument is refused before C sees it."""
    from coopdyn.loops import Loop
    mode = three_arm.manifest["modes"]["RRR"]
    for key in ("run", "simulate_loop"):
        desc = mode[key]
        loop = Loop(three_arm.kernels("RRR")["_lib"], desc)
        assert loop.names == [a[0] for a in desc["args"]] and len(loop._f.argtypes) == len(desc["args"])
    loop, lanes = three_arm.batch_loop("RRR")
    assert lanes in (2, 4, 8) and loop.names[:2] == ["law", "n_mem"]
    sim = Loop(three_arm.kernels("RRR")["_lib"], mode["simulate_loop"])
    with pytest.raises(coopdyn.StateError, match="missing arguments"):
        sim({"rows": 1}, y0=np.zeros(6))
    args = {nm: (np.zeros(200) if t == "f64*" else np.zeros(4, dtype=np.int64) if t == "i64*" else 1)
            for nm, t, _ in mode["simulate_loop"]["args"]}
    args["rec_q"] = np.zeros(3)
    with pytest.raises(coopdyn.StateError, match="'rec_q' needs 18 values, got 3"):
        sim({"rows": 2}, **args)
    args["rec_q"] = np.zeros(18, dtype=np.float32)
    with pytest.raises(coopdyn.StateError, match="'rec_q' must be a C-contiguous float64"):
        sim({"rows": 2}, **args)
    bad = dict(mode["simulate_loop"], args=mode["simulate_loop"]["args"] + [["x", "f32*", 1]])
    with pytest.raises(coopdyn.KernelError, match="unknown argument types"):
        Loop(three_arm.kernels("RRR")["_lib"], bad)


def test_builtin_loop_gains_go_through_internal_and_clashing_names_are_refused(three_arm, tmp_path):
    """A built-in law's Kt/Kti decide whether grasp forces are measured: given as params they are
    refused (internal.mode/Kt/Kti is their one place); a law parameter named like a plant parameter
    cannot be varied in a rollout (it would set both)."""
    with pytest.raises(coopdyn.StateError, match=r"\['Kt'\] of the built-in law 'mic'.*internal="):
        run(three_arm, "mic", duration=0.1, params={"Kt": 0.5})
    p = _law(tmp_path, PD_LAW.replace('PARAMS = {"Kp": 400.0, "Kd": 80.0, "Ki": 0.0}',
                                      'PARAMS = {"Kp": 400.0, "Kd": 80.0, "Ki": 0.0, "m_obj": 1.0}'), "clash.py")
    with pytest.raises(coopdyn.StateError, match=r"law 'clash' declares \['m_obj'\], which are also plant"):
        coopdyn.rollout("mic_flexible", system=three_arm, params={"m_obj": [2.0, 3.0]},
                        overrides={"controller": str(p), "duration": 0.1})


def test_a_sweep_does_not_resume_results_of_an_edited_law(three_arm, tmp_path):
    from coopdyn.sweep import _hash, load_sweep
    p = _law(tmp_path, PD_LAW)
    (tmp_path / "pd.toml").write_text(f'name = "pd"\nbase = "mic_flexible"\ncontroller = "{p.name}"\nduration = 0.1\n')
    sw = tmp_path / "sw.toml"
    sw.write_text('name = "sw"\nscenario = "pd.toml"\n[grid]\nKp = [100.0, 200.0]\n')
    h1 = _hash(load_sweep(sw))
    p.write_text(PD_LAW.replace('"Kd": 80.0', '"Kd": 81.0'))
    assert _hash(load_sweep(sw)) != h1
    # nor of an edited module the law imports from its folder
    (tmp_path / "pd_gains.py").write_text("KD = 81.0\n")
    p.write_text("import pd_gains\n" + PD_LAW)
    h2 = _hash(load_sweep(sw))
    (tmp_path / "pd_gains.py").write_text("KD = 82.0\n")
    assert _hash(load_sweep(sw)) != h2


@pytest.mark.parametrize("law", ["mic", "aoc"])
def test_integral_costs_are_the_sums_over_the_control_samples(three_arm, law):
    """pose_err_sq, ee_err_sq, internal_err_sq, torque_sq and contact_force_sq (the cost terms of
    coopdyn.sensitivity and coopdyn.tune) accumulated in the compiled loop equal NumPy's left rectangle sums over the recorded
    control samples (control_dt = 2 dt: every other recorded step), rho^2 = I_obj / m_obj."""
    r = run(three_arm, law, duration=3.0, grasps="FFF", dt=5e-4, control_dt=1e-3, record_every=1,
            path={"L": 0.1, "A": 0.02, "T": 2.5}, internal={"t_des": [1.0, -1.0, 0.5]},
            obstacle={"normal": [-1.0, 0.0], "point": [0.35 + 0.26, 0.0], "contact_point": [0.35, 0.0],
                      "stiffness": 1e5, "damping": 5e3})
    k = (np.arange(len(r)) % 2 == 0) & (r.t < 3.0 - 1e-12)
    T = 1e-3
    P = r.attrs["params"]
    e = (r.pose_des - r.pose)[k]
    want = {"pose_err_sq": np.sum(e[:, 0] ** 2 + e[:, 1] ** 2 + P["I_obj"] / P["m_obj"] * e[:, 2] ** 2) * T,
            "ee_err_sq": np.sum((r.ee_pos_des - r.ee_pos)[k] ** 2) * T,
            "internal_err_sq": np.sum((r.internal - r.internal_des)[k] ** 2) * T,
            "torque_sq": np.sum(r.tau[k] ** 2) * T,
            "contact_force_sq": np.sum(r.f_contact[k] ** 2) * T}
    assert want["contact_force_sq"] > 0 and want["internal_err_sq"] > 0  # the run touches the wall
    for nm, v in want.items():
        assert r.metrics[nm] == pytest.approx(v, rel=1e-12), nm


# A law whose torque offset comes from a helper beside it, which takes it from a package there:
# law -> my_helpers -> tuning.values (stdlib and site-packages imports are not the law's own).
HELPER_LAW = '''
import math
import casadi as ca
import numpy as np
from my_helpers import offset
PARAMS = {"Kp": 400.0, "Kd": 80.0}


def control(c):
    F = c.p["Kp"] * (c.pose_des - c.pose) + c.p["Kd"] * (c.twist_des - c.twist) + c.b_o
    f = c.grasp_map_pinv @ F + c.E @ c.t_des
    return {"tau": c.jacobian_transpose_times(f) + ca.vertcat(*c.C) + offset(c.n_joints) * math.cos(0.0)}
'''
HELPER = '''
import casadi as ca
from tuning import values


def offset(n):
    return values.OFFSET * ca.DM.ones(n)
'''


def test_editing_a_local_module_the_law_imports_regenerates_the_law(three_arm, tmp_path, monkeypatch):
    """The law's cache key covers the modules it imports from its folder, transitively: editing
    the package module two imports away regenerates the law and changes its torques by the edit,
    even though this process had imported the helper itself before (the law's generation imports
    it afresh and leaves the process's own module in place); rewriting a helper unchanged reuses
    the cached law without generating."""
    import sys
    from coopdyn import law as law_mod
    monkeypatch.setenv("COOPDYN_CACHE_DIR", str(tmp_path / "cache"))
    d = tmp_path / "laws"
    (d / "tuning").mkdir(parents=True)
    p = _law(d, HELPER_LAW, "offset_law.py")
    (d / "my_helpers.py").write_text(HELPER)
    (d / "tuning" / "__init__.py").write_text("")
    values = d / "tuning" / "values.py"
    values.write_text("OFFSET = 0.0\n")
    assert list(law_mod.local_modules(p)) == ["my_helpers", "tuning", "tuning.values"]

    generated = []
    real = law_mod._generate
    monkeypatch.setattr(law_mod, "_generate", lambda *a: (generated.append(a[0]), real(*a)))
    kw = dict(duration=0.002, grasps="RRR", path={"L": 0.0, "A": 0.0}, obstacle=None, record_every=1)

    def fresh_law():
        three_arm._shared.pop("laws", None)  # as a new process would: only the cache on disk
        return coopdyn.load_law(p, three_arm)

    monkeypatch.syspath_prepend(str(d))
    try:
        import my_helpers  # the user's own import of the helper, in this process
        a = fresh_law()
        r_a = run(three_arm, a, **kw)
        assert len(generated) == 1
        (d / "my_helpers.py").write_text(HELPER)  # the same bytes, a new modification time
        assert fresh_law().folder == a.folder and len(generated) == 1

        values.write_text("OFFSET = 2.5\n")
        b = fresh_law()
        assert len(generated) == 2 and b.folder != a.folder
        assert b.entry["source_hash"] != a.entry["source_hash"]
        r_b = run(three_arm, b, **kw)
        # the same start and the same law but for the helper's offset: every commanded torque at
        # the first sample is 2.5 N m higher
        assert np.allclose(r_b.tau_cmd[0] - r_a.tau_cmd[0], 2.5, rtol=0, atol=1e-9)
        assert sys.modules["my_helpers"] is my_helpers and my_helpers.values.OFFSET == 0.0
    finally:
        for m in [m for m in sys.modules if m.split(".")[0] in ("my_helpers", "tuning")]:
            del sys.modules[m]


def test_local_modules_resolve_as_python_imports_them_from_the_laws_folder(tmp_path):
    """Packages with relative imports, namespace packages and `from pkg import submodule` are
    followed; the standard library (even a file of that name beside the law), site-packages and
    files the law does not import are not its sources."""
    from coopdyn.law import local_modules, sources_hash
    files = {"law.py": "import json\nimport numpy\nimport pkg\nimport ns.mod\nfrom helpers_a import thing\n",
             "helpers_a.py": "thing = 1\n", "json.py": "", "unused.py": "",
             "pkg/__init__.py": "from .sub import f\n", "pkg/sub.py": "from . import deep\nf = 1\n",
             "pkg/deep.py": "X = 1\n", "ns/mod.py": ""}
    for name, text in files.items():
        (tmp_path / name).parent.mkdir(exist_ok=True)
        (tmp_path / name).write_text(text)
    law = tmp_path / "law.py"
    mods = local_modules(law)
    assert mods == {"helpers_a": tmp_path / "helpers_a.py", "ns.mod": tmp_path / "ns" / "mod.py",
                    "pkg": tmp_path / "pkg" / "__init__.py", "pkg.deep": tmp_path / "pkg" / "deep.py",
                    "pkg.sub": tmp_path / "pkg" / "sub.py"}
    h = sources_hash(law)
    (tmp_path / "unused.py").write_text("X = 2\n")
    assert sources_hash(law) == h
    (tmp_path / "pkg" / "deep.py").write_text("X = 2\n")
    assert sources_hash(law) != h


# A PD on a target offset from the task by dx along x, with commanded internal forces t1..t3; it
# publishes both, so the record and the metrics measure against them.
TARGET_LAW = '''
import casadi as ca
PARAMS = {"Kp": 400.0, "Kd": 80.0, "dx": 0.0, "t1": 0.0, "t2": 0.0, "t3": 0.0}


def control(c):
    target = c.pose_des + ca.vertcat(c.p["dx"], 0, 0)
    t_cmd = ca.vertcat(c.p["t1"], c.p["t2"], c.p["t3"])
    F = c.p["Kp"] * (target - c.pose) + c.p["Kd"] * (c.twist_des - c.twist) + c.b_o
    f = c.grasp_map_pinv @ F + c.E @ t_cmd
    return {"tau": c.jacobian_transpose_times(f) + ca.vertcat(*c.C), "pose_des": target, "t_des": t_cmd}
'''


def test_a_law_publishes_its_own_targets_for_the_record_and_the_metrics(three_arm, tmp_path):
    """The recorded pose_des and internal_des are what the law returned, the desired grasp points
    those of a rigid body at its pose target, and the compiled metrics measure against them: the
    object settles on the offset target (the pose error decays from dx) and the rigid grasps
    transmit the commanded internal forces (their error is small against them, not against the
    scenario's zero schedule). Batch members equal single runs bit for bit."""
    p = _law(tmp_path, TARGET_LAW, "target_law.py")
    dx, T = 0.01, np.array([5.0, -3.0, 2.0])
    q0, _ = three_arm.initial_state()
    kw = dict(duration=4.0, grasps="RRR", path={"L": 0.0, "A": 0.0}, obstacle=None)
    r = run(three_arm, str(p), params={"dx": dx, "t1": T[0], "t2": T[1], "t3": T[2]}, **kw)
    assert r.success
    # the task holds the start pose: the target is dx beside it
    assert np.allclose(r.pose_des, q0[-3:] + [dx, 0.0, 0.0], rtol=0, atol=1e-15)
    assert np.array_equal(r.internal_des, np.tile(T, (len(r), 1)))
    P = three_arm.param_dict()
    ph = r.pose_des[:, 2]
    for i in range(three_arm.n_arms):
        gx, gy = P[f"arm{i + 1}.grasp_x"], P[f"arm{i + 1}.grasp_y"]
        want = r.pose_des[:, :2] + np.stack([np.cos(ph) * gx - np.sin(ph) * gy, np.sin(ph) * gx + np.cos(ph) * gy], 1)
        assert np.allclose(r.ee_pos_des[:, i], want, rtol=0, atol=1e-12)
    e = np.linalg.norm((r.pose_des - r.pose)[:, :2], axis=1)
    assert e[0] == pytest.approx(dx, rel=1e-12) and e[-1] < 0.1 * dx
    assert r.metrics["pos_err_max"] == pytest.approx(e.max(), rel=1e-12)
    after = r.t >= 2.0  # the internal-force metrics' settling window
    assert r.metrics["internal_err_max"] < 0.05 * np.abs(T).max()
    assert r.metrics["internal_err_max"] == pytest.approx(np.abs(r.internal - T)[after].max(), rel=1e-12)
    assert np.abs(r.internal[after]).max() > 0.9 * np.abs(T).max()  # far from the schedule's zero
    # SIMD batch and scalar engine: each member is its single run
    sc = tmp_path / "target.toml"
    sc.write_text(textwrap.dedent(f'''
        name = "target"
        system = "three_arm"
        grasps = "RRR"
        controller = "{p.name}"
        duration = 0.5
        record_every = 1
        [path]
        L = 0.0
        A = 0.0
        [params]
        t2 = {T[1]}
        t3 = {T[2]}
    '''))
    members = {"dx": [dx, -dx], "t1": [T[0], 0.0]}
    b = coopdyn.rollout(sc, params=members, record=1)
    s = coopdyn.rollout(sc, params=members, record=1, engine="scalar")
    for m, (x, t1) in enumerate(zip(*members.values())):
        single = coopdyn.run_scenario(sc, params={"dx": x, "t1": t1})
        assert single.pose_des[0, 0] == pytest.approx(q0[-3] + x, abs=1e-15) and single.internal_des[0, 0] == t1
        for k, v in single.signals.items():
            assert np.array_equal(v, b.signals[m].signals[k], equal_nan=True), (m, k)
            assert np.array_equal(v, s.signals[m].signals[k], equal_nan=True), (m, k)
        assert b.metrics["pos_err_max"][m] == single.metrics["pos_err_max"]
