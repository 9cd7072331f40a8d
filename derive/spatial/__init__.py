"""The spatial family's symbolic model (in progress): arms read from URDF files (`urdf`) into a
`chain.Chain`, and their rigid-body terms derived in CasADi (`dynamics`)."""
