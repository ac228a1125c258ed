"""One table of parameter ranges (solver.ranges): the CLI, Numerics.validate and the config
schema accept exactly the values it accepts (the schema's run grids may accept fewer)."""
import argparse
import copy
import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

from solver import cli
from solver.numerics import NUMERICS, SETTINGS
from solver.ranges import PARAMETERS, Range
from solver.numerics import SHEDDING, Numerics

REPO = Path(__file__).resolve().parents[1]
SCHEMA_PATH = REPO / "workflow" / "schemas" / "config.schema.yaml"
SCHEMA = yaml.safe_load(SCHEMA_PATH.read_text())
CONFIG = yaml.safe_load((REPO / "config" / "config.yaml").read_text())

#: Every number flag of the CLI and its key in the table.
FLAGS = {"--m": "m", "--dt": "dt", "--delta": "delta", "--delta0": "delta0", "--save-dt": "save_dt",
         "--checkpoint-every": "checkpoint_every", "--R1": "R1", "--R3": "R3", "--T0": "T0",
         "--A": "A", "--bump": "bump", "--tf": "t_f", "--tack-time": "tack_time",
         "--xi": "xi", "--sigma": "sigma", "--chord": "chord", "--ti": "t_i",
         "--rtol": "rtol", "--atol": "atol", "--dt-max": "dt_max", "--dt-min": "dt_min",
         "--absorb": "absorb", "--R2": "R2", "--wake-save-dt": "wake_save_dt"}


def _probes(rng, extra=()):
    """Values at, just inside and just outside each bound of `rng`, and a few far away."""
    out = {-1e6, -1.0, 0.0, 0.5, 1.0, 1e6, *extra}
    for b in (rng.lo, rng.hi, *extra):
        if b is None:
            continue
        out.update({b - 1, b, b + 1} if rng.integer else
                   {math.nextafter(b, -math.inf), b, math.nextafter(b, math.inf)})
    return sorted(out)


@pytest.mark.parametrize("rng, value, ok", [
    (Range(0, 1, lo_open=True), 0.0, False), (Range(0, 1, lo_open=True), 5e-324, True),
    (Range(0, 1, lo_open=True), 1.0, True), (Range(0, 1, lo_open=True), 1.0000000000000002, False),
    (Range(9, 257, integer=True), 8, False), (Range(9, 257, integer=True), 9, True),
    (Range(9, 257, integer=True), 257, True), (Range(9, 257, integer=True), 258, False),
    (Range(9, 257, integer=True), 13.5, False), (Range(9, 257, integer=True), 13.0, True),
    (Range(-0.43, 0.43, True, True), -0.43, False), (Range(-0.43, 0.43, True, True), 0.4299, True),
    (Range(0), -0.0, True), (Range(0), -1e-300, False), (Range(0), math.nan, False),
    (Range(0), math.inf, False), (Range(0), "1", False), (Range(0), True, False),
    (Range(0), None, False), (Range(9, 257, integer=True), np.int64(13), True),
    (Range(0, 1), np.float32(0.5), True),
])
def test_range_semantics(rng, value, ok):
    assert rng.contains(value) is ok
    if not ok:
        with pytest.raises(ValueError, match=r"^v must be "):
            rng.check("v", value)


def test_schema_keywords_of_a_range():
    assert Range(9, 257, integer=True).schema() == {"type": "integer", "minimum": 9,
                                                    "maximum": 257}
    assert Range(0, 1, lo_open=True).schema() == {"type": "number", "exclusiveMinimum": 0,
                                                  "maximum": 1}


def test_every_numerics_key_is_a_numerics_field():
    assert set(NUMERICS) <= {f.name for f in dataclasses.fields(Numerics)}
    assert not set(NUMERICS) & set(PARAMETERS)


# ---------------------------------------------------------------- config schema

def _valid(config):
    try:
        validate(copy.deepcopy(config), str(SCHEMA_PATH))
    except WorkflowError:
        return False
    return True


def test_the_paper_preset_validates():
    assert _valid(CONFIG)


def test_schema_numerics_bounds_are_the_table():
    props = SCHEMA["properties"]["numerics"]["properties"]
    assert props.pop("shedding")["enum"] == list(SHEDDING)
    for name in SWITCHES:
        assert props.pop(name)["type"] == "boolean"
    assert set(props) <= set(NUMERICS)
    for key, spec in props.items():
        bounds = {k: v for k, v in spec.items() if k not in ("description", "default")}
        assert bounds == NUMERICS[key].schema(), key


#: The numerics switches (true / false settings of the table).
SWITCHES = {s.name for s in SETTINGS if s.kind is bool}


@pytest.mark.parametrize("key", sorted(SCHEMA["properties"]["numerics"]["properties"].keys()
                                       - {"shedding"} - SWITCHES))
def test_config_accepts_exactly_the_numerics_range(key):
    rng = NUMERICS[key]
    for v in _probes(rng):
        v = int(v) if rng.integer else v
        cfg = copy.deepcopy(CONFIG)
        cfg["numerics"][key] = v
        assert _valid(cfg) is rng.contains(v), (key, v)


def test_config_with_m_300_is_rejected_as_the_cli_rejects_it():
    cfg = copy.deepcopy(CONFIG)
    cfg["numerics"]["m"] = 300
    assert not _valid(cfg)
    cfg["numerics"]["m"] = 257
    assert _valid(cfg)
    with pytest.raises(argparse.ArgumentTypeError):
        _flag_type("--m")("300")
    assert _flag_type("--m")("257") == 257


def _schema_bounds(node):
    """Every number bound written in a schema node (after following $ref)."""
    if isinstance(node, dict):
        if "$ref" in node:
            node = SCHEMA["$defs"][node["$ref"].rsplit("/", 1)[1]]
        out = [v for k, v in node.items()
               if k in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum")]
        for v in node.values():
            out += _schema_bounds(v)
        return out
    if isinstance(node, list):
        return [b for v in node for b in _schema_bounds(v)]
    return []


def _set_grid(cfg, section, key, v):
    grid = cfg["steady"]["sets"][0] if section == "steady.sets" else cfg[section][0]
    grid[key] = [v]


def _set_scalar(cfg, section, key, v):
    cfg[section][key] = v


#: Where the config holds each physical parameter: (setter, section, config key, table key).
CONFIG_PARAMETERS = (
    [(_set_grid, "sweeps", k, k) for k in ("R1", "R3", "T0", "A", "tack_time", "xi", "sigma",
                                           "chord")]
    + [(_set_grid, "steady.sets", k, k) for k in ("R3", "T0", "A")]
    + [(_set_scalar, "steady", "R1", "R1"), (_set_scalar, "steady", "bump", "bump"),
       (_set_scalar, "steady", "tf", "t_f"), (_set_scalar, "tack", "t_i", "t_i"),
       (_set_scalar, "tack", "t_f", "t_f")])


@pytest.mark.parametrize("setter, section, key, table_key", CONFIG_PARAMETERS,
                         ids=[f"{c[1]}.{c[2]}" for c in CONFIG_PARAMETERS])
def test_config_never_accepts_what_the_cli_rejects(setter, section, key, table_key):
    rng = PARAMETERS[table_key]
    schema_node = (SCHEMA["$defs"]["tack_grid" if section == "sweeps" else "steady_grid"]
                   if section != "steady" and section != "tack"
                   else SCHEMA["properties"][section])["properties"][key]
    accepted = 0
    for v in _probes(rng, _schema_bounds(schema_node)):
        cfg = copy.deepcopy(CONFIG)
        setter(cfg, section, key, v)
        if _valid(cfg):
            accepted += 1
            assert rng.contains(v), (section, key, v)
    assert accepted          # the probes reach inside the schema's range


# ------------------------------------------------------------------------- CLI

def _number_flags():
    """{flag: argparse type} of every option of every subcommand with a type."""
    out = {}
    for action in cli.build_parser()._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                for a in sub._actions:
                    if a.type is not None:
                        out.setdefault(a.option_strings[-1], a.type)
    return out


def _flag_type(flag):
    return _number_flags()[flag]


def test_every_number_flag_is_checked_against_the_table():
    assert set(_number_flags()) == set(FLAGS)


@pytest.mark.parametrize("flag", sorted(FLAGS))
def test_cli_accepts_exactly_the_table_range(flag):
    key = FLAGS[flag]
    rng = (NUMERICS | PARAMETERS)[key]
    conv = _flag_type(flag)
    for v in _probes(rng):
        v = int(v) if rng.integer else v
        text = repr(v)
        if rng.contains(v):
            assert conv(text) == v, (flag, text)
        else:
            with pytest.raises(argparse.ArgumentTypeError, match=f"^{flag} must be "):
                conv(text)


# ------------------------------------------------------------------- Numerics

@pytest.mark.parametrize("key", sorted(NUMERICS))
def test_numerics_validate_rejects_exactly_outside_the_table(key):
    rng = NUMERICS[key]
    for v in _probes(rng):
        v = int(v) if rng.integer else v
        try:
            Numerics(**{key: v}).validate()
            message = ""
        except ValueError as exc:
            message = str(exc)
        # in range: at most a cross-field complaint (save_dt against dt), never this one
        assert message.startswith(f"{key} must be ") is (not rng.contains(v)), (key, v, message)


# ----------------------------------------------------------------- kinematics

KINEMATICS = {"A": ("Ramp", "Tack"), "eta": ("Ramp",), "tack_time": ("Tack",), "xi": ("Tack",),
              "sigma": ("Tack",), "t_i": ("Tack",), "chord": ("Tack",)}


@pytest.mark.parametrize("key", sorted(KINEMATICS))
def test_kinematics_reject_exactly_outside_the_table(key):
    from solver.kinematics import Ramp, Tack

    rng = PARAMETERS[key]
    make = {"Ramp": lambda **kw: Ramp(**({"A": 5.0} | kw)),
            "Tack": lambda **kw: Tack(**({"A": 5.0, "tack_time": 10.0} | kw))}
    for cls in KINEMATICS[key]:
        for v in _probes(rng):
            try:
                make[cls](**{key: v})
                message = ""
            except (ValueError, ArithmeticError) as exc:
                message = str(exc)
            # in range: at most the spline's own complaint (|xi| near 0.43), never this one
            assert message.startswith(f"{key} must be ") is (not rng.contains(v)), (cls, v, message)


def test_help_texts_state_the_table():
    assert PARAMETERS["R3"].text("R3") == "R3 >= 0"
    assert PARAMETERS["R1"].text("R1") == "R1 > 0"
    assert PARAMETERS["A"].text("A") == "0 <= A < 90"
    assert PARAMETERS["xi"].text("xi") == "|xi| < 0.43"
    assert PARAMETERS["chord"].text("chord") == "0.1 <= chord <= 2"
    assert Range(hi=1).text("v") == "v <= 1"
    helps = {a.dest: a.help for a in cli.build_parser()._subparsers._group_actions[0]
             .choices["tack"]._actions}
    # the help names the flag: --tf is t_f
    assert "0.1 <= --chord <= 2" in helps["chord"] and "0 < --tf <= 100000" in helps["tf"]
