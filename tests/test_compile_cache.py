"""The compile cache verifies every entry against its size and hash record, rebuilds a damaged
one (saying so once) and sweeps the temporary files interrupted compiles leave behind. Every test
works in its own temporary cache (COOPDYN_CACHE_DIR), never in the user's."""
import ctypes
import os
import time
import warnings

import pytest

from coopdyn import build

SRC = "double twice(double x) { return 2.0 * x; }\n"


@pytest.fixture
def cache(tmp_path, monkeypatch):
    d = tmp_path / "cache"
    monkeypatch.setenv("COOPDYN_CACHE_DIR", str(d))
    src = tmp_path / "tiny.c"
    src.write_text(SRC)
    return d, src


def _twice(lib):
    f = lib.twice
    f.restype, f.argtypes = ctypes.c_double, [ctypes.c_double]
    return f(21.0)


def _truncate(path):
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 3])


def test_entries_carry_a_size_and_hash_record(cache):
    d, src = cache
    lib = build.compile_source(src)
    obj = next(d.glob("tiny_*.o"))
    for entry in (lib, obj):
        size, sha = (entry.parent / (entry.name + ".sha256")).read_text().split()
        assert (int(size), sha) == build._digest(entry)


def test_a_truncated_library_is_rebuilt_once_with_a_warning(cache):
    d, src = cache
    lib = build.compile_source(src)
    _truncate(lib)
    with pytest.warns(build.CacheWarning, match=r"tiny_.*\.so is \d+ bytes, its record says \d+ \(damaged\); rebuilding"):
        loaded = build.load_library(src)
    assert _twice(loaded) == 42.0
    assert build._verified(lib)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # said once: the rebuilt entry is quiet
        assert build.compile_source(src) == lib


def test_a_truncated_object_file_is_rebuilt_and_the_library_links(cache):
    d, src = cache
    lib = build.compile_source(src)
    obj = next(d.glob("tiny_*.o"))
    _truncate(obj)
    lib.unlink()  # the next library that needs the object has to link it
    with pytest.warns(build.CacheWarning, match=r"tiny_.*\.o is \d+ bytes.*rebuilding"):
        loaded = build.load_library(src)
    assert _twice(loaded) == 42.0
    assert build._verified(obj)


def test_same_size_corruption_is_caught_by_the_hash(cache):
    d, src = cache
    lib = build.compile_source(src)
    data = bytearray(lib.read_bytes())
    data[len(data) // 2] ^= 0xFF
    lib.write_bytes(bytes(data))
    with pytest.warns(build.CacheWarning, match="does not match its recorded hash"):
        assert build.compile_source(src) == lib
    assert build._verified(lib)


def test_an_unrecorded_entry_from_an_older_coopdyn_is_rebuilt_silently(cache):
    d, src = cache
    lib = build.compile_source(src)
    (lib.parent / (lib.name + ".sha256")).unlink()
    _truncate(lib)  # what an older coopdyn's interrupted run could leave under the final name
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert _twice(build.load_library(src)) == 42.0
    assert build._verified(lib)


def test_leftover_temporary_files_are_swept_but_a_running_compile_is_not_disturbed(cache):
    d, src = cache
    d.mkdir(parents=True)
    old = [d / "tiny_0123.abc.tmp.o", d / "libtiny_0123.def.tmp.so"]
    young = d / "tiny_0123.ghi.tmp.o"
    for f in old + [young]:
        f.write_bytes(b"partial")
    past = time.time() - build.TMP_MAX_AGE - 60
    for f in old:
        os.utime(f, (past, past))
    build._swept.discard(str(d))
    build.compile_source(src)  # the first compile into a cache folder sweeps it
    assert not any(f.exists() for f in old)
    assert young.exists()
    assert sorted(build.sweep_leftovers(d, max_age=0)) == [young]
