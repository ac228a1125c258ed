"""The README and docs say true things: commands, equation numbers, generated tables."""
import importlib.util
import re
import shlex
from pathlib import Path

import pytest

from solver.cli import build_parser

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()
TEXT_DIRS = ("solver", "figures", "workflow", "config", "tests", "benchmarks", "docs")


def _machine_module():
    spec = importlib.util.spec_from_file_location("_machine", ROOT / "benchmarks" / "_machine.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _project_text():
    for d in TEXT_DIRS:
        for p in sorted((ROOT / d).rglob("*")):
            if p.is_file() and p.suffix in {".py", ".md", ".yaml", ".smk", ".rst", ".txt"}:
                yield p, p.read_text()
    yield ROOT / "README.md", README
    yield ROOT / "Snakefile", (ROOT / "Snakefile").read_text()


def _commands(prefix):
    """Argument lists of the README lines that run `python3 -m <prefix>`."""
    for line in README.splitlines():
        for cmd in re.findall(r"python3 -m " + prefix + r" [^`#\n]*", line):
            yield shlex.split(cmd)[3:]


def test_readme_is_short_and_its_test_command_is_what_ci_runs():
    assert len(README.splitlines()) <= 170
    ci = (ROOT / ".ci" / "run").read_text().strip().splitlines()[-1]
    assert ci == "python3 -m pytest -q"
    assert "```bash\npython3 -m pytest -q\n```" in README
    assert (ROOT / "LICENSE").is_file() and "(LICENSE)" in README


def test_readme_solver_commands_parse():
    cmds = [c for c in _commands("solver") if c and c[-1] != "--help"]
    assert {c[0] for c in cmds} >= {"steady", "tack", "summary"}
    parser = build_parser()
    for argv in cmds:
        parser.parse_args(argv)  # an unknown flag exits with status 2


def test_readme_snakemake_targets_exist():
    rules = set()
    for f in [ROOT / "Snakefile", *(ROOT / "workflow" / "rules").glob("*.smk")]:
        rules |= set(re.findall(r"^rule (\w+):", f.read_text(), re.M))
    rules |= {f"fig{i:02d}" for i in range(1, 19)}  # one rule per figure, made in a loop
    targets = set()
    for argv in _commands("snakemake"):
        value = False
        for w in argv:
            if not value and re.fullmatch(r"\w+", w):
                targets.add(w)
            value = w in ("--configfile", "--profile", "--report", "--set-resources")
    for rules_named in re.findall(r"--forcerun ([\w ]+)`", README):
        targets |= set(rules_named.split())
    targets |= set(re.findall(r"\| `(\w+)`", README.split("## Targets and outputs")[1].split("##")[0]))
    assert {"all", "sweep", "steady_run"} <= targets
    assert targets - rules == set()
    for argv in _commands("snakemake"):
        for flag in ("--configfile", "--profile"):
            if flag in argv:
                path = argv[argv.index(flag) + 1]
                assert path == "my.yaml" or (ROOT / path).exists(), path


def test_equation_citations_agree_with_the_mapping_table():
    """Every "eq. (N), eq:label" in the project names the label that method.md maps N to."""
    table = (ROOT / "docs" / "method.md").read_text().split("## Equation numbers")[1]
    table = table.split("\n## ")[0]
    number_of = {}
    for row in re.findall(r"^\| (\([^|]*) \| ([^|]*) \|", table, re.M):
        numbers = re.findall(r"\(([A-C]?)(\d+)\)", row[0])
        labels = [s.strip() for s in row[1].split(",")]
        if "-" in row[0] and len(numbers) == 2:  # a range (a)-(b)
            (p, a), (_, b) = numbers
            numbers = [(p, str(k)) for k in range(int(a), int(b) + 1)]
        assert len(numbers) == len(labels), row
        for (p, n), lab in zip(numbers, labels):
            if lab.startswith("eq:"):
                number_of[lab] = f"{p}{n}"
    assert number_of["eq:ydist"] == "15" and number_of["eq:FLES"] == "C4"
    cited = 0
    for path, text in _project_text():
        for n, lab in re.findall(r"eqs?\. \(([A-C]?\d+)\),? (eq:\w+)", text):
            cited += 1
            assert number_of.get(lab) == n, f"{path.relative_to(ROOT)}: eq. ({n}) cited as {lab}"
    assert cited > 10


def test_generated_doc_blocks_have_a_writer():
    """Each <!-- BEGIN name --> block in docs/ is written by a benchmark script."""
    for doc in (ROOT / "docs").glob("*.md"):
        text = doc.read_text()
        names = re.findall(r"^<!-- BEGIN (\w+) -->$", text, re.M)
        assert names == re.findall(r"^<!-- END (\w+) -->$", text, re.M), doc.name
        for name in names:  # bench_step: bench_step.py; pipeline_quick_flipmap: pipeline.py
            parts = name.split("_")
            scripts = [ROOT / "benchmarks" / f"{'_'.join(parts[:k])}.py" for k in range(len(parts), 0, -1)]
            script = next((s for s in scripts if s.exists()), None)
            assert script is not None, f"{doc.name}: no benchmark script writes block {name}"
            assert "write_block(" in script.read_text(), name


def test_write_block_replaces_only_its_block(tmp_path):
    m = _machine_module()
    doc = tmp_path / "d.md"
    doc.write_text("a\n<!-- BEGIN x -->\nold\n<!-- END x -->\n<!-- BEGIN y -->\nkeep\n<!-- END y -->\n")
    m.write_block(doc, "x", "new 1\nnew 2\n")
    assert doc.read_text() == ("a\n<!-- BEGIN x -->\nnew 1\nnew 2\n<!-- END x -->\n"
                               "<!-- BEGIN y -->\nkeep\n<!-- END y -->\n")
    with pytest.raises(SystemExit, match="no block"):
        m.write_block(doc, "z", "text")
    assert "cores" in m.machine() and "numba" in m.machine()


# --- headline numbers: docs/numbers.md (benchmarks/headline.py) and every quote of it --------

NUMBERS = ROOT / "docs" / "numbers.md"
QUOTE = re.compile(r"\[([^\]]+)\]\(((?:\.\./)?(?:docs/)?numbers\.md)#([\w-]+)\)")
QUOTING = [ROOT / "README.md", ROOT / "config" / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def _number_rows(text):
    """anchor -> value of each row of a numbers.md text."""
    rows = {}
    for line in text.splitlines():
        m = re.match(r'\| <a id="([\w-]+)"></a>`[\w-]+` \| [^|]* \| ([^|]+) \|', line)
        if m:
            assert m.group(1) not in rows, f"anchor {m.group(1)} twice"
            rows[m.group(1)] = m.group(2).strip()
    return rows


def _quote_errors(text, rows):
    """Quotes of numbers.md in `text` whose anchor is not a row or whose text lacks its value."""
    errors = []
    for shown, _, anchor in QUOTE.findall(text):
        if anchor not in rows:
            errors.append(f"#{anchor}: no such row")
        elif rows[anchor] not in " ".join(shown.split()):
            errors.append(f"[{shown}](#{anchor}): the row says {rows[anchor]!r}")
    return errors


def test_quoted_numbers_agree_with_numbers_md():
    rows = _number_rows(NUMBERS.read_text())
    assert len(rows) >= 15
    quoted = set()
    for path in QUOTING:
        text = path.read_text()
        assert _quote_errors(text, rows) == [], path.relative_to(ROOT)
        quoted |= {a for _, _, a in QUOTE.findall(text)}
        # a link into numbers.md that the pattern does not read would escape the check
        assert text.count("numbers.md#") == len(QUOTE.findall(text)), path.relative_to(ROOT)
    assert {"paper-build", "sweep-failed", "paper-check", "sample-median"} <= quoted
    assert len(quoted) >= 10


def test_a_wrong_quote_is_caught():
    rows = _number_rows('| <a id="x"></a>`x` | a number | 945 s | a build |\n')
    assert rows == {"x": "945 s"}
    assert _quote_errors("took [945 s](docs/numbers.md#x)", rows) == []
    assert _quote_errors("took [946 s](docs/numbers.md#x)", rows) != []
    assert _quote_errors("took [945 s](numbers.md#y)", rows) != []


def test_numbers_md_is_written_by_headline():
    spec = importlib.util.spec_from_file_location("_headline", ROOT / "benchmarks" / "headline.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    text = mod.render([("a-b", "what", "1.5 s", "src")], ["none"], ["RESULTS"])
    assert _number_rows(text) == {"a-b": "1.5 s"}
    assert NUMBERS.read_text().startswith(text.split("Command:")[0])
    assert mod.minsec(945) == "15 min 45 s"
    assert mod.spread([2.001, 1.999]) == "2.00" and mod.spread([1.76, 2.01]) == "1.76-2.01"
    ref = dict(R2=1e-4, bend_latch=True, rtol=3e-4)
    assert mod.same_model(dict(R2=1e-4, bend_latch=True, rtol=3e-4), ref)
    assert not mod.same_model(dict(R2=1e-4, bend_latch=False, rtol=3e-4), ref)
    dense = dict(ref, dense=True)       # a benchmark that states dense must match it
    assert mod.same_model(dict(ref, dense=True, fixed_step=False), dense)
    assert not mod.same_model(dict(ref, dense=False), dense)
    assert mod.same_model(ref, dense)   # one that does not state it (older files)


def test_interfaces_cli_usage_is_true():
    """Every flag of the CLI usage in docs/interfaces.md is a flag of its subcommand, and
    `--dt` appears only with `--fixed-step` (without it, the call exits 2)."""
    text = (ROOT / "docs" / "interfaces.md").read_text().split("## Solver CLI")[1].split("\n## ")[0]
    parser = build_parser()
    sub = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
    flags = {name: {o for a in p._actions for o in a.option_strings}
             for name, p in sub.choices.items()}
    numerics = re.search(r"NUMERICS, each optional.*?exit 2\)", text, re.S).group(0)
    lines = re.findall(r"^python -m solver (\w+) (.*)$", text, re.M)
    assert {c for c, _ in lines} >= {"steady", "tack", "summary", "batch"}
    for cmd, rest in lines:
        if cmd in ("steady", "tack"):
            rest = rest.replace("[NUMERICS]", numerics)
            used = set(re.findall(r"(?<![\w-])--[a-zA-Z][\w-]*", rest))
            assert used and used <= flags[cmd], (cmd, used - flags[cmd])
            for group in re.findall(r"\[([^\]]*)\]", rest):
                if re.search(r"--dt\b(?!-)", group):
                    assert "--fixed-step" in group, group
    assert "--fixed-step --dt DT" in numerics


def _slug(heading):
    """GitHub's anchor of a markdown heading."""
    s = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return s.replace(" ", "-")


def test_links_between_pages_land_on_a_heading():
    """Every `page.md#anchor` link of the README and docs names a heading (or an `<a id>`) of
    that page, so that moving sections between pages cannot leave a link dangling."""
    anchors = {}
    for page in [ROOT / "README.md", ROOT / "config" / "README.md", *(ROOT / "docs").glob("*.md")]:
        text = page.read_text()
        seen, names = {}, set(re.findall(r'<a id="([\w-]+)"></a>', text))
        for h in re.findall(r"^#+ (.*)$", re.sub(r"```.*?```", "", text, flags=re.S), re.M):
            base = _slug(h)
            n = seen.get(base, 0)
            names.add(base if n == 0 else f"{base}-{n}")
            seen[base] = n + 1
        anchors[page.resolve()] = names
    bad = []
    for page in anchors:
        for target, anchor in re.findall(r"\]\(([^)#\s]*)#([^)\s]+)\)", page.read_text()):
            dest = (page.parent / target).resolve() if target else page
            if dest in anchors and anchor not in anchors[dest]:
                bad.append(f"{page.relative_to(ROOT)}: {target}#{anchor}")
    assert bad == []


def test_only_the_history_page_is_dated():
    """Product pages describe the default in force: dates and "former/previous default" belong
    to docs/history.md alone."""
    stale = re.compile(r"\b20\d\d-\d\d-\d\d\b|\b(former|previous|old) (default|build|tolerance)s?\b",
                       re.I)
    found = [f"{p.relative_to(ROOT)}: {m.group(0)}" for p in QUOTING if p.name != "history.md"
             for m in stale.finditer(p.read_text())]
    assert found == []
    assert stale.search((ROOT / "docs" / "history.md").read_text())
