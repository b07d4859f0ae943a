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
 * are the caller's: it chains these directions (tirecasadi/sensitivity.py).
 *
 * A separate shared library (libtirecasadi_tangent.so, tirecasadi/compiled.py): its C-linkage
 * names carry dual types, so every symbol but the tct_ entry points is hidden, and it links with
 * no undefined symbol (-Wl,--no-undefined: nothing of the double library is reached by mistake). */
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "tc_linalg.h"   /* the double declarations (extern "C"); the dual LU below overloads them */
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

#include "tc_belt.c"

#undef casadi_real
#undef double

#define TCT_API extern "C" __attribute__((visibility("default")))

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
                     tcg_belt_q_work, tcg_belt_coords_work};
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
    belt_ws w;
    belt_layout(nx, ny, &w, bwork);
    const int nb = w.nb;                       /* the odd modes too */
    if (assemble(&w, S, nb, cwork)) return TC_NOT_CONVERGED;
    line_rule R;
    rule_tables(w.mx, w.ms, w.lts, w.smps, w.ltx, w.smpx, &R);
    memcpy(w.A0, w.A, sizeof(tc_dual) * (size_t)w.n * w.n);
    w.ncut = 2, w.cuts[0] = -1.0, w.cuts[1] = 1.0, w.nv = w.mx;   /* every point in contact (tc__belt_solve) */
    for (int j = 0; j < w.nv; ++j) w.vseg[(size_t)j * SEGW] = 0.0;
    tc_dual ud[TC_BELT_NU(NXM, TC_BELT_NY_MAX)];
    for (int i = 0; i < nu; ++i) ud[i] = u[i];
    if (fnd == TC_FOUNDATION_TENSIONLESS) {    /* the contact line of u's own law, frozen */
      rule_q(&w, nb, ud, w.sc);
      if (set_contact(&w, nb, w.sc, NULL, cwork)) return TC_NOT_CONVERGED;
    }
    if (linear_solve(&w, nb, ud)) return TC_NOT_CONVERGED;
    ud[nu - 1] = th;
    tc_dual mom[3], qp[1];
    if (moments_at(S, nx, ny, fnd == TC_FOUNDATION_TENSIONLESS, ud, mom, cwork)) return TC_NOT_CONVERGED;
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
