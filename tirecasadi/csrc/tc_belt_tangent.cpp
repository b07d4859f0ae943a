/* tc_belt_tangent.cpp - the weak-form contact belt's tangent: exact directional derivatives of a
 * converged belt solution and of its map (issue 21, tc.sensitivities; docs/model.md, "Sensitivities").
 *
 * The belt's own sources - tc_belt.c (its core: the assembly, the tensionless contact line, the
 * linear solve, the map's integrals and values), the dense LU (tc_linalg_dense.inc.h) and the
 * generated kernels it calls (tcg_belt_setup, _point, _px, _ry, _q, _coords) - compiled once more
 * with `double` spelled tc_dual (tc_dual.hpp: forward-mode dual numbers, TC_DUAL_N directions at a
 * time).  Not a second copy of the physics: the same lines of C, over another scalar.
 *
 * At a converged solution u of the belt at (theta0, end; p, Q) (tc_solve_belt; its contact line
 * from u's own law), seeded with directions d(theta0, end, p, Q): the setup S (tcg_belt_setup,
 * and its report), the assembly A(S) and r(S) with the tensionless foundation's contact line
 * frozen at u's (its motion changes the rows only at second order: q = 0 on it), and the linear
 * solve u = -A^-1 r over duals, whose derivative part is du = -A^-1 (dA u + dr): the implicit
 * function theorem on the belt's rows, every partial derivative exact.  Then the moments (56), (60)
 * and q at points, over the same duals.  The outer unknowns (theta0 from (57), the junction's end)
 * are the caller's: it chains these directions (tirecasadi/belt_sensitivity.py), or tc_sensitivities
 * below.  ("Frozen": the contact pattern, from u's own law; the cuts' positions are computed over the
 * duals and do move with S, which changes the rows at second order only, q = 0 on the line.)
 *
 * A separate shared library (libtirecasadi_tangent.so, tirecasadi/compiled.py): its C-linkage
 * names carry dual types, so every symbol but the entry points (tct_*, and tc_sensitivities of
 * tc_sensitivities.h) is hidden, and it links with no undefined symbol (-Wl,--no-undefined: nothing
 * of the double library is reached by mistake). */
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "tc_linalg.h"   /* the double declarations (extern "C"); the dual LU below overloads them */
#include "tc_sensitivities.h"   /* the C entry's declarations (defined below, in double) */
#include "tc_dual.hpp"

#define TC_BELT_TANGENT 1
#define double tc_dual
#define casadi_real tc_dual

/* the dense LU over duals: C++ overloads of tc_dense_factor, tc_dense_lu_solve, tc_dense_solve */
#define TC_REAL tc_dual
#include "tc_linalg_dense.inc.h"
#undef TC_REAL

/* the generated kernels the belt calls (their internal helpers are prefixed per file) */
#include "tcg_belt_setup.c"
#undef CASADI_PREFIX
#include "tcg_belt_point.c"
#undef CASADI_PREFIX
#include "tcg_belt_px.c"
#undef CASADI_PREFIX
#include "tcg_belt_ry.c"
#undef CASADI_PREFIX
#include "tcg_belt_q.c"
#undef CASADI_PREFIX
#include "tcg_belt_coords.c"
#undef CASADI_PREFIX
/* and the ones tc_sensitivities (below) composes around the belt: the table at (theta0, V), (57) alone,
 * the standard plane's report */
#include "tcg_ring_table_speed.c"
#undef CASADI_PREFIX
#include "tcg_ring_table_theta.c"
#undef CASADI_PREFIX
#include "tcg_ring_table_junction.c"
#undef CASADI_PREFIX
#include "tcg_load_row_consistent.c"
#undef CASADI_PREFIX
#include "tcg_report_consistent.c"
#undef CASADI_PREFIX

#include "tc_belt.c"

#undef casadi_real
#undef double

#define TCT_API extern "C" __attribute__((visibility("default")))

/* The belt at the setup S (duals) solved at the contact line of the solution u (the caller's), every
 * mode solved (the odd ones' derivatives need not vanish where they do): ud (theta0's slot left to
 * the caller) and the moments of its reported map; u's contact pattern frozen, its cuts over the
 * duals (they move the rows at second order only).  1 on failure */
static int belt_at_u(int nx, int ny, int fnd, const tc_dual *S, const double *u, tc_dual *bwork, tc_dual *cwork,
                     tc_dual *ud, tc_dual *mom) {
  belt_ws w;
  line_rule R;
  belt_layout(nx, ny, &w, bwork);
  const int nb = w.nb, tensionless = fnd == TC_FOUNDATION_TENSIONLESS;
  if (assemble_in_contact(&w, S, nb, &R, cwork)) return 1;
  for (int i = 0; i < w.n + 1; ++i) ud[i] = u[i];
  if (tensionless) {
    rule_q(&w, nb, ud, w.sc);
    if (set_contact(&w, nb, w.sc, NULL, cwork)) return 1;
  }
  return linear_solve(&w, nb, ud) || moments_at(S, nx, ny, tensionless, ud, mom, cwork);
}

/* the seed of a direction: d theta0, d end (3), d p (TC_N_PARAMS), d Q (TC_N_TABLE_Q) */
#define SEED_TH 0
#define SEED_END 1
#define SEED_P 4
#define SEED_Q (SEED_P + TC_N_PARAMS)
#define N_SEED (SEED_Q + TC_N_TABLE_Q)
/* an output row: u (TC_BELT_NU), the setup S, the report of tcg_belt_setup, the moments, q at the points */
#define OUT_U 0

static int out_size(int nx, int ny, int npts) { return TC_BELT_NU(nx, ny) + TC_N_BELT_SETUP + TC_N_REPORT + 3 + npts; }

/* the generated kernels' work (the largest of their own queries) */
static long long kernel_work(void) {
  typedef int (*wfn)(casadi_int *, casadi_int *, casadi_int *, casadi_int *);
  const wfn fns[] = {tcg_belt_setup_work, tcg_belt_point_work, tcg_belt_px_work, tcg_belt_ry_work,
                     tcg_belt_q_work, tcg_belt_coords_work, tcg_ring_table_speed_work, tcg_ring_table_theta_work,
                     tcg_ring_table_junction_work, tcg_load_row_consistent_work, tcg_report_consistent_work};
  long long m = 0;
  for (unsigned k = 0; k < sizeof fns / sizeof fns[0]; ++k) {
    casadi_int na, nr, niw, nw;
    fns[k](&na, &nr, &niw, &nw);
    if (na > TCG_SZ_ARG_MAX || nr > TCG_SZ_RES_MAX || niw > 0) return -1;
    if (nw > m) m = nw;
  }
  return m + TC_WORK_CACHE;
}

/* the dual numbers' work: the kernels', then the belt's layout */
static size_t dual_count(int nx, int ny) { return (size_t)kernel_work() + belt_layout(nx, ny, NULL, NULL); }

TCT_API int tct_dual_directions(void) { return TC_DUAL_N; }
TCT_API int tct_n_seed(void) { return N_SEED; }
TCT_API int tct_out_size(int nx, int ny, int npts) { return out_size(nx, ny, npts); }

TCT_API long long tct_belt_tangent_work_bytes(int nx, int ny) {
  if (!(nx >= 1 && nx <= NXM && ny >= 1 && ny <= TC_BELT_NY_MAX) || kernel_work() < 0) return -1;
  return (long long)(sizeof(tc_dual) * dual_count(nx, ny) + 64);
}

/* The tangent of a converged belt solution u (TC_BELT_NU(nx, ny); theta0 in its last slot) at
 * (theta0, end, p, Q) (tc_solve_belt's: end (s, m, psi) of the junction, unused with clamped ends;
 * Q the table's TABLE_Q at theta0, its junction part unused with clamped ends), foundation
 * tc_solve_belt's code (its flags: TC_BELT_JUNCTION; the odd modes are always solved here, their
 * derivative need not vanish where they do), along ndir directions seed[ndir][N_SEED]; npts points
 * pts[npts][2]: (x, y) [m] of the paper's frame (at_map 0) or the basis' map coordinates (xi, s)
 * (at_map 1), held fixed.  Writes deriv[ndir][out_size] (u, S, the report, the moments, q at the
 * points) and value[out_size] (may be NULL: the same at the seeds' base point; u's part is the
 * solve at u's contact line, which reproduces u to round-off; a larger gap means u is not that
 * line's solution).  work: tct_belt_tangent_work_bytes.  TC_CONVERGED, TC_BAD_INPUT, or
 * TC_NOT_CONVERGED (a kernel or the linear solve failed, or a non-finite derivative). */
TCT_API int tct_belt_tangent(int nx, int ny, int foundation, double theta0, const double *end, const double *p,
                             const double *Q, const double *u, int ndir, const double *seed, int npts,
                             const double *pts, int at_map, double *value, double *deriv, void *work) {
  if (tct_belt_tangent_work_bytes(nx, ny) < 0 || !end || !p || !Q || !u || ndir < 0 || (ndir > 0 && !seed) ||
      npts < 0 || (npts > 0 && !pts) || !deriv || !work)
    return TC_BAD_INPUT;
  const int fnd = foundation & ~TC_BELT_FLAGS, junction = (foundation & TC_BELT_JUNCTION) != 0;
  if (fnd != TC_FOUNDATION_BILATERAL && fnd != TC_FOUNDATION_TENSIONLESS) return TC_BAD_INPUT;
  const int nu = TC_BELT_NU(nx, ny), no = out_size(nx, ny, npts);
  tc_dual *base = (tc_dual *)(((uintptr_t)work + 63) & ~(uintptr_t)63);
  tc_dual *cwork = base, *bwork = base + kernel_work();
  for (int d0 = 0; d0 < (ndir > 0 ? ndir : 1); d0 += TC_DUAL_N) {
    const int nd = ndir - d0 < TC_DUAL_N ? ndir - d0 : TC_DUAL_N;
    tc_dual th(theta0), en[3], P[TC_N_PARAMS], Qd[TC_N_TABLE_Q], jn(junction ? 1.0 : 0.0);
    for (int k = 0; k < 3; ++k) en[k] = junction ? end[k] : 0.0;
    for (int k = 0; k < TC_N_PARAMS; ++k) P[k] = p[k];
    for (int k = 0; k < TC_N_TABLE_Q; ++k) Qd[k] = (junction || k < TC_N_RING_Q) ? Q[k] : 0.0;
    for (int j = 0; j < nd; ++j) {   /* the seeds (clamped ends: tc__belt_setup_at's zeros stay zeros) */
      const double *sd = seed + (size_t)(d0 + j) * N_SEED;
      th.d[j] = sd[SEED_TH];
      for (int k = 0; k < 3; ++k) en[k].d[j] = junction ? sd[SEED_END + k] : 0.0;
      for (int k = 0; k < TC_N_PARAMS; ++k) P[k].d[j] = sd[SEED_P + k];
      for (int k = 0; k < TC_N_TABLE_Q; ++k) Qd[k].d[j] = (junction || k < TC_N_RING_Q) ? sd[SEED_Q + k] : 0.0;
    }
    tc_dual S[TC_N_BELT_SETUP], rep[TC_N_REPORT];
    {
      const tc_dual *in[5] = {&th, en, &jn, P, Qd};
      tc_dual *out[2] = {S, rep};
      if (tc__call(tcg_belt_setup, in, 5, out, 2, cwork)) return TC_NOT_CONVERGED;
    }
    tc_dual ud[TC_BELT_NU(NXM, TC_BELT_NY_MAX)], mom[3], qp[1];
    if (belt_at_u(nx, ny, fnd, S, u, bwork, cwork, ud, mom)) return TC_NOT_CONVERGED;
    ud[nu - 1] = th;
    tc_dual row[TC_BELT_NU(NXM, TC_BELT_NY_MAX) + TC_N_BELT_SETUP + TC_N_REPORT + 3];
    int o = 0;
    for (int i = 0; i < nu; ++i) row[o++] = ud[i];
    for (int i = 0; i < TC_N_BELT_SETUP; ++i) row[o++] = S[i];
    for (int i = 0; i < TC_N_REPORT; ++i) row[o++] = rep[i];
    for (int i = 0; i < 3; ++i) row[o++] = mom[i];
    for (int j = 0; j < nd; ++j)
      for (int i = 0; i < o; ++i) deriv[(size_t)(d0 + j) * no + i] = row[i].d[j];
    if (value && d0 == 0)
      for (int i = 0; i < o; ++i) value[i] = row[i].v;
    for (int k = 0; k < npts; ++k) {
      const tc_dual a(pts[2 * k]), b(pts[2 * k + 1]);
      int st;
      if (at_map) st = fabs(a) <= 1.0 && fabs(b) <= 1.0 ? law_grid(S, nx, ny, ud, 1, &a, 1, &b, qp, NULL, NULL, cwork) : 1;
      else st = values_at(S, nx, ny, ud, 1, &a, &b, qp, NULL, NULL, cwork);
      if (st) return TC_BAD_INPUT;
      for (int j = 0; j < nd; ++j) deriv[(size_t)(d0 + j) * no + o + k] = qp[0].d[j];
      if (value && d0 == 0) value[o + k] = qp[0].v;
    }
    for (int j = 0; j < nd; ++j)
      for (int i = 0; i < no; ++i)
        if (!isfinite(deriv[(size_t)(d0 + j) * no + i])) return TC_NOT_CONVERGED;
    if (ndir == 0) break;
  }
  return TC_CONVERGED;
}

/* ------------------------------------------------------------------ tc_sensitivities (tc_sensitivities.h)
 * The belt's problem at a solution u with the outer unknowns X inside: theta0 from (57) alone (clamped
 * ends; G = tcg_load_row's e57) or the junction's X = (theta0, s, m, psi) (G = (up57 - W, e - end),
 * tc_junction.c's rows unscaled).  A pass takes up to TC_DUAL_N seeds of (theta0, end, p) and gives the
 * partial derivatives of u, the report, the moments and G: Q from the table at (theta0, V) over the
 * duals (tcg_ring_table_speed, _theta, _junction), the setup, the belt at u's contact line. */
#define SX_TH 0
#define SX_END 1
#define SX_P 4
#define SX_N (SX_P + TC_N_PARAMS)

typedef struct {
  int nx, ny, fnd, junction, nu, nb, nrow;
  double theta0, end[3], p[TC_N_PARAMS];
  const double *u;
  const tc_dual *table;
  tc_dual *cwork, *bwork;
} sens_problem;

/* out[j][nrow]: u (nu), the report, the moments; G[j][4] */
static int sens_pass(const sens_problem *P, int nd, const double *seeds, double *out, double *G) {
  tc_dual th(P->theta0), en[3], p[TC_N_PARAMS];
  for (int k = 0; k < 3; ++k) en[k] = P->junction ? P->end[k] : 0.0;
  for (int k = 0; k < TC_N_PARAMS; ++k) p[k] = P->p[k];
  for (int j = 0; j < nd; ++j) {
    const double *sd = seeds + (size_t)j * SX_N;
    th.d[j] = sd[SX_TH];
    for (int k = 0; k < 3; ++k) en[k].d[j] = P->junction ? sd[SX_END + k] : 0.0;
    for (int k = 0; k < TC_N_PARAMS; ++k) p[k].d[j] = sd[SX_P + k];
  }
  tc_dual *cw = P->cwork;
  tc_dual slice[TC_N_TABLE_SLICE], Q[TC_N_TABLE_Q], dq[TC_N_RING_Q], S[TC_N_BELT_SETUP], rep[TC_N_REPORT];
  const tc_dual V = p[TC_N_TIRE + TC_OP_speed], jn(P->junction ? 1.0 : 0.0);
  {
    const tc_dual *in[2] = {&V, P->table};
    tc_dual *o[1] = {slice};
    if (tc__call(tcg_ring_table_speed, in, 2, o, 1, cw)) return 1;
  }
  {
    const tc_dual *in[2] = {&th, slice};
    tc_dual *o[2] = {Q, dq};
    if (tc__call(tcg_ring_table_theta, in, 2, o, 2, cw)) return 1;
  }
  for (int k = TC_N_RING_Q; k < TC_N_TABLE_Q; ++k) Q[k] = 0.0;
  if (P->junction) {
    const tc_dual *in[2] = {&th, slice};
    tc_dual *o[1] = {Q + TC_N_RING_Q};
    if (tc__call(tcg_ring_table_junction, in, 2, o, 1, cw)) return 1;
  }
  {
    const tc_dual *in[5] = {&th, en, &jn, p, Q};
    tc_dual *o[2] = {S, rep};
    if (tc__call(tcg_belt_setup, in, 5, o, 2, cw)) return 1;
  }
  const int nb = P->nb;
  tc_dual ud[TC_BELT_NU(NXM, TC_BELT_NY_MAX)], mom[3], g[4];
  if (belt_at_u(P->nx, P->ny, P->fnd, S, P->u, P->bwork, cw, ud, mom)) return 1;
  /* u must be the belt's solution at its contact line (the caller's tc_solve_belt at this op): the
   * solve there gives it back to the rows' round-off times the basis' condition (measured 1e-13) */
  double um = 0.0, gap = 0.0;
  for (int i = 0; i < P->nu - 1; ++i) um = fmax(um, fabs(P->u[i])), gap = fmax(gap, fabs(ud[i].v - P->u[i]));
  if (!(gap <= 1e-8 * um)) return 2;
  ud[P->nu - 1] = th;
  if (P->junction) {   /* tc_junction.c junction_rows, unscaled (the scale does not change the root's derivative) */
    g[0] = S[TC_BS_up57] - S[TC_BS_W];
    g[1] = ud[nb] - en[0];
    g[2] = ud[nb + 2] * S[TC_BS_W] * S[TC_BS_b] - en[1];
    g[3] = ud[nb + 1] - en[2];
  } else {             /* (57) alone (tc__theta0_from_load), the standard plane's report (tc_solve_belt) */
    tc_dual dg;
    const tc_dual *in[3] = {&th, p, slice};
    tc_dual *o[2] = {&g[0], &dg};
    if (tc__call(tcg_load_row_consistent, in, 3, o, 2, cw)) return 1;
    g[1] = g[2] = g[3] = 0.0;
    tc_dual z[TC_N_Z];
    for (int k = 0; k < TC_N_Z; ++k) z[k] = 0.0;
    z[TC_Z_theta0] = th, z[TC_Z_omega1hat] = ud[nb] / p[TC_TIRE_a], z[TC_Z_omega2] = ud[nb + 1];
    const tc_dual *rin[3] = {z, p, Q};
    tc_dual *ro[1] = {rep};
    if (tc__call(tcg_report_consistent, rin, 3, ro, 1, cw)) return 1;
  }
  /* and the outer rows hold there (their solves stop at 1e-10 of their scales: tc_junction.c; (57)
   * at 1e-2 tol): 1e-6 of the load, the end slope's 1e-2, the moment's 1 N m, the tilt's 1e-3 */
  const double lim[4] = {1e-6 * P->p[TC_N_TIRE + TC_OP_load], 1e-8, 1e-6, 1e-9};
  for (int k = 0; k < 4; ++k)
    if (!(fabs(g[k].v) <= (P->junction ? lim[k] : (k ? 0.0 : 1e-6)))) return 2;
  for (int j = 0; j < nd; ++j) {
    double *r = out + (size_t)j * P->nrow;
    int o = 0;
    for (int i = 0; i < P->nu; ++i) r[o++] = ud[i].d[j];
    for (int i = 0; i < TC_N_REPORT; ++i) r[o++] = rep[i].d[j];
    for (int i = 0; i < 3; ++i) r[o++] = mom[i].d[j];
    for (int k = 0; k < 4; ++k) G[(size_t)j * 4 + k] = g[k].d[j];
  }
  return 0;
}

static size_t sens_duals(int nx, int ny) { return dual_count(nx, ny) + TC_N_TABLE; }

TCT_API long long tc_sensitivities_work_bytes(int nx, int ny) {
  if (tct_belt_tangent_work_bytes(nx, ny) < 0) return -1;
  return (long long)(sizeof(tc_dual) * sens_duals(nx, ny) + 64);
}

TCT_API int tc_sensitivities(const double *prepared, const double *op, int nx, int ny, int foundation, const double *u,
                             int n_dir, const double *dtire, const double *dop, double *dreport, double *dmoments,
                             double *du, void *work) {
  static const int FORM[TC_N_VARIANT_CODES] = TC_VARIANT_FORMULATION_OF;
  static const double READ[TC_N_VARIANT_CODES][TC_N_READING] = TC_VARIANT_PARAMS_OF;
  static const int RING_READS[TC_N_TIRE] = TC_TIRE_RING_READS;
  if (!prepared || !op || !u || n_dir < 0 || (n_dir > 0 && (!dtire || !dop || !dreport || !dmoments)) || !work ||
      tc_sensitivities_work_bytes(nx, ny) < 0)
    return TC_BAD_INPUT;
  const double fc = prepared[TC_PREP_FORMULATION];
  const int code = (int)fc;
  if (!(fc == code) || code < 0 || code >= TC_N_VARIANT_CODES || FORM[code] != TC_CONSISTENT) return TC_BAD_INPUT;
  const int fnd = foundation & ~TC_BELT_FLAGS, junction = (foundation & TC_BELT_JUNCTION) != 0;
  if (fnd != TC_FOUNDATION_BILATERAL && fnd != TC_FOUNDATION_TENSIONLESS) return TC_BAD_INPUT;
  const int nu = TC_BELT_NU(nx, ny), nb = 2 * nx * ny;
  for (int i = 0; i < TC_N_OP; ++i)
    if (!isfinite(op[i])) return TC_BAD_INPUT;
  for (int i = 0; i < nu; ++i)
    if (!isfinite(u[i])) return TC_BAD_INPUT;
  if (!(u[nu - 1] > 0.0) || !(op[TC_OP_load] > 0.0)) return TC_BAD_INPUT;
  for (int j = 0; j < n_dir; ++j)      /* the ring's parameters: their derivatives are not in C (yet) */
    for (int k = 0; k < TC_N_TIRE; ++k)
      if (RING_READS[k] && dtire[(size_t)j * TC_N_TIRE + k] != 0.0) return TC_BAD_INPUT;
  sens_problem P;
  P.nx = nx, P.ny = ny, P.fnd = fnd, P.junction = junction, P.nu = nu, P.nb = nb, P.u = u;
  P.nrow = nu + TC_N_REPORT + 3;
  const double *tire = prepared + TC_PREP_TIRE;
  for (int k = 0; k < TC_N_TIRE; ++k) P.p[k] = tire[k];
  for (int k = 0; k < TC_N_OP; ++k) P.p[TC_N_TIRE + k] = op[k];
  for (int k = 0; k < TC_N_READING; ++k) P.p[TC_P_READING(k)] = READ[code][k];
  P.theta0 = u[nu - 1];
  P.end[0] = u[nb], P.end[1] = u[nb + 2] * op[TC_OP_load] * tire[TC_TIRE_b], P.end[2] = u[nb + 1];
  tc_dual *base = (tc_dual *)(((uintptr_t)work + 63) & ~(uintptr_t)63), *tab = base + dual_count(nx, ny);
  P.cwork = base, P.bwork = base + kernel_work();
  for (int k = 0; k < TC_N_TABLE; ++k) tab[k] = prepared[TC_PREP_TABLE + k];
  P.table = tab;
  /* X's partial derivatives: theta0, then the junction's end */
  const int nX = junction ? 4 : 1, nrow = P.nrow;
  double sX[4 * SX_N], oX[4 * (TC_BELT_NU(NXM, TC_BELT_NY_MAX) + TC_N_REPORT + 3)], GX[16];
  memset(sX, 0, sizeof sX);
  for (int k = 0; k < nX; ++k) sX[(size_t)k * SX_N + (k == 0 ? SX_TH : SX_END + k - 1)] = 1.0;
  int st = sens_pass(&P, nX, sX, oX, GX);
  if (st) return st == 2 ? TC_BAD_INPUT : TC_NOT_CONVERGED;   /* 2: u is not the solution at op */
  /* the directions' chunks: partial derivatives, then dX = -G_X^-1 G_d and the totals */
  for (int d0 = 0; d0 < n_dir; d0 += TC_DUAL_N) {
    const int nd = n_dir - d0 < TC_DUAL_N ? n_dir - d0 : TC_DUAL_N;
    double sd[TC_DUAL_N * SX_N], od[TC_DUAL_N * (TC_BELT_NU(NXM, TC_BELT_NY_MAX) + TC_N_REPORT + 3)], Gd[TC_DUAL_N * 4];
    memset(sd, 0, sizeof sd);
    for (int j = 0; j < nd; ++j) {
      for (int k = 0; k < TC_N_TIRE; ++k) sd[(size_t)j * SX_N + SX_P + k] = dtire[(size_t)(d0 + j) * TC_N_TIRE + k];
      for (int k = 0; k < TC_N_OP; ++k) sd[(size_t)j * SX_N + SX_P + TC_N_TIRE + k] = dop[(size_t)(d0 + j) * TC_N_OP + k];
    }
    if ((st = sens_pass(&P, nd, sd, od, Gd)) != 0) return st == 2 ? TC_BAD_INPUT : TC_NOT_CONVERGED;
    for (int j = 0; j < nd; ++j) {
      tc_dual A[16], b[4];
      int perm[4];
      for (int r = 0; r < nX; ++r) {
        b[r] = -Gd[(size_t)j * 4 + r];
        for (int c = 0; c < nX; ++c) A[r * nX + c] = GX[(size_t)c * 4 + r];   /* G_X[r][c]: X-direction c's row r */
      }
      if (tc_dense_solve(nX, A, b, perm)) return TC_NOT_CONVERGED;
      double *r = od + (size_t)j * nrow;
      for (int c = 0; c < nX; ++c)
        for (int i = 0; i < nrow; ++i) r[i] += oX[(size_t)c * nrow + i] * b[c].v;
      for (int i = 0; i < nrow; ++i)
        if (!isfinite(r[i])) return TC_NOT_CONVERGED;
      const size_t J = (size_t)(d0 + j);
      if (du)
        for (int i = 0; i < nu; ++i) du[J * nu + i] = r[i];
      for (int i = 0; i < TC_N_REPORT; ++i) dreport[J * TC_N_REPORT + i] = r[nu + i];
      for (int i = TC_REPORT_a0; i <= TC_REPORT_a5; ++i) dreport[J * TC_N_REPORT + i] = NAN;   /* not the weak form's */
      for (int i = 0; i < 3; ++i) dmoments[J * 3 + i] = r[nu + TC_N_REPORT + i];
    }
  }
  return TC_CONVERGED;
}
