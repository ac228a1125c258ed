# Figure spec: for every paper item, its panels and the run specs taken from the
# captions, plus the tables it reads. Contract: docs/interfaces.md; figures: docs/figures.md.
# A panel maps to an ORDERED list of run specs; the quick preset builds only the first run
# of each panel, and every module works with that. Tack spec: R1, R3, T0, A (deg),
# tack_time, xi, optional sigma (default 0) and chord (default 2). Steady spec: R3, T0, A
# (R1 = 0.1). 10^-1.5, 10^-0.5, 10^0.5 are written 0.03162, 0.3162, 3.162.
# Figure entries are called as figures.<module>.make(inputs, tables, output).

# Fig. 1: tacking zig-zag and force diagram (drawn, no runs)
fig01:
  module: fig01_schematic
  panels: {}
  tables: []

# Fig. 2: membrane schematic, drawn around one computed steady shape
fig02:
  module: fig02_membrane
  panels:
    shape: [{kind: steady, R3: 10, T0: 0.1, A: 10}]
  tables: []

# Fig. 3: Theta(t) families (xi; sigma with xi = +-0.2) from solver.kinematics only
fig03:
  module: fig03_kinematics
  panels: {}
  tables: []

# Fig. 4: y_defl vs T0 (11 values), A = 0,1,2,5 deg, R3 = 10, R1 = 0.1
fig04:
  module: fig04_ydefl
  panels:
    A0:
      - {kind: steady, R3: 10, T0: 0.01, A: 0}
      - {kind: steady, R3: 10, T0: 0.1, A: 0}
      - {kind: steady, R3: 10, T0: 1, A: 0}
      - {kind: steady, R3: 10, T0: 1.4, A: 0}
      - {kind: steady, R3: 10, T0: 1.5, A: 0}
      - {kind: steady, R3: 10, T0: 1.6, A: 0}
      - {kind: steady, R3: 10, T0: 1.7, A: 0}
      - {kind: steady, R3: 10, T0: 1.75, A: 0}
      - {kind: steady, R3: 10, T0: 2, A: 0}
      - {kind: steady, R3: 10, T0: 3, A: 0}
      - {kind: steady, R3: 10, T0: 5, A: 0}
    A1:
      - {kind: steady, R3: 10, T0: 0.01, A: 1}
      - {kind: steady, R3: 10, T0: 0.1, A: 1}
      - {kind: steady, R3: 10, T0: 1, A: 1}
      - {kind: steady, R3: 10, T0: 1.4, A: 1}
      - {kind: steady, R3: 10, T0: 1.5, A: 1}
      - {kind: steady, R3: 10, T0: 1.6, A: 1}
      - {kind: steady, R3: 10, T0: 1.7, A: 1}
      - {kind: steady, R3: 10, T0: 1.75, A: 1}
      - {kind: steady, R3: 10, T0: 2, A: 1}
      - {kind: steady, R3: 10, T0: 3, A: 1}
      - {kind: steady, R3: 10, T0: 5, A: 1}
    A2:
      - {kind: steady, R3: 10, T0: 0.01, A: 2}
      - {kind: steady, R3: 10, T0: 0.1, A: 2}
      - {kind: steady, R3: 10, T0: 1, A: 2}
      - {kind: steady, R3: 10, T0: 1.4, A: 2}
      - {kind: steady, R3: 10, T0: 1.5, A: 2}
      - {kind: steady, R3: 10, T0: 1.6, A: 2}
      - {kind: steady, R3: 10, T0: 1.7, A: 2}
      - {kind: steady, R3: 10, T0: 1.75, A: 2}
      - {kind: steady, R3: 10, T0: 2, A: 2}
      - {kind: steady, R3: 10, T0: 3, A: 2}
      - {kind: steady, R3: 10, T0: 5, A: 2}
    A5:
      - {kind: steady, R3: 10, T0: 0.01, A: 5}
      - {kind: steady, R3: 10, T0: 0.1, A: 5}
      - {kind: steady, R3: 10, T0: 1, A: 5}
      - {kind: steady, R3: 10, T0: 1.4, A: 5}
      - {kind: steady, R3: 10, T0: 1.5, A: 5}
      - {kind: steady, R3: 10, T0: 1.6, A: 5}
      - {kind: steady, R3: 10, T0: 1.7, A: 5}
      - {kind: steady, R3: 10, T0: 1.75, A: 5}
      - {kind: steady, R3: 10, T0: 2, A: 5}
      - {kind: steady, R3: 10, T0: 3, A: 5}
      - {kind: steady, R3: 10, T0: 5, A: 5}
  tables: []

# Fig. 5: steady shapes and [p] for A = 5,10,20 deg, T0 = 10^-2 ... 10^1 (step 10^0.5), R3 = 10 (a,c), 100 (b,d)
fig05:
  module: fig05_steady_shapes
  panels:
    R3_10_A5:
      - {kind: steady, R3: 10, T0: 0.01, A: 5}
      - {kind: steady, R3: 10, T0: 0.03162, A: 5}
      - {kind: steady, R3: 10, T0: 0.1, A: 5}
      - {kind: steady, R3: 10, T0: 0.3162, A: 5}
      - {kind: steady, R3: 10, T0: 1, A: 5}
      - {kind: steady, R3: 10, T0: 3.162, A: 5}
      - {kind: steady, R3: 10, T0: 10, A: 5}
    R3_10_A10:
      - {kind: steady, R3: 10, T0: 0.01, A: 10}
      - {kind: steady, R3: 10, T0: 0.03162, A: 10}
      - {kind: steady, R3: 10, T0: 0.1, A: 10}
      - {kind: steady, R3: 10, T0: 0.3162, A: 10}
      - {kind: steady, R3: 10, T0: 1, A: 10}
      - {kind: steady, R3: 10, T0: 3.162, A: 10}
      - {kind: steady, R3: 10, T0: 10, A: 10}
    R3_10_A20:
      - {kind: steady, R3: 10, T0: 0.01, A: 20}
      - {kind: steady, R3: 10, T0: 0.03162, A: 20}
      - {kind: steady, R3: 10, T0: 0.1, A: 20}
      - {kind: steady, R3: 10, T0: 0.3162, A: 20}
      - {kind: steady, R3: 10, T0: 1, A: 20}
      - {kind: steady, R3: 10, T0: 3.162, A: 20}
      - {kind: steady, R3: 10, T0: 10, A: 20}
    R3_100_A5:
      - {kind: steady, R3: 100, T0: 0.01, A: 5}
      - {kind: steady, R3: 100, T0: 0.03162, A: 5}
      - {kind: steady, R3: 100, T0: 0.1, A: 5}
      - {kind: steady, R3: 100, T0: 0.3162, A: 5}
      - {kind: steady, R3: 100, T0: 1, A: 5}
      - {kind: steady, R3: 100, T0: 3.162, A: 5}
      - {kind: steady, R3: 100, T0: 10, A: 5}
    R3_100_A10:
      - {kind: steady, R3: 100, T0: 0.01, A: 10}
      - {kind: steady, R3: 100, T0: 0.03162, A: 10}
      - {kind: steady, R3: 100, T0: 0.1, A: 10}
      - {kind: steady, R3: 100, T0: 0.3162, A: 10}
      - {kind: steady, R3: 100, T0: 1, A: 10}
      - {kind: steady, R3: 100, T0: 3.162, A: 10}
      - {kind: steady, R3: 100, T0: 10, A: 10}
    R3_100_A20:
      - {kind: steady, R3: 100, T0: 0.01, A: 20}
      - {kind: steady, R3: 100, T0: 0.03162, A: 20}
      - {kind: steady, R3: 100, T0: 0.1, A: 20}
      - {kind: steady, R3: 100, T0: 0.3162, A: 20}
      - {kind: steady, R3: 100, T0: 1, A: 20}
      - {kind: steady, R3: 100, T0: 3.162, A: 20}
      - {kind: steady, R3: 100, T0: 10, A: 20}
  tables: []

# Fig. 6: steady lift with/without LE suction vs T0 (+ DNF lifts from runs.csv); lift vs kappa_bar with exact and linearised arc lift
fig06:
  module: fig06_lift
  panels:
    R3_10_A5:
      - {kind: steady, R3: 10, T0: 0.01, A: 5}
      - {kind: steady, R3: 10, T0: 0.03162, A: 5}
      - {kind: steady, R3: 10, T0: 0.1, A: 5}
      - {kind: steady, R3: 10, T0: 0.3162, A: 5}
      - {kind: steady, R3: 10, T0: 1, A: 5}
      - {kind: steady, R3: 10, T0: 3.162, A: 5}
      - {kind: steady, R3: 10, T0: 10, A: 5}
    R3_10_A10:
      - {kind: steady, R3: 10, T0: 0.01, A: 10}
      - {kind: steady, R3: 10, T0: 0.03162, A: 10}
      - {kind: steady, R3: 10, T0: 0.1, A: 10}
      - {kind: steady, R3: 10, T0: 0.3162, A: 10}
      - {kind: steady, R3: 10, T0: 1, A: 10}
      - {kind: steady, R3: 10, T0: 3.162, A: 10}
      - {kind: steady, R3: 10, T0: 10, A: 10}
    R3_10_A20:
      - {kind: steady, R3: 10, T0: 0.01, A: 20}
      - {kind: steady, R3: 10, T0: 0.03162, A: 20}
      - {kind: steady, R3: 10, T0: 0.1, A: 20}
      - {kind: steady, R3: 10, T0: 0.3162, A: 20}
      - {kind: steady, R3: 10, T0: 1, A: 20}
      - {kind: steady, R3: 10, T0: 3.162, A: 20}
      - {kind: steady, R3: 10, T0: 10, A: 20}
    R3_100_A5:
      - {kind: steady, R3: 100, T0: 0.01, A: 5}
      - {kind: steady, R3: 100, T0: 0.03162, A: 5}
      - {kind: steady, R3: 100, T0: 0.1, A: 5}
      - {kind: steady, R3: 100, T0: 0.3162, A: 5}
      - {kind: steady, R3: 100, T0: 1, A: 5}
      - {kind: steady, R3: 100, T0: 3.162, A: 5}
      - {kind: steady, R3: 100, T0: 10, A: 5}
    R3_100_A10:
      - {kind: steady, R3: 100, T0: 0.01, A: 10}
      - {kind: steady, R3: 100, T0: 0.03162, A: 10}
      - {kind: steady, R3: 100, T0: 0.1, A: 10}
      - {kind: steady, R3: 100, T0: 0.3162, A: 10}
      - {kind: steady, R3: 100, T0: 1, A: 10}
      - {kind: steady, R3: 100, T0: 3.162, A: 10}
      - {kind: steady, R3: 100, T0: 10, A: 10}
    R3_100_A20:
      - {kind: steady, R3: 100, T0: 0.01, A: 20}
      - {kind: steady, R3: 100, T0: 0.03162, A: 20}
      - {kind: steady, R3: 100, T0: 0.1, A: 20}
      - {kind: steady, R3: 100, T0: 0.3162, A: 20}
      - {kind: steady, R3: 100, T0: 1, A: 20}
      - {kind: steady, R3: 100, T0: 3.162, A: 20}
      - {kind: steady, R3: 100, T0: 10, A: 20}
  tables: [runs]

# Fig. 7: five example tacks {R1,R3,T0,A,xi}, tack_time 10
fig07:
  module: fig07_examples
  panels:
    a: [{kind: tack, R1: 0.1, R3: 10, T0: 1, A: 5, tack_time: 10, xi: 0}]
    b: [{kind: tack, R1: 10, R3: 10, T0: 0.1, A: 10, tack_time: 10, xi: 0}]
    c: [{kind: tack, R1: 100, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: -0.2}]
    d: [{kind: tack, R1: 10, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: -0.2}]
    e: [{kind: tack, R1: 0.01, R3: 10, T0: 1, A: 10, tack_time: 10, xi: 0}]
  tables: []

# Fig. 8: y_dist ranking of the sweep (runs.csv) and one representative run per group A-J (rule in the module docstring)
fig08:
  module: fig08_noflipping
  panels:
    A: [{kind: tack, R1: 0.01, R3: 10, T0: 0.01, A: 5, tack_time: 80, xi: 0}]
    B: [{kind: tack, R1: 0.01, R3: 10, T0: 0.1, A: 5, tack_time: 80, xi: 0}]
    C: [{kind: tack, R1: 0.01, R3: 10, T0: 1, A: 5, tack_time: 80, xi: 0}]
    D: [{kind: tack, R1: 0.01, R3: 10, T0: 0.01, A: 10, tack_time: 80, xi: 0}]
    E: [{kind: tack, R1: 100, R3: 10, T0: 1, A: 5, tack_time: 10, xi: 0}]
    F: [{kind: tack, R1: 0.01, R3: 10, T0: 0.1, A: 10, tack_time: 80, xi: 0}]
    G: [{kind: tack, R1: 0.01, R3: 100, T0: 0.01, A: 5, tack_time: 80, xi: 0}]
    H: [{kind: tack, R1: 0.01, R3: 100, T0: 0.1, A: 5, tack_time: 80, xi: 0}]
    I: [{kind: tack, R1: 100, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: -0.2}]
    J: [{kind: tack, R1: 0.01, R3: 10, T0: 1, A: 10, tack_time: 10, xi: 0}]
  tables: [runs]

# Fig. 9: effect of R1 (columns R1 = 1, 10, 100), tack_time 10; rows {R3,T0,A,xi}
fig09:
  module: fig09_R1
  panels:
    a:
      - {kind: tack, R1: 1, R3: 10, T0: 1, A: 5, tack_time: 10, xi: 0}
      - {kind: tack, R1: 10, R3: 10, T0: 1, A: 5, tack_time: 10, xi: 0}
      - {kind: tack, R1: 100, R3: 10, T0: 1, A: 5, tack_time: 10, xi: 0}
    b:
      - {kind: tack, R1: 1, R3: 10, T0: 0.1, A: 10, tack_time: 10, xi: 0}
      - {kind: tack, R1: 10, R3: 10, T0: 0.1, A: 10, tack_time: 10, xi: 0}
      - {kind: tack, R1: 100, R3: 10, T0: 0.1, A: 10, tack_time: 10, xi: 0}
    c:
      - {kind: tack, R1: 1, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: -0.2}
      - {kind: tack, R1: 10, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: -0.2}
      - {kind: tack, R1: 100, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: -0.2}
    d:
      - {kind: tack, R1: 1, R3: 10, T0: 1, A: 10, tack_time: 10, xi: 0}
      - {kind: tack, R1: 10, R3: 10, T0: 1, A: 10, tack_time: 10, xi: 0}
      - {kind: tack, R1: 100, R3: 10, T0: 1, A: 10, tack_time: 10, xi: 0}
  tables: []

# Fig. 10: snapshots in R3-T0 space for A = 5 (a), 10 (b), 20 (c); R1 = 0.01, tack_time 80, xi 0
fig10:
  module: fig10_R3T0
  panels:
    a:
      - {kind: tack, R1: 0.01, R3: 10, T0: 1, A: 5, tack_time: 80, xi: 0}
      - {kind: tack, R1: 0.01, R3: 100, T0: 1, A: 5, tack_time: 80, xi: 0}
      - {kind: tack, R1: 0.01, R3: 10, T0: 0.1, A: 5, tack_time: 80, xi: 0}
      - {kind: tack, R1: 0.01, R3: 100, T0: 0.1, A: 5, tack_time: 80, xi: 0}
    b:
      - {kind: tack, R1: 0.01, R3: 10, T0: 1, A: 10, tack_time: 80, xi: 0}
      - {kind: tack, R1: 0.01, R3: 100, T0: 1, A: 10, tack_time: 80, xi: 0}
      - {kind: tack, R1: 0.01, R3: 10, T0: 0.1, A: 10, tack_time: 80, xi: 0}
      - {kind: tack, R1: 0.01, R3: 100, T0: 0.1, A: 10, tack_time: 80, xi: 0}
    c:
      - {kind: tack, R1: 0.01, R3: 10, T0: 1, A: 20, tack_time: 80, xi: 0}
      - {kind: tack, R1: 0.01, R3: 100, T0: 1, A: 20, tack_time: 80, xi: 0}
      - {kind: tack, R1: 0.01, R3: 10, T0: 0.1, A: 20, tack_time: 80, xi: 0}
      - {kind: tack, R1: 0.01, R3: 100, T0: 0.1, A: 20, tack_time: 80, xi: 0}
  tables: []

# Fig. 11: effect of A (columns 5, 10, 20 deg); rows {R1,R3,T0,tack_time,xi}
fig11:
  module: fig11_A
  panels:
    a:
      - {kind: tack, R1: 10, R3: 100, T0: 1, A: 5, tack_time: 80, xi: 0.2}
      - {kind: tack, R1: 10, R3: 100, T0: 1, A: 10, tack_time: 80, xi: 0.2}
      - {kind: tack, R1: 10, R3: 100, T0: 1, A: 20, tack_time: 80, xi: 0.2}
    b:
      - {kind: tack, R1: 10, R3: 100, T0: 1, A: 5, tack_time: 10, xi: -0.2}
      - {kind: tack, R1: 10, R3: 100, T0: 1, A: 10, tack_time: 10, xi: -0.2}
      - {kind: tack, R1: 10, R3: 100, T0: 1, A: 20, tack_time: 10, xi: -0.2}
    c:
      - {kind: tack, R1: 10, R3: 10, T0: 1, A: 5, tack_time: 10, xi: 0.2}
      - {kind: tack, R1: 10, R3: 10, T0: 1, A: 10, tack_time: 10, xi: 0.2}
      - {kind: tack, R1: 10, R3: 10, T0: 1, A: 20, tack_time: 10, xi: 0.2}
    d:
      - {kind: tack, R1: 100, R3: 10, T0: 1, A: 5, tack_time: 80, xi: 0.2}
      - {kind: tack, R1: 100, R3: 10, T0: 1, A: 10, tack_time: 80, xi: 0.2}
      - {kind: tack, R1: 100, R3: 10, T0: 1, A: 20, tack_time: 80, xi: 0.2}
  tables: []

# Fig. 12: effect of tack_time (columns 10, 80); rows {R1,R3,T0,A,xi}
fig12:
  module: fig12_tacktime
  panels:
    a:
      - {kind: tack, R1: 0.01, R3: 100, T0: 0.1, A: 10, tack_time: 10, xi: 0.2}
      - {kind: tack, R1: 0.01, R3: 100, T0: 0.1, A: 10, tack_time: 80, xi: 0.2}
    b:
      - {kind: tack, R1: 10, R3: 10, T0: 0.01, A: 20, tack_time: 10, xi: 0}
      - {kind: tack, R1: 10, R3: 10, T0: 0.01, A: 20, tack_time: 80, xi: 0}
    c:
      - {kind: tack, R1: 100, R3: 100, T0: 0.01, A: 10, tack_time: 10, xi: 0}
      - {kind: tack, R1: 100, R3: 100, T0: 0.01, A: 10, tack_time: 80, xi: 0}
    d:
      - {kind: tack, R1: 100, R3: 100, T0: 1, A: 10, tack_time: 10, xi: 0}
      - {kind: tack, R1: 100, R3: 100, T0: 1, A: 10, tack_time: 80, xi: 0}
    e:
      - {kind: tack, R1: 10, R3: 100, T0: 0.01, A: 10, tack_time: 10, xi: -0.2}
      - {kind: tack, R1: 10, R3: 100, T0: 0.01, A: 10, tack_time: 80, xi: -0.2}
    f:
      - {kind: tack, R1: 10, R3: 100, T0: 1, A: 10, tack_time: 10, xi: 0.2}
      - {kind: tack, R1: 10, R3: 100, T0: 1, A: 10, tack_time: 80, xi: 0.2}
  tables: []

# Fig. 13: effect of xi (columns 0.2, 0, -0.2); rows {R1,R3,T0,A,tack_time}
fig13:
  module: fig13_xi
  panels:
    a:
      - {kind: tack, R1: 0.1, R3: 100, T0: 0.1, A: 10, tack_time: 10, xi: 0.2}
      - {kind: tack, R1: 0.1, R3: 100, T0: 0.1, A: 10, tack_time: 10, xi: 0}
      - {kind: tack, R1: 0.1, R3: 100, T0: 0.1, A: 10, tack_time: 10, xi: -0.2}
    b:
      - {kind: tack, R1: 1, R3: 100, T0: 1, A: 20, tack_time: 80, xi: 0.2}
      - {kind: tack, R1: 1, R3: 100, T0: 1, A: 20, tack_time: 80, xi: 0}
      - {kind: tack, R1: 1, R3: 100, T0: 1, A: 20, tack_time: 80, xi: -0.2}
    c:
      - {kind: tack, R1: 10, R3: 10, T0: 1, A: 10, tack_time: 10, xi: 0.2}
      - {kind: tack, R1: 10, R3: 10, T0: 1, A: 10, tack_time: 10, xi: 0}
      - {kind: tack, R1: 10, R3: 10, T0: 1, A: 10, tack_time: 10, xi: -0.2}
    d:
      - {kind: tack, R1: 10, R3: 100, T0: 1, A: 5, tack_time: 10, xi: 0.2}
      - {kind: tack, R1: 10, R3: 100, T0: 1, A: 5, tack_time: 10, xi: 0}
      - {kind: tack, R1: 10, R3: 100, T0: 1, A: 5, tack_time: 10, xi: -0.2}
    e:
      - {kind: tack, R1: 10, R3: 100, T0: 0.1, A: 10, tack_time: 10, xi: 0.2}
      - {kind: tack, R1: 10, R3: 100, T0: 0.1, A: 10, tack_time: 10, xi: 0}
      - {kind: tack, R1: 10, R3: 100, T0: 0.1, A: 10, tack_time: 10, xi: -0.2}
    f:
      - {kind: tack, R1: 10, R3: 100, T0: 1, A: 10, tack_time: 10, xi: 0.2}
      - {kind: tack, R1: 10, R3: 100, T0: 1, A: 10, tack_time: 10, xi: 0}
      - {kind: tack, R1: 10, R3: 100, T0: 1, A: 10, tack_time: 10, xi: -0.2}
  tables: []

# Fig. 14: overshoot sigma = 0, 0.2, 0.4, 0.6 (columns); rows R1 = 0.01, 0.1, 1, 10; R3 100, T0 0.01, A 5, tack_time 10, xi 0
fig14:
  module: fig14_overshoot
  panels:
    a:
      - {kind: tack, R1: 0.01, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: 0, sigma: 0}
      - {kind: tack, R1: 0.01, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: 0, sigma: 0.2}
      - {kind: tack, R1: 0.01, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: 0, sigma: 0.4}
      - {kind: tack, R1: 0.01, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: 0, sigma: 0.6}
    b:
      - {kind: tack, R1: 0.1, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: 0, sigma: 0}
      - {kind: tack, R1: 0.1, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: 0, sigma: 0.2}
      - {kind: tack, R1: 0.1, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: 0, sigma: 0.4}
      - {kind: tack, R1: 0.1, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: 0, sigma: 0.6}
    c:
      - {kind: tack, R1: 1, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: 0, sigma: 0}
      - {kind: tack, R1: 1, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: 0, sigma: 0.2}
      - {kind: tack, R1: 1, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: 0, sigma: 0.4}
      - {kind: tack, R1: 1, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: 0, sigma: 0.6}
    d:
      - {kind: tack, R1: 10, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: 0, sigma: 0}
      - {kind: tack, R1: 10, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: 0, sigma: 0.2}
      - {kind: tack, R1: 10, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: 0, sigma: 0.4}
      - {kind: tack, R1: 10, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: 0, sigma: 0.6}
  tables: []

# Fig. 15: as fig. 14 with T0 = 1, rows R1 = 0.1 (a), 10 (b)
fig15:
  module: fig15_overshoot_T0
  panels:
    a:
      - {kind: tack, R1: 0.1, R3: 100, T0: 1, A: 5, tack_time: 10, xi: 0, sigma: 0}
      - {kind: tack, R1: 0.1, R3: 100, T0: 1, A: 5, tack_time: 10, xi: 0, sigma: 0.2}
      - {kind: tack, R1: 0.1, R3: 100, T0: 1, A: 5, tack_time: 10, xi: 0, sigma: 0.4}
      - {kind: tack, R1: 0.1, R3: 100, T0: 1, A: 5, tack_time: 10, xi: 0, sigma: 0.6}
    b:
      - {kind: tack, R1: 10, R3: 100, T0: 1, A: 5, tack_time: 10, xi: 0, sigma: 0}
      - {kind: tack, R1: 10, R3: 100, T0: 1, A: 5, tack_time: 10, xi: 0, sigma: 0.2}
      - {kind: tack, R1: 10, R3: 100, T0: 1, A: 5, tack_time: 10, xi: 0, sigma: 0.4}
      - {kind: tack, R1: 10, R3: 100, T0: 1, A: 5, tack_time: 10, xi: 0, sigma: 0.6}
  tables: []

# Fig. 16: chord 2 vs C = 1.9; (R1,T0) = (1,0.1), (10,0.1), (1,0.01), (10,0.01); R3 100, A 20, tack_time 10, xi 0. Panel C15: C = 1.5 (text: never flips), listed as a table in the figure
fig16:
  module: fig16_slack
  panels:
    a:
      - {kind: tack, R1: 1, R3: 100, T0: 0.1, A: 20, tack_time: 10, xi: 0, chord: 2}
      - {kind: tack, R1: 1, R3: 100, T0: 0.1, A: 20, tack_time: 10, xi: 0, chord: 1.9}
    b:
      - {kind: tack, R1: 10, R3: 100, T0: 0.1, A: 20, tack_time: 10, xi: 0, chord: 2}
      - {kind: tack, R1: 10, R3: 100, T0: 0.1, A: 20, tack_time: 10, xi: 0, chord: 1.9}
    c:
      - {kind: tack, R1: 1, R3: 100, T0: 0.01, A: 20, tack_time: 10, xi: 0, chord: 2}
      - {kind: tack, R1: 1, R3: 100, T0: 0.01, A: 20, tack_time: 10, xi: 0, chord: 1.9}
    d:
      - {kind: tack, R1: 10, R3: 100, T0: 0.01, A: 20, tack_time: 10, xi: 0, chord: 2}
      - {kind: tack, R1: 10, R3: 100, T0: 0.01, A: 20, tack_time: 10, xi: 0, chord: 1.9}
    C15:
      - {kind: tack, R1: 1, R3: 100, T0: 0.1, A: 20, tack_time: 10, xi: 0, chord: 1.5}
      - {kind: tack, R1: 10, R3: 100, T0: 0.1, A: 20, tack_time: 10, xi: 0, chord: 1.5}
      - {kind: tack, R1: 1, R3: 100, T0: 0.01, A: 20, tack_time: 10, xi: 0, chord: 1.5}
      - {kind: tack, R1: 10, R3: 100, T0: 0.01, A: 20, tack_time: 10, xi: 0, chord: 1.5}
  tables: []

# Fig. 17 (appendix A): spline construction, target points, delta_B blend, overshoot (kinematics only)
fig17:
  module: fig17_spline
  panels: {}
  tables: []

# Fig. 18 (appendix B): steady lift vs T0 against the circular-arc lift (eq. (B2), eq:liftBatchelor); shapes vs arcs at T0 = 0.01, 0.1, 1
fig18:
  module: fig18_arc_lift
  panels:
    R3_10_A5:
      - {kind: steady, R3: 10, T0: 0.01, A: 5}
      - {kind: steady, R3: 10, T0: 0.03162, A: 5}
      - {kind: steady, R3: 10, T0: 0.1, A: 5}
      - {kind: steady, R3: 10, T0: 0.3162, A: 5}
      - {kind: steady, R3: 10, T0: 1, A: 5}
      - {kind: steady, R3: 10, T0: 3.162, A: 5}
      - {kind: steady, R3: 10, T0: 10, A: 5}
    R3_10_A10:
      - {kind: steady, R3: 10, T0: 0.01, A: 10}
      - {kind: steady, R3: 10, T0: 0.03162, A: 10}
      - {kind: steady, R3: 10, T0: 0.1, A: 10}
      - {kind: steady, R3: 10, T0: 0.3162, A: 10}
      - {kind: steady, R3: 10, T0: 1, A: 10}
      - {kind: steady, R3: 10, T0: 3.162, A: 10}
      - {kind: steady, R3: 10, T0: 10, A: 10}
    R3_10_A20:
      - {kind: steady, R3: 10, T0: 0.01, A: 20}
      - {kind: steady, R3: 10, T0: 0.03162, A: 20}
      - {kind: steady, R3: 10, T0: 0.1, A: 20}
      - {kind: steady, R3: 10, T0: 0.3162, A: 20}
      - {kind: steady, R3: 10, T0: 1, A: 20}
      - {kind: steady, R3: 10, T0: 3.162, A: 20}
      - {kind: steady, R3: 10, T0: 10, A: 20}
    R3_100_A5:
      - {kind: steady, R3: 100, T0: 0.01, A: 5}
      - {kind: steady, R3: 100, T0: 0.03162, A: 5}
      - {kind: steady, R3: 100, T0: 0.1, A: 5}
      - {kind: steady, R3: 100, T0: 0.3162, A: 5}
      - {kind: steady, R3: 100, T0: 1, A: 5}
      - {kind: steady, R3: 100, T0: 3.162, A: 5}
      - {kind: steady, R3: 100, T0: 10, A: 5}
    R3_100_A10:
      - {kind: steady, R3: 100, T0: 0.01, A: 10}
      - {kind: steady, R3: 100, T0: 0.03162, A: 10}
      - {kind: steady, R3: 100, T0: 0.1, A: 10}
      - {kind: steady, R3: 100, T0: 0.3162, A: 10}
      - {kind: steady, R3: 100, T0: 1, A: 10}
      - {kind: steady, R3: 100, T0: 3.162, A: 10}
      - {kind: steady, R3: 100, T0: 10, A: 10}
    R3_100_A20:
      - {kind: steady, R3: 100, T0: 0.01, A: 20}
      - {kind: steady, R3: 100, T0: 0.03162, A: 20}
      - {kind: steady, R3: 100, T0: 0.1, A: 20}
      - {kind: steady, R3: 100, T0: 0.3162, A: 20}
      - {kind: steady, R3: 100, T0: 1, A: 20}
      - {kind: steady, R3: 100, T0: 3.162, A: 20}
      - {kind: steady, R3: 100, T0: 10, A: 20}
  tables: []

# Supplementary movies: figures.movies.make_movie(h5_path, mp4_path), one mp4 per panel named <panel>.mp4
movies:
  module: movies
  panels:
    Fig7a: [{kind: tack, R1: 0.1, R3: 10, T0: 1, A: 5, tack_time: 10, xi: 0}]
    Fig7b: [{kind: tack, R1: 10, R3: 10, T0: 0.1, A: 10, tack_time: 10, xi: 0}]
    Fig7c: [{kind: tack, R1: 100, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: -0.2}]
    Fig7d: [{kind: tack, R1: 10, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: -0.2}]
    Fig7e: [{kind: tack, R1: 0.01, R3: 10, T0: 1, A: 10, tack_time: 10, xi: 0}]
    Fig9c1: [{kind: tack, R1: 1, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: -0.2}]
    Fig9c2: [{kind: tack, R1: 10, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: -0.2}]
    Fig9c3: [{kind: tack, R1: 100, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: -0.2}]
    Fig9d1: [{kind: tack, R1: 1, R3: 10, T0: 1, A: 10, tack_time: 10, xi: 0}]
    Fig9d2: [{kind: tack, R1: 10, R3: 10, T0: 1, A: 10, tack_time: 10, xi: 0}]
    Fig9d3: [{kind: tack, R1: 100, R3: 10, T0: 1, A: 10, tack_time: 10, xi: 0}]
    Fig14_4: [{kind: tack, R1: 0.1, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: 0, sigma: 0.4}]
    Fig14_5: [{kind: tack, R1: 1, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: 0, sigma: 0.4}]
  tables: []
