"""Shared by the workflow scripts: send stdout and stderr of a script to its Snakemake log.

The scripts import it by name: Snakemake puts a local script's folder on its sys.path.
"""
import contextlib
import os
import sys
import traceback


@contextlib.contextmanager
def logged(path):
    """Redirect stdout/stderr to `path`; a failure's traceback goes there too, then re-raises.

    Also selects matplotlib's Agg backend and fixes SOURCE_DATE_EPOCH, so that figures
    made by the scripts are byte-stable where matplotlib allows: rerunning a figure rule does
    not change its output.
    """
    os.environ.setdefault("MPLBACKEND", "Agg")
    os.environ.setdefault("SOURCE_DATE_EPOCH", "0")     # byte-stable PDF/PNG metadata
    with open(path, "w") as log, contextlib.redirect_stdout(log), contextlib.redirect_stderr(log):
        try:
            yield
        except BaseException:
            traceback.print_exc(file=log)
            raise
        finally:
            sys.stdout.flush()
