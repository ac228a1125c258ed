$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  The paper's numbers (config/paper_reference.yaml; keys in config/README.md), read by
  solver.tables.table1.load_reference for Table I and the paper check. A claim's `check`
  must also be a name of solver.tables.paper_check.CHECKS, with `args` its arguments
  (checked when the paper check runs).
type: object
additionalProperties: false
required: [table1, claims]
properties:
  table1:
    type: object
    additionalProperties: false
    required: [mean_y_dist, pct_flipped, tolerance]
    properties:
      mean_y_dist: {$ref: "#/$defs/cells", description: "Table I (a, c): R3 -> T0 -> A -> mean(y_dist)"}
      pct_flipped: {$ref: "#/$defs/cells", description: "Table I (b, d): R3 -> T0 -> A -> % flipped"}
      letters:
        description: group letters beside some cells, R3 -> T0 -> A -> letter
        type: object
        additionalProperties:
          type: object
          additionalProperties:
            type: object
            additionalProperties: {type: string, pattern: "^[A-J]$"}
      tolerance:
        type: object
        additionalProperties: false
        required: [mean_factor, small, pct_abs]
        properties:
          mean_factor: {type: number, minimum: 1}
          small: {type: number, exclusiveMinimum: 0}
          pct_abs: {type: number, minimum: 0}
  claims:
    type: array
    minItems: 1
    items: {$ref: "#/$defs/claim"}

$defs:
  cells:
    type: object
    minProperties: 1
    additionalProperties:
      type: object
      minProperties: 1
      additionalProperties:
        type: object
        minProperties: 1
        additionalProperties: {type: number, minimum: 0}
  claim:
    type: object
    additionalProperties: false
    required: [id, where, text, paper, check, compare]
    properties:
      id: {type: string, pattern: "^[A-Za-z0-9_]+$"}
      where: {type: string, minLength: 1}
      text: {type: string, minLength: 1}
      paper:
        description: the paper's value (a number, a flag, or words where it gives no number)
        type: [number, string, boolean]
      check:
        description: a name of solver.tables.paper_check.CHECKS
        type: string
        pattern: "^[A-Za-z_][A-Za-z0-9_]*$"
      args: {type: object}
      compare:
        description: "exact, true, or a one-key mapping {abs|rel: tolerance} or {le|ge: bound}"
        oneOf:
          - enum: [exact, "true"]
          - type: object
            minProperties: 1
            maxProperties: 1
            additionalProperties: false
            properties:
              abs: {type: number, minimum: 0}
              rel: {type: number, minimum: 0}
              le: {type: number}
              ge: {type: number}
