"""The SLURM profile's job-submission path without a cluster.

Fake `sbatch`, `sacct`, `squeue`, `scontrol`, `sinfo` and `srun` on PATH stand in for
SLURM: `sbatch` runs the wrapped job at once and records its state, which the status
queries of snakemake-executor-plugin-slurm then read. Everything else is real: the
profile (workflow/profiles/slurm), the plugin's sbatch call built from the per-rule
resources, the jobstep executor inside the "job", and the solver runs.
"""
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.slow

SBATCH = '''#!/usr/bin/env python3
import fcntl, os, pathlib, subprocess, sys
state = pathlib.Path(os.environ["FAKE_SLURM_STATE"])
args = sys.argv[1:]
wrap, log = None, None
for i, a in enumerate(args):
    if a.startswith("--wrap="):
        wrap = a[len("--wrap="):]
    elif a in ("-o", "--output"):
        log = args[i + 1]
if wrap is None:
    wrap = sys.stdin.read()
n = 1000
while True:                       # a unique id even when two submissions run at once
    try:
        os.close(os.open(state / f"{n}.id", os.O_CREAT | os.O_EXCL))
        break
    except FileExistsError:
        n += 1
jobid = str(n)
with open(state / "submissions.log", "a") as f:
    f.write(" ".join(args) + "\\n")
log = (log or f"slurm-{jobid}.out").replace("%j", jobid)
pathlib.Path(log).parent.mkdir(parents=True, exist_ok=True)
env = dict(os.environ, SLURM_JOB_ID=jobid, SLURM_JOBID=jobid)
# one job at a time: jobs started at once race in Snakemake's migration of the shared
# .snakemake folder ("migration_underway"), and the retry would count as a submission
with open(state / "run.lock", "w") as lock, open(log, "w") as out:
    fcntl.flock(lock, fcntl.LOCK_EX)
    rc = subprocess.call(["bash", "-c", wrap], stdout=out, stderr=subprocess.STDOUT, env=env)
(state / f"{jobid}.job").write_text(f"{jobid}|{'COMPLETED' if rc == 0 else 'FAILED'}\\n")
print(jobid)
'''
FAKES = {
    "sbatch": SBATCH,
    "sacct": '#!/bin/sh\ncat "$FAKE_SLURM_STATE"/*.job 2>/dev/null\n',
    "squeue": '#!/bin/sh\ncat "$FAKE_SLURM_STATE"/*.job 2>/dev/null\n',
    "scontrol": '#!/bin/sh\necho "MinJobAge               = 300 sec"\n',
    "sinfo": '#!/bin/sh\necho PARTITION\necho test*\n',
    "srun": '#!/bin/sh\nwhile [ $# -gt 0 ]; do case "$1" in -*) shift ;; *) break ;; esac; done\n'
            'exec "$@"\n',
}


def _failed_logs(state, submissions):
    """What a failed assertion shows: the submissions and the end of every failed job's log."""
    out = [s[:200] for s in submissions]
    for f in sorted(state.glob("*.job")):
        if "FAILED" in f.read_text():
            out.append(f"{f.name} FAILED")
    for log in sorted(Path(REPO / ".snakemake" / "slurm_logs").rglob("*.log"))[-6:]:
        out.append(f"--- {log}:\n" + log.read_text()[-1500:])
    return "\n".join(out)


@pytest.mark.parametrize("bundle", [1, 3])
def test_slurm_profile_submits_the_run_jobs(tmp_path, bundle):
    bin_dir, state, res = tmp_path / "bin", tmp_path / "state", tmp_path / "results"
    bin_dir.mkdir()
    state.mkdir()
    for name, text in FAKES.items():
        (bin_dir / name).write_text(text)
        (bin_dir / name).chmod(0o755)
    env = dict(os.environ, PATH=f"{bin_dir}{os.pathsep}{os.environ['PATH']}",
               FAKE_SLURM_STATE=str(state))
    cmd = [sys.executable, "-m", "snakemake", "--nolock", "--profile", "workflow/profiles/slurm",
           "--configfile", "tests/data/tiny.yaml", "--config", f"results_dir={res}", f"bundle={bundle}",
           "--slurm-no-account", "--slurm-init-seconds-before-status-checks", "1", "sweep"]
    proc = subprocess.run(cmd, cwd=REPO, env=env, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-4000:]

    submissions = (state / "submissions.log").read_text().splitlines()
    steady = [s for s in submissions if "rule_steady_run" in s]
    assert len(steady) == 1
    # per-rule resources of the profile reach sbatch
    assert all("-t 30 " in s and "--mem 1000 " in s and "--cpus-per-task=1" in s for s in steady)
    if bundle == 1:                                    # 1 steady shape + 2 sweep runs
        tack = [s for s in submissions if "rule_tack_run" in s]
        assert len(submissions) == 3 and len(tack) == 2, _failed_logs(state, submissions)
        assert all("-t 120 " in s and "--mem 1000 " in s for s in tack)
    else:                                              # the 2 sweep runs are one bundle
        tack = [s for s in submissions if "rule_tack_bundle_" in s]
        assert len(submissions) == 2 and len(tack) == 1
        # a bundle's resources come from the config's resources.tack (the paper preset's:
        # tiny.yaml has none), runtime x its runs
        assert all("-t 240 " in s and "--mem 1000 " in s and "--cpus-per-task=1" in s
                   for s in tack)
    assert all(line.endswith("|COMPLETED") for f in state.glob("*.job")
               for line in f.read_text().splitlines())
    assert len(list((res / "runs").rglob("tack/*.h5"))) == 2
