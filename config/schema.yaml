# JSON Schema of config/config.yaml: types, ranges, required keys and allowed values, checked
# once at the door: by Snakemake when it parses the workflow (Snakefile: validate) and by
# `python -m model run` (model/core/config.py), which also checks what a schema cannot say
# (finite numbers, a < b between fields, halving grid sequences). A misspelt key is an error
# (additionalProperties: false). A section may be absent (a rule passes its job only the
# entries it reads); inside a section, what the models need is required: nothing falls back
# to a built-in default.
$schema: "https://json-schema.org/draft/2020-12/schema"
description: Every physical and numerical parameter of every table and figure.
type: object
additionalProperties: false
$defs:
  positive: {type: number, exclusiveMinimum: 0}
  non_negative: {type: number, minimum: 0}
  poisson: {type: number, exclusiveMinimum: -1, exclusiveMaximum: 0.5}
  numbers: {type: array, minItems: 1, items: {type: number}}
  sweep: {type: array, items: {type: number}, description: "values of a sweep (may be empty)"}
  membrane_grids:
    description: "(n1, n2) node counts, spacing halved from one to the next"
    type: array
    minItems: 3
    items: {type: array, minItems: 2, maxItems: 2, items: {type: integer, minimum: 5}}
  membrane_numerics:
    type: object
    additionalProperties: false
    properties:
      variant: {enum: [derived, printed, no_curvature, hodge, componentwise_lb,
                       componentwise_lb_lower, typo_only],
                description: "the reading of the tangential operator (derivations/readings.py)"}
      closure: {enum: [derived_balance, eq10_sqrt2],
                description: "the balance fixing nu_F: compatibility (5), or (10) as printed"}
      friction: {enum: [kinetic, law8], description: "friction against the sliding velocity, or law (8)"}
      gauge: {enum: [t0_corner, t0_max, t0_mean, t0_centre], description: "which u2 on dw_T0 is fixed"}
      gauge_offset: {type: number, description: "the value it is fixed to"}
      eps: {$ref: "#/$defs/positive", description: "regularisation (6)-(7) of law (8)"}
      balance: {enum: [equations, none], description: "the global balance row, or none"}
      symmetric: {type: boolean, description: "solve on half the width with symmetry rows"}
      accuracy: {enum: [2, 4, spectral], description: "order of the finite differences and the quadrature, or Chebyshev collocation"}
      grading: {type: array, minItems: 2, maxItems: 2,
                items: {type: number, minimum: 0, exclusiveMaximum: 1},
                description: "s of the sine map clustering the nodes toward the edges in x1, x2 (0: uniform)"}
      grids: {$ref: "#/$defs/membrane_grids"}
      target_error: {$ref: "#/$defs/non_negative", description: "refine while the error exceeds this"}
      max_refinements: {type: integer, minimum: 0, description: "refinements beyond the grids"}
      max_relative_error: {type: number, exclusiveMinimum: 0, maximum: 1,
                           description: "refuse a nu_F whose error estimate exceeds this fraction of it"}
      belt_at_c0: {type: boolean, description: "answer c = 0 by the belt equation"}
      newton_tol: {$ref: "#/$defs/positive", description: "Newton stops below this step"}
      max_iter: {type: integer, minimum: 1, description: "Newton iterations before it raises"}
      reuse_factorisation: {type: boolean, description: "chord steps with the stored LU"}
      max_strain: {$ref: "#/$defs/positive", description: "warn when max|strain| exceeds this (small-strain theory)"}
  reading: {enum: [derived, printed, no_curvature, hodge, componentwise_lb,
                   componentwise_lb_lower, typo_only]}
  membrane_sequence:
    type: object
    additionalProperties: false
    required: [accuracy, grids]
    properties:
      accuracy: {enum: [2, 4, spectral]}
      grading: {type: array, minItems: 2, maxItems: 2,
                items: {type: number, minimum: 0, exclusiveMaximum: 1}}
      grids: {type: array, minItems: 3,
              items: {type: array, minItems: 2, maxItems: 2, items: {type: integer, minimum: 5}}}
  chart_level:
    description: "the chart's axes (each ascending), its chunking and its holdouts"
    type: object
    additionalProperties: false
    required: [ratio, beta, c, chunk_size, holdouts]
    properties:
      ratio: {type: array, minItems: 2, items: {type: number, exclusiveMinimum: 1},
              description: "tension ratios R = tau_max/tau0 (> 1)"}
      beta: {type: array, minItems: 2, items: {$ref: "#/$defs/non_negative"},
             description: "weight parameters beta = rho g r0/tau0"}
      c: {type: array, minItems: 2, items: {type: number, exclusiveMaximum: 1},
          description: "curvature parameters c (< r0 = 1)"}
      chunk_size: {type: integer, minimum: 1, description: "nodes per workflow job"}
      holdouts:
        description: "(R, beta, c) points off the nodes, solved directly to measure the error"
        type: array
        minItems: 1
        items: {type: array, minItems: 3, maxItems: 3, items: {type: number}}
  foundation_sequence:
    type: object
    additionalProperties: false
    required: [grids]
    properties:
      grids: {type: array, minItems: 1, items: {$ref: "#/$defs/foundation_numerics"}}
  foundation_numerics:
    type: object
    additionalProperties: false
    properties:
      n_x_contact: {type: integer, minimum: 3, description: "grid intervals across [-ell, ell] (even for x_symmetric)"}
      n_theta_contact: {type: integer, minimum: 3, description: "grid intervals across [-pi/2, 0]"}
      theta_width: {description: "clustered theta-grid width; null: uniform theta",
                    oneOf: [{type: "null"}, {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}]}
      n_r: {description: "r-nodes; null: spacing near the x-spacing",
            oneOf: [{type: "null"}, {type: integer, minimum: 4}]}
      foundation_stretch:
        description: "largest/smallest spacing of the geometric grading in x and r"
        type: array
        minItems: 2
        maxItems: 2
        items: {type: number, minimum: 1}
      x_symmetric: {type: boolean, description: "solve for x -> -x symmetric loads only"}
      limiting_variant: {enum: [derived, printed], description: "limiting-equilibrium rows"}
      newton_rtol: {$ref: "#/$defs/positive", description: "Newton step |dy|/|y| to stop"}
      newton_max_iterations: {type: integer, minimum: 1, description: "semismooth Newton steps"}
      friction_rtol: {$ref: "#/$defs/positive", description: "tolerance of the friction condition"}
      cycle_multiplier_rtol: {$ref: "#/$defs/non_negative", description: "accepted multiplier of a two-cycle"}
      mixed_precision_n: {description: "Newton matrices of this many rows or more: float32 LU refined in float64; null: float64 LU",
                          oneOf: [{type: "null"}, {type: integer, minimum: 1}]}
      band_fraction: {type: number, minimum: 0, exclusiveMaximum: 0.5, description: "edge band left out of omega"}
      balance_rtol: {$ref: "#/$defs/positive", description: "refuse a grid whose force balance fails by more"}
properties:
  forensics:
    description: Which computation gives the paper's Figures 6, 7 and 10 (results/forensics/).
    type: object
    additionalProperties: false
    properties:
      membrane:
        type: object
        additionalProperties: false
        required: [readings, closures, own_compatibility, numerics, closure_numerics, gauge,
                   paper]
        properties:
          readings: {type: array, minItems: 1, items: {$ref: "#/$defs/reading"}}
          closures: {type: array, minItems: 1, items: {enum: [derived_balance, eq10_sqrt2]}}
          own_compatibility: {type: array, items: {$ref: "#/$defs/reading"}}
          numerics: {$ref: "#/$defs/membrane_numerics"}
          closure_numerics:
            type: object
            additionalProperties: {$ref: "#/$defs/membrane_numerics"}
          gauge:
            type: object
            additionalProperties: false
            required: [offsets, tau_max, c_over_40, grid]
            properties:
              offsets: {$ref: "#/$defs/numbers"}
              tau_max: {$ref: "#/$defs/positive"}
              c_over_40: {type: array, minItems: 1, items: {type: integer}}
              grid: {type: array, minItems: 2, maxItems: 2, items: {type: integer, minimum: 5}}
          paper:
            type: object
            additionalProperties: false
            required: [tau_max, baseline_nu_F, rho0_nu_F, tolerance, minimum_c]
            properties:
              tau_max: {$ref: "#/$defs/positive"}
              baseline_nu_F: {$ref: "#/$defs/positive"}
              rho0_nu_F: {$ref: "#/$defs/positive"}
              tolerance: {$ref: "#/$defs/positive"}
              minimum_c: {type: array, minItems: 2, maxItems: 2, items: {type: number}}
      foundation:
        type: object
        additionalProperties: false
        required: [uniform_grids, grid_study_table]
        properties:
          uniform_grids:
            type: array
            minItems: 1
            items: {type: array, minItems: 2, maxItems: 2, items: {type: integer, minimum: 2}}
          grid_study_table:
            description: "the grid study's table, its Figures 9-10 solves read; null: solved"
            type: [string, "null"]
  work_precision:
    description: Run time against error (benchmarks/work_precision.py).
    type: object
    additionalProperties: false
    required: [repeats, membrane, foundation]
    properties:
      repeats: {type: integer, minimum: 1}
      membrane:
        type: object
        additionalProperties: false
        required: [scenes, methods, reference]
        properties:
          scenes: {type: object, additionalProperties: {type: object}}
          methods:
            type: object
            additionalProperties: {$ref: "#/$defs/membrane_sequence"}
          reference: {$ref: "#/$defs/membrane_sequence"}
      foundation:
        type: object
        additionalProperties: false
        required: [scenes, methods, reference]
        properties:
          scenes: {type: object, additionalProperties: {type: object}}
          methods:
            type: object
            additionalProperties: {$ref: "#/$defs/foundation_sequence"}
          reference: {$ref: "#/$defs/foundation_sequence"}
  experiment:
    description: Section 2.1, Table 1 and Figure 3.
    type: object
    additionalProperties: false
    required: [raw_data, contact_angle_deg]
    properties:
      raw_data: {type: string, minLength: 1, description: "CSV of the raw repeats"}
      contact_angle_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 360,
                          description: "arc of contact, degrees"}
      extended:
        description: "Table 1 under the belt equation with the fabric's weight: the assumed,
          swept rig parameters the source does not give"
        type: object
        additionalProperties: false
        required: [densities_gsm, radii_m, width_m, speed_m_s]
        properties:
          densities_gsm: {type: array, minItems: 1, items: {$ref: "#/$defs/non_negative"},
                          description: "fabric areal densities (g/m^2)"}
          radii_m: {type: array, minItems: 1, items: {$ref: "#/$defs/positive"},
                    description: "cylinder radii (m)"}
          width_m: {$ref: "#/$defs/positive", description: "strip width (m)"}
          speed_m_s: {type: number, description: "pulling speed (m/s)"}
  membrane:
    description: Section 2.3, the membrane on a rigid surface of revolution (Figures 4-7).
    type: object
    additionalProperties: false
    required: [scene, numerics]
    properties:
      scene:
        type: object
        additionalProperties: false
        required: [tau0, tau_max, c, l, r0, g, E, nu, V, rho]
        properties:
          tau0: {$ref: "#/$defs/positive", description: "traction on x2 = -pi/2"}
          tau_max: {$ref: "#/$defs/positive", description: "traction on the pulled edge x2 = -pi/2 + arc (> tau0)"}
          arc: {type: number, exclusiveMinimum: 0, maximum: 3.141592653589793, description: "arc of contact in radians (default pi/2: x2 in (-pi/2, 0))"}
          c: {type: number, description: "curvature parameter (< r0)"}
          l: {$ref: "#/$defs/positive", description: "width of the contact region"}
          r0: {$ref: "#/$defs/positive", description: "radius at the edges"}
          g: {$ref: "#/$defs/non_negative", description: "acceleration due to gravity"}
          E: {$ref: "#/$defs/positive", description: "Young's modulus"}
          nu: {$ref: "#/$defs/poisson", description: "Poisson's ratio"}
          V: {type: number, description: "sliding speed"}
          rho: {$ref: "#/$defs/non_negative", description: "mass density per unit area"}
      numerics:
        allOf:
          - $ref: "#/$defs/membrane_numerics"
          - required: [variant, closure, friction, gauge, gauge_offset, eps, balance, symmetric,
                       accuracy, grading,
                       grids,
                       target_error, max_refinements, max_relative_error, belt_at_c0,
                       newton_tol, max_iter, reuse_factorisation, max_strain]
      variants:
        description: "results/variants/<name>/: overrides of numerics"
        type: object
        additionalProperties: {$ref: "#/$defs/membrane_numerics"}
      extension:
        type: object
        additionalProperties: false
        required: [tau_max, c_over_40]
        properties:
          tau_max: {$ref: "#/$defs/positive"}
          c_over_40: {type: array, minItems: 1, items: {type: integer}}
      paper_grid: {type: array, minItems: 2, maxItems: 2, items: {type: integer, minimum: 5}}
      figure4:
        type: object
        additionalProperties: false
        required: [tau_max]
        properties: {tau_max: {$ref: "#/$defs/numbers"}}
      figure5:
        type: object
        additionalProperties: false
        required: [tau_max, rho]
        properties: {tau_max: {$ref: "#/$defs/numbers"}, rho: {$ref: "#/$defs/numbers"}}
      figure6: &curvature_scan
        type: object
        additionalProperties: false
        required: [tau_max, c_over_40]
        properties:
          tau_max: {$ref: "#/$defs/numbers"}
          c_over_40: {type: array, minItems: 1, items: {type: integer}}
      figure7: *curvature_scan
      sensitivity:
        type: object
        additionalProperties: false
        required: [nu, E, V]
        properties: {nu: {$ref: "#/$defs/numbers"}, E: {$ref: "#/$defs/numbers"},
                     V: {$ref: "#/$defs/numbers"}}
  foundation:
    description: Section 3.3, the shell-membrane on the elastic foundation (Figures 8-10).
    type: object
    additionalProperties: false
    required: [scene, numerics]
    properties:
      scene:
        type: object
        additionalProperties: false
        required: [nu_F, h, a, ell, L, E, nu, nu_bar, tau0, tau_max, E_bar, a0]
        properties:
          nu_F: {$ref: "#/$defs/positive", description: "coefficient of friction"}
          h: {$ref: "#/$defs/positive", description: "shell thickness"}
          a: {$ref: "#/$defs/positive", description: "outer radius"}
          ell: {$ref: "#/$defs/positive", description: "half-length of the contact region"}
          L: {$ref: "#/$defs/positive", description: "half-length of the foundation"}
          E: {$ref: "#/$defs/positive", description: "Young's modulus of the shell"}
          nu: {$ref: "#/$defs/poisson", description: "Poisson's ratio of the shell"}
          nu_bar: {$ref: "#/$defs/poisson", description: "Poisson's ratio of the foundation"}
          tau0: {$ref: "#/$defs/positive", description: "traction on theta = -pi/2"}
          tau_max: {$ref: "#/$defs/positive", description: "traction on theta = 0 (>= tau0)"}
          E_bar: {$ref: "#/$defs/positive", description: "Young's modulus of the foundation"}
          a0: {$ref: "#/$defs/positive", description: "inner radius (< a)"}
      numerics:
        allOf:
          - $ref: "#/$defs/foundation_numerics"
          - required: [n_x_contact, n_theta_contact, theta_width, n_r, foundation_stretch,
                       x_symmetric, limiting_variant, newton_rtol, newton_max_iterations,
                       friction_rtol, cycle_multiplier_rtol, mixed_precision_n, band_fraction,
                       balance_rtol]
      figure8:
        type: object
        additionalProperties: false
        required: [E_bar]
        properties:
          E_bar: {$ref: "#/$defs/numbers"}
          numerics: {$ref: "#/$defs/foundation_numerics"}
      figure9: &scan_a0
        type: object
        additionalProperties: false
        required: [a0]
        properties:
          a0: {$ref: "#/$defs/numbers"}
          numerics: {$ref: "#/$defs/foundation_numerics"}
      figure10: *scan_a0
      grid_study:
        description: "figure -> sequence name -> grids ([n_x_contact, n_theta_contact] or numerics overrides)"
        type: object
        propertyNames: {enum: [figure8, figure9, figure10]}
        additionalProperties:
          type: object
          additionalProperties:
            type: array
            minItems: 2
            items:
              oneOf:
                - {type: array, minItems: 2, maxItems: 2, items: {type: integer, minimum: 2}}
                - $ref: "#/$defs/foundation_numerics"
      fields_dir: {description: "directory for per-scene fields; null: none",
                   oneOf: [{type: "null"}, {type: string}]}
  stress:
    description: The stability stress suite (results/stress/), each sweep one parameter alone.
    type: object
    additionalProperties: false
    properties:
      membrane:
        type: object
        additionalProperties: false
        required: [paths, sweeps, capstan_tau_max, grids, c]
        properties:
          paths:
            description: "name -> the scene's c and the numerics' belt_at_c0"
            type: object
            minProperties: 1
            additionalProperties:
              type: object
              additionalProperties: false
              required: [c, belt_at_c0]
              properties: {c: {type: number}, belt_at_c0: {type: boolean}}
          sweeps:
            description: "membrane.scene entry -> its values"
            type: object
            additionalProperties: false
            properties:
              tau0: {$ref: "#/$defs/sweep"}
              tau_max: {$ref: "#/$defs/sweep"}
              l: {$ref: "#/$defs/sweep"}
              r0: {$ref: "#/$defs/sweep"}
              g: {$ref: "#/$defs/sweep"}
              E: {$ref: "#/$defs/sweep"}
              nu: {$ref: "#/$defs/sweep"}
              V: {$ref: "#/$defs/sweep"}
              rho: {$ref: "#/$defs/sweep"}
          capstan_tau_max: {$ref: "#/$defs/sweep", description: "tau_max at rho = V = 0"}
          grids:
            description: "membrane.numerics overrides, each a grid sequence (and its scheme)"
            type: array
            items: {$ref: "#/$defs/membrane_sequence"}
          c: {$ref: "#/$defs/sweep", description: "curvature parameters, on the 2-D solver"}
      foundation:
        type: object
        additionalProperties: false
        required: [refinement, sweeps, grids]
        properties:
          refinement:
            description: "foundation.numerics overrides tried in turn where the force balance fails"
            type: array
            minItems: 1
            items: {$ref: "#/$defs/foundation_numerics"}
          sweeps:
            description: "foundation.scene entry -> its values"
            type: object
            additionalProperties: false
            properties:
              nu_F: {$ref: "#/$defs/sweep"}
              h: {$ref: "#/$defs/sweep"}
              a: {$ref: "#/$defs/sweep"}
              ell: {$ref: "#/$defs/sweep"}
              L: {$ref: "#/$defs/sweep"}
              E: {$ref: "#/$defs/sweep"}
              nu: {$ref: "#/$defs/sweep"}
              nu_bar: {$ref: "#/$defs/sweep"}
              tau0: {$ref: "#/$defs/sweep"}
              tau_max: {$ref: "#/$defs/sweep"}
              E_bar: {$ref: "#/$defs/sweep"}
              a0: {$ref: "#/$defs/sweep"}
          grids:
            description: "foundation.numerics overrides: grids besides foundation.grid_study's"
            type: array
            items: {$ref: "#/$defs/foundation_numerics"}
  chart:
    description: The correction chart nu_F / mu_capstan (results/chart/), per arc of contact.
    type: object
    additionalProperties: false
    required: [arcs_deg, level, safety_factor, numerics]
    properties:
      arcs_deg:
        description: "arcs of contact theta in degrees, mu_capstan = ln(R)/theta"
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0, maximum: 180}
      level: {enum: [coarse, full], description: "which set of axes the workflow computes"}
      safety_factor: {type: number, minimum: 1,
                      description: "stated error: this x the largest holdout difference + the solve error"}
      numerics: {$ref: "#/$defs/membrane_numerics",
                 description: "overrides of membrane.numerics for the chart's solves"}
      coarse: {$ref: "#/$defs/chart_level"}
      full: {$ref: "#/$defs/chart_level"}
