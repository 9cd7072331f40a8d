"""The planar family: n serial arms in the plane carrying one object, q = (joints, x, y, phi).

`spec` reads its system files, `geometry` holds its closed-form kinematics, `system` binds its
kernels as `PlanarSystem`.
"""
