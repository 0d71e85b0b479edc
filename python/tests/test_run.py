"""simulate, train_maps, reproduce: the experiment's runs, against what the CLI writes."""

import json
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import fuzzymap

DATA = Path(__file__).resolve().parent / "data"

# A short run (1 s of the paper's trajectory): the experiment's other keys take the paper's values.
SHORT = "[simulation]\nduration_s = 1.0\n"


def test_simulate_mbt_20_s_has_the_metrics_of_the_cli_summary_json():
    """Same JSON as `fuzzymap simulate --controller mbt` wrote (python/tests/data, with provenance)."""
    expected = json.loads((DATA / "simulate_mbt_summary.json").read_text())["summary"]
    r = fuzzymap.simulate("mbt")
    assert r["metrics"] == expected
    assert r["metrics"]["t_end_s"] == 20.0


def test_simulate_mbt_log_has_the_rows_of_the_cli_log_csv():
    header, *rows = [
        l.split(",")
        for l in (DATA / "simulate_mbt_log_every_1000.csv").read_text().splitlines()
        if not l.startswith("#")
    ]
    log = fuzzymap.simulate("mbt")["log"]
    assert list(log) == header == list(fuzzymap.LOG_COLUMNS)
    for name in header:
        col = log[name]
        assert col.dtype == np.float64 and col.shape == (20001,)
    for i, row in enumerate(rows):
        k = 1000 * i
        got = [log[name][k] for name in header]
        assert got == [float(v) for v in row], k


def test_simulate_takes_a_toml_string_and_a_path(tmp_path):
    r = fuzzymap.simulate("pd", experiment=SHORT)
    assert r["metrics"]["samples"] == 1001
    assert r["metrics"]["experiment_source"] == "<experiment TOML string>"
    assert r["log"]["t"][-1] == pytest.approx(1.0)
    f = tmp_path / "short.toml"
    f.write_text(SHORT)
    from_file = fuzzymap.simulate("pd", experiment=f)
    assert from_file["metrics"]["experiment_source"] == str(f)
    assert from_file["metrics"]["rms_error_m"] == r["metrics"]["rms_error_m"]
    assert fuzzymap.simulate("pd", experiment=str(f))["metrics"] == from_file["metrics"]


def test_simulate_every_controller_runs():
    assert set(fuzzymap.CONTROLLERS) == {
        "pd", "mbt", "fmt_lowcost", "fmt_accurate", "fmt_structured", "full"
    }
    for c in fuzzymap.CONTROLLERS:
        m = fuzzymap.simulate(c, experiment=SHORT)["metrics"]
        assert m["controller"] == c
        assert 0.0 < m["rms_error_m"] < 0.1, (c, m["rms_error_m"])


def test_train_maps_writes_what_it_returns_and_simulate_reads_it(tmp_path):
    out = tmp_path / "maps"
    t = fuzzymap.train_maps(out=out)
    assert {"jt", "bjinv_accurate", "bjinv_lowcost", "structured"} <= set(t["maps"])
    for setup, elements in t["maps"].items():
        for element, fis in elements.items():
            assert isinstance(fis, fuzzymap.Fis)
            assert fuzzymap.readfis(out / setup / f"{element}.fis") == fis
    assert json.loads((out / "mapping.json").read_text()) == t["mapping"]
    assert json.loads((out / "mapping_details.json").read_text()) == t["details"]
    assert isinstance(t["holds"], bool) and "paper" in t["tables"]
    # The maps read back give the run of the maps trained on the fly.
    with_dir = fuzzymap.simulate("fmt_lowcost", experiment=SHORT, maps=out)
    trained = fuzzymap.simulate("fmt_lowcost", experiment=SHORT)
    assert with_dir["metrics"] == trained["metrics"]


def test_train_maps_without_out_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    t = fuzzymap.train_maps(experiment=SHORT)
    assert t["maps"]["jt"] and list(tmp_path.iterdir()) == []


def test_reproduce_writes_summary_json_with_the_simulate_metrics(tmp_path):
    out = tmp_path / "out"
    s = fuzzymap.reproduce(out=out, experiment=SHORT)
    assert json.loads((out / "summary.json").read_text()) == s
    assert (out / "report.html").is_file() and (out / "mbt" / "log.csv").is_file()
    assert set(s["controllers"]) == set(fuzzymap.CONTROLLERS)
    sim = fuzzymap.simulate("mbt", experiment=SHORT)["metrics"]
    mbt = s["controllers"]["mbt"]
    for key, value in mbt.items():
        expected = sim[key] if key != "excl" else {k: sim["excl"][k] for k in value}
        assert value == expected, key


def test_simulate_releases_the_gil():
    ticks, marks = [0], []
    done = threading.Event()

    def run():
        marks.append(ticks[0])
        fuzzymap.simulate("full")
        marks.append(ticks[0])
        done.set()

    t = threading.Thread(target=run)
    t.start()
    while not done.is_set():
        ticks[0] += 1
        time.sleep(0)
    t.join()
    assert marks[1] - marks[0] > 100, marks


# --- error paths -------------------------------------------------------------------------------


def test_unknown_controller_is_a_value_error():
    with pytest.raises(ValueError, match="expected one of pd, mbt"):
        fuzzymap.simulate("mbt_pap")


def test_toml_syntax_error_is_an_experiment_error_with_line_and_column():
    with pytest.raises(fuzzymap.ExperimentError) as e:
        fuzzymap.simulate("pd", experiment="[simulation]\nduration_s = = 1\n")
    assert isinstance(e.value, ValueError)
    assert (e.value.line, e.value.column) == (2, 14)
    assert e.value.path == "<experiment TOML string>"
    assert "line 2" in str(e.value)


def test_unknown_key_names_the_key():
    with pytest.raises(fuzzymap.ExperimentError) as e:
        fuzzymap.train_maps(experiment="[simulation]\nduraton_s = 1.0\n")
    assert e.value.key == "simulation.duraton_s" and e.value.line == 2


def test_invalid_value_names_the_key(tmp_path):
    f = tmp_path / "bad.toml"
    f.write_text("[arm]\nm1 = -1.0\n")
    with pytest.raises(fuzzymap.ExperimentError) as e:
        fuzzymap.reproduce(out=tmp_path / "out", experiment=f)
    assert e.value.key == "arm.m1" and e.value.path == str(f)
    assert "arm.m1" in str(e.value)
    assert not (tmp_path / "out").exists()


def test_missing_experiment_file_is_file_not_found():
    with pytest.raises(FileNotFoundError) as e:
        fuzzymap.simulate("pd", experiment="no/such/experiment.toml")
    assert e.value.filename == "no/such/experiment.toml"


def test_missing_maps_directory_is_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError, match="loading the maps"):
        fuzzymap.simulate("fmt_lowcost", experiment=SHORT, maps=tmp_path / "none")


def test_an_output_directory_fuzzymap_did_not_write_is_refused(tmp_path):
    (tmp_path / "mine.txt").write_text("keep me")
    with pytest.raises(OSError, match="not written by fuzzymap"):
        fuzzymap.train_maps(experiment=SHORT, out=tmp_path)
    assert (tmp_path / "mine.txt").read_text() == "keep me"


def test_maps_given_to_a_model_based_controller_warn(tmp_path):
    with pytest.warns(UserWarning, match="uses no fuzzy maps"):
        fuzzymap.simulate("pd", experiment=SHORT, maps=tmp_path)


def test_experiment_of_another_type_is_a_value_error():
    with pytest.raises(ValueError, match="expected None, a path"):
        fuzzymap.simulate("pd", experiment=3)
