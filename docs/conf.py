"""Sphinx configuration of the coopdyn documentation site (`make docs`).

User guide: the Markdown pages of docs/ (MyST). API reference: the docstrings (numpydoc).
Notebooks: the jupytext percent scripts of examples/, copied into docs/examples/ at build time
and executed by myst-nb, so a notebook that no longer runs fails the build.
"""
from __future__ import annotations

import shutil
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent

# The notebooks live in examples/ (outside the Sphinx source folder): copy them in.
_nb = HERE / "examples"
_nb.mkdir(exist_ok=True)
for _old in _nb.glob("*.py"):
    if not (ROOT / "examples" / _old.name).is_file():
        _old.unlink()
for _src in sorted((ROOT / "examples").glob("*.py")):
    _dst = _nb / _src.name
    if not _dst.is_file() or _dst.read_bytes() != _src.read_bytes():
        shutil.copyfile(_src, _dst)

import coopdyn  # noqa: E402

project = "coopdyn"
author = "the coopdyn developers"
copyright = "the coopdyn developers"
release = coopdyn.__version__
version = release

extensions = [
    "myst_nb",                 # MyST Markdown pages and executed notebooks
    "sphinx.ext.autodoc",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
    "numpydoc",
]
source_suffix = {".md": "myst-nb", ".py": "myst-nb"}
exclude_patterns = ["_build", "jupyter_execute", "conf.py", "README.md", "**/.ipynb_checkpoints"]
root_doc = "index"

# Notebooks: jupytext percent scripts, executed on every build; an error fails it.
nb_custom_formats = {".py": ["jupytext.reads", {"fmt": "py:percent"}]}
nb_execution_mode = "force"
nb_execution_timeout = 600
nb_execution_raise_on_error = True
nb_execution_in_temp = True      # files a notebook writes go to a temporary folder
nb_merge_streams = True
nb_execution_show_tb = True

myst_enable_extensions = ["dollarmath", "colon_fence"]
myst_heading_anchors = 3

autodoc_typehints = "none"        # numpydoc sections carry the types
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False

html_theme = "alabaster"
html_title = "coopdyn"
html_static_path: list[str] = []
html_theme_options = {"description": "Closed-chain dynamics of cooperative planar manipulators", "page_width": "1200px",
                      "fixed_sidebar": True}
