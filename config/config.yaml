# Every physical and numerical parameter of every table and figure, at the paper's values.
# A rule reruns when, and only when, the sections it reads change (see Snakefile).

# Section 2.1: Table 1 and Figure 3 (experimental data and the capstan equation (1)).
experiment:
  raw_data: data/table1_raw.csv   # raw repeats and the printed means of Table 1
  contact_angle_deg: 63.5         # theta = 127*pi/360 rad, the arm phantom's arc of contact
  extended:                       # Table 1 read by the belt equation with the fabric's weight
                                  # (results/table1_extended.csv). The source gives none of
                                  # these: assumed, and the first two swept
    densities_gsm: [10.0, 20.0, 30.0, 50.0, 75.0, 100.0]   # nonwoven areal densities
    radii_m: [0.03, 0.04, 0.05, 0.06, 0.08]                # arm phantom radii
    width_m: 0.03                 # the 30 mm strips of the forearm work (Section 1)
    speed_m_s: 0.0                # not given; rho_A V^2 w/T0 <= 3.1e-4 for V <= 0.1 m/s here

# Section 2.3: membrane dragged over the rigid surface of revolution; Figures 4-7.
membrane:
  scene:                  # the paper's baseline (Section 2.3)
    tau0: 1.0             # traction on the edge x2 = -pi/2 (the hanging end)
    tau_max: 1.5          # traction on the edge x2 = 0 (the pulled end)
    c: 0.0                # curvature parameter of phi = r0 - 16 c (x1/l - 1/2)^4; c < r0
    l: 1.0                # width of the contact region, x1 in (0, l)
    r0: 1.0               # radius at the edges x1 = 0, l
    g: 9.81               # acceleration due to gravity
    E: 1000.0             # Young's modulus of the membrane
    nu: 0.25              # Poisson's ratio of the membrane, in (-1, 1/2)
    V: 0.01               # sliding speed
    rho: 0.01             # mass density of the membrane (per unit area)
  numerics:
    variant: derived      # the reading of the tangential operator: derived | printed (the
                          # component forms as printed) | the other readings of
                          # derivations/readings.py (kinetic friction only; forensics)
    closure: derived_balance  # the balance fixing nu_F: derived_balance (compatibility (5)
                          # with the rotation) | eq10_sqrt2 (relation (10) as printed)
    friction: kinetic     # kinetic (Coulomb: against the sliding velocity (0, V/psi2)) |
                          # law8 (direction of the displacement, (8)); see paper/errata.md
    gauge: t0_corner      # t0_corner | t0_max | t0_mean | t0_centre: which u2 on dw_T0 is fixed
    gauge_offset: 0.0     # the value it is fixed to (the paper enforces u2|dw_T0 <= 0)
    eps: 1.0e-6           # regularisation (6)-(7) of law (8) (|u| ~ 1e-3); see the eps study
    balance: equations    # equations (balance row + slack) | none (discrete compatibility)
    symmetric: true       # solve on x1 in (0, l/2) with symmetry rows on x1 = l/2
    accuracy: spectral    # Chebyshev collocation (model/core/chebyshev.py), or finite
                          # differences of accuracy 2 or 4 (work-precision: results/work_precision/)
    grading: [0.0, 0.0]   # finite differences only: s of the sine map clustering the nodes
                          # toward the edges in x1, x2 (0: uniform; [0.8, 0.95] measured best at 4)
    grids: [[33, 17], [41, 21], [49, 25]]  # (n1, n2): collocation, more nodes in both; finite
                          # differences, spacing halved (e.g. [[65, 13], [129, 25], [257, 49]])
    target_error: 1.0e-6  # refine further while the error estimate exceeds this ...
    max_refinements: 1    # ... or the last three grids are not asymptotic, at most this often
    max_relative_error: 0.1  # refuse a nu_F whose error estimate exceeds this fraction of it
    belt_at_c0: true      # c = 0 (kinetic, derived): the belt equation, which the 2-D solver
                          # matches to its discretisation error (< 1e-5 measured)
    newton_tol: 1.0e-11   # Newton stops when |d nu_F| and max|dU|/max|U| fall below this
    max_iter: 30          # Newton iterations before it raises
    reuse_factorisation: true  # chord steps with the stored LU while max|F| falls 10x a step
    max_strain: 0.05      # warn (and say so in the max_strain column) when max|strain| on the
                          # finest grid exceeds this: the model is small-strain elasticity
  variants:               # results/variants/<name>/: overrides of `numerics` (same scans)
    law8:                 # the paper's friction law (8); its singular direction at the gauge
      friction: law8      # limits it to order 1-2: second-order differences on M's coarser
      accuracy: 2         # sequence, no refinement
      grids: [[9, 13], [17, 25], [33, 49]]
      max_refinements: 0
    printed:              # the component forms and relation (10) exactly as printed, by
      variant: printed    # collocation on the grids above
      closure: eq10_sqrt2
  extension:              # "Extending that range yet further to c = -0.02 (not shown)": read
    tau_max: 1.5          # as c = -0.2; values.csv rows extension_*
    c_over_40: [-5, -6, -7, -8]
  paper_grid: [160, 250]  # the paper's grid (n1 x n2) for values.baseline_nu_F_paper_grid
  figure4:
    tau_max: [1.25, 1.30, 1.35, 1.40, 1.45, 1.50, 1.55, 1.60, 1.65, 1.70, 1.75, 1.80, 1.85,
              1.90, 1.95, 2.00]
  figure5:
    tau_max: [1.50, 1.75, 2.00]
    rho: [0.0, 0.003, 0.006, 0.009, 0.012, 0.015, 0.018, 0.021, 0.024, 0.027, 0.030]
  figure6:
    tau_max: [1.50, 1.75, 2.00]
    c_over_40: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]     # c = k/40
  figure7:
    tau_max: [1.50, 1.75, 2.00]
    c_over_40: [-4, -3, -2, -1, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  sensitivity:            # Section 2.3: "varying nu, E and V does not lead to significant changes"
    nu: [0.0, 0.1, 0.2, 0.25, 0.3, 0.4, 0.45]
    E: [250.0, 500.0, 1000.0, 2000.0, 4000.0]
    V: [0.0, 0.01, 0.1, 0.5, 1.0]

# Which computation gives the paper's Figures 6, 7 and 10 (results/forensics/; paper/errata.md).
forensics:
  membrane:               # Section 2.3: Figure 7's scenes (membrane.figure7, which hold Figure
                          # 6's) with every reading of the tangential operator and both closures
    readings: [derived, no_curvature, hodge, componentwise_lb, componentwise_lb_lower,
               typo_only, printed]   # derivations/readings.py
    closures: [derived_balance, eq10_sqrt2]
    own_compatibility: [derived, componentwise_lb, componentwise_lb_lower]
                          # readings that annihilate the rotation, solved also without a
                          # balance row (nu_F from their own discrete compatibility): the
                          # derived one (control) and the componentwise ones. typo_only
                          # annihilates it too; measured once (2026-12-17), its curves then fall
                          # for c != 0 as with either closure
    numerics:             # overrides of membrane.numerics (kinetic friction throughout)
      accuracy: spectral  # collocation, as the figures: errors <= 9.5e-6 (<= 4.6e-3 with
                          # second-order differences on 33x7 -> 257x49, in twice the time;
                          # paper/errata.md)
      grids: [[25, 13], [33, 17], [41, 21]]   # one step coarser than the figures' ...
      target_error: 1.0e-6                    # ... refined once where the error estimate
      max_refinements: 1                      # exceeds this or the sequence does not contract
    closure_numerics:     # per closure, further overrides
      eq10_sqrt2:         # (10)'s sqrt2 fails the baseline criterion at c = 0 by 0.057 (0.1376
        max_refinements: 0  # against 0.195): its curves show the shape only, not refined
    gauge:                # the rigid rotation u2 -> u2 + a: nu_F at these offsets of the gauge
      offsets: [-1.0e-4, 1.0e-4]              # (u2 on dw_T0 ~ -2e-3 ... 0), against offset 0
      tau_max: 1.5
      c_over_40: [-4, 5]
      grid: [33, 17]      # the second grid of the scans
    paper:                # "reproduces the paper": all four criteria (model/membrane/forensics.py)
      tau_max: 1.5        # the baseline scene (c = 0, membrane.scene otherwise)
      baseline_nu_F: 0.195  # Section 2.3
      rho0_nu_F: 0.258      # the rho -> 0 limit, Section 2.3
      tolerance: 0.001
      minimum_c: [0.075, 0.175]   # Figure 6's minimum "around c = 1/8"
  foundation:             # Section 3.3: readings of Figures 9-10 over figure9's a0 sweep
    uniform_grids: [[10, 30], [20, 60]]   # [n_x_contact, n_theta_contact] of the uniform
                          # second-order grid (theta_width null, foundation_stretch [1, 1],
                          # n_r from the x-spacing): the paper's "modestly fine grid", two sizes
    grid_study_table: null  # the grid study's table (set by the rules), whose scenes for
                          # Figures 9-10 are the ends of figure9's sweep (thickest, thinnest):
                          # their solves on its grids are read, not solved again (null: solved
                          # here), for the sign of each trend with thickness on every grid

# Section 3.3: shell-membrane on the elastic foundation with static friction; Figures 8-10
# Paper's values; model/foundation/.
foundation:
  scene:                  # fixed for all experiments (Section 3.3)
    nu_F: 1.0             # coefficient of friction of Hypothesis 1, > 0
    h: 0.001              # shell thickness, > 0
    a: 1.0                # outer radius of the foundation = radius of the shell
    ell: 0.25             # contact region x in (-ell, ell), theta in (-pi/2, 0); ell < L
    L: 0.5                # foundation x in (-L, L); L/ell an integer (edges on nodes)
    E: 1000.0             # Young's modulus of the shell
    nu: 0.25              # Poisson's ratio of the shell, in (-1, 1/2)
    nu_bar: 0.0           # Poisson's ratio of the foundation, in (-1, 1/2)
    tau0: 1.0             # traction on the edge theta = -pi/2
    tau_max: 2.0          # traction on the edge theta = 0; tau_max >= tau0
    E_bar: 10.0           # Young's modulus of the foundation (Figures 9, 10)
    a0: 0.25              # inner radius of the foundation (Figure 8); a0 < a
  figure8:
    E_bar: [10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 90.0, 100.0]
  figure9:
    a0: [0.25, 0.30, 0.35, 0.40, 0.45, 0.50, 0.55, 0.60, 0.65, 0.70, 0.75]   # 5/20 ... 15/20
  figure10:
    a0: [0.25, 0.30, 0.35, 0.40, 0.45, 0.50, 0.55, 0.60, 0.65, 0.70, 0.75]
  numerics:
    n_x_contact: 16       # grid intervals across [-ell, ell] (L/ell times as many across [-L, L])
    n_theta_contact: 60   # grid intervals across [-pi/2, 0]; clustered: N_theta = 8/3 60 + 1 = 161
    theta_width: 1.0e-5   # theta-grid clustered at theta = -pi/2, 0 down to spacings ~ this,
                          # spectral d/dtheta (model/core/theta_grid.py); null: uniform theta,
                          # finite differences, N_theta = 4 n_theta_contact
    n_r: 61               # r-nodes (null: an r-spacing close to the mean x-spacing)
    foundation_stretch: [256.0, 131072.0]  # geometric grading, largest/smallest spacing, in x
                          # toward +-ell and in r toward a; paper/errata.md, Section 3.3 (the
                          # grid before 2026-12-22: [256.0, 16384.0], r 8x coarser at r = a)
    x_symmetric: true     # solve for x -> -x symmetric loads only (tested against the full solve)
    limiting_variant: derived   # derived | printed: limiting-equilibrium rows (paper/errata.md)
    newton_rtol: 1.0e-10  # Newton step |dy|/|y| (the paper's |1 - |u_m+1|/|u_m|| < 1e-10)
    newton_max_iterations: 40   # semismooth Newton steps (bonded solve included) before raising
    friction_rtol: 1.0e-10      # g > tol max|u| joins, lambda < -tol max|lambda| leaves the
                                # limiting set
    cycle_multiplier_rtol: 1.0e-2  # a two-cycle of nodes at the limit is frozen limiting and
                                   # accepted if their lambda >= -this max|lambda| (measured on
                                   # the figure grid: see paper/errata.md)
    mixed_precision_n: 2500     # Newton matrices of at least this many rows: a float32 LU refined
                                # in float64 (model/core/refined_lu.py; the grid study's finest
                                # grids, 3050-3146 rows); null: float64 LU (design decisions)
    band_fraction: 0.1    # converging measure: omega less a band of 1/10 of each side's extent
    balance_rtol: 0.01    # refuse a grid on which the shell's edge forces differ from the
                          # traction passed to the foundation plus the limiting zone's share by
                          # more than this fraction of them (figure grid: 0.13-0.40 %, errata)
  grid_study:             # one scene per figure (Figure 8: the last Ē; Figures 9, 10: the first
    figure8:              # and last a0); sequences through the figure grid; a grid is
      theta:              # [n_x_contact, n_theta_contact] or numerics overrides (paper/errata.md)
        - {n_theta_contact: 30, theta_width: 4.0e-5}
        - {n_theta_contact: 60, theta_width: 1.0e-5}
        - {n_theta_contact: 120, theta_width: 2.5e-6}
      x: [[16, 60], [24, 60], [32, 60]]
      r: [{n_r: 41}, {n_r: 61}, {n_r: 81}]
      x_edge: &x_edge     # x-edge layers added at a fixed grading ratio (2.1-2.2 per node):
        - {n_x_contact: 16, foundation_stretch: [256.0, 131072.0]}   # smallest x-spacing
        - {n_x_contact: 24, foundation_stretch: [4096.0, 131072.0]}  # 5.3e-4, 3.2e-5, 2.0e-6,
        - {n_x_contact: 32, foundation_stretch: [65536.0, 131072.0]} # largest 0.13 throughout
    figure9:
      theta:
        - {n_theta_contact: 30, theta_width: 4.0e-5}
        - {n_theta_contact: 60, theta_width: 1.0e-5}
        - {n_theta_contact: 120, theta_width: 2.5e-6}
      x: [[16, 60], [24, 60], [32, 60]]
      r: [{n_r: 41}, {n_r: 61}, {n_r: 81}]
      x_edge: *x_edge
      width: &width [{theta_width: 1.6e-4}, {theta_width: 4.0e-5}, {theta_width: 1.0e-5},
                     {theta_width: 2.5e-6}]   # the clustering alone, at N_theta = 161
    figure10:             # the same grids as figure9's, at the other end of the sweep
      theta:
        - {n_theta_contact: 30, theta_width: 4.0e-5}
        - {n_theta_contact: 60, theta_width: 1.0e-5}
        - {n_theta_contact: 120, theta_width: 2.5e-6}
      x: [[16, 60], [24, 60], [32, 60]]
      r: [{n_r: 41}, {n_r: 61}, {n_r: 81}]
      x_edge: *x_edge
      width: *width
  fields_dir: null        # directory for per-scene fields (.npz), "{figure}" replaced by the
                          # figure name; null: none (set by the rules)

# Run time against error (benchmarks/work_precision.py -> results/work_precision/): timings of
# this machine, so benchmarks, not regression data.
work_precision:
  repeats: 3              # a solve's time: the median of this many, single-threaded
  membrane:
    scenes:               # overrides of membrane.scene (and of numerics.friction)
      barrel: {tau_max: 2.0, c: 0.1}
      saddle: {tau_max: 1.5, c: -0.1}
      law8:               # (8) converges at order 1-2 only: its reference is second order,
        tau_max: 1.5        # and only the finite differences are compared on it. Not
        c: 0.0              # monotone, so the finest value +- the last change (9.8e-5);
        friction: law8      # 1025 x 193 (59 s) gave 0.2037329, 5.9e-5 from it (2026-12-22)
        methods: [p2, p4]
        reference: {accuracy: 2, grids: [[129, 25], [257, 49], [513, 97]]}  # p2's, reused
                          # (513 x 97, the reference itself, solved once, not timed)
    methods:              # scheme (accuracy, grading) and grid sequence: finite differences
      p2: {accuracy: 2, grids: [[33, 7], [65, 13], [129, 25], [257, 49], [513, 97]]}  # halving
      p4: {accuracy: 4, grids: [[25, 7], [49, 13], [97, 25], [193, 49]]}
      p4_graded: {accuracy: 4, grading: [0.8, 0.95], grids: [[33, 9], [65, 17], [129, 33]]}
      spectral: {accuracy: spectral, grids: [[17, 9], [25, 13], [33, 17], [41, 21], [49, 25],
                                             [65, 33]]}   # collocation: more nodes in both
    reference: {accuracy: spectral, grids: [[65, 33], [81, 41], [97, 49]]}  # the finest value
  foundation:
    scenes:               # one scene of each figure: overrides of foundation.scene
      figure8: {E_bar: 100.0}
      figure9: {a0: 0.25}
      figure10: {a0: 0.5}
    methods:
      clustered:          # the figure grid's theta-grid (numerics overrides per grid)
        grids:
          - {n_theta_contact: 15, theta_width: 1.6e-4}
          - {n_theta_contact: 30, theta_width: 4.0e-5}
          - {n_theta_contact: 60, theta_width: 1.0e-5}
      uniform:            # uniform theta, finite differences (N_theta = 4 n_theta_contact)
        grids:
          - {n_theta_contact: 15, theta_width: null}
          - {n_theta_contact: 30, theta_width: null}
          - {n_theta_contact: 60, theta_width: null}
    reference:            # Richardson limit in theta
      grids:
        - {n_theta_contact: 30, theta_width: 4.0e-5}
        - {n_theta_contact: 60, theta_width: 1.0e-5}
        - {n_theta_contact: 120, theta_width: 2.5e-6}

# The stability stress suite (results/stress/; model/membrane/stress.py,
# model/foundation/stress.py): every parameter swept to its extremes, one at a time from the
# scenes above; each scene must end in a checked result or a named error (README).
stress:
  membrane:
    paths:                # every sweep runs on each: the scene's c, and the numerics' belt_at_c0
      belt: {c: 0.0, belt_at_c0: true}           # c = 0 by the belt equation
      2d_cylinder: {c: 0.0, belt_at_c0: false}   # c = 0 by the 2-D solver, checked against it
      2d_barrel: {c: 0.025, belt_at_c0: false}   # c = 1/40 by the 2-D solver
    sweeps:               # membrane.scene entries, each swept alone
      tau_max: [1.0001, 1.05, 1.5, 3.0, 5.0, 10.0]
      rho: [0.0, 0.01, 0.1, 1.0]                 # 0, the paper's, 10x and 100x
      V: [0.0, 0.01, 1.0, 5.0, 9.0, 20.0, 30.0]   # f3 = 0 at the hanging end at V = 10 (rho V^2 = tau0)
      E: [10.0, 100.0, 1000.0, 1.0e+5, 1.0e+7]
      nu: [-0.99, -0.5, 0.0, 0.25, 0.45, 0.4999]
    capstan_tau_max: [1.0001, 1.05, 1.5, 3.0, 5.0, 10.0]   # at rho = 0, V = 0 (capstan limit)
    grids:                # membrane.numerics overrides on the 2-D paths, exactly these grids
                          # (no refinement). Collocation: the coarsest allowed (n >= 5) ...
      - {accuracy: spectral, grids: [[5, 5], [7, 7], [9, 9]]}
      - {accuracy: spectral, grids: [[33, 17], [41, 21], [49, 25]]}   # membrane.numerics.grids
      - {accuracy: spectral, grids: [[49, 25], [65, 33], [81, 41]]}   # ... to 4x its nodes.
                          # Second-order differences: the coarsest allowed (n1 >= 7 odd, n2 >= 5)
      - {accuracy: 2, grids: [[7, 5], [13, 9], [25, 17]]}
      - {accuracy: 2, grids: [[7, 9], [13, 17], [25, 33]]}
      - {accuracy: 2, grids: [[17, 5], [33, 9], [65, 17]]}
      - {accuracy: 2, grids: [[65, 13], [129, 25], [257, 49]]}
      - {accuracy: 2, grids: [[41, 63], [81, 125], [161, 249]]}    # to the paper's 160 x 250 ...
      - {accuracy: 2, grids: [[81, 125], [161, 249], [321, 497]]}  # ... and 4x its nodes
      - {accuracy: 4, grids: [[13, 7], [25, 13], [49, 25]]}        # fourth order, uniform ...
      - {accuracy: 4, grading: [0.8, 0.95], grids: [[33, 9], [65, 17], [129, 33]]}  # ... graded
    c: [-0.2, -0.1, 0.0, 0.025, 0.1, 0.225, 0.5, 0.8, 0.9, 0.99, 0.999]  # 2-D solver, r0 = 1
  foundation:
    refinement:           # foundation.numerics overrides tried in turn, the next only where the
      - {n_theta_contact: 30, theta_width: 4.0e-5, n_r: 41}  # force balance refuses the grid:
      - {}                # the grid study's coarsest grid (33 x 81 x 41), then the figure grid
    sweeps:               # foundation.scene entries, each swept alone
      E_bar: [1.0, 10.0, 100.0, 1000.0, 10000.0]
      a0: [0.25, 0.5, 0.75, 0.9, 0.99, 0.999]
      nu_F: [0.001, 0.01, 0.1, 1.0, 10.0, 100.0, 1000.0]
      tau_max: [1.0, 1.5, 2.0, 5.0, 10.0]       # from tau_max = tau0
      h: [0.0001, 0.001, 0.01, 0.1]
    grids:                # the paper's scene on these: the coarsest the solver allows in x, theta,
      - {n_x_contact: 4}  # r and all three (the grid study checks its own grids' solves)
      - {n_theta_contact: 3}
      - {n_r: 4}
      - {n_x_contact: 4, n_theta_contact: 3, n_r: 4}

# The correction chart nu_F / mu_capstan (results/chart/; model/membrane/chart.py): the
# membrane of Section 2 over the tension ratio R = tau_max/tau0, the weight parameter
# beta = rho g r0/tau0 and the curvature c, per arc of contact theta (mu_capstan = ln(R)/theta);
# the scene tau0 = r0 = 1, rho = beta/g, E, nu, V, l and g of membrane.scene, membrane.numerics.
chart:
  arcs_deg: [90.0, 63.5]  # arcs of contact theta in degrees: the paper's pi/2 and Table 1's
                          # arm phantom, 127 pi/360 (experiment.contact_angle_deg)
  level: coarse           # which set of axes below the workflow computes
  safety_factor: 2.0      # stated error of nu_F: this x the largest holdout difference + the
                          # largest solve error of the nodes (holdouts sample, not bound, it)
  numerics:               # overrides of membrane.numerics for the chart's solves: the grid
    max_refinements: 0    # sequence only (solve error <= 4.1e-7 measured on the coarse
                          # chart by collocation, against 1.2e-3 - 1.8e-3 interpolated)
  coarse:                 # 48 nodes per arc, 32 of them 2-D solves (both arcs: 31 s on 2 cores)
    ratio: [1.2, 1.5, 2.0, 3.0]     # R > 1 + beta sin(theta), else the weight alone carries
                                    # the tension (InadmissibleScene, and so the queries near)
    beta: [0.0, 0.05, 0.1, 0.15]    # 0.098 is the paper's scene (rho = 0.01, g = 9.81)
    c: [-0.1, 0.0, 0.1]
    chunk_size: 8         # nodes per job (results/chart/chunks/arc<deg>_<i>.csv)
    holdouts:             # (R, beta, c) off the nodes, solved directly: the measured error
      - [1.35, 0.025, -0.05]
      - [1.75, 0.125, 0.05]
      - [2.5, 0.075, -0.05]
      - [1.75, 0.025, 0.05]
  full:                   # 192 nodes per arc, 160 2-D solves (both arcs: 124 s on 2 cores)
    ratio: [1.2, 1.3, 1.4, 1.5, 1.75, 2.0, 2.5, 3.0]
    beta: [0.0, 0.05, 0.1, 0.15]
    c: [-0.1, -0.05, 0.0, 0.05, 0.1, 0.15]
    chunk_size: 8
    holdouts:
      - [1.25, 0.025, -0.075]
      - [1.45, 0.125, 0.025]
      - [2.25, 0.075, -0.025]
      - [1.6, 0.025, 0.125]
      - [2.75, 0.125, 0.075]
