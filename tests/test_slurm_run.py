"""workflow/profiles/slurm/run.py's watch on the jobs Snakemake waits for, with a fake squeue
(the wrapper on a real SLURM: tests/test_workflow_slurm_cluster.py)."""
import importlib.util
from pathlib import Path

import pytest

RUN = Path(__file__).resolve().parents[1] / "workflow" / "profiles" / "slurm" / "run.py"
SUBMITTED = ("Job {0} has been submitted with SLURM jobid {1} (log: /w/.snakemake/slurm_logs/"
             "rule_{2}/0.1_10/{1}.log).\n")


@pytest.fixture
def run():
    spec = importlib.util.spec_from_file_location("slurm_run", RUN)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture
def squeue(tmp_path, monkeypatch):
    """Write the fake squeue's output (or None: it fails)."""
    out = tmp_path / "squeue.out"
    script = tmp_path / "squeue"
    script.write_text(f'#!/bin/sh\n[ -f "{out}" ] || exit 1\ncat "{out}"\n')
    script.chmod(0o755)
    monkeypatch.setenv("PATH", f"{tmp_path}:/usr/bin:/bin")

    def set_output(text):
        if text is None:
            out.unlink(missing_ok=True)
        else:
            out.write_text(text)
    return set_output


def test_the_watch_follows_snakemakes_log(run):
    watch = run.Watch()
    for text in ["SLURM run ID: abc-1\n", SUBMITTED.format(1, 15, "steady_run"),
                 SUBMITTED.format(2, 16, "tack_bundle_0"), "Finished jobid: 1 (Rule: steady_run)\n",
                 "Error in rule tack_bundle_0:\n", "    message: SLURM-job '16' failed\n",
                 "    jobid: 2\n", SUBMITTED.format(2, 17, "tack_bundle_0")]:
        watch.line(text)
    assert watch.run_id == "abc-1"
    assert watch.waiting == {"2": ("17", "tack_bundle_0")}     # the resubmission


def test_a_job_over_or_unlisted_for_too_long_is_stale(run, squeue):
    watch = run.Watch()
    watch.line("SLURM run ID: abc-1\n")
    watch.line(SUBMITTED.format(1, 15, "steady_run"))
    watch.line(SUBMITTED.format(2, 16, "tack_run"))
    squeue("15|RUNNING\n16|PENDING\n")
    assert watch.stale(0, after=10) == []
    squeue("15|COMPLETED\n")                        # 16 no longer listed
    assert watch.stale(100, after=10) == []         # the clock starts
    assert watch.stale(110, after=10) == []
    assert watch.stale(111, after=10) == [("15", "steady_run", "COMPLETED"),
                                          ("16", "tack_run", "not listed")]
    squeue("15|COMPLETED\n16|RUNNING\n")            # listed and active again: no longer stale
    assert watch.stale(200, after=10) == [("15", "steady_run", "COMPLETED")]
    squeue(None)
    assert watch.stale(300, after=10) == [("15", "steady_run", "squeue failed")]
    assert watch.stale(311, after=10) == [("15", "steady_run", "squeue failed"),
                                          ("16", "tack_run", "squeue failed")]
    watch.line("Finished jobid: 1 (Rule: steady_run)\n")
    watch.line("Finished jobid: 2 (Rule: tack_run)\n")
    assert watch.stale(400, after=10) == []
