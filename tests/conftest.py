"""Shared fixtures: the bundled systems, with every grasp mode compiled once per session.
Helpers (reference-model parameters, random states) are in support.py."""
from __future__ import annotations

import os

os.environ.setdefault("MPLBACKEND", "Agg")  # headless test runs; coopdyn itself chooses no backend

import pytest

import coopdyn


@pytest.fixture(scope="session")
def three_arm():
    return coopdyn.load_system("three_arm").build("all")


@pytest.fixture(scope="session")
def two_arm():
    return coopdyn.load_system("two_arm_bar").build("all")


@pytest.fixture(scope="session", params=["three_arm", "two_arm_bar"])
def any_system(request, three_arm, two_arm):
    return three_arm if request.param == "three_arm" else two_arm


@pytest.fixture(scope="session")
def bundled():
    """bundled(name, modes=None): a bundled system, loaded once per session; its kernels compile
    on first use of a mode (the two paper systems come with every mode compiled)."""
    cache = {}

    def get(name):
        if name not in cache:
            cache[name] = coopdyn.load_system(name)
        return cache[name]
    return get
