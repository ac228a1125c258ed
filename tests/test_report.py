"""snakemake --report: every reported output has a caption and a category; movies, tables
and flip-map figures are among them."""
import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
RULES = REPO / "workflow" / "rules"


def _report_calls():
    """(rule file, text of each report(...) call) of the workflow."""
    for smk in sorted(RULES.glob("*.smk")):
        text = smk.read_text()
        for m in re.finditer(r"report\(", text):
            depth, i = 0, m.end() - 1
            while True:
                depth += {"(": 1, ")": -1}.get(text[i], 0)
                if depth == 0:
                    break
                i += 1
            yield smk, text[m.start():i + 1]


def test_every_reported_output_has_a_caption_and_category():
    calls = list(_report_calls())
    assert len(calls) >= 8
    categories = set()
    for smk, call in calls:
        caption = re.search(r'caption="([^"]+)"', call)
        category = re.search(r'category="([^"]+)"', call)
        assert caption and category, f"{smk.name}: {call}"
        assert (smk.parent / caption.group(1)).resolve().is_file(), caption.group(1)
        categories.add(category.group(1))
    assert {"Figures", "Tables", "Movies", "Flip-boundary maps"} <= categories


def test_movies_are_reported():
    text = (RULES / "figures.smk").read_text()
    movie = text.split("rule movie:")[1].split("\nrule ")[0]
    assert re.search(r'report\(f"\{RES\}/movies/\{\{movie\}\}\.mp4", category="Movies"', movie)
