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

/* the dense LU in double */
#define TC_REAL double
#include "tc_linalg_dense.inc.h"
#undef TC_REAL

/* dense row-major element A(i,j) of an n x n matrix; |x| without libm */
#define DA(i, j) A[(ptrdiff_t)(i) * (ptrdiff_t)n + (ptrdiff_t)(j)]
#define TC_DABS(x) ((x) < 0 ? -(x) : (x))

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
