"""The spatial family's symbolic model (in progress): the rigid-body terms of an arm read from a URDF
(`coopdyn.model.spatial.chain.Chain`, `coopdyn.model.spatial.urdf`) derived in CasADi (`dynamics`)."""
