"""What a result file's path says about its run, checked against what the file says.

The workflow names a result by its parameters (workflow/lib/runspec.py):
``<numerics tag>/tack/R1=1_R3=10_T0=0.01_A=5_tack=10_xi=0_sigma=0_chord=2.h5``, with a tag
like ``m49_rtol3e-05_atol3e-06_dtmax0.1_dtmin1e-06_delta0.2_save0.1_steadytf40_bump0.001
_ti5_tf500_shedsegment_delta0=0.001``. A file copied or renamed onto another run's path
would silently stand for that run; `mismatch` finds the parameter where the path and the
attributes differ. A path that names nothing (``tack.h5``) is not checked.
"""
import re
from pathlib import Path

#: File-name keys -> attribute names.
NAME_KEYS = {"R1": "R1", "R3": "R3", "T0": "T0", "A": "A", "tack": "tack_time", "xi": "xi",
             "sigma": "sigma", "chord": "chord"}
#: Numerics-tag keys -> attribute names; the times depend on the kind of run.
TAG_KEYS = {"m": "m", "dt": "dt", "rtol": "rtol", "atol": "atol", "dtmax": "dt_max",
            "dtmin": "dt_min", "delta": "delta", "save": "save_dt", "delta0": "delta0",
            "absorb": "absorb", "bend": "R2"}
#: Numerics-tag items that stand alone for a true setting -> attribute names.
TAG_FLAGS = {"wrinkling": "wrinkling", "bendlatch": "bend_latch"}
#: Tag settings a file written before they existed does not record: their defaults.
TAG_DEFAULTS = {"absorb": 0.0, "R2": 0.0, "wrinkling": 0, "bend_latch": 0}
TAG_TIMES = {"steady": {"steadytf": "t_f"}, "tack": {"ti": "t_i", "tf": "t_f"}}

_NUMBER = r"-?[0-9]+(?:\.[0-9]+)?(?:e[-+][0-9]+)?"
_NAME_ITEM = re.compile(rf"^([A-Za-z][A-Za-z0-9]*)=({_NUMBER})$")
_TAG_ITEM = re.compile(rf"^([a-z]+?(?:0(?==))?)=?({_NUMBER})$")
_TAG = re.compile(r"^m[0-9]+_(dt|rtol)")


def path_parameters(path, kind):
    """{attribute: value} that the path of a `kind` ('steady' or 'tack') result says."""
    p = Path(path)
    out = {}
    for item in p.stem.split("_"):
        m = _NAME_ITEM.match(item)
        if m and m.group(1) in NAME_KEYS:
            out[NAME_KEYS[m.group(1)]] = float(m.group(2))
    tag = p.parent.parent.name if p.parent.name == kind else ""
    if _TAG.match(tag):
        keys = TAG_KEYS | TAG_TIMES.get(kind, {})
        for item in tag.split("_"):
            m = _TAG_ITEM.match(item)
            if m and m.group(1) in keys:
                out[keys[m.group(1)]] = float(m.group(2))
            elif item.startswith("shed"):
                out["shedding"] = item[len("shed"):]
            elif item in TAG_FLAGS:
                out[TAG_FLAGS[item]] = 1
        out["fixed_step"] = 1 if "dt" in out else 0      # adaptive tags have rtol ... dtmin
        out.setdefault("shedding", "point")
        for key, default in TAG_DEFAULTS.items():
            out.setdefault(key, default)
    return out


def mismatch(path, attrs, kind):
    """'NAME: the path says X, the file Y' for the first parameter where the path of a
    `kind` result and its attributes differ, or None."""
    for key, said in path_parameters(path, kind).items():
        have = attrs.get(key, TAG_DEFAULTS.get(key))
        same = (have == said if isinstance(said, str)
                else have is not None and not isinstance(have, str) and float(have) == said)
        if not same:
            return f"{key}: the path says {said!r}, the file {have!r}"
    return None
