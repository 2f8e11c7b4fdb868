"""Checks added where a plausible bug went unnoticed: the campaign digest sees string arrays."""

from __future__ import annotations

import shutil

import numpy as np
import zarr

from glider.batch import SweepSpec, run_sweep
from glider.loops import LoopSpec
from glider.store import STORE_NAME, store_digest


def test_the_store_digest_sees_a_changed_string_label(tmp_path, params):
    """Two seeded cases of 5 s, one loop: the copy's digest is the original's until the copy's loop
    label (a string coordinate, same dtype and shape) is changed, then it differs."""
    spec = SweepSpec(scenario="spiral", runs=2, seed=3, duration=5.0, loops=(LoopSpec("bc", "exact"),))
    original = tmp_path / "original"
    run_sweep(spec, params=params, workers=1, progress=False, store=original)
    copy = tmp_path / "copy"
    shutil.copytree(original, copy)
    assert store_digest(copy) == store_digest(original)
    loop = zarr.open_group(copy / STORE_NAME, mode="r+")["loop"]
    assert loop.dtype.kind in "OTU" and list(loop[:]) == ["bc-exact"]
    loop[0] = "bc-exacT"                                   # same length, same dtype, same shape
    reopened = zarr.open_group(copy / STORE_NAME, mode="r")["loop"]
    assert list(reopened[:]) == ["bc-exacT"] and reopened.dtype == loop.dtype
    assert store_digest(copy) != store_digest(original)
    # the numbers are untouched: only the label tells the stores apart
    numbers = zarr.open_group(original / STORE_NAME, mode="r")
    changed = zarr.open_group(copy / STORE_NAME, mode="r")
    for name in numbers.array_keys():
        if numbers[name].dtype.kind not in "OTU":
            np.testing.assert_array_equal(changed[name][...], numbers[name][...], err_msg=name)
