# Tiny preset for the end-to-end test (tests/test_workflow_e2e.py): one steady shape,
# two tack runs, one overshoot and one slack run, at a resolution that only checks plumbing.
preset: tiny
results_dir: results_tiny

numerics:
  m: 13
  fixed_step: true
  dt: 0.05
  delta: 0.2
  save_dt: 0.5

steady:
  R1: 0.1
  tf: 10
  bump: 1.0e-3
  sets:
    - name: tiny
      R3: [10]
      T0: [0.1]
      A: [5]

tack:
  t_i: 2
  t_f: 12

sweeps:
  - name: tiny
    R1: [1]
    R3: [10]
    T0: [0.1]
    A: [5]
    tack_time: [5]
    xi: [0, 0.2]

overshoot:
  - name: tiny
    R1: [1]
    R3: [10]
    T0: [0.1]
    A: [5]
    tack_time: [5]
    xi: [0]
    sigma: [0.4]

slack:
  - name: tiny
    R1: [1]
    R3: [10]
    T0: [0.1]
    A: [5]
    tack_time: [5]
    xi: [0]
    chord: [1.9]

figures:
  spec: tests/data/tiny_figures.yaml
  max_runs_per_panel: 1
  max_movies: 1

threads: 1
bundle: 3          # the 4 set runs in two jobs of 2
