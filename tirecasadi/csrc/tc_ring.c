/* tc_ring.c - the full finite-difference free belt at any node count (see tc_ring.h).
 *
 * Mixed precision: the rows are evaluated in long double (tc_kv_* kernels: the stencil
 * sums of (9) cancel to O(h^6) of their terms), the Jacobian blocks and the banded LU in
 * double (tc_k_* kernels).  Newton with a double Jacobian still converges to the
 * long-double floor of the rows (each step contracts the error by ~cond(J) eps_double);
 * the linear out-of-plane solve is refined the same way. */
#include "tc_ring.h"

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "tc_linalg.h"
#include "tirecasadi_layout.h"
#include "tirecasadi_ring_kernels.h"

typedef long double ld;
typedef void (*kern_d)(const double *, const double *, double *);
typedef void (*kern_l)(const ld *, const ld *, ld *);

/* the kernels of one formulation: double (all outputs) and long double (values) */
typedef struct {
  kern_l coef;
  kern_d ip_row, ip_end, oop_row, oop_end, end;
  kern_l ip_row_v, ip_end_v, oop_row_v, oop_end_v, end_v;
} kernels_t;

/* formulation f with the out-of-plane end rows (20), (21) and the third end condition e */
#define KSET(f, e)                                                                           \
  {tc_kv_ring_coef_##f, tc_k_ring_ip_row_##f, tc_k_ring_ip_end_##f, tc_k_ring_oop_row_##f,  \
   tc_k_ring_oop_end_##e, tc_k_ring_end_##f, tc_kv_ring_ip_row_##f, tc_kv_ring_ip_end_##f,   \
   tc_kv_ring_oop_row_##f, tc_kv_ring_oop_end_##e, tc_kv_ring_end_##f}
#define KROW(f) {KSET(f, continuity), KSET(f, slope), KSET(f, normal), KSET(f, straight), KSET(f, shear)}
/* indexed by [formulation][end condition] */
static const kernels_t KERNELS[2][TC_N_END] = {KROW(consistent), KROW(paper)};
#if TC_CONSISTENT != 0 || TC_PAPER != 1 || TC_N_END != 5 || TC_END_CONTINUITY != 0 || TC_END_SLOPE != 1 || \
    TC_END_NORMAL != 2 || TC_END_STRAIGHT != 3 || TC_END_SHEAR != 4
#error "KERNELS is indexed by the formulation code and the end condition (layout END_CONDITIONS)"
#endif

/* the variant codes' readings, from the schema's table (generated/tirecasadi_layout.h) */
static const signed char FORMULATION_OF[TC_N_VARIANT_CODES] = TC_VARIANT_FORMULATION_OF;
static const signed char CHOICE_OF[TC_N_VARIANT_CODES][TC_N_CHOICE] = TC_VARIANT_CHOICE_OF;
static const double PARAMS_OF[TC_N_VARIANT_CODES][TC_N_READING > 0 ? TC_N_READING : 1] = TC_VARIANT_PARAMS_OF;

static int code_in(int variant) { return variant >= 0 && variant < TC_N_VARIANT_CODES && FORMULATION_OF[variant] >= 0; }
int tc_variant_choice(int variant, int reading) {
  return code_in(variant) && reading >= 0 && reading < TC_N_CHOICE ? CHOICE_OF[variant][reading] : -1;
}
int tc_end_condition(int variant) { return tc_variant_choice(variant, TC_CHOICE_end_condition); }
int tc__formulation_of(int variant) { return code_in(variant) ? FORMULATION_OF[variant] : -1; }
int tc_variant_params(int variant, double *values) {
  if (!code_in(variant)) return -1;
  for (int k = 0; k < TC_N_READING; ++k) values[k] = PARAMS_OF[variant][k];
  return 0;
}
static int variant_ok(int f) { return tc_end_condition(f) >= 0; }
static const kernels_t *kernels_of(int f) { return &KERNELS[tc__formulation_of(f)][tc_end_condition(f)]; }

/* output layouts of the kernels (generated; the same for both formulations) */
#define IPE_J TC_K_RING_IP_END_CONSISTENT_J
#define IPE_NJ TC_K_RING_IP_END_CONSISTENT_NJ
#define IPE_DT TC_K_RING_IP_END_CONSISTENT_DT
#define IPR_J TC_K_RING_IP_ROW_CONSISTENT_J
#define IPR_DT TC_K_RING_IP_ROW_CONSISTENT_DT
#define OPE_J TC_K_RING_OOP_END_CONTINUITY_J
#define OPE_NJ TC_K_RING_OOP_END_CONTINUITY_NJ
#define OPE_DT TC_K_RING_OOP_END_CONTINUITY_DT
#define OPR_J TC_K_RING_OOP_ROW_CONSISTENT_J
#define OPR_NJ TC_K_RING_OOP_ROW_CONSISTENT_NJ
#define OPR_DT TC_K_RING_OOP_ROW_CONSISTENT_DT
#define END_J TC_K_RING_END_CONSISTENT_J
#define END_NJ TC_K_RING_END_CONSISTENT_NJ
#define END_DT TC_K_RING_END_CONSISTENT_DT
#if TC_K_RING_IP_END_PAPER_DT != IPE_DT || TC_K_RING_IP_ROW_PAPER_DT != IPR_DT || \
    TC_K_RING_OOP_ROW_PAPER_DT != OPR_DT || TC_K_RING_END_PAPER_DT != END_DT || TC_K_RING_OOP_END_SLOPE_DT != OPE_DT || \
    TC_K_RING_OOP_END_NORMAL_DT != OPE_DT || TC_K_RING_OOP_END_STRAIGHT_DT != OPE_DT || TC_K_RING_OOP_END_SHEAR_DT != OPE_DT
#error "the formulations' and end conditions' ring kernels must share their output layout"
#endif

/* band widths: in-plane rows [(12)-(14), (9) at k = 0..n-1] over v_-3..v_(n-1);
 * out-of-plane rows [(20)-(22), then (15) and (16) at k = 0..n] over
 * u_-2, u_-1, phi_-1, u_0, phi_0, ..., u_n, phi_n (interleaved, so the band is narrow) */
#define KL_V 3
#define KU_V 5
#define LD_V (2 * KL_V + KU_V + 1)
#define KL_W 4
#define KU_W 5
#define LD_W (2 * KL_W + KU_W + 1)
#define MAX_ITER 30
#define MAX_REFINE 6

/* column of v_k (k in -3 .. 2n+3) with the apex reflection v_n = 0, v_(n+j) = -v_(n-j) (11) */
static int col_v(int k, int n, int *sign) {
  *sign = 1;
  if (k > n) { k = 2 * n - k; *sign = -1; }
  if (k == n) { *sign = 0; return -1; }
  return k + 3;
}
/* columns of u_k and phi_k with the even reflection about the apex (18), (19) */
static int col_u(int k, int n) {
  if (k > n) k = 2 * n - k;
  return k == -2 ? 0 : k == -1 ? 1 : 3 + 2 * k;
}
static int col_phi(int k, int n) {
  if (k > n) k = 2 * n - k;
  return k == -1 ? 2 : 4 + 2 * k;
}

typedef struct {
  int n, nv, nw;
  ld c[TC_RING_N_COEF], *v, *rv, *xa, *xt, *r, end[2];
  double cd[TC_RING_N_COEF], *vd, *dv, *dvdt, *abv, *abw, *xad, *xtd, *t1, *zsm, *dve, *dre, end_d[2];
  int *ipv, *ipw;
} ws_t;

static size_t align16(size_t b) { return (b + 15) & ~(size_t)15; }

static size_t layout_ws(int n, ws_t *w, char *base) {
  size_t off = 0;
  const int nv = n + 3, nw = 2 * n + 5;
#define TAKE(field, type, count)                                   \
  do {                                                             \
    if (w) w->field = (type *)(void *)(base + off);                \
    off = align16(off + sizeof(type) * (size_t)(count));           \
  } while (0)
  TAKE(v, ld, nv);
  TAKE(rv, ld, nv);
  TAKE(xa, ld, nw);
  TAKE(xt, ld, nw);
  TAKE(r, ld, nw);
  TAKE(vd, double, nv);
  TAKE(dv, double, nv);
  TAKE(dvdt, double, nv);
  TAKE(abv, double, (size_t)LD_V * nv);
  TAKE(abw, double, (size_t)LD_W * nw);
  TAKE(xad, double, nw);
  TAKE(xtd, double, nw);
  TAKE(t1, double, nw);
  TAKE(zsm, double, nw);
  TAKE(dve, double, nv);
  TAKE(dre, double, 2 * (size_t)nv);
  TAKE(ipv, int, nv);
  TAKE(ipw, int, nw);
#undef TAKE
  if (w) { w->n = n; w->nv = nv; w->nw = nw; }
  return off;
}

long long tc_ring_work_bytes(int n) {
  if (n < 8 || n > 1000000) return -1;
  return (long long)layout_ws(n, NULL, NULL) + 16;
}

/* ---------------------------------------------------------------- in-plane rows */
/* gather v_(k+j), j = lo..lo+m-1, in long double and double, with columns and signs */
static void gather_v(const ws_t *w, int k0, int m, ld *sl, double *sd, int *cols, int *sg) {
  for (int j = 0; j < m; ++j) {
    cols[j] = col_v(k0 + j, w->n, &sg[j]);
    sl[j] = cols[j] < 0 ? 0.0L : sg[j] * w->v[cols[j]];
    if (sd) sd[j] = (double)sl[j];
  }
}

/* rows (long double) into r, returning their infinity norm */
static ld inplane_rows(const kernels_t *K, ws_t *w, ld *r) {
  ld s[7], out[3], rn = 0.0L;
  int cols[7], sg[7];
  gather_v(w, -2, 5, s, NULL, cols, sg);
  s[5] = w->end[0], s[6] = w->end[1];   /* the junction's (rot_end, m_end) */
  K->ip_end_v(s, w->c, out);
  for (int i = 0; i < 3; ++i) { r[i] = out[i]; if (fabsl(out[i]) > rn) rn = fabsl(out[i]); }
  for (int k = 0; k < w->n; ++k) {
    gather_v(w, k - 3, 7, s, NULL, cols, sg);
    K->ip_row_v(s, w->c, out);
    r[k + 3] = out[0];
    if (fabsl(out[0]) > rn) rn = fabsl(out[0]);
  }
  return rn;
}

/* banded Jacobian (double) into abv; drdt (if not NULL) gets d rows/d theta0, drde (if not NULL)
 * d rows/d rot_end then d rows/d m_end (2 nv: nonzero in the end rows only) */
static void inplane_jacobian(const kernels_t *K, ws_t *w, double *drdt, double *drde) {
  ld sl[7];
  double s[7], out[TC_K_RING_IP_END_CONSISTENT_NOUT];  /* >= the row kernel's */
  int cols[7], sg[7];
  memset(w->abv, 0, sizeof(double) * (size_t)LD_V * w->nv);
  gather_v(w, -2, 5, sl, s, cols, sg);
  s[5] = w->end_d[0], s[6] = w->end_d[1];
  K->ip_end(s, w->cd, out);
  if (drde) {
    memset(drde, 0, sizeof(double) * 2 * (size_t)w->nv);
    for (int i = 0; i < 3; ++i) drde[i] = out[IPE_J + IPE_NJ * i + 5], drde[w->nv + i] = out[IPE_J + IPE_NJ * i + 6];
  }
  for (int i = 0; i < 3; ++i) {
    if (drdt) drdt[i] = out[IPE_DT + i];
    for (int j = 0; j < 5; ++j)
      if (cols[j] >= 0) tc_gb_add(w->abv, LD_V, KL_V, KU_V, i, cols[j], sg[j] * out[IPE_J + IPE_NJ * i + j]);
  }
  for (int k = 0; k < w->n; ++k) {
    gather_v(w, k - 3, 7, sl, s, cols, sg);
    K->ip_row(s, w->cd, out);
    if (drdt) drdt[k + 3] = out[IPR_DT];
    for (int j = 0; j < 7; ++j)
      if (cols[j] >= 0) tc_gb_add(w->abv, LD_V, KL_V, KU_V, k + 3, cols[j], sg[j] * out[IPR_J + j]);
  }
}

/* dv solving J dv = -dre (a tangent of the in-plane solution) with the double J factored in abv
 * at the solution: good to ~cond(J) eps_double, 2e-7 at 400 intervals and ~1e-6 at the table's
 * 480 (the stencil (9) has cond ~ n^6; measured against central differences of the long-double
 * solves).  Refinement does not help: the residual J dv is only as accurate as a difference of
 * long-double rows (~5e-7 of it), which the same condition amplifies (tried: 1e-3 worse).  The
 * tangents multiply the junction's small rotation and moment, so that is ~1e-4 N of F. */
static int tangent_solve(ws_t *w, const double *dre, double *dv) {
  for (int i = 0; i < w->nv; ++i) dv[i] = -dre[i];
  return tc_gb_solve(w->nv, KL_V, KU_V, w->abv, LD_V, w->ipv, 1, dv, w->nv) != 0;
}

/* ---------------------------------------------------------------- out-of-plane rows */
typedef struct {
  ld s[14];
  int cu[5], cp[3], cv[3], sv[3];
} oop_stencil;

static ld trapezoid_u(const ws_t *w, const ld *x) {
  ld s = 0.0L;
  for (int k = 0; k <= w->n; ++k) s += (k == 0 || k == w->n ? 0.5L : 1.0L) * x[col_u(k, w->n)];
  return s * w->c[TC_RC_h];
}

static void end_stencil(const ws_t *w, const ld *x, ld fa, ld ft, oop_stencil *st) {
  const int n = w->n;
  for (int j = 0; j < 5; ++j) { st->cu[j] = col_u(j - 2, n); st->s[j] = x[st->cu[j]]; }
  for (int j = 0; j < 3; ++j) { st->cp[j] = col_phi(j - 1, n); st->s[5 + j] = x[st->cp[j]]; }
  for (int j = 0; j < 3; ++j) {
    st->cv[j] = col_v(j - 1, n, &st->sv[j]);
    st->s[8 + j] = st->cv[j] < 0 ? 0.0L : st->sv[j] * w->v[st->cv[j]];
  }
  st->s[11] = trapezoid_u(w, x);
  st->s[12] = fa;
  st->s[13] = ft;
}

static void node_stencil(const ws_t *w, const ld *x, int k, oop_stencil *st) {
  const int n = w->n;
  for (int j = 0; j < 5; ++j) { st->cu[j] = col_u(k + j - 2, n); st->s[j] = x[st->cu[j]]; }
  for (int j = 0; j < 3; ++j) { st->cp[j] = col_phi(k + j - 1, n); st->s[5 + j] = x[st->cp[j]]; }
  for (int j = 0; j < 2; ++j) {
    st->cv[j] = col_v(k - 1 + 2 * j, n, &st->sv[j]);
    st->s[8 + j] = st->cv[j] < 0 ? 0.0L : st->sv[j] * w->v[st->cv[j]];
  }
}

/* rows (long double) at (u, phi) = x for the forcing (fa, ft); returns their infinity norm */
static ld oop_rows(const kernels_t *K, ws_t *w, const ld *x, ld fa, ld ft, ld *r) {
  oop_stencil st;
  ld out[3], rn = 0.0L;
  end_stencil(w, x, fa, ft, &st);
  K->oop_end_v(st.s, w->c, out);
  for (int i = 0; i < 3; ++i) { r[i] = out[i]; if (fabsl(out[i]) > rn) rn = fabsl(out[i]); }
  for (int k = 0; k <= w->n; ++k) {
    node_stencil(w, x, k, &st);
    K->oop_row_v(st.s, w->c, out);
    for (int i = 0; i < 2; ++i) {
      r[3 + 2 * k + i] = out[i];
      if (fabsl(out[i]) > rn) rn = fabsl(out[i]);
    }
  }
  return rn;
}

/* The banded matrix B of the (linear) out-of-plane rows into abw (if assemble), and/or the
 * total derivative of the rows along theta0 at x (drdt: d/dtheta0 + d/dv . dvdt, plus the
 * moving h of int_u).  *bord = d r22/d int_u: int_u couples row 2 to every u (paper's (22)). */
static void oop_jacobian_dir(const kernels_t *K, ws_t *w, const ld *x, ld fa, ld ft, int assemble,
                             double *drdt, double *bord, const double *dvdir, int explicit_theta0) {
  oop_stencil st;
  double s[14], out[TC_K_RING_OOP_END_CONTINUITY_NOUT > TC_K_RING_OOP_ROW_CONSISTENT_NOUT ?
             TC_K_RING_OOP_END_CONTINUITY_NOUT : TC_K_RING_OOP_ROW_CONSISTENT_NOUT];
  const int n = w->n;
  if (assemble) memset(w->abw, 0, sizeof(double) * (size_t)LD_W * w->nw);
  end_stencil(w, x, fa, ft, &st);
  for (int j = 0; j < 14; ++j) s[j] = (double)st.s[j];
  K->oop_end(s, w->cd, out);
  *bord = out[OPE_J + OPE_NJ * 2 + 11];
  for (int i = 0; i < 3; ++i) {
    const double *J = out + OPE_J + OPE_NJ * i;
    if (assemble) {
      for (int j = 0; j < 5; ++j) tc_gb_add(w->abw, LD_W, KL_W, KU_W, i, st.cu[j], J[j]);
      for (int j = 0; j < 3; ++j) tc_gb_add(w->abw, LD_W, KL_W, KU_W, i, st.cp[j], J[5 + j]);
    }
    if (drdt) {
      drdt[i] = explicit_theta0 ? out[OPE_DT + i] + J[11] * s[11] * (-1.0 / n) / w->cd[TC_RC_h] : 0.0; /* dh/dtheta0 = -1/n */
      for (int j = 0; j < 3; ++j)
        if (st.cv[j] >= 0) drdt[i] += J[8 + j] * st.sv[j] * dvdir[st.cv[j]];
    }
  }
  for (int k = 0; k <= n; ++k) {
    node_stencil(w, x, k, &st);
    for (int j = 0; j < 10; ++j) s[j] = (double)st.s[j];
    K->oop_row(s, w->cd, out);
    for (int i = 0; i < 2; ++i) {
      const int row = 3 + 2 * k + i;
      const double *J = out + OPR_J + OPR_NJ * i;
      if (assemble) {
        for (int j = 0; j < 5; ++j) tc_gb_add(w->abw, LD_W, KL_W, KU_W, row, st.cu[j], J[j]);
        for (int j = 0; j < 3; ++j) tc_gb_add(w->abw, LD_W, KL_W, KU_W, row, st.cp[j], J[5 + j]);
      }
      if (drdt) {
        drdt[row] = explicit_theta0 ? out[OPR_DT + i] : 0.0;
        for (int j = 0; j < 2; ++j)
          if (st.cv[j] >= 0) drdt[row] += J[8 + j] * st.sv[j] * dvdir[st.cv[j]];
      }
    }
  }
}

/* the matrix B and/or the total derivative of the rows along theta0 (the direction dv/dtheta0) */
static void oop_jacobian(const kernels_t *K, ws_t *w, const ld *x, ld fa, ld ft, int assemble,
                         double *drdt, double *bord) {
  oop_jacobian_dir(K, w, x, fa, ft, assemble, drdt, bord, w->dvdt, 1);
}

/* Solve (B + e_2 bord w^T) y = rhs in place, B factored in abw/ipw, w = trapezoid weights of
 * int_u (Sherman-Morrison for the paper's integral in (22); bord = 0 in the consistent form). */
static int solve_w(ws_t *w, double bord, double *rhs) {
  const int n = w->n;
  if (tc_gb_solve(w->nw, KL_W, KU_W, w->abw, LD_W, w->ipw, 1, rhs, w->nw)) return 1;
  if (bord == 0.0) return 0;
  const double h = w->cd[TC_RC_h];
  memset(w->zsm, 0, sizeof(double) * (size_t)w->nw);
  w->zsm[2] = bord;
  if (tc_gb_solve(w->nw, KL_W, KU_W, w->abw, LD_W, w->ipw, 1, w->zsm, w->nw)) return 1;
  double wy = 0.0, wz = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double wk = (k == 0 || k == n ? 0.5 : 1.0) * h;
    wy += wk * rhs[col_u(k, n)];
    wz += wk * w->zsm[col_u(k, n)];
  }
  const double f = wy / (1.0 + wz);
  for (int i = 0; i < w->nw; ++i) rhs[i] -= f * w->zsm[i];
  return 0;
}

/* x (long double) solving the linear rows for the forcing (fa, ft) by refinement on B.  The
 * rows' floor scales with the size of the unit-forcing response (large at small theta0), so
 * the tolerances are relative to max(1, |x|_inf); *rn is returned in that relative measure. */
static int oop_solve(const kernels_t *K, ws_t *w, ld *x, ld fa, ld ft, double bord, ld *rn) {
  memset(x, 0, sizeof(ld) * (size_t)w->nw);
  ld best = INFINITY;
  for (int it = 0; it <= MAX_REFINE; ++it) {
    ld xmax = 1.0L;
    for (int i = 0; i < w->nw; ++i)
      if (fabsl(x[i]) > xmax) xmax = fabsl(x[i]);
    *rn = oop_rows(K, w, x, fa, ft, w->r) / xmax;
    if (*rn <= 1e2L * LDBL_EPSILON) return 0;
    if (!(*rn < best)) break;     /* no longer reduced: the floor */
    best = *rn;
    if (it == MAX_REFINE) break;
    for (int i = 0; i < w->nw; ++i) w->t1[i] = -(double)w->r[i];
    if (solve_w(w, bord, w->t1)) return 1;
    for (int i = 0; i < w->nw; ++i) x[i] += w->t1[i];
  }
  return best <= 1e4L * LDBL_EPSILON ? 0 : 1;
}

/* (zeta, F, T, M) of one out-of-plane solution x (long double values); dq = the derivative along
 * a direction when dx (d x along it) is given: v moves by dvdir, theta0 by 1 if explicit_theta0 */
static void end_values_dir(const kernels_t *K, ws_t *w, const ld *x, const double *dx, ld *q, double *dq,
                           const double *dvdir, int explicit_theta0) {
  const int n = w->n;
  ld s[10];
  double sd[10], ds[10], out[TC_K_RING_END_CONSISTENT_NOUT];
  int sg;
  for (int j = 0; j < 5; ++j) {
    int c = col_v(j - 2, n, &sg);
    s[j] = c < 0 ? 0.0L : sg * w->v[c];
    ds[j] = c < 0 ? 0.0 : sg * dvdir[c];
  }
  const int cx[5] = {col_u(-1, n), col_u(1, n), col_phi(-1, n), col_phi(0, n), col_phi(1, n)};
  for (int j = 0; j < 5; ++j) { s[5 + j] = x[cx[j]]; ds[5 + j] = dx ? dx[cx[j]] : 0.0; }
  K->end_v(s, w->c, q);
  if (!dq) return;
  for (int j = 0; j < 10; ++j) sd[j] = (double)s[j];
  K->end(sd, w->cd, out);
  for (int i = 0; i < 4; ++i) {
    dq[i] = explicit_theta0 ? out[END_DT + i] : 0.0;
    for (int j = 0; j < END_NJ; ++j) dq[i] += out[END_J + END_NJ * i + j] * ds[j];
  }
}

static void end_values(const kernels_t *K, ws_t *w, const ld *x, const double *dx, ld *q, double *dq) {
  end_values_dir(K, w, x, dx, q, dq, w->dvdt, 1);
}

/* Q's derivative along (dv, dxa, dxt): the four end values of each forcing, in TC_RQ_* order */
static void q_of(const ld *qa, const ld *qt, const double *dqa, const double *dqt, double *Q, double *dQ) {
  if (Q) {
    Q[TC_RQ_zeta] = (double)qa[0], Q[TC_RQ_F] = (double)qa[1];
    Q[TC_RQ_T_alpha] = (double)qa[2], Q[TC_RQ_T_tan] = (double)qt[2];
    Q[TC_RQ_M_alpha] = (double)qa[3], Q[TC_RQ_M_tan] = (double)qt[3];
  }
  if (dQ) {
    dQ[TC_RQ_zeta] = dqa[0], dQ[TC_RQ_F] = dqa[1];
    dQ[TC_RQ_T_alpha] = dqa[2], dQ[TC_RQ_T_tan] = dqt[2];
    dQ[TC_RQ_M_alpha] = dqa[3], dQ[TC_RQ_M_tan] = dqt[3];
  }
}

int tc_ring_solve(int formulation, const double *tire, double theta0, double speed, int n, const double *end,
                  double *v, double *Q, double *dQ, double *dQe, double camber, double *x, tc_ring_info *info,
                  void *work) {
  if (!variant_ok(formulation) || !tire || !v || !Q || !work || (end && !(isfinite(end[0]) && isfinite(end[1]))) ||
      n < 8 || n > 1000000 || !(theta0 > 0.0) || !(theta0 < 3.0) || !(speed >= 0.0) ||
      !isfinite(speed) || !isfinite(camber))
    return 2;
  for (int i = 0; i < TC_N_TIRE; ++i)
    if (!isfinite(tire[i])) return 2;
  const kernels_t *K = kernels_of(formulation);
  ws_t w;
  layout_ws(n, &w, (char *)work);
  {
    ld in[TC_N_TIRE + 3];
    for (int i = 0; i < TC_N_TIRE; ++i) in[i] = tire[i];
    in[TC_N_TIRE] = theta0;
    in[TC_N_TIRE + 1] = speed;
    in[TC_N_TIRE + 2] = n;
    K->coef(in, NULL, w.c);
    for (int i = 0; i < TC_RING_N_COEF; ++i) w.cd[i] = (double)w.c[i];
  }
  for (int i = 0; i < w.nv; ++i) {
    if (!isfinite(v[i])) return 2;
    w.v[i] = v[i];
  }
  for (int i = 0; i < 2; ++i) w.end[i] = end ? end[i] : 0.0, w.end_d[i] = end ? end[i] : 0.0;
  if (info) { info->iterations = 0; info->residual_norm = INFINITY; info->oop_residual = INFINITY; }
  /* in-plane Newton to the long-double floor of the rows (rows / a: O(|v|/a) terms that
   * cancel); converged at 1e4 eps_ld (~1e-15), the floor is ~1e-19 */
  const ld rtol = 1e4L * LDBL_EPSILON;
  int it = 0, status = 1;
  ld rn = inplane_rows(K, &w, w.rv);
  for (;;) {
    if (!(rn < INFINITY)) break;
    if (rn <= 1e2L * LDBL_EPSILON) { status = 0; break; }
    if (it >= MAX_ITER) { status = rn <= rtol ? 0 : 1; break; }
    inplane_jacobian(K, &w, NULL, NULL);
    if (tc_gb_factor(w.nv, KL_V, KU_V, w.abv, LD_V, w.ipv)) break;
    for (int i = 0; i < w.nv; ++i) w.dv[i] = -(double)w.rv[i];
    if (tc_gb_solve(w.nv, KL_V, KU_V, w.abv, LD_V, w.ipv, 1, w.dv, w.nv)) break;
    ld step = 0.0L, vmax = 0.0L;
    for (int i = 0; i < w.nv; ++i) {
      w.v[i] += w.dv[i];
      if (fabsl(w.dv[i]) > step) step = fabsl(w.dv[i]);
      if (fabsl(w.v[i]) > vmax) vmax = fabsl(w.v[i]);
    }
    ++it;
    ld rn_new = inplane_rows(K, &w, w.rv);
    /* a step at the round-off level that no longer reduces the rows: the floor is reached */
    if (step <= 16.0L * LDBL_EPSILON * vmax && rn_new >= rn) {
      rn = rn_new;
      status = rn <= rtol ? 0 : 1;
      break;
    }
    rn = rn_new;
  }
  for (int i = 0; i < w.nv; ++i) v[i] = (double)w.v[i];
  if (info) { info->iterations = it; info->residual_norm = (double)rn; }
  if (status) return 1;

  /* d v/d theta0 = -J^-1 d rows/d theta0, J at the solution */
  for (int i = 0; i < w.nv; ++i) w.vd[i] = (double)w.v[i];
  inplane_jacobian(K, &w, w.dvdt, dQe ? w.dre : NULL);
  if (tc_gb_factor(w.nv, KL_V, KU_V, w.abv, LD_V, w.ipv)) return 1;
  for (int i = 0; i < w.nv; ++i) w.dvdt[i] = -w.dvdt[i];
  if (tc_gb_solve(w.nv, KL_V, KU_V, w.abv, LD_V, w.ipv, 1, w.dvdt, w.nv)) return 1;

  /* out-of-plane: B x_f = -r(0; f) for f = (1, 0) and (0, 1); B does not depend on x */
  double bord;
  memset(w.xa, 0, sizeof(ld) * (size_t)w.nw);
  oop_jacobian(K, &w, w.xa, 1.0L, 0.0L, 1, NULL, &bord);
  if (tc_gb_factor(w.nw, KL_W, KU_W, w.abw, LD_W, w.ipw)) return 1;
  ld rwa, rwt;
  if (oop_solve(K, &w, w.xa, 1.0L, 0.0L, bord, &rwa) || oop_solve(K, &w, w.xt, 0.0L, 1.0L, bord, &rwt))
    return 1;
  if (info) info->oop_residual = (double)(rwa > rwt ? rwa : rwt);
  ld qa[4], qt[4];
  double dqa[4], dqt[4];
  if (dQe) {
    /* d Q/d(rot_end, m_end) at fixed theta0: dv = -J^-1 d rows/d e (J factored in abv at the
     * solution), the forcings' (u, phi) along dv (B x' = -(d rows/d v) dv, B factored in abw),
     * then the end values along (dv, x') */
    for (int e = 0; e < 2; ++e) {
      if (tangent_solve(&w, w.dre + (size_t)e * w.nv, w.dve)) return 1;
      oop_jacobian_dir(K, &w, w.xa, 1.0L, 0.0L, 0, w.xad, &bord, w.dve, 0);
      oop_jacobian_dir(K, &w, w.xt, 0.0L, 1.0L, 0, w.xtd, &bord, w.dve, 0);
      for (int i = 0; i < w.nw; ++i) { w.xad[i] = -w.xad[i]; w.xtd[i] = -w.xtd[i]; }
      if (solve_w(&w, bord, w.xad) || solve_w(&w, bord, w.xtd)) return 1;
      ld qe[4];
      end_values_dir(K, &w, w.xa, w.xad, qe, dqa, w.dve, 0);
      end_values_dir(K, &w, w.xt, w.xtd, qe, dqt, w.dve, 0);
      q_of(NULL, NULL, dqa, dqt, NULL, dQe + (size_t)e * TC_N_RING_Q);
    }
  }
  if (dQ) {
    /* d x_f/d theta0 = -B^-1 (total d rows/d theta0 at x_f) */
    oop_jacobian(K, &w, w.xa, 1.0L, 0.0L, 0, w.xad, &bord);
    oop_jacobian(K, &w, w.xt, 0.0L, 1.0L, 0, w.xtd, &bord);
    for (int i = 0; i < w.nw; ++i) { w.xad[i] = -w.xad[i]; w.xtd[i] = -w.xtd[i]; }
    if (solve_w(&w, bord, w.xad) || solve_w(&w, bord, w.xtd)) return 1;
  }
  end_values(K, &w, w.xa, dQ ? w.xad : NULL, qa, dQ ? dqa : NULL);
  end_values(K, &w, w.xt, dQ ? w.xtd : NULL, qt, dQ ? dqt : NULL);
  q_of(qa, qt, dqa, dqt, Q, dQ);
  if (x) {
    const ld fa = camber, ft = tanl((ld)camber);
    for (int i = 0; i < w.nv; ++i) x[i] = (double)w.v[i];
    for (int k = -2; k <= n; ++k)
      x[w.nv + k + 2] = (double)(fa * w.xa[col_u(k, n)] + ft * w.xt[col_u(k, n)]);
    for (int k = -1; k <= n; ++k)
      x[w.nv + n + 3 + k + 1] = (double)(fa * w.xa[col_phi(k, n)] + ft * w.xt[col_phi(k, n)]);
  }
  return 0;
}

/* The standing-wave onset of (1): the lowest V at which v = exp(i m theta) solves it.
 * With mu = m^2 >= 0 the symbol of (1) is R(mu) = mu^3 - alpha1 mu^2 + alpha2 mu - alpha3,
 * positive for all mu >= 0 while every solution decays or grows.  The alphas are affine in
 * V^2: R = R0(mu) - V^2 S(mu), so V_c^2 = min over mu with S > 0 of R0/S (K_r at zero
 * deflection, K_r0).  A scan in mu (linear to 4, geometric to 1e7) and a local refinement. */
static void symbol_parts(int formulation, const double *tire, ld mu, ld *R0, ld *S) {
  ld in[TC_N_TIRE + 3], c0[TC_RING_N_COEF], c1[TC_RING_N_COEF];
  for (int i = 0; i < TC_N_TIRE; ++i) in[i] = tire[i];
  in[TC_N_TIRE] = 0.25L;   /* theta0 and n do not enter the alphas */
  in[TC_N_TIRE + 2] = 64;
  in[TC_N_TIRE + 1] = 0.0L;
  kernels_of(formulation)->coef(in, NULL, c0);
  in[TC_N_TIRE + 1] = 1.0L;
  kernels_of(formulation)->coef(in, NULL, c1);
  const ld Kr0 = tire[TC_TIRE_K_r0];
  ld r[2];
  const ld *c[2] = {c0, c1};
  for (int k = 0; k < 2; ++k) {
    const ld a1 = c[k][TC_RC_alpha1], a2 = c[k][TC_RC_alpha2_0] + c[k][TC_RC_c_r] * Kr0, a3 = c[k][TC_RC_alpha3];
    r[k] = ((mu - a1) * mu + a2) * mu - a3;
  }
  *R0 = r[0];
  *S = r[0] - r[1];
}

static ld ratio_at(int formulation, const double *tire, ld mu) {
  ld R0, S;
  symbol_parts(formulation, tire, mu, &R0, &S);
  const ld scale = fabsl(R0) > 1.0L ? fabsl(R0) : 1.0L;
  return S > 1e-12L * scale ? R0 / S : INFINITY;
}

static ld scan_mu(int i) {
  const int N1 = 4001, N2 = 20001;
  if (i < 0) i = 0;
  if (i >= N1 + N2) i = N1 + N2 - 1;
  return i < N1 ? 4.0L * i / (N1 - 1) : 4.0L * powl(2.5e6L, (ld)(i - N1 + 1) / N2);
}

double tc_critical_speed(int formulation, const double *tire) {
  if (!variant_ok(formulation) || !tire) return NAN;
  for (int i = 0; i < TC_N_TIRE; ++i)
    if (!isfinite(tire[i])) return NAN;
  ld best = INFINITY;
  int ib = -1;
  for (int i = 0; i < 4001 + 20001; ++i) {
    const ld r = ratio_at(formulation, tire, scan_mu(i));
    if (r < best) { best = r; ib = i; }
  }
  if (ib < 0) return INFINITY;
  const ld lo = scan_mu(ib - 1), hi = scan_mu(ib + 1);
  for (int i = 0; i <= 2000; ++i) {   /* polish the minimum on a fine local grid */
    const ld r = ratio_at(formulation, tire, lo + (hi - lo) * i / 2000.0L);
    if (r < best) best = r;
  }
  return best > 0 ? (double)sqrtl(best) : 0.0;
}
