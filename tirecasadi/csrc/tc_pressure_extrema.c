/* tc_pressure_extrema.c - the map's extremes from the solution itself: the largest and smallest q
 * over the patch and the area where q < 0 (docs/model.md, "Pressure map"; tirecasadi.h).
 *
 * Along a column x = xi b/2 the model's q (48) with (61) is q(s) = A + B (1 - s^2)^2 + C s (1 - s^2)
 * in s = y / ybar(x), s in [-1, 1] (the generated pressure_column_form, checked by the generator).
 * On a column everything is exact to round-off: q's critical points are the roots of the cubic
 * q'(s), found on the intervals where q' is monotone (split at the roots of q''), q is monotone
 * between them, and the part of [-1, 1] where q < 0 is bounded by the roots of q on those pieces.
 * Across the belt: the columns at TC_MAP_COLUMNS Gauss-Legendre nodes and at the edges (the
 * generated pressure_columns); the largest and smallest column values are polished by Brent's
 * method on the bracket between the neighbouring columns.  The lifted area: the belt split where
 * the lifted part's shape changes (its number of pieces, whether it reaches s = +-1; bisection
 * between the columns), and on each piece with a lifted part the integral of ybar(x) |{s : q < 0}|
 * by Gauss-Legendre in an angle that smooths the square root with which the lifted length
 * changes at such an end (tests/test_pressure_extrema.py measures its error against a fine
 * reference).
 */
#include <math.h>

#include "tirecasadi.h"
#include "tc_driver.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define NC (TC_MAP_COLUMNS + 2) /* the columns: the edges and the Gauss-Legendre nodes */
#define S_TOL 1e-13             /* a root in s (|s| <= 1): Newton converges quadratically, so a step
                                 * below it is at round-off; an extreme's value errs by ~ q_ss S_TOL^2 */
#define XI_SPLIT 1e-6           /* where the lifted part's shape changes, in xi: the pieces' rule then
                                 * integrates a sliver of the other shape, an error ~ XI_SPLIT^1.5 */
#define XI_TOL 1e-5             /* Brent's tolerance in xi: at an interior extreme the value's error is
                                 * ~ q_xixi XI_TOL^2 (~1e-10 relative); at an edge the edge's own column */

typedef struct {
  double lo, hi, neg; /* min and max of q on [-1, 1], the length of {s : q(s) < 0} */
  int shape;          /* the lifted part's shape: its number of pieces, + 16 if the ends s = +-1 are in it */
} column_stats;

static double q_of(const double *f, double s) {
  const double t = 1.0 - s * s;
  return f[TC_CF_A] + t * (f[TC_CF_B] * t + f[TC_CF_C] * s);
}
static double dq_of(const double *f, double s) {
  return f[TC_CF_C] * (1.0 - 3.0 * s * s) - 4.0 * f[TC_CF_B] * s * (1.0 - s * s);
}
static double d2q_of(const double *f, double s) { return -6.0 * f[TC_CF_C] * s - 4.0 * f[TC_CF_B] * (1.0 - 3.0 * s * s); }

/* g = q (order 0) or q' (order 1) at s, and its derivative */
static inline double g_of(const double *f, double s, int order, double *dg) {
  if (order == 0) {
    *dg = dq_of(f, s);
    return q_of(f, s);
  }
  *dg = d2q_of(f, s);
  return dq_of(f, s);
}

/* the root of g (q or q', monotone on [lo, hi], with g(lo) = glo and g(hi) = ghi of the other
 * sign): Newton from the chord's root, bisecting whenever a step leaves the bracket; done when g
 * is at its round-off (1e-14 of its terms' size: near a double root the step would wander
 * there) or the step is below S_TOL */
static double root(const double *f, int order, double lo, double hi, double glo, double ghi) {
  const double size = 1e-14 * (4.0 * fabs(f[TC_CF_B]) + 3.0 * fabs(f[TC_CF_C]) + (order ? 0.0 : fabs(f[TC_CF_A])));
  double s = lo - glo * (hi - lo) / (ghi - glo);
  if (!(s > lo && s < hi)) s = 0.5 * (lo + hi);
  for (int it = 0; it < 100; ++it) {
    double d;
    const double v = g_of(f, s, order, &d);
    if (fabs(v) <= size) return s;
    if ((v < 0.0) == (glo < 0.0)) lo = s;
    else hi = s;
    double next = d != 0.0 ? s - v / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (fabs(next - s) <= S_TOL || hi - lo <= S_TOL) return next;
    s = next;
  }
  return s;
}

/* the roots of a s^2 + b s + c in (-1, 1), ascending; their count */
static int quadratic_roots(double a, double b, double c, double *r) {
  int n = 0;
  double x[2];
  if (a == 0.0) {
    if (b != 0.0) x[n++] = -c / b;
  } else {
    const double disc = b * b - 4.0 * a * c;
    if (disc >= 0.0) {
      const double h = -0.5 * (b + copysign(sqrt(disc), b));
      if (h != 0.0) x[n++] = h / a, x[n++] = c / h;
      else x[n++] = 0.0;   /* b = c = 0 */
    }
  }
  int m = 0;
  if (n == 2 && x[1] < x[0]) {
    const double t = x[0];
    x[0] = x[1], x[1] = t;
  }
  for (int k = 0; k < n; ++k)
    if (x[k] > -1.0 && x[k] < 1.0) r[m++] = x[k];
  return m;
}

/* a column's min, max and lifted length, exact to round-off */
static column_stats column(const double *f) {
  /* q'' = 12 B s^2 - 6 C s - 4 B: where q' turns */
  double brk[4] = {-1.0}, crit[5] = {-1.0};
  double turn[2];
  const int nt = quadratic_roots(12.0 * f[TC_CF_B], -6.0 * f[TC_CF_C], -4.0 * f[TC_CF_B], turn);
  int nb = 1;
  for (int k = 0; k < nt; ++k) brk[nb++] = turn[k];
  brk[nb++] = 1.0;
  /* q' is monotone between the breaks: its roots are q's critical points */
  int nc = 1;
  double d0 = dq_of(f, brk[0]);
  for (int k = 0; k + 1 < nb; ++k) {
    const double d1 = dq_of(f, brk[k + 1]);
    if (d0 == 0.0 && k > 0) crit[nc++] = brk[k];
    else if ((d0 < 0.0 && d1 > 0.0) || (d0 > 0.0 && d1 < 0.0)) crit[nc++] = root(f, 1, brk[k], brk[k + 1], d0, d1);
    d0 = d1;
  }
  crit[nc++] = 1.0;
  /* q is monotone between the critical points */
  column_stats c = {INFINITY, -INFINITY, 0.0, 0};
  double qa = q_of(f, crit[0]);
  int in = 0;   /* inside a lifted piece */
  for (int k = 0; k < nc; ++k) {
    const double qk = k == 0 ? qa : q_of(f, crit[k]);
    c.lo = fmin(c.lo, qk), c.hi = fmax(c.hi, qk);
    if (qk < 0.0 && !in) ++c.shape;
    in = qk < 0.0;
    if (k > 0) {
      if (qa < 0.0 && qk < 0.0) c.neg += crit[k] - crit[k - 1];
      else if (qa < 0.0 || qk < 0.0) {
        const double r = root(f, 0, crit[k - 1], crit[k], qa, qk);
        c.neg += qa < 0.0 ? r - crit[k - 1] : crit[k] - r;
      }
    }
    qa = qk;
  }
  if (q_of(f, 1.0) < 0.0) c.shape += 16;
  return c;
}

/* the column at xi of the map state S: its form f and stats; 0 ok */
static int column_of(const double *S, double xi, double *f, column_stats *c, double *work) {
  const double *in[2] = {S, &xi};
  double *out[1] = {f};
  if (tc__call(tcg_pressure_column_form, in, 2, out, 1, work)) return 1;
  *c = column(f);
  return !(isfinite(c->lo) && isfinite(c->hi) && isfinite(c->neg) && isfinite(f[TC_CF_ybar]));
}

/* sign +1: the column's max; -1: minus its min */
static int column_at(const double *S, double xi, double *value, int sign, double *work) {
  double f[TC_N_COLUMN_FORM];
  column_stats c;
  if (column_of(S, xi, f, &c, work)) return 1;
  *value = sign > 0 ? c.hi : -c.lo;
  return 0;
}

/* the first xi in (a, b] where the lifted part's shape (column_stats.shape: 0 where nothing is
 * lifted) leaves sa, the shape at a (b's shape sb differs): bisection to XI_SPLIT.  The shape
 * changes where an extreme value of the column, or its end value A, crosses 0: there the lifted
 * length has a square-root or a slope kink, which the pieces' rule then sees at its ends.  *at is
 * the change, *right the bracket's right end (its shape *sright: more changes may follow it) */
static int shape_change(const double *S, double a, double b, int sa, int sb, double *at, double *right,
                        int *sright, double *work) {
  for (int it = 0; it < 60 && fabs(b - a) > XI_SPLIT; ++it) {
    const double m = 0.5 * (a + b);
    double f[TC_N_COLUMN_FORM];
    column_stats c;
    if (column_of(S, m, f, &c, work)) return 1;
    if (c.shape == sa) a = m;
    else b = m, sb = c.shape;
  }
  *at = 0.5 * (a + b), *right = b, *sright = sb;
  return 0;
}

/* int ybar(x) |{s : q < 0}| dxi over [a, b] (xi), where the lifted length rises from 0 like a square
 * root at an inner end: Gauss-Legendre in phi with xi = a + (b - a)(1 - cos phi) / 2, phi in
 * [0, pi], which makes it smooth (the n nodes t and weights w of pressure_columns on [-1, 1]) */
static int lifted_integral(const double *S, double a, double b, const double *t, const double *w, int n,
                           double *sum, double *work) {
  double acc = 0.0;
  for (int j = 0; j < n; ++j) {
    const double phi = 0.5 * M_PI * (1.0 + t[j]), xi = a + 0.5 * (b - a) * (1.0 - cos(phi));
    double f[TC_N_COLUMN_FORM];
    column_stats c;
    if (column_of(S, xi, f, &c, work)) return 1;
    acc += w[j] * f[TC_CF_ybar] * c.neg * 0.5 * (b - a) * sin(phi) * 0.5 * M_PI;
  }
  *sum = acc;
  return 0;
}

/* Brent's method (golden section with parabolic steps) for the largest of sign * (max or -min) of
 * the columns on [a, b]; starts from x (its value fx); returns the best value found */
static int brent_max(const double *S, double a, double b, double x, double fx, int sign, double *best, double *work) {
  const double golden = 0.3819660112501051;
  double w = x, v = x, fw = fx, fv = fx, d = 0.0, e = 0.0;
  for (int it = 0; it < 100; ++it) {
    const double m = 0.5 * (a + b), tol = XI_TOL, t2 = 2.0 * tol;
    if (fabs(x - m) <= t2 - 0.5 * (b - a)) break;
    int parabolic = 0;
    if (fabs(e) > tol) {   /* a parabola through x, w, v (maximising: on -f) */
      double r = (x - w) * (fv - fx), q = (x - v) * (fw - fx), p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p;
      q = fabs(q);
      if (fabs(p) < fabs(0.5 * q * e) && p > q * (a - x) && p < q * (b - x)) {
        e = d, d = p / q, parabolic = 1;
        if ((x + d) - a < t2 || b - (x + d) < t2) d = x < m ? tol : -tol;
      }
    }
    if (!parabolic) e = (x < m ? b : a) - x, d = golden * e;
    const double u = fabs(d) >= tol ? x + d : x + (d > 0.0 ? tol : -tol);
    double fu;
    if (column_at(S, u, &fu, sign, work)) return 1;
    if (fu >= fx) {
      if (u < x) b = x;
      else a = x;
      v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
    } else {
      if (u < x) a = u;
      else b = u;
      if (fu >= fw || w == x) v = w, fv = fw, w = u, fw = fu;
      else if (fu >= fv || v == x || v == w) v = u, fv = fu;
    }
  }
  *best = fx;
  return 0;
}

int tc_pressure_extrema(const double *prepared, const double *op, const double *z, double *out, double *work) {
  if (!tc__prepared_ok(prepared) || !tc__op_ok(op) || !z || !out || !work || !tc__all_finite(z, TC_N_Z))
    return TC_BAD_INPUT;
  double p[TC_N_PARAMS], S[TC_N_MAP_STATE], forms[TC_N_COLUMN_FORM * NC], xi[NC], wt[NC];
  tc__params(prepared + TC_PREP_TIRE, op, (int)prepared[TC_PREP_FORMULATION], p);
  {
    const double *in[2] = {z, p};
    double *res[1] = {S};
    if (tc__call(tcg_map_state, in, 2, res, 1, work)) return TC_BAD_INPUT;
  }
  {
    const double *in[1] = {S};
    double *res[3] = {forms, xi, wt};
    if (tc__call(tcg_pressure_columns, in, 1, res, 3, work)) return TC_BAD_INPUT;
  }
  double hi[NC], lo[NC];
  int shape[NC], kmax = 0, kmin = 0;
  for (int k = 0; k < NC; ++k) {
    const column_stats c = column(forms + TC_N_COLUMN_FORM * k);
    hi[k] = c.hi, lo[k] = c.lo, shape[k] = c.shape;
    if (hi[k] > hi[kmax]) kmax = k;
    if (lo[k] < lo[kmin]) kmin = k;
  }
  /* the lifted area: the belt split where the lifted part's shape changes (where it starts and
   * ends, where it reaches the ends s = +-1, where two of its pieces merge; several may lie between
   * two columns), each piece with a lifted part integrated on its own */
  double area = 0.0, a = xi[0];
  int sa = shape[0];
  for (int k = 0; k + 1 < NC; ++k) {
    double from = xi[k];   /* the shape sa holds at from */
    for (int n = 0; sa != shape[k + 1] && n < 8; ++n) {
      double at, right, part;
      int sright;
      if (shape_change(S, from, xi[k + 1], sa, shape[k + 1], &at, &right, &sright, work)) return TC_BAD_INPUT;
      if (sa != 0) {
        if (lifted_integral(S, a, at, xi + 1, wt + 1, TC_MAP_COLUMNS, &part, work)) return TC_BAD_INPUT;
        area += part;
      }
      a = at, sa = sright, from = right;
    }
    sa = shape[k + 1];
  }
  if (sa != 0) {
    double part;
    if (lifted_integral(S, a, xi[NC - 1], xi + 1, wt + 1, TC_MAP_COLUMNS, &part, work)) return TC_BAD_INPUT;
    area += part;
  }
  /* polish the largest and the smallest between the neighbouring columns */
  double best_hi, best_lo;
  const int a1 = kmax > 0 ? kmax - 1 : 0, b1 = kmax < NC - 1 ? kmax + 1 : NC - 1;
  const int a2 = kmin > 0 ? kmin - 1 : 0, b2 = kmin < NC - 1 ? kmin + 1 : NC - 1;
  if (brent_max(S, xi[a1], xi[b1], xi[kmax], hi[kmax], 1, &best_hi, work) ||
      brent_max(S, xi[a2], xi[b2], xi[kmin], -lo[kmin], -1, &best_lo, work))
    return TC_BAD_INPUT;
  const double peak = fmax(best_hi, hi[kmax]), low = fmin(-best_lo, lo[kmin]);
  out[TC_MX_peak_pressure] = peak > 0.0 ? peak : 0.0;
  out[TC_MX_min_pressure] = low;
  out[TC_MX_lifted_area] = 0.5 * S[TC_MS_b] * area;
  return isfinite(peak) && isfinite(low) && isfinite(area) ? TC_CONVERGED : TC_BAD_INPUT;
}
