"""The spatial family (in progress): arms read from URDF files holding one object in 3-D.

`urdf` reads one arm of a URDF into a `chain.Chain` (the standard library's XML parser: no
dependency), which both the runtime and the generator (`coopdyn_derive.spatial`) use.
"""
