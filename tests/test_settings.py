"""The numerics settings are one table (`solver.numerics.Numerics`): a setting added there
alone has its CLI flag, config-schema entry, config/README.md and docs/hdf5.md rows, run-folder
tag (built and parsed), runs-table column and HDF5 attribute; the generated blocks of the
repository are the table's; the solver's defaults are the presets'."""
import argparse
from dataclasses import dataclass
from pathlib import Path

import pytest
import yaml

from solver import cli, numerics
from solver.numerics import Numerics, Range, setting, settings
from solver.runname import numerics_tag, path_parameters
from solver.tables import runs

REPO = Path(__file__).resolve().parents[1]
STEADY = {"tf": None, "bump": 0.001}
TACK = {"t_i": 5, "t_f": 500}


@dataclass
class Extended(Numerics):
    """The table with one setting more, known only to this test."""
    foo_bar: float = setting(0.25, "a setting only this test knows", range=Range(0, 1),
                             tag="foobar", omit=0.0, tag_at=20)


def test_a_setting_added_to_the_table_alone_appears_everywhere():
    table = settings(Extended)
    new = next(s for s in table if s.name == "foo_bar")
    assert new.flag == "--foo-bar" and new.kind is float

    parser = argparse.ArgumentParser()
    cli.add_numerics_flags(parser, table)
    num = cli.numerics_of(parser.parse_args(["--foo-bar", "0.5"]), table, Extended)
    assert num.foo_bar == 0.5
    assert cli.numerics_of(parser.parse_args([]), table, Extended).foo_bar == 0.25
    assert "a setting only this test knows" in parser.format_help()

    entry = yaml.safe_load("\n".join(numerics.schema_lines(Extended, indent=0)))["foo_bar"]
    assert entry["maximum"] == 1 and entry["default"] == 0.25 and "_foobar" in entry["description"]

    rows = numerics.readme_rows({"paper": {"foo_bar": 0.5}}, Extended)
    assert any(r.startswith("| `foo_bar` | number | `0.25` | `0.5` | `--foo-bar` |") for r in rows)
    assert any(r.startswith("| `foo_bar` | float |") for r in numerics.hdf5_rows(Extended))

    section = {"foo_bar": 0.5}
    tag = numerics_tag(section, STEADY, TACK, Extended)
    assert tag.endswith("_bendlatch_foobar0.5")
    assert numerics_tag({"foo_bar": 0.0}, STEADY, TACK, Extended) == numerics_tag({}, STEADY, TACK)
    path = f"results/runs/{tag}/tack/R1=1_R3=10_T0=1_A=5_tack=10_xi=0_sigma=0_chord=2.h5"
    said = path_parameters(path, "tack", Extended)
    assert said["foo_bar"] == 0.5 and said["R2"] == 1e-4 and said["m"] == 49

    args = numerics.cli_args(section, Extended)
    assert args[args.index("--foo-bar") + 1] == "0.5"
    assert "foo_bar" in runs._columns(runs.TACK_PARAMS, runs.TACK_RESULTS, cls=Extended)
    assert numerics.numerics_attrs(Extended(foo_bar=0.5))["foo_bar"] == 0.5


def test_an_added_setting_out_of_range_is_a_one_line_error_naming_its_flag():
    parser = argparse.ArgumentParser(exit_on_error=False)
    cli.add_numerics_flags(parser, settings(Extended))
    with pytest.raises(argparse.ArgumentError, match="--foo-bar must be <= 1, got 2"):
        parser.parse_args(["--foo-bar", "2"])
    with pytest.raises(ValueError, match="foo_bar must be <= 1"):
        Extended(foo_bar=2.0).validate()


def test_the_generated_blocks_are_the_tables():
    """schema, config/README.md and docs/hdf5.md carry the table as generated
    (`python3 -m solver.numerics` rewrites them)."""
    for path, lines in numerics.generated_blocks(REPO).items():
        text = path.read_text()
        assert numerics.replace_block(text, lines, path) == text, (
            f"{path.relative_to(REPO)} is stale: run python3 -m solver.numerics")
    schema = yaml.safe_load((REPO / "workflow/schemas/config.schema.yaml").read_text())
    props = schema["properties"]["numerics"]["properties"]
    assert set(props) == {s.name for s in numerics.SETTINGS if s.public}


def test_a_block_without_its_markers_is_an_error():
    with pytest.raises(ValueError, match="no 'BEGIN generated numerics settings'"):
        numerics.replace_block("no markers here", ["x"], "file.md")


@pytest.mark.parametrize("preset", ["config/config.yaml", "config/quick.yaml"])
def test_the_solver_defaults_are_the_presets_model(preset):
    """R2 and the latch of every preset are the solver's own defaults: a run by hand is the
    pipeline's model."""
    section = yaml.safe_load((REPO / "config/config.yaml").read_text())["numerics"]
    section |= yaml.safe_load((REPO / preset).read_text())["numerics"]   # as --configfile
    d = Numerics()
    assert (section["R2"], section["bend_latch"], section.get("wrinkling", False)) == (
        d.R2, d.bend_latch, d.wrinkling)


def test_the_paper_preset_states_only_the_solver_defaults_of_its_resolution():
    """The paper preset's numerics are the solver's defaults, key by key."""
    section = yaml.safe_load((REPO / "config/config.yaml").read_text())["numerics"]
    d = Numerics()
    differ = {k: (v, getattr(d, k)) for k, v in section.items() if getattr(d, k) != v}
    assert not differ, differ


def test_cli_args_state_every_public_setting_of_the_step_mode():
    adaptive = numerics.cli_args({})
    fixed = numerics.cli_args({"fixed_step": True, "dt": 0.05})
    assert "--rtol" in adaptive and "--dt" not in adaptive and "--no-fixed-step" in adaptive
    assert "--dt" in fixed and "--rtol" not in fixed and "--fixed-step" in fixed
    assert "--bend-latch" in adaptive and adaptive[adaptive.index("--R2") + 1] == "0.0001"
    paper = numerics.cli_args({"R2": 0.0, "bend_latch": False})
    assert paper[paper.index("--R2") + 1] == "0" and "--no-bend-latch" in paper
    parsed = cli.build_parser().parse_args(
        ["tack", "--initial", "s.h5", "--R1", "1", "--tack-time", "10", "-o", "a.h5", *paper])
    assert cli.numerics_of(parsed) == Numerics(R2=0.0, bend_latch=False)


def test_the_model_in_words():
    assert Numerics().model == "R2 = 0.0001 from the first compressed step"
    assert Numerics(R2=0.0).model == "R2 = 0, the paper's membrane"
    assert Numerics(bend_latch=False).model == "R2 = 0.0001 throughout"
    assert numerics.model_text(1e-4, True, t_bend=16.25) == (
        "R2 = 0.0001 from the first compressed step (t = 16.25)")
    assert numerics.model_text(1e-4, True, t_bend=float("nan")).endswith("(never compressed)")


@pytest.mark.slow
def test_a_run_by_hand_at_the_solver_defaults_is_the_pipelines_bitwise(tmp_path):
    """A steady shape and a tack run with no numerics flags are, to the last bit, those run
    with the flags the workflow passes for the paper preset (`cli_args`); only the command
    line differs."""
    from conftest import run_cli
    from solver import io as sio

    preset = numerics.cli_args(
        yaml.safe_load((REPO / "config/config.yaml").read_text())["numerics"])
    shape = ["--R3", "10", "--T0", "0.1", "--A", "10", "--tf", "3", "--quiet"]
    tack = ["--R1", "10", "--tack-time", "10", "--xi", "-0.2", "--ti", "1", "--tf", "14",
            "--quiet"]
    out = {}
    for name, flags in (("hand", []), ("pipeline", preset)):
        steady = tmp_path / f"{name}_steady.h5"
        out[name] = tmp_path / f"{name}_tack.h5"
        for argv in (["steady", *shape, *flags, "-o", steady],
                     ["tack", "--initial", steady, *tack, *flags, "-o", out[name]]):
            rc, _, err = run_cli(argv)
            assert rc == 0, err
        assert sio.differences(tmp_path / "hand_steady.h5" if name == "pipeline" else steady,
                               steady, ignore=sio.RUN_ATTRS) == []
    assert sio.differences(out["hand"], out["pipeline"], ignore=sio.RUN_ATTRS) == []
    assert sio.read_attrs(out["hand"])["R2"] == 1e-4
