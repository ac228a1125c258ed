"""`python3 -m snakemake --profile workflow/profiles/slurm ARGS...`, stopped by SIGTERM or SIGHUP
as by Ctrl-C.

Snakemake takes SIGTERM as "finish the running jobs, then exit": on a cluster that is hours
of jobs, and a shutdown of the login node (SIGTERM, then SIGKILL) or `timeout` would leave
them running and the working directory locked. SIGINT makes Snakemake scancel its jobs and
exit. This wrapper sends SIGINT to Snakemake when it gets SIGTERM or SIGHUP (a closed
terminal) and returns Snakemake's exit status; nothing else. Ctrl-C in a terminal reaches
Snakemake directly (the same process group), so the wrapper itself ignores SIGINT.

    python3 workflow/profiles/slurm/run.py all [--configfile config/quick.yaml]
"""
import signal
import subprocess
import sys
from pathlib import Path

PROFILE = Path(__file__).resolve().parent


def _snakemake_signals():
    # a shell may start us with SIGINT ignored (a background job), and an ignored signal stays
    # ignored in a child; SIGHUP is turned into SIGINT below instead of killing Snakemake
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    signal.signal(signal.SIGHUP, signal.SIG_IGN)


def main(argv):
    child, early = None, []

    def stop(signum, frame):
        if child is None:
            early.append(signum)
        else:
            child.send_signal(signal.SIGINT)

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, stop)
    signal.signal(signal.SIGHUP, stop)
    child = subprocess.Popen([sys.executable, "-m", "snakemake", "--profile", str(PROFILE), *argv],
                             preexec_fn=_snakemake_signals)
    if early:
        child.send_signal(signal.SIGINT)
    return child.wait()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
