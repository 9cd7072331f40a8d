"""The loop layer: one run of one system, open loop (`simulate`) or closed loop (`run`).

A run is planned (`plan.plan_run`), bound to compiled kernels and executed
(`execute.run_loop`, `execute.execute`), and recorded into one result (`record.finish`;
`result`, `signals`, `metrics`); `control.run` calls those stages in order; laws
(`law`), tasks (`tasks`) and contacts (`environment`) are its parts, `scenario` reads them from
files, and `stepper`/`envs` run the same plant one step at a time. Imports `coopdyn.model` and
`coopdyn.core` only.
"""
