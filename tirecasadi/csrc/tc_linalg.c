/* tc_linalg.c - banded and small dense LU solvers of tc_linalg.h (C99, no allocation, no globals).
 *
 * The banded LU is written once, in tc_linalg_gb.inc.h, and instantiated here
 * for double (tc_gb_*) and long double (tc_gb_*_ld).  Needs only the C99 headers
 * below (isnan/isfinite are macros, no libm function is called).
 */
#include "tc_linalg.h"

#include <limits.h>
#include <math.h>
#include <stddef.h>

/* banded LU in double: tc_gb_set, tc_gb_add, tc_gb_factor, tc_gb_solve */
#define TC_REAL double
#define TC_GB(name) name
#include "tc_linalg_gb.inc.h"
#undef TC_GB
#undef TC_REAL

/* banded LU in long double: tc_gb_set_ld, tc_gb_add_ld, tc_gb_factor_ld, tc_gb_solve_ld */
#define TC_REAL long double
#define TC_GB(name) name##_ld
#include "tc_linalg_gb.inc.h"
#undef TC_GB
#undef TC_REAL

/* dense row-major element A(i,j) of an n x n matrix; |x| without libm */
#define DA(i, j) A[(ptrdiff_t)(i) * (ptrdiff_t)n + (ptrdiff_t)(j)]
#define TC_DABS(x) ((x) < 0 ? -(x) : (x))

int tc_dense_factor(int n, double *A, int *perm)
{
    int i, j, k, p;
    if (n < 0 || A == NULL || perm == NULL) return TC_LA_BAD_ARG;
    for (k = 0; k < n; ++k) {
        double amax = TC_DABS(DA(k, k)), piv;
        /* pivot = first entry of largest magnitude in column k, rows k..n-1 (a NaN wins) */
        p = k;
        if (!isnan(amax))
            for (i = k + 1; i < n; ++i) {
                double v = TC_DABS(DA(i, k));
                if (isnan(v)) { p = i; break; }
                if (v > amax) { amax = v; p = i; }
            }
        perm[k] = p;
        piv = DA(p, k);
        if (piv == 0.0 || !isfinite(piv)) return TC_LA_SINGULAR;
        /* interchange whole rows k and p (L part included, as LAPACK dgetrf) */
        if (p != k)
            for (j = 0; j < n; ++j) { double t = DA(k, j); DA(k, j) = DA(p, j); DA(p, j) = t; }
        /* multipliers and rank-1 update of the trailing block */
        for (i = k + 1; i < n; ++i) {
            double l = DA(i, k) / piv;
            DA(i, k) = l;
            for (j = k + 1; j < n; ++j) DA(i, j) -= l * DA(k, j);
        }
    }
    return TC_LA_OK;
}

int tc_dense_lu_solve(int n, const double *A, const int *perm, double *b)
{
    int i, j, k;
    if (n < 0 || A == NULL || perm == NULL || b == NULL) return TC_LA_BAD_ARG;
    /* validate the factors before touching b */
    for (k = 0; k < n; ++k) {
        if (perm[k] < k || perm[k] > n - 1) return TC_LA_BAD_ARG;
        if (DA(k, k) == 0.0 || !isfinite(DA(k, k))) return TC_LA_SINGULAR;
    }
    /* b <- P b, in the order the interchanges were made */
    for (k = 0; k < n; ++k)
        if (perm[k] != k) { double t = b[k]; b[k] = b[perm[k]]; b[perm[k]] = t; }
    /* forward substitution with the unit lower L */
    for (i = 1; i < n; ++i) {
        double s = b[i];
        for (j = 0; j < i; ++j) s -= DA(i, j) * b[j];
        b[i] = s;
    }
    /* backward substitution with U */
    for (i = n - 1; i >= 0; --i) {
        double s = b[i];
        for (j = i + 1; j < n; ++j) s -= DA(i, j) * b[j];
        b[i] = s / DA(i, i);
    }
    return TC_LA_OK;
}

int tc_dense_solve(int n, double *A, double *b, int *perm)
{
    int status;
    if (b == NULL) return TC_LA_BAD_ARG;  /* checked first so A is not overwritten for nothing */
    status = tc_dense_factor(n, A, perm);
    if (status != TC_LA_OK) return status;
    return tc_dense_lu_solve(n, A, perm, b);
}

double tc_dense_rcond_estimate(int n, const double *LU)
{
    const double *A = LU;
    double dmin, dmax;
    int k;
    if (n < 1 || LU == NULL) return -1.0;
    dmin = dmax = TC_DABS(DA(0, 0));
    for (k = 0; k < n; ++k) {
        double d = TC_DABS(DA(k, k));
        if (!isfinite(d)) return 0.0;
        if (d < dmin) dmin = d;
        if (d > dmax) dmax = d;
    }
    return dmax > 0.0 ? dmin / dmax : 0.0;
}

#undef TC_DABS
#undef DA
