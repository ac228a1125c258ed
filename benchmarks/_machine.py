"""What a timing was measured on, and where a benchmark writes its table in the docs.

Every benchmark prints `machine()` first, so a number copied from its output carries its
machine. `write_block` replaces the text between `<!-- BEGIN name -->` and `<!-- END name -->`
in a markdown file: the docs hold the script's output, not hand-kept notes.
"""
import os
import platform
import re
import sys
from pathlib import Path

import numba
import numpy


def cpu_model():
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def machine():
    """One line: CPU model, cores, Python, numpy and numba versions."""
    return (f"{cpu_model()}, {os.cpu_count()} cores, Python {platform.python_version()}, "
            f"numpy {numpy.__version__}, numba {numba.__version__}")


def print_machine(stream=sys.stdout):
    print(f"# machine: {machine()}", file=stream, flush=True)


def write_block(path, name, text):
    """Replace the block `name` in the markdown file `path` by `text` (markers kept)."""
    path = Path(path)
    begin, end = f"<!-- BEGIN {name} -->", f"<!-- END {name} -->"
    doc = path.read_text()
    pattern = re.compile(re.escape(begin) + r".*?" + re.escape(end), re.S)
    if not pattern.search(doc):
        raise SystemExit(f"{path}: no block {begin} ... {end}")
    doc = pattern.sub(lambda _: f"{begin}\n{text.rstrip()}\n{end}", doc)
    path.write_text(doc)
