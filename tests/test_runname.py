"""A result must be the run its path names: the tables and --initial refuse a result file
copied onto another run's path, naming the file and the parameter."""
import shutil
from pathlib import Path

import pytest
from conftest import run_cli

from solver import cli
from solver.runname import mismatch, path_parameters
from solver.tables import write_runs_table, write_steady_table

#: The run folder of the paper's membrane (R2 = 0), and of the solver's default model.
PAPER_TAG = "m13_dt0.05_delta0.2_save0.5_steadytf1_bump0.001_ti0.5_tf2_shedsegment_delta0=0.001"
TAG = PAPER_TAG + "_bend0.0001_bendlatch"
FAST = ["--m", "13", "--fixed-step", "--dt", "0.05", "--save-dt", "0.5", "--quiet"]


def tack_name(xi):
    return f"R1=1_R3=10_T0=1_A=5_tack=1_xi={xi}_sigma=0_chord=2.h5"


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """A steady run and tacks at xi = 0 and 0.2, at the workflow's paths."""
    root = tmp_path_factory.mktemp("results") / "runs" / TAG
    steady = root / "steady" / "R1=0.1_R3=10_T0=1_A=5.h5"
    rc, _, err = run_cli(["steady", "--R3", "10", "--T0", "1", "--A", "5", "--tf", "1", *FAST,
                       "-o", steady])
    assert rc == 0, err
    tacks = {}
    for xi in ("0", "0.2"):
        tacks[xi] = root / "tack" / tack_name(xi)
        rc, _, err = run_cli(["tack", "--initial", steady, "--R1", "1", "--tack-time", "1",
                           "--xi", xi, "--ti", "0.5", "--tf", "2", *FAST, "-o", tacks[xi]])
        assert rc == 0, err
    return steady, tacks


def test_the_workflow_paths_say_what_the_files_say(runs):
    steady, tacks = runs
    assert path_parameters(tacks["0.2"], "tack") == {
        "R1": 1.0, "R3": 10.0, "T0": 1.0, "A": 5.0, "tack_time": 1.0, "xi": 0.2, "sigma": 0.0,
        "chord": 2.0, "m": 13.0, "dt": 0.05, "delta": 0.2, "save_dt": 0.5, "t_i": 0.5,
        "t_f": 2.0, "shedding": "segment", "delta0": 0.001, "fixed_step": 1, "absorb": 0.0,
        "R2": 1e-4, "wrinkling": 0, "bend_latch": 1}    # a fixed-step tag: no `dense`
    assert path_parameters(steady, "steady")["t_f"] == 1.0
    assert path_parameters("elsewhere/tack.h5", "tack") == {}


def test_a_copied_tack_file_stops_the_runs_table(runs, tmp_path):
    steady, tacks = runs
    write_runs_table([str(p) for p in tacks.values()], tmp_path / "ok.csv")
    tag = tmp_path / "runs" / TAG / "tack"
    tag.mkdir(parents=True)
    fake = tag / tack_name("0.2")
    shutil.copy(tacks["0"], fake)            # the xi = 0 result on the xi = 0.2 path
    with pytest.raises(ValueError, match=r"xi: the path says 0\.2, the file 0\.0") as exc:
        write_runs_table([str(tacks["0"]), str(fake)], tmp_path / "runs.csv")
    assert str(fake) in str(exc.value)
    assert not (tmp_path / "runs.csv").exists()


def test_a_steady_file_of_other_numerics_stops_the_steady_table(runs, tmp_path):
    steady, _ = runs
    other = tmp_path / "runs" / TAG.replace("m13", "m25") / "steady" / steady.name
    other.parent.mkdir(parents=True)
    shutil.copy(steady, other)
    with pytest.raises(ValueError, match=r"m: the path says 25\.0, the file 13"):
        write_steady_table([str(other)], tmp_path / "steady.csv")


def test_initial_must_be_the_run_its_path_names(runs, tmp_path):
    steady, _ = runs
    fake = tmp_path / "runs" / TAG / "steady" / "R1=0.1_R3=10_T0=1_A=10.h5"
    fake.parent.mkdir(parents=True)
    shutil.copy(steady, fake)
    out = tmp_path / "t.h5"
    rc, _, err = run_cli(["tack", "--initial", fake, "--R1", "1", "--tack-time", "1",
                       "--ti", "0.5", "--tf", "2", *FAST, "-o", out])
    assert rc == 2 and err.startswith("error: --initial:") and err.count("\n") == 1, err
    assert "A: the path says 10.0, the file 5.0" in err and not out.exists()


@pytest.mark.parametrize("name, flag", [(tack_name("0.2"), "xi"),
                                        ("R1=1_R3=10_T0=1_A=7_tack=1_xi=0_sigma=0_chord=2.h5",
                                         "A")])
def test_a_tack_output_path_must_name_this_run(runs, tmp_path, name, flag):
    steady, _ = runs
    out = tmp_path / "runs" / TAG / "tack" / name
    rc, _, err = run_cli(["tack", "--initial", steady, "--R1", "1", "--tack-time", "1",
                       "--ti", "0.5", "--tf", "2", *FAST, "-o", out])
    assert rc == 2 and err.startswith("error: -o:") and f"{flag}: the path says" in err, err
    assert not (tmp_path / "runs").exists()


def test_mismatch_compares_numbers_and_words():
    path = Path("r") / TAG / "tack" / tack_name("0")
    attrs = dict(path_parameters(path, "tack"))
    assert mismatch(path, attrs, "tack") is None
    assert "shedding" in mismatch(path, attrs | {"shedding": "point"}, "tack")
    assert "fixed_step" in mismatch(path, attrs | {"fixed_step": 0}, "tack")
    assert "sigma" in mismatch(path, {k: v for k, v in attrs.items() if k != "sigma"}, "tack")


def test_the_treatment_tags_are_compared_and_default_to_off():
    plain = Path("r") / PAPER_TAG / "tack" / tack_name("0")
    attrs = dict(path_parameters(plain, "tack"))
    assert attrs["absorb"] == 0.0 and attrs["wrinkling"] == 0 and attrs["R2"] == 0.0
    assert attrs["bend_latch"] == 0
    # a file from before the settings existed is a run without them
    old = {k: v for k, v in attrs.items() if k not in ("absorb", "R2", "wrinkling", "bend_latch")}
    assert mismatch(plain, old, "tack") is None
    assert "wrinkling" in mismatch(plain, attrs | {"wrinkling": 1}, "tack")
    treated = Path("r") / (PAPER_TAG + "_absorb0.5_bend1e-05_wrinkling") / "tack" / tack_name("0")
    said = path_parameters(treated, "tack")
    assert said["absorb"] == 0.5 and said["wrinkling"] == 1 and said["R2"] == 1e-05
    assert "absorb" in mismatch(treated, attrs | {"wrinkling": 1, "R2": 1e-05}, "tack")
    assert "R2" in mismatch(treated, attrs | {"wrinkling": 1, "absorb": 0.5}, "tack")
    latched = Path("r") / TAG / "tack" / tack_name("0")
    said = path_parameters(latched, "tack")
    assert said["R2"] == 1e-4 and said["bend_latch"] == 1
    assert mismatch(latched, attrs | {"R2": 1e-4, "bend_latch": True}, "tack") is None
    assert "bend_latch" in mismatch(latched, attrs | {"R2": 1e-4}, "tack")
