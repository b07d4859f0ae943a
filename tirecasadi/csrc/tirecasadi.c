/* tirecasadi.c - the hand-written driver over the generated Functions (see tirecasadi.h).
 *
 * The physics is all in generated code: the contact rows with their Jacobian, the ring
 * table, the report, the pressure and the initial guess (generated/tcg_<name>.c, one per Function,
 * from derive/functions.py) and the ring's node kernels (tc_ring.c).  Here: the Newton
 * loops, the table build, argument checks and the batch. */
#include "tirecasadi.h"

#include <math.h>
#include <pthread.h>
#include <stddef.h>
#include <string.h>

#include "tc_driver.h"
#include "tc_linalg.h"
#include "tc_ring.h"
#include "tirecasadi_functions.h"
#include "tirecasadi_registry.h"

#define MAX_ARG 64
/* the generated Functions' registry (generated/tirecasadi_registry.h: names, arities, work sizes)
 * and their per-formulation families, indexed by the formulation code */
static const tcg_entry REGISTRY[TCG_N_FUNCTIONS] = TCG_REGISTRY;
static const cfun CONTACT_FULL[2] = TCG_CONTACT_FULL;
static const cfun LOAD_ROW[2] = TCG_LOAD_ROW;
static const cfun CONTACT_LIN[2] = TCG_CONTACT_LIN;
static const cfun REPORT[2] = TCG_REPORT;
#if TCG_SZ_ARG_MAX > MAX_ARG || TCG_SZ_RES_MAX > MAX_ARG
#error "a generated Function needs more arguments than MAX_ARG"
#endif

/* work = [slice cache | the generated Functions' work]; the cache holds the table at the last
 * speed, tagged by that speed, the table's domain and 8 of its coefficients (the slice depends
 * on the table alone, and two tables do not share those bit for bit) */
#define CACHE_TAG TC_WORK_CACHE_TAG
#define CACHE_SIZE TC_WORK_CACHE

long long tc_work_size(void) {
  long long m = 0;
  for (int k = 0; k < TCG_N_FUNCTIONS; ++k) {   /* each Function's own query, against its registry entry */
    casadi_int na, nr, niw, nw;
    REGISTRY[k].work(&na, &nr, &niw, &nw);
    if (na != REGISTRY[k].sz_arg || nr != REGISTRY[k].sz_res || niw > 0) return -1;   /* no integer work passed */
    if (nw > m) m = nw;
  }
  return m + CACHE_SIZE;
}

int tc__all_finite(const double *x, int n) {
  for (int i = 0; i < n; ++i)
    if (!isfinite(x[i])) return 0;
  return 1;
}

/* ------------------------------------------------------------------ prepared tires */
/* a variant code: the formulation (TC_CONSISTENT, TC_PAPER) and its readings, from the schema's
 * table (tc__formulation_of, tc_variant_choice, tc_variant_params in tc_ring.c) */
static int formulation_ok(int f) { return tc_end_condition(f) >= 0; }
#define BASE(f) tc__formulation_of(f)

/* the cheap checks of a prepared tire on every call (formulation code, table domain); the
 * full check (every value finite) is done once, when it is prepared */
int tc__prepared_ok(const double *prep) {
  if (!prep) return 0;
  const double f = prep[TC_PREP_FORMULATION];
  const double *d = prep + TC_PREP_TABLE;
  return f >= 0.0 && f < TC_N_VARIANT_CODES && f == (int)f && formulation_ok((int)f) && d[TC_TD_theta_min] > 0.0 &&
         d[TC_TD_theta_max] > d[TC_TD_theta_min] && d[TC_TD_speed_max] > 0.0;
}

static int prepared_valid(const double *prep) {
  return tc__prepared_ok(prep) && tc__all_finite(prep + TC_PREP_TIRE, TC_N_TIRE) &&
         tc__all_finite(prep + TC_PREP_TABLE, TC_N_TABLE);
}

/* p = [tire, op, readings] (the readings' values of the variant code, layout READING) */
void tc__params(const double *tire, const double *op, int form, double *p) {
  memcpy(p, tire, sizeof(double) * TC_N_TIRE);
  memcpy(p + TC_N_TIRE, op, sizeof(double) * TC_N_OP);
  tc_variant_params(form, p + TC_P_READING(0));
}

int tc__op_ok(const double *op) {
  return op && tc__all_finite(op, TC_N_OP) && op[TC_OP_load] > 0.0 && op[TC_OP_speed] >= 0.0 &&
         fabs(op[TC_OP_camber]) <= TC_CAMBER_MAX;
}

int tc_tire_derived(const double *tire, const int *override, double *tire_out, double *work) {
  if (!tire || !tire_out || !work || !tc__all_finite(tire, TC_N_TIRE)) return TC_BAD_INPUT;
  double mask[TC_N_DERIVED], out[TC_N_TIRE];
  for (int k = 0; k < TC_N_DERIVED; ++k) mask[k] = override && override[k] ? 1.0 : 0.0;
  const double *in[2] = {tire, mask};
  double *res[1] = {out};
  if (tc__call(tcg_tire_derived, in, 2, res, 1, work) || !tc__all_finite(out, TC_N_TIRE)) return TC_BAD_INPUT;
  memcpy(tire_out, out, sizeof out);
  return TC_CONVERGED;
}

int tc_prepare_from_table(int formulation, const double *tire, const double *table, double *prepared) {
  if (!formulation_ok(formulation) || !tire || !table || !prepared ||
      tc_check_tire(tire, TC_TIRE_CHECK_PHYSICAL, NULL, NULL) != TC_TIRE_RULE_ok)
    return TC_BAD_INPUT;
  prepared[TC_PREP_FORMULATION] = formulation;
  memcpy(prepared + TC_PREP_TIRE, tire, sizeof(double) * TC_N_TIRE);
  memcpy(prepared + TC_PREP_TABLE, table, sizeof(double) * TC_N_TABLE);
  return prepared_valid(prepared) ? TC_CONVERGED : TC_BAD_INPUT;
}

/* the junction of the ring and the contact belt (its RING_JUNCTION columns) is the consistent
 * formulation's: the paper's keeps (12), (13) at (0, 0) */
static int has_junction(int formulation) { return tc__formulation_of(formulation) == TC_CONSISTENT; }

/* Richardson extrapolation over levels of n, 2n, 4n intervals (error c2 h^2 + c4 h^4 + ...): the
 * schema's weights (TC_RICHARDSON_*), summed from the finest level down, then divided (the same
 * operations as (64 q2 - 20 q1 + q0) / 45) */
static const double RICH_NUM[3][3] = TC_RICHARDSON_NUM;
static const double RICH_DEN[3] = TC_RICHARDSON_DEN;
static void richardson(int levels, const double q[3][TC_N_TABLE_Q], double *out, int n) {
  const double *w = RICH_NUM[levels - 1];
  for (int i = 0; i < n; ++i) {
    double acc = w[levels - 1] * q[levels - 1][i];
    for (int L = levels - 2; L >= 0; --L) acc += w[L] * q[L][i];
    out[i] = acc / RICH_DEN[levels - 1];
  }
}

/* the full ring at n, 2n, .. with one warm-started v per level: v[L] has (n 2^L + 3) entries */
typedef struct {
  int n, levels;
  double *v[3];
  void *ring;
} full_ws;

static size_t a16(size_t b) { return (b + 15) & ~(size_t)15; }

static size_t full_layout(int n, int levels, full_ws *f, char *base) {
  size_t off = 0;
  for (int L = 0; L < levels; ++L) {
    if (f) f->v[L] = (double *)(void *)(base + off);
    off = a16(off + sizeof(double) * (size_t)((n << L) + 3));
  }
  if (f) { f->ring = base + off; f->n = n; f->levels = levels; }
  long long rb = tc_ring_work_bytes(n << (levels - 1));
  return rb < 0 ? 0 : off + (size_t)rb;
}

/* work of the full-ring calls: the generated Functions' doubles, then full_ws */
static size_t full_offset(void) { return a16(sizeof(double) * (size_t)tc_work_size()); }

long long tc_full_work_bytes(int n, int levels) {
  if (n < 8 || n > 100000 || levels < 1 || levels > 3 || tc_work_size() < 0) return -1;
  return (long long)(full_offset() + full_layout(n, levels, NULL, NULL) + 16);
}

/* Q (TC_N_RING_Q) and dQ/dtheta0 (may be NULL) of the full ring, Richardson-extrapolated; with QJ
 * (may be NULL) the junction's tangents too (layout RING_JUNCTION: Q's tangents by the end
 * rotation, then by the end moment, at (0, 0): tc_ring_solve's dQe, in the same order) */
#if TC_N_RING_JUNCTION != 2 * TC_N_RING_Q || TC_RJ_zeta_mom != TC_N_RING_Q
#error "RING_JUNCTION is Q's tangents by the end rotation, then by the end moment"
#endif
static int ring_full_junction(int formulation, const double *tire, double theta0, double speed, full_ws *f,
                              double *Q, double *dQ, double *QJ) {
  double q[3][TC_N_TABLE_Q], dq[3][TC_N_TABLE_Q], qj[3][TC_N_TABLE_Q];
  for (int L = 0; L < f->levels; ++L) {
    int st = tc_ring_solve(formulation, tire, theta0, speed, f->n << L, NULL, f->v[L], q[L], dQ ? dq[L] : NULL,
                           QJ ? qj[L] : NULL, 0.0, NULL, NULL, f->ring);
    if (st) {
      /* a warm start that fails (e.g. after a large Newton step in theta0): retry cold */
      memset(f->v[L], 0, sizeof(double) * (size_t)((f->n << L) + 3));
      st = tc_ring_solve(formulation, tire, theta0, speed, f->n << L, NULL, f->v[L], q[L], dQ ? dq[L] : NULL,
                         QJ ? qj[L] : NULL, 0.0, NULL, NULL, f->ring);
      if (st) return st;
    }
  }
  richardson(f->levels, (const double(*)[TC_N_TABLE_Q])q, Q, TC_N_RING_Q);
  if (dQ) richardson(f->levels, (const double(*)[TC_N_TABLE_Q])dq, dQ, TC_N_RING_Q);
  if (QJ) richardson(f->levels, (const double(*)[TC_N_TABLE_Q])qj, QJ, TC_N_RING_JUNCTION);
  return 0;
}

static int ring_full(int formulation, const double *tire, double theta0, double speed, full_ws *f,
                     double *Q, double *dQ) {
  return ring_full_junction(formulation, tire, theta0, speed, f, Q, dQ, NULL);
}

int tc_ring_response_full(int formulation, const double *tire, double theta0, double speed, int n,
                          int levels, double *Q, double *dQ, void *work) {
  if (!formulation_ok(formulation) || !tire || !Q || !work || tc_full_work_bytes(n, levels) < 0 ||
      tc_check_tire(tire, TC_TIRE_CHECK_VALUE, NULL, NULL) != TC_TIRE_RULE_ok || !(theta0 > 0.0) ||
      !(speed >= 0.0) || !isfinite(speed))
    return TC_BAD_INPUT;
  full_ws f;
  full_layout(n, levels, &f, (char *)work + full_offset());
  for (int L = 0; L < levels; ++L) memset(f.v[L], 0, sizeof(double) * (size_t)((n << L) + 3));
  int st = ring_full(formulation, tire, theta0, speed, &f, Q, dQ);
  return st == 0 ? TC_CONVERGED : st == 2 ? TC_BAD_INPUT : TC_NOT_CONVERGED;
}

/* worker(args + t * size) for t = 0..n-1: t >= 1 on pthreads (any that cannot start runs here),
 * t = 0 on the calling thread; returns when all are done */
void tc__run_threads(void *(*worker)(void *), void *args, size_t size, int n) {
  pthread_t th[TC_THREADS_MAX];
  int started = 0;
  for (int t = 1; t < n; ++t) {
    if (pthread_create(&th[t], NULL, worker, (char *)args + (size_t)t * size) != 0) break;
    started = t;
  }
  worker(args);
  for (int t = started + 1; t < n; ++t) worker((char *)args + (size_t)t * size);
  for (int t = 1; t <= started; ++t) pthread_join(th[t], NULL);
}

/* ---- the table: Chebyshev nodes of the first kind in sqrt(theta0) and in s = 2 V^2/V_max^2 - 1
 * (the same maps as the evaluation, derive/functions.py ring_table_speed_rows, ring_table_theta_rows) */
typedef struct {
  int formulation, thread, n_threads, failed;
  const double *tire, *domain;
  double *values; /* [q][i][j] */
  char *work;
} build_t;

static double node(int k, int n) { return cos(M_PI * (k + 0.5) / n); }

static size_t prepare_thread_bytes(void) {
  return a16((size_t)tc_full_work_bytes(TC_TABLE_NODES, TC_TABLE_LEVELS));
}

int tc_table_domain(int variant, const double *tire, double *domain) {
  double vc_consistent = NAN;
  if (!tire || !domain || !formulation_ok(variant) ||
      tc_check_tire(tire, TC_TIRE_CHECK_PHYSICAL, NULL, &vc_consistent) != TC_TIRE_RULE_ok)
    return TC_BAD_INPUT;
  /* the shear end condition (22) with the printed (6) (the paper formulation) has a pole in theta0
   * below TC_THETA0_MIN_SHEAR (docs/model.md, "Readings", "Torsion in (6)") */
  const int shear = tc__formulation_of(variant) == TC_PAPER && tc_end_condition(variant) == TC_END_SHEAR;
  /* the consistent formulation's V_c is the rule's (one scan); the paper's its own */
  const double vc = tc__formulation_of(variant) == TC_CONSISTENT ? vc_consistent
                                                                : tc_critical_speed(tc__formulation_of(variant), tire);
  if (!(vc > 0.0) || !isfinite(vc)) return TC_BAD_INPUT;
  domain[TC_TD_theta_min] = shear ? TC_THETA0_MIN_SHEAR : TC_THETA0_MIN;
  domain[TC_TD_theta_max] = TC_THETA0_MAX;
  domain[TC_TD_speed_max] = TC_SPEED_MAX_FRACTION * vc;
  return TC_CONVERGED;
}

long long tc_prepare_work_bytes(int n_threads) {
  if (n_threads < 1 || n_threads > TC_THREADS_MAX) return -1;
  return (long long)(a16(sizeof(double) * TC_N_TABLE_Q * TC_N_TABLE_THETA * TC_N_TABLE_SPEED) +
                     (size_t)n_threads * prepare_thread_bytes() + 16);
}

static void *build_worker(void *arg) {
  build_t *B = (build_t *)arg;
  const double lo = sqrt(B->domain[TC_TD_theta_min]), hi = sqrt(B->domain[TC_TD_theta_max]);
  const double vmax = B->domain[TC_TD_speed_max];
  full_ws f;
  full_layout(TC_TABLE_NODES, TC_TABLE_LEVELS, &f, B->work + full_offset());
  for (int j = B->thread; j < TC_N_TABLE_SPEED; j += B->n_threads) {
    const double V = vmax * sqrt(0.5 * (1.0 + node(j, TC_N_TABLE_SPEED)));
    for (int L = 0; L < f.levels; ++L) memset(f.v[L], 0, sizeof(double) * (size_t)((f.n << L) + 3));
    /* theta0 from theta_max down: each node warm-starts from the previous one */
    for (int i = 0; i < TC_N_TABLE_THETA; ++i) {
      const double sq = 0.5 * (lo + hi) + 0.5 * (hi - lo) * node(i, TC_N_TABLE_THETA);
      const double th = sq * sq;
      double Q[TC_N_TABLE_Q];
      /* the junction is the consistent formulation's: the paper's keeps (12), (13) at (0, 0), and its
       * junction columns are 0 (tc_ring_junction refuses them) */
      const int junction = has_junction(B->formulation);
      for (int k = 0; k < TC_N_RING_JUNCTION; ++k) Q[TC_N_RING_Q + k] = 0.0;
      if (ring_full_junction(B->formulation, B->tire, th, V, &f, Q, NULL, junction ? Q + TC_N_RING_Q : NULL)) {
        B->failed = 1;
        return NULL;
      }
      for (int q = 0; q < TC_N_TABLE_Q; ++q)
        B->values[(q * TC_N_TABLE_THETA + i) * TC_N_TABLE_SPEED + j] = Q[q];
    }
  }
  return NULL;
}

/* The fit's own check: the table against the full ring at points between its nodes.  A
 * response that a Chebyshev series cannot follow (a pole in theta0, as the shear end condition
 * (22) has at small theta0) fails it.  Tolerance TC_TABLE_CHECK_TOL of each quantity's largest
 * node value: 100 x the fit's measured error (1e-7, tests/test_condensed.py).  0 when it fits. */
static int table_check(const double *prepared, char *thread_work) {
  const double *d = prepared + TC_PREP_TABLE;
  const double lo = sqrt(d[TC_TD_theta_min]), hi = sqrt(d[TC_TD_theta_max]);
  const int form = (int)prepared[TC_PREP_FORMULATION];
  double scale[TC_N_TABLE_Q] = {0};
  for (int q = 0; q < TC_N_TABLE_Q; ++q)
    for (int k = 0; k < TC_N_TABLE_THETA * TC_N_TABLE_SPEED; ++k) {
      const double c = fabs(d[TC_N_TABLE - TC_N_TABLE_COEF + q * TC_N_TABLE_THETA * TC_N_TABLE_SPEED + k]);
      if (c > scale[q]) scale[q] = c;
    }
  double *fw = (double *)(void *)thread_work;
  memset(fw, 0, sizeof(double) * (size_t)tc_work_size());
  full_ws f;
  full_layout(TC_TABLE_NODES, TC_TABLE_LEVELS, &f, thread_work + full_offset());
  static const double at[5][2] = {{0.03, 0.11}, {0.19, 0.67}, {0.41, 0.29}, {0.63, 0.93}, {0.87, 0.52}};
  for (int c = 0; c < 5; ++c) {
    const double sq = lo + (hi - lo) * at[c][0], th = sq * sq, V = d[TC_TD_speed_max] * at[c][1];
    double Qf[TC_N_TABLE_Q], Qt[TC_N_TABLE_Q];
    for (int L = 0; L < f.levels; ++L) memset(f.v[L], 0, sizeof(double) * (size_t)((f.n << L) + 3));
    const int junction = has_junction(form);
    if (ring_full_junction(form, prepared + TC_PREP_TIRE, th, V, &f, Qf, NULL, junction ? Qf + TC_N_RING_Q : NULL))
      return 1;
    if (tc_ring_response(prepared, th, V, Qt, NULL, fw) != TC_CONVERGED) return 1;
    if (junction && tc_ring_junction(prepared, th, V, Qt + TC_N_RING_Q, fw) != TC_CONVERGED) return 1;
    for (int q = 0; q < (junction ? TC_N_TABLE_Q : TC_N_RING_Q); ++q)
      if (!(fabs(Qt[q] - Qf[q]) <= (q < TC_N_RING_Q ? TC_TABLE_CHECK_TOL : TC_TABLE_CHECK_TOL_JUNCTION) * scale[q]))
        return 1;
  }
  return 0;
}

int tc_prepare(int formulation, const double *tire, const double *domain, int n_threads,
               double *prepared, void *work) {
  if (!formulation_ok(formulation) || !tire || !domain || !prepared || !work || n_threads < 1 ||
      n_threads > TC_THREADS_MAX || !tc__all_finite(tire, TC_N_TIRE) || !tc__all_finite(domain, TC_N_TABLE_DOMAIN) ||
      !(domain[TC_TD_theta_min] > 0.0) || !(domain[TC_TD_theta_max] > domain[TC_TD_theta_min]) ||
      !(domain[TC_TD_theta_max] <= 1.0) || !(domain[TC_TD_speed_max] > 0.0) ||
      tc_check_tire(tire, TC_TIRE_CHECK_PHYSICAL, NULL, NULL) != TC_TIRE_RULE_ok)
    return TC_BAD_INPUT;
  char *base = (char *)work;
  double *vals = (double *)(void *)base;
  base += a16(sizeof(double) * TC_N_TABLE_Q * TC_N_TABLE_THETA * TC_N_TABLE_SPEED);
  build_t B[64];
  for (int t = 0; t < n_threads; ++t)
    B[t] = (build_t){formulation, t, n_threads, 0, tire, domain, vals, base + (size_t)t * prepare_thread_bytes()};
  tc__run_threads(build_worker, B, sizeof B[0], n_threads);
  for (int t = 0; t < n_threads; ++t)
    if (B[t].failed) return TC_NOT_CONVERGED;
  /* coefficients by the discrete cosine transform of the node values */
  prepared[TC_PREP_FORMULATION] = formulation;
  memcpy(prepared + TC_PREP_TIRE, tire, sizeof(double) * TC_N_TIRE);
  double *table = prepared + TC_PREP_TABLE;
  memcpy(table, domain, sizeof(double) * TC_N_TABLE_DOMAIN);
  const int NT = TC_N_TABLE_THETA, NV = TC_N_TABLE_SPEED;
  for (int q = 0; q < TC_N_TABLE_Q; ++q)
    for (int k = 0; k < NT; ++k)
      for (int l = 0; l < NV; ++l) {
        double s = 0.0;
        for (int i = 0; i < NT; ++i) {
          double si = 0.0;
          for (int j = 0; j < NV; ++j)
            si += vals[(q * NT + i) * NV + j] * cos(M_PI * l * (j + 0.5) / NV);
          s += si * cos(M_PI * k * (i + 0.5) / NT);
        }
        s *= (2.0 / NT) * (2.0 / NV);
        if (k == 0) s *= 0.5;
        if (l == 0) s *= 0.5;
        /* the junction tangents' tails are their solve's noise (layout TABLE_JUNCTION_*) */
        if (q >= TC_N_RING_Q && (k >= TC_TABLE_JUNCTION_THETA || l >= TC_TABLE_JUNCTION_SPEED)) s = 0.0;
        table[TC_TABLE_COEF(q, k, l)] = s;
      }
  if (!prepared_valid(prepared)) return TC_BAD_INPUT;
  return table_check(prepared, B[0].work) ? TC_NOT_CONVERGED : TC_CONVERGED;
}

/* the table at one speed (the contraction in V): cached in work for the next call at the
 * same speed with the same prepared tire, as in a load sweep */
int tc__table_slice(const double *prepared, double speed, double *slice, double *work) {
  const double *d = prepared + TC_PREP_TABLE;
  double tag[CACHE_TAG];
  tag[0] = speed;
  for (int k = 0; k < TC_N_TABLE_DOMAIN; ++k) tag[1 + k] = d[k];
  for (int k = 0; k < CACHE_TAG - 1 - TC_N_TABLE_DOMAIN; ++k)
    tag[1 + TC_N_TABLE_DOMAIN + k] = d[TC_N_TABLE_DOMAIN + (k * 577) % TC_N_TABLE_COEF];
  if (memcmp(tag, work, sizeof(tag)) == 0) {
    memcpy(slice, work + CACHE_TAG, sizeof(double) * TC_N_TABLE_SLICE);
    return 0;
  }
  const double *in[2] = {&speed, d};
  double *out[1] = {slice};
  if (tc__call(tcg_ring_table_speed, in, 2, out, 1, work)) return 1;
  memcpy(work, tag, sizeof(tag));
  memcpy(work + CACHE_TAG, slice, sizeof(double) * TC_N_TABLE_SLICE);
  return 0;
}

int tc__slice_response(const double *slice, double theta0, double *Q, double *dQ, double *work) {
  double dq[TC_N_RING_Q];
  const double *in[2] = {&theta0, slice};
  double *out[2] = {Q, dQ ? dQ : dq};
  return tc__call(tcg_ring_table_theta, in, 2, out, 2, work);
}

int tc_ring_junction(const double *prepared, double theta0, double speed, double *QJ, double *work) {
  if (!tc__prepared_ok(prepared) || !QJ || !work || !isfinite(theta0) || !isfinite(speed)) return TC_BAD_INPUT;
  if (!has_junction((int)prepared[TC_PREP_FORMULATION])) return TC_BAD_INPUT;
  double slice[TC_N_TABLE_SLICE];
  if (tc__table_slice(prepared, speed, slice, work)) return TC_BAD_INPUT;
  const double *in[2] = {&theta0, slice};
  double *out[1] = {QJ};
  return tc__call(tcg_ring_table_junction, in, 2, out, 1, work) ? TC_BAD_INPUT : TC_CONVERGED;
}

int tc_ring_response(const double *prepared, double theta0, double speed, double *Q, double *dQ,
                     double *work) {
  if (!tc__prepared_ok(prepared) || !Q || !work || !isfinite(theta0) || !isfinite(speed)) return TC_BAD_INPUT;
  double slice[TC_N_TABLE_SLICE];
  if (tc__table_slice(prepared, speed, slice, work)) return TC_BAD_INPUT;
  return tc__slice_response(slice, theta0, Q, dQ, work) ? TC_BAD_INPUT : TC_CONVERGED;
}

/* ------------------------------------------------------------------ Newton on z */
/* J[:, theta0] += dR/dQ dQ/dtheta0 (column-major): the ring's chain through theta0 */
static void chain_theta0(double *J, const double *JQ, const double *dQ) {
  for (int i = 0; i < TC_N_Z; ++i)
    for (int q = 0; q < TC_N_RING_Q; ++q) J[TC_Z_theta0 * TC_N_Z + i] += JQ[q * TC_N_Z + i] * dQ[q];
}

/* the nine rows and their 9 x 9 Jacobian with Q from the table slice */
static int rows_jacobian_table(int form, const double *z, const double *p, const double *slice, double *R,
                               double *J, double *work) {
  double Q[TC_N_RING_Q], dQ[TC_N_RING_Q], JQ[TC_N_Z * TC_N_RING_Q];
  if (tc__slice_response(slice, z[TC_Z_theta0], Q, dQ, work)) return 1;
  const double *in[3] = {z, p, Q};
  double *out[3] = {R, J, JQ};
  if (tc__call(CONTACT_FULL[BASE(form)], in, 3, out, 3, work)) return 1;
  chain_theta0(J, JQ, dQ);
  return 0;
}

int tc_initial_guess(const double *prepared, const double *op, double *z, double *work) {
  if (!tc__prepared_ok(prepared) || !tc__op_ok(op) || !z || !work) return TC_BAD_INPUT;
  double p[TC_N_PARAMS];
  tc__params(prepared + TC_PREP_TIRE, op, (int)prepared[TC_PREP_FORMULATION], p);
  const double *in[1] = {p};
  double *out[1] = {z};
  return tc__call(tcg_initial_guess, in, 1, out, 1, work) || !tc__all_finite(z, TC_N_Z) ? TC_BAD_INPUT
                                                                                : TC_CONVERGED;
}

/* one Newton direction dz = -J^-1 R (J column-major 9 x 9); 0 ok, 1 singular */
static int newton_step(const double *R, const double *Jcm, double *z) {
  double A[TC_N_Z * TC_N_Z], b[TC_N_Z];
  int perm[TC_N_Z];
  for (int i = 0; i < TC_N_Z; ++i) {
    b[i] = -R[i];
    for (int j = 0; j < TC_N_Z; ++j) A[i * TC_N_Z + j] = Jcm[j * TC_N_Z + i];
  }
  if (tc_dense_solve(TC_N_Z, A, b, perm)) return 1;
  for (int i = 0; i < TC_N_Z; ++i) {
    if (!isfinite(b[i])) return 1;
    z[i] += b[i];
  }
  return 0;
}

static double inf_norm(const double *x, int n) {
  double m = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!(fabs(x[i]) <= m)) m = fabs(x[i]); /* NaN propagates */
  }
  return m;
}

/* the range checks of a converged point: theta0 in the table, and the short side at least
 * TC_SIDE_RATIO_MIN of the long side (below, the pressure is ill-conditioned in the load:
 * docs/model.md, "Envelope") */
int tc_sides_ok(double ybar1, double ybar2) {
  const double ys = ybar1 < ybar2 ? ybar1 : ybar2, yl = ybar1 < ybar2 ? ybar2 : ybar1;
  return ys > 0.0 && ys >= TC_SIDE_RATIO_MIN * yl;
}

int tc__in_range(const double *report, double lo, double hi) {
  const double th = report[TC_REPORT_theta0];
  return th >= lo && th <= hi && tc_sides_ok(report[TC_REPORT_ybar1], report[TC_REPORT_ybar2]);
}

/* The structure of the rows: (57) (the load carried by inflation, the free belt and the
 * sidewall springs) depends on theta0 alone, and at fixed theta0 the other eight rows are
 * linear in the other eight unknowns.  So theta0 first, by a scalar Newton on (57), then one
 * linear solve for the rest: the coupled root in one evaluation of the nine rows' Jacobian.
 * Returns 0 when it got there (the caller still checks all nine rows), 1 to fall back to
 * Newton on all nine.  Counts its evaluations of the Jacobian into *k. */
#if TC_Z_theta0 != TC_N_Z - 1
#error "theta0_first takes theta0 as the last unknown"
#endif
int tc__theta0_from_load(int form, const double *p, const double *slice, double *theta0, double tol,
                         double *work) {
  double th = *theta0, g = INFINITY, dg = 0.0;
  for (int it = 0;; ++it) {
    const double *in[3] = {&th, p, slice};
    double *out[2] = {&g, &dg};
    if (tc__call(LOAD_ROW[BASE(form)], in, 3, out, 2, work) || !isfinite(g) || !isfinite(dg)) return 1;
    if (fabs(g) <= 0.01 * tol) break;
    if (it >= 30 || !(dg > 0.0)) return 1; /* the load grows with theta0 on the physical branch */
    double step = -g / dg;
    if (step > 0.1) step = 0.1;            /* keep the iterates near the table's domain */
    if (step < -0.5 * th) step = -0.5 * th;
    th += step;
    /* from |g| <= 1e-6 the next residual is ~g^2: take the step without evaluating (57) again
     * (the caller's check of the rows includes it) */
    if (fabs(g) <= 1e-6 && fabs(step) < 1e-3) break;
  }
  *theta0 = th;
  return 0;
}

static int theta0_first(int form, const double *p, const double *slice, double *z, double tol, int *k,
                        double *work) {
  double th = z[TC_Z_theta0];
  if (tc__theta0_from_load(form, p, slice, &th, tol, work)) return 1;
  z[TC_Z_theta0] = th;
  /* the other eight unknowns: one Newton step on the rows other than (57), theta0 held */
  double R[TC_N_Z], J[TC_N_Z * (TC_N_Z - 1)], A[(TC_N_Z - 1) * (TC_N_Z - 1)], b[TC_N_Z - 1];
  int perm[TC_N_Z - 1];
  const double *in[3] = {z, p, slice};
  double *out[2] = {R, J};
  if (tc__call(CONTACT_LIN[BASE(form)], in, 3, out, 2, work)) return 1;
  ++*k;
  for (int i = 0, ii = 0; i < TC_N_Z; ++i) {
    if (i == TC_ROW_e57) continue;
    b[ii] = -R[i];
    for (int j = 0; j < TC_N_Z - 1; ++j) A[ii * (TC_N_Z - 1) + j] = J[j * TC_N_Z + i]; /* J column-major */
    ++ii;
  }
  if (tc_dense_solve(TC_N_Z - 1, A, b, perm)) return 1;
  for (int j = 0; j < TC_N_Z - 1; ++j) {
    if (!isfinite(b[j])) return 1;
    z[j] += b[j];
  }
  return 0;
}

/* The envelope's theta0 range at p's camber (docs/model.md, "Envelope"): th[0] = max(theta_min,
 * the short side's bound short_side_theta0 (53)), th[1] = theta_max.  0 when it got them. */
static int theta_bounds(const double *p, const double *table, double *th, double *work) {
  double ratio = TC_SIDE_RATIO_MIN, th_side = NAN;
  const double *in[2] = {p, &ratio};
  double *out[1] = {&th_side};
  if (tc__call(tcg_short_side_theta0, in, 2, out, 1, work) || !isfinite(th_side)) return 1;
  th[0] = th_side > table[TC_TD_theta_min] ? th_side : table[TC_TD_theta_min];
  th[1] = table[TC_TD_theta_max];
  return 0;
}

/* The load the patch carries at theta0 by (57): e57 = (W_up(theta0) - W) / W, so W_up = W (1 +
 * e57) for the p of any load W > 0.  0 when it got it. */
static int upward_load(int form, const double *p, const double *slice, double theta0, double *W, double *work) {
  double g = NAN, dg = NAN;
  const double *in[3] = {&theta0, p, slice};
  double *out[2] = {&g, &dg};
  if (tc__call(LOAD_ROW[BASE(form)], in, 3, out, 2, work) || !isfinite(g)) return 1;
  *W = p[TC_N_TIRE + TC_OP_load] * (1.0 + g);
  return 0;
}

int tc__upward_load(const double *prepared, const double *p, double speed, double theta0, double *W, double *work) {
  double slice[TC_N_TABLE_SLICE], p1[TC_N_PARAMS];
  memcpy(p1, p, sizeof p1);
  p1[TC_N_TIRE + TC_OP_load] = 1.0;     /* as tc__load_bounds: (57)'s upward load does not depend on it */
  return tc__table_slice(prepared, speed, slice, work) ||
         upward_load((int)prepared[TC_PREP_FORMULATION], p1, slice, theta0, W, work);
}

/* The envelope's load range at (camber, speed): the loads at its theta0 range's ends. */
int tc__load_bounds(int form, const double *p, const double *slice, const double *table, double *range,
                       double *work) {
  /* with a load of 1 N: (57)'s upward load does not depend on it, and W (1 + g) would lose it
   * to round-off at a huge operating load (1e300 N: g = -1 exactly) */
  double p1[TC_N_PARAMS], th[2];
  memcpy(p1, p, sizeof p1);
  p1[TC_N_TIRE + TC_OP_load] = 1.0;
  if (theta_bounds(p1, table, th, work)) return 1;
  for (int k = 0; k < 2; ++k)
    if (upward_load(form, p1, slice, th[k], &range[k], work)) return 1;
  return !(range[0] < range[1]);
}

/* The common start of tc_load_range and tc_load_at_deflection: op's camber and speed checked, and
 * p with a load of 1 N (neither uses op's load). */
static int envelope_start(const double *prepared, const double *op, double *p) {
  if (!tc__prepared_ok(prepared) || !op || !isfinite(op[TC_OP_camber]) || !isfinite(op[TC_OP_speed]) ||
      op[TC_OP_speed] < 0.0)
    return TC_BAD_INPUT;
  const double *table = prepared + TC_PREP_TABLE;
  if (op[TC_OP_speed] > table[TC_TD_speed_max] || fabs(op[TC_OP_camber]) > TC_CAMBER_MAX) return TC_OUT_OF_RANGE;
  const double o[TC_N_OP] = {1.0, op[TC_OP_camber], op[TC_OP_speed]};
  tc__params(prepared + TC_PREP_TIRE, o, (int)prepared[TC_PREP_FORMULATION], p);
  return TC_CONVERGED;
}

int tc_load_range(const double *prepared, const double *op, double *range, double *work) {
  if (!range || !work) return TC_BAD_INPUT;
  double p[TC_N_PARAMS], slice[TC_N_TABLE_SLICE];
  const int st = envelope_start(prepared, op, p);
  if (st != TC_CONVERGED) return st;
  if (tc__table_slice(prepared, op[TC_OP_speed], slice, work) ||
      tc__load_bounds((int)prepared[TC_PREP_FORMULATION], p, slice, prepared + TC_PREP_TABLE, range, work))
    return TC_NOT_CONVERGED;
  return TC_CONVERGED;
}

/* The load at a given deflection (28): delta depends on theta0 alone (the patch's longer side and
 * the ring's zeta), and grows with it; so theta0 by a safeguarded Newton on delta(theta0) =
 * deflection inside the envelope's theta0 range (theta_bounds), then the load from (57). */
int tc_load_at_deflection(const double *prepared, const double *op, double deflection, double *load,
                          double *theta0, double *work) {
  if (!load || !work || !isfinite(deflection) || !(deflection > 0.0)) return TC_BAD_INPUT;
  double p[TC_N_PARAMS], slice[TC_N_TABLE_SLICE], th2[2];
  const int st = envelope_start(prepared, op, p);
  if (st != TC_CONVERGED) return st;
  if (tc__table_slice(prepared, op[TC_OP_speed], slice, work)) return TC_BAD_INPUT;
  if (theta_bounds(p, prepared + TC_PREP_TABLE, th2, work)) return TC_NOT_CONVERGED;
  double lo = th2[0], hi = th2[1], d = NAN, dd = NAN, th = NAN;
#define DEFLECTION_AT(t)                                          \
  do {                                                            \
    const double *in_[3] = {&(t), p, slice};                      \
    double *out_[2] = {&d, &dd};                                  \
    if (tc__call(tcg_deflection_row, in_, 3, out_, 2, work) || !isfinite(d)) return TC_NOT_CONVERGED; \
  } while (0)
  DEFLECTION_AT(lo);
  const double d_lo = d;
  DEFLECTION_AT(hi);
  const double d_hi = d;
  if (!(d_lo < d_hi)) return TC_NOT_CONVERGED;           /* delta grows with theta0 in the envelope */
  if (deflection < d_lo || deflection > d_hi) return TC_OUT_OF_RANGE;
  th = lo + (hi - lo) * (deflection - d_lo) / (d_hi - d_lo);   /* a secant start */
  int ok = 0;
  for (int it = 0; it < 60; ++it) {
    DEFLECTION_AT(th);
    const double r = d - deflection;
    if (fabs(r) <= 1e-13 * deflection) { ok = 1; break; }
    if (r > 0.0) hi = th; else lo = th;
    double next = dd > 0.0 ? th - r / dd : NAN;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  /* Newton outside the bracket: bisect */
    if (fabs(next - th) <= 1e-15 * th) { th = next; ok = 1; break; }
    th = next;
  }
#undef DEFLECTION_AT
  if (!ok || upward_load((int)prepared[TC_PREP_FORMULATION], p, slice, th, load, work)) return TC_NOT_CONVERGED;
  if (theta0) *theta0 = th;
  return TC_CONVERGED;
}

/* ---- the fallbacks of a solve, once for every entry (TC_CONTINUE; docs/model.md, "Solve
 * strategy"): a warm start that fails (no convergence, or a root outside the envelope: a spurious
 * root of the extrapolated table) retries cold; a cold start that does not converge is continued in
 * camber from the symmetric solution, in TC_CONTINUATION_STEPS steps, then in load from
 * max(TC_LOAD_START_FRACTION W, TC_LOAD_START_MARGIN x the envelope's smallest load) (the load
 * path needs the table's envelope: range NULL skips it).  inner(ctx, op, z, warm, stats, report)
 * is one Newton solve. */
typedef int (*inner_solve)(void *ctx, const double *op, double *z, int warm, tc_stats *stats, double *report);

static int along(inner_solve inner, void *ctx, const double *op, double *z, int flags, tc_stats *stats,
                 double *report, const double *prepared, double *work) {
  tc_stats st = {0, INFINITY};
  int total = 0, s = inner(ctx, op, z, flags, &st, report);
  total += st.iterations;
  if ((flags & TC_WARM) && s != TC_CONVERGED && s != TC_BAD_INPUT) {     /* retry cold */
    s = inner(ctx, op, z, flags & ~TC_WARM, &st, report);
    total += st.iterations;
  }
  double paths[2][2] = {{op[TC_OP_load], 0.0}, {NAN, op[TC_OP_camber]}};   /* (start load, start camber) */
  for (int path = 0; path < 2 && s == TC_NOT_CONVERGED; ++path) {
    if (path == 0 && op[TC_OP_camber] == 0.0) continue;    /* no camber to continue in */
    double range[2];
    if (path == 1 && prepared && tc_load_range(prepared, op, range, work) == TC_CONVERGED) {
      const double w_lo = fmax(TC_LOAD_START_FRACTION * op[TC_OP_load], TC_LOAD_START_MARGIN * range[0]);
      if (w_lo < op[TC_OP_load]) paths[1][0] = w_lo;
    }
    if (!isfinite(paths[path][0])) continue;
    for (int k = 0; k <= TC_CONTINUATION_STEPS; ++k) {
      const double f = (double)k / TC_CONTINUATION_STEPS;
      const double opk[TC_N_OP] = {paths[path][0] + f * (op[TC_OP_load] - paths[path][0]),
                                   paths[path][1] + f * (op[TC_OP_camber] - paths[path][1]), op[TC_OP_speed]};
      s = inner(ctx, opk, z, (flags & ~TC_WARM) | (k ? TC_WARM : 0), &st, report);
      total += st.iterations;
      if (s != TC_CONVERGED && s != TC_OUT_OF_RANGE) break;
    }
  }
  if (stats) { stats->iterations = total; stats->residual_norm = st.residual_norm; }
  return s;
}

typedef struct {
  const double *prepared;
  double tol;
  int max_iter;
  double *work;
} table_ctx;

static int solve_table(const double *prepared, const double *op, double *z, int warm, double tol, int max_iter,
                       tc_stats *stats, double *report, double *work);

static int table_inner(void *ctx, const double *op, double *z, int warm, tc_stats *stats, double *report) {
  const table_ctx *c = (const table_ctx *)ctx;
  return solve_table(c->prepared, op, z, warm, c->tol, c->max_iter, stats, report, c->work);
}

int tc_solve(const double *prepared, const double *op, double *z, int warm, double tol, int max_iter,
             tc_stats *stats, double *report, double *work) {
  if (!(warm & TC_CONTINUE)) return solve_table(prepared, op, z, warm, tol, max_iter, stats, report, work);
  if (stats) { stats->iterations = 0; stats->residual_norm = INFINITY; }
  if (!tc__prepared_ok(prepared) || !tc__op_ok(op) || !z || !work || !(tol > 0.0) || max_iter < 0)
    return TC_BAD_INPUT;
  table_ctx c = {prepared, tol, max_iter, work};
  return along(table_inner, &c, op, z, warm, stats, report, prepared, work);
}

static int solve_table(const double *prepared, const double *op, double *z, int warm, double tol, int max_iter,
                       tc_stats *stats, double *report, double *work) {
  if (stats) { stats->iterations = 0; stats->residual_norm = INFINITY; }
  if (!tc__prepared_ok(prepared) || !tc__op_ok(op) || !z || !work || !(tol > 0.0) || max_iter < 0)
    return TC_BAD_INPUT;
  const double *table = prepared + TC_PREP_TABLE;
  if (op[TC_OP_speed] > table[TC_TD_speed_max]) return TC_OUT_OF_RANGE;
  const int form = (int)prepared[TC_PREP_FORMULATION];
  double p[TC_N_PARAMS], R[TC_N_Z], J[TC_N_Z * TC_N_Z], slice[TC_N_TABLE_SLICE];
  tc__params(prepared + TC_PREP_TIRE, op, (int)prepared[TC_PREP_FORMULATION], p);
  const int structured = !(warm & TC_NEWTON_ON_NINE);
  if (!(warm & TC_WARM) && tc_initial_guess(prepared, op, z, work)) return TC_BAD_INPUT;
  if (!tc__all_finite(z, TC_N_Z) || !(z[TC_Z_theta0] > 0.0)) return TC_BAD_INPUT;   /* theta0 > 0: a patch */
  if (tc__table_slice(prepared, op[TC_OP_speed], slice, work)) return TC_BAD_INPUT;
  int k = 0, status = TC_NOT_CONVERGED;
  double rn = INFINITY, rn_prev = INFINITY;
  double z0[TC_N_Z];
  memcpy(z0, z, sizeof z0);
  if (structured && theta0_first(form, p, slice, z, tol, &k, work) == 0)
    rn_prev = 0.0;                       /* expect the tolerance: check the rows alone first */
  else
    memcpy(z, z0, sizeof z0);            /* back to the start; Newton on all nine */
  for (;;) {
    /* after a step from a residual below sqrt(tol), quadratic convergence predicts the tolerance:
     * check the rows alone first (the full contact Function with NULL Jacobians: the rows' cost), the
     * Jacobian only if they are not there */
    int have_j = 0;
    if (rn_prev * rn_prev <= tol) {
      double Q[TC_N_RING_Q];
      const double *in[3] = {z, p, Q};
      double *out[3] = {R, NULL, NULL};
      if (tc__slice_response(slice, z[TC_Z_theta0], Q, NULL, work) ||
          tc__call(CONTACT_FULL[BASE(form)], in, 3, out, 3, work))
        break;
    } else {
      if (rows_jacobian_table(form, z, p, slice, R, J, work)) break;
      have_j = 1;
    }
    rn = inf_norm(R, TC_N_Z);
    if (!isfinite(rn)) break;
    if (rn <= tol) { status = TC_CONVERGED; break; }
    if (k >= max_iter) break;
    if (!have_j && rows_jacobian_table(form, z, p, slice, R, J, work)) break;
    if (newton_step(R, J, z)) break;
    rn_prev = rn;
    ++k;
  }
  if (stats) { stats->iterations = k; stats->residual_norm = rn; }
  if (status != TC_CONVERGED) {
    /* no root found: is the load outside the envelope's range?  Then there is none inside it */
    double range[2];
    if (tc__load_bounds(form, p, slice, table, range, work) == 0 &&
        (op[TC_OP_load] < range[0] || op[TC_OP_load] > range[1])) {
      if (report)
        for (int i = 0; i < TC_N_REPORT; ++i) report[i] = NAN;
      return TC_OUT_OF_RANGE;
    }
    return status;
  }
  double own[TC_N_REPORT], Q[TC_N_RING_Q];
  double *rep = report ? report : own;
  if (tc__slice_response(slice, z[TC_Z_theta0], Q, NULL, work) ||
      tc_report_q(form, prepared + TC_PREP_TIRE, op, z, Q, rep, work))
    return TC_NOT_CONVERGED;
  return tc__in_range(rep, table[TC_TD_theta_min], table[TC_TD_theta_max]) ? TC_CONVERGED : TC_OUT_OF_RANGE;
}

int tc_report_q(int formulation, const double *tire, const double *op, const double *z, const double *Q,
                double *report, double *work) {
  if (!formulation_ok(formulation) || !tire || !op || !z || !Q || !report || !work) return TC_BAD_INPUT;
  double p[TC_N_PARAMS];
  tc__params(tire, op, formulation, p);
  const double *in[3] = {z, p, Q};
  double *out[1] = {report};
  return tc__call(REPORT[BASE(formulation)], in, 3, out, 1, work) ? TC_BAD_INPUT : TC_CONVERGED;
}

int tc_report(const double *prepared, const double *op, const double *z, double *report, double *work) {
  if (!tc__prepared_ok(prepared) || !tc__op_ok(op) || !z || !report || !work || !tc__all_finite(z, TC_N_Z))
    return TC_BAD_INPUT;
  double Q[TC_N_RING_Q];
  const double *table = prepared + TC_PREP_TABLE;
  const double th = z[TC_Z_theta0];
  if (!(th >= table[TC_TD_theta_min] && th <= table[TC_TD_theta_max]) || op[TC_OP_speed] > table[TC_TD_speed_max]) {
    for (int k = 0; k < TC_N_REPORT; ++k) report[k] = NAN;   /* the table is not evaluated beyond its domain */
    return TC_OUT_OF_RANGE;
  }
  if (tc_ring_response(prepared, th, op[TC_OP_speed], Q, NULL, work)) return TC_BAD_INPUT;
  return tc_report_q((int)prepared[TC_PREP_FORMULATION], prepared + TC_PREP_TIRE, op, z, Q, report, work);
}

int tc_pressure(const double *prepared, const double *op, const double *z, int n, const double *x,
                const double *y, double *q, int *inside, double *work) {
  if (!tc__prepared_ok(prepared) || !tc__op_ok(op) || !z || n < 0 || (n > 0 && (!x || !y || !q)) || !work ||
      !tc__all_finite(z, TC_N_Z))
    return TC_BAD_INPUT;
  for (int i = 0; i < n; ++i)   /* every point checked before q is written */
    if (!isfinite(x[i]) || !isfinite(y[i])) return TC_BAD_INPUT;
  double p[TC_N_PARAMS];
  tc__params(prepared + TC_PREP_TIRE, op, (int)prepared[TC_PREP_FORMULATION], p);
  for (int i = 0; i < n; ++i) {
    double qi = 0.0, in_i = 0.0;
    const double *in[4] = {z, p, &x[i], &y[i]};
    double *out[2] = {&qi, &in_i};
    if (tc__call(tcg_pressure, in, 4, out, 2, work)) return TC_BAD_INPUT;
    q[i] = in_i != 0.0 ? qi : 0.0;
    if (inside) inside[i] = in_i != 0.0;
  }
  return TC_CONVERGED;
}

/* a generated Function f(z, p) -> out[n] of a solution z at op: the checks, p, the call */
static int of_solution(cfun f, const double *prepared, const double *op, const double *z, double *out, int n,
                       double *work) {
  if (!tc__prepared_ok(prepared) || !tc__op_ok(op) || !z || !out || !work || !tc__all_finite(z, TC_N_Z)) return TC_BAD_INPUT;
  double p[TC_N_PARAMS];
  tc__params(prepared + TC_PREP_TIRE, op, (int)prepared[TC_PREP_FORMULATION], p);
  const double *in[2] = {z, p};
  double *res[1] = {out};
  return tc__call(f, in, 2, res, 1, work) || !tc__all_finite(out, n) ? TC_BAD_INPUT : TC_CONVERGED;
}

int tc_clipped_load_fraction(const double *prepared, const double *op, const double *z, double *fraction,
                             double *work) {
  return of_solution(tcg_pressure_fractions, prepared, op, z, fraction, 1, work);
}

int tc_pressure_moments(const double *prepared, const double *op, const double *z, double *moments,
                        double *work) {
  return of_solution(tcg_pressure_moments, prepared, op, z, moments, 3, work);
}

int tc_solve_point(const double *prepared, const double *op, double *z, int flags, double tol, int max_iter,
                   tc_stats *stats, double *point, double *work) {
  if (!point) return TC_BAD_INPUT;
  for (int i = 0; i < TC_N_POINT; ++i) point[i] = NAN;
  const int st = tc_solve(prepared, op, z, flags, tol, max_iter, stats, point, work);
  if (st != TC_CONVERGED) return st;
  if (tc_pressure_moments(prepared, op, z, point + TC_POINT_W_q, work) != TC_CONVERGED) return TC_NOT_CONVERGED;
  /* where the pressure's lower bound is positive the clipped map is q itself: its load is the
   * closed-form moment (the 24 x 24 rule is exact there too, to round-off); else the rule */
  double bound[2];
  if (of_solution(tcg_pressure_lower_bound, prepared, op, z, bound, 2, work) == TC_CONVERGED &&
      bound[0] > 1e-9 * bound[1]) {     /* (1e-9: far above the bound's round-off, ~1e-13 of its scale) */
    point[TC_POINT_clipped_load_fraction] = point[TC_POINT_W_q] / op[TC_OP_load];
    return TC_CONVERGED;
  }
  if (tc_clipped_load_fraction(prepared, op, z, point + TC_POINT_clipped_load_fraction, work) != TC_CONVERGED)
    return TC_NOT_CONVERGED;
  return TC_CONVERGED;
}

/* ------------------------------------------------------------------ batch */
typedef struct {
  int n_points, block, max_iter, thread, n_threads;
  const double *prep, *op;
  double tol, *z, *report, *rn, *work;
  int *iters, *status;
} batch_t;

static void *batch_worker(void *arg) {
  batch_t *B = (batch_t *)arg;
  const long long n_blocks = ((long long)B->n_points + B->block - 1) / B->block;
  for (long long blk = B->thread; blk < n_blocks; blk += B->n_threads) {
    const long long first = blk * B->block;
    long long last = first + B->block;
    if (last > B->n_points) last = B->n_points;
    for (long long i = first; i < last; ++i) {
      const double *op = B->op + i * TC_N_OP;
      double *zi = B->z + i * TC_N_Z;
      const int warm = i > first && B->status[i - 1] == TC_CONVERGED;
      tc_stats st;
      if (warm) memcpy(zi, zi - TC_N_Z, sizeof(double) * TC_N_Z);
      double *rep = B->report + i * TC_N_REPORT;
      /* the solve's fallbacks (a failed warm start retries cold, then the continuations) */
      const int s = tc_solve(B->prep, op, zi, (warm ? TC_WARM : 0) | TC_CONTINUE, B->tol, B->max_iter, &st, rep,
                             B->work);
      B->status[i] = s;
      B->rn[i] = st.residual_norm;
      B->iters[i] = st.iterations;
      if (s != TC_CONVERGED && s != TC_OUT_OF_RANGE)
        for (int k = 0; k < TC_N_REPORT; ++k) rep[k] = NAN;
      if (s == TC_BAD_INPUT)           /* every slot written: no answer, no start for the next point */
        for (int k = 0; k < TC_N_Z; ++k) zi[k] = NAN;
    }
  }
  return NULL;
}

int tc_solve_many(const double *prepared, int n_points, const double *op, double tol, int max_iter,
                  int block, int n_threads, double *z, double *report, double *residual_norm,
                  int *iterations, int *status, double *work) {
  if (!tc__prepared_ok(prepared) || n_points < 0 || (n_points > 0 && (!op || !z || !report || !residual_norm ||
      !iterations || !status)) || !work || block < 1 || n_threads < 1 || !(tol > 0.0) || max_iter < 0)
    return TC_BAD_INPUT;
  if (n_threads > TC_THREADS_MAX) n_threads = TC_THREADS_MAX;
  batch_t B[TC_THREADS_MAX];
  const long long ws = tc_work_size();
  for (int t = 0; t < n_threads; ++t)
    B[t] = (batch_t){n_points, block, max_iter, t, n_threads, prepared, op, tol, z, report, residual_norm,
                     work + (long long)t * ws, iterations, status};
  tc__run_threads(batch_worker, B, sizeof B[0], n_threads);
  for (int i = 0; i < n_points; ++i)
    if (status[i] != TC_CONVERGED) return TC_NOT_CONVERGED;
  return TC_CONVERGED;
}

/* ------------------------------------------------------------------ the full ring */
static int solve_full_once(int formulation, const double *tire, const double *op, int n, int levels, double *z,
                           int warm, double tol, int max_iter, tc_stats *stats, double *Q, void *work);

typedef struct {
  int formulation, n, levels, max_iter;
  const double *tire;
  double tol, *Q;
  void *work;
} full_ctx;

static int full_inner(void *ctx, const double *op, double *z, int warm, tc_stats *stats, double *report) {
  const full_ctx *c = (const full_ctx *)ctx;
  (void)report;
  return solve_full_once(c->formulation, c->tire, op, c->n, c->levels, z, warm, c->tol, c->max_iter, stats, c->Q,
                         c->work);
}

int tc_solve_full(int formulation, const double *tire, const double *op, int n, int levels, double *z,
                  int warm, double tol, int max_iter, tc_stats *stats, double *Q, void *work) {
  if (!(warm & TC_CONTINUE))
    return solve_full_once(formulation, tire, op, n, levels, z, warm, tol, max_iter, stats, Q, work);
  if (stats) { stats->iterations = 0; stats->residual_norm = INFINITY; }
  if (!tc__op_ok(op)) return TC_BAD_INPUT;
  full_ctx c = {formulation, n, levels, max_iter, tire, tol, Q, work};
  return along(full_inner, &c, op, z, warm, stats, NULL, NULL, NULL);     /* no table: no load path */
}

static int solve_full_once(int formulation, const double *tire, const double *op, int n, int levels, double *z,
                           int warm, double tol, int max_iter, tc_stats *stats, double *Q, void *work) {
  if (stats) { stats->iterations = 0; stats->residual_norm = INFINITY; }
  const long long fb = tc_full_work_bytes(n, levels);
  if (!formulation_ok(formulation) || !tire || tc_check_tire(tire, TC_TIRE_CHECK_VALUE, NULL, NULL) != TC_TIRE_RULE_ok ||
      !tc__op_ok(op) || !z || !Q ||
      !work || fb < 0 || !(tol > 0.0) || max_iter < 0)
    return TC_BAD_INPUT;
  double *w = (double *)work;                       /* generated Functions' work */
  full_ws f;
  full_layout(n, levels, &f, (char *)work + full_offset());
  for (int L = 0; L < levels; ++L) memset(f.v[L], 0, sizeof(double) * (size_t)((n << L) + 3));
  double p[TC_N_PARAMS], R[TC_N_Z], Jz[TC_N_Z * TC_N_Z], JQ[TC_N_Z * TC_N_RING_Q], dQ[TC_N_RING_Q];
  tc__params(tire, op, formulation, p);
  if (!(warm & TC_WARM)) {
    const double *in[1] = {p};
    double *out[1] = {z};
    if (tc__call(tcg_initial_guess, in, 1, out, 1, w)) return TC_BAD_INPUT;
  }
  if (!tc__all_finite(z, TC_N_Z)) return TC_BAD_INPUT;
  int k = 0, status = TC_NOT_CONVERGED;
  double rn = INFINITY;
  for (;;) {
    if (!(z[TC_Z_theta0] > 0.0 && z[TC_Z_theta0] < 1.0)) break;   /* the ring needs 0 < theta0 < pi */
    if (ring_full(formulation, tire, z[TC_Z_theta0], op[TC_OP_speed], &f, Q, dQ)) break;
    const double *in[3] = {z, p, Q};
    double *out[3] = {R, Jz, JQ};
    if (tc__call(CONTACT_FULL[BASE(formulation)], in, 3, out, 3, w)) break;
    rn = inf_norm(R, TC_N_Z);
    if (!isfinite(rn)) break;
    if (rn <= tol) { status = TC_CONVERGED; break; }
    if (k >= max_iter) break;
    chain_theta0(Jz, JQ, dQ);
    if (newton_step(R, Jz, z)) break;
    ++k;
  }
  if (stats) { stats->iterations = k; stats->residual_norm = rn; }
  if (status != TC_CONVERGED) return status;
  double rep[TC_N_REPORT];
  if (tc_report_q(formulation, tire, op, z, Q, rep, w)) return TC_NOT_CONVERGED;
  return tc__in_range(rep, 0.0, TC_THETA0_MAX) ? TC_CONVERGED : TC_OUT_OF_RANGE;
}
