/* tc_linalg_gb.inc.h - template body of the banded LU of tc_linalg.h; not a public header.
 *
 * Included by tc_linalg.c once per precision, with
 *   TC_REAL      the storage and arithmetic type (double, long double)
 *   TC_GB(name)  the public name of the function `name` for that type
 * defined (and undefined again afterwards).  Needs <stddef.h>, <limits.h>,
 * <math.h> (isnan/isfinite) and the TC_LA_* codes of tc_linalg.h.
 * The algorithm is LAPACK's dgbtf2 (factor) and dgbtrs with dtbsv (solve),
 * translated to 0-based indices; AB(r, c) is storage row r of column c.
 */

#define AB(r, c) ab[(ptrdiff_t)(r) + (ptrdiff_t)(c) * (ptrdiff_t)ldab]
#define TC_ABS(x) ((x) < 0 ? -(x) : (x))

void TC_GB(tc_gb_set)(TC_REAL *ab, int ldab, int kl, int ku, int i, int j, TC_REAL value)
{
    AB(kl + ku + i - j, j) = value;
}

void TC_GB(tc_gb_add)(TC_REAL *ab, int ldab, int kl, int ku, int i, int j, TC_REAL value)
{
    AB(kl + ku + i - j, j) += value;
}

int TC_GB(tc_gb_factor)(int n, int kl, int ku, TC_REAL *ab, int ldab, int *ipiv)
{
    int kv, i, j, c, jp, km, ju;
    if (n < 0 || kl < 0 || ku < 0 || ab == NULL || ipiv == NULL) return TC_LA_BAD_ARG;
    if (kl > (INT_MAX - 1 - ku) / 2 || ldab < 2 * kl + ku + 1) return TC_LA_BAD_ARG;
    kv = kl + ku;  /* storage row of the diagonal; U has kv superdiagonals after fill */
    /* zero the fill-in workspace of columns ku+1 .. min(kv,n)-1 (only rows with matrix row >= 0) */
    for (j = ku + 1; j < kv && j < n; ++j)
        for (i = kv - j; i < kl; ++i) AB(i, j) = 0;
    ju = 0;  /* last column touched by the rows of U so far */
    for (j = 0; j < n; ++j) {
        TC_REAL *col = &AB(0, j);
        TC_REAL amax, piv;
        /* zero the fill-in workspace of column j+kv, which the swaps below may reach */
        if (j + kv < n)
            for (i = 0; i < kl; ++i) AB(i, j + kv) = 0;
        km = kl < n - 1 - j ? kl : n - 1 - j;  /* number of subdiagonal entries in column j */
        /* pivot = first entry of largest magnitude in rows j..j+km (a NaN wins, so it is caught) */
        jp = 0;
        amax = TC_ABS(col[kv]);
        if (!isnan(amax))
            for (i = 1; i <= km; ++i) {
                TC_REAL v = TC_ABS(col[kv + i]);
                if (isnan(v)) { jp = i; break; }
                if (v > amax) { amax = v; jp = i; }
            }
        ipiv[j] = j + jp;
        piv = col[kv + jp];
        if (piv == 0 || !isfinite(piv)) return TC_LA_SINGULAR;
        /* the rows j..j+km now extend at most to column min(j+ku+jp, n-1) */
        if (j + ku + jp < n - 1) { if (j + ku + jp > ju) ju = j + ku + jp; }
        else ju = n - 1;
        /* interchange rows j and j+jp in columns j..ju (storage stride ldab-1 along a row) */
        if (jp != 0)
            for (c = j; c <= ju; ++c) {
                TC_REAL t = AB(kv + jp + j - c, c);
                AB(kv + jp + j - c, c) = AB(kv + j - c, c);
                AB(kv + j - c, c) = t;
            }
        if (km > 0) {
            /* multipliers L(j+i, j) = A(j+i, j) / pivot */
            for (i = 1; i <= km; ++i) col[kv + i] /= piv;
            /* rank-1 update of the trailing band block rows j+1..j+km, columns j+1..ju */
            for (c = j + 1; c <= ju; ++c) {
                TC_REAL u = AB(kv + j - c, c);
                TC_REAL *cc = &AB(kv + j - c, c);  /* cc[i] = A(j+i, c) */
                for (i = 1; i <= km; ++i) cc[i] -= col[kv + i] * u;
            }
        }
    }
    return TC_LA_OK;
}

int TC_GB(tc_gb_solve)(int n, int kl, int ku, const TC_REAL *ab, int ldab, const int *ipiv,
                       int nrhs, TC_REAL *b, int ldb)
{
    int kv, i, j, k, lm;
    if (n < 0 || kl < 0 || ku < 0 || nrhs < 0 || ab == NULL || ipiv == NULL || b == NULL)
        return TC_LA_BAD_ARG;
    if (kl > (INT_MAX - 1 - ku) / 2 || ldab < 2 * kl + ku + 1 || ldb < (n > 1 ? n : 1))
        return TC_LA_BAD_ARG;
    kv = kl + ku;
    /* validate the factors before touching b: pivot indices in range, U diagonal usable */
    for (j = 0; j < n; ++j) {
        TC_REAL d = AB(kv, j);
        if (ipiv[j] < j || ipiv[j] > j + kl || ipiv[j] > n - 1) return TC_LA_BAD_ARG;
        if (d == 0 || !isfinite(d)) return TC_LA_SINGULAR;
    }
    for (k = 0; k < nrhs; ++k) {
        TC_REAL *x = b + (ptrdiff_t)k * (ptrdiff_t)ldb;
        /* forward: apply P and L^-1 column by column, as the interchanges were made */
        if (kl > 0)
            for (j = 0; j < n - 1; ++j) {
                TC_REAL t;
                const TC_REAL *l = &AB(kv, j);  /* l[i] = L(j+i, j) */
                lm = kl < n - 1 - j ? kl : n - 1 - j;
                if (ipiv[j] != j) { t = x[ipiv[j]]; x[ipiv[j]] = x[j]; x[j] = t; }
                t = x[j];
                for (i = 1; i <= lm; ++i) x[j + i] -= l[i] * t;
            }
        /* backward: U x = y with U upper band of width kv (dtbsv, column oriented) */
        for (j = n - 1; j >= 0; --j) {
            const TC_REAL *u = &AB(kv - j, j);  /* u[i] = U(i, j) for j-kv <= i <= j */
            TC_REAL t;
            int i0 = j - kv > 0 ? j - kv : 0;
            x[j] /= u[j];
            t = x[j];
            for (i = i0; i < j; ++i) x[i] -= u[i] * t;
        }
    }
    return TC_LA_OK;
}

#undef TC_ABS
#undef AB
