"""The one place coopdyn's version is written: the package metadata (pyproject.toml reads it),
``coopdyn.__version__``, ``coopdyn --version`` and the stamp of generated code all take it from here."""
__version__ = "0.2.0"
