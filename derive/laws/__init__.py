"""The law compiler: a law file (Python) traced into a CasADi function (`law`) and emitted as C
(`emit_law`)."""
