"""Bench reporting: after the pytest-benchmark tables, print the derived per-call numbers, one
line "name: key = value" for every extra_info key starting with "us_per" or "mb_" (set by the tests only
when timing is enabled, so plain `pytest` prints nothing)."""
import pytest

_derived = pytest.StashKey[list]()


def pytest_configure(config):
    config.stash[_derived] = []


@pytest.fixture(autouse=True)
def _collect_derived(request):
    """After each test, keep a reference to its benchmark fixture's extra_info (if it used one)."""
    yield
    bench = request.node.funcargs.get("benchmark")
    info = getattr(bench, "extra_info", None)
    if info:
        request.config.stash[_derived].append((request.node.name, info))


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    rows = [(name, key, value) for name, info in config.stash.get(_derived, [])
            for key, value in info.items() if key.startswith(("us_per", "mb_"))]
    if not rows:
        return
    terminalreporter.write_sep("-", "derived per-call numbers (extra_info us_per_*)")
    for name, key, value in rows:
        shown = f"{value:.4g}" if isinstance(value, float) else value
        terminalreporter.write_line(f"{name}: {key} = {shown}")
