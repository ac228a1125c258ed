"""The SLURM profile on a real SLURM: Debian's slurmctld, slurmd and munge, installed where
missing, run as a one-node cluster on localhost with no accounting database (state, spool and
logs in a temporary folder, private ports). The tiny preset (tests/data/tiny.yaml) goes through
the README's cluster command and workflow/profiles/slurm as they are: a build, a job cancelled
with scancel, a solver killed in its job, Ctrl-C, SIGTERM, a SIGKILL of run.py, a job past its
runtime and a job lost by the plugin (slurmctld restarted) each end, in bounded time, with the
results of a local build or with an error that names the job.

Installing needs root and apt. Where that fails the test fails under CI (CI=true) and is
skipped elsewhere."""
import fcntl
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from test_workflow_interrupt import _default_sigint, tables

REPO = Path(__file__).resolve().parents[1]
# the fixture `overrun` (below) runs beside the other tests
pytestmark = [pytest.mark.slow, pytest.mark.usefixtures("overrun")]

#: executable -> the Debian package that has it
PACKAGES = {"munged": "munge", "slurmctld": "slurmctld", "slurmd": "slurmd",
            "sbatch": "slurm-client"}
LOCK = Path("/tmp/sail-tacking-slurm-test.lock")
SYSTEM_CONF = Path("/etc/slurm/slurm.conf")
RUN = [sys.executable, str(REPO / "workflow" / "profiles" / "slurm" / "run.py")]
TARGET = "all"
#: how long a whole build may take here (three run jobs, the rest local): a hang fails the
#: test instead of holding up CI
BUILD_TIMEOUT = 420
#: how long Snakemake may take to cancel its jobs and exit after a stop
STOP_TIMEOUT = 240


def _in_ci():
    return os.environ.get("CI", "").lower() in ("1", "true", "yes")


def _which(exe):
    return shutil.which(exe) or shutil.which(exe, path="/usr/sbin:/sbin")


def _install():
    """Install the missing packages with apt; the reason it could not, or None."""
    missing = sorted({pkg for exe, pkg in PACKAGES.items() if not _which(exe)})
    if not missing:
        return None
    if os.geteuid() != 0 or not shutil.which("apt-get"):
        return f"SLURM is not installed ({', '.join(missing)}) and apt-get as root is not available"
    # no daemon started by the packages' scripts: this test starts its own (Debian's
    # policy-rc.d convention, removed again if this test made it)
    policy = Path("/usr/sbin/policy-rc.d")
    made_policy = not policy.exists()
    if made_policy:
        policy.write_text("#!/bin/sh\nexit 101\n")
        policy.chmod(0o755)
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    lock = ["-o", "DPkg::Lock::Timeout=300"]
    try:
        for cmd in (["apt-get", *lock, "update", "-q"],
                    ["apt-get", *lock, "install", "-y", "-q", "--no-install-recommends", *missing]):
            proc = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=900)
            if proc.returncode != 0:
                return f"`{' '.join(cmd)}` failed:\n{proc.stdout[-2000:]}{proc.stderr[-2000:]}"
    except subprocess.TimeoutExpired as e:
        return f"`{' '.join(e.cmd)}` did not finish in {e.timeout} s"
    finally:
        if made_policy:
            policy.unlink()
    return None


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _node_line():
    """CPUs and memory of this machine as slurmd sees them (`slurmd -C`)."""
    out = subprocess.run([_which("slurmd"), "-C"], capture_output=True, text=True,
                         timeout=60).stdout
    cpus = re.search(r"CPUs=(\d+)", out).group(1)
    mem = re.search(r"RealMemory=(\d+)", out).group(1)
    return f"NodeName=localhost NodeAddr=127.0.0.1 CPUs={cpus} RealMemory={mem} State=UNKNOWN"


SLURM_CONF = """\
ClusterName=sailtest
SlurmctldHost=localhost
SlurmctldPort={ctld_port}
SlurmdPort={slurmd_port}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket={d}/munge.socket.2
StateSaveLocation={d}/state
SlurmdSpoolDir={d}/spool
SlurmctldPidFile={d}/slurmctld.pid
SlurmdPidFile={d}/slurmd.pid
SlurmctldLogFile={d}/slurmctld.log
SlurmdLogFile={d}/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc={d}/jobcomp.log
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SlurmdParameters=config_overrides
MpiDefault=none
ReturnToService=2
MinJobAge=300
KillWait=5
{node}
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
"""


class Cluster:
    """The daemons of a one-node SLURM, and the SLURM commands against it."""

    def __init__(self, d):
        self.d = d
        self.conf = d / "slurm.conf"
        self.env = dict(os.environ, SLURM_CONF=str(self.conf))
        self.daemons = {}
        self.linked = False

    def start(self):
        d = self.d
        d.chmod(0o755)                            # munged: its socket's folder open to all
        # The job's own srun (snakemake-executor-plugin-slurm-jobstep) drops SLURM_CONF from
        # its environment and reads the default path: the test's slurm.conf goes there too.
        if SYSTEM_CONF.is_symlink() and not SYSTEM_CONF.exists():
            SYSTEM_CONF.unlink()                  # left by a run of this test that was killed
        if SYSTEM_CONF.exists():
            pytest.fail(f"{SYSTEM_CONF} exists: this test configures a SLURM of its own")
        SYSTEM_CONF.parent.mkdir(parents=True, exist_ok=True)
        SYSTEM_CONF.symlink_to(self.conf)
        self.linked = True
        for sub in ("state", "spool"):
            (d / sub).mkdir()
        key = d / "munge.key"
        key.write_bytes(os.urandom(1024))
        key.chmod(0o400)
        self.conf.write_text(SLURM_CONF.format(d=d, ctld_port=_free_port(),
                                               slurmd_port=_free_port(), node=_node_line()))
        self.cmds = {
            "munged": [_which("munged"), "--foreground", "--force", f"--key-file={key}",
                       f"--socket={d}/munge.socket.2", f"--pid-file={d}/munged.pid",
                       f"--log-file={d}/munged.log", f"--seed-file={d}/munged.seed"],
            "slurmctld": [_which("slurmctld"), "-D", "-i", "-f", str(self.conf)],
            "slurmd": [_which("slurmd"), "-D", "-N", "localhost", "-f", str(self.conf)],
        }
        for name in self.cmds:
            self._start(name)
            if name == "munged":
                self._wait(lambda: (d / "munge.socket.2").exists(), 30, "munged's socket")
        self._wait(lambda: self.slurm("sinfo", "-h", "-N", "-o", "%t").strip() == "idle", 90,
                   "the node to be idle")

    def _start(self, name):
        with open(self.d / f"{name}.out", "a") as out:
            self.daemons[name] = subprocess.Popen(self.cmds[name], env=self.env, stdout=out,
                                                  stderr=subprocess.STDOUT,
                                                  start_new_session=True)

    def restart_controller(self, down):
        """Stop slurmctld, and start it again `down` seconds later (its state is saved)."""
        ctld = self.daemons["slurmctld"]
        ctld.terminate()
        ctld.wait(timeout=60)
        time.sleep(down)
        self._start("slurmctld")
        self._wait(lambda: self.slurm("sinfo", "-h", "-o", "%a").strip() == "up", 90,
                   "slurmctld to answer again")

    def _wait(self, ready, timeout, what):
        deadline = time.monotonic() + timeout
        while not ready():
            dead = [n for n, p in self.daemons.items() if p.poll() is not None]
            if dead or time.monotonic() > deadline:
                pytest.fail(f"SLURM did not start: waited {timeout} s for {what}; "
                            f"exited: {dead}\n{self.logs()}")
            time.sleep(0.5)

    def slurm(self, *cmd, check=False):
        proc = subprocess.run(cmd, env=self.env, capture_output=True, text=True, timeout=60)
        if check:
            assert proc.returncode == 0, proc.stderr
        return proc.stdout

    def queue(self):
        """{job id: (state, comment)} of the jobs pending, running or completing."""
        out = self.slurm("squeue", "-h", "-o", "%i|%T|%k")
        return {i: (state, comment) for i, state, comment in
                (line.split("|", 2) for line in out.splitlines() if line)}

    def finished(self):
        """[(job id, state)] of every job that ended, oldest first (the jobcomp log)."""
        log = self.d / "jobcomp.log"
        lines = log.read_text().splitlines() if log.exists() else []
        return [(re.search(r"JobId=(\d+)", s).group(1), re.search(r"JobState=(\S+)", s).group(1))
                for s in lines]

    def wait_gone(self, jobids=None, timeout=60):
        """The jobs of `jobids` (default: all) still queued after at most `timeout` s."""
        def left():
            return {j: v for j, v in self.queue().items() if jobids is None or j in jobids}
        deadline = time.monotonic() + timeout
        while left() and time.monotonic() < deadline:
            time.sleep(0.5)
        return left()

    def logs(self):
        out = []
        for f in sorted(self.d.glob("*.log")) + sorted(self.d.glob("*.out")):
            out.append(f"--- {f.name}:\n{f.read_text()[-1500:]}")
        return "\n".join(out)

    def stop(self):
        try:
            if "slurmctld" in self.daemons and self.daemons["slurmctld"].poll() is None:
                self.slurm("scancel", "--user", str(os.geteuid()))
                self.wait_gone(timeout=60)
        finally:
            if self.linked:
                SYSTEM_CONF.unlink()
            for name in ("slurmd", "slurmctld", "munged"):
                proc = self.daemons.get(name)
                if proc is None or proc.poll() is not None:
                    continue
                proc.terminate()
                try:
                    proc.wait(timeout=30)
                except subprocess.TimeoutExpired:
                    proc.kill()
                    proc.wait(timeout=30)


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    why = _install()
    if why:
        if _in_ci():
            pytest.fail(f"SLURM could not be installed for the real-SLURM test: {why}")
        pytest.skip(why)
    with open(LOCK, "w") as lock:
        # one such cluster per machine (the default slurm.conf path, below)
        deadline = time.monotonic() + 900
        while True:
            try:
                fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except BlockingIOError:
                assert time.monotonic() < deadline, f"{LOCK} held for 900 s by another run"
                time.sleep(2)
        c = Cluster(tmp_path_factory.mktemp("slurm"))
        try:
            c.start()
            yield c
        finally:
            c.stop()


def _command(results, *extra):
    return [*RUN, TARGET, "--configfile", "tests/data/tiny.yaml", *extra,
            "--config", f"results_dir={results}"]


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """A local build (-j2) of the same target."""
    results = tmp_path_factory.mktemp("local") / "results"
    cmd = [sys.executable, "-m", "snakemake", "-j2", "--nolock", TARGET, "--configfile",
           "tests/data/tiny.yaml", "--config", f"results_dir={results}"]
    proc = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=BUILD_TIMEOUT)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return results


def assert_same_results(results, reference):
    """runs.csv, steady.csv and table1.csv less the provenance columns (tables(), as after an
    interrupted local build), the other Table I formats and the figures byte for byte."""
    got, want = tables(results), tables(reference)
    for name, df in want.items():
        pd.testing.assert_frame_equal(got[name], df, obj=name)
    files = [p.relative_to(reference) for p in sorted((reference / "figures").rglob("*"))
             if p.is_file()]
    files += [Path("tables") / f"table1.{ext}" for ext in ("md", "tex")]
    assert any(f.suffix == ".png" for f in files)
    for f in files:
        assert (results / f).read_bytes() == (reference / f).read_bytes(), f


class Build:
    """The README's cluster command, started in its own session (a terminal's process group)."""

    def __init__(self, cluster, results, *extra, env=()):
        self.cluster, self.results = cluster, results
        self.log = results.parent / f"{results.name}-{time.monotonic_ns()}.log"
        self.fh = open(self.log, "w")
        self.proc = subprocess.Popen(_command(results, *extra), cwd=REPO,
                                     env={**cluster.env, **dict(env)}, stdout=self.fh,
                                     stderr=subprocess.STDOUT, start_new_session=True,
                                     preexec_fn=_default_sigint)

    def output(self):
        return self.log.read_text()

    def submitted(self):
        """[(rule, SLURM job id)] in submission order, as the plugin logged them."""
        return [(rule, jobid) for jobid, rule in re.findall(
            r"has been submitted with SLURM jobid (\d+) \(log: \S*?/rule_(\w+?)/", self.output())]

    def wait(self, timeout=BUILD_TIMEOUT):
        """Exit status, or a failure naming the wait that ran out (the build is then killed)."""
        try:
            return self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            pytest.fail(f"the build did not end in {timeout} s:\n{self.output()[-4000:]}")
        finally:
            self.kill()

    def kill(self):
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait()
        self.fh.close()

    def running_job(self, rule, timeout=BUILD_TIMEOUT, seconds=3.0):
        """The SLURM id of this build's job of `rule` once it has been RUNNING for `seconds`."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            assert self.proc.poll() is None, self.output()[-4000:]
            mine = {j for r, j in self.submitted() if r == rule}
            for jobid, (state, _) in self.cluster.queue().items():
                if state == "RUNNING" and jobid in mine:
                    time.sleep(seconds)
                    return jobid
            time.sleep(0.5)
        pytest.fail(f"no {rule} job ran within {timeout} s:\n{self.output()[-4000:]}")


def _remote_job_counts(out):
    """{rule: jobs} of the build's job stats, less the rules that ran on this host."""
    stats = out.split("Job stats:", 1)[1].split("total", 1)[0]
    counts = {r: int(n) for r, n in re.findall(r"^(\w+)\s+(\d+)$", stats, re.M)}
    local = set(re.findall(r"^localrule (\w+):", out, re.M)) | {"all"}
    return {r: n for r, n in counts.items() if r not in local}


@pytest.fixture(scope="module")
def overrun(cluster, tmp_path_factory):
    """A build whose steady run outlasts the 1-minute runtime it gets, started with the first
    test and checked by the last but one: its two jobs of over a minute each overlap the
    other builds (the node has a core for each)."""
    d = tmp_path_factory.mktemp("overrun")
    slow = d / "slow_steady.yaml"
    slow.write_text("steady: {tf: 100000}\nresources: {steady: {runtime: 1}}\n")
    build = Build(cluster, d / "results", str(slow))
    build.t0 = time.monotonic()
    yield build
    build.kill()


def test_a_build_on_slurm_matches_the_local_build(cluster, reference, tmp_path):
    t0 = time.monotonic()
    build = Build(cluster, tmp_path / "results")
    rc = build.wait()
    out = build.output()
    assert rc == 0, out[-4000:] + cluster.logs()
    print(f"SLURM build: {time.monotonic() - t0:.0f} s")
    # every run job went through sbatch, once, and SLURM ran it to completion
    submitted = build.submitted()
    remote = _remote_job_counts(out)
    assert remote and sum(remote.values()) == len(submitted)
    assert {r: sum(1 for s, _ in submitted if s == r) for r in remote} == remote
    states = dict(cluster.finished())
    assert all(states[jobid] == "COMPLETED" for _, jobid in submitted)
    assert_same_results(build.results, reference)


def _solver_pid(results, timeout=BUILD_TIMEOUT):
    """The process id of a `python3 -m solver batch` that writes under `results`."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        for proc in Path("/proc").glob("[0-9]*"):
            try:
                argv = (proc / "cmdline").read_bytes().split(b"\0")
            except OSError:
                continue
            mine = str(results).encode() in b" ".join(argv)
            if argv[1:4] == [b"-m", b"solver", b"batch"] and mine:
                return int(proc.name)
        time.sleep(0.1)
    pytest.fail(f"no solver run of {results} within {timeout} s")


def test_a_cancelled_job_and_a_killed_solver_are_resubmitted(cluster, reference, tmp_path):
    build = Build(cluster, tmp_path / "results")
    cancelled = build.running_job("steady_run")
    cluster.slurm("scancel", cancelled, check=True)
    os.kill(_solver_pid(build.results), signal.SIGKILL)     # in a tack bundle's job
    rc = build.wait()
    assert rc == 0, build.output()[-4000:]
    states = dict(cluster.finished())
    assert states[cancelled] == "CANCELLED"
    rules = [r for r, _ in build.submitted()]
    assert rules.count("steady_run") == 2                                # retries: 1
    assert sum(r.startswith("tack_bundle_") for r in rules) == 3         # 2 bundles, 1 again
    assert sorted(states[j] for r, j in build.submitted() if r.startswith("tack_bundle_")) \
        == ["COMPLETED", "COMPLETED", "FAILED"]
    assert_same_results(build.results, reference)


def _gone(pid, timeout):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            if Path(f"/proc/{pid}/stat").read_text().split(") ", 1)[1][0] == "Z":
                return True
        except (OSError, IndexError):
            return True
        time.sleep(0.5)
    return False


def _stopped(build, sig, group):
    """Send `sig` while a run job runs, to the build's process group (Ctrl-C in a terminal)
    or to the command alone (`kill PID`, a shutdown); the seconds until Snakemake exited."""
    build.running_job("steady_run")
    pid = build.proc.pid
    snakemake = int(Path(f"/proc/{pid}/task/{pid}/children").read_text().split()[0])
    t0 = time.monotonic()
    if group:
        os.killpg(pid, sig)
    else:
        build.proc.send_signal(sig)
    rc = build.wait(STOP_TIMEOUT)
    assert _gone(snakemake, STOP_TIMEOUT), f"Snakemake still runs {STOP_TIMEOUT} s after {sig!r}"
    took = time.monotonic() - t0
    assert rc != 0, build.output()[-4000:]
    left = build.cluster.wait_gone({j for _, j in build.submitted()}, 30)
    assert not left, f"jobs left in the queue after {sig!r}: {left}\n{build.output()[-4000:]}"
    return took


def test_ctrl_c_sigterm_and_a_killed_run_py_cancel_every_job_and_the_same_command_finishes(
        cluster, reference, tmp_path):
    results = tmp_path / "results"
    for sig, group in ((signal.SIGINT, True), (signal.SIGTERM, False), (signal.SIGKILL, False)):
        took = _stopped(Build(cluster, results), sig, group)
        print(f"{sig.name}{' to the group' if group else ''}: Snakemake exited after {took:.0f} s")
    build = Build(cluster, results)                 # no --unlock needed
    rc = build.wait()
    assert rc == 0, build.output()[-4000:]
    assert_same_results(results, reference)


def test_a_job_past_its_runtime_fails_the_build_naming_its_rule(cluster, overrun):
    rc = overrun.wait()
    out = overrun.output()
    print(f"runtime exceeded: failed after {time.monotonic() - overrun.t0:.0f} s")
    assert rc != 0
    steady = [jobid for rule, jobid in overrun.submitted() if rule == "steady_run"]
    assert len(steady) == 2, out[-4000:]                                 # retries: 1
    states = dict(cluster.finished())
    assert [states[j] for j in steady] == ["TIMEOUT", "TIMEOUT"]
    assert "Error in rule steady_run" in out and "TIMEOUT" in out, out[-4000:]


def test_a_job_the_plugin_lost_stops_the_build_naming_it(cluster, overrun, tmp_path):
    """slurmctld down while a job runs: the plugin's polls fail, it drops the job and would
    wait for it forever; run.py stops the build, naming the job."""
    overrun.wait()                                  # a restart would cut it short
    build = Build(cluster, tmp_path / "results",
                  # one failed poll is enough for the plugin to drop its jobs
                  "--slurm-status-attempts", "1", "--max-status-checks-per-second", "10",
                  env={"SAIL_SLURM_STALE_AFTER": "60"})
    jobid = build.running_job("steady_run", seconds=0)
    t0 = time.monotonic()
    # down over the plugin's poll interval, 10 s then 20 s, so that a poll fails; up again
    # before run.py's bound, so that it finds the job over and still awaited
    cluster.restart_controller(down=35)
    rc = build.wait(STOP_TIMEOUT)
    out = build.output()
    print(f"lost job: build stopped {time.monotonic() - t0:.0f} s after slurmctld went down")
    assert rc != 0
    assert re.search(rf"SLURM job {jobid} \(rule steady_run\): .* Snakemake still waits", out), \
        out[-4000:]
    assert not cluster.wait_gone({jobid}, 30)
