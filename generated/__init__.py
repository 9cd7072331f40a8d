"""Generated C kernels and manifests (written by `make generate`; do not edit)."""
