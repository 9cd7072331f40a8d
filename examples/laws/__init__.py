"""The example control laws of the documentation, shipped with the package as ``coopdyn.example_laws``:
``object_pd.py`` (a PD on the object's pose) and ``hybrid_force.py`` (hybrid position/force
control against a wall) with its scenario ``hybrid_wall.toml`` and sweep ``hybrid_sweep.toml``.

    >>> import coopdyn
    >>> from coopdyn import example_laws
    >>> r = coopdyn.run_scenario(example_laws.path("hybrid_wall.toml"))   # doctest: +SKIP

Running a law file needs the generator (``pip install coopdyn[derive]``) the first time.
"""
from pathlib import Path

FOLDER = Path(__file__).resolve().parent


def path(name: str) -> Path:
    """The path of one shipped example file.

    Parameters
    ----------
    name : str
        A file name in this folder, e.g. ``"hybrid_force.py"`` or ``"hybrid_wall.toml"``.

    Returns
    -------
    pathlib.Path
        Its absolute path in the installed package.

    Raises
    ------
    FileNotFoundError
        If there is no such example; the message lists the ones there are.
    """
    p = FOLDER / name
    if not p.is_file() or p.name == "__init__.py":
        have = sorted(q.name for q in FOLDER.iterdir() if q.suffix in (".py", ".toml") and q.name != "__init__.py")
        raise FileNotFoundError(f"coopdyn.example_laws: no example '{name}'; there are {', '.join(have)}")
    return p
