# The numerical-method decisions of the pipeline, one entry each: what was tried, what was
# measured, and why the project adopted it or not. docs/decisions.py renders them as the
# site's "Design decisions" page.
#
# `tried` and `why` are prose (no number typed into them: tests/test_prose_numbers.py). The
# rows of `measured` are recorded measurements: the value as measured when the decision was
# made, `how` it was measured (command, grid, repeats) and `when`. Most compare code that is
# no longer in the pipeline, so they cannot be recomputed from results/; what the pipeline
# runs today is measured on the Performance page.
#
# entry: key, title, section (paper section), adopted (true/false), tried, measured (list of
# {measure, result, against, how, when}), why.

- key: collocation
  title: Chebyshev collocation for the membrane's 2-D solves
  section: "2.3"
  adopted: true
  tried: >-
    Second-order finite differences on the grid sequence that reached the refinement target
    (the default before), fourth-order differences on uniform and on graded nodes, and
    Chebyshev collocation (Chebyshev–Gauss–Lobatto nodes in both directions, barycentric
    derivatives, Clenshaw–Curtis quadrature for the balance, a dense LU), each on the six
    Section 2.3 products.
  measured:
    - measure: the six Section 2.3 products from scratch
      result: "collocation: 13.7 s (12.6–14.3 s)"
      against: "second-order differences: 27.7 s (24.6–30.1 s)"
      how: "benchmarks/membrane_products.py: snakemake --cores 2 on their CSVs, medians of 3, both in one run"
      when: 2026-12-22
    - measure: largest error estimate of a 2-D ν_F (law (8) apart)
      result: "collocation: 4.6e-7"
      against: "second-order differences: 7.5e-5"
      how: the same runs
      when: 2026-12-22
    - measure: "collocation at c = 0 against the belt equation (exact there)"
      result: "difference 1.3e-11, estimate 1.0e-10 (33×17 → 41×21 → 49×25)"
      against: ""
      how: tests/test_membrane_solver.py
      when: 2026-12-22
  why: >-
    Half the run time for errors smaller by more than two orders of magnitude. The
    error falls algebraically because of the corners where a traction edge meets a free edge,
    so the estimate is the larger of the last two differences of the sequence rather than a
    Richardson extrapolation. Law (8) keeps second-order differences: its friction direction
    is discontinuous, which no high-order scheme helps.

- key: fourth_order
  title: Fourth-order finite differences, selectable but not the default
  section: "2.3"
  adopted: false
  tried: >-
    Fourth-order stencils and quadrature panels derived by SymPy (derivations/stencils.py), on
    uniform nodes and on nodes clustered toward the edges by a smooth sine map, in the
    work–precision study against second-order differences.
  measured:
    - measure: barrel scene (τ_max = 2, c = 0.1)
      result: "fourth order on 97×25: error 4.9e-7 in 0.43 s"
      against: "second order on 513×97: 2.3e-6 in 4.1 s"
      how: "work–precision study, single-threaded solves, medians of 3"
      when: 2026-12-17
    - measure: saddle scene (τ_max = 1.5, c = −0.1)
      result: "fourth order on 193×49: 3.4e-6 in 1.6 s"
      against: "second order on 513×97: 9.0e-6 in 2.7 s"
      how: the same study
      when: 2026-12-17
    - measure: "its error estimate against the belt equation at c = 0 (stress suite)"
      result: "short by 1.9× (uniform 13×7 → 49×25) and 4.5× (graded)"
      against: ""
      how: results/stress/membrane.csv, the grids sweep
      when: 2026-12-22
  why: >-
    Faster than second order for the same error, but its observed order falls toward two
    below an error of about one in a million (the corners limit it), and its error estimates
    fell short of the true error. The estimate now uses order two on uniform nodes; no
    product uses fourth order, and collocation is faster still.

- key: order_cap
  title: "Richardson error estimates: the observed order capped at the scheme's"
  section: "2.3"
  adopted: true
  tried: >-
    The Richardson error with the observed order of the last three grids, against the same
    with the order capped at the scheme's (two, or four), checked against the belt equation
    at c = 0, where the exact answer is known.
  measured:
    - measure: "second order at c = 0, 65×13 → 257×49: estimate against error"
      result: "capped at order 2: 3.41e-6 against 3.32e-6"
      against: "observed order 2.07: 3.20e-6 against 3.32e-6 (short)"
      how: results/stress/membrane.csv
      when: 2026-12-17
  why: >-
    An observed order above the scheme's is pre-asymptotic (same-sign higher-order terms),
    and with it the estimate fell short of the error. Capping raised the estimates of the
    rows observed above order two and left every ν_F as it was.

- key: stretched_grid
  title: A second-order grid stretched toward the membrane's edges
  section: "2.3"
  adopted: false
  tried: >-
    Finite differences on a grid whose spacing shrinks linearly toward the edges of x¹,
    where the profile's curvature is largest.
  measured: []
  why: >-
    It helped barrels and not saddles, so it did not shorten the grid sequence the figures
    need; collocation later removed the question.

- key: colamd_sharing
  title: One sparse LU column order shared between the scenes of a scan
  section: "2.3"
  adopted: false
  tried: >-
    Computing COLAMD's fill-reducing column order once per grid and reusing it for every
    scene of a c-scan, when the forensic study spent most of its time in sparse LUs
    (second-order differences).
  measured:
    - measure: one factorisation at 129×25 and 257×49
      result: "1.07–1.59× faster (three runs; 1.17–1.24× in two), the same fill, ν_F identical to the bit"
      against: COLAMD per factorisation
      how: benchmarks/lu_ordering.py
      when: 2026-12-22
    - measure: one scan of 13 scenes
      result: 1.03–1.06× faster
      against: COLAMD per factorisation
      how: "benchmarks/lu_ordering.py, medians of 5 and 7 alternating runs"
      when: 2026-12-22
  why: >-
    A few per cent per scan does not pay for the code, and collocation's dense LU, which
    the forensic study now uses, has no ordering to share.

- key: forensic_collocation
  title: The membrane's forensic study by collocation
  section: "2.3"
  adopted: true
  tried: >-
    The study of the readings of the printed tangential operator (every reading, closure and
    scene of Figure 7) by collocation instead of second-order differences.
  measured:
    - measure: the whole study, single-threaded
      result: "collocation (25×13 → 33×17 → 41×21, → 49×25 where needed): 88.2 s, errors ≤ 9.5e-6"
      against: "second order (33×7 → 65×13 → 129×25, → 257×49): 183.3 s, errors ≤ 4.6e-3"
      how: "benchmarks/forensic_numerics.py, medians of 3 alternating runs in one process"
      when: 2026-12-22
    - measure: what it changed
      result: "ν_F moved by at most 4.2e-4; no criterion, verdict or place of a minimum changed"
      against: ""
      how: the study's tables before and after
      when: 2026-12-22
  why: >-
    Twice as fast with errors smaller by orders of magnitude. The second-order estimates had
    fallen short in some rows whose differences fell faster than second order, which the
    collocation study shows.

- key: residual_overhead
  title: Less Python overhead in evaluating the generated residuals
  section: "2.3"
  adopted: true
  tried: >-
    Checking each operator's per-node parameters once per operator instead of at every
    evaluation, and caching the finite-difference node sets per grid.
  measured:
    - measure: the membrane's forensic study
      result: 78.7 s
      against: 88.7 s
      how: "python -m model run forensics/membrane, one thread, medians of 3 alternating runs; tables byte-identical"
      when: 2026-12-22
    - measure: the membrane's stress suite
      result: 46.8 s
      against: 46.9 s
      how: one run each
      when: 2026-12-22
  why: >-
    An eighth of the study's time for the same bytes; it does not help where the solves
    dominate.

- key: script_job_configs
  title: Each job's configuration file written by a script job, not a run block
  section: workflow
  adopted: true
  tried: >-
    Writing results/config/<job>.json from Snakemake `script:` jobs instead of `run:`
    blocks (Snakemake reads the whole Snakefile again for every `run:` job).
  measured:
    - measure: the six Section 2.3 products from scratch
      result: 23.5 s
      against: 36.8 s
      how: "benchmarks/membrane_products.py, snakemake --cores 2, medians of 3"
      when: 2026-12-22
  why: >-
    Every data job waits for its configuration file, so each `run:` job's start-up was on
    the critical path.

- key: gmres
  title: GMRES instead of a dense LU in the foundation's semismooth Newton steps
  section: "3.3"
  adopted: false
  tried: >-
    Each Newton step's dense LU (about a fifth of a figure-grid solve) replaced by GMRES
    preconditioned with the previous step's LU.
  measured:
    - measure: condition number of the reduced matrix at the converged solution
      result: 6.5e14 (2-norm)
      against: ""
      how: "Figure 9's a₀ = 1/4, figure grid"
      when: 2026-12-22
    - measure: backward error reached
      result: GMRES stalls at 1e-11 to 1e-13
      against: "the LU: 1e-19 to 1e-18"
      how: the same scene, nine Newton steps
      when: 2026-12-22
    - measure: steps saved
      result: "at most one LU in nine (only the last step, on an unchanged limiting map, converges: 2 iterations, 12 ms)"
      against: "80–110 ms per LU"
      how: the same scene
      when: 2026-12-22
  why: >-
    Wherever the limiting map changed the GMRES steps were off the LU's by one part in a
    thousand to ten thousand, so the iteration would follow another path, for one LU saved
    at best.

- key: warm_start
  title: Warm-starting a scan of the foundation from the previous scene
  section: "3.3"
  adopted: false
  tried: >-
    Starting each scene of Figure 8's scan from the previous scene's load and limiting map
    (`ContactSolver.solve(start=...)`) instead of from the bonded solve.
  measured:
    - measure: "Figure 8's ten scenes, one thread"
      result: "10.8 s and 10.9 s (3–6 Newton steps per scene)"
      against: "19.4 s and 16.4 s from the bonded solve (8–11 steps)"
      how: two runs each; four scenes in benchmarks/skips.py
      when: 2026-12-22
    - measure: what it changed
      result: "from Ē = 30 on it ends at another discrete KKT point: ‖u‖ moved by 7.3–8.4e-5, the shear resultant by 5.5–6.0e-5 (relative)"
      against: "one mirrored pair of nodes bonded instead of limiting"
      how: the same runs; both solutions meet the discrete KKT conditions with strict signs
      when: 2026-12-22
  why: >-
    The move is far below the grid error, but a scene's value would then depend on which
    scene was solved before it. Every scene is solved from the bonded solve, so the same
    scene gives the same value in every product and process.

- key: clustered_theta
  title: A clustered θ-grid with a spectral derivative for the foundation
  section: "3.3"
  adopted: true
  tried: >-
    Uniform θ-grids with second-order differences (which decouple the foundation into
    Fourier modes), refined as far as the machine's memory allowed, with the shell on a
    graded subset of the θ-nodes, against a θ-grid clustered at the loaded edges whose spectral
    θ-derivative keeps the decoupling into (x, r) mode problems through its eigenvectors.
  measured:
    - measure: "the uniform 20 × 480 grid refined in all directions (to 40 × 960)"
      result: "‖u‖ changed by 11.8 % (Ē = 100), 3.4 % (a₀ = ¼), 2.8 % (a₀ = ½)"
      against: ""
      how: "the grid study of the time (28 min, 11 GB)"
      when: 2026-12-13
    - measure: "Figures 8–10's data, snakemake --cores 2"
      result: "clustered 16 × 60 (33 × 161 × 61): 48.3 s"
      against: "uniform 20 × 480: 112.7 s"
      how: "benchmarks/foundation_benchmark.py, medians of 3"
      when: 2026-12-15
  why: >-
    The edges of ω are singular lines that need geometric grading down to about the
    shell's thickness in every direction, θ included, and a uniform θ-grid cannot grade.
    The clustered grid converges where the uniform grid did not, in less than half the time.

- key: r_grading
  title: "The foundation's r-grading: 131072 : 1 toward r = a"
  section: "3.3"
  adopted: true
  tried: >-
    The figure grid's first r-spacing made eight times finer at the same number of r-nodes
    (131072 : 1 instead of 16384 : 1), checked against a grid finer in every direction.
  measured:
    - measure: "‖u‖ of the figure grid against 49 × 321 × 81, Ē = 100, a₀ = ¼"
      result: "−0.19 %"
      against: "−0.70 % with 16384 : 1"
      how: "single solves, OPENBLAS_NUM_THREADS=1"
      when: 2026-12-22
    - measure: "Figures 9 and 10's data job"
      result: 40.6 s
      against: 39.8 s
      how: "the command alone, medians of 3"
      when: 2026-12-22
    - measure: "grading further (3.2e8 : 1 on 121 nodes)"
      result: "the semismooth Newton stalls at Ē = 100"
      against: ""
      how: single solve
      when: 2026-12-22
  why: >-
    The highest θ-modes decay within a short distance of r = a, so the first r-spacing must
    follow the smallest θ-spacing. The finer spacing costs nothing at the same number of
    nodes and brings the figure grid within a fifth of a per cent of the finer grid.

- key: x_sequence
  title: "The grid study's x-sequence: 16, 24, 32 intervals"
  section: "3.3"
  adopted: true
  tried: >-
    The x-refinement of the grid study through 16, 24 and 32 intervals across ω instead of
    16, 30 and 60.
  measured:
    - measure: time of the x-sequence
      result: 14–24 s per figure
      against: "n_x = 60: 50–61 s per solve, over half of the study's time"
      how: the grid study's solve times
      when: 2026-12-22
  why: >-
    At a fixed stretch the x-changes do not settle into an order either way; the x-edge
    sequence, which refines the edge layer, measures that direction.

- key: theta_clusterings
  title: Other clusterings of the θ-nodes
  section: "3.3"
  adopted: false
  tried: >-
    Putting other fractions of the θ-nodes on ω̄ (three sevenths to five elevenths), and a
    fixed clustering amplitude with a cosine term taking up the fraction.
  measured:
    - measure: "‖u‖ at about 161 θ-nodes"
      result: at most 0.3 % closer to the limit
      against: the figure grid's clustering
      how: single solves
      when: 2026-12-22
  why: >-
    At a fixed number of θ-nodes the number controls the error, not the clustering; the gain
    did not justify another parameter.

- key: spline_quadrature
  title: Cubic-spline quadrature of the foundation's norms
  section: "3.3"
  adopted: false
  tried: >-
    Integrating u² with cubic splines in x and θ instead of the trapezoidal rule, to see
    whether the x-edge layer's slow convergence was the quadrature's.
  measured:
    - measure: "‖u‖, and its convergence in θ (161 → 241 → 321 → 481 nodes)"
      result: "shifted by up to 0.7 %; changes +0.66, +0.25, +0.13 %"
      against: "trapezoidal: +0.47, +0.18, +0.085 %"
      how: "Ē = 10, a₀ = ¼, single solves"
      when: 2026-12-22
  why: >-
    It leaves the convergence as it is: the slow convergence is the solution's, not the
    quadrature's.

- key: figure_grid_size
  title: "The foundation's figure grid is not refined further"
  section: "3.3"
  adopted: true
  tried: >-
    Finer figure grids that would resolve the x-edge layer and θ to a quarter of a per cent.
  measured:
    - measure: "x-edge layer to 0.25 %: n_x = 24 with 4096 : 1"
      result: 4–8 s per solve
      against: "the figure grid: 2–3× less"
      how: the grid study's solve times
      when: 2026-12-22
    - measure: "θ to 0.25 %: about 321 θ-nodes"
      result: 10–13 s per solve
      against: ""
      how: the grid study's solve times
      when: 2026-12-22
  why: >-
    Neither fits the time of the figures' data; the figure grid is within a fifth of a per
    cent of a grid finer in every direction (its errors partly cancel), and the errata say
    so where a conclusion depends on it.

- key: two_cycle_rule
  title: "Degenerate nodes: a two-cycle frozen with the nodes limiting"
  section: "3.3"
  adopted: true
  tried: >-
    On finer grids some nodes at the edge of the limiting zone change sides at every
    semismooth Newton step. The rule freezes such a two-cycle with the nodes limiting and
    accepts the solve only if the multiplier violation is at most
    `cycle_multiplier_rtol` of the largest multiplier; the tables report `cycle_nodes` and
    `multiplier_violation` for every scene.
  measured:
    - measure: largest violation on the uniform 20 × 480 grid
      result: "4.9e-3 of max λ (4 scenes)"
      against: "the tolerance 1e-2"
      how: Figures 8–10's scenes
      when: 2026-12-13
    - measure: grids where it does not hold
      result: "Figure 8's scan refused on 33 × 65 × 41 (1.16e-2) and 33 × 81 × 41 (1.66e-2)"
      against: "the tolerance 1e-2"
      how: single scans
      when: 2026-12-15
  why: >-
    The discrete complementarity problem (finite differences, not a variational
    discretisation) has no exact solution with strict signs at those nodes. The rule reports
    what it does; a finite-element discretisation of the constraint would be the remedy.

- key: shared_responses
  title: The foundation's mode responses shared between scenes and readings
  section: "3.3"
  adopted: true
  tried: >-
    The mode responses of symmetric loads kept and synthesised at x ≤ 0 only; cached per
    foundation (ν̄, a₀, a, L, ℓ at Ē = 1) instead of per scene; each truncation depth's
    fill-reducing order kept per sparsity pattern; the forensic whole-surface reading
    synthesised from the solve's own responses.
  measured:
    - measure: "Figures 9 and 10"
      result: 34.8 s
      against: 40.9 s
      how: "python -m model run, one thread, medians of 3 alternating runs; outputs byte-identical"
      when: 2026-12-22
    - measure: forensics/foundation
      result: 88.7 s
      against: 111.8 s
      how: one run each
      when: 2026-12-22
    - measure: stress/foundation
      result: 37.9 s
      against: 49.3 s
      how: medians of 3 alternating runs
      when: 2026-12-22
  why: >-
    The responses depend on the foundation only, not on the shell's parameters, so a sweep
    of ν_F, τ_max or h need not solve them again; every output stays byte-identical.

- key: reduced_solve
  title: The foundation reduced to ω through its θ-modes
  section: "3.3"
  adopted: true
  tried: >-
    The monolithic sparse Newton solve of the whole discrete system against the reduced
    solve (the foundation's responses per θ-mode, the shell's rows on ω), which gives the
    same solution to round-off (tests/test_contact.py).
  measured:
    - measure: "the paper's scene on 9 × 33 × 7, the smallest grid both can solve"
      result: "reduced: 0.145 s"
      against: "monolithic: 28.9 s (a ratio of 200)"
      how: medians of 3
      when: 2026-12-15
  why: >-
    Dense in θ, the monolithic solve cannot reach the figure grid at all.

- key: grid_study_in_stress
  title: The foundation's stress suite no longer solves the grid study's grids
  section: "3.3"
  adopted: true
  tried: >-
    The grid study checks its own solves (the friction condition, and the force balance in
    its column `balance_resolved`), so the stress suite's sweep of the paper's scene over the
    grid study's grids was dropped.
  measured:
    - measure: the foundation stress suite
      result: "37.9 s (python -m model run stress/foundation, one thread, median of 3)"
      against: "185 s (its regression test in the single-process suite, one run)"
      how: not back to back; the two runs differ in threads too
      when: 2026-12-22
  why: >-
    The same checks ran twice.

- key: grid_study_in_forensics
  title: The forensic trends read the grid study's solves of the sweep's ends
  section: "3.3"
  adopted: true
  tried: >-
    The forensic study of Figures 9–10 solved the thickest and the thinnest foundation of the
    a₀ sweep on every grid of the grid study, which solved the same thickest foundation on the
    same grids for Figure 9 and a middle one for Figure 10. Figure 10's grid study moved to
    the thinnest foundation, with Figure 9's width sequence, and the forensic study reads both
    ends from the grid study's table (`forensics.foundation.grid_study_table`, checked against
    `foundation.grid_study` row by row), solving only what the table lacks.
  measured:
    - measure: "the forensic study's solves on the grid study's grids, per family (the rest: the figure grid's readings and the uniform grids)"
      result: "165 s of its 228 s job (the figure-grid family 39 s, the uniform grids the rest)"
      against: "the grid study's jobs, which solve the thickest end on the same grids: 67–83 s each"
      how: "model.foundation.forensics._task per family, one process, OPENBLAS_NUM_THREADS=1, one run; the job time from a fresh reproduction's logs/benchmarks/"
      when: 2026-12-25
    - measure: results/forensics/foundation.csv read from the grid study's table
      result: "every row and value equal to the table solved by the forensic job itself (largest relative difference 0)"
      against: the previous fresh reproduction's table
      how: "snakemake --cores 2, both tables compared by pandas"
      when: 2026-12-25
  why: >-
    The same solves ran in two jobs. Reading them makes the forensic job wait for the grid
    study, which the job priorities already run before it; Figure 10's error bars now come
    from the other end of the sweep, and the site's verdicts were the same either way.

- key: law8_reference
  title: "The work–precision reference grid is not timed as a method's"
  section: "2.3"
  adopted: true
  tried: >-
    The reference's finest grid (law (8)'s second order) solved once, for the reference only, instead of also timed three times as a method's grid, whose error is
    zero by construction.
  measured:
    - measure: "that grid's solves (513×97)"
      result: one solve
      against: "three solves of 8.1 s each, for a point that could not be drawn"
      how: counted
      when: 2026-12-22
  why: >-
    A point whose error is zero by construction measures nothing.

- key: chart_level
  title: "The correction chart's coarse level as the default"
  section: "2.3"
  adopted: true
  tried: >-
    The chart on its coarse level (`chart.level: coarse`) and on the full level, which has
    four times the nodes in four times the chunks.
  measured:
    - measure: "snakemake --cores 2 chart, both arcs"
      result: "coarse: 31 s, stated error 2.3e-3 (90°) and 3.5e-3 (63.5°)"
      against: "full: 124 s (second-order nodes)"
      how: one run each
      when: 2026-12-21
    - measure: the holdouts' largest difference in ν_F
      result: "full: 9e-5"
      against: "coarse: 1.8e-3 (second-order nodes, solve error ≤ 5.9e-4)"
      how: the chart's interpolation_error.csv
      when: 2026-12-22
  why: >-
    The coarse chart's stated error is well below the scatter of a tensometer's repeats, in a
    quarter of the time; the full level is one setting away for a reader who needs it.

- key: superlu_mode_solves
  title: "SuperLU for the foundation's mode solves"
  section: "3.3"
  adopted: true
  tried: >-
    The per-mode sparse solves of the foundation's responses (`model.foundation.mode_responses`:
    per θ-mode one real system on the (x, r) grid, folded to x ≤ 0 and truncated in r for the
    high modes, with the load columns of the x-symmetric sources) by the multifrontal solvers
    PARDISO (through pypardiso, with its analysis once per sparsity pattern, and as pypardiso
    calls it) and MUMPS (Debian's sequential library through pymumps), against SciPy's SuperLU
    in the solver's own fill-reducing order with diagonal pivots. The systems were recorded
    from `TruncatedModeSolver.solve` at Ē = 1, each solver factoring every one and solving
    for all its columns; the table, with the machine and BLAS kernels of every row, is
    `benchmarks/results/mode_solvers.csv`.
  measured:
    - measure: "PARDISO, its analysis once per sparsity pattern"
      result: "8.9× SuperLU's time on the figure grid, 4.7× on the grid study's finest θ-grid, 3.1× on its finest x-grid"
      against: SuperLU in the same run
      how: "benchmarks/mode_solvers.py, OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1, three runs in turn, medians, the machine shared"
      when: 2026-12-25
    - measure: "PARDISO as pypardiso calls it (analysis and factorization of every matrix)"
      result: "53× SuperLU's time on the figure grid"
      against: SuperLU in the same run
      how: one run
      when: 2026-12-25
    - measure: "MUMPS 5.5"
      result: "2.0×, 1.3× and 1.8× SuperLU's time on the same three grids"
      against: SuperLU in the same run
      how: the same runs
      when: 2026-12-25
    - measure: the solutions
      result: "every one within 4e-10 of SuperLU's, relative to its size"
      against: "SuperLU's own, equal to the untruncated solve to round-off (tests/test_foundation_solver.py)"
      how: the same runs
      when: 2026-12-25
  why: >-
    These are small two-dimensional systems: SuperLU factors one in tens of milliseconds in an
    order chosen once per truncation depth, and the multifrontal solvers' per-call costs
    (analysis, memory, MKL's threading layer) exceed what their factorization saves at this
    size. No multifrontal solver is a dependency and there is no switch to select one. To be
    revisited if the mode matrices grow by an order of magnitude (a 3-D foundation without
    the θ-modes, or much finer (x, r) grids), where multifrontal factorization pays.

- key: mixed_precision_lu
  title: "A float32 LU refined in float64 for the foundation's large Newton systems"
  section: "3.3"
  adopted: true
  tried: >-
    Every semismooth Newton step of the reduced problem solves a dense system with the Newton
    matrix K, by its float64 LU. Instead: the LU of a float32 copy of K equilibrated by powers
    of two (exact in binary), refined in float64 against the unscaled K until the
    componentwise backward error of the step is below a fixed bound, else the float64 LU
    after all (`model.core.refined_lu`), from `foundation.numerics.mixed_precision_n` rows
    on. Timed against the float64 LU on Figure 9's scene on the grid study's grids, the LU
    alone and the whole solve from cold caches, the two alternating, with every measure of
    the figure tables both ways; and the figure-grid products both ways with the threshold
    below the figure grid's size.
  measured:
    - measure: "LU and solve alone, the bonded and the converged Newton matrix"
      result: "mixed 1.42–1.61× faster on 3050 and 3146 rows, 1.44–1.48× on 2318, 1.35–1.45× on 1586, 1.17–1.18× on 806"
      against: "the float64 LU in the same run (a first run, the machine more loaded: 1.42–1.63× on 3050 and 3146 rows, 1.26–1.34× on 1586)"
      how: "benchmarks/mixed_precision_lu.py --repeats 7 --lu-repeats 7, OPENBLAS_NUM_THREADS=1, medians of 7 alternating, the machine shared (benchmarks/results/mixed_precision_lu.csv)"
      when: 2026-12-25
    - measure: componentwise backward error of the step
      result: "mixed 6.3e-16 … 5.1e-14 (bound 1e-13), in 3–5 corrections, no fallback"
      against: "float64 LU 1.0e-10 … 4.7e-7 (partial pivoting on the unscaled K: cond 1.7e11 and 6.5e14 on the figure grid, 6.2e5 and 6.6e5 after the scaling)"
      how: the same runs
      when: 2026-12-25
    - measure: "whole solve on the grid study's finest grids (θ 120, x 32, x_edge 32)"
      result: "mixed 1.41×, 1.20×, 1.17× faster; the time in the linear solves 2.28×, 1.63×, 1.46× smaller"
      against: "float64 LU; the first run (medians of 5): 1.18×, 1.18×, 0.99×, the linear solves 1.34×, 1.50×, 1.44×"
      how: "benchmarks/mixed_precision_lu.py (benchmarks/results/mixed_precision_solves.csv)"
      when: 2026-12-25
    - measure: "the same, a third run with both cores busy with other jobs (medians of 3)"
      result: "whole solves 1.03×, 0.93×, 1.84× (noise); the linear solves 1.12–1.32× smaller on the finest grids, 1.4–2.3× larger on 806–2318 rows; the LU alone 0.99–1.34× on the finest, 0.11–1.14× below"
      against: float64 LU
      how: "benchmarks/mixed_precision_lu.py --repeats 3 --lu-repeats 5, not committed"
      when: 2026-12-25
    - measure: "whole solve on the figure grid (1586 rows), x 24 (2318) and θ 30 (806)"
      result: "mixed 1.14×, 1.23×, 0.99× faster"
      against: "float64 LU; the first run: 1.05× and 0.99× (θ 30 not run)"
      how: the same runs
      when: 2026-12-25
    - measure: "every measure of the figure tables, the grid study's finest grids"
      result: "band norms within 1.0e-10 relative (a₀ = 0.25; 3.3e-10 for a₀ = 0.75, Figure 8's Ē = 100 and Figure 10's a₀ = 0.5 on θ 120), the other norms and resultants within 2.7e-11, the multiplier violation and the force imbalance within 2.8e-12 and 1.9e-12 absolute (a₀ = 0.25); limiting sets equal"
      against: "the tolerances of the outputs that solve these grids: forensic values 1e-8, work–precision values 1e-9 (tests/reference/tolerances.yaml)"
      how: "benchmarks/results/mixed_precision_measures.csv; the other scenes one run of each, both ways"
      when: 2026-12-25
    - measure: "the float64 solve's own answers, one process against another (the same grids)"
      result: "band norms up to 4.7e-10 relative apart, the other norms and resultants 2.7e-11, the force imbalance and multiplier violation 9.7e-9"
      against: "mixed against float64 in one process: 1.6e-10, 3.2e-11, 9.9e-9"
      how: "the float64 columns of two runs of benchmarks/mixed_precision_lu.py"
      when: 2026-12-25
    - measure: "Figures 8–10 and the foundation stress suite on the figure grid, threshold 1500"
      result: "Figure 8's shear_l2_band moved by 1.7e-9 relative (17 % of its tolerance), the other columns by at most 7 % of theirs; the stress suite within 2.3e-11"
      against: "the float64 LU"
      how: "model.core.products.compute both ways (mixed_precision_n 1500 and null), one run"
      when: 2026-12-25
  why: >-
    On the grid study's finest grids the Newton matrices' LU is the largest single cost of a
    solve, and the refined float32 LU takes most of it away while leaving a step whose
    backward error is orders of magnitude below the float64 LU's own; every measure moves by
    a small fraction of the regression tolerances, no more than the float64 solve's answers
    move from one run to the next, the Newton iteration is unchanged, and a step the
    refinement cannot settle is the float64 LU's, so nothing is returned worse. The gain on a
    whole solve depends on the load of this shared machine (with both cores busy it was
    within the noise), but it was never a loss on the finest grids' linear solves. The
    threshold keeps the figure grid and smaller grids on the float64 LU: there the gain on a
    whole solve is small and was not seen in every run, the mixed solve was slower under
    load, and the figure products' band norms would move by a sizeable fraction of their
    tolerance, their references with them.

- key: jacobian_entries
  title: "Newton matrices assembled from the derivatives' own entries"
  section: "2.3 and 3.3"
  adopted: true
  tried: >-
    Every Jacobian block Σ_m diag(∂R/∂jet_m) D_m[nodes, :] (`model.core.operator`) made from
    the entries of D_m at those nodes, cached per grid, derivative and node set. For
    collocation, a derivative along one direction has a row's nodes of that grid line only:
    its entries are added into the dense matrix alone and only the mixed derivative is added
    whole, straight into the bordered Newton matrix (no stacking of blocks), with the
    symmetry rows made once per grid. For the sparse matrices (finite differences, the
    foundation's shell rows), one CSR matrix made at once from every derivative's entries,
    instead of a diagonal product, a sum and a concatenation per jet.
  measured:
    - measure: the membrane's forensic study (collocation)
      result: "62.1 s"
      against: "77.1 s; the tables equal to the bit"
      how: "benchmarks/job_commits.py forensics/membrane forensics/membrane_summary --baseline 528d63f, medians of 3 in turn, the foundation's below running beside it (benchmarks/results/jacobian_entries_membrane.csv)"
      when: 2026-12-25
    - measure: the foundation's forensic study (sparse shell rows)
      result: "63.3 s"
      against: "69.2 s; measures within 2.1e-11 relative, the multiplier violation within 6e-12 absolute (tolerance 1e-10)"
      how: "benchmarks/job_commits.py forensics/foundation forensics/foundation_summary --baseline 528d63f, the same runs (benchmarks/results/jacobian_entries_foundation.csv)"
      when: 2026-12-25
  why: >-
    The same matrices with far less Python and sparse-matrix overhead per Newton step: the
    collocation answers do not change at all, and the sparse ones only in the order in which
    the entries of one row are summed, far inside the regression tolerances.

- key: synthesis_by_theta_node
  title: "Z synthesised one θ-node at a time"
  section: "3.3"
  adopted: true
  tried: >-
    `model.foundation.responses.synthesise` formed the product of the mode responses and the
    θ-modes as one array Yᵀ[(ρ, σ), (j, q)] (303 MB on the grid study's finest x-grid) and
    gathered Z's rows from it in runs of one θ-node's q. Instead: one product per θ-node j
    into a buffer reused for every j, whose row blocks are Z's rows at (ρ, j), copied whole.
  measured:
    - measure: one synthesis on the grid study's finest x-grid (n_x = 65)
      result: "0.48 s"
      against: "0.98 s; Z equal to the bit"
      how: "both functions called in turn in one process on the same responses, medians of 5"
      when: 2026-12-25
    - measure: one synthesis on the figure grid
      result: "0.094 s"
      against: "0.096 s"
      how: the same runs
      when: 2026-12-25
    - measure: the Figures 9-10 data job
      result: "23.5 s"
      against: "23.9 s; the tables equal to the bit"
      how: "benchmarks/job_commits.py figure9 figure10 --baseline 05b5893 --commit 1dfd18c, medians of 3 in turn (benchmarks/results/synthesis_figure9_figure10.csv)"
      when: 2026-12-25
  why: >-
    The same Z without the temporary of all of Y: half the time on the finest grids and a
    third less memory at the synthesis; on the figure grid the product dominates and nothing
    changes.

- key: light_config_writer
  title: "The job-configuration writer imports neither pandas nor numpy"
  section: workflow
  adopted: true
  tried: >-
    `model.core.files` and `model.core.inputs` import pandas and numpy where a table or
    arrays are read or written, not at their top, so that rule job_config's script (which
    writes a text) starts without them. Not adopted: writing the missing configuration files
    while the Snakefile is read, with no job at all. Those files would have no Snakemake
    metadata, so a dry run after a configuration change would plan nothing (Snakemake's
    parameter trigger needs the metadata) while the run reruns the jobs.
  measured:
    - measure: "the 33 job configurations of the default run, from scratch, snakemake --cores 2"
      result: "6.1 s wall, 4.8 s of job time"
      against: "12.9 s wall, 19.0 s of job time"
      how: "worktrees of 05b5893 and of the change, no results/ or .snakemake/, runs interleaved, medians of 3"
      when: 2026-12-25
  why: >-
    Every data job waits for its configuration file, so these jobs open every run of the
    workflow and of the test suite's small workflows.

- key: grid_study_jobs
  title: "The grid study's figures that share a foundation in one job"
  section: "3.3"
  adopted: true
  tried: >-
    One grid-study job per run of consecutive figures whose study scenes stand on the same
    foundation (`model.foundation.job_layout.grid_study_jobs`: Figures 8 and 9, a₀ = 1/4),
    whose second figure reads the first's mode responses from the process's cache, instead
    of one job per figure.
  measured:
    - measure: "the three figures' studies on 2 cores (two jobs: Figures 8-9, Figure 10)"
      result: "119.2 s, 118.4 s"
      against: "136.5 s, 143.8 s with one job per figure; the tables equal to the bit but for solve_s"
      how: "benchmarks/foundation_grid_study.py --figures per job, two processes at a time (xargs -P 2), the layouts in turn, two runs each"
      when: 2026-12-25
  why: >-
    About a sixth less wall time for the same table; Figure 9's solve_s are then times with
    the responses already computed, as the table's docstring says.
