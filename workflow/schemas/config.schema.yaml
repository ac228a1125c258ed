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
    description: the membrane model and numerical resolution, passed to every solver run; entries generated from solver/numerics.py
    if: {properties: {fixed_step: {const: true}}, required: [fixed_step]}
    then: {required: [dt]}
    properties:
      # BEGIN generated numerics settings (python3 -m solver.numerics)
      m: {"type": "integer", "minimum": 9, "maximum": 257, "default": 49, "description": "number of Chebyshev-Lobatto nodes on the membrane (docs/convergence.md); the run folder gets `_m<value>`"}
      dt: {"type": "number", "exclusiveMinimum": 0, "maximum": 1, "description": "the constant time step of fixed_step runs (adaptive runs: their first step); the run folder gets `_dt<value>`"}
      delta: {"type": "number", "exclusiveMinimum": 0, "maximum": 5, "default": 0.2, "description": "blob radius of the free vortex sheet far from the trailing edge; the run folder gets `_delta<value>`"}
      delta0: {"type": "number", "minimum": 0, "maximum": 0.1, "default": 0.001, "description": "segment shedding: blob radius floor of every shed element, in half-chords, the same whatever the step (docs/convergence.md); point shedding uses dt/2; the run folder gets `_delta0=<value>` with shedding segment"}
      save_dt: {"type": "number", "exclusiveMinimum": 0, "default": 0.1, "description": "interval between saved frames; fixed steps: a multiple of dt; adaptive steps with dense off land on every save time, so it is also their largest step; the run folder gets `_save<value>`"}
      shedding: {"type": "string", "enum": ["point", "segment"], "default": "segment", "description": "model of the vorticity shed in the current step: 'point' (one blob at the trailing edge) or 'segment' (a uniform segment behind it, less sensitive to the step; docs/convergence.md); the run folder gets `_shed<value>` unless it is point"}
      fixed_step: {"type": "boolean", "default": false, "description": "constant time steps dt instead of error-controlled steps (docs/convergence.md)"}
      rtol: {"type": "number", "exclusiveMinimum": 0, "maximum": 1, "default": 0.0002, "description": "relative local-error tolerance of the adaptive time step (docs/convergence.md); the run folder gets `_rtol<value>`"}
      atol: {"type": "number", "exclusiveMinimum": 0, "maximum": 1, "default": 2.0e-05, "description": "absolute local-error tolerance of the adaptive time step, in half-chords; the run folder gets `_atol<value>`"}
      dt_max: {"type": "number", "exclusiveMinimum": 0, "maximum": 1, "default": 0.3, "description": "largest adaptive time step; the run folder gets `_dtmax<value>`"}
      dense: {"type": "boolean", "default": true, "description": "adaptive steps do not land on the save times: each saved frame is interpolated between the two accepted steps around it (docs/method.md), so that dt_max, not save_dt, is the largest step; the step is also kept below the time in which the newest free-sheet element moves delta from the trailing edge; the run folder gets `_dense` when true"}
      dt_min: {"type": "number", "exclusiveMinimum": 0, "maximum": 1, "default": 1.0e-06, "description": "smallest adaptive time step; a run whose error control needs a smaller one ends with status 'failed'; the run folder gets `_dtmin<value>`"}
      wrinkling: {"type": "boolean", "default": false, "description": "no compressive tension: T = max(T0 + R3 (ds/dalpha - 1), 0), a membrane without bending rigidity wrinkles instead (docs/method.md); the run folder gets `_wrinkling` when true"}
      R2: {"type": "number", "minimum": 0, "maximum": 1, "default": 0.0001, "description": "bending rigidity that keeps a compressed membrane from crumpling: internal force T shat - d_s(R2 kappa) nhat, hinged ends (docs/method.md, docs/failures.md); 0 is the paper's membrane (config/membrane.yaml); the run folder gets `_bend<value>` unless it is 0"}
      bend_latch: {"type": "boolean", "default": true, "description": "R2 acts only from the first step in which the membrane is compressed (some tension < 0) on, and in no steady solve, so that a membrane that stays in tension is the paper's (docs/method.md); false: R2 acts throughout; the run folder gets `_bendlatch` when true"}
      absorb: {"type": "number", "minimum": 0, "maximum": 2, "default": 0.0, "description": "a free-sheet element closer to the membrane than this many lengths of the nearest panel joins the bound sheet, its circulation kept (docs/method.md; 0: never); the run folder gets `_absorb<value>` unless it is 0"}
      # END generated numerics settings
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
