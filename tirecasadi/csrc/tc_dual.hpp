/* tc_dual.hpp - forward-mode dual numbers for the belt's tangent build (tc_belt_tangent.cpp).
 *
 * tc_dual carries a value and TC_DUAL_N directional derivatives.  tc_belt_tangent.cpp compiles the
 * contact belt's own C (tc_belt.c and the generated kernels it calls) once more with `double`
 * spelled tc_dual: every arithmetic operation then propagates the derivatives exactly (the chain
 * rule on each operation, no truncation), so the tangent of the assembly, the solve and the
 * map's integrals is the derivative of the very code the solve runs, not a second copy of it.
 *
 * Rules: comparisons, branches and conversions use the value only (a piecewise-smooth function's
 * derivative on the branch it takes); fabs, fmax, fmin likewise (at a tie, the branch taken; the
 * generated kernels' own casadi_fabs, casadi_fmax are their ternaries, C++ having no __STDC_VERSION__:
 * a tie takes the second argument there, a NaN propagates, and a NaN derivative is refused by the
 * callers' isfinite checks); a term that C skips for being 0 is skipped only when its derivatives are
 * 0 too (tc_belt.c TC_ZERO).  The
 * type is trivial (memset to 0 is the dual 0, memcpy copies it), with no C++ library dependency
 * (no exceptions, no allocation), so the object links with a C compiler's driver.
 */
#ifndef TC_DUAL_HPP
#define TC_DUAL_HPP

#include <math.h>

#ifndef TC_DUAL_N
#define TC_DUAL_N 8
#endif

struct tc_dual {
  double v;
  double d[TC_DUAL_N];
  tc_dual() = default;
  constexpr tc_dual(double x) : v(x), d{} {}
  explicit operator bool() const { return v != 0.0; }
  template <class T>
  explicit operator T() const { return (T)v; }   /* (double) x, (int) x, (size_t) x: the value */
  tc_dual &operator+=(const tc_dual &b) { v += b.v; for (int k = 0; k < TC_DUAL_N; ++k) d[k] += b.d[k]; return *this; }
  tc_dual &operator-=(const tc_dual &b) { v -= b.v; for (int k = 0; k < TC_DUAL_N; ++k) d[k] -= b.d[k]; return *this; }
  tc_dual &operator*=(const tc_dual &b) {
    for (int k = 0; k < TC_DUAL_N; ++k) d[k] = d[k] * b.v + v * b.d[k];
    v *= b.v;
    return *this;
  }
  tc_dual &operator/=(const tc_dual &b) {
    const double q = v / b.v;
    for (int k = 0; k < TC_DUAL_N; ++k) d[k] = (d[k] - q * b.d[k]) / b.v;
    v = q;
    return *this;
  }
  tc_dual &operator*=(double b) { v *= b; for (int k = 0; k < TC_DUAL_N; ++k) d[k] *= b; return *this; }
  tc_dual &operator/=(double b) { v /= b; for (int k = 0; k < TC_DUAL_N; ++k) d[k] /= b; return *this; }
  tc_dual &operator+=(double b) { v += b; return *this; }
  tc_dual &operator-=(double b) { v -= b; return *this; }
};

/* a value with the derivative df/dx = g applied to x's directions (a direction that does not move x
 * keeps a zero derivative where g is infinite: sqrt at 0) */
static inline tc_dual tc_dual_chain(const tc_dual &x, double fx, double g) {
  tc_dual r;
  r.v = fx;
  for (int k = 0; k < TC_DUAL_N; ++k) r.d[k] = x.d[k] == 0.0 ? 0.0 : g * x.d[k];
  return r;
}

/* exactly 0, its derivatives too (tc_belt.c TC_ZERO: a term skipped for being 0) */
static inline bool tc_dual_is_zero(const tc_dual &x) {
  if (x.v != 0.0) return false;
  for (int k = 0; k < TC_DUAL_N; ++k)
    if (x.d[k] != 0.0) return false;
  return true;
}

static inline tc_dual operator+(const tc_dual &a) { return a; }
static inline tc_dual operator-(const tc_dual &a) { return tc_dual_chain(a, -a.v, -1.0); }
static inline tc_dual operator+(tc_dual a, const tc_dual &b) { return a += b; }
static inline tc_dual operator-(tc_dual a, const tc_dual &b) { return a -= b; }
static inline tc_dual operator*(tc_dual a, const tc_dual &b) { return a *= b; }
static inline tc_dual operator/(tc_dual a, const tc_dual &b) { return a /= b; }
static inline tc_dual operator+(tc_dual a, double b) { return a += b; }
static inline tc_dual operator-(tc_dual a, double b) { return a -= b; }
static inline tc_dual operator*(tc_dual a, double b) { return a *= b; }
static inline tc_dual operator/(tc_dual a, double b) { return a /= b; }
static inline tc_dual operator+(double a, tc_dual b) { return b += a; }
static inline tc_dual operator-(double a, const tc_dual &b) { return tc_dual_chain(b, a - b.v, -1.0); }
static inline tc_dual operator*(double a, tc_dual b) { return b *= a; }
static inline tc_dual operator/(double a, const tc_dual &b) { return tc_dual_chain(b, a / b.v, -a / (b.v * b.v)); }

#define TC_DUAL_CMP(op)                                                                      \
  static inline bool operator op(const tc_dual &a, const tc_dual &b) { return a.v op b.v; } \
  static inline bool operator op(const tc_dual &a, double b) { return a.v op b; }           \
  static inline bool operator op(double a, const tc_dual &b) { return a op b.v; }
TC_DUAL_CMP(<)
TC_DUAL_CMP(>)
TC_DUAL_CMP(<=)
TC_DUAL_CMP(>=)
TC_DUAL_CMP(==)
TC_DUAL_CMP(!=)
#undef TC_DUAL_CMP
static inline bool operator!(const tc_dual &a) { return a.v == 0.0; }

/* libm on duals: the value's function, the derivative by its closed form */
static inline tc_dual fabs(const tc_dual &x) { return x.v < 0.0 ? -x : x; }
static inline tc_dual fmax(const tc_dual &x, const tc_dual &y) { return (x.v >= y.v || y.v != y.v) ? x : y; }
static inline tc_dual fmin(const tc_dual &x, const tc_dual &y) { return (x.v <= y.v || y.v != y.v) ? x : y; }
static inline tc_dual sqrt(const tc_dual &x) { const double r = sqrt(x.v); return tc_dual_chain(x, r, 0.5 / r); }
static inline tc_dual exp(const tc_dual &x) { const double e = exp(x.v); return tc_dual_chain(x, e, e); }
static inline tc_dual log(const tc_dual &x) { return tc_dual_chain(x, log(x.v), 1.0 / x.v); }
static inline tc_dual sin(const tc_dual &x) { return tc_dual_chain(x, sin(x.v), cos(x.v)); }
static inline tc_dual cos(const tc_dual &x) { return tc_dual_chain(x, cos(x.v), -sin(x.v)); }
static inline tc_dual tan(const tc_dual &x) { const double t = tan(x.v); return tc_dual_chain(x, t, 1.0 + t * t); }
static inline tc_dual atan(const tc_dual &x) { return tc_dual_chain(x, atan(x.v), 1.0 / (1.0 + x.v * x.v)); }
static inline tc_dual tanh(const tc_dual &x) { const double t = tanh(x.v); return tc_dual_chain(x, t, 1.0 - t * t); }
static inline tc_dual pow(const tc_dual &x, double e) { return tc_dual_chain(x, pow(x.v, e), e * pow(x.v, e - 1.0)); }
static inline tc_dual ceil(const tc_dual &x) { return tc_dual(ceil(x.v)); }    /* piecewise constant */
static inline tc_dual floor(const tc_dual &x) { return tc_dual(floor(x.v)); }
static inline bool isfinite(const tc_dual &x) {
  if (!isfinite(x.v)) return false;
  for (int k = 0; k < TC_DUAL_N; ++k)
    if (!isfinite(x.d[k])) return false;
  return true;
}
static inline bool isnan(const tc_dual &x) { return isnan(x.v); }

#endif
