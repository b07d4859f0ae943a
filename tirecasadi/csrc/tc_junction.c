/* tc_junction.c - the contact belt's consistent junction with the free ring at the contact ends
 * (tirecasadi.h, TC_BELT_JUNCTION; docs/model.md, "The contact belt's ends").
 *
 * The belt between the ring's end sections (the rectangle |y| <= a theta0) with the end slope s,
 * the end section's tilt psi and the end moment m as its slots (tc_belt.c's assembly with the
 * setup's junction = 1), and the ring's response at that end from the table and its junction
 * tangents (tcg_belt_setup).  Here: the quasi-Newton on (theta0, s, m, psi) over (57) with the
 * junction and the end's continuity, with the belt's solve inside. */
#include <math.h>
#include <string.h>

#include "tc_belt.h"
#include "tc_driver.h"
#include "tc_linalg.h"

/* the junction's end (s, m, psi) of a belt solution u (its slots: s, psi, m / (W b)) */
static void junction_end(const belt_ws *w, const double *u, double W, double b, double *e) {
  e[0] = u[w->nb], e[1] = u[w->nb + 2] * W * b, e[2] = u[w->nb + 1];
}

/* The junction's unknowns X = (theta0, s, m, psi) (psi only with camber) and their rows G: the
 * belt solved with the ring's response taken at X's end (s, m, psi), whose own end e must be X's
 * (continuity of the end slope, the end moment and the tilt), and (57) with the junction, up57 = W.
 * Scaled: (57) by W, the end by its natural sizes (JUNCTION_SCALE).  1 if the belt's solve failed
 * (its status in *status). */
static const double JUNCTION_SCALE[3] = {1e-2, 1.0, 1e-3};   /* s [rad], m [N m], psi [rad] */
static int junction_rows(const double *prepared, const double *p, double speed, belt_ws *w, int fnd, int odd, int nX,
                         const double *X, double *u, double tol, tc_belt_stats *st, int *status, double *G,
                         double *work) {
  double S[TC_N_BELT_SETUP], e[3];
  const double end[3] = {X[1], X[2], nX > 3 ? X[3] : 0.0};
  if (!(X[0] > 0.0) || tc__belt_setup_at(prepared, p, speed, X[0], end, 1, S, NULL, work)) return *status = TC_NOT_CONVERGED, 1;
  *status = tc__belt_solve(w, S, fnd, odd, u, tol, st, work);
  if (*status != TC_CONVERGED) return 1;
  junction_end(w, u, S[TC_BS_W], S[TC_BS_b], e);
  G[0] = (S[TC_BS_up57] - S[TC_BS_W]) / S[TC_BS_W];
  for (int k = 1; k < nX; ++k) G[k] = (e[k - 1] - end[k - 1]) / JUNCTION_SCALE[k - 1];
  return 0;
}

/* The consistent junction (docs/model.md, "The contact belt's ends"): a quasi-Newton method on X =
 * (theta0, s, m, psi) over the rows of junction_rows, with the belt's solve inside (for the belt,
 * the end slope, the tilt and the end moment are linear unknowns, rows (56), (60) and the end
 * mode's; the ring's response to them, through zeta in the sidewall springs, F in (57) and T in
 * (60), closes the loop).  The Jacobian by forward differences (steps 1e-7 of each unknown's size:
 * the rows are piecewise smooth, a contact set changing between two points is taken as it comes),
 * then Broyden's update along the steps taken, again by differences when a step does not lower
 * |G|; the step halved until |G| falls, theta0 kept in the table.  Each belt solve starts its
 * active set from the last accepted point's.  Without camber psi = 0 by the mirror, not solved. */
#define JUNCTION_MAX 40
#define JUNCTION_TOL 1e-10   /* the scaled rows */
int tc__junction_solve(const double *prepared, const double *p, const double *op, const double *table, belt_ws *w,
                       int fnd, int odd, double theta0, double *u, double tol, tc_belt_stats *stats, double *rep,
                       double *work) {
  const double speed = op[TC_OP_speed];
  const double lo = table[TC_TD_theta_min], hi = table[TC_TD_theta_max];
  const int nu = w->n + 1, nX = op[TC_OP_camber] != 0.0 ? 4 : 3;
  /* the start inside the table (its Chebyshev fit is not to be evaluated beyond it) */
  double X[4] = {fmin(fmax(theta0, lo), hi), 0.0, 0.0, 0.0}, G[4], J[16], JL[16], Xt[4], Gt[4], dX[4],
         S[TC_N_BELT_SETUP];
  int perm[4], sweeps = 0, status = TC_NOT_CONVERGED, have_J = 0, fresh = 0, at_X = 0;
  tc_belt_stats st;
  memset(&st, 0, sizeof st);
  w->warm = 0;
#define ROWS(XX, GG) junction_rows(prepared, p, speed, w, fnd, odd, nX, XX, u, tol, &st, &status, GG, work)
  /* the start: the belt at the ring's paper end (0, 0, 0) gives the end to start from */
  if (!ROWS(X, G)) {
    double e[3];
    junction_end(w, u, op[TC_OP_load], prepared[TC_PREP_TIRE + TC_TIRE_b], e);
    for (int k = 1; k < nX; ++k) X[k] = e[k - 1];
    sweeps += st.active_sweeps;
    if (!ROWS(X, G)) at_X = 1, sweeps += st.active_sweeps;
  }
  for (int it = 0; it < JUNCTION_MAX && at_X; ++it) {
    double g2 = 0.0;
    int small = 1;
    for (int k = 0; k < nX; ++k) g2 += G[k] * G[k], small &= fabs(G[k]) <= JUNCTION_TOL;
    if (small) break;
    for (int k = 0; k < w->npts; ++k) w->chi0[k] = w->chi[k];   /* the active set at X */
    w->warm = 1;
    if (!have_J) {
      for (int c = 0; c < nX && status == TC_CONVERGED; ++c) {
        for (int k = 0; k < nX; ++k) Xt[k] = X[k];
        const double h = 1e-7 * (c == 0 ? X[0] : fmax(fabs(X[c]), JUNCTION_SCALE[c - 1]));
        Xt[c] += h;
        if (ROWS(Xt, Gt)) break;
        sweeps += st.active_sweeps;
        for (int k = 0; k < nX; ++k) J[k * nX + c] = (Gt[k] - G[k]) / h;
      }
      if (status != TC_CONVERGED) { at_X = 0; break; }
      have_J = fresh = 1, at_X = 0;
    }
    for (int k = 0; k < nX * nX; ++k) JL[k] = J[k];
    for (int k = 0; k < nX; ++k) dX[k] = -G[k];
    if (tc_dense_solve(nX, JL, dX, perm)) { status = TC_NOT_CONVERGED; at_X = 0; break; }
    /* theta0 moved by at most a fifth and kept in the table; halved until |G| falls */
    double t = fabs(dX[0]) > 0.2 * X[0] ? 0.2 * X[0] / fabs(dX[0]) : 1.0, gt = INFINITY;
    int accepted = 0;
    for (int ls = 0; ls < 20 && !accepted; ++ls, t *= 0.5) {
      for (int k = 0; k < nX; ++k) Xt[k] = X[k] + t * dX[k];
      if (Xt[0] < lo || Xt[0] > hi) continue;
      if (ROWS(Xt, Gt)) continue;          /* a failed trial point: a shorter step */
      sweeps += st.active_sweeps;
      gt = 0.0;
      for (int k = 0; k < nX; ++k) gt += Gt[k] * Gt[k];
      accepted = gt < g2;
      if (!fresh) break;                   /* a Broyden step that does not descend: differences again */
    }
    status = TC_CONVERGED;
    if (!accepted) {
      if (!fresh) {                        /* the Jacobian again, at X (u back to X first) */
        have_J = 0;
        if (ROWS(X, G)) break;
        sweeps += st.active_sweeps, at_X = 1;
        continue;
      }
      /* no shorter step helps with a fresh Jacobian: the root lies beyond the table's theta0
       * (outside the envelope), or the rows do not descend */
      const double beyond = X[0] + dX[0];
      status = (beyond < lo || beyond > hi) ? TC_OUT_OF_RANGE : TC_NOT_CONVERGED;
      at_X = 0;
      break;
    }
    /* Broyden's update along the step taken: J += (dG - J dX) dX^T / |dX|^2 */
    double sx[4], nrm = 0.0;
    for (int k = 0; k < nX; ++k) sx[k] = Xt[k] - X[k], nrm += sx[k] * sx[k];
    for (int r = 0; r < nX && nrm > 0.0; ++r) {
      double jd = 0.0;
      for (int c = 0; c < nX; ++c) jd += J[r * nX + c] * sx[c];
      const double f = (Gt[r] - G[r] - jd) / nrm;
      for (int c = 0; c < nX; ++c) J[r * nX + c] += f * sx[c];
    }
    for (int k = 0; k < nX; ++k) X[k] = Xt[k], G[k] = Gt[k];
    fresh = 0, at_X = 1;                   /* u is the belt at the accepted point */
  }
#undef ROWS
  w->warm = 0;
  int small = at_X && status == TC_CONVERGED;
  for (int k = 0; k < nX && small; ++k) small &= fabs(G[k]) <= JUNCTION_TOL;
  if (status == TC_CONVERGED && !small) status = TC_NOT_CONVERGED;
  if (stats) *stats = st, stats->active_sweeps = sweeps;
  u[nu - 1] = X[0];
  if (status != TC_CONVERGED) {
    if (stats) stats->residual_norm = INFINITY;
    return status;
  }
  /* u is the belt at X (the last rows evaluated) */
  const double end[3] = {X[1], X[2], nX > 3 ? X[3] : 0.0};
  if (tc__belt_setup_at(prepared, p, speed, X[0], end, 1, S, rep, work)) return TC_NOT_CONVERGED;
  for (int k = TC_REPORT_a0; k <= TC_REPORT_a5; ++k) rep[k] = NAN;
  if (!tc__in_range(rep, lo, hi)) return TC_OUT_OF_RANGE;
  return TC_CONVERGED;
}
