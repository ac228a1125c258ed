"""Membrane / vortex-sheet solver for 'Sail dynamics during tacking maneuvers'.

Model: paper section 2 (eqs. (1)-(12)) and appendix C; numerical method in docs/method.md.
"""
from .version import package_version

#: From the git tags at install time (setuptools-scm), read back by importlib.metadata.
__version__ = package_version()
