# Figure spec of the tiny preset (same structure as config/figures.yaml, docs/interfaces.md):
# one figure whose panel is a tiny sweep run, and one movie.
fig07:
  module: fig07_examples
  panels:
    a: [{kind: tack, R1: 1, R3: 10, T0: 0.1, A: 5, tack_time: 5, xi: 0}]
  tables: []

movies:
  module: movies
  panels:
    tiny: [{kind: tack, R1: 1, R3: 10, T0: 0.1, A: 5, tack_time: 5, xi: 0}]
  tables: []
