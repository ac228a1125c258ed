$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Figure spec (config/figures.yaml; keys in config/README.md): for each paper item, the
  module that draws it, its panels (ordered lists of run specs) and the tables it reads.
  Parameter ranges are those of the run grids in config.schema.yaml (a test keeps them
  equal): a figure asks only for runs that a preset's grids could hold.
type: object
additionalProperties: false
patternProperties:
  "^fig(0[1-9]|1[0-8])$": {$ref: "#/$defs/item"}
properties:
  table1: {$ref: "#/$defs/item"}
  paper_check: {$ref: "#/$defs/item"}
  movies: {$ref: "#/$defs/item"}

$defs:
  item:
    type: object
    additionalProperties: false
    required: [module, panels, tables]
    properties:
      module:
        description: module of the figures package (figures/<module>.py)
        type: string
        pattern: "^[A-Za-z_][A-Za-z0-9_]*$"
      panels:
        description: panel name -> ordered list of run specs (movies -> <panel>.mp4)
        type: object
        propertyNames: {type: string, pattern: "^[A-Za-z0-9_]+$"}
        additionalProperties:
          type: array
          minItems: 1
          items: {$ref: "#/$defs/run"}
      tables:
        description: tables the item reads, besides its runs
        type: array
        uniqueItems: true
        items: {enum: [runs, steady, table1]}
  run:
    type: object
    required: [kind]
    properties:
      kind: {enum: [steady, tack]}
    if: {properties: {kind: {const: steady}}}
    then: {$ref: "#/$defs/steady_run"}
    else: {$ref: "#/$defs/tack_run"}
  steady_run:
    type: object
    additionalProperties: false
    required: [kind, R3, T0, A]
    properties:
      kind: {const: steady}
      R1:
        description: membrane mass; the preset's steady.R1 when absent
        $ref: "#/$defs/positive"
      R3: {$ref: "#/$defs/nonnegative"}
      T0: {$ref: "#/$defs/nonnegative"}
      A: {$ref: "#/$defs/angle"}
  tack_run:
    type: object
    additionalProperties: false
    required: [kind, R1, R3, T0, A, tack_time, xi]
    properties:
      kind: {const: tack}
      R1: {$ref: "#/$defs/positive"}
      R3: {$ref: "#/$defs/nonnegative"}
      T0: {$ref: "#/$defs/nonnegative"}
      A: {$ref: "#/$defs/tack_angle"}
      tack_time: {$ref: "#/$defs/positive"}
      xi: {$ref: "#/$defs/xi"}
      sigma:
        description: 0 when absent
        $ref: "#/$defs/sigma"
      chord:
        description: 2 when absent
        $ref: "#/$defs/chord"
  # one value of a run grid of config.schema.yaml
  positive: {type: number, exclusiveMinimum: 0}
  nonnegative: {type: number, minimum: 0}
  angle: {type: number, minimum: 0, exclusiveMaximum: 90}
  tack_angle: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
  xi: {type: number, exclusiveMinimum: -0.43, exclusiveMaximum: 0.43}
  sigma: {type: number, minimum: 0, maximum: 2}
  chord: {type: number, minimum: 0.1, maximum: 2}
