# Paper preset: every run of "Sail dynamics during tacking maneuvers" (Mavroyiakoumou & Alben).
# Every key: config/README.md; schema: workflow/schemas/config.schema.yaml. Run sets are
# lists of Cartesian grids; a preset given with --configfile replaces each list it names.
# Add your own sweep by appending a grid to `sweeps` (or by a config file of your own with
# a `sweeps:` list; see README).
preset: paper
results_dir: results

# The membrane model and the numerical resolution, stated to every solver run as flags
# (--m, --rtol, ..., --R2, --bend-latch). These are the solver's own defaults (docs/model.md):
# the paper's method (JFM 2020) does not state them; the resolution comes from the
# convergence study of docs/convergence.md. Every key: config/README.md.
numerics:
  m: 49          # Chebyshev-Lobatto nodes (docs/convergence.md)
  fixed_step: false  # error-controlled steps (docs/convergence.md); true: constant steps dt
  rtol: 2.0e-4   # local-error tolerance of the adaptive step, relative (docs/convergence.md) ...
  atol: 2.0e-5   # ... and absolute (half-chords)
  dt_max: 0.3    # largest adaptive step
  dense: true    # saved frames interpolated between steps: steps set by accuracy, not by save_dt
  dt_min: 1.0e-6 # a run whose error control needs a smaller step ends failed
  delta: 0.2     # blob radius of the free sheet
  delta0: 0.001  # blob radius floor of a shed element (segment shedding; docs/convergence.md)
  save_dt: 0.1   # saving interval
  shedding: segment  # newest shed vorticity: segment (behind the TE) or point (blob at the TE)
  R2: 1.0e-4     # bending rigidity: keeps a slack heavy membrane from crumpling (docs/failures.md); 0 = the paper's membrane (config/membrane.yaml)
  bend_latch: true  # R2 acts only once the membrane has been compressed: steady shapes and membranes that stay taut are the paper's

# Steady runs (ramp of eq. (13), eq:transientVartheta, eta = 5): figs. 2, 4, 5, 6, 18 and the
# initial shapes of every tack.
steady:
  R1: 0.1        # "R1 is fixed at 10^-1 but does not affect the steady shapes"
  tf: null       # final time of the ramp run; null = solver default
  bump: 1.0e-3   # symmetric initial bump of the A = 0 runs (fig. 4), so the divergence can develop
  sets:
    - name: fig04          # y_defl vs T0 at 11 T0, A = 0, 1, 2, 5 deg, R3 = 10
      R3: [10]
      T0: [0.01, 0.1, 1, 1.4, 1.5, 1.6, 1.7, 1.75, 2, 3, 5]
      A: [0, 1, 2, 5]
    - name: fig05          # T0 = 10^-2, 10^-1.5, ..., 10^1 (as written in config/figures.yaml), A = 5, 10, 20
      R3: [10, 100]
      T0: [0.01, 0.03162, 0.1, 0.3162, 1, 3.162, 10]
      A: [5, 10, 20]

# Every tack starts at t_i and ends at t_f (sec. 4).
tack:
  t_i: 5
  t_f: 500

# The tacking sweep of sec. 4: 5 x 2 x 3 x 3 x 2 x 3 = 540 runs from 18 steady shapes.
sweeps:
  - name: paper
    R1: [0.01, 0.1, 1, 10, 100]
    R3: [10, 100]
    T0: [0.01, 0.1, 1]
    A: [5, 10, 20]
    tack_time: [10, 80]
    xi: [-0.2, 0, 0.2]

# Overshoot (figs. 14-15); sigma = 0 members are sweep runs and are not recomputed.
overshoot:
  - name: fig14
    R1: [0.01, 0.1, 1, 10]
    R3: [100]
    T0: [0.01]
    A: [5]
    tack_time: [10]
    xi: [0]
    sigma: [0, 0.2, 0.4, 0.6]
  - name: fig15
    R1: [0.1, 10]
    R3: [100]
    T0: [1]
    A: [5]
    tack_time: [10]
    xi: [0]
    sigma: [0, 0.2, 0.4, 0.6]

# Slack sail (fig. 16 caption; C = 1.5 "never flips"); chord 2 members are sweep runs.
slack:
  - name: fig16
    R1: [1, 10]
    R3: [100]
    T0: [0.01, 0.1]
    A: [20]
    tack_time: [10]
    xi: [0]
    chord: [2, 1.9, 1.5]

# Flip-boundary maps (docs/diagnostics.md): not part of `all`; snakemake -j2 flipmap.
# Each map varies one parameter over `range` and searches where the flip class changes
# (coarse scan of `scan` values, then bisection of every change to `tol`), at every point
# of the Cartesian product of the other lists. Trials are ordinary runs to t_f.
flipmap:
  - name: A_T0            # the angle A* at which a sail starts to flip, against T0
    vary: A
    range: [1, 25]        # degrees
    scale: linear
    scan: 7               # 1, 5, ..., 25: four bisections reach 0.25 deg
    tol: 0.25
    t_f: 500              # t_f = 250 classified 4 of 12 bracket ends otherwise (docs/diagnostics.md)
    plot: {x: T0, panels: R3}
    R1: [0.1, 10]
    R3: [10, 100]
    T0: [0.01, 0.0177828, 0.0316228, 0.0562341, 0.1, 0.177828, 0.316228, 0.562341, 1]
    tack_time: [10]
    xi: [0]

figures:
  spec: config/figures.yaml   # panels and run specs of every figure (docs/interfaces.md)
  max_runs_per_panel: null    # null = every run of every panel
  max_movies: null            # null = every movie of the spec

threads: 1                    # per solver run job (Snakemake sets OMP/MKL/OPENBLAS_NUM_THREADS)
bundle: 6                     # set runs, and steady shapes, per job (python -m solver batch); 1 = one job per run

# Resources of the run jobs, the one place they are set (config/README.md#resources).
resources:                    # measured: ~220 MB and 10 s - 2 min per paper-resolution run
  steady: {runtime: 30, mem_mb: 1000}
  tack: {runtime: 120, mem_mb: 1000}
  flipmap: {runtime: 360, mem_mb: 1000}   # one boundary point: its trials one after another
