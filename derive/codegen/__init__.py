"""Generic code generation: the `Kernel` record, CasADi-to-SIMD C (`simd`) and the C templates of
the loops (`stepper`, ``templates/``). Knows no model family."""
