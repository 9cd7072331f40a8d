"""coopdyn: closed-chain dynamics of several planar arms carrying one object.

    import coopdyn
    system = coopdyn.load_system()                 # the bundled three-arm system of the seed paper
    q0, qd0 = system.initial_state()
    qdd = system.forward_dynamics(q0, qd0, tau=[1.0] * 6)   # joint torques, N m
    result = coopdyn.simulate(system, duration=40.0, dt=1e-3)   # joint PD holding the initial pose
    result = coopdyn.run_scenario("mic_flexible_contact")      # MIC along the S path into a wall
    result = coopdyn.run(system, "my_law.py", params={"Kp": 100.0})   # your own law (docs/laws.md)

Conventions (shapes, signs, units) are in the README and docs/model.md; the layers (core, model,
loop, study, report) and where each concept lives are in docs/architecture.md.
"""
from .model.planar import system as _planar  # noqa: F401  (registers the planar family with System)
from .model.system import System as _System
_System.register_family_module("spatial", "coopdyn.model.spatial.system")  # imported with the first spatial System
from .loop import environment, metrics, tasks
from .report import plots
from .study.batch import Batch, rollout
from .loop.control import RUN_SIGNALS, RunResult, run
from .core.errors import CoopdynError, KernelError, LawError, SimulationError, SpecError, StateError
from .loop.law import Law, load_law
from .study.linear import Linearization, linearize, stability_map
from .study.sensitivity import Sensitivity, sensitivity, sensitivity_batch
from .loop.result import SIGNALS, SimulationResult
from .loop.scenario import bundled_scenarios, load_scenario, run_scenario
from .loop.simulate import simulate
from .model.spec import load_spec
from .model.planar.spec import SystemSpec, param_names
from .study.stability_compare import compare_stability
from .loop.stepper import Stepper
from .model.system import Dynamics, System, bundled_systems, load_system
from .study.tune import TuneResult, tune
from ._version import __version__

__all__ = ["load_system", "simulate", "Stepper", "run", "run_scenario", "rollout", "Batch", "load_scenario", "bundled_scenarios",
           "RunResult", "RUN_SIGNALS", "System", "SystemSpec", "SimulationResult", "Dynamics", "SIGNALS",
           "load_spec", "param_names", "bundled_systems", "CoopdynError", "SpecError", "KernelError",
           "StateError", "SimulationError", "LawError", "Law", "load_law", "linearize", "stability_map", "Linearization",
           "sensitivity", "sensitivity_batch", "Sensitivity", "tune", "TuneResult",
           "compare_stability"]

from . import _legacy  # noqa: E402

_legacy.install()  # the 0.2.0 module names (coopdyn.plots, coopdyn.control, ...) stay importable
