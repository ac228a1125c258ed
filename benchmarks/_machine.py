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


def _cpuinfo(key):
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith(key):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return None


def cpu_model():
    return _cpuinfo("model name") or platform.processor() or platform.machine()


def vector_isa():
    """The widest x86 vector extension of the CPU (AVX-512, AVX2, AVX), for which numba
    compiles the kernels and OpenBLAS picks its own (unless OPENBLAS_CORETYPE forces them):
    both set the rounding of a run. '' where /proc/cpuinfo does not say."""
    flags = set((_cpuinfo("flags") or "").split())
    return next((name for flag, name in (("avx512f", "AVX-512"), ("avx2", "AVX2"), ("avx", "AVX"))
                 if flag in flags), "")


def machine():
    """One line: CPU model (its vector extension, and the BLAS kernels where
    OPENBLAS_CORETYPE forces them), cores, Python, numpy and numba versions."""
    forced = os.environ.get("OPENBLAS_CORETYPE", "")
    cpu = "; ".join(x for x in (vector_isa(), forced and f"OPENBLAS_CORETYPE={forced}") if x)
    return (f"{cpu_model()}{f' ({cpu})' if cpu else ''}, {os.cpu_count()} cores, "
            f"Python {platform.python_version()}, numpy {numpy.__version__}, "
            f"numba {numba.__version__}")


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
