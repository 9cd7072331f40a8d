"""The base layer: the error types and the input checks every other layer uses (imports nothing of coopdyn)."""
