/* tc_linalg.h - small dependency-free C99 linear algebra for the Newton solvers.
 *
 * All memory is caller-owned: nothing is allocated, nothing is global, so the
 * functions are thread-safe as long as threads do not share arrays.  Every
 * solver returns an int status:
 *   TC_LA_OK (0)        success
 *   TC_LA_SINGULAR (1)  a pivot is exactly zero or non-finite (Inf/NaN)
 *   TC_LA_BAD_ARG (2)   NULL pointer, negative size, too small leading dimension,
 *                       or (solves) a pivot index out of range
 * Indices (i, j, ipiv, perm) are 0-based.
 *
 * Banded LU (tc_gb_*): LAPACK dgbtf2/dgbtrs algorithm (right-looking, unblocked,
 * partial pivoting with row interchanges inside the band).  Storage is LAPACK's
 * "AB" band format: column-major, ldab >= 2*kl+ku+1 rows, element A(i,j) at
 *     ab[(kl+ku+i-j) + j*ldab]   for max(0, j-ku) <= i <= min(n-1, j+kl).
 * Rows 0..kl-1 of ab are workspace for the fill-in of the interchanges; the
 * factorization zeroes the parts it uses, so they need no initialisation, but
 * every in-band entry of A must be set (memset(ab, 0, ...) then tc_gb_set/add
 * is the usual way).  On success ab holds U (upper band of width kl+ku, in
 * rows 0..kl+ku) and the multipliers of L (rows kl+ku+1..2*kl+ku), and ipiv[j]
 * is the row interchanged with row j at step j (j <= ipiv[j] <= min(n-1, j+kl);
 * 0-based, i.e. LAPACK's IPIV minus one).  The *_ld functions are the same
 * algorithm in long double storage and arithmetic.
 *
 * Dense LU (tc_dense_*): partial pivoting for small systems (n up to ~32),
 * row-major A (n x n, lda = n), A(i,j) at A[i*n + j].  On success A holds the
 * unit lower L below the diagonal and U on and above it, and perm[k] is the row
 * interchanged with row k at step k (same convention as ipiv).
 */
#ifndef TC_LINALG_H
#define TC_LINALG_H

#ifdef __cplusplus
extern "C" {
#endif

#define TC_LA_OK 0
#define TC_LA_SINGULAR 1
#define TC_LA_BAD_ARG 2

/* A(i,j) = value in band storage; the caller guarantees (i,j) lies in the band. */
void tc_gb_set(double *ab, int ldab, int kl, int ku, int i, int j, double value);
/* A(i,j) += value in band storage; the caller guarantees (i,j) lies in the band. */
void tc_gb_add(double *ab, int ldab, int kl, int ku, int i, int j, double value);
/* LU factorization P A = L U of the n x n band matrix in ab (overwritten), pivots in ipiv[n]. */
int tc_gb_factor(int n, int kl, int ku, double *ab, int ldab, int *ipiv);
/* Solves A X = B with the factors of tc_gb_factor; b is column-major n x nrhs (ldb >= max(1,n)), overwritten by X. */
int tc_gb_solve(int n, int kl, int ku, const double *ab, int ldab, const int *ipiv,
                int nrhs, double *b, int ldb);

/* long double versions of the four functions above (identical algorithm). */
void tc_gb_set_ld(long double *ab, int ldab, int kl, int ku, int i, int j, long double value);
void tc_gb_add_ld(long double *ab, int ldab, int kl, int ku, int i, int j, long double value);
int tc_gb_factor_ld(int n, int kl, int ku, long double *ab, int ldab, int *ipiv);
int tc_gb_solve_ld(int n, int kl, int ku, const long double *ab, int ldab, const int *ipiv,
                   int nrhs, long double *b, int ldb);

/* LU factorization P A = L U of the row-major n x n matrix A (overwritten), interchanges in perm[n]. */
int tc_dense_factor(int n, double *A, int *perm);
/* Solves A x = b with the factors of tc_dense_factor; b[n] is overwritten by x. */
int tc_dense_lu_solve(int n, const double *A, const int *perm, double *b);
/* tc_dense_factor then tc_dense_lu_solve: A is overwritten by its factors, b by x, perm is workspace[n]. */
int tc_dense_solve(int n, double *A, double *b, int *perm);
/* Crude conditioning indicator min|U_ii| / max|U_ii| of factors from tc_dense_factor: in [0, 1],
 * small means nearly singular, but it is NOT an estimate of 1/cond(A) (it can be 1 for a badly
 * conditioned matrix); 0 if a U_ii is zero or non-finite, -1 for n < 1 or LU == NULL. */
double tc_dense_rcond_estimate(int n, const double *LU);

#ifdef __cplusplus
}
#endif

#endif /* TC_LINALG_H */
