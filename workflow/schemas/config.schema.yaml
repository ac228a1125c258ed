$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Configuration of the sail-tacking workflow. Presets: config/config.yaml (paper),
  config/quick.yaml (small, same DAG shape). Lists of runs are Cartesian grids; a preset
  file given with --configfile replaces every list it names (Snakemake merges dicts key by
  key and replaces lists), so presets keep their run sets in lists.
type: object
additionalProperties: false
required: [preset, results_dir, numerics, steady, tack, sweeps, overshoot, slack, figures, threads]

$defs:
  positive_list:
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: number, exclusiveMinimum: 0}
  nonnegative_list:
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: number, minimum: 0}
  angle_list:
    description: angles of attack in degrees
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: number, minimum: 0, exclusiveMaximum: 90}
  steady_grid:
    type: object
    additionalProperties: false
    required: [name, R3, T0, A]
    properties:
      name: {type: string, pattern: "^[A-Za-z0-9_.-]+$"}
      R3: {$ref: "#/$defs/nonnegative_list"}
      T0: {$ref: "#/$defs/nonnegative_list"}
      A: {$ref: "#/$defs/angle_list"}
  tack_grid:
    type: object
    additionalProperties: false
    required: [name, R1, R3, T0, A, tack_time, xi]
    properties:
      name: {type: string, pattern: "^[A-Za-z0-9_.-]+$"}
      R1: {$ref: "#/$defs/positive_list"}
      R3: {$ref: "#/$defs/nonnegative_list"}
      T0: {$ref: "#/$defs/nonnegative_list"}
      A:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
      tack_time: {$ref: "#/$defs/positive_list"}
      xi:
        description: offset of the Theta(t) spline (appendix A), |xi| < 0.43 (python -m solver tack --help)
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: -0.43, exclusiveMaximum: 0.43}
      sigma:
        description: overshoot of the Theta(t) spline (appendix A); 0 = none
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, minimum: 0, maximum: 2}
        default: [0]
      chord:
        description: final chord C of the slack sail (eqs. (17)-(20), eq:slackBC-eq:bc_TE_endshort); 2 = no slack
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, minimum: 0.1, maximum: 2}
        default: [2]
  tack_grids:
    type: array
    items: {$ref: "#/$defs/tack_grid"}
  flipmap:
    type: object
    additionalProperties: false
    required: [name, vary, range, tol, t_f]
    description: >
      one flip-boundary map (docs/diagnostics.md): the varied parameter, its range, and lists
      of the other tack parameters whose Cartesian product gives the boundary points
    properties:
      name: {type: string, pattern: "^[A-Za-z0-9_]+$", description: "map name: targets flipmap_<name>, results/figures/flipmap_<name>.png"}
      vary: {enum: [A, T0, tack_time, R1], description: the parameter whose flip boundary is searched}
      range:
        description: "[lo, hi] of the varied parameter"
        type: array
        minItems: 2
        maxItems: 2
        items: {type: number, minimum: 0}
      scale: {enum: [linear, log], default: linear, description: "coarse scan and bisection in v (linear) or in log v (log)"}
      scan: {type: integer, minimum: 6, maximum: 100, default: 7, description: values of the coarse scan, lo and hi included}
      tol: {type: number, exclusiveMinimum: 0, description: "largest bracket width: in the units of v (linear) or as hi/lo - 1 (log)"}
      t_f: {type: number, minimum: 150, maximum: 100000, description: "final time of the trials (runs ending before t = 150 are not classified)"}
      max_trials: {type: integer, minimum: 6, maximum: 10000, default: 60, description: most trials of one boundary point; a bracket left wider than tol says so}
      plot:
        type: object
        additionalProperties: false
        default: {}
        description: the figure's axes
        properties:
          x: {type: string, description: fixed parameter on the horizontal axis (default the first with several values)}
          panels: {type: string, description: fixed parameter with one panel per value (default the next with several values)}
      R1: {$ref: "#/$defs/tack_grid/properties/R1"}
      R3: {$ref: "#/$defs/tack_grid/properties/R3"}
      T0: {$ref: "#/$defs/tack_grid/properties/T0"}
      A: {$ref: "#/$defs/tack_grid/properties/A"}
      tack_time: {$ref: "#/$defs/tack_grid/properties/tack_time"}
      xi: {$ref: "#/$defs/tack_grid/properties/xi"}
      sigma: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 0, maximum: 2}}
      chord: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 0.1, maximum: 2}}
  resources:
    type: object
    additionalProperties: false
    properties:
      runtime: {type: integer, minimum: 1, description: minutes}
      mem_mb: {type: integer, minimum: 100}

properties:
  preset:
    type: string
    description: name of the preset, shown in the report (snakemake --report)
  results_dir:
    type: string
    minLength: 1
    description: folder of every output (runs, tables, figures, movies, logs, benchmarks)
  numerics:
    type: object
    additionalProperties: false
    required: [m, delta, save_dt]
    description: numerical resolution, passed to every solver run; bounds as in solver/ranges.py (tests/test_ranges.py)
    if: {properties: {fixed_step: {const: true}}, required: [fixed_step]}
    then: {required: [dt]}
    properties:
      m: {type: integer, minimum: 9, maximum: 257, description: Chebyshev-Lobatto nodes}
      fixed_step: {type: boolean, default: false, description: "constant steps dt (true) or error-controlled steps (false, docs/convergence.md)"}
      dt: {type: number, exclusiveMinimum: 0, maximum: 1, description: the constant time step of fixed_step runs}
      rtol: {type: number, exclusiveMinimum: 0, maximum: 1, default: 3.0e-4, description: relative local-error tolerance of adaptive steps}
      atol: {type: number, exclusiveMinimum: 0, maximum: 1, default: 3.0e-5, description: absolute local-error tolerance of adaptive steps (half-chords)}
      dt_max: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.1, description: largest adaptive step}
      dt_min: {type: number, exclusiveMinimum: 0, maximum: 1, default: 1.0e-6, description: smallest adaptive step; a run that needs a smaller one ends failed}
      delta: {type: number, exclusiveMinimum: 0, maximum: 5, description: blob radius of the free sheet}
      delta0: {type: number, minimum: 0, maximum: 0.1, default: 0.001, description: "segment shedding: blob radius floor of every shed element (half-chords); point shedding uses dt/2"}
      save_dt: {type: number, exclusiveMinimum: 0, description: saving interval (with fixed_step a multiple of dt)}
      wrinkling: {type: boolean, default: false, description: "no compressive tension, T = max(T0 + R3 (ds/dalpha - 1), 0) (docs/method.md); the run folder gets _wrinkling when true"}
      R2: {type: number, minimum: 0, maximum: 1, default: 0, description: "bending rigidity that regularises a slack membrane (0: none, the paper's membrane; docs/method.md); the run folder gets _bend<value> unless it is 0"}
      bend_latch: {type: boolean, default: false, description: "true: R2 acts only from the first step in which the membrane is compressed (some tension < 0) on, and in no steady solve (docs/method.md); the run folder gets _bendlatch when true"}
      absorb: {type: number, minimum: 0, maximum: 2, default: 0, description: "a free-sheet element closer to the membrane than absorb panel lengths joins the bound sheet (0: never; docs/method.md); the run folder gets _absorb<value> unless it is 0"}
      shedding: {type: string, enum: [point, segment], default: segment, description: "model of the newest shed vorticity (docs/convergence.md); the run folder gets _shed<model>_delta0=<delta0> unless it is point"}
  steady:
    type: object
    additionalProperties: false
    required: [R1, bump, sets]
    properties:
      R1: {type: number, exclusiveMinimum: 0, description: membrane mass of steady runs (does not affect steady shapes)}
      tf:
        description: final time of the steady ramp run (null = solver default)
        oneOf:
          - {type: "null"}
          - {type: number, exclusiveMinimum: 0, maximum: 100000}
        default: null
      bump: {type: number, minimum: 0, maximum: 0.1, description: symmetric initial bump of A = 0 steady runs (--bump)}
      sets:
        type: array
        items: {$ref: "#/$defs/steady_grid"}
  tack:
    type: object
    additionalProperties: false
    required: [t_i, t_f]
    properties:
      t_i: {type: number, minimum: 0, description: start of the tack}
      t_f: {type: number, exclusiveMinimum: 0, maximum: 100000, description: final time of every tack run}
  sweeps:
    description: tacking sweeps (Cartesian grids); their union is the `sweep` target and the rows of runs.csv with sweep = True
    $ref: "#/$defs/tack_grids"
  overshoot:
    description: overshoot runs (figs. 14-15)
    $ref: "#/$defs/tack_grids"
  slack:
    description: slack-sail runs (fig. 16)
    $ref: "#/$defs/tack_grids"
  flipmap:
    description: flip-boundary maps (docs/diagnostics.md); not part of `all`, built by the `flipmap` target
    type: array
    default: []
    items: {$ref: "#/$defs/flipmap"}
  figures:
    type: object
    additionalProperties: false
    required: [spec]
    properties:
      spec: {type: string, description: figure spec (docs/interfaces.md), relative to the repository root}
      max_runs_per_panel:
        description: build only the first N runs of each figure panel (null = all)
        oneOf:
          - {type: "null"}
          - {type: integer, minimum: 1}
        default: null
      max_movies:
        description: build only the first N movies of the spec (null = all)
        oneOf:
          - {type: "null"}
          - {type: integer, minimum: 0}
        default: null
  threads:
    type: integer
    minimum: 1
    maximum: 256
    description: threads per solver run job (Snakemake sets OMP_NUM_THREADS, MKL_NUM_THREADS, OPENBLAS_NUM_THREADS)
  bundle:
    type: integer
    minimum: 1
    maximum: 1000
    default: 6
    description: >
      most tack runs of the sweep, overshoot and slack sets per job, run one after another
      by `python -m solver batch` (runs of one initial shape per job), and most steady
      shapes per job; 1 = one job per run
  resources:
    type: object
    additionalProperties: false
    description: default resources of the run rules (profiles may override them)
    properties:
      steady: {$ref: "#/$defs/resources"}
      tack: {$ref: "#/$defs/resources"}
      flipmap: {$ref: "#/$defs/resources"}
    default: {}
