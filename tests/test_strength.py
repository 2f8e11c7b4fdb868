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


def test_a_record_of_the_wrong_types_is_a_damaged_store(tmp_path, params, capsys):
    """A store whose record has the right keys but a spec that is not a table (or loops that are
    not names) was an internal TypeError in `glider report`: it is a damaged store, said in one
    line."""
    from glider.cli import main
    from glider.errors import StoreError
    from glider.store import ATTRIBUTE, open_store

    spec = SweepSpec(scenario="spiral", runs=2, seed=3, duration=5.0, loops=(LoopSpec("bc", "exact"),))
    original = tmp_path / "original"
    run_sweep(spec, params=params, workers=1, progress=False, store=original)
    for key, value in (("spec", 5), ("loops", [1]), ("runs", True)):
        copy = tmp_path / f"bad_{key}"
        shutil.copytree(original, copy)
        group = zarr.open_group(copy / STORE_NAME, mode="r+")
        record = dict(group.attrs[ATTRIBUTE])
        record[key] = value
        group.attrs[ATTRIBUTE] = record
        try:
            open_store(copy)
        except StoreError as exc:
            assert f"is damaged: its record's {key} is" in str(exc)
        else:
            raise AssertionError(f"a record's {key} = {value!r} was read")
    capsys.readouterr()
    code = main(["report", str(tmp_path / "bad_spec"), "--out", str(tmp_path / "r")])
    err = capsys.readouterr().err
    assert code != 0 and err.count("\n") == 1 and "is damaged: its record's spec is int" in err, err
    assert "internal error" not in err
