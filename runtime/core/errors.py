"""Exceptions raised by coopdyn. Every message says what was expected, what was found and how to fix it."""


class CoopdynError(Exception):
    """Base class of every error coopdyn raises on purpose (a user error, not a bug)."""


class SpecError(CoopdynError):
    """A system file is invalid. `problems` lists every problem found, one string each."""

    def __init__(self, source, problems, kind="system file"):
        self.source = str(source)
        self.problems = list(problems)
        lines = "\n".join(f"  - {p}" for p in self.problems)
        n = len(self.problems)
        super().__init__(f"{self.source}: {n} problem{'s' if n != 1 else ''} in the {kind}:\n{lines}")


class KernelError(CoopdynError):
    """Generated kernels are missing, stale or fail to build."""


class StateError(CoopdynError):
    """A state handed to the model violates the grasp constraints or has the wrong shape."""


class LawError(CoopdynError):
    """A control-law file is wrong: the message names the file (and the line where it can) and what is wrong."""


class SimulationError(CoopdynError):
    """A simulation stopped early. `result` holds everything computed up to the stop."""

    def __init__(self, message, result=None):
        super().__init__(message)
        self.result = result


class InertParameterWarning(UserWarning):
    """A parameter a rollout, sweep, sensitivity or tuning varies cannot act in the run's grasp
    mode (e.g. ``arm2.k``, the grasp spring of an arm whose grasp is rigid): every value of it
    gives the same run. The message names the parameters and the mode."""
