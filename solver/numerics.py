"""Numerical settings of a run: resolution, tolerances, shedding model, and the membrane's
bending rigidity.

`Numerics` is the one table of these settings. Each field carries its `Setting`: default,
accepted range, help text and how the run-folder name writes it. From the table alone come
the solver's flags (`solver.cli`), the config schema's `numerics` entries and the rows of
config/README.md and docs/hdf5.md (`python3 -m solver.numerics` rewrites them), the
run-folder tag (`solver.runname`), the runs-table columns (`solver.tables.runs`) and the
HDF5 attributes (`numerics_attrs`). A new setting is one field here.

The defaults are the model and resolution every preset runs (docs/model.md): R2 = 1e-4
acting from the first compressed step (`bend_latch`); `R2 = 0` is the paper's membrane.
"""
import functools
import math
import sys
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path

from .ranges import POSITIVE, Range

SHEDDING = ("point", "segment")


@dataclass(frozen=True)
class Setting:
    """How one numerics setting appears outside `Numerics`.

    public: a CLI flag and a config key (False: an internal constant of the method).
    mode: 'fixed' or 'adaptive' when the setting belongs to one kind of time step only.
    tag: its key in the run-folder name (None: not named there), written key + sep + value
    (a true switch: the key alone), left out where the value is `omit`; tag_at orders the
    items; `when` names a (setting, value) the item needs (delta0 only with segment
    shedding)."""
    name: str
    default: object
    help: str
    range: Range = None
    choices: tuple = ()
    public: bool = True
    mode: str = None
    tag: str = None
    tag_at: float = math.inf
    sep: str = ""
    omit: object = None
    when: tuple = None

    @property
    def flag(self):
        return "--" + self.name.replace("_", "-")

    @property
    def kind(self):
        """bool, int, float or str: the type of the setting's values."""
        if isinstance(self.default, bool):
            return bool
        if self.range is not None and self.range.integer:
            return int
        return str if self.choices else float

    def schema(self):
        """The setting's entry in the config schema (JSON-schema keywords)."""
        if self.kind is bool:
            out = {"type": "boolean"}
        elif self.kind is str:
            out = {"type": "string", "enum": list(self.choices)}
        else:
            out = self.range.schema()
        if self.mode != "fixed":
            out["default"] = self.default
        out["description"] = self.describe()
        return out

    def describe(self):
        """The help text with the run folder's part."""
        text = self.help
        if self.tag is not None:
            text += "; the run folder gets " + self.tag_text()
        return text

    def tag_text(self):
        """How the run folder names the setting, in words."""
        if self.kind is bool:
            return f"`_{self.tag}` when true"
        item = f"`_{self.tag}{self.sep}<value>`"
        if self.when is not None:
            item += f" with {self.when[0]} {self.when[1]}"
        if self.omit is not None:
            return f"{item} unless it is {_text(self.omit)}"
        return item


def _text(v):
    return ("true" if v else "false") if isinstance(v, bool) else f"{v:g}" if isinstance(
        v, (int, float)) else str(v)


def setting(default, help, **kw):
    """A field of `Numerics` with its `Setting` (name filled in by `settings`)."""
    return field(default=default, metadata={"setting": dict(default=default, help=help, **kw)})


@dataclass
class Numerics:
    """Resolution, time stepping, free-sheet and membrane settings of a run; the defaults are
    the presets' (docs/model.md)."""
    m: int = setting(49, "number of Chebyshev-Lobatto nodes on the membrane (docs/convergence.md)",
                     range=Range(9, 257, integer=True), tag="m", tag_at=0)
    dt: float = setting(0.01, "the constant time step of fixed_step runs (adaptive runs: "
                              "their first step)", range=Range(0, 1, lo_open=True),
                        mode="fixed", tag="dt", tag_at=1)
    delta: float = setting(0.2, "blob radius of the free vortex sheet far from the trailing edge",
                           range=Range(0, 5, lo_open=True), tag="delta", tag_at=6)
    taper: float = setting(2.0, "blob radius tapers to delta0 within about this distance of "
                                "the trailing edge (0: none)", public=False)
    delta0_ratio: float = setting(0.5, "point shedding: blob radius floor of a shed element, "
                                       "in units of its step", public=False)
    delta0: float = setting(0.001, "segment shedding: blob radius floor of every shed element, "
                                   "in half-chords, the same whatever the step "
                                   "(docs/convergence.md); point shedding uses dt/2",
                            range=Range(0, 0.1), tag="delta0", sep="=", tag_at=10,
                            when=("shedding", "segment"))
    save_dt: float = setting(0.1, "interval between saved frames; fixed steps: a multiple of dt; "
                                  "adaptive steps with dense off land on every save time, so it "
                                  "is also their largest step", range=POSITIVE, tag="save",
                             tag_at=7)
    newton_tol: float = setting(1e-10, "relative step tolerance of the Newton solve of fixed "
                                       "steps", range=POSITIVE, public=False)
    newton_maxit: int = setting(12, "most Newton iterations of a step",
                                range=Range(1, integer=True), public=False)
    place: float = setting(0.0, "point shedding: new element at z_TE + place dt shat_TE",
                           public=False)
    wake_dmin: float = setting(1.0, "no coarsening of the free sheet within this distance of "
                                    "the trailing edge", public=False)
    wake_eps: float = setting(0.05, "merge free-sheet neighbours closer than wake_eps times "
                                    "their distance to the trailing edge", range=POSITIVE,
                              public=False)
    max_halvings: int = setting(3, "fixed steps: a failed solve is retried as two half steps, "
                                   "at most this deep", range=Range(0, integer=True),
                                public=False)
    shedding: str = setting("segment", "model of the vorticity shed in the current step: "
                                       "'point' (one blob at the trailing edge) or 'segment' "
                                       "(a uniform segment behind it, less sensitive to the "
                                       "step; docs/convergence.md)",
                            choices=SHEDDING, tag="shed", omit="point", tag_at=9)
    fixed_step: bool = setting(False, "constant time steps dt instead of error-controlled "
                                      "steps (docs/convergence.md)")
    rtol: float = setting(2e-4, "relative local-error tolerance of the adaptive time step "
                                "(docs/convergence.md)", range=Range(0, 1, lo_open=True),
                          mode="adaptive", tag="rtol", tag_at=2)
    atol: float = setting(2e-5, "absolute local-error tolerance of the adaptive time step, in "
                                "half-chords", range=Range(0, 1, lo_open=True), mode="adaptive",
                          tag="atol", tag_at=3)
    dt_max: float = setting(0.3, "largest adaptive time step", range=Range(0, 1, lo_open=True),
                            mode="adaptive", tag="dtmax", tag_at=4)
    dense: bool = setting(True, "adaptive steps do not land on the save times: each saved "
                                 "frame is interpolated between the two accepted steps around "
                                 "it (docs/method.md), so that dt_max, not save_dt, is the "
                                 "largest step; the step is also kept below the time in which "
                                 "the newest free-sheet element moves delta from the trailing "
                                 "edge", mode="adaptive", tag="dense", omit=False, tag_at=4.5)
    dt_min: float = setting(1e-6, "smallest adaptive time step; a run whose error control "
                                  "needs a smaller one ends with status 'failed'",
                            range=Range(0, 1, lo_open=True), mode="adaptive", tag="dtmin",
                            tag_at=5)
    wrinkling: bool = setting(False, "no compressive tension: T = max(T0 + R3 (ds/dalpha - 1), "
                                     "0), a membrane without bending rigidity wrinkles instead "
                                     "(docs/method.md)", tag="wrinkling", omit=False, tag_at=14)
    R2: float = setting(1e-4, "bending rigidity that keeps a compressed membrane from "
                              "crumpling: internal force T shat - d_s(R2 kappa) nhat, hinged "
                              "ends (docs/method.md, docs/failures.md); 0 is the paper's "
                              "membrane (config/membrane.yaml)", range=Range(0, 1), tag="bend",
                        omit=0.0, tag_at=12)
    bend_latch: bool = setting(True, "R2 acts only from the first step in which the membrane "
                                     "is compressed (some tension < 0) on, and in no steady "
                                     "solve, so that a membrane that stays in tension is the "
                                     "paper's (docs/method.md); false: R2 acts throughout",
                               tag="bendlatch", omit=False, tag_at=13)
    absorb: float = setting(0.0, "a free-sheet element closer to the membrane than this many "
                                 "lengths of the nearest panel joins the bound sheet, its "
                                 "circulation kept (docs/method.md; 0: never)",
                            range=Range(0, 2), tag="absorb", omit=0.0, tag_at=11)

    def validate(self):
        for s in settings(type(self)):
            if s.range is not None:
                s.range.check(s.name, getattr(self, s.name))
        if self.shedding not in SHEDDING:
            raise ValueError(f"shedding must be one of {', '.join(SHEDDING)}, got {self.shedding!r}")
        if self.dt_min > self.dt_max:
            raise ValueError(f"dt_min ({self.dt_min}) must be <= dt_max ({self.dt_max})")
        if not self.fixed_step:
            return self
        if self.save_dt < self.dt * (1 - 1e-12):
            raise ValueError(f"save_dt ({self.save_dt}) must be >= dt ({self.dt})")
        n = self.save_dt / self.dt
        if not math.isfinite(n) or abs(n - round(n)) > 1e-9 * n:   # a tiny dt overflows n
            raise ValueError(f"save_dt ({self.save_dt}) must be a multiple of dt ({self.dt})")
        return self

    @property
    def model(self):
        """The membrane model in words: R2 and when it acts."""
        return model_text(self.R2, self.bend_latch, self.wrinkling)


@functools.lru_cache(maxsize=None)
def settings(cls=Numerics):
    """The `Setting` of every field of a `Numerics` class, in field order (built once per
    class: the tables read it for every result file)."""
    return tuple(Setting(name=f.name, **f.metadata["setting"]) for f in fields(cls))


SETTINGS = settings()
#: Accepted range of every ranged setting.
NUMERICS = {s.name: s.range for s in SETTINGS if s.range is not None}


def model_text(R2, bend_latch, wrinkling=False, t_bend=None):
    """'R2 = 0.0001 from the first compressed step (t = 16.3)', "R2 = 0, the paper's
    membrane", ...: the membrane model of a run, for its closing line and summary."""
    if not R2:
        text = "R2 = 0, the paper's membrane"
    elif bend_latch:
        text = f"R2 = {R2:g} from the first compressed step"
        if t_bend is not None:
            text += " (never compressed)" if math.isnan(t_bend) else f" (t = {t_bend:g})"
    else:
        text = f"R2 = {R2:g} throughout"
    return text + (", wrinkling" if wrinkling else "")


def numerics_attrs(num):
    """The settings as a flat dict (HDF5 attributes, checkpoint metadata)."""
    return dict(asdict(num))


def applies(s, values):
    """Whether setting s belongs to a run with these settings (its step mode)."""
    if s.mode is None:
        return True
    return (s.mode == "fixed") == bool(values.get("fixed_step", False))


def from_config(section, cls=Numerics):
    """The `Numerics` of a config `numerics:` section (public keys; the rest default)."""
    names = {s.name for s in settings(cls) if s.public}
    return cls(**{k: v for k, v in section.items() if k in names})


def cli_args(section, cls=Numerics):
    """The solver flags that state every public setting of a config `numerics:` section
    (defaults included, so a command says its whole model): ['--m', '49', ..., '--bend-latch']."""
    num = asdict(from_config(section, cls))
    out = []
    for s in settings(cls):
        if not s.public or not applies(s, num):
            continue
        v = num[s.name]
        if s.kind is bool:
            out.append(s.flag if v else "--no-" + s.flag[2:])
        else:
            out += [s.flag, v if s.kind is str else fmt(v)]
    return out


def fmt(x):
    """Shortest exact decimal form of a number: 100 -> '100', 1e-2 -> '0.01', -0.2 -> '-0.2'
    (round-trips through float)."""
    x = float(x)
    if x == 0.0:
        return "0"
    s = repr(x)
    return s[:-2] if s.endswith(".0") else s


# ---- generated documentation -------------------------------------------------------------
#: Files with a block generated from the table, between these lines.
BEGIN, END = "BEGIN generated numerics settings", "END generated numerics settings"


def _flow(v):
    """v as a YAML flow value that YAML 1.1 reads back as the same: JSON, with a float's
    mantissa always dotted (PyYAML reads 3e-05 as a string, 3.0e-05 as a number)."""
    import json
    if isinstance(v, dict):
        return "{" + ", ".join(f"{json.dumps(k)}: {_flow(x)}" for k, x in v.items()) + "}"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_flow(x) for x in v) + "]"
    if isinstance(v, float):
        mantissa, e, exp = repr(v).partition("e")
        return mantissa + ("" if "." in mantissa else ".0") + e + exp if e else repr(v)
    return json.dumps(v)


def schema_lines(cls=Numerics, indent=6):
    """The `numerics.properties` entries of the config schema, one line per public setting."""
    return [" " * indent + f"{s.name}: {_flow(s.schema())}" for s in settings(cls) if s.public]


def readme_rows(presets, cls=Numerics):
    """The rows of config/README.md's `numerics` table; presets: {label: numerics section}."""
    rows = ["| key | type | default | " + " / ".join(presets) + " | flag | meaning |",
            "|---|---|---|---|---|---|"]
    for s in settings(cls):
        if not s.public:
            continue
        kind = " or ".join(f"`{c}`" for c in s.choices) if s.choices else {
            bool: "boolean", int: "integer", float: "number"}[s.kind]
        default = "required with `fixed_step`" if s.mode == "fixed" else f"`{_text(s.default)}`"
        used = " / ".join(_preset_value(s, p, cls) for p in presets.values())
        flag = f"`{s.flag}`" + (f", `--no-{s.flag[2:]}`" if s.kind is bool else "")
        rows.append(f"| `{s.name}` | {kind} | {default} | {used} | {flag} | {s.describe()} |")
    return rows


def _preset_value(s, section, cls):
    values = asdict(from_config(section, cls))
    return f"`{_text(values[s.name])}`" if applies(s, values) else "—"


def hdf5_rows(cls=Numerics, first="attribute"):
    """The rows of the tables of every setting: docs/hdf5.md's attributes, docs/interfaces.md's
    runs-table columns (first: the first column's heading)."""
    rows = [f"| {first} | type | meaning |", "|---|---|---|"]
    for s in settings(cls):
        kind = {bool: "bool", int: "int", float: "float", str: "str"}[s.kind]
        rows.append(f"| `{s.name}` | {kind} | {s.help} (default {_text(s.default)}) |")
    return rows


def _presets(root):
    import yaml
    def numerics_of(name):
        return yaml.safe_load((root / "config" / name).read_text())["numerics"]
    paper = numerics_of("config.yaml")
    return {"paper": paper, "quick": paper | numerics_of("quick.yaml")}   # as --configfile


def generated_blocks(root):
    """{file: generated lines} of the files that carry a block of the table."""
    return {root / "workflow" / "schemas" / "config.schema.yaml": schema_lines(),
            root / "config" / "README.md": readme_rows(_presets(root)),
            root / "docs" / "hdf5.md": hdf5_rows(),
            root / "docs" / "interfaces.md": hdf5_rows(first="column")}


def replace_block(text, lines, path):
    """text with the lines strictly between its BEGIN and END marker lines replaced."""
    old = text.split("\n")
    try:
        b = next(i for i, line in enumerate(old) if BEGIN in line)
        e = next(i for i, line in enumerate(old) if END in line and i > b)
    except StopIteration:
        raise ValueError(f"{path}: no '{BEGIN}' ... '{END}' block") from None
    return "\n".join(old[:b + 1] + list(lines) + old[e:])


def main(argv=None):
    """python3 -m solver.numerics [--check]: rewrite (or check) the generated blocks."""
    root = Path(__file__).resolve().parents[1]
    check = "--check" in (sys.argv[1:] if argv is None else argv)
    stale = []
    for path, lines in generated_blocks(root).items():
        text = path.read_text()
        new = replace_block(text, lines, path)
        if new != text:
            stale.append(str(path.relative_to(root)))
            if not check:
                path.write_text(new)
    if check and stale:
        print(f"stale generated numerics blocks: {', '.join(stale)} "
              "(run python3 -m solver.numerics)", file=sys.stderr)
        return 1
    print(("rewrote " + ", ".join(stale)) if stale and not check else "up to date")
    return 0


if __name__ == "__main__":
    sys.exit(main())
