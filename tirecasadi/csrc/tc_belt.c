/* tc_belt.c - the contact belt's weak form (consistent formulation; tirecasadi.h, "The converged
 * contact belt"; docs/model.md, "The contact belt's weak form").
 *
 * The physics is in generated kernels (derive/belt.py, derive/functions.py): tcg_belt_setup (what
 * the assembly needs at theta0), tcg_belt_point (at one point of the rule: the chain matrix of the
 * basis' derivatives and the weak form's law), tcg_belt_px / tcg_belt_ry (the 1-D bases).  Here:
 * the loop over the Gauss rule, the tensor-product basis, the linear algebra and the tensionless
 * foundation's active set on the rule's points.
 *
 * Unknowns u[TC_BELT_NU(nx, ny)]: the even y-modes' coefficients a_ik (i < nx across, k < ny:
 * L_2k along y; index i ny + k), the odd ones (L_2k+1; nx ny + i ny + k), omega1 [m], omega2
 * [rad], theta0.  The odd block is solved only when C_m V != 0 (or with TC_BELT_ODD): without the
 * damping term of (48) the weak form does not couple it to the rest, whose loads are all even in
 * y, so it is exactly zero. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "tc_driver.h"
#include "tc_linalg.h"
#include "tirecasadi_belt_rules.h"

#define NXM TC_BELT_NX_MAX
#define NL (2 * TC_BELT_NY_MAX)
#define NPX (3 * NXM) /* tcg_belt_px: P_i, P_i', P_i'' */
#define NRY (3 * NL)  /* tcg_belt_ry: R_j, R_j', R_j'' */
#define HIST 64       /* active sets remembered to detect a cycle */

int tc_belt_basis_ok(int nx, int ny) { return nx >= 1 && nx <= NXM && ny >= 1 && ny <= TC_BELT_NY_MAX; }

/* Gauss-Legendre points (across, along) of basis (nx, ny): exact for the weak form's polynomial
 * integrands (degree 2 nx + 7 in xi, 4 ny + 8 in s; derive/belt.py rule_points) */
static void rule_size(int nx, int ny, int *mx, int *ms) {
  *mx = nx + 4;
  *ms = 2 * ny + 5;
}

typedef struct {
  int nx, ny, nb, n, mx, ms, npts;
  double *As, *Af, *LU, *r, *phi, *h, *ptx, *pty, *ptw, *chi, *d, *px, *ry, *hist;
  int *perm;
} belt_ws;

static size_t a8(size_t n) { return (n + 7) & ~(size_t)7; }

/* the belt's part of work, in doubles, laid out in ws (NULL base: sizes only) */
static size_t belt_layout(int nx, int ny, belt_ws *ws, double *base) {
  belt_ws w;
  w.nx = nx, w.ny = ny;
  const int nbm = 2 * nx * ny, n = nbm + 2;
  rule_size(nx, ny, &w.mx, &w.ms);
  w.npts = w.mx * w.ms;
  size_t off = 0;
#define TAKE(field, count)                     \
  do {                                         \
    w.field = base ? base + off : NULL;        \
    off += a8((size_t)(count));                \
  } while (0)
  TAKE(As, (size_t)n * n);
  TAKE(Af, (size_t)n * n);
  TAKE(LU, (size_t)n * n);
  TAKE(r, n);
  TAKE(phi, (size_t)w.npts * nbm);
  TAKE(h, (size_t)w.npts * nbm);
  TAKE(ptx, w.npts);
  TAKE(pty, w.npts);
  TAKE(ptw, w.npts);
  TAKE(chi, w.npts);
  TAKE(d, (size_t)6 * nbm);
  TAKE(px, (size_t)w.mx * NPX + 2 * NPX);
  TAKE(ry, (size_t)w.ms * NRY);
  TAKE(hist, HIST);
#undef TAKE
  w.perm = base ? (int *)(base + off) : NULL;
  off += a8((size_t)n);   /* ints in double slots */
  w.nb = nbm, w.n = n;
  if (ws) *ws = w;
  return off;
}

long long tc_belt_work_size(int nx, int ny) {
  if (!tc_belt_basis_ok(nx, ny)) return -1;
  return tc_work_size() + (long long)belt_layout(nx, ny, NULL, NULL);
}

/* basis function a: parity par, across i, along k -> Legendre L_j, j = 2k + par */
static void basis_index(const belt_ws *w, int a, int *i, int *j) {
  const int blk = w->nx * w->ny, par = a >= blk, rem = a - par * blk;
  *i = rem / w->ny;
  *j = 2 * (rem % w->ny) + par;
}

/* derivatives d[a*6 + 0..5] (w, w_x, w_y, w_xx, w_yy, w_xy) of every basis function at a point:
 * M (row-major 6 x 9, product c = 3 b + a of P^(a) R^(b)) times the products */
static void basis_derivatives(const belt_ws *w, int nb, const double *M, const double *P, const double *R,
                              double *d) {
  for (int a = 0; a < nb; ++a) {
    int i, j;
    basis_index(w, a, &i, &j);
    double pr[9];
    for (int bb = 0; bb < 3; ++bb)
      for (int aa = 0; aa < 3; ++aa) pr[3 * bb + aa] = P[aa * NXM + i] * R[bb * NL + j];
    for (int row = 0; row < 6; ++row) {
      double acc = 0.0;
      for (int c = 0; c < 9; ++c) acc += M[row * 9 + c] * pr[c];
      d[a * 6 + row] = acc;
    }
  }
}

static int point(const double *S, double xi, double s, double *pt, double *work) {
  const double *in[3] = {&xi, &s, S};
  double *out[1] = {pt};
  return tc__call(tcg_belt_point, in, 3, out, 1, work);
}

/* The assembly at a setup S (layout BELT_SETUP): the structural matrix As (bending, membrane),
 * the foundation's values at the rule's points (phi_a, h_a = dq/du_a), the constant rows r, all
 * rows divided by W (row (60) by W b).  Rows: the nb Galerkin rows, (56), (60). */
static int assemble(belt_ws *w, const double *S, int nb, double *work) {
  const int N = w->n;
  const double W = S[TC_BS_W], b = S[TC_BS_b], p = S[TC_BS_p];
  memset(w->As, 0, sizeof(double) * (size_t)N * N);
  memset(w->r, 0, sizeof(double) * (size_t)N);
  const double *xs = TC_BELT_RULE_NODE + TC_BELT_RULE_START[w->mx], *xw = TC_BELT_RULE_WEIGHT + TC_BELT_RULE_START[w->mx];
  const double *ss = TC_BELT_RULE_NODE + TC_BELT_RULE_START[w->ms], *sw = TC_BELT_RULE_WEIGHT + TC_BELT_RULE_START[w->ms];
  for (int l = 0; l < w->mx + 2; ++l) {  /* the rule's lines and the two edges xi = -1, +1 */
    const double xv = l < w->mx ? xs[l] : (l == w->mx ? -1.0 : 1.0);
    const double *in[1] = {&xv};
    double *out[1] = {w->px + (size_t)l * NPX};
    if (tc__call(tcg_belt_px, in, 1, out, 1, work)) return 1;
  }
  for (int m = 0; m < w->ms; ++m) {
    const double *in[1] = {&ss[m]};
    double *out[1] = {w->ry + (size_t)m * NRY};
    if (tc__call(tcg_belt_ry, in, 1, out, 1, work)) return 1;
  }
  double pt[TC_N_BELT_POINT];
  for (int l = 0; l < w->mx; ++l) {
    const double *P = w->px + (size_t)l * NPX;
    for (int m = 0; m < w->ms; ++m) {
      const int k = l * w->ms + m;
      if (point(S, xs[l], ss[m], pt, work)) return 1;
      const double *M = pt + TC_BP_M_0_0, *Cu = pt + TC_BP_C_0_0, *g = pt + TC_BP_g_0;
      const double wt = xw[l] * sw[m] * pt[TC_BP_jac] / W;
      w->ptx[k] = pt[TC_BP_x];
      w->pty[k] = pt[TC_BP_y];
      w->ptw[k] = wt;
      basis_derivatives(w, nb, M, P, w->ry + (size_t)m * NRY, w->d);
      double C[36];
      for (int i = 0, u = 0; i < 6; ++i)
        for (int j = i; j < 6; ++j, ++u) C[i * 6 + j] = C[j * 6 + i] = Cu[u];
      for (int a = 0; a < nb; ++a) {
        const double *da = w->d + a * 6;
        double Cd[6];
        for (int i = 0; i < 6; ++i) {
          double acc = 0.0;
          for (int j = 0; j < 6; ++j) acc += C[i * 6 + j] * da[j];
          Cd[i] = wt * acc;
        }
        double *row = w->As + (size_t)a * N;
        for (int bb = a; bb < nb; ++bb) {
          const double *db = w->d + bb * 6;
          row[bb] += Cd[0] * db[0] + Cd[1] * db[1] + Cd[2] * db[2] + Cd[3] * db[3] + Cd[4] * db[4] + Cd[5] * db[5];
        }
        double hh = 0.0;
        for (int i = 0; i < 6; ++i) hh += g[i] * da[i];
        w->phi[(size_t)k * nb + a] = da[0];
        w->h[(size_t)k * nb + a] = hh;
        w->r[a] += wt * p * da[0];     /* + int int p v dA */
      }
    }
  }
  for (int a = 0; a < nb; ++a)          /* the structural part is symmetric */
    for (int bb = 0; bb < a; ++bb) w->As[(size_t)a * N + bb] = w->As[(size_t)bb * N + a];
  /* the edge springs' work (49)-(52): + int g_i v dy on x = -+b/2, the even modes only */
  const double *P1 = w->px + (size_t)w->mx * NPX, *P2 = w->px + (size_t)(w->mx + 1) * NPX;
  for (int a = 0; a < nb; ++a) {
    int i, j;
    basis_index(w, a, &i, &j);
    if (j % 2) continue;
    w->r[a] += (P1[i] * S[TC_BS_edge1_0 + j / 2] + P2[i] * S[TC_BS_edge2_0 + j / 2]) / W;
  }
  w->r[w->nb] = -1.0;                               /* (56): int int q dA - W */
  w->r[w->nb + 1] = S[TC_BS_M_ext] / (W * b);       /* (60): int int x q dA + M_ext */
  return 0;
}

/* q at rule point k from u (the linear law, before clipping) */
static double point_q(const belt_ws *w, int nb, int k, const double *S, const double *u) {
  const double *h = w->h + (size_t)k * nb;
  double q = S[TC_BS_K_m] * (u[w->nb] + u[w->nb + 1] * w->ptx[k]);
  for (int a = 0; a < nb; ++a) q += h[a] * u[a];
  return q;
}

/* Af += sign * (the foundation's part of point k): rows t = (-phi_a, 1, x/b), columns h = (h_a, K_m, K_m x) */
static void foundation_point(belt_ws *w, int nb, int k, const double *S, double sign) {
  const int N = w->n;
  const double Km = S[TC_BS_K_m], b = S[TC_BS_b], x = w->ptx[k], wt = sign * w->ptw[k];
  const double *phi = w->phi + (size_t)k * nb, *h = w->h + (size_t)k * nb;
  double hc[TC_BELT_NX_MAX * 2 * TC_BELT_NY_MAX + 2];
  for (int a = 0; a < nb; ++a) hc[a] = h[a];
  hc[nb] = Km, hc[nb + 1] = Km * x;
  for (int rr = 0; rr < nb + 2; ++rr) {
    const double t = rr < nb ? -phi[rr] : (rr == nb ? 1.0 : x / b);
    double *row = w->Af + (size_t)(rr < nb ? rr : (rr == nb ? w->nb : w->nb + 1)) * N;
    for (int cc = 0; cc < nb; ++cc) row[cc] += wt * t * hc[cc];
    row[w->nb] += wt * t * hc[nb];
    row[w->nb + 1] += wt * t * hc[nb + 1];
  }
}

static uint64_t set_hash(const double *chi, int n) {
  uint64_t hsh = 1469598103934665603ULL;
  for (int k = 0; k < n; ++k) hsh = (hsh ^ (uint64_t)(chi[k] != 0.0)) * 1099511628211ULL;
  return hsh;
}

/* (As + Af) u = -r over the solved unknowns (the first nb, then omega1, omega2 at w->nb, w->nb + 1) */
static int linear_solve(belt_ws *w, int nb, double *u) {
  const int n = nb + 2, N = w->n;
  double rhs[TC_BELT_NX_MAX * 2 * TC_BELT_NY_MAX + 2];
  for (int i = 0; i < n; ++i) {
    const int I = i < nb ? i : w->nb + (i - nb);
    rhs[i] = -w->r[I];
    for (int j = 0; j < n; ++j) {
      const int J = j < nb ? j : w->nb + (j - nb);
      w->LU[(size_t)i * n + j] = w->As[(size_t)I * N + J] + w->Af[(size_t)I * N + J];
    }
  }
  if (tc_dense_solve(n, w->LU, rhs, w->perm)) return 1;
  for (int i = 0; i < n; ++i) {
    if (!isfinite(rhs[i])) return 1;
    u[i < nb ? i : w->nb + (i - nb)] = rhs[i];
  }
  return 0;
}

/* inf-norm of the scaled rows (As + Af) u + r */
static double residual(const belt_ws *w, int nb, const double *u) {
  const int n = nb + 2, N = w->n;
  double m = 0.0;
  for (int i = 0; i < n; ++i) {
    const int I = i < nb ? i : w->nb + (i - nb);
    double acc = w->r[I];
    for (int j = 0; j < n; ++j) {
      const int J = j < nb ? j : w->nb + (j - nb);
      acc += (w->As[(size_t)I * N + J] + w->Af[(size_t)I * N + J]) * u[J];
    }
    if (!(fabs(acc) <= m)) m = fabs(acc);
  }
  return m;
}

/* The belt at a setup: bilateral, one linear solve; tensionless, the active set on the rule's
 * points (a point is in contact where the linear law's q > 0) until it no longer changes.
 * Returns TC_CONVERGED, TC_NOT_CONVERGED (singular, non-finite, or the set cycles / does not
 * settle in TC_BELT_ACTIVE_MAX sweeps: stats->active_cycle says which). */
static int belt_solve(belt_ws *w, const double *S, int foundation, int odd, double *u, double tol,
                      tc_belt_stats *st, double *work) {
  const int nb = odd ? w->nb : w->nb / 2;
  for (int a = 0; a < w->n; ++a) u[a] = 0.0;
  if (assemble(w, S, nb, work)) return TC_NOT_CONVERGED;
  memset(w->Af, 0, sizeof(double) * (size_t)w->n * w->n);
  for (int k = 0; k < w->npts; ++k) {
    w->chi[k] = 1.0;
    foundation_point(w, nb, k, S, 1.0);
  }
  int sweeps = 0, status = TC_NOT_CONVERGED, nh = 0;
  for (;;) {
    if (linear_solve(w, nb, u)) break;
    ++sweeps;
    if (foundation == TC_FOUNDATION_BILATERAL) { status = TC_CONVERGED; break; }
    int changed = 0;
    for (int k = 0; k < w->npts; ++k) {
      const double on = point_q(w, nb, k, S, u) > 0.0 ? 1.0 : 0.0;
      if (on != w->chi[k]) {
        foundation_point(w, nb, k, S, on - w->chi[k]);
        w->chi[k] = on;
        changed = 1;
      }
    }
    if (!changed) { status = TC_CONVERGED; break; }
    const uint64_t hsh = set_hash(w->chi, w->npts);
    int seen = 0;
    for (int i = 0; i < nh && i < HIST; ++i) seen |= ((uint64_t *)w->hist)[i] == hsh;
    if (seen) { if (st) st->active_cycle = 1; break; }
    ((uint64_t *)w->hist)[nh++ % HIST] = hsh;
    if (sweeps >= TC_BELT_ACTIVE_MAX) break;
  }
  if (st) {
    st->active_sweeps = sweeps;
    int lifted = 0;
    for (int k = 0; k < w->npts; ++k) lifted += w->chi[k] == 0.0;
    st->lifted_points = lifted;
    st->residual_norm = status == TC_CONVERGED ? residual(w, nb, u) : INFINITY;
    if (!(st->residual_norm <= tol)) status = TC_NOT_CONVERGED;
  } else if (status == TC_CONVERGED && !(residual(w, nb, u) <= tol)) {
    status = TC_NOT_CONVERGED;
  }
  return status;
}

/* ------------------------------------------------------------------ entry points */
static int belt_args(const double *prepared, const double *op, int nx, int ny, int foundation, double *work) {
  if (!tc__prepared_ok(prepared) || !tc__op_ok(op) || !work || !tc_belt_basis_ok(nx, ny)) return 0;
  if (((int)prepared[TC_PREP_FORMULATION] & TC_VARIANT_BASE) != TC_CONSISTENT) return 0;
  const int f = foundation & ~TC_BELT_ODD;
  return f == TC_FOUNDATION_BILATERAL || f == TC_FOUNDATION_TENSIONLESS;
}

static int odd_modes(const double *S, int foundation) { return (foundation & TC_BELT_ODD) || S[TC_BS_C_mV] != 0.0; }

/* the setup at theta0 from the table */
static int setup_at(const double *prepared, const double *p, double speed, double theta0, double *S,
                    double *work) {
  double slice[TC_N_TABLE_SLICE];
  if (tc__table_slice(prepared, speed, slice, work)) return 1;
  const double *in[3] = {&theta0, p, slice};
  double *out[1] = {S};
  return tc__call(tcg_belt_setup, in, 3, out, 1, work) || !tc__all_finite(S, TC_N_BELT_SETUP);
}

int tc_solve_belt(const double *prepared, const double *op, int nx, int ny, int foundation, double *u, double tol,
                  tc_belt_stats *stats, double *report, double *work) {
  if (stats) memset(stats, 0, sizeof *stats), stats->residual_norm = INFINITY;
  if (!u || !(tol > 0.0) || !belt_args(prepared, op, nx, ny, foundation, work)) return TC_BAD_INPUT;
  const double *table = prepared + TC_PREP_TABLE;
  if (op[TC_OP_speed] > table[TC_TD_speed_max]) return TC_OUT_OF_RANGE;
  const int form = (int)prepared[TC_PREP_FORMULATION];
  double p[TC_N_PARAMS], slice[TC_N_TABLE_SLICE], z[TC_N_Z], S[TC_N_BELT_SETUP];
  tc__params(prepared + TC_PREP_TIRE, op, form, p);
  const int nu = 2 * nx * ny + 3;
  for (int i = 0; i < nu; ++i) u[i] = NAN;
  if (tc_initial_guess(prepared, op, z, work) || tc__table_slice(prepared, op[TC_OP_speed], slice, work))
    return TC_BAD_INPUT;
  double th = z[TC_Z_theta0];
  if (tc__theta0_from_load(form, p, slice, &th, tol, work)) {
    double range[2];
    if (tc__load_bounds(form, p, slice, table, range, work) == 0 &&
        (op[TC_OP_load] < range[0] || op[TC_OP_load] > range[1]))
      return TC_OUT_OF_RANGE;
    return TC_NOT_CONVERGED;
  }
  if (setup_at(prepared, p, op[TC_OP_speed], th, S, work)) return TC_NOT_CONVERGED;
  belt_ws w;
  belt_layout(nx, ny, &w, work + tc_work_size());
  const int status = belt_solve(&w, S, foundation & ~TC_BELT_ODD, odd_modes(S, foundation), u, tol, stats, work);
  u[nu - 1] = th;
  if (status != TC_CONVERGED) return status;
  /* the report of the standard plane and theta0 (the quintic's slots a0..a5 are NaN) */
  double own[TC_N_REPORT], Q[TC_N_RING_Q];
  double *rep = report ? report : own;
  for (int k = 0; k < TC_N_Z; ++k) z[k] = 0.0;
  z[TC_Z_omega1hat] = u[nu - 3] / prepared[TC_PREP_TIRE + TC_TIRE_a];
  z[TC_Z_omega2] = u[nu - 2];
  z[TC_Z_theta0] = th;
  if (tc__slice_response(slice, th, Q, NULL, work) || tc_report_q(form, prepared + TC_PREP_TIRE, op, z, Q, rep, work))
    return TC_NOT_CONVERGED;
  for (int k = TC_REPORT_a0; k <= TC_REPORT_a5; ++k) rep[k] = NAN;
  return tc__in_range(rep, table[TC_TD_theta_min], table[TC_TD_theta_max]) ? TC_CONVERGED : TC_OUT_OF_RANGE;
}

/* the state of a belt solution u at op: p, the setup at u's theta0 */
static int of_belt(const double *prepared, const double *op, int nx, int ny, int foundation, const double *u,
                   double *S, double *work) {
  if (!u || !belt_args(prepared, op, nx, ny, foundation, work)) return 1;
  const int nu = 2 * nx * ny + 3;
  if (!tc__all_finite(u, nu) || !(u[nu - 1] > 0.0)) return 1;
  double p[TC_N_PARAMS];
  tc__params(prepared + TC_PREP_TIRE, op, (int)prepared[TC_PREP_FORMULATION], p);
  return setup_at(prepared, p, op[TC_OP_speed], u[nu - 1], S, work);
}

/* the linear law's q at (xi, s) from u, and w, w_y */
static int q_at(const double *S, int nx, int ny, const double *u, double xi, double s, double *q, double *wv,
                double *work) {
  belt_ws w;
  w.nx = nx, w.ny = ny;
  const int nb = 2 * nx * ny;
  double P[NPX], R[NRY], pt[TC_N_BELT_POINT], d[6 * TC_BELT_NX_MAX * 2 * TC_BELT_NY_MAX];
  const double *in[1] = {&xi};
  double *out[1] = {P};
  if (tc__call(tcg_belt_px, in, 1, out, 1, work)) return 1;
  in[0] = &s, out[0] = R;
  if (tc__call(tcg_belt_ry, in, 1, out, 1, work) || point(S, xi, s, pt, work)) return 1;
  basis_derivatives(&w, nb, pt + TC_BP_M_0_0, P, R, d);
  double acc[6] = {0};
  for (int a = 0; a < nb; ++a)
    for (int i = 0; i < 6; ++i) acc[i] += u[a] * d[a * 6 + i];
  const double *g = pt + TC_BP_g_0;
  double qq = S[TC_BS_K_m] * (u[nb] + u[nb + 1] * pt[TC_BP_x]);
  for (int i = 0; i < 6; ++i) qq += g[i] * acc[i];
  *q = qq;
  if (wv) wv[0] = acc[0], wv[1] = acc[2];
  return 0;
}

int tc_belt_pressure(const double *prepared, const double *op, int nx, int ny, int foundation, const double *u,
                     int n, const double *x, const double *y, double *q, int *inside, double *work) {
  double S[TC_N_BELT_SETUP];
  if (n < 0 || (n > 0 && (!x || !y || !q))) return TC_BAD_INPUT;
  if (of_belt(prepared, op, nx, ny, foundation, u, S, work)) return TC_BAD_INPUT;
  for (int i = 0; i < n; ++i)
    if (!isfinite(x[i]) || !isfinite(y[i])) return TC_BAD_INPUT;   /* before any q[i] is written */
  const int tensionless = (foundation & ~TC_BELT_ODD) == TC_FOUNDATION_TENSIONLESS;
  for (int i = 0; i < n; ++i) {
    double xs[2];
    const double *in[3] = {&x[i], &y[i], S};
    double *out[1] = {xs};
    if (tc__call(tcg_belt_coords, in, 3, out, 1, work)) return TC_BAD_INPUT;
    const int in_i = fabs(xs[0]) <= 1.0 && fabs(xs[1]) <= 1.0;
    double qi = 0.0;
    if (in_i && q_at(S, nx, ny, u, xs[0], xs[1], &qi, NULL, work)) return TC_BAD_INPUT;
    if (tensionless && qi < 0.0) qi = 0.0;
    q[i] = in_i ? qi : 0.0;
    if (inside) inside[i] = in_i;
  }
  return TC_CONVERGED;
}

/* the unclipped linear law at points (xi, s) of the rule's coordinates (for the floating-up
 * region: q < 0 there is where a tensionless belt leaves the road) */
int tc_belt_pressure_rule(const double *prepared, const double *op, int nx, int ny, int foundation, const double *u,
                          int n, const double *xi, const double *s, double *q, double *wbar, double *work) {
  double S[TC_N_BELT_SETUP];
  if (n < 0 || (n > 0 && (!xi || !s || !q))) return TC_BAD_INPUT;
  if (of_belt(prepared, op, nx, ny, foundation, u, S, work)) return TC_BAD_INPUT;
  for (int i = 0; i < n; ++i)
    if (!(fabs(xi[i]) <= 1.0) || !(fabs(s[i]) <= 1.0)) return TC_BAD_INPUT;
  for (int i = 0; i < n; ++i) {
    double wv[2];
    if (q_at(S, nx, ny, u, xi[i], s[i], &q[i], wv, work)) return TC_BAD_INPUT;
    if (wbar) wbar[i] = wv[0];
  }
  return TC_CONVERGED;
}

/* int int q dA, int int x q dA, int int y q dA [N, N m, N m] of the reported (clipped when
 * tensionless) q by the solve's own rule: the rows (56), (60) hold for these */
int tc_belt_moments(const double *prepared, const double *op, int nx, int ny, int foundation, const double *u,
                    double *moments, double *work) {
  double S[TC_N_BELT_SETUP];
  if (!moments || of_belt(prepared, op, nx, ny, foundation, u, S, work)) return TC_BAD_INPUT;
  int mx, ms;
  rule_size(nx, ny, &mx, &ms);
  const double *xs = TC_BELT_RULE_NODE + TC_BELT_RULE_START[mx], *xw = TC_BELT_RULE_WEIGHT + TC_BELT_RULE_START[mx];
  const double *ss = TC_BELT_RULE_NODE + TC_BELT_RULE_START[ms], *sw = TC_BELT_RULE_WEIGHT + TC_BELT_RULE_START[ms];
  const int tensionless = (foundation & ~TC_BELT_ODD) == TC_FOUNDATION_TENSIONLESS;
  double m0 = 0.0, m1 = 0.0, m2 = 0.0, pt[TC_N_BELT_POINT];
  for (int l = 0; l < mx; ++l)
    for (int m = 0; m < ms; ++m) {
      double q;
      if (q_at(S, nx, ny, u, xs[l], ss[m], &q, NULL, work) || point(S, xs[l], ss[m], pt, work)) return TC_BAD_INPUT;
      if (tensionless && q < 0.0) q = 0.0;
      const double wt = xw[l] * sw[m] * pt[TC_BP_jac];
      m0 += wt * q, m1 += wt * pt[TC_BP_x] * q, m2 += wt * pt[TC_BP_y] * q;
    }
  moments[0] = m0, moments[1] = m1, moments[2] = m2;
  return TC_CONVERGED;
}

/* the setup vector at u's theta0 (layout BELT_SETUP): the belt's problem as the assembly sees it */
int tc_belt_setup(const double *prepared, const double *op, int nx, int ny, int foundation, const double *u,
                  double *setup, double *work) {
  if (!setup) return TC_BAD_INPUT;
  return of_belt(prepared, op, nx, ny, foundation, u, setup, work) ? TC_BAD_INPUT : TC_CONVERGED;
}
