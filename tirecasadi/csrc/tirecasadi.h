/* tirecasadi.h - the C API of tirecasadi (hand-written, stable).
 *
 * Contact pressure of a rolling radial tire with camber (the paper's eqs 1-73).  The
 * coupled problem has nine unknowns z (layout TC_Z_*): the Galerkin coefficients, the
 * standard plane and theta0.  The free-belt ring reaches it through one seam, its
 * response Q(theta0, speed) at the contact end (layout TC_RQ_*), from either
 *   - the condensed ring: a Chebyshev table per tire (built once by tc_prepare), or
 *   - the full finite-difference ring at any node count (tc_solve_full; tc_ring.h).
 *
 * acados-style: every call takes caller-owned memory and returns an int status; nothing
 * is allocated and nothing is global, so one work array per thread makes concurrent
 * calls safe.  Sizes and indices: tirecasadi_layout.h (generated from the one schema).
 *
 * Units: SI.  A parameter vector p = tire parameters (TC_N_TIRE, order TC_TIRE_*), then the
 * operating point op = (load W [N], camber [rad], speed [m/s]) (TC_OP_*).
 */
#ifndef TIRECASADI_H
#define TIRECASADI_H

#include "tirecasadi_layout.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TC_CONVERGED 0      /* converged, and the answer is inside the model's range */
#define TC_NOT_CONVERGED 1  /* Newton stopped above the tolerance, or a singular/non-finite step */
#define TC_BAD_INPUT 2      /* NULL pointer, unknown formulation, non-finite or non-physical input */
#define TC_OUT_OF_RANGE 3   /* outside the model's envelope: converged, but theta0 or speed outside
                               the table, or the short side below TC_SIDE_RATIO_MIN of the long
                               side (load too small for the camber); or not converged with the
                               load outside tc_load_range (no root inside the envelope; the
                               report is NaN then) */

typedef struct {
  int iterations;        /* Jacobian evaluations (the structured solve's linear step counts 1) */
  double residual_norm;  /* infinity norm of the scaled contact rows at the returned z */
} tc_stats;

/* doubles of work for tc_solve, tc_report, tc_pressure, tc_ring_response (per thread) */
long long tc_work_size(void);

/* The tire's derived parameters (TC_DERIVED_* order: D_yy, I, D_z, D_xy, D_ss) computed from
 * their sources by the schema's one rule (tirecasadi.layout.DERIVED, the generated
 * tcg_tire_derived that tirecasadi.Tire uses too), except where override[k] != 0 (override may
 * be NULL: none).  tire_out may be tire.  work: tc_work_size() doubles.  TC_BAD_INPUT on a NULL
 * pointer or a non-finite value. */
int tc_tire_derived(const double *tire, const int *override, double *tire_out, double *work);

/* ------------------------------------------------------------------ formulation codes
 * Every `int formulation` below is a variant code: TC_CONSISTENT or TC_PAPER, plus a field per
 * reading of the printed text a user may switch (derive/layout.py READING_CHOICES; TC_CHOICE_*
 * indexes them): 0 takes the formulation's own choice, TC_VARIANT_WITH_<reading>(index) the
 * choice of that index (tirecasadi_layout.h; e.g. TC_PAPER | TC_VARIANT_WITH_end_condition(
 * TC_END_SLOPE)).  The readings: torque_ends, the number of contact ends whose torque T enters
 * (60) (choices 2, 1; 2 consistent, 1 paper), and end_condition, the ring's third end condition
 * (TC_END_*; continuity consistent, the shear condition (22) paper).  A table depends on the
 * ring's readings (end_condition), not on the contact rows' (torque_ends).  The valid codes and
 * their readings are the schema's table (derive/layout.py variant_table: TC_VARIANT_*_OF).
 */
/* The index of a variant code's choice of reading TC_CHOICE_* (its position in the reading's
 * choices), or -1 if the code or the reading is invalid. */
int tc_variant_choice(int variant, int reading);
/* The values of a variant code's readings that enter the parameter vector (TC_N_READING of them,
 * TC_READING_* order, after the operating point): 0, or -1 if the code is invalid. */
int tc_variant_params(int variant, double *values);
/* The ring's third end condition of a variant code (TC_END_*), or -1 if the code is invalid. */
int tc_end_condition(int variant);
/* ------------------------------------------------------------------ a tire's rules
 * The rules of a tire vector (derive/layout.py TIRE_RULES, docs/model.md "Tire files"), checked in
 * their order up to level TC_TIRE_CHECK_VALUE (the mathematical bounds and the cross rules every
 * tire meets) or TC_TIRE_CHECK_PHYSICAL (also the physical ranges, D inside the belt and the
 * standing-wave floor TC_CRITICAL_SPEED_MIN): returns the first rule broken (TC_TIRE_RULE_*;
 * TC_TIRE_RULE_ok = 0 if every one holds; -1 for a NULL tire or an unknown level), *param the
 * index (TC_TIRE_*) of the parameter it names (-1 for the critical speed) and *value the value the
 * rule compared (the parameter, n_c A_c, N_y or V_c; with every rule met at level physical, the
 * consistent free belt's V_c); param and value may be NULL.  tc_prepare and
 * tc_prepare_from_table refuse a tire that breaks one (TC_BAD_INPUT).  tc_tension: N_y of (37). */
int tc_check_tire(const double *tire, int level, int *param, double *value);
double tc_tension(const double *tire);

/*
 *
 * ------------------------------------------------------------------ a prepared tire
 * prepared: TC_N_PREPARED doubles = [formulation, tire parameters, ring table], made by
 * tc_prepare or tc_prepare_from_table (which check every value; the solves check only the
 * formulation code and the table's domain, so do not edit a prepared tire by hand).
 * tc_prepare builds the table from the full ring (TC_TABLE_NODES x 1, 2, 4 intervals,
 * Richardson-extrapolated) on the Chebyshev nodes of domain = (theta_min, theta_max,
 * speed_max), on n_threads threads; work: tc_prepare_work_bytes(n_threads) bytes. */
long long tc_prepare_work_bytes(int n_threads);
/* The ring table's domain (TC_N_TABLE_DOMAIN values, TC_TD_*) of a tire for the variant code:
 * theta0 from TC_THETA0_MIN (TC_THETA0_MIN_SHEAR for the paper formulation's shear end condition
 * (22), whose response has a pole below it) to TC_THETA0_MAX, speed to TC_SPEED_MAX_FRACTION V_c:
 * the one rule of tc_prepare's callers (Python, the FMU, the default table's build). */
int tc_table_domain(int variant, const double *tire, double *domain);
int tc_prepare(int formulation, const double *tire, const double *domain, int n_threads,
               double *prepared, void *work);
/* a prepared tire from a table built before (e.g. TC_DEFAULT_TABLE_CONSISTENT of
 * tirecasadi_default_tire.h): copies formulation, tire and table into prepared */
int tc_prepare_from_table(int formulation, const double *tire, const double *table, double *prepared);

/* The ring's response to the junction from the table: QJ[TC_N_RING_JUNCTION] (layout RING_JUNCTION,
 * the seam's Q's tangents in the end rotation, then the end moment, of (12), (13); docs/model.md,
 * "The contact belt's ends").  The consistent formulation's only: TC_BAD_INPUT for a paper one. */
int tc_ring_junction(const double *prepared, double theta0, double speed, double *QJ, double *work);

/* The seam from the table: Q[TC_N_RING_Q] and dQ/dtheta0 (may be NULL) at (theta0, speed). */
int tc_ring_response(const double *prepared, double theta0, double speed, double *Q, double *dQ,
                     double *work);

/* ------------------------------------------------------------------ solves
 * The nine contact rows solved along their structure: theta0 by a scalar Newton on the load
 * row (57) (which depends on theta0 alone), then the other eight unknowns in one linear step
 * (the rows are linear in them at fixed theta0), then a check of all nine; Newton on all nine
 * if the scalar solve fails.  z[TC_N_Z]: on entry the start if warm & TC_WARM (e.g. the
 * previous point of a sweep), else ignored (tc_initial_guess is used); on return the last
 * iterate.  warm & TC_NEWTON_ON_NINE skips the structured step (to check it against plain
 * Newton on all nine).  tol: on the scaled rows, TC_RESIDUAL_TOL is the library's default. */
#define TC_WARM 1          /* start flags of tc_solve: the start is z on entry */
#define TC_NEWTON_ON_NINE 2 /* skip the structured step: Newton on all nine (a check of it) */
/* the solve's fallbacks, the one copy for every entry (tc_solve, tc_solve_full, tc_solve_many, the
 * FMU, Python): a warm start that fails (TC_NOT_CONVERGED, or TC_OUT_OF_RANGE: a spurious root
 * of the extrapolated table) retries cold; a cold start that does not converge is continued in
 * camber from the symmetric solution in TC_CONTINUATION_STEPS steps, then in load from
 * max(TC_LOAD_START_FRACTION W, TC_LOAD_START_MARGIN x tc_load_range's smallest load) (tc_solve
 * only: the full ring has no table); stats count every iteration */
#define TC_CONTINUE 4
#define TC_RESIDUAL_TOL 1e-10
#define TC_MAX_ITER 30
int tc_initial_guess(const double *prepared, const double *op, double *z, double *work);
int tc_solve(const double *prepared, const double *op, double *z, int warm, double tol, int max_iter,
             tc_stats *stats, double *report, double *work);
/* report (may be NULL): on TC_CONVERGED or TC_OUT_OF_RANGE, the outputs of the returned z
 * (as tc_report), NaN if TC_OUT_OF_RANGE came without a converged point. */

/* A solution's scalars in one call (tc.solve's): tc_solve, then on TC_CONVERGED the pressure's
 * moments (tc_pressure_moments) and the clipped load fraction after the report: point[TC_N_POINT]
 * (layout POINT, TC_POINT_*), NaN where not computed.  The fraction is W_q / W where a lower bound
 * of q over the patch (the generated pressure_lower_bound) is positive, else
 * tc_clipped_load_fraction's rule (the same to round-off where q >= 0). */
int tc_solve_point(const double *prepared, const double *op, double *z, int flags, double tol, int max_iter,
                   tc_stats *stats, double *point, double *work);

/* The envelope's patch rule (docs/model.md, "Envelope"): 1 if the short side's half length is
 * positive and at least TC_SIDE_RATIO_MIN of the long side's (the clamped ends' trapezoid (53), the
 * junction's kinematic sides), else 0: below it the pressure is ill-conditioned in the load. */
int tc_sides_ok(double ybar1, double ybar2);

/* The envelope's load range at op's camber and speed (its load is not used): range[0] = the
 * smallest load (the short side TC_SIDE_RATIO_MIN of the long one, or theta0 = theta_min; as
 * tc.min_load), range[1] = the load at theta0 = theta_max.  TC_OUT_OF_RANGE for a camber or
 * speed outside the envelope. */
int tc_load_range(const double *prepared, const double *op, double *range, double *work);

/* The load [N] whose solution has the deflection delta (28) `deflection` [m] at op's camber and
 * speed (its load is not used), and that solution's theta0 (may be NULL): delta depends on
 * theta0 alone, so theta0 first (a safeguarded Newton), then (57).  Solve at that load with
 * tc_solve for the rest.  TC_OUT_OF_RANGE if the deflection lies outside the envelope's
 * (theta0 from the envelope's smallest load to theta_max). */
int tc_load_at_deflection(const double *prepared, const double *op, double deflection, double *load,
                          double *theta0, double *work);

/* Outputs of a solution z: TC_N_REPORT values in the order TC_REPORT_* (SI).  TC_OUT_OF_RANGE
 * (report NaN) for a theta0 or speed outside the ring table's domain (use tc_report_q with the
 * full ring's Q there). */
int tc_report(const double *prepared, const double *op, const double *z, double *report, double *work);

/* The same with the ring's Q given (e.g. from tc_solve_full) instead of the table. */
int tc_report_q(int formulation, const double *tire, const double *op, const double *z, const double *Q,
                double *report, double *work);

/* The model's contact pressure q (48) [Pa] at n points (x[i], y[i]) [m] (paper's frame) and
 * inside[i] = 1 where the point is in the patch (q is 0 outside); TC_BAD_INPUT with q untouched if
 * any point is not finite.  q is not clipped: where
 * it is negative the belt floats up (the caller decides how to show it). */
int tc_pressure(const double *prepared, const double *op, const double *z, int n, const double *x,
                const double *y, double *q, int *inside, double *work);

/* The load the reported pressure max(q, 0) carries, int int max(q, 0) dA / W (1 where q >= 0
 * everywhere; > 1 where the belt floats up), by 24 x 24 Gauss-Legendre over the patch
 * (error ~1e-4 at the kink q = 0).  About 5 us; not part of tc_solve. */
int tc_clipped_load_fraction(const double *prepared, const double *op, const double *z, double *fraction,
                             double *work);

/* The moments of the model's q (48) over the patch, in closed form (the pressure_moments
 * Function): moments[0] = int int q dA [N] (= W), moments[1] = int int x q dA, moments[2] =
 * int int y q dA [N m], paper frame (ISO: Mx = -moments[1], centre of pressure
 * (moments[2], -moments[1]) / W; tirecasadi/iso.py). */
int tc_pressure_moments(const double *prepared, const double *op, const double *z, double *moments,
                        double *work);

/* The map's extremes from the solution itself (tc_pressure_extrema.c; docs/model.md, "Pressure
 * map"): out[TC_N_MAP_EXTREMA] (TC_MX_*) = the peak pressure max(q, 0) [Pa], the smallest q [Pa]
 * (unclipped: < 0 where the belt floats up) and the lifted area, where q < 0 [m^2].  Exact to
 * round-off along each column x (q is a quartic in y / ybar(x)); across the belt TC_MAP_COLUMNS
 * Gauss-Legendre columns and the edges, the extremes polished by Brent's method.  About 5 us;
 * out untouched on error. */
int tc_pressure_extrema(const double *prepared, const double *op, const double *z, double *out, double *work);

/* The floating-up grid (tc_pressure_grid.c; docs/model.md, "Pressure map"): q on TC_GRID_N x
 * TC_GRID_N points over the patch, x uniform across the belt (row i), y = ybar(x) s with s
 * uniform in [-1, 1] (column j; the edges belong to the patch), trapezoidal weights.
 * out[TC_N_GRID_OUT] (TC_GRID_*): the peak pressure max(q, 0) [Pa], the lifted area (where q < 0)
 * [m^2], and full_grid = 1 if the interpolation's check failed and the whole grid was evaluated
 * (0 normally).  Q: NULL, or TC_GRID_N * TC_GRID_N doubles (row-major in (i, j)) for q unclipped.
 * grid: tc_grid_size() doubles per thread (the interpolation matrices and scratch), filled once
 * by tc_grid_init(grid, TC_GRID_CHECK_TOL) (a negative check_tol forces the whole grid). */
long long tc_grid_size(void);
int tc_grid_init(double *grid, double check_tol);
int tc_pressure_grid(const double *prepared, const double *op, const double *z, double *grid, double *out,
                     double *Q, double *work);

/* Batched solves of n_points operating points (op row-major n_points x TC_N_OP).  Points
 * are taken in blocks of `block`: the first of a block starts cold, each next one from the
 * previous point's solution (a failed warm start is retried cold); blocks are shared over
 * n_threads threads, so the results are bit-identical for any n_threads.  Outputs
 * (row-major, n_points rows): z (TC_N_Z), report (TC_N_REPORT), residual_norm, iterations,
 * status.  Every slot is written for every point: status[i] is tc_solve's; the report is NaN
 * unless status[i] is TC_CONVERGED or TC_OUT_OF_RANGE (then it is the converged point's,
 * outside the envelope, or NaN when no root is inside it); z is NaN for TC_BAD_INPUT; residual_norm is inf where no row was
 * evaluated.  work: n_threads * tc_work_size() doubles (n_threads above TC_THREADS_MAX is taken as
 * TC_THREADS_MAX, and so is the work it needs).  Returns TC_CONVERGED if every point
 * did, TC_NOT_CONVERGED if some did not (see status[]), TC_BAD_INPUT for bad arguments. */
int tc_solve_many(const double *prepared, int n_points, const double *op, double tol, int max_iter,
                  int block, int n_threads, double *z, double *report, double *residual_norm,
                  int *iterations, int *status, double *work);

/* ------------------------------------------------------------------ the full ring
 * The same Newton with Q from the full finite-difference ring at n intervals (levels = 1),
 * or Richardson-extrapolated over n, 2n, 4n (levels = 3), as the table is built.  The ring
 * is re-solved at every iterate's theta0 (warm-started).  work: tc_full_work_bytes(n, levels).
 * The ring's round-off (noise in Q growing as n^6: ~1e-10 relative at 480 intervals, ~1e-8 at
 * 960) reaches the contact rows: with the finest level at 640 they meet tol = 5e-9. */
long long tc_full_work_bytes(int n, int levels);
int tc_solve_full(int formulation, const double *tire, const double *op, int n, int levels, double *z,
                  int warm, double tol, int max_iter, tc_stats *stats, double *Q, void *work);
/* The full ring's response Q, dQ/dtheta0 at (theta0, speed), extrapolated as above. */
int tc_ring_response_full(int formulation, const double *tire, double theta0, double speed, int n,
                          int levels, double *Q, double *dQ, void *work);

/* ------------------------------------------------------------------ the converged contact belt
 * The consistent formulation's contact belt as a weak form (docs/model.md, "The contact belt's
 * weak form"; tc_belt.c): the Bubnov-Galerkin solution of (47)-(55) on the basis
 * phi_ik = (ybar^2 - y^2)^2 P_i(2x/b) L_j(y/ybar) / c^4 (P, L Legendre; i < nx, the even
 * y-modes j = 2k and, when C_m V != 0, the odd ones j = 2k + 1, k < ny), integrated exactly by a
 * Gauss-Legendre rule of (nx + 4) x (2 ny + 5) points, with the tread foundation bilateral or
 * tensionless (q = max(K_m (omega1 + omega2 x - w) + C_m V w_y, 0): its contact line resolved in the
 * rows, exactly along the rule's lines, across on panels cut where it enters through an end; tc_belt.c).
 * Clamped ends: theta0 comes from (57) as in tc_solve (it depends on theta0 alone).  The prepared
 * tire must be of the consistent formulation (TC_BAD_INPUT otherwise).
 *
 * u[TC_BELT_NU(nx, ny)]: the even modes' a_ik at i ny + k [m], the odd ones' at nx ny + i ny + k
 * (0 when not solved), omega1 [m], omega2 [rad], a third slot (0; the junction's: below), theta0.
 * work: tc_belt_work_size(nx, ny) doubles (-1 for a basis outside 1 <= nx <= TC_BELT_NX_MAX,
 * 1 <= ny <= TC_BELT_NY_MAX).  foundation: TC_FOUNDATION_BILATERAL or TC_FOUNDATION_TENSIONLESS,
 * optionally | TC_BELT_ODD (the odd modes solved even without the damping term, which leaves them
 * zero: a check) and | TC_BELT_JUNCTION (flags of the layout header, TC_BELT_FLAGS both):
 * TC_BELT_JUNCTION, the consistent junction at the contact ends (docs/model.md, "The contact
 * belt's ends") in place of the clamped ends (62): the belt spans |y| <= a theta0 between the ring's end sections, which keep
 * the leaning side's edge on the road, turn by an end slope s and tilt by psi against the road; the
 * tread's compression vanishes at the ends and the tensionless foundation finds where the belt
 * leaves the road; the ring takes s, the end moment m and psi in (12), (13), (20), and theta0 solves
 * (57) with the belt's solve inside.  u's slots are then s [rad], psi [rad] and m / (W b), and the
 * report's omega1 = omega2 = 0, its ybar1, ybar2, beta the kinematic patch (psi / s the taper). */
#define TC_BELT_NU(nx, ny) (2 * (nx) * (ny) + 4)

typedef struct {
  int active_sweeps;     /* linear solves of the tensionless Newton (1 for bilateral) */
  int lifted_points;     /* rule points out of contact at the end */
  int active_cycle;      /* 1 if the damped Newton stalled (no step along its direction lowers the rows) */
  double residual_norm;  /* the weak-form rows' componentwise backward error at the returned u:
                            max_i |(A u + r)_i| / (sum_j |A_ij u_j| + |r_i|) (~1e-15 when solved) */
} tc_belt_stats;
int tc_belt_basis_ok(int nx, int ny);
long long tc_belt_work_size(int nx, int ny);
/* report as tc_solve's (the quintic's a0..a5 are NaN).  TC_OUT_OF_RANGE: theta0 (57) gives a patch
 * outside the envelope (the report has theta0's quantities, omega NaN; the belt is not solved).
 * TC_NOT_CONVERGED with stats->active_cycle = 1 when the tensionless contact set cycles and the
 * damped steps stall (none is known inside the envelope since N_B comes from the free belt's
 * moment; with the printed N_B, cambers above ~4.5 deg did).  The consistent formulation's
 * default basis is (TC_BELT_DEFAULT_NX, TC_BELT_DEFAULT_NY) with TC_FOUNDATION_TENSIONLESS. */
int tc_solve_belt(const double *prepared, const double *op, int nx, int ny, int foundation, double *u, double tol,
                  tc_belt_stats *stats, double *report, double *work);
/* the reported pressure [Pa] at points (x, y) (clipped at 0 when tensionless), 0 outside */
int tc_belt_pressure(const double *prepared, const double *op, int nx, int ny, int foundation, const double *u,
                     int n, const double *x, const double *y, double *q, int *inside, double *work);
/* the linear law's q (unclipped: < 0 where a tensionless belt has left the road) and wbar (may be
 * NULL) at points (x, y), 0 outside the patch; inside may be NULL */
int tc_belt_values(const double *prepared, const double *op, int nx, int ny, int foundation, const double *u,
                   int n, const double *x, const double *y, double *q, double *wbar, int *inside, double *work);
/* the linear law's q and wbar on the tensor grid xi[n_xi] x s[n_s] (row-major), e.g. the
 * floating-up grid (Solution.lifted) */
int tc_belt_grid(const double *prepared, const double *op, int nx, int ny, int foundation, const double *u, int n_xi,
                 const double *xi, int n_s, const double *s, double *q, double *wbar, double *work);
/* int int q dA, int int x q dA, int int y q dA of the reported q by the solve's rule */
int tc_belt_moments(const double *prepared, const double *op, int nx, int ny, int foundation, const double *u,
                    double *moments, double *work);
/* Batched belt solves of n_points operating points (op row-major n_points x TC_N_OP), points
 * interleaved over n_threads threads (each solved alone: the results do not depend on n_threads).
 * Outputs, n_points rows: u (TC_BELT_NU), report (TC_N_REPORT; NaN unless TC_CONVERGED or
 * TC_OUT_OF_RANGE), residual_norm, the tensionless Newton's linear solves, status (tc_solve_belt's).
 * work: n_threads * tc_belt_work_size(nx, ny) doubles (n_threads clamped to TC_THREADS_MAX, as
 * tc_solve_many's).  Returns TC_CONVERGED if every point did. */
int tc_solve_belt_many(const double *prepared, int n_points, const double *op, int nx, int ny, int foundation,
                       double tol, int n_threads, double *u, double *report, double *residual_norm, int *sweeps,
                       int *status, double *work);
/* the floating-up grid of tc_pressure_grid for a belt solution: out[TC_GRID_*] (peak pressure,
 * lifted area: where the linear law < 0, full_grid 1), Q (NULL or TC_GRID_N^2) the law on it */
int tc_belt_pressure_grid(const double *prepared, const double *op, int nx, int ny, int foundation, const double *u,
                          double *grid, double *out, double *Q, double *work);
/* The weak-form belt's envelope at op's camber and speed (op's load is not used), foundation as
 * tc_solve_belt's.  With TC_BELT_JUNCTION the junction's own: its theta0 follows from the belt, so
 * each is found on the junction (a solve at a given theta0 for the load, regula falsi in theta0 for
 * a bound), 0.1-1 s; the clamped ends' theta0 is (57)'s alone, and these are tc_load_range's and
 * tc_load_at_deflection's.
 * tc_belt_load_at_theta0: the load whose solution has this theta0 (in the table's range, else
 *   TC_OUT_OF_RANGE), with that solution (u, stats, report, as tc_solve_belt's; the envelope's side
 *   ratio is not checked: the report's ybar1, ybar2 tell it).
 * tc_belt_load_range: range[0] the smallest load (theta_min, or the far side's kinematic half
 *   length TC_SIDE_RATIO_MIN of the leaning side's), range[1] the load at theta_max.
 * tc_belt_load_at_deflection: the load whose deflection (28) is `deflection` [m] and its theta0
 *   (may be NULL); TC_OUT_OF_RANGE outside the envelope's deflections. */
int tc_belt_load_at_theta0(const double *prepared, const double *op, int nx, int ny, int foundation, double theta0,
                           double *load, double *u, double tol, tc_belt_stats *stats, double *report, double *work);
int tc_belt_load_range(const double *prepared, const double *op, int nx, int ny, int foundation, double *range,
                       double tol, double *work);
int tc_belt_load_at_deflection(const double *prepared, const double *op, int nx, int ny, int foundation,
                               double deflection, double *load, double *theta0, double tol, double *work);
/* the setup vector (layout TC_BS_*) at u's theta0 */
int tc_belt_setup(const double *prepared, const double *op, int nx, int ny, int foundation, const double *u,
                  double *setup, double *work);

#ifdef __cplusplus
}
#endif
#endif
