# Quick preset: the same DAG as the paper preset (every rule, every figure, table and movie
# target) with few, short, coarse runs:  snakemake -j2 all --configfile config/quick.yaml
# Every list here replaces the paper preset's list (Snakemake merges dicts, replaces lists).
# Figures draw only the first run of each panel (max_runs_per_panel: 1). Physics at this
# resolution is NOT converged: use it to check the pipeline, not to read off results.
preset: quick
results_dir: results_quick

numerics:
  m: 17
  fixed_step: true   # coarse constant steps: the quick check of the pipeline
  dt: 0.02
  delta: 0.2
  save_dt: 0.5

steady:
  R1: 0.1
  tf: 30
  bump: 1.0e-3
  sets:
    - name: quick
      R3: [10]
      T0: [0.1]
      A: [0, 5]

tack:
  t_i: 5
  t_f: 160    # > t_i + 80 (figure runs with tack_time 80) and >= 150 (runs usable for Table I, fig. 8)

sweeps:
  - name: quick
    R1: [1]
    R3: [10]
    T0: [0.1]
    A: [5]
    tack_time: [10]
    xi: [0, 0.2]

overshoot:
  - name: quick
    R1: [1]
    R3: [10]
    T0: [0.1]
    A: [5]
    tack_time: [10]
    xi: [0]
    sigma: [0.4]

slack:
  - name: quick
    R1: [1]
    R3: [10]
    T0: [0.1]
    A: [5]
    tack_time: [10]
    xi: [0]
    chord: [1.9]

# A small flip-boundary map (2 boundary points, coarse tol): snakemake -j2 flipmap --configfile config/quick.yaml
flipmap:
  - name: quick
    vary: A
    range: [5, 25]
    scan: 6
    tol: 2.5
    t_f: 160
    R1: [1]
    R3: [10]
    T0: [0.1, 1]
    tack_time: [10]
    xi: [0]

figures:
  spec: config/figures.yaml
  max_runs_per_panel: 1
  max_movies: 1

threads: 1
bundle: 6          # its 4 set runs share one initial shape: one job

resources:
  steady: {runtime: 10, mem_mb: 1000}
  tack: {runtime: 30, mem_mb: 1000}
  flipmap: {runtime: 30, mem_mb: 1000}
