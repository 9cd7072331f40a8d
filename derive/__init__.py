"""coopdyn's derivation side: system file -> SymPy/CasADi model -> C kernels in generated/.

Needs SymPy and CasADi (`pip install coopdyn[derive]`); the runtime (`coopdyn`) does not.
"""
