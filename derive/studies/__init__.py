"""Derivations for the study layer: tangent (forward-sensitivity) kernels (`sensitivity`) and the
one-period map and its Jacobian for linearisation (`linearize`)."""
