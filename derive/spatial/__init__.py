"""The spatial family's symbolic model (in progress): the rigid-body terms of an arm read from a URDF
(`dynamics`, from a `coopdyn.model.spatial.chain.Chain`; rotation helpers in `so3`), the closed chain of arms and object in full
coordinates with its exact rigid grasps (`closed_chain`), the same in reduced, drift-free coordinates
with Newton recovery of the dependent joints and an RK4 step on the quaternion (`reduced`), and the
grasp map with the virtual-linkage internal forces (`grasp`)."""
