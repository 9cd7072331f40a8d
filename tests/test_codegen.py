"""Generated C against the CasADi expressions it was generated from; determinism of
`make generate`; stamps, stale-kernel refusal and the compile cache."""
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import coopdyn
from coopdyn import build
from coopdyn.errors import KernelError

casadi = pytest.importorskip("casadi")
from coopdyn_derive.planar import kernels as K  # noqa: E402
from coopdyn.spec import arm_dyn_names  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent


def _random_inputs(kernel, system, rng):
    vals = []
    q0, _ = system.initial_state()
    # welded arms have a small workspace around their start: smaller excursions keep them in reach
    amp = 0.3 if any(a.grasp.kind == "weld" for a in system.spec.arms) else 1.0
    for name, size in kernel.inputs:
        if name == "p" or name == "arm_params":
            if name == "p":
                base = system.params
            else:  # the arm kernel of this size: base, l, m, I, com, then b and Ir
                n = (size - 2) // 7
                i = next(j for j, a in enumerate(system.spec.arms) if a.n_links == n)
                P = system.param_dict()
                names = list(arm_dyn_names(n)) + [f"b{j + 1}" for j in range(n)] + [f"Ir{j + 1}" for j in range(n)]
                base = np.array([P[f"arm{i + 1}.{nm}"] for nm in names])
            # (the reach check's grasp points lie on the edge of reach for some arms: nominal lengths there)
            v = base * (1 + rng.normal(0, 0.0 if kernel.name.endswith("_reach") else 0.05, base.size))
            zero = base == 0  # damping, rotor inertia, gravity, offsets: exercised with small values
            v[zero] = rng.uniform(0.01, 0.1, int(zero.sum()))
            if name == "p":
                for i in range(system.n_arms):  # keep the elbow signs and weld angles exact
                    for key in ("elbow", "angle"):
                        nm = f"arm{i + 1}.{key}"
                        if nm in system.param_names:
                            k = system.param_names.index(nm)
                            v[k] = system.params[k]
        elif name == "y":
            mode = kernel.name[len(system.manifest["system"]) + 1:].split("_")[0]
            nz = size // 2
            z0 = q0[system.z_indices(mode)]
            v = np.r_[z0 + rng.normal(0, 0.05 * amp, nz), rng.normal(0, 0.2, nz)]
        elif name in ("q",):
            v = q0 + rng.normal(0, 0.2, size)
        elif name == "qref":
            v = q0[:size] + rng.normal(0, 0.2, size)
        elif name == "dt":
            v = np.array([1e-3])
        elif name == "t":
            v = rng.uniform(0, 30, size)
        elif name == "path":  # x0, y0, phi0, L, A, t0, T
            # (a weld turns with the path's heading: a straight path for them)
            v = np.r_[q0[-3:], 0.3 * amp, 0.2 if amp == 1.0 else 0.0, 1.0, 25.0] + rng.normal(0, 0.01 * amp, 7)
        elif name == "wall":  # normal, point, contact point, K, D
            v = np.r_[1.0, 0.0, q0[-3] + 0.1, 0.0, -0.2, 0.0, 1e5, 5e3] + rng.normal(0, 0.01, 8)
        elif name == "params":  # a built-in law's: m_des, Kp, Kd, rho, Kt, Kti, Kp_null, Kd_null
            v = np.abs(rng.normal(1, 0.1, size)) * np.r_[10, 3000, 600, 0.4, 0.5, 0.1, 50, 20][:size]
            if rng.uniform() < 0.5:
                v[3] = 0.0  # rho <= 0: the object's radius of gyration
        elif name == "poses":  # object poses near the start, column-major (3, N)
            v = (q0[-3:][None, :] + rng.normal(0, 0.005 * amp, (size // 3, 3))).ravel()
        elif name == "q0":  # the posture: joints near the initial ones
            v = q0[:size] + rng.normal(0, 0.02, size)
        elif name == "task":  # desired pose near the start, velocity, acceleration
            v = np.r_[q0[-3:] + rng.normal(0, 0.02 * amp, 3), rng.normal(0, 0.1, 6)]
        elif name == "sched":  # t_switch, t_ramp, t_des_a, t_des_b
            v = np.r_[rng.uniform(0, 30), rng.uniform(0, 2) * (rng.uniform() < 0.7), rng.normal(0, 3, size - 2)]
        elif name == "measuring":  # (0: the built-ins' measured-tension signal is NaN, see test_controllers)
            v = np.array([1.0])
        else:
            v = rng.normal(0, 1, size)
        vals.append(np.asarray(v, dtype=float))
    return vals


CODEGEN_MODES = {"three_arm": None, "two_arm_bar": None, "three_arm_3r": ["RRR", "RFF", "FFF"],
                 "two_arm_weld": ["RR", "RF", "FF"], "four_arm": ["RFRF", "RRRR", "FFFF"]}


@pytest.mark.parametrize("system_name", sorted(CODEGEN_MODES))
def test_every_generated_kernel_matches_its_symbolic_expression(system_name, bundled):
    system = bundled(system_name)
    man = system.manifest
    n, links = system.n_arms, system.links
    arms = system.spec.structure()["arms"]
    modes = CODEGEN_MODES[system_name] or list(man["modes"])
    symbolic = {k.name: k.fn for k in K.common_kernels(man["system"], arms, links)
                + (K.control_kernels(man["system"], arms, links) if man["controllers"] else [])}
    for mode in modes:
        symbolic.update({k.name: k.fn for k in K.mode_kernels(man["system"], arms, links, mode)
                         + K.contact_mode_kernels(man["system"], arms, links, mode)})
    compiled = dict(system._shared["common"])
    for mode in modes:
        mk = system._mode_kernels(mode)
        compiled.update({v.name: v for k, v in mk.items() if k != "_lib"})
    from coopdyn_derive.laws import law as L
    for law in man["laws"]:  # the built-in laws' kernels, from their law files
        lw = coopdyn.load_law(law, system)
        symbolic[lw.kernel.name] = L.law_function(lw.kernel.name, L.load_law_file(L.builtin_path(law)), arms, links)[0]
        compiled[lw.kernel.name] = lw.kernel
    assert set(symbolic) == set(compiled)
    want_names = {e["name"] for e in man["kernels"]
                  if not any(f"_{m}_" in e["name"] for m in man["modes"] if m not in modes)}
    want_names |= {e["kernel"]["name"] for e in man["laws"].values()}
    assert set(compiled) == want_names
    rng = np.random.default_rng(11)
    checked = finite = total = 0
    for name, kern in compiled.items():
        for _ in range(3):
            args = _random_inputs(kern, system, rng)
            got = kern(*args)
            want = [np.asarray(o).ravel(order="F") for o in symbolic[name].call(args)]
            for (oname, _), g, wv in zip(kern.outputs, got, want):
                fin = np.isfinite(wv)
                assert np.array_equal(fin, np.isfinite(g)), (name, oname)
                scale = max(1.0, np.abs(wv[fin]).max()) if fin.any() else 1.0
                assert np.abs(g[fin] - wv[fin]).max(initial=0) <= 1e-12 * scale, (name, oname)
                finite += int(fin.sum())
                total += fin.size
            checked += 1
    assert checked == 3 * len(compiled)
    assert finite > 0.95 * total  # the random inputs exercise real values, not NaN = NaN


def test_generation_is_deterministic_and_committed_copy_is_fresh():
    """One generation in a fresh process with another hash seed than `make generate`'s
    (PYTHONHASHSEED=0) gives a tree byte-identical to the committed generated/, orphans included
    (`python -m coopdyn_derive --check`). This is the suite's only generation."""
    env = dict(os.environ, PYTHONHASHSEED="12345")
    r = subprocess.run([sys.executable, "-m", "coopdyn_derive", "--check"], env=env,
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    assert "is fresh" in r.stdout


def test_inputs_hash_covers_what_shapes_the_code_only(tmp_path, monkeypatch):
    """Comments, docstrings and the command line module of derive/ and non-layout parts of
    the family's spec module do not mark generated/ stale; code, templates and the layout do."""
    from coopdyn.model.planar import spec as spec_mod
    from coopdyn import stamp
    d = tmp_path / "derive"
    shutil.copytree(ROOT / "derive", d, ignore=shutil.ignore_patterns("__pycache__"))
    structure = {"n_arms": 3, "links": [[0, 1], [0, 2], [1, 2]]}
    versions = {"casadi": "x", "sympy": "y"}
    h = lambda: stamp.inputs_hash("s", structure, ["RRR"], d, versions)  # noqa: E731
    h0 = h()
    emit = d / "emit.py"
    src = emit.read_text()
    emit.write_text(src.replace('"""Emit the C kernels', '"""Edited prose. Emit the C kernels', 1)
                    + "\n# a new comment\n\n")
    (d / "__main__.py").write_text((d / "__main__.py").read_text().replace("is stale", "is out of date"))
    assert h() == h0
    emit.write_text(src + "\nEXTRA = 1\n")
    assert h() != h0
    emit.write_text(src)
    tpl = next((d / "codegen" / "templates").glob("*.c"))
    tpl.write_text(tpl.read_text() + "\n/* changed */\n")
    assert h() != h0
    tpl.write_text((ROOT / "derive" / "codegen" / "templates" / tpl.name).read_text())
    assert h() == h0
    monkeypatch.setattr(spec_mod, "GLOBAL_PARAMS", spec_mod.GLOBAL_PARAMS + ("extra",))
    assert h() != h0
    monkeypatch.undo()
    assert h() == h0
    monkeypatch.setattr(stamp, "__version__", "99.0.0")  # generated code belongs to one release
    assert h() != h0


def test_every_generated_file_carries_the_stamp(three_arm):
    man = three_arm.manifest
    folder = three_arm._shared["folder"]
    for c in folder.glob("*.c"):
        head = c.read_text()[:400]
        assert "DO NOT EDIT" in head and f"inputs hash {man['inputs_hash']}" in head
        assert head.startswith(f"/* coopdyn {coopdyn.__version__} generated file")
    assert man["coopdyn_version"] == coopdyn.__version__
    for e in man["kernels"]:
        assert e["n_instructions"] > 0 and e["inputs"] and e["outputs"]
    assert "/work" not in json.dumps(man) and str(ROOT) not in json.dumps(man)  # no absolute paths


def test_stale_or_foreign_kernels_are_refused(three_arm, tmp_path):
    src = three_arm._shared["folder"]
    dst = tmp_path / "gen" / "three_arm"
    shutil.copytree(src, dst)
    man = json.loads((dst / "manifest.json").read_text())
    man["inputs_hash"] = "0" * 16
    (dst / "manifest.json").write_text(json.dumps(man))
    with pytest.raises(KernelError, match="stale.*coopdyn generate three_arm.toml --out"):
        build._check_fresh(dst, man)
    # a system whose structure was never generated gets the command that fixes it
    spec = coopdyn.load_spec(ROOT / "runtime/systems/three_arm.toml")
    with pytest.raises(KernelError, match="coopdyn generate"):
        build.find_manifest("no-such-structure", spec.name, tmp_path / "empty")


def test_kernels_of_another_release_are_refused_with_the_fix(three_arm, tmp_path):
    """A generated folder from another coopdyn release is passed over; if it is the only one for
    the structure, the error names both versions and the command that regenerates it."""
    dst = tmp_path / "gen" / "three_arm"
    shutil.copytree(three_arm._shared["folder"], dst)
    man = json.loads((dst / "manifest.json").read_text())
    man["structure_hash"] = "only-here"
    man["coopdyn_version"] = "0.0.1"
    (dst / "manifest.json").write_text(json.dumps(man))
    with pytest.raises(KernelError, match=r"coopdyn 0\.0\.1, and this is coopdyn .*coopdyn generate three_arm.toml"):
        build.find_manifest("only-here", "three_arm", tmp_path / "gen")
    man["coopdyn_version"] = coopdyn.__version__
    (dst / "manifest.json").write_text(json.dumps(man))
    assert build.find_manifest("only-here", "three_arm", tmp_path / "gen")[0] == dst


def test_compile_cache_is_keyed_by_source_content(tmp_path, monkeypatch, three_arm):
    monkeypatch.setenv("COOPDYN_CACHE_DIR", str(tmp_path / "cache"))
    src = three_arm._shared["folder"] / "three_arm.c"
    a = tmp_path / "three_arm.c"
    a.write_text(src.read_text())
    lib1 = build.compile_source(a)
    assert lib1.is_file() and lib1.parent == tmp_path / "cache"
    assert build.compile_source(a) == lib1  # cached
    a.write_text(src.read_text() + "\n/* changed */\n")
    lib2 = build.library_path(a)
    assert lib2 != lib1 and not lib2.exists()  # new code never gets the old library's name


def test_inputs_hash_follows_every_generator_source(tmp_path):
    """A changed token in derive/'s code or a tool version changes the stamp."""
    from coopdyn import stamp
    copy = tmp_path / "derive"
    shutil.copytree(ROOT / "derive", copy, ignore=shutil.ignore_patterns("__pycache__"))
    v = stamp.tool_versions()
    args = ("three_arm", {"n_arms": 3, "links": [[0, 1], [0, 2], [1, 2]]}, ["RRR"])
    h0 = stamp.inputs_hash(*args, copy, v)
    assert h0 == stamp.inputs_hash(*args, ROOT / "derive", v)
    f = copy / "planar" / "model.py"
    f.write_bytes(f.read_bytes().replace(b"ldl_solve", b"ldl_solvf", 1))
    assert stamp.inputs_hash(*args, copy, v) != h0
    assert stamp.inputs_hash(*args, ROOT / "derive", dict(v, casadi="0.0")) != h0


def test_another_familys_generator_does_not_mark_planar_kernels_stale(tmp_path):
    """A planar system's inputs hash covers derive/'s shared folders and derive/planar/, not the
    folder of another family (derive/spatial/): its kernels stay fresh when that one grows."""
    from coopdyn import stamp
    d = tmp_path / "derive"
    shutil.copytree(ROOT / "derive", d, ignore=shutil.ignore_patterns("__pycache__"))
    structure = {"n_arms": 3, "links": [[0, 1], [0, 2], [1, 2]]}
    v = {"casadi": "x", "sympy": "y"}
    h0 = stamp.inputs_hash("s", structure, ["RRR"], d, v)
    (d / "spatial").mkdir(exist_ok=True)
    (d / "spatial" / "new_module.py").write_text("X = 1\n")
    assert stamp.inputs_hash("s", structure, ["RRR"], d, v) == h0
    (d / "planar" / "new_module.py").write_text("X = 1\n")
    assert stamp.inputs_hash("s", structure, ["RRR"], d, v) != h0
    (d / "planar" / "new_module.py").unlink()
    (d / "codegen" / "new_module.py").write_text("X = 1\n")  # shared by every family
    assert stamp.inputs_hash("s", structure, ["RRR"], d, v) != h0
