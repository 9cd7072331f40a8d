"""The planar family's symbolic model: arm terms (`arm`, `arm_recursive`), the closed-chain
dynamics and internal forces (`model`), its kernels (`kernels`), the task path (`task`) and the
wall contacts (`contact`)."""
