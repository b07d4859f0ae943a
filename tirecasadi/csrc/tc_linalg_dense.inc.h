/* tc_linalg_dense.inc.h - the small dense LU (tc_dense_factor, tc_dense_lu_solve, tc_dense_solve),
 * written once over the scalar TC_REAL: instantiated for double in tc_linalg.c and for the dual
 * numbers of the belt's tangent build (tc_belt_tangent.cpp, C++ overloads of the same names).
 * The includer defines TC_REAL and has included tc_linalg.h (the TC_LA_* codes), <math.h>, <stddef.h>. */
/* dense row-major element A(i,j) of an n x n matrix; |x| without libm */
#define DA(i, j) A[(ptrdiff_t)(i) * (ptrdiff_t)n + (ptrdiff_t)(j)]
#define TC_DABS(x) ((x) < 0 ? -(x) : (x))

int tc_dense_factor(int n, TC_REAL *A, int *perm)
{
    int i, j, k, p;
    if (n < 0 || A == NULL || perm == NULL) return TC_LA_BAD_ARG;
    for (k = 0; k < n; ++k) {
        TC_REAL amax = TC_DABS(DA(k, k)), piv;
        /* pivot = first entry of largest magnitude in column k, rows k..n-1 (a NaN wins) */
        p = k;
        if (!isnan(amax))
            for (i = k + 1; i < n; ++i) {
                TC_REAL v = TC_DABS(DA(i, k));
                if (isnan(v)) { p = i; break; }
                if (v > amax) { amax = v; p = i; }
            }
        perm[k] = p;
        piv = DA(p, k);
        if (piv == 0.0 || !isfinite(piv)) return TC_LA_SINGULAR;
        /* interchange whole rows k and p (L part included, as LAPACK dgetrf) */
        if (p != k)
            for (j = 0; j < n; ++j) { TC_REAL t = DA(k, j); DA(k, j) = DA(p, j); DA(p, j) = t; }
        /* multipliers and rank-1 update of the trailing block */
        for (i = k + 1; i < n; ++i) {
            TC_REAL l = DA(i, k) / piv;
            DA(i, k) = l;
            for (j = k + 1; j < n; ++j) DA(i, j) -= l * DA(k, j);
        }
    }
    return TC_LA_OK;
}

int tc_dense_lu_solve(int n, const TC_REAL *A, const int *perm, TC_REAL *b)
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
        if (perm[k] != k) { TC_REAL t = b[k]; b[k] = b[perm[k]]; b[perm[k]] = t; }
    /* forward substitution with the unit lower L */
    for (i = 1; i < n; ++i) {
        TC_REAL s = b[i];
        for (j = 0; j < i; ++j) s -= DA(i, j) * b[j];
        b[i] = s;
    }
    /* backward substitution with U */
    for (i = n - 1; i >= 0; --i) {
        TC_REAL s = b[i];
        for (j = i + 1; j < n; ++j) s -= DA(i, j) * b[j];
        b[i] = s / DA(i, i);
    }
    return TC_LA_OK;
}

int tc_dense_solve(int n, TC_REAL *A, TC_REAL *b, int *perm)
{
    int status;
    if (b == NULL) return TC_LA_BAD_ARG;  /* checked first so A is not overwritten for nothing */
    status = tc_dense_factor(n, A, perm);
    if (status != TC_LA_OK) return status;
    return tc_dense_lu_solve(n, A, perm, b);
}

#undef TC_DABS
#undef DA
