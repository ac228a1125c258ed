"""What a result file's path says about its run, checked against what the file says.

The workflow names a result by its parameters (workflow/lib/runspec.py) and its numerics
(`numerics_tag`, built here from the settings table `solver.numerics.Numerics`):
``<numerics tag>/tack/R1=1_R3=10_T0=0.01_A=5_tack=10_xi=0_sigma=0_chord=2.h5``, with a tag
like ``m49_rtol3e-05_atol3e-06_dtmax0.1_dtmin1e-06_delta0.2_save0.1_steadytf40_bump0.001
_ti5_tf500_shedsegment_delta0=0.001``. A file copied or renamed onto another run's path
would silently stand for that run; `mismatch` finds the parameter where the path and the
attributes differ. A path that names nothing (``tack.h5``) is not checked.
"""
import re
from dataclasses import asdict
from pathlib import Path

from .numerics import Numerics, applies, fmt, from_config, settings

#: File-name keys -> attribute names.
NAME_KEYS = {"R1": "R1", "R3": "R3", "T0": "T0", "A": "A", "tack": "tack_time", "xi": "xi",
             "sigma": "sigma", "chord": "chord"}
#: The run times' items: where they sit among the numerics items (`Setting.tag_at`), and
#: their keys -> attribute names by kind of run.
TIMES_AT = 8
TAG_TIMES = {"steady": {"steadytf": "t_f"}, "tack": {"ti": "t_i", "tf": "t_f"}}

_NUMBER = r"-?[0-9]+(?:\.[0-9]+)?(?:e[-+][0-9]+)?"
_NAME_ITEM = re.compile(rf"^([A-Za-z][A-Za-z0-9]*)=({_NUMBER})$")
_TAG_ITEM = re.compile(rf"^([a-z]+?(?:0(?==))?)=?({_NUMBER})$")
_TAG = re.compile(r"^m[0-9]+_(dt|rtol)")


def _tag_item(s, v):
    if s.kind is bool:
        return s.tag
    if s.kind is str:
        return s.tag + v
    return s.tag + s.sep + (str(int(v)) if s.kind is int else fmt(v))


def numerics_tag(numerics, steady, tack, cls=Numerics):
    """Folder name that fixes everything a run depends on besides its parameters: the
    tagged settings of a config `numerics:` section (`Setting.tag`) in `tag_at` order, and
    the run times (steady t_f, bump, the tack's t_i and t_f) at TIMES_AT."""
    values = asdict(from_config(numerics, cls))
    tf_steady = "default" if steady.get("tf") is None else fmt(steady["tf"])
    items = [(TIMES_AT, f"steadytf{tf_steady}_bump{fmt(steady['bump'])}"
                        f"_ti{fmt(tack['t_i'])}_tf{fmt(tack['t_f'])}")]
    for s in settings(cls):
        v = values[s.name]
        if (s.tag is None or not s.public or not applies(s, values) or v == s.omit
                or (s.when is not None and values[s.when[0]] != s.when[1])):
            continue
        items.append((s.tag_at, _tag_item(s, v)))
    return "_".join(item for _, item in sorted(items, key=lambda it: it[0]))


def implied(cls=Numerics):
    """{attribute: value} a tag implies by leaving an item out (`Setting.omit`); also what a
    file written before a setting existed stands for."""
    return {s.name: s.omit for s in settings(cls) if s.tag is not None and s.omit is not None}


def path_parameters(path, kind, cls=Numerics):
    """{attribute: value} that the path of a `kind` ('steady' or 'tack') result says."""
    p = Path(path)
    out = {}
    for item in p.stem.split("_"):
        m = _NAME_ITEM.match(item)
        if m and m.group(1) in NAME_KEYS:
            out[NAME_KEYS[m.group(1)]] = float(m.group(2))
    tag = p.parent.parent.name if p.parent.name == kind else ""
    if _TAG.match(tag):
        tagged = [s for s in settings(cls) if s.tag is not None]
        numbers = {s.tag: s.name for s in tagged if s.kind in (int, float)}
        numbers |= TAG_TIMES.get(kind, {})
        switches = {s.tag: s.name for s in tagged if s.kind is bool}
        choices = [s for s in tagged if s.kind is str]
        for item in tag.split("_"):
            m = _TAG_ITEM.match(item)
            if m and m.group(1) in numbers:
                out[numbers[m.group(1)]] = float(m.group(2))
            elif item in switches:
                out[switches[item]] = 1
            else:
                for s in choices:
                    if item.startswith(s.tag) and item[len(s.tag):] in s.choices:
                        out[s.name] = item[len(s.tag):]
        out["fixed_step"] = 1 if "dt" in out else 0      # adaptive tags have rtol ... dtmin
        of = {s.name: s for s in settings(cls)}
        for key, value in implied(cls).items():
            if applies(of[key], out):       # a fixed-step tag says nothing of `dense`
                out.setdefault(key, value)
    return out


def mismatch(path, attrs, kind):
    """'NAME: the path says X, the file Y' for the first parameter where the path of a
    `kind` result and its attributes differ, or None."""
    absent = implied()
    for key, said in path_parameters(path, kind).items():
        have = attrs.get(key, absent.get(key))
        same = (have == said if isinstance(said, str)
                else have is not None and not isinstance(have, str) and float(have) == said)
        if not same:
            return f"{key}: the path says {said!r}, the file {have!r}"
    return None
