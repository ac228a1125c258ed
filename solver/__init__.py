"""Membrane / vortex-sheet solver for 'Sail dynamics during tacking maneuvers'.

Model: paper section 2 (eqs. (1)-(12)) and appendix C; numerical method in docs/method.md.
"""
__version__ = "0.1.0"
