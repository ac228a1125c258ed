"""Shared by the workflow scripts: send stdout and stderr of a script to its Snakemake log."""
import contextlib
import os
import sys
import traceback


@contextlib.contextmanager
def logged(path):
    """Redirect stdout/stderr to `path`; a failure's traceback goes there too, then re-raises."""
    os.environ.setdefault("MPLBACKEND", "Agg")
    with open(path, "w") as log, contextlib.redirect_stdout(log), contextlib.redirect_stderr(log):
        try:
            yield
        except BaseException:
            traceback.print_exc(file=log)
            raise
        finally:
            sys.stdout.flush()
