"""Ctrl-C, SIGTERM or SIGKILL during a build, then the README's command, finishes the build
with the tables of an uninterrupted one (the tiny preset, tests/data/tiny.yaml)."""
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from solver.tables.runs import PROVENANCE

REPO = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.slow

TARGET = "tables"
#: Longer tacks than the preset's, so that a signal 2 s into a tack job finds it running
#: (each job takes several seconds), whatever the machine.
LONG_TACKS = "tack: {t_i: 2, t_f: 3000}\n"


def command(results):
    # no --nolock: the lock left by a SIGKILL is part of what is tested
    long_tacks = results.parent / "long_tacks.yaml"
    long_tacks.write_text(LONG_TACKS)
    return [sys.executable, "-m", "snakemake", "-j2", TARGET, "--configfile",
            "tests/data/tiny.yaml", str(long_tacks), "--config", f"results_dir={results}"]


def build(results):
    proc = subprocess.run(command(results), cwd=REPO, capture_output=True, text=True,
                          timeout=600)
    return proc.returncode, proc.stdout + proc.stderr


def _default_sigint():
    # A suite started in the background of a non-interactive shell ignores SIGINT, and a
    # child inherits that (Python then installs no KeyboardInterrupt handler): the build
    # must see Ctrl-C as a terminal would deliver it.
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def interrupted_build(results, sig, group=True):
    """Start the build in its own process group and send `sig`, while the first tack job
    runs, to the whole group (Ctrl-C in a terminal) or to Snakemake alone (`timeout`,
    `kill PID`)."""
    log = results.parent / f"{results.name}.log"
    with open(log, "w") as fh:
        proc = subprocess.Popen(command(results), cwd=REPO, stdout=fh, stderr=subprocess.STDOUT,
                                start_new_session=True, preexec_fn=_default_sigint)
        try:
            deadline = time.monotonic() + 300
            while "rule tack_bundle" not in log.read_text():
                assert proc.poll() is None, log.read_text()[-3000:]
                assert time.monotonic() < deadline
                time.sleep(0.2)
            time.sleep(2.0)
            assert proc.poll() is None, "the build ended before the signal"
            if group:
                os.killpg(proc.pid, sig)
            else:
                proc.send_signal(sig)
            proc.wait(timeout=120)
        finally:
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
    return proc.returncode


def tables(results):
    """The build's tables, less the columns naming the code that made them: a commit made
    while the suite runs changes those, not what is compared."""
    out = {}
    for name in ("runs", "steady", "table1"):
        df = pd.read_csv(results / "tables" / f"{name}.csv")
        df = df.drop(columns=[c for c in PROVENANCE if c in df])
        if "path" in df:
            df["path"] = df["path"].str.replace(str(results), "RESULTS", regex=False)
        out[name] = df
    return out


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    results = tmp_path_factory.mktemp("ref") / "results"
    rc, out = build(results)
    assert rc == 0, out[-3000:]
    return tables(results)


def assert_same_tables(results, reference):
    got = tables(results)
    for name, df in reference.items():
        pd.testing.assert_frame_equal(got[name], df, obj=name)


def test_the_default_profile_is_loaded(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "snakemake", "-n", TARGET, "--configfile",
                           "tests/data/tiny.yaml", "--config", f"results_dir={tmp_path}/results"],
                          cwd=REPO, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "workflow specific profile profiles/default" in proc.stdout + proc.stderr


@pytest.mark.parametrize("sig, group", [(signal.SIGINT, True), (signal.SIGINT, False),
                                        (signal.SIGTERM, False)],
                         ids=["ctrl-c", "sigint-snakemake", "sigterm-snakemake"])
def test_the_same_command_finishes_after_ctrl_c(sig, group, tmp_path, reference):
    results = tmp_path / "results"
    assert interrupted_build(results, sig, group) != 0
    assert not (results / "tables" / "runs.csv").exists()
    rc, out = build(results)
    assert rc == 0, out[-3000:]
    assert_same_tables(results, reference)


def test_unlock_then_the_same_command_finishes_after_sigkill(tmp_path, reference):
    results = tmp_path / "results"
    assert interrupted_build(results, signal.SIGKILL) == -signal.SIGKILL
    rc, out = build(results)
    assert rc != 0 and "--unlock" in out, out[-3000:]     # the message names the way out
    unlock = subprocess.run([sys.executable, "-m", "snakemake", "--unlock"], cwd=REPO,
                            capture_output=True, text=True, timeout=300)
    assert unlock.returncode == 0, unlock.stderr[-3000:]
    rc, out = build(results)
    assert rc == 0, out[-3000:]
    assert_same_tables(results, reference)
