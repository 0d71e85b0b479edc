"""The .fis engine through Python: conformance sets, shapes, layouts, round trips."""

import threading
import time

import numpy as np
import pytest

import fuzzymap
from conftest import CONFORMANCE, read_csv

SETS = sorted(CONFORMANCE.glob("t*.fis"))


def test_conformance_sets_are_found():
    assert len(SETS) >= 18


@pytest.mark.parametrize("path", SETS, ids=lambda p: p.stem)
def test_conformance_set_through_evalfis(path):
    fis = fuzzymap.readfis(path)
    header, rows = read_csv(path.with_suffix(".csv"))
    n, m = fis.num_inputs, fis.num_outputs
    assert header[n] == "expected"
    x = np.array([[float(v) for v in r[:n]] for r in rows])
    want = np.array([[float(v) for v in r[n : n + m]] for r in rows])
    got = fuzzymap.evalfis(fis, x)
    assert got.shape == (len(rows), m)
    assert got.dtype == np.float64
    tol = 1e-12 * np.maximum(1.0, np.abs(want))
    bad = np.abs(got - want) > tol
    assert not bad.any(), f"{path.stem}: rows {np.nonzero(bad)[0][:5]} got {got[bad][:5]} want {want[bad][:5]}"
    # The same numbers from a Fortran-order copy, a strided view, fis(X) and fis.eval(X).
    np.testing.assert_array_equal(fuzzymap.evalfis(fis, np.asfortranarray(x)), got)
    wide = np.zeros((x.shape[0], 2 * n))
    wide[:, ::2] = x
    np.testing.assert_array_equal(fuzzymap.evalfis(fis, wide[:, ::2]), got)
    np.testing.assert_array_equal(fis(x), got)
    np.testing.assert_array_equal(fis.eval(x), got)


def test_one_row_and_lists(sugeno_text):
    fis = fuzzymap.Fis.from_str(sugeno_text)
    x = np.array([[1.5, 2.0], [-3.0, 0.5]])
    full = fuzzymap.evalfis(fis, x)
    one = fuzzymap.evalfis(fis, x[1])
    assert one.shape == (1, 1)
    assert one[0, 0] == full[1, 0]
    np.testing.assert_array_equal(fuzzymap.evalfis(fis, [[1.5, 2.0], [-3.0, 0.5]]), full)
    np.testing.assert_array_equal(fuzzymap.evalfis(fis, x.astype(np.float32).astype(np.int64)), fuzzymap.evalfis(fis, np.trunc(x)))
    assert fuzzymap.evalfis(fis, np.zeros((0, 2))).shape == (0, 1)


def test_properties(sugeno_text):
    fis = fuzzymap.Fis.from_str(sugeno_text)
    assert fis.name == "t03"
    assert (fis.num_inputs, fis.num_outputs, fis.num_rules) == (2, 1, 9)
    np.testing.assert_array_equal(fis.input_ranges, [[-10, 10], [0, 4]])
    assert fis.output_ranges.shape == (1, 2)
    assert "t03" in repr(fis)


def test_multi_output_shape():
    fis = fuzzymap.readfis(CONFORMANCE / "t19_3in_2out_multi_consequent.fis")
    assert fuzzymap.evalfis(fis, np.zeros((5, 3))).shape == (5, 2)
    assert fuzzymap.evalfis(fis, np.zeros(3)).shape == (1, 2)


def test_text_and_file_round_trip(tmp_path, sugeno_text):
    fis = fuzzymap.Fis.from_str(sugeno_text)
    x = np.random.default_rng(1).uniform(-10, 10, size=(200, 2))
    again = fuzzymap.Fis.from_str(str(fis))
    assert again == fis and fis.to_fis() == str(fis)
    out = tmp_path / "t.fis"
    fuzzymap.writefis(fis, out)
    back = fuzzymap.readfis(str(out))
    np.testing.assert_array_equal(back(x), fis(x))


def test_no_fire_policies():
    fis = fuzzymap.readfis(CONFORMANCE / "t09_zero_firing_gaps.fis")
    header, rows = read_csv(CONFORMANCE / "t09_zero_firing_gaps.csv")
    n = fis.num_inputs
    x = np.array([[float(v) for v in r[:n]] for r in rows])
    mid = fuzzymap.evalfis(fis, x)
    nan = fuzzymap.evalfis(fis, x, no_fire="nan")
    gaps = np.isnan(nan[:, 0])
    assert gaps.any() and not gaps.all()
    np.testing.assert_array_equal(mid[gaps, 0], fis.output_ranges[0].mean())
    np.testing.assert_array_equal(mid[~gaps], nan[~gaps])
    with pytest.raises(ValueError, match="no rule fired"):
        fuzzymap.evalfis(fis, x, no_fire="error")
    fuzzymap.evalfis(fis, x[~gaps], no_fire="error")


def test_large_fortran_array():
    fis = fuzzymap.readfis(CONFORMANCE / "t03_2in_33_gbell_linear.fis")
    rng = np.random.default_rng(7)
    c = np.column_stack([rng.uniform(-10, 10, 100_000), rng.uniform(0, 4, 100_000)])
    f = np.asfortranarray(c)
    assert f.flags.f_contiguous and not f.flags.c_contiguous
    y = fuzzymap.evalfis(fis, f)
    assert y.shape == (100_000, 1)
    np.testing.assert_array_equal(y, fuzzymap.evalfis(fis, c))
    # Spot rows one by one (a 1-D row each) give the same numbers.
    for k in (0, 12_345, 99_999):
        assert fuzzymap.evalfis(fis, c[k])[0, 0] == y[k, 0]


def test_evalfis_releases_the_gil():
    """A Python thread counts while one long evalfis runs in another thread."""
    fis = fuzzymap.readfis(CONFORMANCE / "t03_2in_33_gbell_linear.fis")
    x = np.asfortranarray(np.random.default_rng(3).uniform(0, 4, size=(2_000_000, 2)))
    counts = []
    done = threading.Event()

    def evaluate():
        counts.append(("start", ticks[0]))
        fuzzymap.evalfis(fis, x)
        counts.append(("end", ticks[0]))
        done.set()

    ticks = [0]
    t = threading.Thread(target=evaluate)
    t.start()
    while not done.is_set():
        ticks[0] += 1
        time.sleep(0)
    t.join()
    (_, start), (_, end) = counts
    # With the GIL held for the whole call the counter could not move between start and end.
    assert end - start > 100, (start, end)


def test_pickle_round_trip(sugeno_text):
    import copy
    import pickle

    fis = fuzzymap.Fis.from_str(sugeno_text)
    x = np.random.default_rng(2).uniform(-10, 10, size=(50, 2))
    back = pickle.loads(pickle.dumps(fis))
    assert back == fis
    np.testing.assert_array_equal(back(x), fis(x))
    assert copy.deepcopy(fis) == fis


def test_no_fire_error_names_the_first_failing_row_of_a_large_batch():
    """Large batches run in parallel blocks: the error is still the first failing row's."""
    fis = fuzzymap.readfis(CONFORMANCE / "t09_zero_firing_gaps.fis")
    header, rows = read_csv(CONFORMANCE / "t09_zero_firing_gaps.csv")
    n = fis.num_inputs
    x = np.array([[float(v) for v in r[:n]] for r in rows])
    gaps = np.isnan(fuzzymap.evalfis(fis, x, no_fire="nan")[:, 0])
    big = np.repeat(x[~gaps][:1], 50_000, axis=0)
    big[41_000] = x[gaps][0]
    big[20_001] = x[gaps][0]
    with pytest.raises(ValueError, match=r"^row 20001: no rule fired"):
        fuzzymap.evalfis(fis, big, no_fire="error")
    y = fuzzymap.evalfis(fis, big, no_fire="nan")
    assert np.isnan(y[[20_001, 41_000], 0]).all() and np.isnan(y[:, 0]).sum() == 2


def test_bell_and_gaussian_systems_are_evaluated_in_column_batches():
    """The batch path: every conformance row through it to 1e-12 is in test_conformance; here,
    which systems take it, and that a strided (non-contiguous) array gives the same outputs."""
    gbell = fuzzymap.readfis(CONFORMANCE / "t03_2in_33_gbell_linear.fis")
    gauss = fuzzymap.readfis(CONFORMANCE / "t04_2in_23_gauss_linear.fis")
    trimf = fuzzymap.readfis(CONFORMANCE / "t02_2in_32_trimf_const.fis")
    assert (gbell.evaluator, gauss.evaluator, trimf.evaluator) == ("batch", "batch", "compiled")
    x = np.random.default_rng(5).uniform(-1, 5, size=(1000, 4))
    strided = x[:, ::2]
    np.testing.assert_array_equal(gbell(strided), gbell(np.ascontiguousarray(strided)))
    np.testing.assert_array_equal(gbell(strided[:7]), gbell(strided)[:7])
