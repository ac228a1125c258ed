# The paper's numbers (Mavroyiakoumou & Alben, "Sail dynamics during tacking maneuvers"),
# read by solver/tables/table1.py and solver/tables/paper_check.py. No paper number lives in code.
# Each claim: id, where (section / figure / table of the paper), text (the paper's words),
# paper (its value), check (a name of solver.tables.paper_check.CHECKS, the function that
# computes ours), compare (how ours and theirs are judged: exact, true, or one of
# {abs: <tol>}, {rel: <tol>}, {le: <bound>}, {ge: <bound>}), and optional args passed to
# the check (the paper's own thresholds and the run filters a claim is about).
# Schema: workflow/schemas/paper_reference.schema.yaml (checked whenever the file is read).

table1:
  # Table I: mean(y_dist) (a, c) and percentage of cases in groups I and J (b, d),
  # over all usable runs of each (R3, T0, A). Keys: R3 -> T0 -> A (deg).
  mean_y_dist:
    10:
      1.0:  {5: 1.36, 10: 4.88e-3, 20: 2.60e-3}
      0.1:  {5: 2.60, 10: 1.19, 20: 2.80e-3}
      0.01: {5: 2.70, 10: 1.29, 20: 3.05e-3}
    100:
      1.0:  {5: 9.03e-3, 10: 3.93e-3, 20: 1.45e-3}
      0.1:  {5: 4.72e-1, 10: 2.74e-3, 20: 1.93e-3}
      0.01: {5: 5.04e-1, 10: 4.16e-3, 20: 1.98e-3}
  pct_flipped:
    10:
      1.0:  {5: 6.67, 10: 100.0, 20: 100.0}
      0.1:  {5: 0.0, 10: 3.85, 20: 100.0}
      0.01: {5: 0.0, 10: 0.0, 20: 100.0}
    100:
      1.0:  {5: 100.0, 10: 100.0, 20: 100.0}
      0.1:  {5: 14.29, 10: 100.0, 20: 100.0}
      0.01: {5: 13.79, 10: 100.0, 20: 100.0}
  letters:   # group letters the paper writes beside some cells of (a) and (c)
    10:  {1.0: {5: C}, 0.1: {5: B, 10: F}, 0.01: {5: A, 10: D}}
    100: {0.1: {5: H}, 0.01: {5: G}}
  # How a Table I cell is judged: mean(y_dist) agrees within a factor (ours/theirs in
  # [1/f, f]) when theirs >= small, or when both are below `small` ("O(1e-3)");
  # a percentage agrees within `pct_abs` percentage points.
  tolerance: {mean_factor: 1.5, small: 0.05, pct_abs: 10.0}

claims:
  - id: n_cases
    where: "sec. 4, fig. 8"
    text: "5 x 2 x 3 x 3 x 2 x 3 parameter values, giving 540 cases in total"
    paper: 540
    check: n_sweep
    compare: exact
  - id: n_failed
    where: "sec. 4, fig. 8"
    text: "64 of these cases failed to converge ... at a time t < 150"
    paper: 64
    check: n_failed_before
    args: {t: 150}
    compare: {abs: 10}
  - id: failed_where
    where: "sec. 4"
    text: "This mostly occurred at large R1 (10^2) with small Delta t (10) and small xi (-0.2 and 0)"
    paper: "> 0.5 of the failures at R1 = 100, Delta t = 10, xi <= 0"
    check: failed_fraction
    args: {t: 150, R1: 100, tack_time: 10, xi_max: 0}
    compare: {ge: 0.5}
  - id: n_analysed
    where: "sec. 4"
    text: "We analyze only the remaining 476 cases"
    paper: 476
    check: n_usable
    compare: {abs: 10}
  - id: all_reached_440
    where: "sec. 4"
    text: "all of these ran for t >= 440"
    paper: 0
    check: n_usable_below
    args: {t: 440}
    compare: exact
  - id: n_flipped
    where: "sec. 6.1"
    text: "the 299 cases that flipped, i.e. the cases in groups I and J"
    paper: 299
    check: n_flipped
    compare: {abs: 15}
  - id: faster_smaller_A
    where: "sec. 6.1"
    text: "10 out of the 299 cases that flipped ... give shorter flip times with smaller A"
    paper: 10
    check: n_faster_smaller_A
    compare: {abs: 5}
  - id: slower_small_dt
    where: "sec. 6.2"
    text: "exceptions of larger flip times with Delta t = 10 ... 14 of the 299 cases that flipped"
    paper: 14
    check: n_slower_dt10
    compare: {abs: 5}
  - id: flip_dt10_not_dt80
    where: "sec. 6.2"
    text: "In 11 cases ... the membrane flipped with Delta t = 10 but not with Delta t = 80"
    paper: 11
    check: n_flip_dt10_not_dt80
    compare: {abs: 4}
  - id: flip_dt80_not_dt10
    where: "sec. 6.2"
    text: "One case (R1 = 10^2) flipped with Delta t = 80 but with Delta t = 10 it instead oscillated"
    paper: 1
    check: n_flip_dt80_not_dt10
    compare: {abs: 2}
  - id: A20_always_flips
    where: "sec. 4, table I, conclusions"
    text: "Membranes with A = 20 deg always flipped"
    paper: 100.0
    check: pct_flipped_at
    args: {A: 20}
    compare: {abs: 0.01}
  - id: group_split
    where: "sec. 4, table I"
    text: "the second group ... has mean(y_dist) ~ 0.4-2.7 and only 0-15% of the membranes flipping"
    paper: "every cell is either 100% flipped with mean y_dist < 0.05, or <= 15% flipped with mean y_dist in [0.4, 2.7]"
    check: table1_two_groups
    args: {small: 0.05, lo: 0.4, hi: 2.7, pct_max: 15}
    compare: "true"
  - id: monotone_flipping
    where: "sec. 4, table I"
    text: "without exception, flipping is more likely to occur at large T0, large R3, and large A"
    paper: 0
    check: table1_monotonicity_violations
    compare: exact
  - id: n_initial_shapes
    where: "sec. 4 (the conclusions say 30; 2 x 3 x 3 = 18)"
    text: "steady shapes ... that we then use as the initial membrane shapes"
    paper: 18
    check: n_initial_shapes
    compare: exact
  - id: T0_star
    where: "sec. 3, fig. 4"
    text: "y_defl = 0 when T0 is greater than or equal to the threshold value for instability (T0 ~ 1.7)"
    paper: 1.7
    check: T0_threshold
    args: {ydefl_zero: 1.0e-3}
    compare: {abs: 0.15}
  - id: steady_drag_zero
    where: "sec. 3 (D'Alembert)"
    text: "The numerically computed drag force ... is approximately zero"
    paper: 0.0
    check: max_steady_drag_ratio
    compare: {le: 0.02}
  - id: les_grows_with_A
    where: "sec. 3, fig. 6"
    text: "the contribution from the leading-edge suction component is larger at larger angles of attack"
    paper: 0
    check: les_monotonicity_violations
    compare: exact
  - id: lift_R3_10_above_100
    where: "sec. 3, fig. 6"
    text: "The lift forces with R3 = 10 are larger than those with R3 = 100 (particularly at T0 << 1)"
    paper: "lift(R3 = 10) > lift(R3 = 100) at T0 = 0.01 for A = 5, 10, 20"
    check: lift_R3_order
    args: {T0: 0.01}
    compare: "true"
  - id: slack_C15_never_flips
    where: "sec. 7"
    text: "with C = 1.5 ... membranes that do not flip in any case"
    paper: 0
    check: n_flipped_slack
    args: {chord: 1.5}
    compare: exact
  - id: slack_C19_flips_eventually
    where: "sec. 7, fig. 16"
    text: "the slack membrane starts to oscillate, before eventually flipping"
    paper: 4
    check: n_flipped_slack
    args: {chord: 1.9}
    compare: exact
  - id: n_table1_cells_agree
    where: "table I"
    text: "Table I's 36 cells (each also listed above)"
    paper: 36
    check: n_table1_agree
    compare: exact
  - id: overshoot_flips
    where: "sec. 6.3, fig. 14, conclusions"
    text: "This overshoot parameter, in all but one example, caused the non-flipped membranes to flip"
    paper: 1
    check: n_not_flipped
    args: {R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: 0, sigma_min: 0.2}
    compare: exact
  - id: overshoot_T0_1_flips
    where: "sec. 6.3, fig. 15"
    text: "membranes now flip even when sigma = 0"
    paper: 0
    check: n_not_flipped
    args: {R3: 100, T0: 1.0, A: 5, tack_time: 10, xi: 0, R1_in: [0.1, 10], sigma_min: 0}
    compare: exact
  # --- statements about individual figures (runs.csv rows with these parameters)
  - id: fig07a
    where: "sec. 5, fig. 7(a)"
    text: "(a) ... did not flip"
    paper: 0
    check: n_flipped_where
    args: {R1: 0.1, R3: 10, T0: 1, A: 5, tack_time: 10, xi: 0}
    compare: exact
  - id: fig07b
    where: "sec. 5, fig. 7(b)"
    text: "(b) ... did not flip"
    paper: 0
    check: n_flipped_where
    args: {R1: 10, R3: 10, T0: 0.1, A: 10, tack_time: 10, xi: 0}
    compare: exact
  - id: fig07d
    where: "sec. 5, fig. 7(d)"
    text: "(d) ... did flip"
    paper: 1
    check: n_flipped_where
    args: {R1: 10, R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: -0.2}
    compare: exact
  - id: fig07e
    where: "sec. 5, fig. 7(e)"
    text: "(e) ... did flip"
    paper: 1
    check: n_flipped_where
    args: {R1: 0.01, R3: 10, T0: 1, A: 10, tack_time: 10, xi: 0}
    compare: exact
  - id: fig09a_never_flips
    where: "sec. 5.1, fig. 9(a)"
    text: "the membrane does not flip after tacking for any of the R1 values"
    paper: 0
    check: n_flipped_where
    args: {R1: [1, 10, 100], R3: 10, T0: 1, A: 5, tack_time: 10, xi: 0}
    compare: exact
  - id: fig09d_always_flips
    where: "sec. 5.1, fig. 9(d)"
    text: "In this case, the membrane flips for any of the R1 values"
    paper: 3
    check: n_flipped_where
    args: {R1: [1, 10, 100], R3: 10, T0: 1, A: 10, tack_time: 10, xi: 0}
    compare: exact
  - id: fig10_A5
    where: "sec. 5.2, fig. 10(a)"
    text: "At A = 5 deg the only membrane that flips is the one with both R3 and T0 large"
    paper: 1
    check: n_flipped_where
    args: {R1: 0.01, R3: [10, 100], T0: [0.1, 1], A: 5, tack_time: 80, xi: 0}
    compare: exact
  - id: fig10_A10
    where: "sec. 5.2, fig. 10(b)"
    text: "A = 10 deg yields membranes that now flip when either R3 or T0 is large"
    paper: 3
    check: n_flipped_where
    args: {R1: 0.01, R3: [10, 100], T0: [0.1, 1], A: 10, tack_time: 80, xi: 0}
    compare: exact
  - id: fig10_A20
    where: "sec. 5.2, fig. 10(c)"
    text: "In panel (c) with A = 20 deg all membranes flip"
    paper: 4
    check: n_flipped_where
    args: {R1: 0.01, R3: [10, 100], T0: [0.1, 1], A: 20, tack_time: 80, xi: 0}
    compare: exact
  - id: fig11a_order
    where: "sec. 6.1, fig. 11(a)"
    text: "t_i{20} < t_i{10} < t_i{5} for i = 1, 2, 3"
    paper: true
    check: flip_time_order
    args: {vary: A, R1: 10, R3: 100, T0: 1, A: [5, 10, 20], tack_time: 80, xi: 0.2}
    compare: "true"
  - id: fig11b_order
    where: "sec. 6.1, fig. 11(b)"
    text: "t_i{20} < t_i{10} < t_i{5} for i = 1, 2, 3"
    paper: true
    check: flip_time_order
    args: {vary: A, R1: 10, R3: 100, T0: 1, A: [5, 10, 20], tack_time: 10, xi: -0.2}
    compare: "true"
  - id: fig14_sigma0_never_flips
    where: "sec. 6.3, fig. 14 column 1"
    text: "membranes that with sigma = 0 do not flip"
    paper: 0
    check: n_flipped_where
    args: {R1: [0.01, 0.1, 1, 10], R3: 100, T0: 0.01, A: 5, tack_time: 10, xi: 0, sigma: 0}
    compare: exact
  - id: fig15a_t1
    where: "sec. 6.3, fig. 15(a)"
    text: "t1 is 5% smaller for sigma = 0.2"
    paper: 0.2
    check: fastest
    args: {vary: sigma, measure: t1, R1: 0.1, R3: 100, T0: 1, A: 5, tack_time: 10, xi: 0, sigma: [0, 0.2, 0.4, 0.6]}
    compare: exact
  - id: fig15a_t2
    where: "sec. 6.3, fig. 15(a)"
    text: "t2 and t3 are indeed smallest with sigma = 0.4"
    paper: 0.4
    check: fastest
    args: {vary: sigma, measure: t2, R1: 0.1, R3: 100, T0: 1, A: 5, tack_time: 10, xi: 0, sigma: [0, 0.2, 0.4, 0.6]}
    compare: exact
  - id: fig15b_t1
    where: "sec. 6.3, fig. 15(b)"
    text: "the membrane without overshoot (sigma = 0) flips earliest ... according to all three flip time measures"
    paper: 0.0
    check: fastest
    args: {vary: sigma, measure: t1, R1: 10, R3: 100, T0: 1, A: 5, tack_time: 10, xi: 0, sigma: [0, 0.2, 0.4, 0.6]}
    compare: exact
