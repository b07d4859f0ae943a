"""The C linear algebra of tirecasadi/csrc/tc_linalg.c (banded and dense LU), against numpy/scipy.

The library is compiled from source into a temporary directory and called with ctypes."""
import ctypes
import shutil
import subprocess
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg
from scipy.linalg import lapack

SRC = Path(__file__).resolve().parent.parent / "tirecasadi" / "csrc" / "tc_linalg.c"
EPS = np.finfo(float).eps
LD = np.longdouble
VP, I = ctypes.c_void_p, ctypes.c_int
# A real extended long double on this platform (x86-64: 80-bit, 64-bit mantissa), same layout as numpy's
HAVE_LD = (np.finfo(LD).eps < 1e-18 and ctypes.sizeof(ctypes.c_longdouble) == np.dtype(LD).itemsize)


@pytest.fixture(scope="module")
def lib(tmp_path_factory):
    cc = shutil.which("cc")
    if cc is None:
        pytest.skip("no C compiler")
    so = tmp_path_factory.mktemp("tc_linalg") / "libtc_linalg.so"
    subprocess.run([cc, "-O2", "-fPIC", "-shared", str(SRC), "-o", str(so)], check=True,
                   capture_output=True, text=True)
    L = ctypes.CDLL(str(so))
    for suffix, real in (("", ctypes.c_double), ("_ld", ctypes.c_longdouble)):
        for name in ("tc_gb_set", "tc_gb_add"):
            f = getattr(L, name + suffix)
            f.argtypes, f.restype = [VP, I, I, I, I, I, real], None
        f = getattr(L, "tc_gb_factor" + suffix)
        f.argtypes, f.restype = [I, I, I, VP, I, VP], I
        f = getattr(L, "tc_gb_solve" + suffix)
        f.argtypes, f.restype = [I, I, I, VP, I, VP, I, VP, I], I
    L.tc_dense_factor.argtypes, L.tc_dense_factor.restype = [I, VP, VP], I
    L.tc_dense_lu_solve.argtypes, L.tc_dense_lu_solve.restype = [I, VP, VP, VP], I
    L.tc_dense_solve.argtypes, L.tc_dense_solve.restype = [I, VP, VP, VP], I
    L.tc_dense_rcond_estimate.argtypes, L.tc_dense_rcond_estimate.restype = [I, VP], ctypes.c_double
    return L


def p(a):
    """Data pointer of a numpy array (None -> NULL)."""
    return None if a is None else a.ctypes.data


def to_band(A, kl, ku, ldab=None, dtype=float, fill=np.nan):
    """LAPACK band storage of A: column-major (ldab, n), A[i, j] at row kl+ku+i-j of column j.
    Everything that is not an in-band entry (the kl fill-in rows, the unused corners, the padding
    rows of ldab) is `fill`, NaN by default, so a read of an uninitialised position shows up."""
    n = A.shape[0]
    ab = np.full((ldab or 2 * kl + ku + 1, n), fill, dtype=dtype, order="F")
    for j in range(n):
        i = np.arange(max(0, j - ku), min(n, j + kl + 1))
        ab[kl + ku + i - j, j] = A[i, j]
    return ab


def valid_factor_positions(n, kl, ku):
    """Mask of the storage positions that hold U (kl+ku superdiagonals) or L after factoring."""
    kv = kl + ku
    r, j = np.meshgrid(np.arange(2 * kl + ku + 1), np.arange(n), indexing="ij")
    i = r - kv + j
    return (i >= 0) & (i <= n - 1)


def band_noise(n, kl, ku, rng, scale=1.0):
    """scale * standard normal entries in the (kl, ku) band, zero outside."""
    A = scale * rng.standard_normal((n, n))
    i, j = np.indices((n, n))
    A[(j - i > ku) | (i - j > kl)] = 0.0
    return A


def random_band(n, kl, ku, rng, zero_diagonal=False):
    """A random, well-conditioned (kl, ku) band matrix (cond(A) <~ 1e4 even for n = 333).

    Plain Gaussian band matrices with kl != ku have condition numbers growing exponentially
    with n (1e16 at n = 333), which would make any accuracy check vacuous, so:
    - default: Gaussian band + 2 sign(a_ii) on the diagonal; partial pivoting still
      interchanges rows at some steps (up to ~40% of them at n = 333);
    - zero_diagonal (needs kl, ku >= 1): A = P M + E with M a diagonally dominant band of
      width (kl-1, ku-1) with M[2k+1, 2k] = M[2k, 2k+1] = 0, P swapping rows 2k and 2k+1, and E
      Gaussian (kl, ku) noise with zero diagonal.  Then diag(A) = 0 (except a_{n-1,n-1} for odd
      n: a zero-diagonal tridiagonal matrix of odd order is singular), cond(A) = O(1..10),
      every even step must interchange, and the fill-in rows of the band are used."""
    A = band_noise(n, kl, ku, rng)
    if not zero_diagonal:
        d = A.diagonal()
        return A + np.diag(2.0 * np.where(d < 0, -1.0, 1.0))
    assert kl >= 1 and ku >= 1
    M = band_noise(n, kl - 1, ku - 1, rng)
    e = np.arange(0, n - 1, 2)
    M[e + 1, e] = M[e, e + 1] = 0.0
    np.fill_diagonal(M, rng.choice([-1.0, 1.0], n) * (kl + ku + 1) * (1.0 + rng.random(n)))
    perm = np.arange(n)
    perm[e], perm[e + 1] = e + 1, e
    E = A
    np.fill_diagonal(E, 0.0)
    A = M[perm] + E
    assert np.all(A.diagonal()[: n - n % 2] == 0.0)
    return A


def gb_factor_solve(lib, A, kl, ku, B, ld=False, ldab=None, ldb=None):
    """Factor and solve with the C band LU; returns (factor status, solve status, X, ab, ipiv)."""
    n = A.shape[0]
    dtype = LD if ld else float
    sfx = "_ld" if ld else ""
    ab = to_band(A, kl, ku, ldab=ldab, dtype=dtype)
    ipiv = np.full(max(n, 1), -7, dtype=np.intc)
    B = np.asarray(B).reshape(n, -1)
    nrhs = B.shape[1]
    ldb = ldb or max(n, 1)
    b = np.full((ldb, nrhs), np.nan, dtype=dtype, order="F")
    b[:n] = B
    sf = getattr(lib, "tc_gb_factor" + sfx)(n, kl, ku, p(ab), ab.shape[0], p(ipiv))
    ss = getattr(lib, "tc_gb_solve" + sfx)(n, kl, ku, p(ab), ab.shape[0], p(ipiv), nrhs, p(b), ldb) \
        if sf == 0 else None
    return sf, ss, b[:n], ab, ipiv[:n]


BANDS = [(0, 0), (1, 1), (3, 5), (6, 6), (5, 2)]
# a zero diagonal needs a row to pivot with below (kl >= 1) and is singular when kl or ku is 0
# (triangular) or n == 1
BAND_CASES = [(n, kl, ku, zd) for n in (1, 2, 5, 40, 333) for kl, ku in BANDS for zd in (False, True)
              if not zd or (kl >= 1 and ku >= 1 and n >= 2)]


@pytest.mark.parametrize("ld", [False, True], ids=["double", "longdouble"])
@pytest.mark.parametrize("nrhs", [1, 3])
@pytest.mark.parametrize("n,kl,ku,zero_diagonal", BAND_CASES)
def test_band_solve_matches_numpy(lib, n, kl, ku, zero_diagonal, nrhs, ld):
    rng = np.random.default_rng(1000 * n + 100 * kl + 10 * ku + zero_diagonal)
    A = random_band(n, kl, ku, rng, zero_diagonal)
    B = rng.standard_normal((n, nrhs))
    sf, ss, X, ab, ipiv = gb_factor_solve(lib, A, kl, ku, B, ld=ld)
    assert (sf, ss) == (0, 0)
    Xref = np.linalg.solve(A, B)
    cond = np.linalg.cond(A)
    assert cond < 1e6          # so that the bound below is far from vacuous
    # Both LU solves are backward stable: each computed x solves (A + E) x = b with
    # ||E|| <= c(n) * g * eps * ||A|| (g = pivot growth, small for these matrices), so each is
    # within about cond(A) * c(n) * g * eps of the exact solution.  1e3 covers c(n) * g for
    # n <= 333 and the two errors adding up; an indexing, pivoting or fill-in bug gives O(1) errors.
    for k in range(nrhs):
        err = np.linalg.norm(X[:, k].astype(float) - Xref[:, k])
        assert err <= 1e3 * EPS * cond * np.linalg.norm(Xref[:, k]), (err, cond)
    if zero_diagonal:
        assert np.any(ipiv != np.arange(n)), "the zero diagonal must force row interchanges"
    if not ld:
        # same algorithm as LAPACK dgbtrf (unblocked dgbtf2 for kl < block size): same pivots
        # (scipy's ipiv is 0-based too) and the same factors up to rounding
        lu, ipiv_ref, info = lapack.dgbtrf(to_band(A, kl, ku, fill=0.0), kl, ku)
        assert info == 0
        assert np.array_equal(ipiv, ipiv_ref)
        m = valid_factor_positions(n, kl, ku)
        assert np.allclose(ab[m], lu[m], rtol=1e-10, atol=1e-10 * np.abs(lu[m]).max())


def test_band_kl_wider_than_matrix_and_padded_leading_dimensions(lib):
    # kl, ku >= n (band covers the whole matrix), ldab and ldb larger than needed
    rng = np.random.default_rng(7)
    n, kl, ku = 4, 6, 5
    A = rng.standard_normal((n, n))
    A[0, 0] = 0.0
    B = rng.standard_normal((n, 2))
    for ld in (False, True):
        sf, ss, X, ab, ipiv = gb_factor_solve(lib, A, kl, ku, B, ld=ld, ldab=2 * kl + ku + 4, ldb=n + 3)
        assert (sf, ss) == (0, 0)
        assert np.allclose(X.astype(float), np.linalg.solve(A, B), rtol=0, atol=1e3 * EPS * np.linalg.cond(A))
        assert ipiv[0] != 0


def test_band_permutation_exact(lib):
    # zero diagonal, both steps interchange; with dyadic entries every operation is exact:
    # P A = [[4,0,1],[0,8,1],[0,2,0]], L(2,1) = 1/4, U(2,2) = -1/4, x = (3/4, 1/2, -1)
    A = np.array([[0.0, 2.0, 0.0], [4.0, 0.0, 1.0], [0.0, 8.0, 1.0]])
    b = np.array([1.0, 2.0, 3.0])
    for ld in (False, True):
        sf, ss, x, ab, ipiv = gb_factor_solve(lib, A, 1, 1, b, ld=ld)
        assert (sf, ss) == (0, 0)
        assert np.array_equal(ipiv, [1, 2, 2])
        assert np.array_equal(x[:, 0], [0.75, 0.5, -1.0])


@pytest.mark.parametrize("ld", [False, True], ids=["double", "longdouble"])
def test_band_set_add(lib, ld):
    rng = np.random.default_rng(3)
    n, kl, ku = 7, 2, 3
    A = random_band(n, kl, ku, rng)
    dtype, sfx = (LD, "_ld") if ld else (float, "")
    set_, add = getattr(lib, "tc_gb_set" + sfx), getattr(lib, "tc_gb_add" + sfx)
    ldab = 2 * kl + ku + 2
    ab = np.zeros((ldab, n), dtype=dtype, order="F")
    for j in range(n):
        for i in range(max(0, j - ku), min(n, j + kl + 1)):
            set_(p(ab), ldab, kl, ku, i, j, 0.5 * A[i, j])    # halves: exact in any precision
            add(p(ab), ldab, kl, ku, i, j, 0.5 * A[i, j])
            add(p(ab), ldab, kl, ku, i, j, 0.0)
    assert np.array_equal(ab, to_band(A, kl, ku, ldab=ldab, dtype=dtype, fill=0.0))


def sixth_difference(n, shift):
    """-(6th difference) stencil [-1, 6, -15, 20, -15, 6, -1] (SPD, eigenvalues in (0, 64),
    the smallest ~ (pi/n)^6) plus shift * I: cond ~ 64 / shift for shift >> (pi/n)^6."""
    A = np.zeros((n, n))
    for off, c in zip(range(-3, 4), (-1.0, 6.0, -15.0, 20.0, -15.0, 6.0, -1.0)):
        A += c * np.eye(n, k=off)
    return A + shift * np.eye(n)


def exact_residual_inf(A, b, x, kl, ku):
    """||b - A x||_inf in exact rational arithmetic (A, b, x converted exactly)."""
    n = len(b)
    xf = [Fraction(*LD(v).as_integer_ratio()) for v in x]
    worst = Fraction(0)
    for i in range(n):
        s = Fraction(b[i])
        for j in range(max(0, i - kl), min(n, i + ku + 1)):
            s -= Fraction(A[i, j]) * xf[j]
        worst = max(worst, abs(s))
    return float(worst)


@pytest.mark.skipif(not HAVE_LD, reason="long double is not an extended type here")
def test_long_double_is_extended_precision(lib):
    n, kl, ku = 400, 3, 3
    A = sixth_difference(n, 2.0 ** -30)          # integer entries + a dyadic shift: exact
    cond = np.linalg.cond(A)
    assert 1e10 < cond < 1e12
    x_true = np.random.default_rng(11).integers(-8, 9, n).astype(float)
    b = A @ x_true                                # exact: integers + multiples of 2^-30
    assert np.array_equal(b, A.astype(LD) @ x_true.astype(LD))
    sf, ss, xd, _, _ = gb_factor_solve(lib, A, kl, ku, b, ld=False)
    sf2, ss2, xl, _, _ = gb_factor_solve(lib, A, kl, ku, b, ld=True)
    assert (sf, ss, sf2, ss2) == (0, 0, 0, 0)
    xd, xl = xd[:, 0], xl[:, 0]
    assert xl.dtype == LD
    # residuals computed exactly: a backward-stable solve gives ~ eps * ||A|| * ||x||, so the
    # long double one must be smaller by about eps_double / eps_longdouble = 2048
    rd = exact_residual_inf(A, b, xd, kl, ku)
    rl = exact_residual_inf(A, b, xl, kl, ku)
    scale = 64 * np.abs(x_true).max()
    assert rd < 1e3 * EPS * scale
    assert rl < rd / 100, (rl, rd)
    # forward errors ~ cond * eps of each precision: also ~2048 apart, and the double one is large
    ed = np.abs(xd - x_true).max()
    el = float(np.abs(xl - x_true.astype(LD)).max())
    assert 1e-10 < ed < 1e3 * EPS * cond * 8
    assert el < ed / 100, (el, ed)


@pytest.mark.parametrize("ld", [False, True], ids=["double", "longdouble"])
def test_band_singular(lib, ld):
    rng = np.random.default_rng(5)
    for n, kl, ku, col in [(6, 1, 1, 2), (6, 0, 0, 5), (40, 3, 5, 0), (40, 5, 2, 39), (1, 0, 0, 0)]:
        A = random_band(n, kl, ku, rng)
        A[:, col] = 0.0                                    # zero column
        assert gb_factor_solve(lib, A, kl, ku, np.ones(n), ld=ld)[0] == 1
    # exactly singular only after elimination: row 1 = 2 * row 0 (pivot on 2, then 2 - 0.5*4 = 0)
    assert gb_factor_solve(lib, np.array([[1.0, 2.0], [2.0, 4.0]]), 1, 1, np.ones(2), ld=ld)[0] == 1
    # non-finite pivot candidates
    for bad in (np.nan, np.inf, -np.inf):
        A = random_band(5, 1, 1, rng)
        A[3, 2] = bad
        assert gb_factor_solve(lib, A, 1, 1, np.ones(5), ld=ld)[0] == 1
        # lower bidiagonal: a non-finite multiplier here never reaches a later pivot through the
        # update, so it must be caught by the pivot search itself (a NaN compares false with >)
        A = random_band(5, 1, 0, rng)
        A[4, 3] = bad
        assert gb_factor_solve(lib, A, 1, 0, np.ones(5), ld=ld)[0] == 1


@pytest.mark.parametrize("ld", [False, True], ids=["double", "longdouble"])
def test_band_bad_arguments(lib, ld):
    dtype, sfx = (LD, "_ld") if ld else (float, "")
    factor, solve = getattr(lib, "tc_gb_factor" + sfx), getattr(lib, "tc_gb_solve" + sfx)
    n, kl, ku = 5, 1, 2
    ldab = 2 * kl + ku + 1
    A = random_band(n, kl, ku, np.random.default_rng(9)) + 4 * np.eye(n)
    ab = to_band(A, kl, ku, dtype=dtype)
    ipiv = np.zeros(n, dtype=np.intc)
    b = np.ones(n, dtype=dtype)
    assert factor(n, kl, ku, None, ldab, p(ipiv)) == 2
    assert factor(n, kl, ku, p(ab), ldab, None) == 2
    assert factor(-1, kl, ku, p(ab), ldab, p(ipiv)) == 2
    assert factor(n, -1, ku, p(ab), ldab, p(ipiv)) == 2
    assert factor(n, kl, -1, p(ab), ldab, p(ipiv)) == 2
    assert factor(n, kl, ku, p(ab), ldab - 1, p(ipiv)) == 2
    assert factor(0, kl, ku, p(ab), ldab, p(ipiv)) == 0
    assert np.array_equal(ab, to_band(A, kl, ku, dtype=dtype), equal_nan=True)  # untouched so far
    assert factor(n, kl, ku, p(ab), ldab, p(ipiv)) == 0
    assert solve(n, kl, ku, None, ldab, p(ipiv), 1, p(b), n) == 2
    assert solve(n, kl, ku, p(ab), ldab, None, 1, p(b), n) == 2
    assert solve(n, kl, ku, p(ab), ldab, p(ipiv), 1, None, n) == 2
    assert solve(-1, kl, ku, p(ab), ldab, p(ipiv), 1, p(b), n) == 2
    assert solve(n, -1, ku, p(ab), ldab, p(ipiv), 1, p(b), n) == 2
    assert solve(n, kl, -1, p(ab), ldab, p(ipiv), 1, p(b), n) == 2
    assert solve(n, kl, ku, p(ab), ldab, p(ipiv), -1, p(b), n) == 2
    assert solve(n, kl, ku, p(ab), ldab - 1, p(ipiv), 1, p(b), n) == 2
    assert solve(n, kl, ku, p(ab), ldab, p(ipiv), 1, p(b), n - 1) == 2
    bad = ipiv.copy()
    bad[1] = 1 + kl + 1                                   # interchange outside the band
    assert solve(n, kl, ku, p(ab), ldab, p(bad), 1, p(b), n) == 2
    assert np.all(b == 1)                                 # b untouched by the failed calls
    assert solve(n, kl, ku, p(ab), ldab, p(ipiv), 0, p(b), n) == 0
    assert solve(n, kl, ku, p(ab), ldab, p(ipiv), 1, p(b), n) == 0
    assert np.allclose(b.astype(float), np.linalg.solve(A, np.ones(n)), rtol=1e-13, atol=0)


# ---------------------------------------------------------------------------------------------
# dense LU

def dense_solve(lib, A, b):
    n = A.shape[0]
    LU = np.ascontiguousarray(A, dtype=float).copy()     # row-major
    x = np.array(b, dtype=float)
    perm = np.full(n, -7, dtype=np.intc)
    status = lib.tc_dense_solve(n, p(LU), p(x), p(perm))
    return status, x, LU, perm


@pytest.mark.parametrize("n", [1, 9, 20, 32])
def test_dense_random(lib, n):
    rng = np.random.default_rng(n)
    A = rng.standard_normal((n, n))
    b = rng.standard_normal(n)
    status, x, LU, perm = dense_solve(lib, A, b)
    assert status == 0
    xref = np.linalg.solve(A, b)
    # backward-stable LU vs backward-stable LAPACK solve: see test_band_solve_matches_numpy
    assert np.linalg.norm(x - xref) <= 1e3 * EPS * np.linalg.cond(A) * np.linalg.norm(xref)
    lu_ref, piv_ref = scipy.linalg.lu_factor(A)          # same convention: 0-based interchanges
    assert np.array_equal(perm, piv_ref)
    assert np.allclose(LU, lu_ref, rtol=1e-10, atol=1e-10 * np.abs(lu_ref).max())
    # the separate factor / solve entry points give the same, for a second right-hand side
    c = rng.standard_normal(n)
    LU2, perm2, y = A.copy(), np.zeros(n, dtype=np.intc), c.copy()
    assert lib.tc_dense_factor(n, p(LU2), p(perm2)) == 0
    assert lib.tc_dense_lu_solve(n, p(LU2), p(perm2), p(y)) == 0
    assert np.array_equal(LU2, LU) and np.array_equal(perm2, perm)
    assert np.linalg.norm(y - np.linalg.solve(A, c)) <= 1e3 * EPS * np.linalg.cond(A) * np.linalg.norm(y)


def test_dense_needs_pivoting(lib):
    A = np.array([[0.0, 1.0], [1.0, 0.0]])
    status, x, _, perm = dense_solve(lib, A, [3.0, 5.0])
    assert status == 0 and list(perm) == [1, 1] and list(x) == [5.0, 3.0]
    rng = np.random.default_rng(2)
    A = rng.standard_normal((9, 9))
    A[0, 0] = 0.0
    b = rng.standard_normal(9)
    status, x, _, perm = dense_solve(lib, A, b)
    assert status == 0 and perm[0] != 0
    assert np.linalg.norm(x - np.linalg.solve(A, b)) <= 1e3 * EPS * np.linalg.cond(A) * np.linalg.norm(x)


def test_dense_singular_and_rcond(lib):
    rng = np.random.default_rng(4)
    A = rng.standard_normal((9, 9))
    A[:, 4] = 0.0
    singular = [A, np.array([[1.0, 2.0], [2.0, 4.0]]), np.zeros((1, 1))]
    for bad, (i, j) in [(np.nan, (2, 1)), (np.inf, (4, 3)), (np.nan, (4, 3)), (-np.inf, (0, 0))]:
        A = rng.standard_normal((5, 5))
        A[i, j] = bad
        singular.append(A)
    for A in singular:
        n = A.shape[0]
        assert dense_solve(lib, A, np.ones(n))[0] == 1
        LU, perm = A.copy(), np.zeros(n, dtype=np.intc)
        assert lib.tc_dense_factor(n, p(LU), p(perm)) == 1     # detected by the factorization itself
    # rcond indicator
    status, _, LU, _ = dense_solve(lib, np.eye(6), np.ones(6))
    assert status == 0 and lib.tc_dense_rcond_estimate(6, p(LU)) == 1.0
    A = rng.standard_normal((20, 20))
    A[:, -1] = A[:, 0] + 1e-12 * rng.standard_normal(20)   # nearly dependent columns
    status, _, LU, _ = dense_solve(lib, A, np.ones(20))
    r = lib.tc_dense_rcond_estimate(20, p(LU))
    assert status == 0 and 0 < r < 1e-9
    assert lib.tc_dense_rcond_estimate(20, p(np.linalg.qr(rng.standard_normal((20, 20)))[0])) > 1e-3
    assert lib.tc_dense_rcond_estimate(0, p(LU)) == -1.0
    assert lib.tc_dense_rcond_estimate(3, None) == -1.0


def test_dense_bad_arguments(lib):
    A = np.eye(3) * 2
    b, perm = np.ones(3), np.zeros(3, dtype=np.intc)
    assert lib.tc_dense_solve(3, None, p(b), p(perm)) == 2
    assert lib.tc_dense_solve(3, p(A), None, p(perm)) == 2
    assert lib.tc_dense_solve(3, p(A), p(b), None) == 2
    assert lib.tc_dense_solve(-1, p(A), p(b), p(perm)) == 2
    assert np.array_equal(A, np.eye(3) * 2) and np.all(b == 1)
    assert lib.tc_dense_factor(3, p(A), p(perm)) == 0
    assert lib.tc_dense_lu_solve(3, p(A), p(np.array([0, 5, 2], dtype=np.intc)), p(b)) == 2
    assert lib.tc_dense_lu_solve(3, p(A), p(perm), p(b)) == 0 and np.all(b == 0.5)
    assert lib.tc_dense_solve(0, p(A), p(b), p(perm)) == 0


def test_compiles_without_warnings(tmp_path):
    cc = shutil.which("cc")
    if cc is None:
        pytest.skip("no C compiler")
    r = subprocess.run([cc, "-std=c99", "-Wall", "-Wextra", "-pedantic", "-O2", "-fPIC", "-c", str(SRC),
                        "-o", str(tmp_path / "tc_linalg.o")], capture_output=True, text=True)
    assert r.returncode == 0 and r.stderr == "", r.stderr
