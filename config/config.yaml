# Every physical and numerical parameter of every table and figure, at the paper's values.
# A rule reruns when, and only when, the sections it reads change (see Snakefile).

# Section 2.1: Table 1 and Figure 3 (experimental data and the capstan equation (1)).
experiment:
  raw_data: data/table1_raw.csv   # raw repeats and the printed means of Table 1
  contact_angle_deg: 63.5         # theta = 127*pi/360 rad, the arm phantom's arc of contact

# Section 2.3: membrane dragged over the rigid surface of revolution; Figures 4-7 (engineer M).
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
    variant: derived      # derived | printed (the component forms and (10) as printed)
    friction: law8        # law8 (direction of the displacement, (8)) | kinetic (against v)
    gauge: t0_corner      # t0_corner | t0_max | t0_mean | t0_centre: which u2 on dw_T0 is fixed
    gauge_offset: 0.0     # the value it is fixed to (the paper enforces u2|dw_T0 <= 0)
    eps: 1.0e-6           # regularisation (6)-(7) (|u| ~ 1e-3); see the eps study in the notebook
    balance: equations    # equations (balance row + slack) | none (discrete compatibility)
    symmetric: true       # solve on x1 in (0, l/2) with symmetry rows on x1 = l/2
    grids: [[9, 13], [17, 25], [33, 49]]   # (n1, n2) sequence, spacing halved; the last is
                                           # reported, all three give the Richardson error
    newton_tol: 1.0e-11   # Newton stops when |d nu_F| and max|dU|/max|U| fall below this
    max_iter: 30          # Newton iterations before it raises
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
