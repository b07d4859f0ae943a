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

#include "tc_belt.h"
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
  TAKE(chi, w.npts);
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
  TAKE(hist, HIST);
  TAKE(chi0, w.npts);
#undef TAKE
  w.perm = base ? (int *)(base + off) : NULL;
  off += a8((size_t)n);   /* ints in double slots */
  w.nb = nbm, w.n = n, w.warm = 0;
  if (ws) *ws = w;
  return off;
}

long long tc_belt_work_size(int nx, int ny) {
  if (!tc_belt_basis_ok(nx, ny)) return -1;
  return tc_work_size() + (long long)belt_layout(nx, ny, NULL, NULL);
}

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

/* out[unknown(i, yk)] += sum over the rule's points k of sc[k] e_k . pi_(i,yk)(k), e_k the 9 values
 * at pts + off of point k and pi the products P^(a)_i R^(b)_yk: a vector of the weak form by sum
 * factorisation (per line l the s sum first, then the xi one); points with sc[k] = 0 skipped */
static void contract_vector(belt_ws *w, int nyt, int off, const double *sc, double *out) {
  for (int l = 0; l < w->mx; ++l) {
    double *T = w->T;   /* T[a][yk] */
    memset(T, 0, sizeof(double) * 3 * (size_t)nyt);
    for (int m = 0; m < w->ms; ++m) {
      const int k = l * w->ms + m;
      if (sc[k] == 0.0) continue;
      const double *e = w->pts + (size_t)k * PT_SIZE + off;
      for (int b = 0; b < 3; ++b)
        for (int yk = 0; yk < nyt; ++yk) {
          const double yv = sc[k] * YV(w, m, b, yk);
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

/* phi_v and h_v = dq/du_v of every basis function at rule point k (for the active set's updates) */
static void point_vectors(belt_ws *w, int k, int nyt, double *vphi, double *vh) {
  const int l = k / w->ms, m = k % w->ms;
  const double *pt = w->pts + (size_t)k * PT_SIZE;
  for (int i = 0; i < w->nx; ++i)
    for (int yk = 0; yk < nyt; ++yk) {
      double f = 0.0, h = 0.0;
      for (int b = 0; b < 3; ++b)
        for (int a = 0; a < 3; ++a) {
          const double pr = XV(w, l, a, i) * YV(w, m, b, yk);
          f += pt[PT_M0 + 3 * b + a] * pr;
          h += pt[PT_MG + 3 * b + a] * pr;
        }
      vphi[unknown(w, i, yk)] = f, vh[unknown(w, i, yk)] = h;
    }
}

/* A += sign x (the foundation's part of point k): rows t = (-phi_v, t1, t2), columns (h_w, h1, h2) */
static void foundation_point(belt_ws *w, int nb, int k, double sign) {
  const int N = w->n, nyt = nb / w->nx;
  const double *pt = w->pts + (size_t)k * PT_SIZE;
  const double wt = sign * pt[PT_WT];
  point_vectors(w, k, nyt, w->vphi, w->vh);
  for (int rr = 0; rr < nb + NSLOT; ++rr) {
    const double t = rr < nb ? -w->vphi[rr] : pt[PT_T1 + (rr - nb)];
    double *row = w->A + (size_t)slot(w, nb, rr) * N;
    const double f = wt * t;
    for (int cc = 0; cc < nb; ++cc) row[cc] += f * w->vh[cc];
    for (int k = 0; k < NSLOT; ++k) row[w->nb + k] += f * pt[PT_H1 + k];
  }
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
      w->chi[k] = 1.0;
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

/* out[i] = (A v + r)_i over the solved unknowns i < nb + NSLOT; mag[i] (may be NULL) = sum_j |A_ij v_j| + |r_i| */
static void rows_at(const belt_ws *w, int nb, const double *v, double *out, double *mag) {
  const int n = nb + NSLOT, N = w->n;
  for (int i = 0; i < n; ++i) {
    const int I = slot(w, nb, i);
    const double *Arow = w->A + (size_t)I * N;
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
      rows_at(w, nb, u, rhs, NULL);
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
  rows_at(w, nb, u, res, mag);
  for (int i = 0; i < nb + NSLOT; ++i) {
    const double rel = mag[i] > 0.0 ? fabs(res[i]) / mag[i] : fabs(res[i]);
    if (!(rel <= m)) m = rel;
  }
  return m;
}

static uint64_t set_hash(const double *chi, int n) {
  uint64_t hsh = 1469598103934665603ULL;
  for (int k = 0; k < n; ++k) hsh = (hsh ^ (uint64_t)(chi[k] != 0.0)) * 1099511628211ULL;
  return hsh;
}

/* F(v) = A v + r + sum over the points k whose contact state at v differs from chi of
 * (chi_k(v) - chi_k) wt_k t_k q_k(v): the tensionless rows at v, exactly, with A assembled for chi;
 * q (npts) is v's linear law at the points, out its rows (n, the solved unknowns' slots); returns
 * the scaled rows' sum of squares (the merit function of the damped Newton) */
static double tensionless_rows(belt_ws *w, int nb, const double *v, const double *q, double *out) {
  const int n = nb + NSLOT, nyt = nb / w->nx;
  rows_at(w, nb, v, out, NULL);
  for (int k = 0; k < w->npts; ++k) {
    const double on = q[k] > 0.0 ? 1.0 : 0.0, sgn = on - w->chi[k];
    if (sgn == 0.0) continue;
    const double *pt = w->pts + (size_t)k * PT_SIZE, f = sgn * pt[PT_WT] * q[k];
    point_vectors(w, k, nyt, w->vphi, w->vh);
    for (int i = 0; i < nb; ++i) out[i] -= f * w->vphi[i];
    for (int k2 = 0; k2 < NSLOT; ++k2) out[nb + k2] += f * pt[PT_T1 + k2];
  }
  double m = 0.0;
  for (int i = 0; i < n; ++i) m += out[i] * out[i];
  return isfinite(m) ? m : INFINITY;
}

/* The belt at a setup: bilateral, one linear solve.  Tensionless: q = max(linear law, 0) at the
 * rule's points, a piecewise-linear system solved by a damped semi-smooth Newton method: at u, the
 * contact set chi(u) = [q(u) > 0] gives the Newton matrix A(chi) (updated by the points that
 * changed), the step goes to the solution of A(chi) u' = -r (the primal-dual active set's full
 * step), taken whole until a contact set comes back (a cycle), then halved until the rows' |F|^2 falls by a factor 1 - 2e-4 t (Armijo on the merit
 * 0.5 |F|^2, for which the Newton direction descends; F exact at the trial point, tensionless_rows).  Converged when a full step lands on a point whose contact set is the
 * one it was computed with (then A u = -r exactly).  Without the damping term C_m V w_y these
 * rows are the gradient of a convex energy (bending, membrane pre-stress, the tread's
 * 0.5 K_m max(d, 0)^2, the load's work), so the damped method cannot cycle.  TC_NOT_CONVERGED:
 * singular, non-finite, a step that does not decrease |F| (stats->active_cycle = 1), or more than
 * TC_BELT_ACTIVE_MAX Newton steps. */
int tc__belt_solve(belt_ws *w, const double *S, int foundation, int odd, double *u, double tol,
                   tc_belt_stats *st, double *work) {
  const int nb = odd ? w->nb : w->nb / 2;
  for (int a = 0; a < w->n; ++a) u[a] = 0.0;
  if (assemble(w, S, nb, work)) return TC_NOT_CONVERGED;
  int sweeps = 0, status = TC_NOT_CONVERGED, stalled = 0, full = 1, damped = 0, nh = 0;
  double *un = w->d, *F = w->d + w->nb + NSLOT;     /* scratch: the Newton point, the rows */
  if (w->warm && foundation == TC_FOUNDATION_TENSIONLESS)   /* the first step from a nearby contact set */
    for (int k = 0; k < w->npts; ++k)
      if (w->chi0[k] == 0.0) foundation_point(w, nb, k, -1.0), w->chi[k] = 0.0;
  if (linear_solve(w, nb, u)) goto done;         /* the bilateral solution: every point in contact */
  ++sweeps;
  if (foundation == TC_FOUNDATION_BILATERAL) { status = TC_CONVERGED; goto done; }
  for (;;) {
    /* the contact set at u, and A for it */
    rule_q(w, nb, u, w->sc);
    int changed = 0;
    for (int k = 0; k < w->npts; ++k) {
      const double on = w->sc[k] > 0.0 ? 1.0 : 0.0;
      if (on != w->chi[k]) {
        foundation_point(w, nb, k, on - w->chi[k]);
        w->chi[k] = on;
        changed = 1;
      }
    }
    /* a full step onto a point whose contact set it was computed with: A(chi) u = -r, solved */
    if (!changed && full) { status = TC_CONVERGED; break; }
    if (sweeps >= TC_BELT_ACTIVE_MAX) break;
    if (!damped) {            /* full steps (the primal-dual active set) until a set comes back */
      const uint64_t hsh = set_hash(w->chi, w->npts);
      for (int i = 0; i < nh && i < HIST; ++i) damped |= ((uint64_t *)w->hist)[i] == hsh;
      ((uint64_t *)w->hist)[nh++ % HIST] = hsh;
      if (!damped) {
        if (linear_solve(w, nb, u)) break;
        ++sweeps;
        full = 1;
        continue;
      }
    }
    const double f0 = tensionless_rows(w, nb, u, w->sc, F);
    /* the Newton point: A(chi) un = -r */
    for (int i = 0; i < w->n; ++i) un[i] = u[i];
    if (linear_solve(w, nb, un)) break;
    ++sweeps;
    /* damping: the largest t = 1, 1/2, .. with |F(u + t (un - u))| <= (1 - 1e-4 t) |F(u)| */
    double t = 1.0, ft = INFINITY;
    double trial[TC_BELT_NX_MAX * 2 * TC_BELT_NY_MAX + NSLOT];
    for (int ls = 0; ls < 30; ++ls, t *= 0.5) {
      for (int i = 0; i < w->n; ++i) trial[i] = u[i] + t * (un[i] - u[i]);
      rule_q(w, nb, trial, w->sc);
      ft = tensionless_rows(w, nb, trial, w->sc, F);
      if (ft <= (1.0 - 2e-4 * t) * f0 || ft <= 1e-6 * tol * tol) break;
    }
    if (!(ft <= (1.0 - 2e-4 * t) * f0) && !(ft <= 1e-6 * tol * tol)) { stalled = 1; break; }
    for (int i = 0; i < w->n; ++i) u[i] = trial[i];
    full = t == 1.0;
  }
done:;
  const double rn = status == TC_CONVERGED ? residual(w, nb, u) : INFINITY;
  if (!(rn <= tol)) status = TC_NOT_CONVERGED;
  if (st) {
    st->active_sweeps = sweeps;
    st->active_cycle = stalled;
    int lifted = 0;
    for (int k = 0; k < w->npts; ++k) lifted += w->chi[k] == 0.0;
    st->lifted_points = lifted;
    st->residual_norm = rn;
  }
  return status;
}

/* ------------------------------------------------------------------ entry points */
static int belt_args(const double *prepared, const double *op, int nx, int ny, int foundation, double *work) {
  if (!tc__prepared_ok(prepared) || !tc__op_ok(op) || !work || !tc_belt_basis_ok(nx, ny)) return 0;
  if (((int)prepared[TC_PREP_FORMULATION] & TC_VARIANT_BASE) != TC_CONSISTENT) return 0;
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

int tc_belt_pressure(const double *prepared, const double *op, int nx, int ny, int foundation, const double *u,
                     int n, const double *x, const double *y, double *q, int *inside, double *work) {
  double S[TC_N_BELT_SETUP];
  if (n < 0 || (n > 0 && (!x || !y || !q))) return TC_BAD_INPUT;
  if (of_belt(prepared, op, nx, ny, foundation, u, S, work)) return TC_BAD_INPUT;
  for (int i = 0; i < n; ++i)
    if (!isfinite(x[i]) || !isfinite(y[i])) return TC_BAD_INPUT;   /* before any q[i] is written */
  const int tensionless = (foundation & ~TC_BELT_FLAGS) == TC_FOUNDATION_TENSIONLESS;
  for (int i = 0; i < n; ++i) {
    double xs[2];
    const double *in[3] = {&x[i], &y[i], S};
    double *out[1] = {xs};
    if (tc__call(tcg_belt_coords, in, 3, out, 1, work)) return TC_BAD_INPUT;
    const int in_i = fabs(xs[0]) <= 1.0 && fabs(xs[1]) <= 1.0;
    double qi = 0.0;
    if (in_i && law_grid(S, nx, ny, u, 1, &xs[0], 1, &xs[1], &qi, NULL, NULL, work)) return TC_BAD_INPUT;
    if (tensionless && qi < 0.0) qi = 0.0;
    q[i] = in_i ? qi : 0.0;
    if (inside) inside[i] = in_i;
  }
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
  for (int i = 0; i < n; ++i) {
    double xs[2], wi = 0.0, qi = 0.0;
    const double *in[3] = {&x[i], &y[i], S};
    double *out[1] = {xs};
    if (tc__call(tcg_belt_coords, in, 3, out, 1, work)) return TC_BAD_INPUT;
    const int in_i = fabs(xs[0]) <= 1.0 && fabs(xs[1]) <= 1.0;
    if (in_i && law_grid(S, nx, ny, u, 1, &xs[0], 1, &xs[1], &qi, &wi, NULL, work)) return TC_BAD_INPUT;
    q[i] = qi;
    if (wbar) wbar[i] = wi;
    if (inside) inside[i] = in_i;
  }
  return TC_CONVERGED;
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
 * tensionless) q by the solve's own rule: the rows (56), (60) hold for these */
int tc_belt_moments(const double *prepared, const double *op, int nx, int ny, int foundation, const double *u,
                    double *moments, double *work) {
  double S[TC_N_BELT_SETUP];
  if (!moments || of_belt(prepared, op, nx, ny, foundation, u, S, work)) return TC_BAD_INPUT;
  int mx, ms;
  rule_size(nx, ny, &mx, &ms);
  const double *xs = TC_BELT_RULE_NODE + TC_BELT_RULE_START[mx], *xw = TC_BELT_RULE_WEIGHT + TC_BELT_RULE_START[mx];
  const double *ss = TC_BELT_RULE_NODE + TC_BELT_RULE_START[ms], *sw = TC_BELT_RULE_WEIGHT + TC_BELT_RULE_START[ms];
  const int tensionless = (foundation & ~TC_BELT_FLAGS) == TC_FOUNDATION_TENSIONLESS;
  double m0 = 0.0, m1 = 0.0, m2 = 0.0, q[TC_BELT_RULE_MAX * TC_BELT_RULE_MAX], xyj[3 * TC_BELT_RULE_MAX * TC_BELT_RULE_MAX];
  if (law_grid(S, nx, ny, u, mx, xs, ms, ss, q, NULL, xyj, work)) return TC_BAD_INPUT;
  for (int l = 0; l < mx; ++l)
    for (int m = 0; m < ms; ++m) {
      const int k = l * ms + m;
      const double qk = tensionless && q[k] < 0.0 ? 0.0 : q[k], wt = xw[l] * sw[m] * xyj[3 * k + 2];
      m0 += wt * qk, m1 += wt * xyj[3 * k] * qk, m2 += wt * xyj[3 * k + 1] * qk;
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
