/* tc_belt.c - the contact belt's weak form (consistent formulation; tirecasadi.h, "The converged
 * contact belt"; docs/model.md, "The contact belt's weak form").
 *
 * The physics is in generated kernels (derive/belt.py, derive/functions.py): tcg_belt_setup (what
 * the assembly needs at theta0), tcg_belt_point (at one point of the rule: the chain matrix of the
 * basis' derivatives and the weak form's law), tcg_belt_px / tcg_belt_ry (the 1-D bases).  Here:
 * the loop over the Gauss rule, the tensor-product basis, the linear algebra and the tensionless
 * foundation's contact line on the rule's lines ("the clipped foundation on the rule's lines").
 *
 * Unknowns u[TC_BELT_NU(nx, ny)]: the even y-modes' coefficients a_ik (i < nx across, k < ny:
 * L_2k along y; index i ny + k), the odd ones (L_2k+1; nx ny + i ny + k), omega1 [m], omega2
 * [rad], theta0.  The odd block is solved only when C_m V != 0 (or with TC_BELT_ODD): without the
 * damping term of (48) the weak form does not couple it to the rest, whose loads are all even in
 * y, so it is exactly zero. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "tc_belt.h"
#include "tc_driver.h"
#include "tc_linalg.h"
#include "tirecasadi_belt_rules.h"

#define NXM TC_BELT_NX_MAX
#define NL (2 * TC_BELT_NY_MAX)
#define NPX (3 * NXM) /* tcg_belt_px: P_i, P_i', P_i'' */
#define NRY (3 * NL)  /* tcg_belt_ry: R_j, R_j', R_j'' */
#define HIST 64       /* contact patterns remembered (full steps onto new ones) */
#define NSAMP 4       /* a line's bracketing sample: NSAMP points per rule point along it */
#define SEG_MAX ((TC_BELT_RULE_MAX + 2) / 2)   /* lifted intervals of a line (q has < ms roots) */
#define SEGW (1 + 2 * SEG_MAX)                  /* a line's record: the count, then the (a, b) pairs */
#define CUT_MAX (4 * SEG_MAX + 2)               /* the panels' ends across: the roots of q at both ends, and -+1 */
#define VMAX ((CUT_MAX - 1) * TC_BELT_RULE_MAX)  /* virtual lines: the rule across on each panel */
#define ROOT_F 1e-15 /* the contact line has stopped moving: the rows' change from its last move, of max |q| */
#define CUT_Q 1e-12  /* the panels' cuts have stopped moving: q at the ends there, of max |q| (the rule across
                         moves with a cut at first order where a panel holds an event that is not cut) */
#define SLIVER 1e-12  /* an interval where |q| stays below this fraction of max |q| keeps its neighbour's state */

/* a value that is exactly 0, skipped as such: in the tangent build (tc_belt_tangent.cpp, over dual
 * numbers) only when its derivatives are 0 too, so that a skip does not drop a derivative that is not
 * (e.g. the anticlastic load -D_xy/a at D_xy = 0) */
#ifdef TC_BELT_TANGENT
#define TC_ZERO(x) tc_dual_is_zero(x)
#else
#define TC_ZERO(x) ((x) == 0.0)
#endif

#ifndef TC_BELT_TANGENT
int tc_belt_basis_ok(int nx, int ny) { return nx >= 1 && nx <= NXM && ny >= 1 && ny <= TC_BELT_NY_MAX; }
#endif

/* Gauss-Legendre points (across, along) of basis (nx, ny): exact for the weak form's polynomial
 * integrands (derive/belt.py rule_points, generated into tirecasadi_belt_rules.h) */
static void rule_size(int nx, int ny, int *mx, int *ms) {
  *mx = TC_BELT_RULE_X(nx);
  *ms = TC_BELT_RULE_S(ny);
}

/* what is kept of each rule point (l, m), at pts + PT_SIZE (l ms + m): the structural 9 x 9 law
 * G = wt M^T C M in the products P^(a) R^(b) (c = 3 b + a), the pressure's test and trial rows
 * m0 = M[0, :] (phi) and mg = M^T g (dq/du), the weight wt = w_l w_m dA/(dxi ds) / W, x, y */
#define PT_G 0
#define PT_M0 81
#define PT_MG 90
#define PT_WT 99
#define PT_X 100
#define PT_Y 101
/* the three slot unknowns' columns and rows at the point: q = .. + sum_k h_k u_ok, and the slot rows'
 * test values t_k (clamped ends: omega1, omega2 with rows (56), (60), t = 1, x/b, h = K_m, K_m x, and
 * a third slot held at 0; the junction: the end slope s, the end section's tilt psi and the end
 * moment m / (W b), rows (56), (60) and the end mode's, t = 1, x/b, -Phi, h = g . dPhi,
 * -K_m (x + sigma b/2), 0); the junction's structural couplings of the end mode Phi:
 * ce = wt M^T C dPhi (9 products), ee = wt dPhi^T C dPhi (the tilt is rigid: none) */
#define PT_T1 102
#define PT_H1 105
#define PT_CE 108
#define PT_EE 117
#define PT_MXX 118   /* M[3, :]: w_xx of the products (the junction's anticlastic load) */
#define PT_SIZE 127
#define NSLOT 3

/* per-point data of a line the foundation's rows need (VP_*): m0, mg, the slots' h and t, and
 * dA/(dxi ds) / W; a virtual line's interpolated from the rule's lines (each a polynomial in xi of
 * degree < mx at fixed s: the basis' (ybar/c)^4 P_i, its 1/ybar of w_y, the slots' linear x) */
#define VP_M0 0
#define VP_MG 9
#define VP_H 18
#define VP_T 21
#define VP_JW 24
#define VP_SIZE 25
typedef struct {
  double lw;                               /* the line's weight across x its dA/(dxi ds) / W */
  double P[NPX];                           /* tcg_belt_px at its xi */
  double pd[TC_BELT_RULE_MAX * VP_SIZE];   /* point m's VP_* at pd + m VP_SIZE */
} vline;

static size_t a8(size_t n) { return (n + 7) & ~(size_t)7; }

/* the belt's part of work, in doubles, laid out in ws (NULL base: sizes only) */
static size_t belt_layout(int nx, int ny, belt_ws *ws, double *base) {
  belt_ws w;
  w.nx = nx, w.ny = ny;
  const int nbm = 2 * nx * ny, n = nbm + NSLOT, nyt = 2 * ny;
  rule_size(nx, ny, &w.mx, &w.ms);
  w.npts = w.mx * w.ms;
  size_t off = 0;
#define TAKE(field, count)                     \
  do {                                         \
    w.field = base ? base + off : NULL;        \
    off += a8((size_t)(count));                \
  } while (0)
  TAKE(A, (size_t)n * n);
  TAKE(LU, (size_t)n * n);
  TAKE(r, n);
  TAKE(pts, (size_t)w.npts * PT_SIZE);
  TAKE(sc, w.npts);
  TAKE(H, (size_t)9 * nyt * nyt);
  TAKE(Wk, (size_t)3 * nx * nyt * nyt);
  TAKE(T, (size_t)9 * 3 * nyt);
  TAKE(Z, (size_t)3 * nyt);
  TAKE(vphi, nbm);
  TAKE(vh, nbm);
  TAKE(d, (size_t)6 * nbm);
  TAKE(px, (size_t)w.mx * NPX + 2 * NPX);
  TAKE(ry, (size_t)w.ms * NRY);
  TAKE(A0, (size_t)n * n);
  TAKE(qA, w.npts);
  TAKE(q0, w.npts);
  TAKE(cuts, CUT_MAX);
  TAKE(vseg, (size_t)(CUT_MAX - 1) * w.mx * SEGW);
  TAKE(lts, (size_t)w.ms * w.ms);
  TAKE(smps, (size_t)(NSAMP * w.ms + 1) * 2 * w.ms);
  TAKE(ltx, (size_t)w.mx * w.mx);
  TAKE(smpx, (size_t)(NSAMP * w.mx + 1) * 2 * w.mx);
  TAKE(F0, (size_t)3 * nyt * w.ms);
  TAKE(F1, (size_t)3 * nyt * w.ms);
  TAKE(G1, (size_t)3 * nyt * w.ms);
  TAKE(hist, HIST);
  TAKE(vl, (sizeof(vline) + sizeof(double) - 1) / sizeof(double));
#undef TAKE
  w.perm = base ? (int *)(base + off) : NULL;
  off += a8((size_t)n);   /* ints in double slots */
  w.nb = nbm, w.n = n, w.warm = 0;
  if (ws) *ws = w;
  return off;
}

#ifndef TC_BELT_TANGENT
long long tc_belt_work_size(int nx, int ny) {
  if (!tc_belt_basis_ok(nx, ny)) return -1;
  return tc_work_size() + (long long)belt_layout(nx, ny, NULL, NULL);
}
#endif

/* the y-mode yk (< nyt: the even modes, then the odd) -> its Legendre index, and the basis
 * function (i, yk) -> its unknown */
static int ymode_j(const belt_ws *w, int yk) { return yk < w->ny ? 2 * yk : 2 * (yk - w->ny) + 1; }
static int unknown(const belt_ws *w, int i, int yk) {
  return yk < w->ny ? i * w->ny + yk : w->nx * w->ny + i * w->ny + (yk - w->ny);
}

/* the slot in u (and in A's rows and columns) of solved unknown i: the first nb, then omega1, omega2 */
static int slot(const belt_ws *w, int nb, int i) { return i < nb ? i : w->nb + (i - nb); }

/* Z[a][yk] = sum_i P^(a)_i u_(i, yk): u's modes along y on one line xi (P: tcg_belt_px's values) */
static void line_modes(const belt_ws *w, int nyt, const double *P, const double *u, double *Z) {
  for (int a = 0; a < 3; ++a)
    for (int yk = 0; yk < nyt; ++yk) {
      double acc = 0.0;
      for (int i = 0; i < w->nx; ++i) acc += P[a * NXM + i] * u[unknown(w, i, yk)];
      Z[a * nyt + yk] = acc;
    }
}

/* D[3 b + a] = sum_yk Z[a][yk] R^(b)_yk: u's coefficients of the products P^(a) R^(b) at one point of
 * the line (R: tcg_belt_ry's values); the chain matrix M then gives u's derivatives, M D */
static void point_products(const belt_ws *w, int nyt, const double *Z, const double *R, double *D) {
  for (int b = 0; b < 3; ++b)
    for (int a = 0; a < 3; ++a) {
      double acc = 0.0;
      for (int yk = 0; yk < nyt; ++yk) acc += Z[a * nyt + yk] * R[b * NL + ymode_j(w, yk)];
      D[3 * b + a] = acc;
    }
}

static int point(const double *S, double xi, double s, double *pt, double *work) {
  const double *in[3] = {&xi, &s, S};
  double *out[1] = {pt};
  return tc__call(tcg_belt_point, in, 3, out, 1, work);
}

#define XV(w, l, a, i) ((w)->px[(size_t)(l) * NPX + (a) * NXM + (i)])
#define YV(w, m, b, yk) ((w)->ry[(size_t)(m) * NRY + (b) * NL + ymode_j((w), (yk))])

/* out[unknown(i, yk)] += sum over the points m of rule line l of sc[m] e_m . pi_(i,yk)(m), e_m the 9
 * values at pts + off of point (l, m) and pi the products P^(a)_i R^(b)_yk: the s sum first, then
 * the xi one (sum factorisation); points with sc[m] = 0 skipped (TC_ZERO) */
static void contract_line(belt_ws *w, int nyt, int l, int off, const double *sc, double *out) {
  double *T = w->T;   /* T[a][yk] */
  memset(T, 0, sizeof(double) * 3 * (size_t)nyt);
  for (int m = 0; m < w->ms; ++m) {
    const int k = l * w->ms + m;
    if (TC_ZERO(sc[m])) continue;
    const double *e = w->pts + (size_t)k * PT_SIZE + off;
    for (int b = 0; b < 3; ++b)
      for (int yk = 0; yk < nyt; ++yk) {
        const double yv = sc[m] * YV(w, m, b, yk);
        for (int a = 0; a < 3; ++a) T[a * nyt + yk] += e[3 * b + a] * yv;
      }
  }
  for (int i = 0; i < w->nx; ++i)
    for (int yk = 0; yk < nyt; ++yk) {
      double acc = 0.0;
      for (int a = 0; a < 3; ++a) acc += XV(w, l, a, i) * T[a * nyt + yk];
      out[unknown(w, i, yk)] += acc;
    }
}

/* the same over every line (sc[k] at rule point k): a vector of the weak form */
static void contract_vector(belt_ws *w, int nyt, int off, const double *sc, double *out) {
  for (int l = 0; l < w->mx; ++l) contract_line(w, nyt, l, off, sc + (size_t)l * w->ms, out);
}

/* the slots' trial values at a point of x [m]: h_k their part of q (q = .. + sum_k h_k u_ok), l_k of
 * the lift w (w = .. + sum_k l_k u_ok).  Clamped ends: omega1, omega2, 0 with h = K_m, K_m x, 0 and
 * l = 0 (wbar is relative to their plane); the junction: the end slope, the tilt, the end moment with
 * h = g . dPhi (q_end), -K_m (x + sigma b/2), 0 and l = Phi (w_end), x + sigma b/2, 0. */
static void slot_law(const double *S, double x, double q_end, double w_end, double *h, double *l) {
  const double Km = S[TC_BS_K_m];
  if (S[TC_BS_junction] != 0.0) {
    const double arm = x + 0.5 * S[TC_BS_sigma] * S[TC_BS_b];   /* the tilt about the leaning edge */
    h[0] = q_end, h[1] = -Km * arm, l[0] = w_end, l[1] = arm;
  } else {
    h[0] = Km, h[1] = Km * x, l[0] = l[1] = 0.0;
  }
  h[2] = l[2] = 0.0;
}

/* The assembly at a setup S (layout BELT_SETUP): the point laws, then by sum factorisation the
 * matrix A = structural (bending, membrane) + foundation (every point in contact) and the
 * constant rows r, all rows divided by W (row (60) by W b).  Rows and columns: the nb Galerkin
 * unknowns, then the slots at w->nb + k (rows (56), (60) and the third: see PT_T1). */
static int assemble(belt_ws *w, const double *S, int nb, double *work) {
  const int N = w->n, nyt = nb / w->nx;
  const double W = S[TC_BS_W], b = S[TC_BS_b], p = S[TC_BS_p];
  const int junction = S[TC_BS_junction] != 0.0;
  memset(w->A, 0, sizeof(double) * (size_t)N * N);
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
  /* the point laws: G = wt M^T C M, m0, mg */
  double kp[TC_N_BELT_POINT];
  for (int l = 0; l < w->mx; ++l)
    for (int m = 0; m < w->ms; ++m) {
      const int k = l * w->ms + m;
      double *pt = w->pts + (size_t)k * PT_SIZE;
      if (point(S, xs[l], ss[m], kp, work)) return 1;
      const double *M = kp + TC_BP_M_0_0, *Cu = kp + TC_BP_C_0_0, *g = kp + TC_BP_g_0;
      const double wt = xw[l] * sw[m] * kp[TC_BP_jac] / W;
      double C[36], CM[54], lift[NSLOT];
      for (int i = 0, u = 0; i < 6; ++i)
        for (int j = i; j < 6; ++j, ++u) C[i * 6 + j] = C[j * 6 + i] = Cu[u];
      for (int i = 0; i < 6; ++i)
        for (int c = 0; c < 9; ++c) {
          double acc = 0.0;
          for (int j = 0; j < 6; ++j) acc += C[i * 6 + j] * M[j * 9 + c];
          CM[i * 9 + c] = acc;
        }
      for (int c = 0; c < 9; ++c) {
        for (int c2 = 0; c2 < 9; ++c2) {
          double acc = 0.0;
          for (int i = 0; i < 6; ++i) acc += M[i * 9 + c] * CM[i * 9 + c2];
          pt[PT_G + c * 9 + c2] = wt * acc;
        }
        double mg = 0.0;
        for (int i = 0; i < 6; ++i) mg += M[i * 9 + c] * g[i];
        pt[PT_M0 + c] = M[c];
        pt[PT_MG + c] = mg;
      }
      pt[PT_WT] = wt, pt[PT_X] = kp[TC_BP_x], pt[PT_Y] = kp[TC_BP_y];
      if (junction) {
        const double *e = kp + TC_BP_end_0;
        double Ce[6], ge = 0.0, ee = 0.0;
        for (int i = 0; i < 6; ++i) {
          double acc = 0.0;
          for (int j = 0; j < 6; ++j) acc += C[i * 6 + j] * e[j];
          Ce[i] = acc, ge += g[i] * e[i], ee += e[i] * acc;
        }
        for (int c = 0; c < 9; ++c) {
          double acc = 0.0;
          for (int i = 0; i < 6; ++i) acc += M[i * 9 + c] * Ce[i];
          pt[PT_CE + c] = wt * acc;
        }
        pt[PT_EE] = wt * ee;
        for (int c = 0; c < 9; ++c) pt[PT_MXX + c] = M[3 * 9 + c];
        pt[PT_T1 + 2] = -e[0];
        slot_law(S, kp[TC_BP_x], ge, e[0], pt + PT_H1, lift);
      } else {
        pt[PT_T1 + 2] = 0.0;
        slot_law(S, kp[TC_BP_x], 0.0, 0.0, pt + PT_H1, lift);
      }
      pt[PT_T1] = 1.0, pt[PT_T1 + 1] = kp[TC_BP_x] / b;
    }
  /* the Galerkin block by sum factorisation: per line l, H[a][a'][yk][yk'] = sum_m sum_(b, b')
   * G'[(a,b),(a',b')] R^(b)_yk R^(b')_yk', G' = G - wt m0 mg^T (the foundation: -phi_v h_w), then
   * A[(i,yk),(i',yk')] += sum_(a,a') P^(a)_i P^(a')_i' H[a][a'][yk][yk'] */
  const size_t ny2 = (size_t)nyt * nyt;
  for (int l = 0; l < w->mx; ++l) {
    memset(w->H, 0, sizeof(double) * 9 * ny2);
    for (int m = 0; m < w->ms; ++m) {
      const double *pt = w->pts + (size_t)(l * w->ms + m) * PT_SIZE;
      double G[81];
      for (int c = 0; c < 9; ++c)
        for (int c2 = 0; c2 < 9; ++c2) G[c * 9 + c2] = pt[PT_G + c * 9 + c2] - pt[PT_WT] * pt[PT_M0 + c] * pt[PT_MG + c2];
      for (int a = 0; a < 3; ++a)
        for (int a2 = 0; a2 < 3; ++a2) {
          /* T[b][yk'] = sum_b' G[(a,b),(a2,b')] R^(b')_yk' */
          double *T = w->T;
          for (int bb = 0; bb < 3; ++bb)
            for (int yk2 = 0; yk2 < nyt; ++yk2) {
              double acc = 0.0;
              for (int b2 = 0; b2 < 3; ++b2) acc += G[(3 * bb + a) * 9 + 3 * b2 + a2] * YV(w, m, b2, yk2);
              T[bb * nyt + yk2] = acc;
            }
          double *Hh = w->H + (size_t)(a * 3 + a2) * ny2;
          for (int yk = 0; yk < nyt; ++yk) {
            const double y0 = YV(w, m, 0, yk), y1 = YV(w, m, 1, yk), y2 = YV(w, m, 2, yk);
            double *row = Hh + (size_t)yk * nyt;
            for (int yk2 = 0; yk2 < nyt; ++yk2) row[yk2] += y0 * T[yk2] + y1 * T[nyt + yk2] + y2 * T[2 * nyt + yk2];
          }
        }
    }
    /* Wk[a][i'][yk][yk'] = sum_a' P^(a')_i' H[a][a'], then A += P^(a)_i Wk[a] */
    for (int a = 0; a < 3; ++a)
      for (int i2 = 0; i2 < w->nx; ++i2) {
        double *Wa = w->Wk + ((size_t)a * w->nx + i2) * ny2;
        const double p0 = XV(w, l, 0, i2), p1 = XV(w, l, 1, i2), p2 = XV(w, l, 2, i2);
        const double *H0 = w->H + (size_t)(a * 3 + 0) * ny2, *H1 = w->H + (size_t)(a * 3 + 1) * ny2,
                     *H2 = w->H + (size_t)(a * 3 + 2) * ny2;
        for (size_t e = 0; e < ny2; ++e) Wa[e] = p0 * H0[e] + p1 * H1[e] + p2 * H2[e];
      }
    for (int i = 0; i < w->nx; ++i) {
      const double q0 = XV(w, l, 0, i), q1 = XV(w, l, 1, i), q2 = XV(w, l, 2, i);
      for (int i2 = 0; i2 < w->nx; ++i2) {
        const double *W0 = w->Wk + ((size_t)0 * w->nx + i2) * ny2, *W1 = w->Wk + ((size_t)1 * w->nx + i2) * ny2,
                     *W2 = w->Wk + ((size_t)2 * w->nx + i2) * ny2;
        for (int yk = 0; yk < nyt; ++yk) {
          double *Arow = w->A + (size_t)unknown(w, i, yk) * N;
          for (int yk2 = 0; yk2 < nyt; ++yk2) {
            const size_t e = (size_t)yk * nyt + yk2;
            Arow[unknown(w, i2, yk2)] += q0 * W0[e] + q1 * W1[e] + q2 * W2[e];
          }
        }
      }
    }
  }
  /* the slots' columns and rows (clamped: omega1, omega2 with rows (56), (60); junction: the end
   * slope and the end moment, rows (56) and the end mode's) and the loads: each point's m0 or mg
   * contracted with the slot's h or t; the junction adds the end mode's structural coupling ce */
  const int o[NSLOT] = {w->nb, w->nb + 1, w->nb + 2};
  double *col = w->vphi, *row = w->vh;
  for (int pass = 0; pass < NSLOT; ++pass) {
    for (int k = 0; k < w->npts; ++k) {
      const double *pt = w->pts + (size_t)k * PT_SIZE;
      w->sc[k] = -pt[PT_WT] * pt[PT_H1 + pass];
    }
    memset(col, 0, sizeof(double) * (size_t)w->nb);
    contract_vector(w, nyt, PT_M0, w->sc, col);
    if (junction && pass == 0) {   /* the end mode's trial in the Galerkin rows */
      for (int k = 0; k < w->npts; ++k) w->sc[k] = 1.0;
      contract_vector(w, nyt, PT_CE, w->sc, col);
    }
    for (int v = 0; v < nb; ++v) w->A[(size_t)v * N + o[pass]] = col[v];
    for (int k = 0; k < w->npts; ++k) {
      const double *pt = w->pts + (size_t)k * PT_SIZE;
      w->sc[k] = pt[PT_WT] * pt[PT_T1 + pass];
    }
    memset(row, 0, sizeof(double) * (size_t)w->nb);
    contract_vector(w, nyt, PT_MG, w->sc, row);
    if (junction && pass == 2) {   /* the end mode's test of the Galerkin trials */
      for (int k = 0; k < w->npts; ++k) w->sc[k] = 1.0;
      contract_vector(w, nyt, PT_CE, w->sc, row);
    }
    for (int v = 0; v < nb; ++v) w->A[(size_t)o[pass] * N + v] = row[v];
  }
  double rend = 0.0;
  for (int k = 0; k < w->npts; ++k) {
    const double *pt = w->pts + (size_t)k * PT_SIZE;
    const double wt = pt[PT_WT];
    for (int r2 = 0; r2 < NSLOT; ++r2)
      for (int c2 = 0; c2 < NSLOT; ++c2) w->A[(size_t)o[r2] * N + o[c2]] += wt * pt[PT_T1 + r2] * pt[PT_H1 + c2];
    if (junction) w->A[(size_t)o[2] * N + o[0]] += pt[PT_EE], rend -= wt * p * pt[PT_T1 + 2];   /* + int int p Phi dA */
    w->sc[k] = wt * p;
  }
  contract_vector(w, nyt, PT_M0, w->sc, w->r);  /* + int int p v dA */
  if (junction) {   /* the natural curvature's anticlastic load: -(D_xy/a) int int v_xx dA */
    for (int k = 0; k < w->npts; ++k) w->sc[k] = w->pts[(size_t)k * PT_SIZE + PT_WT] * S[TC_BS_anticlastic];
    contract_vector(w, nyt, PT_MXX, w->sc, w->r);
  }
  /* the edge springs' work (49)-(52): + int g_i v dy on x = -+b/2, the even modes only */
  for (int i = 0; i < w->nx; ++i)
    for (int yk = 0; yk < w->ny; ++yk)
      w->r[unknown(w, i, yk)] += (XV(w, w->mx, 0, i) * S[TC_BS_edge1_0 + yk] + XV(w, w->mx + 1, 0, i) * S[TC_BS_edge2_0 + yk]) / W;
  w->r[o[0]] = -1.0;                                /* (56): int int q dA - W */
  w->r[o[1]] = S[TC_BS_M_60] / (W * b);             /* (60): int int x q dA + M_60 (+ T_psi psi) */
  if (junction) {
    w->A[(size_t)o[1] * N + o[1]] += S[TC_BS_T_psi] / (W * b);
    /* the end mode's row: its loads (p, the edge springs), the flattened belt's natural curvature,
     * and the ring's end moment m at both ends, -2 m / W = -2 b (m / (W b)) */
    w->r[o[2]] = rend + (S[TC_BS_edge1_end] + S[TC_BS_edge2_end] + S[TC_BS_end_const]) / W;
    w->A[(size_t)o[2] * N + o[2]] += -2.0 * b;
  } else {
    w->A[(size_t)o[2] * N + o[2]] = 1.0;            /* the clamped ends' third slot: 0 */
  }
  return 0;
}

/* q of the linear law at every rule point from u (sum factorised) into out[npts] */
static void rule_q(belt_ws *w, int nb, const double *u, double *out) {
  const int nyt = nb / w->nx;
  for (int l = 0; l < w->mx; ++l) {
    line_modes(w, nyt, w->px + (size_t)l * NPX, u, w->Z);
    for (int m = 0; m < w->ms; ++m) {
      const int k = l * w->ms + m;
      const double *pt = w->pts + (size_t)k * PT_SIZE;
      double D[9], q = pt[PT_H1] * u[w->nb] + pt[PT_H1 + 1] * u[w->nb + 1] + pt[PT_H1 + 2] * u[w->nb + 2];
      point_products(w, nyt, w->Z, w->ry + (size_t)m * NRY, D);
      for (int c = 0; c < 9; ++c) q += pt[PT_MG + c] * D[c];
      out[k] = q;
    }
  }
}

/* ------------------------------------------------------------------ the clipped foundation on the rule's lines
 * The tensionless foundation's part of the rows, int int_{q > 0} a q dA (a the test: -phi_v, t_k), is
 * the all-contact integral (a polynomial: the assembly's, exact on the rule) less the lifted part,
 * int int_{q < 0} a q dA, integrated here so that the contact line q = 0 is resolved:
 *  - along s: on a line xi (x fixed) q(s), phi_v(s), t_k(s) and q's trial rows h_v(s), h_k(s) are
 *    polynomials of degree < ms (the basis' R_j: 4 + j <= 2 ny + 3 < ms = 2 ny + 5; the end mode, the
 *    slots: <= 2) and dA/(dxi ds) is constant (dA = (b/2) ybar dxi ds, ybar = ybar(x), or Y), so each is
 *    the Lagrange interpolant of its values at the line's ms Gauss points, L_m(s) = sw_m sum_j (j + 1/2)
 *    L_j(s_m) L_j(s) (Legendre L_j; exact by the rule's discrete orthogonality), and the lifted part of
 *    a line is sum_(m, m') a_m B_mm' q_m', B_mm' = int L_m L_m' ds over its lifted intervals (q's roots
 *    in s, line_lifted), exact by the ms-point Gauss rule on each interval (degree 2 ms - 2);
 *  - across: the lifted part along a line is smooth in xi but where a lifted interval enters through
 *    an end (q(xi, -+1) = 0: it grows as (xi - xi0)^2, or (xi - xi0)^(3/2) where q has no slope in s
 *    there), so xi's range is cut into panels at those roots (xi_cuts), each with its own Gauss rule
 *    through a map that clusters its points at the panel's ends (xi_lines).  Its lines are virtual:
 *    every per-point datum the rows need (m0, mg, the slots' h and t, dA/(dxi ds)) and q itself are
 *    polynomials in xi of degree < mx = nx + 4 at fixed s (the basis' (ybar/c)^4 P_i, w_y's 1/ybar, the
 *    slots' linear x), interpolated exactly from the rule's lines; only tcg_belt_px is called at a
 *    virtual line's xi.  Without a cut (nothing enters through an end) the lines are the rule's.
 * A is then A0 (every point in contact) less the lifted part of the contact description of the law q
 * at the rule's points (set_contact); the rows A v + r are the exact F(v) at that v.  The Newton
 * matrix of int int_{q > 0} q v is int int_{q > 0} (dq) v: q = 0 on the contact line, so its moving
 * ends add nothing.  Lines (and panels) not cut cost no matrix work. */

/* L_j(s), j < n, with their first and second derivatives (dL, ddL may be NULL; ddL only with dL),
 * by the three-term recurrence and L'_(j+1) = L'_(j-1) + (2 j + 1) L_j */
static void legendre(int n, double s, double *L, double *dL, double *ddL) {
  L[0] = 1.0;
  if (dL) dL[0] = 0.0;
  if (ddL) ddL[0] = 0.0;
  if (n > 1) L[1] = s;
  if (n > 1 && dL) dL[1] = 1.0;
  if (n > 1 && ddL) ddL[1] = 0.0;
  for (int j = 1; j + 1 < n; ++j) {
    L[j + 1] = ((2 * j + 1) * s * L[j] - j * L[j - 1]) / (j + 1);
    if (dL) dL[j + 1] = dL[j - 1] + (2 * j + 1) * L[j];
    if (ddL) ddL[j + 1] = ddL[j - 1] + (2 * j + 1) * dL[j];
  }
}

/* lt[m n + j] = sw_m (j + 1/2) L_j(s_m) of the n-point rule (ss, sw): q's Legendre coefficients along a
 * line are c_j = sum_m lt[m][j] q_m, the Lagrange basis L_m(s) = sum_j lt[m][j] L_j(s) */
static void line_table(int n, const double *ss, const double *sw, double *lt) {
  double L[TC_BELT_RULE_MAX];
  for (int m = 0; m < n; ++m) {
    legendre(n, ss[m], L, NULL, NULL);
    for (int j = 0; j < n; ++j) lt[m * n + j] = sw[m] * (j + 0.5) * L[j];
  }
}

/* c[j] = sum_m lt[m][j] q[m]: the line's q in Legendre coefficients from its n rule values */
static void line_coeffs(int n, const double *lt, const double *q, double *c) {
  for (int j = 0; j < n; ++j) {
    double acc = 0.0;
    for (int m = 0; m < n; ++m) acc += lt[m * n + j] * q[m];
    c[j] = acc;
  }
}

/* q(s) from the coefficients, q'(s) into *dq and q''(s) into *ddq (may be NULL; ddq only with dq) */
static double line_value(int n, const double *c, double s, double *dq, double *ddq) {
  double L[TC_BELT_RULE_MAX], dL[TC_BELT_RULE_MAX], ddL[TC_BELT_RULE_MAX], v = 0.0, d = 0.0, dd = 0.0;
  legendre(n, s, L, dq ? dL : NULL, ddq ? ddL : NULL);
  for (int j = 0; j < n; ++j) v += c[j] * L[j];
  if (dq) {
    for (int j = 0; j < n; ++j) d += c[j] * dL[j];
    *dq = d;
  }
  if (ddq) {
    for (int j = 0; j < n; ++j) dd += c[j] * ddL[j];
    *ddq = dd;
  }
  return v;
}

/* smp[i 2n + j] = L_j(s_i), smp[i 2n + n + j] = L_j'(s_i) at line_lifted's sample s_i = -1 + 2 i / (NSAMP n) */
static double sample_point(int n, int i) { return i == NSAMP * n ? 1.0 : -1.0 + 2.0 * i / (NSAMP * n); }
static void sample_table(int n, double *smp) {
  for (int i = 0; i <= NSAMP * n; ++i) {
    double *L = smp + (size_t)i * 2 * n;
    legendre(n, sample_point(n, i), L, L + n, NULL);
  }
}

/* the point of (lo, hi) where q (of = 0) or q' (of = 1) changes sign, the sign at lo being the other
 * than at hi: Newton's method from the middle, kept in the bracket (bisection where it leaves it), to
 * round-off for q's root; q''s (it only splits a bracket and tests q's extremum) to 1e-12 */
static double line_root(int n, const double *c, int of, double lo, double hi) {
  double d, dd, v = line_value(n, c, lo, &d, of ? &dd : NULL);
  const int neg = (of ? d : v) < 0.0;
  const double stop = of ? 1e-12 : 1e-16;
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 100; ++it) {
    v = line_value(n, c, x, &d, of ? &dd : NULL);
    const double f = of ? d : v, df = of ? dd : d;
    if (f == 0.0) return x;
    if ((f < 0.0) == neg) lo = x;
    else hi = x;
    double xn = df == 0.0 ? 0.5 * (lo + hi) : x - f / df;
    if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
    if (!(xn > lo && xn < hi) || fabs(xn - x) <= stop * (1.0 + fabs(x))) return xn;
    x = xn;
  }
  return x;
}

/* The lifted intervals of a line, where q < 0 (c: q's n Legendre coefficients along it; qs: the
 * pressure's scale, max |q|; smp: sample_table): q's roots in (-1, 1) bracketed on NSAMP n + 1 equally spaced points (a
 * change of q's sign, or of q''s with q's extremum between of the other sign: two roots), each
 * refined to round-off (line_root); an interval over which |q| stays below SLIVER qs takes its
 * neighbour's state (q touches 0 there: a tangency that round-off would turn on and off, worth
 * < SLIVER qs of the rows).  seg[0] = the count, then the pairs (a, b), -1 and 1 exactly at the ends.
 * 1 if there are more than SEG_MAX intervals (q not a polynomial of degree < n), else 0. */
static int line_lifted(int n, const double *c, double qs, const double *smp, double *seg) {
  const int ns = NSAMP * n;
  double bnd[2 * NSAMP * TC_BELT_RULE_MAX + 2], fs[NSAMP * TC_BELT_RULE_MAX + 1], gs[NSAMP * TC_BELT_RULE_MAX + 1];
  int st[2 * NSAMP * TC_BELT_RULE_MAX + 1], nbnd = 0;
  for (int i = 0; i <= ns; ++i) {   /* q and q' at the samples (smp: sample_table) */
    const double *L = smp + (size_t)i * 2 * n, *dL = L + n;
    double f = 0.0, g = 0.0;
    for (int j = 0; j < n; ++j) f += c[j] * L[j], g += c[j] * dL[j];
    fs[i] = f, gs[i] = g;
  }
  bnd[nbnd++] = -1.0;
  for (int i = 0; i < ns; ++i) {
    const double s0 = sample_point(n, i), s1 = sample_point(n, i + 1);
    if ((fs[i] < 0.0) != (fs[i + 1] < 0.0)) {
      bnd[nbnd++] = line_root(n, c, 0, s0, s1);
    } else if ((gs[i] < 0.0) != (gs[i + 1] < 0.0)) {   /* an extremum of q between: across 0? */
      const double sc = line_root(n, c, 1, s0, s1);
      if ((line_value(n, c, sc, NULL, NULL) < 0.0) != (fs[i] < 0.0))
        bnd[nbnd++] = line_root(n, c, 0, s0, sc), bnd[nbnd++] = line_root(n, c, 0, sc, s1);
    }
  }
  bnd[nbnd++] = 1.0;
  /* each interval's state (q < 0 at its middle) and depth (max |q| over its middle and samples) */
  const int ni = nbnd - 1;
  for (int k = 0; k < ni; ++k) {
    const double a = bnd[k], b = bnd[k + 1], fm = line_value(n, c, 0.5 * (a + b), NULL, NULL);
    double depth = fabs(fm);
    for (int i = 0; i <= ns; ++i) {
      const double si = sample_point(n, i);
      if (si > a && si < b && fabs(fs[i]) > depth) depth = fabs(fs[i]);
    }
    st[k] = fm < 0.0;
    if (!(b > a) || depth <= SLIVER * qs) st[k] = -1 - st[k];   /* undecided: its neighbour's */
  }
  for (int k = 0; k < ni; ++k)   /* undecided: the previous interval's state, the first the next decided one's */
    if (st[k] < 0) {
      int j = k + 1;
      while (k == 0 && j < ni && st[j] < 0) ++j;
      st[k] = k > 0 ? st[k - 1] : (j < ni ? st[j] : -1 - st[k]);
    }
  int nseg = 0;
  for (int k = 0; k < ni; ++k) {
    if (!st[k]) continue;
    if (nseg > 0 && seg[2 * nseg] == bnd[k]) {   /* continues the previous lifted interval */
      seg[2 * nseg] = bnd[k + 1];
      continue;
    }
    if (nseg == SEG_MAX) return 1;
    seg[1 + 2 * nseg] = bnd[k], seg[2 + 2 * nseg] = bnd[k + 1];
    ++nseg;
  }
  seg[0] = nseg;
  return 0;
}

/* B[m n + m'] = sum over seg's intervals of int L_m L_m' ds, by the n-point rule (ss, sw) on each */
static void lifted_matrix(int n, const double *ss, const double *sw, const double *lt, const double *seg, double *B) {
  memset(B, 0, sizeof(double) * (size_t)n * n);
  double L[TC_BELT_RULE_MAX], lag[TC_BELT_RULE_MAX];
  for (int k = 0; k < (int)seg[0]; ++k) {
    const double a = seg[1 + 2 * k], b = seg[2 + 2 * k], h = 0.5 * (b - a), mid = 0.5 * (a + b);
    for (int j = 0; j < n; ++j) {
      legendre(n, mid + h * ss[j], L, NULL, NULL);
      for (int m = 0; m < n; ++m) {
        double acc = 0.0;
        for (int i = 0; i < n; ++i) acc += lt[m * n + i] * L[i];
        lag[m] = acc;
      }
      const double wj = h * sw[j];
      for (int m = 0; m < n; ++m) {
        const double f = wj * lag[m];
        for (int m2 = m; m2 < n; ++m2) B[m * n + m2] += f * lag[m2];
      }
    }
  }
  for (int m = 0; m < n; ++m)   /* symmetric */
    for (int m2 = 0; m2 < m; ++m2) B[m * n + m2] = B[m2 * n + m];
}

/* whether the contact line of a line has stopped moving: the new intervals have the old's count and
 * ends, and at each old root r the rows' change from the line's move there, int |q| over it ~ q(r)^2
 * / (2 |q'(r)|) (q: coefficients c), is <= ROOT_F qs (the well-conditioned form of "the roots no longer
 * move", weighted by what the move does: a shallow root, where q enters the lifted interval without
 * slope, must sit the closer) */
static int seg_settled(int n, const double *c, double qs, const double *old, const double *nw) {
  if (old[0] != nw[0]) return 0;
  for (int k = 1; k <= 2 * (int)old[0]; ++k) {
    const double r = old[k];
    if (r == -1.0 || r == 1.0 || nw[k] == -1.0 || nw[k] == 1.0) {
      if (r != nw[k]) return 0;
      continue;
    }
    double d, v = line_value(n, c, r, &d, NULL);
    if (!(v * v <= 2.0 * ROOT_F * qs * fabs(d))) return 0;
  }
  return 1;
}

/* the rule's nodes and weights of the n-point rule */
static const double *rule_nodes(int n) { return TC_BELT_RULE_NODE + TC_BELT_RULE_START[n]; }
static const double *rule_weights(int n) { return TC_BELT_RULE_WEIGHT + TC_BELT_RULE_START[n]; }

/* the rule and the tables the contact line needs: along s (ms points) and across (mx), each a Lagrange
 * table (line_table) and a bracketing sample's Legendre values (sample_table) */
typedef struct {
  int mx, ms;
  const double *xs, *xw, *ss, *sw, *lts, *smps, *ltx, *smpx;
} line_rule;

/* the rule's tables for (mx, ms) into lts (ms ms), smps ((NSAMP ms + 1) 2 ms), ltx (mx mx), smpx */
static void rule_tables(int mx, int ms, double *lts, double *smps, double *ltx, double *smpx, line_rule *R) {
  R->mx = mx, R->ms = ms;
  R->xs = rule_nodes(mx), R->xw = rule_weights(mx), R->ss = rule_nodes(ms), R->sw = rule_weights(ms);
  line_table(ms, R->ss, R->sw, lts), sample_table(ms, smps), line_table(mx, R->xs, R->xw, ltx), sample_table(mx, smpx);
  R->lts = lts, R->smps = smps, R->ltx = ltx, R->smpx = smpx;
}

static double q_scale(int n, const double *q) {
  double qs = 0.0;
  for (int k = 0; k < n; ++k)
    if (fabs(q[k]) > qs) qs = fabs(q[k]);
  return qs;
}

/* The panels across: cuts[0] = -1 < .. < cuts[nc - 1] = 1 at the roots in xi of q at the ends, q(xi, -1)
 * and q(xi, 1) (polynomials in xi of degree < mx, from the rule's values through the s basis at -+1,
 * found as line_lifted finds q's along a line): where a lifted interval enters the lines through an
 * end, its integral along the line starts as (xi - xi0)^2 (or (xi - xi0)^(3/2) where q has no slope
 * in s at the end: the clamped ends at V = 0), a kink no rule across the whole width integrates well.
 * Not cut: an interval born inside the lines (a tangency) or two joining, which a panel's rule then
 * integrates to its own accuracy (measured 2e-4 to 2e-3 W at the envelope's edge, 5.5-6 deg at its
 * lowest loads, where 60-80 cm^2 lift; <= 5e-7 W up to 4 deg).  Returns nc, 0 on failure. */
static int xi_cuts(const line_rule *R, const double *q, double qs, double *cuts) {
  const int mx = R->mx, ms = R->ms;
  double L[TC_BELT_RULE_MAX], Le[TC_BELT_RULE_MAX], E[TC_BELT_RULE_MAX], c[TC_BELT_RULE_MAX], seg[SEGW];
  int nc = 0;
  cuts[nc++] = -1.0;
  for (int e = -1; e <= 1; e += 2) {
    for (int j = 0; j < ms; ++j) L[j] = e > 0 || j % 2 == 0 ? 1.0 : -1.0;   /* L_j(+-1) */
    for (int m = 0; m < ms; ++m) {
      double acc = 0.0;
      for (int j = 0; j < ms; ++j) acc += R->lts[m * ms + j] * L[j];
      Le[m] = acc;
    }
    for (int l = 0; l < mx; ++l) {
      double acc = 0.0;
      for (int m = 0; m < ms; ++m) acc += Le[m] * q[l * ms + m];
      E[l] = acc;
    }
    line_coeffs(mx, R->ltx, E, c);
    if (line_lifted(mx, c, qs, R->smpx, seg)) return 0;
    for (int k = 1; k <= 2 * (int)seg[0]; ++k)
      if (seg[k] > -1.0 && seg[k] < 1.0) cuts[nc++] = seg[k];
  }
  cuts[nc++] = 1.0;
  for (int i = 1; i < nc; ++i)   /* sorted (insertion), equal ones once */
    for (int j = i; j > 0 && cuts[j] < cuts[j - 1]; --j) {
      const double t = cuts[j];
      cuts[j] = cuts[j - 1], cuts[j - 1] = t;
    }
  int k = 1;
  for (int i = 1; i < nc; ++i)
    if (cuts[i] > cuts[k - 1]) cuts[k++] = cuts[i];
  return k;
}

/* the virtual lines: on each panel (nc - 1 of them) the Gauss rule of as many points as the rule across
 * has over its width, PANEL_EXTRA more, at least PANEL_MIN and at most mx, through the map xi = mid + h
 * (3 t - t^3) / 2 (dxi/dt = 0 at the panel's ends: where the clamped ends' q has no slope along s at V
 * = 0, a lifted interval enters a line with the length sqrt(xi - xi0), and the line's integral grows
 * as (xi - xi0)^(3/2), smooth in t); xi[j], the weight wx[j].  One panel: the rule's own lines. */
#define PANEL_MIN 4
#define PANEL_EXTRA 4
static int xi_lines(const line_rule *R, const double *cuts, int nc, double *xi, double *wx) {
  const int mx = R->mx;
  int nv = 0;
  if (nc == 2) {
    for (int g = 0; g < mx; ++g) xi[g] = R->xs[g], wx[g] = R->xw[g];
    return mx;
  }
  for (int p = 0; p + 1 < nc; ++p) {
    const double h = 0.5 * (cuts[p + 1] - cuts[p]), mid = 0.5 * (cuts[p + 1] + cuts[p]);
    int np = (int)ceil(mx * h) + PANEL_EXTRA;
    np = np < PANEL_MIN ? PANEL_MIN : np > mx ? mx : np;
    const double *g = rule_nodes(np), *gw = rule_weights(np);
    for (int k = 0; k < np; ++k, ++nv) {
      const double t = g[k];
      xi[nv] = mid + h * 0.5 * (3.0 * t - t * t * t), wx[nv] = h * 1.5 * (1.0 - t * t) * gw[k];
    }
  }
  return nv;
}

/* lx[l]: the Lagrange basis of the rule across at virtual line j (one panel: e_j exactly) */
static void xi_weights(const line_rule *R, int nc, int j, double xi, double *lx) {
  const int mx = R->mx;
  if (nc == 2) {
    for (int l = 0; l < mx; ++l) lx[l] = l == j ? 1.0 : 0.0;
    return;
  }
  double L[TC_BELT_RULE_MAX];
  legendre(mx, xi, L, NULL, NULL);
  for (int l = 0; l < mx; ++l) {
    double acc = 0.0;
    for (int i = 0; i < mx; ++i) acc += R->ltx[l * mx + i] * L[i];
    lx[l] = acc;
  }
}

/* out[m] = sum_l lx[l] v[(l ms + m) stride + off]: a per-point value on a virtual line */
static void xi_interp(const line_rule *R, const double *lx, const double *v, size_t stride, int off, double *out) {
  for (int m = 0; m < R->ms; ++m) {
    double acc = 0.0;
    for (int l = 0; l < R->mx; ++l) acc += lx[l] * v[((size_t)l * R->ms + m) * stride + off];
    out[m] = acc;
  }
}

/* q along virtual line j (lx its weights) and its lifted intervals (seg); qv may be NULL.  1 on failure */
static int vline_lifted(const line_rule *R, const double *lx, const double *q, double qs, double *qv, double *seg) {
  double c[TC_BELT_RULE_MAX], qq[TC_BELT_RULE_MAX];
  xi_interp(R, lx, q, 1, 0, qq);
  if (qv) memcpy(qv, qq, sizeof(double) * (size_t)R->ms);
  line_coeffs(R->ms, R->lts, qq, c);
  return line_lifted(R->ms, c, qs, R->smps, seg);
}

/* The contact description of q (the linear law at the rule's points): its panels (cuts, nc) and the
 * lifted intervals of each virtual line (seg, SEGW a line; nv lines); the pattern's hash (the rule
 * points' contact states, the cuts' count, each line's intervals' count; may be NULL).  1 on failure */
static int contact_of(const line_rule *R, const double *q, double *cuts, int *nc, double *xi, double *wx, double *seg,
                      int *nv, uint64_t *hash) {
  const double qs = q_scale(R->mx * R->ms, q);
  double lx[TC_BELT_RULE_MAX];
  *nc = xi_cuts(R, q, qs, cuts);
  if (!*nc) return 1;
  *nv = xi_lines(R, cuts, *nc, xi, wx);
  uint64_t h = 1469598103934665603ULL;
  for (int k = 0; k < R->mx * R->ms; ++k) h = (h ^ (uint64_t)(q[k] > 0.0)) * 1099511628211ULL;
  h = (h ^ (uint64_t)*nc) * 1099511628211ULL;
  for (int j = 0; j < *nv; ++j) {
    xi_weights(R, *nc, j, xi[j], lx);
    if (vline_lifted(R, lx, q, qs, NULL, seg + (size_t)j * SEGW)) return 1;
    h = (h ^ (uint64_t)seg[(size_t)j * SEGW]) * 1099511628211ULL;
  }
  if (hash) *hash = h;
  return 0;
}

/* whether q's contact line is the description's (cuts, nc; its lines' intervals seg, nv): the same
 * count of cuts, q at the ends <= CUT_Q max |q| at each interior cut, and on each of the
 * description's virtual lines q's intervals settled on its (seg_settled) */
static int contact_settled(const line_rule *R, const double *q, const double *cuts, int nc, const double *seg, int nv) {
  const double qs = q_scale(R->mx * R->ms, q);
  double nc_cuts[CUT_MAX], xi[VMAX], wx[VMAX], lx[TC_BELT_RULE_MAX], c[TC_BELT_RULE_MAX], qv[TC_BELT_RULE_MAX],
      sl[SEGW];
  if (xi_cuts(R, q, qs, nc_cuts) != nc) return 0;
  for (int k = 1; k + 1 < nc; ++k) {   /* q at both ends at the old cut: one of them ~ 0 */
    double L[TC_BELT_RULE_MAX], Lm[TC_BELT_RULE_MAX], lo = INFINITY;
    xi_weights(R, 3, -1, cuts[k], lx);
    xi_interp(R, lx, q, 1, 0, qv);
    line_coeffs(R->ms, R->lts, qv, c);
    legendre(R->ms, 1.0, L, NULL, NULL), legendre(R->ms, -1.0, Lm, NULL, NULL);
    double e1 = 0.0, e0 = 0.0;
    for (int j = 0; j < R->ms; ++j) e1 += c[j] * L[j], e0 += c[j] * Lm[j];
    lo = fmin(fabs(e1), fabs(e0));
    if (!(lo <= CUT_Q * qs)) return 0;
  }
  if (xi_lines(R, cuts, nc, xi, wx) != nv) return 0;
  for (int j = 0; j < nv; ++j) {
    xi_weights(R, nc, j, xi[j], lx);
    if (vline_lifted(R, lx, q, qs, qv, sl)) return 0;
    line_coeffs(R->ms, R->lts, qv, c);
    if (!seg_settled(R->ms, c, qs, seg + (size_t)j * SEGW, sl)) return 0;
  }
  return 1;
}


/* virtual line j (at xi, weight wx, lx its weights across) of the solve's rule into vl; 1 on failure */
static int vline_data(belt_ws *w, const line_rule *R, int nc, int j, double xi, double wx, const double *lx, vline *vl,
                      double *work) {
  const int ms = w->ms, mx = w->mx;
  const double *sw = R->sw;
  if (nc == 2) {
    memcpy(vl->P, w->px + (size_t)j * NPX, sizeof vl->P);
  } else {
    const double *in[1] = {&xi};
    double *out[1] = {vl->P};
    if (tc__call(tcg_belt_px, in, 1, out, 1, work)) return 1;
  }
  for (int m = 0; m < ms; ++m) {
    double *d = vl->pd + (size_t)m * VP_SIZE;
    memset(d, 0, sizeof(double) * VP_SIZE);
    for (int l = 0; l < mx; ++l) {
      if (TC_ZERO(lx[l])) continue;
      const double *pt = w->pts + ((size_t)l * ms + m) * PT_SIZE;
      for (int c = 0; c < 9; ++c) d[VP_M0 + c] += lx[l] * pt[PT_M0 + c], d[VP_MG + c] += lx[l] * pt[PT_MG + c];
      for (int k = 0; k < NSLOT; ++k) d[VP_H + k] += lx[l] * pt[PT_H1 + k], d[VP_T + k] += lx[l] * pt[PT_T1 + k];
      d[VP_JW] += lx[l] * pt[PT_WT] / (R->xw[l] * sw[m]);
    }
  }
  vl->lw = wx * vl->pd[VP_JW];
  return 0;
}

/* F0[a][yk][m] = sum_b m0[3 b + a] R^(b)_yk and F1 the same of mg at the ms points of a line (phi_(i,yk)
 * = sum_a P^(a)_i F0[a][yk], h_(i,yk) likewise of F1); mask bit a set where F0's (F1's) a block is
 * not zero (the foundation's test and trial are w and w_y: a = 0 only) */
static void vline_fvectors(belt_ws *w, const vline *vl, int nyt, int *mask0, int *mask1) {
  const int ms = w->ms;
  *mask0 = *mask1 = 0;
  for (int a = 0; a < 3; ++a)
    for (int yk = 0; yk < nyt; ++yk)
      for (int m = 0; m < ms; ++m) {
        const double *d = vl->pd + (size_t)m * VP_SIZE;
        double f0 = 0.0, f1 = 0.0;
        for (int b = 0; b < 3; ++b) {
          const double yv = YV(w, m, b, yk);
          f0 += d[VP_M0 + 3 * b + a] * yv, f1 += d[VP_MG + 3 * b + a] * yv;
        }
        const size_t e = ((size_t)a * nyt + yk) * ms + m;
        w->F0[e] = f0, w->F1[e] = f1;
        if (!TC_ZERO(f0)) *mask0 |= 1 << a;
        if (!TC_ZERO(f1)) *mask1 |= 1 << a;
      }
}

#define VPX(vl, a, i) ((vl)->P[(a) * NXM + (i)])

/* A -= lw a B b^T, a line's foundation rows over its lifted matrix B (the test a = (-phi_v, t_k), the
 * trial b = (h_v, h_k) at its points; the Galerkin block by sum factorisation: A[(i,yk),(i',yk')] +=
 * lw sum_(a,a') P^(a)_i P^(a')_i' sum_(m,m') F0[a][yk][m] B_mm' F1[a'][yk'][m']) */
static void vline_update(belt_ws *w, int nb, const vline *vl, const double *B) {
  const int N = w->n, ms = w->ms, nyt = nb / w->nx;
  const double lw = vl->lw;
  int mask0, mask1;
  vline_fvectors(w, vl, nyt, &mask0, &mask1);
  /* G1[a'][yk'][m] = sum_m' B_mm' F1[a'][yk'][m'] */
  for (size_t e = 0; e < (size_t)3 * nyt; ++e) {
    if (!(mask1 >> (e / nyt) & 1)) continue;
    const double *f = w->F1 + e * ms;
    for (int m = 0; m < ms; ++m) {
      double acc = 0.0;
      for (int m2 = 0; m2 < ms; ++m2) acc += B[m * ms + m2] * f[m2];
      w->G1[e * ms + m] = acc;
    }
  }
  for (int a = 0; a < 3; ++a)
    for (int a2 = 0; a2 < 3; ++a2) {
      if (!(mask0 >> a & 1) || !(mask1 >> a2 & 1)) continue;
      double *Hh = w->H;   /* lw sum_m F0[a][yk][m] G1[a2][yk'][m] */
      for (int yk = 0; yk < nyt; ++yk)
        for (int yk2 = 0; yk2 < nyt; ++yk2) {
          const double *f = w->F0 + ((size_t)a * nyt + yk) * ms, *g = w->G1 + ((size_t)a2 * nyt + yk2) * ms;
          double acc = 0.0;
          for (int m = 0; m < ms; ++m) acc += f[m] * g[m];
          Hh[(size_t)yk * nyt + yk2] = lw * acc;
        }
      const int ne = nyt < w->ny ? nyt : w->ny;   /* the even y-modes' columns, then the odd ones' */
      for (int i = 0; i < w->nx; ++i)
        for (int i2 = 0; i2 < w->nx; ++i2) {
          const double pp = VPX(vl, a, i) * VPX(vl, a2, i2);
          for (int yk = 0; yk < nyt; ++yk) {
            double *Ae = w->A + (size_t)unknown(w, i, yk) * N + unknown(w, i2, 0);
            const double *hr = Hh + (size_t)yk * nyt;
            for (int yk2 = 0; yk2 < ne; ++yk2) Ae[yk2] += pp * hr[yk2];
            if (nyt > ne) {
              double *Ao = w->A + (size_t)unknown(w, i, yk) * N + unknown(w, i2, ne);
              for (int yk2 = ne; yk2 < nyt; ++yk2) Ao[yk2 - ne] += pp * hr[yk2];
            }
          }
        }
    }
  /* the slots: columns h_k (A[v][o_k] += lw phi_v . B h_k), rows t_k (A[o_k][v] -= lw (B t_k) . h_v),
   * and their 3 x 3 block (A[o_r][o_k] -= lw t_r . B h_k) */
  for (int k = 0; k < NSLOT; ++k) {
    double vh[TC_BELT_RULE_MAX], vt[TC_BELT_RULE_MAX];
    for (int m = 0; m < ms; ++m) {
      double ah = 0.0, at = 0.0;
      for (int m2 = 0; m2 < ms; ++m2) {
        const double *d = vl->pd + (size_t)m2 * VP_SIZE;
        ah += B[m * ms + m2] * d[VP_H + k], at += B[m * ms + m2] * d[VP_T + k];
      }
      vh[m] = ah, vt[m] = at;
    }
    for (int a = 0; a < 3; ++a) {
      const int on0 = mask0 >> a & 1, on1 = mask1 >> a & 1;
      if (!on0 && !on1) continue;
      for (int yk = 0; yk < nyt; ++yk) {
        double c0 = 0.0, c1 = 0.0;
        const double *f0 = w->F0 + ((size_t)a * nyt + yk) * ms, *f1 = w->F1 + ((size_t)a * nyt + yk) * ms;
        for (int m = 0; m < ms; ++m) c0 += f0[m] * vh[m], c1 += f1[m] * vt[m];
        for (int i = 0; i < w->nx; ++i) {
          const double px = lw * VPX(vl, a, i);
          if (on0) w->A[(size_t)unknown(w, i, yk) * N + w->nb + k] += px * c0;
          if (on1) w->A[(size_t)(w->nb + k) * N + unknown(w, i, yk)] -= px * c1;
        }
      }
    }
    for (int r = 0; r < NSLOT; ++r) {
      double acc = 0.0;
      for (int m = 0; m < ms; ++m) acc += vl->pd[(size_t)m * VP_SIZE + VP_T + r] * vh[m];
      w->A[(size_t)(w->nb + r) * N + w->nb + k] -= lw * acc;
    }
  }
}

/* out -= lw a (B qv): a line's lifted part of the rows at a point whose q on the line is qv (out: the
 * solved unknowns' rows, nb + NSLOT) */
static void vline_rows(belt_ws *w, int nb, const vline *vl, const double *B, const double *qv, double *out) {
  const int ms = w->ms, nyt = nb / w->nx;
  double d[TC_BELT_RULE_MAX];
  int mask0, mask1;
  for (int m = 0; m < ms; ++m) {
    double acc = 0.0;
    for (int m2 = 0; m2 < ms; ++m2) acc += B[m * ms + m2] * qv[m2];
    d[m] = acc;
  }
  vline_fvectors(w, vl, nyt, &mask0, &mask1);
  for (int a = 0; a < 3; ++a) {   /* the Galerkin rows: -phi_v, so out_v += lw sum_m phi_v d_m */
    if (!(mask0 >> a & 1)) continue;
    for (int yk = 0; yk < nyt; ++yk) {
      const double *f = w->F0 + ((size_t)a * nyt + yk) * ms;
      double acc = 0.0;
      for (int m = 0; m < ms; ++m) acc += f[m] * d[m];
      for (int i = 0; i < w->nx; ++i) out[unknown(w, i, yk)] += vl->lw * VPX(vl, a, i) * acc;
    }
  }
  for (int k = 0; k < NSLOT; ++k) {
    double acc = 0.0;
    for (int m = 0; m < ms; ++m) acc += vl->pd[(size_t)m * VP_SIZE + VP_T + k] * d[m];
    out[nb + k] -= vl->lw * acc;
  }
}

/* the solve's line_rule (its tables in w) */
static line_rule ws_rule(const belt_ws *w) {
  line_rule R = {w->mx, w->ms, rule_nodes(w->mx), rule_weights(w->mx), rule_nodes(w->ms), rule_weights(w->ms),
                 w->lts, w->smps, w->ltx, w->smpx};
  return R;
}

/* A = A0 less the lifted part of q's contact description (the linear law at the rule's points), which
 * becomes the matrix's (w->cuts, ncut, vseg, nv; q kept in w->qA); then A v + r = F(v), the tensionless
 * rows exactly, at the v whose law q is.  *hash (may be NULL): the pattern's (contact_of).  1 on failure */
static int set_contact(belt_ws *w, int nb, const double *q, uint64_t *hash, double *work) {
  const line_rule R = ws_rule(w);
  const int N = w->n;
  double xi[VMAX], wx[VMAX], lx[TC_BELT_RULE_MAX], B[TC_BELT_RULE_MAX * TC_BELT_RULE_MAX];
  memcpy(w->A, w->A0, sizeof(double) * (size_t)N * N);
  if (contact_of(&R, q, w->cuts, &w->ncut, xi, wx, w->vseg, &w->nv, hash)) return 1;
  memcpy(w->qA, q, sizeof(double) * (size_t)w->npts);
  for (int j = 0; j < w->nv; ++j) {
    const double *seg = w->vseg + (size_t)j * SEGW;
    if (seg[0] == 0.0) continue;   /* lines not cut cost nothing more */
    xi_weights(&R, w->ncut, j, xi[j], lx);
    lifted_matrix(w->ms, R.ss, R.sw, R.lts, seg, B);
    if (vline_data(w, &R, w->ncut, j, xi[j], wx[j], lx, (vline *)w->vl, work)) return 1;
    vline_update(w, nb, (vline *)w->vl, B);
  }
  return 0;
}

/* out[i] = (A v + r)_i over the solved unknowns i < nb + NSLOT (A: w->A, or w->A0: every point in
 * contact); mag[i] (may be NULL) = sum_j |A_ij v_j| + |r_i| */
static void rows_at(const belt_ws *w, const double *A, int nb, const double *v, double *out, double *mag) {
  const int n = nb + NSLOT, N = w->n;
  for (int i = 0; i < n; ++i) {
    const int I = slot(w, nb, i);
    const double *Arow = A + (size_t)I * N;
    double acc = w->r[I], m = fabs(w->r[I]);
    for (int j = 0; j < n; ++j) {
      const double t = Arow[slot(w, nb, j)] * v[slot(w, nb, j)];
      acc += t, m += fabs(t);
    }
    out[i] = acc;
    if (mag) mag[i] = m;
  }
}

/* A u = -r over the solved unknowns (the first nb, then the slots at w->nb + k), by LU
 * with partial pivoting and two steps of iterative refinement (the residual in double, the
 * correction from the same factors): the rows meet their tolerance down to conditions of ~1e14 */
static int linear_solve(belt_ws *w, int nb, double *u) {
  const int n = nb + NSLOT, N = w->n;
  double rhs[TC_BELT_NX_MAX * 2 * TC_BELT_NY_MAX + NSLOT];
  for (int i = 0; i < n; ++i) {
    rhs[i] = -w->r[slot(w, nb, i)];
    for (int j = 0; j < n; ++j) w->LU[(size_t)i * n + j] = w->A[(size_t)slot(w, nb, i) * N + slot(w, nb, j)];
  }
  if (tc_dense_factor(n, w->LU, w->perm)) return 1;
  for (int step = 0; step < 3; ++step) {   /* the solve, then two corrections from the rows' residual */
    if (step) {
      rows_at(w, w->A, nb, u, rhs, NULL);
      for (int i = 0; i < n; ++i) rhs[i] = -rhs[i];
    }
    if (tc_dense_lu_solve(n, w->LU, w->perm, rhs)) return 1;
    for (int i = 0; i < n; ++i) {
      if (!isfinite(rhs[i])) return 1;
      u[slot(w, nb, i)] = (step ? u[slot(w, nb, i)] : 0.0) + rhs[i];
    }
  }
  return 0;
}

/* the rows' componentwise backward error max_i |(A u + r)_i| / (sum_j |A_ij u_j| + |r_i|): the residual
 * relative to the terms that make it up (the scaled rows' absolute residual has a round-off floor of
 * ~1e-16 times those terms, which are large where the basis is ill-conditioned: a short side of 5 % of
 * the long one makes (ybar/c)^4 span 1e5) */
static double residual(const belt_ws *w, int nb, const double *u) {
  double res[TC_BELT_NX_MAX * 2 * TC_BELT_NY_MAX + NSLOT], mag[TC_BELT_NX_MAX * 2 * TC_BELT_NY_MAX + NSLOT], m = 0.0;
  rows_at(w, w->A, nb, u, res, mag);
  for (int i = 0; i < nb + NSLOT; ++i) {
    const double rel = mag[i] > 0.0 ? fabs(res[i]) / mag[i] : fabs(res[i]);
    if (!(rel <= m)) m = rel;
  }
  return m;
}

/* The belt at a setup: bilateral, one linear solve.  Tensionless: q = max(linear law, 0) with its
 * contact line resolved ("the clipped foundation on the rule's lines"): a piecewise-polynomial system,
 * continuously differentiable (the contact line, where q = 0, moves without a jump in the rows or their
 * derivative), solved by a damped Newton method.  At u, the contact description of u's law gives the
 * Newton matrix A(u) (set_contact) and the rows F(u) = A(u) u + r exactly (q is linear in u); the step
 * goes to the solution of A(u) u' = -r, taken whole onto a contact pattern not met before (the rule
 * points' contact states, the panels' and the lines' counts: the primal-dual active set's full step,
 * which may raise |F| on the way, as the points' active set did) or where the rows' |F|^2 falls by the
 * factor 1 - 2e-4 t (Armijo on the merit 0.5 |F|^2, for which the Newton direction descends; F exact at
 * the trial point), else halved until it falls.  Converged when a full step lands on a u whose contact
 * line is the one its matrix was built with (contact_settled: on each of the matrix's lines the same
 * intervals' count and ends, and the rows' change from each root's move, q(u)^2 / (2 |q'(u)|) at the
 * old root, <= ROOT_F max |q|; the same count of cuts, q(u) at the ends <= CUT_Q max |q| at the old
 * ones): then A u + r = 0 to round-off, and F(u) differs from it by that second-order change (q = 0 on
 * the line); Newton's convergence is quadratic, so the last move is far below the tolerance, and the
 * map's integrals (tc_belt_moments, from u's own description) meet the rows to round-off.  And the
 * rows' componentwise backward error must be <=
 * tol.  Without the damping term C_m V w_y these rows are the gradient of a convex energy (bending,
 * membrane pre-stress, the tread's 0.5 K_m max(d, 0)^2, the load's work), so the damped method
 * converges.  TC_NOT_CONVERGED: singular, non-finite, a step that does not decrease |F|
 * (stats->active_cycle = 1), or more than TC_BELT_ACTIVE_MAX Newton steps. */
/* The assembly at S with every point in contact (A0, and A = A0: one panel, the rule's lines, none
 * lifted) and the rule's tables in R: where a solve starts (tc__belt_solve; the tangent build's
 * solves at a solution's contact line, tc_belt_tangent.cpp).  1 on failure */
static int assemble_in_contact(belt_ws *w, const double *S, int nb, line_rule *R, double *work) {
  if (assemble(w, S, nb, work)) return 1;
  rule_tables(w->mx, w->ms, w->lts, w->smps, w->ltx, w->smpx, R);
  memcpy(w->A0, w->A, sizeof(double) * (size_t)w->n * w->n);
  w->ncut = 2, w->cuts[0] = -1.0, w->cuts[1] = 1.0, w->nv = w->mx;
  for (int j = 0; j < w->nv; ++j) w->vseg[(size_t)j * SEGW] = 0.0;
  for (int k = 0; k < w->npts; ++k) w->qA[k] = 1.0;
  return 0;
}

int tc__belt_solve(belt_ws *w, const double *S, int foundation, int odd, double *u, double tol,
                   tc_belt_stats *st, double *work) {
  const int nb = odd ? w->nb : w->nb / 2;
  for (int a = 0; a < w->n; ++a) u[a] = 0.0;
  line_rule R;
  if (assemble_in_contact(w, S, nb, &R, work)) return TC_NOT_CONVERGED;
  int sweeps = 0, status = TC_NOT_CONVERGED, stalled = 0, nh = 0;
  double *un = w->d, *F = w->d + w->nb + NSLOT;     /* scratch: the Newton point, the rows */
  if (w->warm && foundation == TC_FOUNDATION_TENSIONLESS && set_contact(w, nb, w->q0, NULL, work))   /* nearby */
    goto done;
  if (linear_solve(w, nb, u)) goto done;         /* the bilateral solution, or the warm start's */
  ++sweeps;
  if (foundation == TC_FOUNDATION_BILATERAL) { status = TC_CONVERGED; goto done; }
  /* u solves A u = -r for the matrix's contact line: converged if u's own is that one (contact_settled),
   * with A u + r = 0 to round-off and F(u) - (A u + r) of second order in the line's last move (q = 0
   * on it); else A for u's, whose rows are then F(u) */
  rule_q(w, nb, u, w->sc);
  if (contact_settled(&R, w->sc, w->cuts, w->ncut, w->vseg, w->nv)) { status = TC_CONVERGED; goto done; }
  if (set_contact(w, nb, w->sc, NULL, work)) goto done;
  for (;;) {
    if (sweeps >= TC_BELT_ACTIVE_MAX) break;
    double f0 = 0.0, big = 0.0;
    rows_at(w, w->A, nb, u, F, un);   /* F(u) and (in un, for now) its terms' sizes */
    for (int i = 0; i < nb + NSLOT; ++i) f0 += F[i] * F[i], big = fmax(big, un[i]);
    const double solved = (tol * big) * (tol * big);   /* rows below tol of their largest terms: solved */
    /* the Newton point: A(u) un = -r */
    for (int i = 0; i < w->n; ++i) un[i] = u[i];
    if (linear_solve(w, nb, un)) break;
    ++sweeps;
    /* the step: whole if un's contact line is u's (converged, above), |F(un)|^2 falls (Armijo), is
     * below `solved` (round-off: it need not fall) or un's contact pattern is new (the primal-dual
     * active set's full step); else the largest t = 1/2, 1/4, .. with |F(u + t (un - u))|^2 <=
     * (1 - 2e-4 t) |F(u)|^2.  Each trial's F exactly: A for its contact line (set_contact), the rows */
    double t = 1.0, ft = INFINITY;
    double trial[TC_BELT_NX_MAX * 2 * TC_BELT_NY_MAX + NSLOT];
    int done_step = 0;
    for (int ls = 0; ls < 30; ++ls, t *= 0.5) {
      uint64_t hsh;
      for (int i = 0; i < w->n; ++i) trial[i] = u[i] + t * (un[i] - u[i]);
      rule_q(w, nb, trial, w->sc);
      if (t == 1.0 && contact_settled(&R, w->sc, w->cuts, w->ncut, w->vseg, w->nv)) {
        for (int i = 0; i < w->n; ++i) u[i] = trial[i];
        status = TC_CONVERGED, done_step = 1;
        break;
      }
      if (set_contact(w, nb, w->sc, &hsh, work)) { done_step = 1; break; }
      rows_at(w, w->A, nb, trial, F, NULL);
      ft = 0.0;
      for (int i = 0; i < nb + NSLOT; ++i) ft += F[i] * F[i];
      if (!isfinite(ft)) ft = INFINITY;
      if (ft <= (1.0 - 2e-4 * t) * f0 || ft <= solved) break;
      if (t == 1.0 && isfinite(ft)) {   /* a contact pattern not met before: the full step */
        int seen = 0;
        for (int i = 0; i < nh && i < HIST; ++i) seen |= ((uint64_t *)w->hist)[i] == hsh;
        if (!seen) { ((uint64_t *)w->hist)[nh++ % HIST] = hsh; break; }
      }
    }
    if (done_step) break;
    if (!(ft <= (1.0 - 2e-4 * t) * f0) && !(ft <= solved) && t != 1.0) { stalled = 1; break; }
    for (int i = 0; i < w->n; ++i) u[i] = trial[i];
  }
done:;
  const double rn = status == TC_CONVERGED ? residual(w, nb, u) : INFINITY;
  if (!(rn <= tol)) status = TC_NOT_CONVERGED;
  if (st) {
    st->active_sweeps = sweeps;
    st->active_cycle = stalled;
    int lifted = 0;
    if (foundation == TC_FOUNDATION_TENSIONLESS && sweeps > 0) {
      rule_q(w, nb, u, w->sc);
      for (int k = 0; k < w->npts; ++k) lifted += !(w->sc[k] > 0.0);
    }
    st->lifted_points = lifted;
    st->residual_norm = rn;
  }
  return status;
}

void tc__belt_keep_contact(belt_ws *w) { memcpy(w->q0, w->qA, sizeof(double) * (size_t)w->npts); }

/* ------------------------------------------------------------------ the map of a solution */
/* The linear law's q and wbar of u at the points (xi[i], s[j]) of a tensor grid (row-major n_xi x
 * n_s; wbar may be NULL), and the point kernel's x, y and dA/(dxi ds) there (xyj, 3 a point, may be
 * NULL): per line, u's modes along y (line_modes), per point the products' coefficients
 * (point_products), the chain M and the law g of the point kernel. */
static int law_grid(const double *S, int nx, int ny, const double *u, int n_xi, const double *xi, int n_s,
                    const double *s, double *q, double *wbar, double *xyj, double *work) {
  belt_ws w;
  w.nx = nx, w.ny = ny;
  const int nb = 2 * nx * ny, nyt = 2 * ny;
  double P[NPX], R[NRY], pt[TC_N_BELT_POINT], Z[3 * 2 * TC_BELT_NY_MAX];
  for (int i = 0; i < n_xi; ++i) {
    const double *in[1] = {&xi[i]};
    double *out[1] = {P};
    if (tc__call(tcg_belt_px, in, 1, out, 1, work)) return 1;
    line_modes(&w, nyt, P, u, Z);
    for (int j = 0; j < n_s; ++j) {
      in[0] = &s[j], out[0] = R;
      if (tc__call(tcg_belt_ry, in, 1, out, 1, work)) return 1;
      double D[9];
      point_products(&w, nyt, Z, R, D);
      const size_t k = (size_t)i * n_s + j;
      /* the map: the light kernel (q's linear form and the w row of the same chain and law); the
       * moments also need the point's y and area element, from the point kernel */
      double lq[TC_N_BELT_Q];
      const double xs[2] = {xi[i], s[j]};
      const double *qin[3] = {&xs[0], &xs[1], S};
      double *qout[1] = {lq};
      if (tc__call(tcg_belt_q, qin, 3, qout, 1, work)) return 1;
      if (xyj) {
        if (point(S, xi[i], s[j], pt, work)) return 1;
        xyj[3 * k] = pt[TC_BP_x], xyj[3 * k + 1] = pt[TC_BP_y], xyj[3 * k + 2] = pt[TC_BP_jac];
      }
      /* the slots: omega1 + omega2 x of the clamped ends; the end mode Phi and the tilt of the junction */
      double h[NSLOT], l[NSLOT], qq = 0.0, w0 = 0.0;
      slot_law(S, lq[TC_BQ_x], lq[TC_BQ_lq_end], lq[TC_BQ_w_end], h, l);
      for (int k = 0; k < NSLOT; ++k) qq += h[k] * u[nb + k], w0 += l[k] * u[nb + k];
      for (int c = 0; c < 9; ++c) qq += lq[TC_BQ_lq_0 + c] * D[c], w0 += lq[TC_BQ_w_0 + c] * D[c];
      q[k] = qq;
      if (wbar) wbar[k] = w0;
    }
  }
  return 0;
}

/* int int q dA, int int x q dA, int int y q dA [N, N m, N m] of u's law at the setup S, of max(q, 0)
 * when tensionless (tc_belt_moments; the tangent build's too) */
static int moments_at(const double *S, int nx, int ny, int tensionless, const double *u, double *moments,
                      double *work) {
  int mx, ms;
  rule_size(nx, ny, &mx, &ms);
  const double *xs = rule_nodes(mx), *xw = rule_weights(mx), *ss = rule_nodes(ms), *sw = rule_weights(ms);
  double m0 = 0.0, m1 = 0.0, m2 = 0.0, q[TC_BELT_RULE_MAX * TC_BELT_RULE_MAX], xyj[3 * TC_BELT_RULE_MAX * TC_BELT_RULE_MAX];
  if (law_grid(S, nx, ny, u, mx, xs, ms, ss, q, NULL, xyj, work)) return 1;
  for (int l = 0; l < mx; ++l)
    for (int m = 0; m < ms; ++m) {
      const int k = l * ms + m;
      const double qk = q[k], wt = xw[l] * sw[m] * xyj[3 * k + 2];
      m0 += wt * qk, m1 += wt * xyj[3 * k] * qk, m2 += wt * xyj[3 * k + 1] * qk;
    }
  if (tensionless) {   /* less the lifted part */
    enum { SN = (NSAMP * TC_BELT_RULE_MAX + 1) * 2 * TC_BELT_RULE_MAX, RR = TC_BELT_RULE_MAX * TC_BELT_RULE_MAX };
    double lts[RR], smps[SN], ltx[RR], smpx[SN], cuts[CUT_MAX], xi[VMAX], wx[VMAX], B[RR], lx[TC_BELT_RULE_MAX],
        qv[TC_BELT_RULE_MAX], seg[SEGW], f[3][TC_BELT_RULE_MAX], jac[TC_BELT_RULE_MAX];
    line_rule R;
    rule_tables(mx, ms, lts, smps, ltx, smpx, &R);
    const double qs = q_scale(mx * ms, q);
    const int nc = xi_cuts(&R, q, qs, cuts);
    if (!nc) return 1;
    const int nv = xi_lines(&R, cuts, nc, xi, wx);
    for (int j = 0; j < nv; ++j) {
      xi_weights(&R, nc, j, xi[j], lx);
      if (vline_lifted(&R, lx, q, qs, qv, seg)) return 1;
      if (seg[0] == 0.0) continue;
      lifted_matrix(ms, ss, sw, lts, seg, B);
      xi_interp(&R, lx, xyj, 3, 0, f[1]), xi_interp(&R, lx, xyj, 3, 1, f[2]), xi_interp(&R, lx, xyj, 3, 2, jac);
      for (int m = 0; m < ms; ++m) f[0][m] = 1.0;
      for (int m = 0; m < ms; ++m) {
        double d = 0.0;
        for (int m2 = 0; m2 < ms; ++m2) d += B[m * ms + m2] * qv[m2];
        const double c = wx[j] * jac[m] * d;
        m0 -= c * f[0][m], m1 -= c * f[1][m], m2 -= c * f[2][m];
      }
    }
  }
  moments[0] = m0, moments[1] = m1, moments[2] = m2;
  return 0;
}

/* the linear law's q (unclipped) and wbar (may be NULL) of u at the setup S at points (x, y), 0
 * outside the patch, and inside[i] (may be NULL); 1 on failure (tc_belt_values, tc_belt_pressure;
 * the tangent build's too) */
static int values_at(const double *S, int nx, int ny, const double *u, int n, const double *x, const double *y,
                     double *q, double *wbar, int *inside, double *work) {
  for (int i = 0; i < n; ++i) {
    double xs[2], wi = 0.0, qi = 0.0;
    const double *in[3] = {&x[i], &y[i], S};
    double *out[1] = {xs};
    if (tc__call(tcg_belt_coords, in, 3, out, 1, work)) return 1;
    const int in_i = fabs(xs[0]) <= 1.0 && fabs(xs[1]) <= 1.0;
    if (in_i && law_grid(S, nx, ny, u, 1, &xs[0], 1, &xs[1], &qi, wbar ? &wi : NULL, NULL, work)) return 1;
    q[i] = in_i ? qi : 0.0;
    if (wbar) wbar[i] = in_i ? wi : 0.0;
    if (inside) inside[i] = in_i;
  }
  return 0;
}

#ifndef TC_BELT_TANGENT   /* the tangent build (tc_belt_tangent.cpp) takes the belt's core only */
/* ------------------------------------------------------------------ entry points */
static int belt_args(const double *prepared, const double *op, int nx, int ny, int foundation, double *work) {
  if (!tc__prepared_ok(prepared) || !tc__op_ok(op) || !work || !tc_belt_basis_ok(nx, ny)) return 0;
  if (tc__formulation_of((int)prepared[TC_PREP_FORMULATION]) != TC_CONSISTENT) return 0;
  const int f = foundation & ~TC_BELT_FLAGS;
  return f == TC_FOUNDATION_BILATERAL || f == TC_FOUNDATION_TENSIONLESS;
}

static int odd_modes(const double *S, int foundation) { return (foundation & TC_BELT_ODD) || S[TC_BS_C_mV] != 0.0; }

/* the setup (and the junction's report, if report) at theta0 from the table: clamped ends (62)
 * (junction 0: end unused, may be NULL) or the consistent junction with the ring's response at
 * end = (s [rad], m [N m], psi [rad]): the end slope, the end moment, the end section's tilt */
int tc__belt_setup_at(const double *prepared, const double *p, double speed, double theta0, const double *end,
                      int junction, double *S, double *report, double *work) {
  double slice[TC_N_TABLE_SLICE], Q[TC_N_TABLE_Q], rep[TC_N_REPORT];
  const double zero[3] = {0.0, 0.0, 0.0}, jn = junction ? 1.0 : 0.0;
  if (tc__table_slice(prepared, speed, slice, work) || tc__slice_response(slice, theta0, Q, NULL, work)) return 1;
  for (int k = TC_N_RING_Q; k < TC_N_TABLE_Q; ++k) Q[k] = 0.0;
  if (junction) {
    const double *in[2] = {&theta0, slice};
    double *out[1] = {Q + TC_N_RING_Q};
    if (tc__call(tcg_ring_table_junction, in, 2, out, 1, work)) return 1;
  }
  const double *in[5] = {&theta0, junction ? end : zero, &jn, p, Q};
  double *out[2] = {S, report ? report : rep};
  return tc__call(tcg_belt_setup, in, 5, out, 2, work) || !tc__all_finite(S, TC_N_BELT_SETUP);
}

/* The belt's problem at op, with tc_solve_belt's checks (TC_BAD_INPUT; TC_OUT_OF_RANGE above the
 * table's speed): p, the workspace w, the foundation without its flags, whether the odd modes are
 * solved, and the junction's start theta0, 1.1 x the clamped ends' (57) root where it has one (the
 * junction's is ~10 % larger at a load) */
int tc__junction_problem(const double *prepared, const double *op, int nx, int ny, int foundation, double tol,
                         belt_ws *w, double *p, int *fnd, int *odd, double *theta0, double *work) {
  if (!(tol > 0.0) || !belt_args(prepared, op, nx, ny, foundation, work)) return TC_BAD_INPUT;
  const double *table = prepared + TC_PREP_TABLE;
  if (op[TC_OP_speed] > table[TC_TD_speed_max]) return TC_OUT_OF_RANGE;
  const int form = (int)prepared[TC_PREP_FORMULATION];
  double slice[TC_N_TABLE_SLICE], z[TC_N_Z], S0[TC_N_BELT_SETUP];
  const double zero[3] = {0.0, 0.0, 0.0};
  tc__params(prepared + TC_PREP_TIRE, op, form, p);
  if (tc_initial_guess(prepared, op, z, work) || tc__table_slice(prepared, op[TC_OP_speed], slice, work))
    return TC_BAD_INPUT;
  double th = z[TC_Z_theta0];
  if (tc__theta0_from_load(form, p, slice, &th, tol, work)) th = z[TC_Z_theta0];
  th = fmin(fmax(th, table[TC_TD_theta_min]), table[TC_TD_theta_max]);
  belt_layout(nx, ny, w, work + tc_work_size());
  if (tc__belt_setup_at(prepared, p, op[TC_OP_speed], th, zero, 1, S0, NULL, work)) return TC_NOT_CONVERGED;
  *odd = odd_modes(S0, foundation), *fnd = foundation & ~TC_BELT_FLAGS, *theta0 = 1.1 * th;
  return TC_CONVERGED;
}

int tc_solve_belt(const double *prepared, const double *op, int nx, int ny, int foundation, double *u, double tol,
                  tc_belt_stats *stats, double *report, double *work) {
  if (stats) memset(stats, 0, sizeof *stats), stats->residual_norm = INFINITY;
  if (!u || !(tol > 0.0) || !belt_args(prepared, op, nx, ny, foundation, work)) return TC_BAD_INPUT;
  if (report)
    for (int k = 0; k < TC_N_REPORT; ++k) report[k] = NAN;
  const double *table = prepared + TC_PREP_TABLE;
  if (op[TC_OP_speed] > table[TC_TD_speed_max]) return TC_OUT_OF_RANGE;
  const int form = (int)prepared[TC_PREP_FORMULATION];
  double p[TC_N_PARAMS], slice[TC_N_TABLE_SLICE], z[TC_N_Z], S[TC_N_BELT_SETUP];
  const int nu = TC_BELT_NU(nx, ny), junction = (foundation & TC_BELT_JUNCTION) != 0;
  const int fnd = foundation & ~TC_BELT_FLAGS;
  for (int i = 0; i < nu; ++i) u[i] = NAN;
  if (junction) {
    double rep_own[TC_N_REPORT], th;
    belt_ws w;
    int f, odd;
    int st = tc__junction_problem(prepared, op, nx, ny, foundation, tol, &w, p, &f, &odd, &th, work);
    if (st != TC_CONVERGED) return st;
    st = tc__junction_solve(prepared, p, op, table, &w, f, odd, th, u, tol, stats, report ? report : rep_own, work);
    if (st == TC_NOT_CONVERGED) {   /* the junction's own load range tells whether the load has a root in it */
      double range[2];
      if (tc_belt_load_range(prepared, op, nx, ny, foundation, range, tol, work) == TC_CONVERGED &&
          (op[TC_OP_load] < range[0] || op[TC_OP_load] > range[1])) {
        if (report)
          for (int k = 0; k < TC_N_REPORT; ++k) report[k] = NAN;
        for (int i = 0; i < nu; ++i) u[i] = NAN;
        return TC_OUT_OF_RANGE;
      }
    }
    return st;
  }
  tc__params(prepared + TC_PREP_TIRE, op, form, p);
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
  /* the report of the standard plane and theta0 (the quintic's slots a0..a5 are NaN): theta0's
   * quantities first, so that a patch outside the envelope is refused before the belt is solved */
  double own[TC_N_REPORT], Q[TC_N_RING_Q];
  double *rep = report ? report : own;
  const double a = prepared[TC_PREP_TIRE + TC_TIRE_a];
  for (int k = 0; k < TC_N_Z; ++k) z[k] = 0.0;
  z[TC_Z_theta0] = th;
  if (tc__slice_response(slice, th, Q, NULL, work) || tc_report_q(form, prepared + TC_PREP_TIRE, op, z, Q, rep, work))
    return TC_NOT_CONVERGED;
  u[nu - 1] = th;
  if (!tc__in_range(rep, table[TC_TD_theta_min], table[TC_TD_theta_max])) {
    rep[TC_REPORT_omega1] = rep[TC_REPORT_omega2] = NAN;     /* the belt was not solved */
    for (int k = TC_REPORT_a0; k <= TC_REPORT_a5; ++k) rep[k] = NAN;
    return TC_OUT_OF_RANGE;
  }
  if (tc__belt_setup_at(prepared, p, op[TC_OP_speed], th, NULL, 0, S, NULL, work)) return TC_NOT_CONVERGED;
  belt_ws w;
  belt_layout(nx, ny, &w, work + tc_work_size());
  const int status = tc__belt_solve(&w, S, fnd, odd_modes(S, foundation), u, tol, stats, work);
  u[nu - 1] = th;
  if (status != TC_CONVERGED) return status;
  z[TC_Z_omega1hat] = u[w.nb] / a;
  z[TC_Z_omega2] = u[w.nb + 1];
  if (tc_report_q(form, prepared + TC_PREP_TIRE, op, z, Q, rep, work)) return TC_NOT_CONVERGED;
  for (int k = TC_REPORT_a0; k <= TC_REPORT_a5; ++k) rep[k] = NAN;
  return TC_CONVERGED;
}

/* the state of a belt solution u at op: p, the setup at u's theta0 */
static int of_belt(const double *prepared, const double *op, int nx, int ny, int foundation, const double *u,
                   double *S, double *work) {
  if (!u || !belt_args(prepared, op, nx, ny, foundation, work)) return 1;
  const int nu = TC_BELT_NU(nx, ny), nb = 2 * nx * ny;
  if (!tc__all_finite(u, nu) || !(u[nu - 1] > 0.0)) return 1;
  double p[TC_N_PARAMS];
  tc__params(prepared + TC_PREP_TIRE, op, (int)prepared[TC_PREP_FORMULATION], p);
  const int junction = (foundation & TC_BELT_JUNCTION) != 0;
  /* the junction's end: the end slope, the end moment m = u_m W b, the tilt */
  const double end[3] = {u[nb], u[nb + 2] * op[TC_OP_load] * prepared[TC_PREP_TIRE + TC_TIRE_b], u[nb + 1]};
  return tc__belt_setup_at(prepared, p, op[TC_OP_speed], u[nu - 1], end, junction, S, NULL, work);
}

int tc_belt_pressure(const double *prepared, const double *op, int nx, int ny, int foundation, const double *u,
                     int n, const double *x, const double *y, double *q, int *inside, double *work) {
  double S[TC_N_BELT_SETUP];
  if (n < 0 || (n > 0 && (!x || !y || !q))) return TC_BAD_INPUT;
  if (of_belt(prepared, op, nx, ny, foundation, u, S, work)) return TC_BAD_INPUT;
  for (int i = 0; i < n; ++i)
    if (!isfinite(x[i]) || !isfinite(y[i])) return TC_BAD_INPUT;   /* before any q[i] is written */
  if (values_at(S, nx, ny, u, n, x, y, q, NULL, inside, work)) return TC_BAD_INPUT;
  if ((foundation & ~TC_BELT_FLAGS) == TC_FOUNDATION_TENSIONLESS)
    for (int i = 0; i < n; ++i)
      if (q[i] < 0.0) q[i] = 0.0;
  return TC_CONVERGED;
}

/* the linear law's q (unclipped: where a tensionless belt has left the road it is < 0) and wbar
 * at points (x, y), 0 outside the patch, and inside[i] (may be NULL) */
int tc_belt_values(const double *prepared, const double *op, int nx, int ny, int foundation, const double *u,
                   int n, const double *x, const double *y, double *q, double *wbar, int *inside, double *work) {
  double S[TC_N_BELT_SETUP];
  if (n < 0 || (n > 0 && (!x || !y || !q))) return TC_BAD_INPUT;
  if (of_belt(prepared, op, nx, ny, foundation, u, S, work)) return TC_BAD_INPUT;
  for (int i = 0; i < n; ++i)
    if (!isfinite(x[i]) || !isfinite(y[i])) return TC_BAD_INPUT;   /* before any q[i] is written */
  return values_at(S, nx, ny, u, n, x, y, q, wbar, inside, work) ? TC_BAD_INPUT : TC_CONVERGED;
}

/* the linear law's q (unclipped) and wbar on the tensor grid xi[i] x s[j] (row-major n_xi x n_s):
 * per line xi, Z[a][yk] = sum_i P^(a)_i u_(i,yk), then per point the chain M and g of the point
 * kernel and D_c = sum_yk Z[a_c][yk] R^(b_c)_yk (no storage beyond the fixed work) */
int tc_belt_grid(const double *prepared, const double *op, int nx, int ny, int foundation, const double *u, int n_xi,
                 const double *xi, int n_s, const double *s, double *q, double *wbar, double *work) {
  double S[TC_N_BELT_SETUP];
  if (n_xi < 0 || n_s < 0 || ((long long)n_xi * n_s > 0 && (!xi || !s || !q))) return TC_BAD_INPUT;
  if (of_belt(prepared, op, nx, ny, foundation, u, S, work)) return TC_BAD_INPUT;
  for (int i = 0; i < n_xi; ++i)
    if (!(fabs(xi[i]) <= 1.0)) return TC_BAD_INPUT;
  for (int j = 0; j < n_s; ++j)
    if (!(fabs(s[j]) <= 1.0)) return TC_BAD_INPUT;
  return law_grid(S, nx, ny, u, n_xi, xi, n_s, s, q, wbar, NULL, work) ? TC_BAD_INPUT : TC_CONVERGED;
}

int tc__belt_map(const double *S, int nx, int ny, const double *u, int n_xi, const double *xi, int n_s,
                 const double *s, double *q, double *wbar, double *work) {
  return law_grid(S, nx, ny, u, n_xi, xi, n_s, s, q, wbar, NULL, work);
}

/* int int q dA, int int x q dA, int int y q dA [N, N m, N m] of the reported (clipped when
 * tensionless) q by the solve's own integration: the rule, and when clipped the lifted part of q's
 * contact description taken out ("the clipped foundation on the rule's lines": on each cut virtual
 * line, the panel's weight times sum_(m, m') (jac f)_m B_mm' q_m', f = 1, x, y, every factor the
 * interpolant across of the rule's values); the rows (56), (60) hold for these */
int tc_belt_moments(const double *prepared, const double *op, int nx, int ny, int foundation, const double *u,
                    double *moments, double *work) {
  double S[TC_N_BELT_SETUP];
  if (!moments || of_belt(prepared, op, nx, ny, foundation, u, S, work)) return TC_BAD_INPUT;
  return moments_at(S, nx, ny, (foundation & ~TC_BELT_FLAGS) == TC_FOUNDATION_TENSIONLESS, u, moments, work)
             ? TC_BAD_INPUT : TC_CONVERGED;
}

/* the setup vector at u's theta0 (layout BELT_SETUP): the belt's problem as the assembly sees it */
int tc_belt_setup(const double *prepared, const double *op, int nx, int ny, int foundation, const double *u,
                  double *setup, double *work) {
  if (!setup) return TC_BAD_INPUT;
  return of_belt(prepared, op, nx, ny, foundation, u, setup, work) ? TC_BAD_INPUT : TC_CONVERGED;
}

/* ------------------------------------------------------------------ batch */
typedef struct {
  int n_points, nx, ny, foundation, thread, n_threads;
  const double *prep, *op;
  double tol, *u, *report, *rn, *work;
  int *sweeps, *status;
} belt_batch_t;

static void *belt_worker(void *arg) {
  belt_batch_t *B = (belt_batch_t *)arg;
  const int nu = TC_BELT_NU(B->nx, B->ny);
  /* points interleaved over the threads: each is solved alone (no warm start), so the results
   * do not depend on n_threads */
  for (long long i = B->thread; i < B->n_points; i += B->n_threads) {
    tc_belt_stats st;
    double *rep = B->report + i * TC_N_REPORT;
    for (int k = 0; k < TC_N_REPORT; ++k) rep[k] = NAN;
    B->status[i] = tc_solve_belt(B->prep, B->op + i * TC_N_OP, B->nx, B->ny, B->foundation, B->u + i * nu, B->tol,
                                 &st, rep, B->work);
    if (B->status[i] != TC_CONVERGED && B->status[i] != TC_OUT_OF_RANGE)
      for (int k = 0; k < TC_N_REPORT; ++k) rep[k] = NAN;
    B->rn[i] = st.residual_norm;
    B->sweeps[i] = st.active_sweeps;
  }
  return NULL;
}

int tc_solve_belt_many(const double *prepared, int n_points, const double *op, int nx, int ny, int foundation,
                       double tol, int n_threads, double *u, double *report, double *residual_norm, int *sweeps,
                       int *status, double *work) {
  if (!tc__prepared_ok(prepared) || n_points < 0 || !tc_belt_basis_ok(nx, ny) || n_threads < 1 ||
      !(tol > 0.0) || (n_points > 0 && (!op || !u || !report || !residual_norm || !sweeps || !status || !work)))
    return TC_BAD_INPUT;
  if (n_threads > TC_THREADS_MAX) n_threads = TC_THREADS_MAX;   /* as tc_solve_many */
  const long long ws = tc_belt_work_size(nx, ny);
  belt_batch_t B[TC_THREADS_MAX];
  for (int t = 0; t < n_threads; ++t)
    B[t] = (belt_batch_t){n_points, nx, ny, foundation, t, n_threads, prepared, op, tol, u, report, residual_norm,
                          work + (size_t)t * (size_t)ws, sweeps, status};
  tc__run_threads(belt_worker, B, sizeof B[0], n_threads);
  for (int i = 0; i < n_points; ++i)
    if (status[i] != TC_CONVERGED) return TC_NOT_CONVERGED;
  return TC_CONVERGED;
}

#endif /* TC_BELT_TANGENT */
