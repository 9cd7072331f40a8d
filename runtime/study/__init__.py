"""The study layer: many runs and what they mean together: SIMD batches (`batch`), resumable
sweeps (`sweep`), exact gradients (`sensitivity`), tuning (`tune`), linearisation and stability
maps (`linear`), and the linear-versus-simulated comparison (`stability_compare`). Imports the
loop, model and core layers only.
"""
