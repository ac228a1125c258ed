"""The single compile point: every numba kernel in `solver` is decorated with `jit`.

Caching and fastmath are decided here once (py-pde style). `cache=True` writes the
compiled kernels next to the sources (`solver/__pycache__`), so a Snakemake job pays
compilation only the first time; numba's cache index is safe against concurrent
writers (it writes to a temporary file and renames).
"""
import numba

jit = numba.njit(cache=True, fastmath=False, nogil=True)
