"""The tables layer, between the result files and the figures.

Each table is computed here from the layer below it and written once (atomically,
`solver.files.atomic_path`); figures and reports read the written tables and only draw:

* `runs`: runs.csv (one row per tack run) and steady.csv (one row per steady run), from
  the result files through `solver.diagnostics.summarize`;
* `groups`: the groups A-J of the sweep runs (fig. 8 and Table I);
* `table1`: Table I (csv, md, tex) from runs.csv, beside the paper's values;
* `paper_check`: paper_check.md, every quantitative statement of the paper against the
  tables above;
* `frame`: reading a written table back.

The row tables' API is importable from the package itself (`solver.tables.write_runs_table`).
"""
from .runs import (RUNS_COLUMNS, SET_KINDS, STEADY_COLUMNS, STEADY_PARAMS, STEADY_RESULTS,
                   TACK_PARAMS, TACK_RESULTS, build_runs_table, build_steady_table, row,
                   summarize_file, write_runs_table, write_steady_table)

__all__ = ["RUNS_COLUMNS", "SET_KINDS", "STEADY_COLUMNS", "STEADY_PARAMS", "STEADY_RESULTS",
           "TACK_PARAMS", "TACK_RESULTS", "build_runs_table", "build_steady_table", "row",
           "summarize_file", "write_runs_table", "write_steady_table"]
