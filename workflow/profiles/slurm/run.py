"""`python3 -m snakemake --profile workflow/profiles/slurm ARGS...`, with two bounds that
Snakemake and snakemake-executor-plugin-slurm lack (docs/cluster.md):

- SIGTERM and SIGHUP stop Snakemake as Ctrl-C does: it scancels its jobs and exits. Snakemake
  itself takes SIGTERM as "finish the running jobs first", hours on a cluster, so a shutdown
  of the login node (SIGTERM, then SIGKILL) or `timeout` would leave jobs running and the
  working directory locked.
- A job that SLURM has finished (or no longer knows) and that Snakemake has not taken note
  of within SAIL_SLURM_STALE_AFTER seconds (default 600, over three of the plugin's longest
  poll intervals) stops the build with a message naming the job. The plugin waits forever
  for such a job: it drops every job from its poll when a status query fails a few times in
  a row (slurmctld restarting), and it waits for a job that its status command does not list.

The wrapper submits nothing; it reads `squeue --name <SLURM run ID>` once a minute, and
scancels the jobs it names.
Ctrl-C in a terminal reaches Snakemake directly (the same process group); the wrapper
ignores SIGINT. If the wrapper itself is killed, Snakemake gets SIGINT (Linux). Its exit
status is Snakemake's, or 1 after a stop for a stale job.

    python3 workflow/profiles/slurm/run.py all [--configfile config/quick.yaml]
"""
import ctypes
import os
import re
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

PROFILE = Path(__file__).resolve().parent
#: squeue states of a job that is not over (man squeue, JOB STATE CODES)
ACTIVE = {"PENDING", "CONFIGURING", "RUNNING", "COMPLETING", "SUSPENDED", "REQUEUED",
          "REQUEUE_FED", "REQUEUE_HOLD", "RESIZING", "RESV_DEL_HOLD", "SIGNALING",
          "STAGE_OUT", "STOPPED", "PREEMPTED"}


def _snakemake_signals():
    # a shell may start us with SIGINT ignored (a background job), and an ignored signal stays
    # ignored in a child; SIGHUP is turned into SIGINT by the wrapper instead
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    signal.signal(signal.SIGHUP, signal.SIG_IGN)
    try:   # Linux: SIGINT to Snakemake when the wrapper dies, also of SIGKILL (PR_SET_PDEATHSIG)
        ctypes.CDLL(None).prctl(1, signal.SIGINT)
    except (OSError, AttributeError):
        pass


class Watch:
    """The SLURM jobs that Snakemake waits for, from its log lines, and since when SLURM has
    reported each as over or not at all."""

    def __init__(self):
        self.run_id, self.waiting, self.stale_since = None, {}, {}
        self.lock, self._error = threading.Lock(), False

    def line(self, text):
        with self.lock:
            if m := re.search(r"SLURM run ID: (\S+)", text):
                self.run_id = m.group(1)
            elif m := re.search(r"Job (\d+) has been submitted with SLURM jobid (\d+) "
                                r"\(log: \S*?/rule_(\w+?)/", text):
                self.waiting[m.group(1)] = (m.group(2), m.group(3))
            elif m := re.search(r"Finished jobid: (\d+)", text):
                self.waiting.pop(m.group(1), None)
            elif text.startswith("Error in rule"):
                self._error = True
            elif self._error and (m := re.match(r"\s+jobid: (\d+)", text)):
                self.waiting.pop(m.group(1), None)
                self._error = False

    def stale(self, now, after):
        """[(SLURM job id, rule, state)] over or unreadable for more than `after` seconds."""
        with self.lock:
            run_id, jobs = self.run_id, dict(self.waiting.values())
        if not jobs:
            return []
        states = {}
        try:
            proc = subprocess.run(["squeue", "-h", "--states=all", "-o", "%i|%T", "--name",
                                   run_id], capture_output=True, text=True, timeout=60)
            ok = proc.returncode == 0
            states = dict(line.split("|", 1) for line in proc.stdout.split() if "|" in line)
        except (OSError, subprocess.TimeoutExpired):
            ok = False
        out = []
        for jobid, rule in jobs.items():
            state = states.get(jobid, "not listed") if ok else "squeue failed"
            if state in ACTIVE:
                self.stale_since.pop(jobid, None)
                continue
            since = self.stale_since.setdefault(jobid, now)
            if now - since > after:
                out.append((jobid, rule, state))
        return out


def main(argv):
    after = float(os.environ.get("SAIL_SLURM_STALE_AFTER", 600))
    child, early, stopped, stale = None, [], [], []

    def stop(signum, frame):
        if child is None:
            early.append(signum)
        else:
            child.send_signal(signal.SIGINT)

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, stop)
    signal.signal(signal.SIGHUP, stop)
    child = subprocess.Popen([sys.executable, "-m", "snakemake", "--profile", str(PROFILE), *argv],
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                             bufsize=1, env=dict(os.environ, PYTHONUNBUFFERED="1"),
                             preexec_fn=_snakemake_signals)
    if early:
        child.send_signal(signal.SIGINT)
    watch = Watch()

    def watchdog():
        while child.poll() is None and not stopped:
            time.sleep(min(60.0, after / 4))
            for jobid, rule, state in watch.stale(time.monotonic(), after):
                stale.append(jobid)
                stopped.append(f"run.py: SLURM job {jobid} (rule {rule}): {state} for over "
                               f"{after:.0f} s, and Snakemake still waits for it; stopping "
                               "the build (docs/cluster.md)")
            if stopped:
                print("\n".join(stopped), flush=True)
                child.send_signal(signal.SIGINT)

    threading.Thread(target=watchdog, daemon=True).start()
    for text in child.stdout:
        sys.stdout.write(text)
        sys.stdout.flush()
        watch.line(text)
    rc = child.wait()
    if stopped:
        # Snakemake cancelled the jobs it still polled, not those the plugin dropped
        try:
            subprocess.run(["scancel", *stale], capture_output=True, timeout=60)
        except (OSError, subprocess.TimeoutExpired):
            pass
        print("\n".join(stopped), flush=True)
        return rc or 1
    return rc


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
