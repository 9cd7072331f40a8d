"""The study layer: many runs and what they mean together: SIMD batches (`batch`), resumable
sweeps (`sweep`), exact gradients (`sensitivity`), tuning (`tune`, its figure `tune_plot`),
linearisation and stability maps (`linear`), the linear-versus-simulated comparison
(`stability_compare`), and how a member ended (`classify`). Imports the
loop, model and core layers only.
"""
