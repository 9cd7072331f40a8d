"""coopdyn.envs: both environments follow Gymnasium's API (check_env for the single one, the
vector API and its spaces for the batch one); a zero residual reproduces the compiled controlled
run bit for bit; vector members equal single environments bit for bit."""
import warnings

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium")
from gymnasium.utils.env_checker import check_env  # noqa: E402

import coopdyn  # noqa: E402
from coopdyn import StateError, envs  # noqa: E402

SCEN = "mic_flexible_contact"


def _eq(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and np.array_equal(a.view(np.int64), b.view(np.int64))


@pytest.mark.parametrize("residual", [False, True])
def test_check_env(three_arm, residual):
    env = envs.CooperativeCarry(SCEN, residual=residual, duration=0.05, system=three_arm, start_noise=0.01)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # infinite observation bounds, no spec for render modes
        check_env(env)
    obs, info = env.reset(seed=3)
    assert env.observation_space.contains(obs) and info["status"] == "running"


def test_zero_residual_reproduces_the_compiled_run(three_arm):
    env = envs.CooperativeCarry(SCEN, residual=True, duration=0.3, system=three_arm)
    env.reset(seed=0)
    qs, done, total = [env.sim.q[0].copy()], False, 0.0
    while not done:
        obs, r, term, trunc, info = env.step(np.zeros(env.action_space.shape))
        qs.append(env.sim.q[0].copy())
        total += r
        done = term or trunc
    assert trunc and not term and len(qs) == 301 and total < 0
    res = coopdyn.run_scenario(SCEN, duration=0.3, system=three_arm, record_every=1)
    assert _eq(np.asarray(res.signals["q"]), np.array(qs))
    # torque mode with the law's torques as action: the same trajectory again
    env2 = envs.CooperativeCarry(SCEN, duration=0.3, system=three_arm)
    env2.reset(seed=0)
    for k in range(50):
        env2.step(env2._p.law_tau[0].copy())
    assert _eq(env2.sim.q[0], qs[50])


def test_vector_members_equal_single_envs_and_autoreset(three_arm):
    n = 5
    venv = envs.CooperativeCarryVector(n, SCEN, residual=True, duration=0.02, system=three_arm)
    assert venv.observation_space.shape == (n,) + venv.single_observation_space.shape
    assert venv.action_space.shape == (n,) + venv.single_action_space.shape
    singles = [envs.CooperativeCarry(SCEN, residual=True, duration=0.02, system=three_arm) for _ in range(n)]
    obs, _ = venv.reset(seed=1)
    for m, e in enumerate(singles):
        assert _eq(obs[m], e.reset(seed=1)[0])
    rng = np.random.default_rng(0)
    for k in range(20):
        act = rng.normal(0, 5, venv.action_space.shape)
        obs, rew, term, trunc, _ = venv.step(act)
        assert venv.observation_space.contains(obs)
        for m, e in enumerate(singles):
            o, r, te, tr, _ = e.step(act[m])
            assert _eq(obs[m], o) and rew[m] == r and term[m] == te and trunc[m] == tr
    assert trunc.all()  # 20 control periods of 1 ms
    obs, rew, term, trunc, _ = venv.step(np.zeros(venv.action_space.shape))  # next-step autoreset
    assert np.all(rew == 0) and not term.any() and not trunc.any() and np.all(venv.sim.t == 0)
    assert _eq(obs[0], singles[0].reset(seed=1)[0])


def test_failure_terminates_and_bad_action(three_arm):
    env = envs.CooperativeCarry("mic_rigid_contact", duration=2.0, system=three_arm)
    env.reset(seed=0)
    with pytest.raises(StateError, match="'action'"):
        env.step(np.zeros(4))
    done = False
    for _ in range(2000):
        obs, r, term, trunc, info = env.step(np.full(6, 100.0))  # full torque: the chain jams
        if term or trunc:
            break
    assert term and r == -envs.FAIL_PENALTY and "stopped at" in info["status"]
    assert env.observation_space.contains(obs)
    with pytest.raises(StateError, match="reward_weights"):
        envs.CooperativeCarry(SCEN, system=three_arm, reward_weights={"speed": 1.0})


def test_vector_env_passes_gymnasiums_generic_checks(three_arm):
    """Gymnasium has no checker for vector environments; the checks of env_checker that take any
    environment with reset/spaces pass (the step checks assume scalar done flags)."""
    from gymnasium.utils import env_checker as ec
    venv = envs.CooperativeCarryVector(3, SCEN, duration=0.02, start_noise=0.01, system=three_arm)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ec.check_reset_return_type(venv)
        ec.check_reset_seed_determinism(venv)
        ec.check_reset_options(venv)
        ec.check_space_limit(venv.single_observation_space, "observation")
        ec.check_space_limit(venv.single_action_space, "action")
    a, _ = venv.reset(seed=5)
    b, _ = venv.reset(seed=5)
    c, _ = venv.reset(seed=6)
    assert _eq(a, b) and not _eq(a, c)


def test_example_notebook_runs(capsys):
    import runpy
    from pathlib import Path
    path = Path(__file__).resolve().parents[1] / "examples" / "04_python_in_the_loop.py"
    src = path.read_text().replace("DURATION = 2.0", "DURATION = 0.05")
    assert src != path.read_text()
    tmp = Path(__file__).resolve().parent / ".nb04_short.py"
    try:
        tmp.write_text(src)
        runpy.run_path(str(tmp))
    finally:
        tmp.unlink(missing_ok=True)
    out = capsys.readouterr().out
    assert "random torques" in out and "built-in law" in out and "16 members" in out


def test_registered_with_gymnasium(three_arm):
    env = gym.make(envs.ENV_ID, scenario=SCEN, duration=0.01)  # no System in the spec: it is deep-copied
    assert isinstance(env.unwrapped, envs.CooperativeCarry)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        check_env(env.unwrapped)  # with a spec: also the re-make and close checks
    obs, _ = env.reset(seed=0)
    env.step(np.zeros(env.action_space.shape))
    venv = gym.make_vec(envs.ENV_ID, num_envs=3, scenario=SCEN, duration=0.01, system=three_arm)
    assert isinstance(venv, envs.CooperativeCarryVector) and venv.num_envs == 3
    venv.close()
    env.close()


def test_saturating_run_with_the_closed_tension_loop_reproduces_the_compiled_run(three_arm):
    """High gains saturate the joints most of the time: the environment holds the law's
    anti-windup states (the tension integral) exactly as the compiled loop does."""
    kw = dict(duration=0.3, gains={"Kp": 3e5, "Kd": 3e3}, path={"L": 0.3, "A": 0.1, "T": 0.3})
    res = coopdyn.run_scenario(SCEN, system=three_arm, record_every=1, **kw)
    sat = res.saturated.any(axis=1)
    assert 0.5 < sat.mean() < 1.0 and res.attrs["internal"]["mode"] == "closed"
    env = envs.CooperativeCarry(SCEN, residual=True, system=three_arm, **kw)
    env.reset(seed=0)
    qs, done = [env.sim.q[0].copy()], False
    while not done:
        _, _, term, trunc, _ = env.step(np.zeros(env.action_space.shape))
        qs.append(env.sim.q[0].copy())
        done = term or trunc
    assert _eq(np.asarray(res.signals["q"]), np.array(qs))


# Two walls with Coulomb friction and three object points met within the first control periods
# (a right wall ahead of the two leading points, a floor under the bottom one); the short path
# pushes the object into the right wall and along the floor.
CONTACTS = dict(obstacle={"enabled": False}, path={"L": 0.08, "A": -0.02, "T": 0.3},
                obstacles=[{"normal": [-1.0, 0.0], "point": [0.61, 0.0], "stiffness": 1e5, "damping": 5e3,
                            "mu": 0.3, "v_eps": 0.02},
                           {"normal": [0.0, 1.0], "point": [0.0, 0.85], "stiffness": 1e5, "damping": 5e3,
                            "mu": 0.5, "v_eps": 0.02}],
                contact_points=[[0.35, 0.05], [0.35, -0.05], [0.0, -0.1]])


def test_contact_pairs_zero_residual_reproduces_the_compiled_run(three_arm):
    """[[obstacles]] and contact_points reach the environment as they reach run_scenario: a zero
    residual gives the run's states, and the observation's errors and contact force (the pairs'
    resultant) are the run's recorded ones."""
    res = coopdyn.run_scenario(SCEN, duration=0.3, system=three_arm, record_every=1, **CONTACTS)
    assert res.f_contact.shape == (len(res), 6, 2) and (res.penetration > 0).any(axis=0).sum() >= 3
    env = envs.CooperativeCarry(SCEN, residual=True, duration=0.3, system=three_arm, **CONTACTS)
    assert env.sim.contact_pairs == res.attrs["contact_pairs"]
    obs, _ = env.reset(seed=0)
    n_ee, nl = 2 * three_arm.n_arms, res.internal.shape[1]
    fc = res.f_contact[:, 0].copy()
    for j in range(1, 6):  # the resultant, summed in pair order
        fc += res.f_contact[:, j]
    assert np.abs(fc).max() > 100.0
    for k in range(len(res)):
        if k:
            obs, _, term, trunc, _ = env.step(np.zeros(env.action_space.shape))
            assert not term and trunc == (k == len(res) - 1)
        assert _eq(env.sim.q[0], res.q[k]), k
        assert _eq(obs[0:3], res.pose_des[k] - res.pose[k]) and _eq(obs[3:6], res.vel_des[k] - res.qd[k, -3:]), k
        assert _eq(obs[6:6 + n_ee], (res.ee_pos_des[k] - res.ee_pos[k]).reshape(-1)), k
        assert _eq(obs[6 + n_ee + nl:], fc[k]), k


def test_contact_pairs_vector_members_equal_single_envs(three_arm):
    n = 3
    venv = envs.CooperativeCarryVector(n, SCEN, residual=True, duration=0.05, system=three_arm, **CONTACTS)
    singles = [envs.CooperativeCarry(SCEN, residual=True, duration=0.05, system=three_arm, **CONTACTS)
               for _ in range(n)]
    assert venv.sim.system.n_pairs == 6 and venv.single_observation_space.shape == singles[0].observation_space.shape
    obs, _ = venv.reset(seed=1)
    for m, e in enumerate(singles):
        assert _eq(obs[m], e.reset(seed=1)[0])
    rng = np.random.default_rng(3)
    for k in range(50):
        act = rng.normal(0, 5, venv.action_space.shape)  # the members differ by their actions
        obs, rew, term, trunc, _ = venv.step(act)
        for m, e in enumerate(singles):
            o, r, te, tr, _ = e.step(act[m])
            assert _eq(obs[m], o) and rew[m] == r and term[m] == te and trunc[m] == tr, (k, m)
    assert trunc.all() and np.abs(obs[:, -2:]).min() > 1.0 and not _eq(obs[0], obs[1])


def test_contact_errors_name_the_wall(three_arm):
    bad = dict(CONTACTS, obstacles=[CONTACTS["obstacles"][0], dict(CONTACTS["obstacles"][1], v_eps=0.0)])
    with pytest.raises(StateError, match=r"obstacles\[1\]\.v_eps: expected a number > 0"):
        envs.CooperativeCarry(SCEN, duration=0.05, system=three_arm, **bad)


# A PD on a target dx beside the path, published as the law's pose_des.
OFFSET_LAW = '''
import casadi as ca
PARAMS = {"Kp": 400.0, "Kd": 80.0, "dx": 0.0}


def control(c):
    target = c.pose_des + ca.vertcat(c.p["dx"], 0, 0)
    F = c.p["Kp"] * (target - c.pose) + c.p["Kd"] * (c.twist_des - c.twist) + c.b_o
    return {"tau": c.jacobian_transpose_times(c.grasp_map_pinv @ F) + ca.vertcat(*c.C), "pose_des": target}
'''


def test_observation_errors_are_against_the_laws_published_target(three_arm, tmp_path):
    """With a law that publishes its pose target, the observation's pose error is measured against
    that target, as the run records it (pose_des), in the single environment and over SIMD lanes
    in the vector one; the path itself is dx away."""
    law = tmp_path / "offset_law.py"
    law.write_text(OFFSET_LAW)
    kw = dict(controller=str(law), params={"dx": 0.01}, grasps="RRR", duration=0.05, system=three_arm)
    res = coopdyn.run_scenario("mic_flexible", record_every=1, **kw)
    path = coopdyn.run_scenario("mic_flexible", record_every=1, **dict(kw, params={"dx": 0.0}))
    assert np.allclose(res.pose_des - path.pose_des, [0.01, 0.0, 0.0], rtol=0, atol=1e-12)
    env = envs.CooperativeCarry("mic_flexible", residual=True, **kw)
    venv = envs.CooperativeCarryVector(2, "mic_flexible", residual=True, **kw)
    assert venv.sim.engine == "simd"
    obs, _ = env.reset(seed=0)
    vobs, _ = venv.reset(seed=0)
    for k in range(len(res) - 1):
        assert _eq(obs[0:3], res.pose_des[k] - res.pose[k]) and _eq(obs[3:6], res.vel_des[k] - res.qd[k, -3:]), k
        assert _eq(vobs[0], obs) and _eq(vobs[1], obs), k
        obs, *_ = env.step(np.zeros(env.action_space.shape))
        vobs, *_ = venv.step(np.zeros(venv.action_space.shape))
