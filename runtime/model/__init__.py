"""The model layer: system files, validated specs, run-time parameters, the compile cache and the
generated kernels bound as a `System`.

`interface` writes down what the loop and study layers may ask of a model (`Model`, `Layout`);
`system` holds what every model family shares; each family (`planar`) is a subpackage that
implements the rest and registers itself with `System.register_family` when ``coopdyn`` is
imported. Imports only `coopdyn.core` (and, to generate kernels on demand, `coopdyn_derive`).
"""
