/* tc_junction.c - the contact belt's consistent junction with the free ring at the contact ends
 * (tirecasadi.h, TC_BELT_JUNCTION; docs/model.md, "The contact belt's ends").
 *
 * The belt between the ring's end sections (the rectangle |y| <= a theta0) with the end slope s,
 * the end section's tilt psi and the end moment m as its slots (tc_belt.c's assembly with the
 * setup's junction = 1), and the ring's response at that end from the table and its junction
 * tangents (tcg_belt_setup).  Here: the quasi-Newton on (theta0 or W, s, m, psi) over (57) with the
 * junction and the end's continuity, with the belt's solve inside, and the junction's envelope
 * (tc_belt_load_at_theta0, tc_belt_load_range, tc_belt_load_at_deflection): theta0 follows from
 * the belt, so its load bounds are found on the junction itself. */
#include <math.h>
#include <string.h>

#include "tc_belt.h"
#include "tc_driver.h"
#include "tc_linalg.h"

/* the junction's end (s, m, psi) of a belt solution u (its slots: s, psi, m / (W b)) */
static void junction_end(const belt_ws *w, const double *u, double W, double b, double *e) {
  e[0] = u[w->nb], e[1] = u[w->nb + 2] * W * b, e[2] = u[w->nb + 1];
}

/* One junction problem: X = (X0, s, m, psi) (psi only with camber, nX = 4), X0 = theta0 at op's load
 * (given_theta0 0) or the load W [N] at the given theta0 (given_theta0 1: the envelope's helpers) */
typedef struct {
  const double *prepared, *p, *table;
  double speed, theta0, tol, *u, *work;
  belt_ws *w;
  int fnd, odd, nX, given_theta0, status;
  tc_belt_stats st;
} junction;

/* theta0 and p (with the load W) of X */
static double junction_at(const junction *J, const double *X, double *p) {
  memcpy(p, J->p, sizeof(double) * TC_N_PARAMS);
  if (!J->given_theta0) return X[0];
  p[TC_N_TIRE + TC_OP_load] = X[0];
  return J->theta0;
}

/* The rows G of X: the belt solved with the ring's response taken at X's end (s, m, psi), whose own
 * end e must be X's (continuity of the end slope, the end moment and the tilt), and (57) with the
 * junction, up57 = W.  Scaled: (57) by W, the end by its natural sizes (JUNCTION_SCALE).  1 if the
 * belt's solve failed (its status in J->status). */
static const double JUNCTION_SCALE[3] = {1e-2, 1.0, 1e-3};   /* s [rad], m [N m], psi [rad] */
static int junction_rows(junction *J, const double *X, double *G) {
  double S[TC_N_BELT_SETUP], e[3], p[TC_N_PARAMS];
  const double end[3] = {X[1], X[2], J->nX > 3 ? X[3] : 0.0}, th = junction_at(J, X, p);
  if (!(X[0] > 0.0) || tc__belt_setup_at(J->prepared, p, J->speed, th, end, 1, S, NULL, J->work))
    return J->status = TC_NOT_CONVERGED, 1;
  J->status = tc__belt_solve(J->w, S, J->fnd, J->odd, J->u, J->tol, &J->st, J->work);
  if (J->status != TC_CONVERGED) return 1;
  junction_end(J->w, J->u, S[TC_BS_W], S[TC_BS_b], e);
  G[0] = (S[TC_BS_up57] - S[TC_BS_W]) / S[TC_BS_W];
  for (int k = 1; k < J->nX; ++k) G[k] = (e[k - 1] - end[k - 1]) / JUNCTION_SCALE[k - 1];
  return 0;
}

/* The quasi-Newton method on X over the rows of junction_rows (for the belt, the end slope, the tilt
 * and the end moment are linear unknowns, rows (56), (60) and the end mode's; the ring's response to
 * them, through zeta in the sidewall springs, F in (57) and T in (60), closes the loop).  The
 * Jacobian by forward differences (steps 1e-7 of each unknown's size: the belt's rows are continuously
 * differentiable, its contact line integrated exactly along the rule's lines), then Broyden's update along the
 * steps taken, again by differences when a step does not lower |G|; the step halved until |G| falls,
 * theta0 kept in the table (the load positive).  Each belt solve starts its contact line from the last
 * accepted point's.  Without camber psi = 0 by the mirror, not solved.  X: the start on entry (its
 * end part all 0: from the belt at the ring's paper end), the root on return (TC_CONVERGED). */
#define JUNCTION_MAX 40
#define JUNCTION_TOL 1e-10   /* the scaled rows */
static int junction_newton(junction *J, double *X, int *sweeps) {
  const double lo = J->table[TC_TD_theta_min], hi = J->table[TC_TD_theta_max];
  const int nX = J->nX;
  double G[4], Jm[16], JL[16], Xt[4], Gt[4], dX[4];
  int perm[4], have_J = 0, fresh = 0, at_X = 0, start_end = 1;
  belt_ws *w = J->w;
  w->warm = 0;
  J->status = TC_NOT_CONVERGED;
  for (int k = 1; k < nX; ++k) start_end &= X[k] == 0.0;
  if (!junction_rows(J, X, G)) {
    *sweeps += J->st.active_sweeps;
    if (!start_end) at_X = 1;
    else {   /* the belt at the ring's paper end (0, 0, 0) gives the end to start from */
      double e[3], p[TC_N_PARAMS];
      junction_at(J, X, p);
      junction_end(w, J->u, p[TC_N_TIRE + TC_OP_load], p[TC_TIRE_b], e);
      for (int k = 1; k < nX; ++k) X[k] = e[k - 1];
      if (!junction_rows(J, X, G)) at_X = 1, *sweeps += J->st.active_sweeps;
    }
  }
  for (int it = 0; it < JUNCTION_MAX && at_X; ++it) {
    double g2 = 0.0;
    int small = 1;
    for (int k = 0; k < nX; ++k) g2 += G[k] * G[k], small &= fabs(G[k]) <= JUNCTION_TOL;
    if (small) break;
    tc__belt_keep_contact(w);   /* the contact line at X */
    w->warm = 1;
    if (!have_J) {
      for (int c = 0; c < nX && J->status == TC_CONVERGED; ++c) {
        for (int k = 0; k < nX; ++k) Xt[k] = X[k];
        double h = 1e-7 * (c == 0 ? X[0] : fmax(fabs(X[c]), JUNCTION_SCALE[c - 1]));
        if (c == 0 && !J->given_theta0 && X[0] + h > hi) h = -h;   /* theta0 not beyond the table */
        Xt[c] += h;
        if (junction_rows(J, Xt, Gt)) break;
        *sweeps += J->st.active_sweeps;
        for (int k = 0; k < nX; ++k) Jm[k * nX + c] = (Gt[k] - G[k]) / h;
      }
      if (J->status != TC_CONVERGED) { at_X = 0; break; }
      have_J = fresh = 1, at_X = 0;
    }
    for (int k = 0; k < nX * nX; ++k) JL[k] = Jm[k];
    for (int k = 0; k < nX; ++k) dX[k] = -G[k];
    if (tc_dense_solve(nX, JL, dX, perm)) { J->status = TC_NOT_CONVERGED; at_X = 0; break; }
    /* X0 (theta0 or W) moved by at most a fifth, theta0 projected onto the table (a linearisation
     * from far off may overshoot a root near its end); halved until |G| falls */
    double t = fabs(dX[0]) > 0.2 * X[0] ? 0.2 * X[0] / fabs(dX[0]) : 1.0, gt = INFINITY;
    int accepted = 0;
    for (int ls = 0; ls < 20 && !accepted; ++ls, t *= 0.5) {
      for (int k = 0; k < nX; ++k) Xt[k] = X[k] + t * dX[k];
      if (!J->given_theta0) Xt[0] = fmin(fmax(Xt[0], lo), hi);   /* projected onto the table */
      if (junction_rows(J, Xt, Gt)) continue;          /* a failed trial point: a shorter step */
      *sweeps += J->st.active_sweeps;
      gt = 0.0;
      for (int k = 0; k < nX; ++k) gt += Gt[k] * Gt[k];
      accepted = gt < g2;
      if (!fresh) break;                   /* a Broyden step that does not descend: differences again */
    }
    J->status = TC_CONVERGED;
    if (!accepted) {
      if (!fresh) {                        /* the Jacobian again, at X (u back to X first) */
        have_J = 0;
        if (junction_rows(J, X, G)) break;
        *sweeps += J->st.active_sweeps, at_X = 1;
        continue;
      }
      /* no shorter step helps with a fresh Jacobian: the root lies beyond the table's theta0
       * (outside the envelope), or the rows do not descend */
      const double beyond = X[0] + dX[0];
      J->status = (!J->given_theta0 && (beyond < lo || beyond > hi)) ? TC_OUT_OF_RANGE : TC_NOT_CONVERGED;
      at_X = 0;
      break;
    }
    /* Broyden's update along the step taken: J += (dG - J dX) dX^T / |dX|^2 */
    double sx[4], nrm = 0.0;
    for (int k = 0; k < nX; ++k) sx[k] = Xt[k] - X[k], nrm += sx[k] * sx[k];
    for (int r = 0; r < nX && nrm > 0.0; ++r) {
      double jd = 0.0;
      for (int c = 0; c < nX; ++c) jd += Jm[r * nX + c] * sx[c];
      const double f = (Gt[r] - G[r] - jd) / nrm;
      for (int c = 0; c < nX; ++c) Jm[r * nX + c] += f * sx[c];
    }
    for (int k = 0; k < nX; ++k) X[k] = Xt[k], G[k] = Gt[k];
    fresh = 0, at_X = 1;                   /* u is the belt at the accepted point */
  }
  w->warm = 0;
  int small = at_X && J->status == TC_CONVERGED;
  for (int k = 0; k < nX && small; ++k) small &= fabs(G[k]) <= JUNCTION_TOL;
  if (J->status == TC_CONVERGED && !small) J->status = TC_NOT_CONVERGED;
  return J->status;
}

/* the converged junction's u (theta0 in its last slot), stats and report (u is the belt at X, the
 * last rows evaluated); the load at X in *load (may be NULL) */
static int junction_finish(junction *J, const double *X, int sweeps, tc_belt_stats *stats, double *rep,
                           double *load) {
  const int nu = J->w->n + 1;
  double p[TC_N_PARAMS], S[TC_N_BELT_SETUP];
  const double th = junction_at(J, X, p), end[3] = {X[1], X[2], J->nX > 3 ? X[3] : 0.0};
  if (stats) *stats = J->st, stats->active_sweeps = sweeps;
  J->u[nu - 1] = th;
  if (J->status != TC_CONVERGED) {
    if (stats) stats->residual_norm = INFINITY;
    return J->status;
  }
  if (tc__belt_setup_at(J->prepared, p, J->speed, th, end, 1, S, rep, J->work)) return TC_NOT_CONVERGED;
  for (int k = TC_REPORT_a0; k <= TC_REPORT_a5; ++k) rep[k] = NAN;
  if (load) *load = p[TC_N_TIRE + TC_OP_load];
  return TC_CONVERGED;
}

static void junction_init(junction *J, const double *prepared, const double *p, const double *op, belt_ws *w,
                          int fnd, int odd, double *u, double tol, double *work) {
  memset(J, 0, sizeof *J);
  J->prepared = prepared, J->p = p, J->table = prepared + TC_PREP_TABLE, J->speed = op[TC_OP_speed];
  J->w = w, J->fnd = fnd, J->odd = odd, J->u = u, J->tol = tol, J->work = work;
  J->nX = op[TC_OP_camber] != 0.0 ? 4 : 3;
}

/* The consistent junction at op's load (docs/model.md, "The contact belt's ends"), from theta0 */
int tc__junction_solve(const double *prepared, const double *p, const double *op, const double *table, belt_ws *w,
                       int fnd, int odd, double theta0, double *u, double tol, tc_belt_stats *stats, double *rep,
                       double *work) {
  junction J;
  junction_init(&J, prepared, p, op, w, fnd, odd, u, tol, work);
  /* the start inside the table (its Chebyshev fit is not to be evaluated beyond it) */
  double X[4] = {fmin(fmax(theta0, table[TC_TD_theta_min]), table[TC_TD_theta_max]), 0.0, 0.0, 0.0};
  int sweeps = 0;
  junction_newton(&J, X, &sweeps);
  const int st = junction_finish(&J, X, sweeps, stats, rep, NULL);
  if (st == TC_CONVERGED && !tc__in_range(rep, table[TC_TD_theta_min], table[TC_TD_theta_max])) return TC_OUT_OF_RANGE;
  return st;
}

/* ------------------------------------------------------------------ the junction's envelope */
#define U_MAX TC_BELT_NU(TC_BELT_NX_MAX, TC_BELT_NY_MAX)
/* The envelope's problem at op's camber and speed (its load is not used): the checks of
 * tc_solve_belt, p with a load of 1 N, the junction's workspace; TC_CONVERGED when set. */
static int envelope_problem(junction *J, const double *prepared, const double *op, int nx, int ny, int foundation,
                            belt_ws *w, double *p, double *u, double tol, double *work) {
  const double o[TC_N_OP] = {1.0, op ? op[TC_OP_camber] : NAN, op ? op[TC_OP_speed] : NAN};
  int fnd = 0, odd = 0;
  double th = 0.0;
  const int st = tc__junction_problem(prepared, o, nx, ny, foundation, tol, w, p, &fnd, &odd, &th, work);
  if (st != TC_CONVERGED) return st;
  if (fabs(o[TC_OP_camber]) > TC_CAMBER_MAX) return TC_OUT_OF_RANGE;
  junction_init(J, prepared, p, o, w, fnd, odd, u, tol, work);
  J->given_theta0 = 1;
  return TC_CONVERGED;
}

/* the junction at the given theta0 (in the table): its load, u and report.  X: the start (W, end)
 * on entry, X[0] <= 0 for none (then W from the clamped ends' (57) at theta0 over 1.2, about the
 * junction's ratio: its theta0 is ~10 % larger at a load), the root on return. */
static int at_theta0(junction *J, double theta0, double *X, double *rep, double *load, tc_belt_stats *stats) {
  J->theta0 = theta0;
  if (!(X[0] > 0.0)) {
    double Wc = NAN;
    if (tc__upward_load(J->prepared, J->p, J->speed, theta0, &Wc, J->work) ||
        !(Wc > 0.0))
      return TC_NOT_CONVERGED;
    X[0] = Wc / 1.2, X[1] = X[2] = X[3] = 0.0;
  }
  int sweeps = 0;
  junction_newton(J, X, &sweeps);
  return junction_finish(J, X, sweeps, stats, rep, load);
}

/* the envelope's measures of a report: the side ratio (the far side's kinematic half length over
 * the leaning side's, TC_SIDE_RATIO_MIN at the envelope's smallest load) and the deflection */
static double side_ratio(const double *rep) {
  const double y1 = rep[TC_REPORT_ybar1], y2 = rep[TC_REPORT_ybar2];
  return (y1 < y2 ? y1 : y2) / (y1 < y2 ? y2 : y1);
}
static double measure(int what, const double *rep) { return what ? rep[TC_REPORT_deflection] : side_ratio(rep); }

/* theta0 in [a, b] where measure(what) = target (it grows with theta0; fa, fb its values less the
 * target at a, b of opposite signs), by the Illinois variant of regula falsi (superlinear, the
 * bracket kept), each evaluation the junction at that theta0 warm-started from the last (X, the
 * load's ratio to the clamped ends' carried over).  Converged when |f| <= ftol or the bracket is
 * below 1e-13 of theta0 (the junction's rows hold to 1e-10: the measure's own noise is ~1e-10). */
static int envelope_root(junction *J, int what, double target, double ftol, double a, double b, double fa, double fb,
                         double *X, double *rep, double *load, double *theta0) {
  for (int it = 0; it < 80; ++it) {
    double t = b - fb * (b - a) / (fb - fa);
    if (!(t > fmin(a, b) && t < fmax(a, b))) t = 0.5 * (a + b);
    const int st = at_theta0(J, t, X, rep, load, NULL);
    if (st != TC_CONVERGED) return st;
    const double ft = measure(what, rep) - target;
    if (fabs(ft) <= ftol || fabs(b - a) <= 1e-13 * t) { *theta0 = t; return TC_CONVERGED; }
    if ((ft < 0.0) != (fb < 0.0)) a = b, fa = fb;
    else fa *= 0.5;
    b = t, fb = ft;
  }
  return TC_NOT_CONVERGED;
}

int tc_belt_load_at_theta0(const double *prepared, const double *op, int nx, int ny, int foundation, double theta0,
                           double *load, double *u, double tol, tc_belt_stats *stats, double *report, double *work) {
  if (stats) memset(stats, 0, sizeof *stats), stats->residual_norm = INFINITY;
  if (!load || !u || !report || !isfinite(theta0) || !(theta0 > 0.0)) return TC_BAD_INPUT;
  *load = NAN;
  for (int k = 0; k < TC_N_REPORT; ++k) report[k] = NAN;
  junction J;
  belt_ws w;
  double p[TC_N_PARAMS], X[4] = {0.0, 0.0, 0.0, 0.0};
  const int st = envelope_problem(&J, prepared, op, nx, ny, foundation, &w, p, u, tol, work);
  if (st != TC_CONVERGED) return st;
  if (theta0 < J.table[TC_TD_theta_min] || theta0 > J.table[TC_TD_theta_max]) return TC_OUT_OF_RANGE;
  if (!(foundation & TC_BELT_JUNCTION)) {   /* the clamped ends: (57) alone at theta0, then the belt there */
    if (tc__upward_load(prepared, p, J.speed, theta0, load, work)) return TC_NOT_CONVERGED;
    const double o[TC_N_OP] = {*load, op[TC_OP_camber], op[TC_OP_speed]};
    return tc_solve_belt(prepared, o, nx, ny, foundation, u, tol, stats, report, work);
  }
  return at_theta0(&J, theta0, X, report, load, stats);
}

/* The junction's envelope in theta0: th[1] = theta_max, th[0] the smallest, theta_min or where the
 * side ratio is TC_SIDE_RATIO_MIN, with their loads W.  The ratio grows with theta0; far below the
 * envelope (the far side's kinematic half length negative, loads of tens of N) the junction need not
 * converge, so the bracket's lower end is searched from the clamped ends' bound (53) (theta_c, where
 * the trapezoid's short side is TC_SIDE_RATIO_MIN of the long one: near the junction's), down by 0.8
 * while the ratio is still above it, a failed solve bisected back towards the last converged theta0
 * (TC_NOT_CONVERGED if it never converges within 1e-3 of it: the lower end is then not known). */
static int junction_bounds(junction *J, double *th, double *W) {
  double X[4] = {0.0, 0.0, 0.0, 0.0}, rep[TC_N_REPORT], ratio = TC_SIDE_RATIO_MIN, th_c = NAN;
  const double lo = J->table[TC_TD_theta_min], hi = J->table[TC_TD_theta_max];
  int st = at_theta0(J, hi, X, rep, &W[1], NULL);
  if (st != TC_CONVERGED) return st;
  th[1] = hi;
  double t_ok = hi, f_ok = side_ratio(rep) - TC_SIDE_RATIO_MIN, W_ok = W[1], X_ok[4];
  if (!(f_ok >= 0.0)) return TC_OUT_OF_RANGE;            /* no load has both sides long enough here */
  memcpy(X_ok, X, sizeof X);
  const double *in[2] = {J->p, &ratio};
  double *out[1] = {&th_c};
  if (tc__call(tcg_short_side_theta0, in, 2, out, 1, J->work) || !isfinite(th_c)) return TC_NOT_CONVERGED;
  double t = fmin(fmax(th_c, lo), hi);
  for (int it = 0; it < 60; ++it) {
    memcpy(X, X_ok, sizeof X);
    st = at_theta0(J, t, X, rep, &W[0], NULL);
    if (st != TC_CONVERGED) {
      if (t_ok - t <= 1e-3 * t_ok) return TC_NOT_CONVERGED;
      t = 0.5 * (t + t_ok);
      continue;
    }
    const double f = side_ratio(rep) - TC_SIDE_RATIO_MIN;
    if (f < 0.0)   /* bracketed: the root between t and t_ok */
      return envelope_root(J, 0, TC_SIDE_RATIO_MIN, 1e-12, t, t_ok, f, f_ok, X, rep, &W[0], &th[0]);
    t_ok = t, f_ok = f, W_ok = W[0];
    memcpy(X_ok, X, sizeof X);
    if (t == lo) { th[0] = lo; return TC_CONVERGED; }   /* the ratio holds down to the table's end */
    t = fmax(0.8 * t, lo);
  }
  (void)W_ok;
  return TC_NOT_CONVERGED;
}

int tc_belt_load_range(const double *prepared, const double *op, int nx, int ny, int foundation, double *range,
                       double tol, double *work) {
  if (!range) return TC_BAD_INPUT;
  range[0] = range[1] = NAN;
  junction J;
  belt_ws w;
  double p[TC_N_PARAMS], th[2], u[U_MAX];
  const int st = envelope_problem(&J, prepared, op, nx, ny, foundation, &w, p, u, tol, work);
  if (st != TC_CONVERGED) return st;
  /* the clamped ends' theta0 is (57)'s alone: tc_load_range's */
  if (!(foundation & TC_BELT_JUNCTION)) return tc_load_range(prepared, op, range, work);
  return junction_bounds(&J, th, range);
}

int tc_belt_load_at_deflection(const double *prepared, const double *op, int nx, int ny, int foundation,
                               double deflection, double *load, double *theta0, double tol, double *work) {
  if (!load || !isfinite(deflection) || !(deflection > 0.0)) return TC_BAD_INPUT;
  *load = NAN;
  junction J;
  belt_ws w;
  double p[TC_N_PARAMS], Xl[4] = {0.0, 0.0, 0.0, 0.0}, Xh[4] = {0.0, 0.0, 0.0, 0.0}, rl[TC_N_REPORT],
      rh[TC_N_REPORT], Wl, Wh, th = NAN, u[U_MAX];
  int st = envelope_problem(&J, prepared, op, nx, ny, foundation, &w, p, u, tol, work);
  if (st != TC_CONVERGED) return st;
  /* the clamped ends' theta0 is (57)'s alone: tc_load_at_deflection's */
  if (!(foundation & TC_BELT_JUNCTION)) return tc_load_at_deflection(prepared, op, deflection, load, theta0, work);
  const double lo = J.table[TC_TD_theta_min], hi = J.table[TC_TD_theta_max];
  /* the bracket around the clamped ends' theta0 at this deflection (delta depends mostly on theta0,
   * through a (1 - cos theta0) and zeta: the junction's is within a few % of it), widened by 0.8 /
   * 1.25 until it holds the deflection; a solve that fails at the lower end is moved half way up
   * (far below the envelope the junction need not converge) */
  double Wc = NAN, th_c = NAN, a = lo, b = hi;
  if (tc_load_at_deflection(prepared, op, deflection, &Wc, &th_c, work) == TC_CONVERGED)
    a = fmax(lo, 0.95 * th_c), b = fmin(hi, 1.05 * th_c);
  double fa = NAN, fb = NAN;
  for (int it = 0; it < 40; ++it) {
    if (!(fb >= 0.0)) {            /* b: delta(b) >= the deflection wanted */
      if ((st = at_theta0(&J, b, Xh, rh, &Wh, NULL)) != TC_CONVERGED) return st;
      fb = rh[TC_REPORT_deflection] - deflection;
      if (fb < 0.0) {
        if (b == hi) return TC_OUT_OF_RANGE;
        a = b, fa = fb, memcpy(Xl, Xh, sizeof Xl), b = fmin(hi, 1.25 * b);
        continue;
      }
    }
    if (!(fa < 0.0)) {             /* a: delta(a) < the deflection wanted */
      memcpy(Xl, Xh, sizeof Xl);
      st = at_theta0(&J, a, Xl, rl, &Wl, NULL);
      if (st != TC_CONVERGED) {
        if (b - a <= 1e-3 * b) return TC_NOT_CONVERGED;
        a = 0.5 * (a + b);
        continue;
      }
      fa = rl[TC_REPORT_deflection] - deflection;
      if (fa >= 0.0) {
        if (fa == 0.0) { th = a, *load = Wl, memcpy(rh, rl, sizeof rh); break; }
        /* the root at or below a, where the side ratio is already too small (both grow with theta0) */
        if (a == lo || !tc_sides_ok(rl[TC_REPORT_ybar1], rl[TC_REPORT_ybar2])) return TC_OUT_OF_RANGE;
        b = a, fb = fa, memcpy(Xh, Xl, sizeof Xh), a = fmax(lo, 0.8 * a);
        continue;
      }
    }
    st = envelope_root(&J, 1, deflection, 1e-12 * deflection, a, b, fa, fb, Xh, rh, load, &th);
    if (st != TC_CONVERGED) return st;
    break;
  }
  if (!isfinite(th)) return TC_NOT_CONVERGED;
  if (!tc_sides_ok(rh[TC_REPORT_ybar1], rh[TC_REPORT_ybar2])) return *load = NAN, TC_OUT_OF_RANGE;
  if (theta0) *theta0 = th;
  return TC_CONVERGED;
}
