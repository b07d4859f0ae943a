"""Independent finite-element reference solver for the contact belt (plate) problem.

This module is written from the equations of the problem statement alone; it imports nothing
from ``tirecasadi`` or ``derive/``.  It is a cross-check of the Galerkin (series) solution.

What is solved (SI units)
-------------------------
Domain: the trapezoid  Omega = {-b/2 <= x <= b/2, |y| <= ybar(x)},  ybar(x) = c - t x,
t = tan(beta).  Unknowns: the deflection w(x, y) (positive away from the road) and the two
scalars omega1 [m], omega2 [rad].  w = dw/dn = 0 on the oblique sides y = +-ybar(x); the edges
x = -+b/2 ("edge 1", "edge 2") are free.  With

    q_lin = K_m (omega1 + omega2 x - w) + C_m V w_y,
    q     = q_lin                (foundation "bilateral")
    q     = max(q_lin, 0)        (foundation "tensionless"),

the weak form, for all v clamped like w, is

    int [D_xx w_xx v_xx + D_xy (w_xx v_yy + w_yy v_xx) + D_yy w_yy v_yy + 4 D_ss w_xy v_xy
         + N_x w_x v_x + N_xy (w_x v_y + w_y v_x) + (N_y(x) - rho V^2) w_y v_y] dA
    - int q v dA + int p v dA + sum_i int g_i(y) v(x_i, y) dy = 0,

N_y = N_y0 + N_B x, N_xy = -GA_H (y - y^3 / (3 ybar^2)),
g_i = 0.5 cos_alpha Kr(xi_i) xi_i, xi_i = (ybar_i^2 - y^2)/(2a) + zeta,
Kr = K_r0 (1 - kappa_r tanh(xi/xi_s)), closed by the two global rows

    (56)  int q dA = W,
    (60)  int x q dA - p int x dA + M_ext = 0.

Discretisation
--------------
* Element: the Argyris triangle (``skfem.ElementTriArgyris``): quintic, C1-conforming (C2 at
  the vertices), so the Kirchhoff form is discretised without consistency error.  Morley was
  rejected: it is nonconforming with only O(h) energy / O(h^2) L2 accuracy, and the pressure
  contains C_m V w_y, i.e. a gradient, that Morley gets only to O(h); reaching 0.5 % of p
  would take a very fine mesh.
* Clamped oblique sides with Argyris: on a boundary vertex, w = w_x = w_y = 0 and of the
  Hessian only the normal-normal part survives (w_tt = w_nt = 0), i.e. H = s n n^T with one free
  scalar s; the facet normal-derivative dofs on the side are 0.  This is imposed exactly by a
  sparse change of basis u = T z (no penalty, no Lagrange multiplier).
* Mesh: a structured "union-jack" triangulation of the square [-1, 1]^2 (each quadrant's
  diagonals point at the centre, so the mesh is symmetric about both axes and a symmetric
  problem gives a symmetric discrete solution to round-off), mapped by x = b/2 X,
  y = ybar(x) Y.  The sides are straight, so the triangulation is exact.  Level k has
  n = 4 * 2**k cells per direction (level 3: 2048 triangles, 9278 unknowns, ~4 s).  The X and
  Y lines are power-graded towards +-1 (``grading`` mu = 2 by default, i.e. towards the
  corners and the clamped-side boundary layers); mu = 1 is uniform.
* The mesh coordinates are the physical ones divided by L = b/2 (isotropic scaling, so normal
  directions are unchanged): skfem's ElementGlobal inverts a monomial Vandermonde matrix per
  element, which is badly conditioned in metres.
* Quadrature: degree ``intorder`` (default 10: exact for the quintic mass matrix on an affine
  triangle); the edge loads with a 1-D rule of degree ``edge_intorder`` (default 14).
* Tensionless: the contact indicator chi = [q_lin > 0] is taken at the cell quadrature points
  (the integrals of q and of q v become sums over the active points only); a semi-smooth
  Newton / primal active-set iteration starts from the bilateral solution and stops when the
  active set repeats the previous one exactly; a return to an older set (cycling) or an empty
  set raises ``RuntimeError``.

Orders (measured, see tests/test_fe.py and ``convergence_study``)
-----------------------------------------------------------------
Quintic Argyris on a smooth solution would give O(h^6) for w and O(h^5) for w_y; on the
smooth manufactured solution of tests/test_fe.py the level-2 error is already ~1e-5 p.  The
plate problem itself is not smooth: the clamped/free corners of the patch carry corner
singularities (with the strong orthotropy D_xx/D_yy ~ 27 the oblique corners of the cambered
patch are effectively very obtuse/acute) and, for "tensionless", the contact line is a kink
of q.  Measured max-norm order of the pressure over the whole patch, graded mesh, levels
1-4: 1.7 - 2.3 (bilateral and tensionless, 0 and 2 deg); omega1, omega2: ~1.6 - 1.9.
Differences level 3 -> 4 are < 80 Pa (0.05 % of p = 1.8e5 Pa) for all cases tried, so
level 3 alone is well inside the 0.5 % aim.  ``NOMINAL_ORDER`` (conservative 1.6) is used by
the Richardson extrapolation of ``converged_pressure`` when only two levels are given; the
error estimate returned there is the Richardson one, not a bound.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from skfem import (BilinearForm, CellBasis, FacetBasis, LinearForm, MeshTri, asm)
from skfem.element import ElementTriArgyris

PRM_KEYS = ("b", "c", "tan_beta", "a", "D_xx", "D_yy", "D_xy", "D_ss", "N_x", "N_y0", "N_B",
            "GA_H", "rho", "V", "K_m", "C_m", "p", "W", "cos_alpha", "zeta", "K_r0", "kappa_r",
            "xi_s", "M_ext")

# measured max-norm convergence order of the pressure on the patch with the default graded mesh
# (levels 1-4, typical 0 and 2 deg data, both foundations: 1.6 ... 2.0; limited by the
# clamped/free corner singularities, not by the quintic element) -- used when fewer than three
# levels are available to estimate it
NOMINAL_ORDER = 1.6

_N_DOF_VERTEX = ("u", "u_x", "u_y", "u_xx", "u_xy", "u_yy")


def _check_prm(prm):
    missing = [k for k in PRM_KEYS if k not in prm]
    extra = [k for k in prm if k not in PRM_KEYS]
    if missing or extra:
        raise KeyError(f"prm keys: missing {missing}, unexpected {extra}")
    P = {k: float(prm[k]) for k in PRM_KEYS}
    b, c, t = P["b"], P["c"], P["tan_beta"]
    if not (b > 0 and c - abs(t) * b / 2 > 0):
        raise ValueError("need b > 0 and ybar(x) = c - t x > 0 on the whole width")
    return P


def ybar_of(P, x):
    return P["c"] - P["tan_beta"] * x


def patch_integrals(P):
    """Exact area and first moment int x dA of the trapezoid."""
    b, c, t = P["b"], P["c"], P["tan_beta"]
    return 2.0 * c * b, -t * b ** 3 / 6.0


def _graded(n, mu, theta=0.5):
    """n+1 points on [-1, 1], symmetric, clustered towards +-1.

    X(s) = (1 - theta) s + theta sign(s) (1 - (1 - |s|)^mu) on a uniform s; mu = 1 is uniform.
    Near the ends the spacing is ~ theta h^mu: a power grading towards the corners of the
    patch, where the clamped/free corner singularities sit."""
    s = np.linspace(-1.0, 1.0, n + 1)
    if mu == 1:
        return s
    g = np.sign(s) * (1.0 - (1.0 - np.abs(s)) ** mu)
    out = (1 - theta) * s + theta * g
    out[0], out[-1] = -1.0, 1.0
    out[n // 2] = 0.0
    return out


def build_mesh(P, nx, ny, grading=1.0, theta=0.5):
    """Union-jack triangulation of the trapezoid, in coordinates scaled by L = b/2.

    Returns (mesh, L, vertex index grid (nx+1, ny+1), locator data (X, Y, cell triangles))."""
    if nx % 2 or ny % 2:
        raise ValueError("nx, ny must be even (symmetric mesh)")
    L = P["b"] / 2
    X = _graded(nx, grading, theta)
    Y = _graded(ny, grading, theta)
    XX, YY = np.meshgrid(X, Y, indexing="ij")
    x = L * XX
    y = ybar_of(P, x) * YY
    p = np.vstack([x.ravel(), y.ravel()]) / L
    idx = np.arange((nx + 1) * (ny + 1)).reshape(nx + 1, ny + 1)
    tris = []
    for i in range(nx):
        for j in range(ny):
            a, b_, c_, d = idx[i, j], idx[i + 1, j], idx[i + 1, j + 1], idx[i, j + 1]
            xc = X[i] + X[i + 1]
            yc = Y[j] + Y[j + 1]
            if xc * yc > 0:  # diagonal a-c ("/" in quadrants I and III)
                tris += [(a, b_, c_), (a, c_, d)]
            else:            # diagonal b-d
                tris += [(a, b_, d), (b_, c_, d)]
    t = np.array(tris, dtype=np.int64).T
    cell_tris = np.arange(t.shape[1]).reshape(nx, ny, 2)
    return MeshTri(p, t), L, idx, (X, Y, cell_tris)


@dataclasses.dataclass
class FESolution:
    """Result of :func:`solve_plate`.

    omega1 [m], omega2 [rad]; ``pressure(x, y)`` and ``deflection(x, y)`` are vectorised (any
    broadcastable shapes, metres); ``pressure`` is q (clipped for "tensionless") and 0 outside
    the trapezoid.  ``h`` is the largest cell diameter [m], ``n_dofs`` the number of free
    unknowns (w dofs after the clamping + 2)."""

    prm: dict
    foundation: str
    level: int
    omega1: float
    omega2: float
    h: float
    n_dofs: int
    n_elements: int
    active_set_iterations: int
    wall_time: float
    _basis: object = dataclasses.field(repr=False)
    _u: np.ndarray = dataclasses.field(repr=False)
    _L: float = dataclasses.field(repr=False)
    _locator: tuple = dataclasses.field(repr=False)

    # --- point evaluation -------------------------------------------------------------
    def _fields(self, x, y):
        P = self.prm
        x, y = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float))
        shape = x.shape
        x, y = x.ravel(), y.ravel()
        yb = ybar_of(P, x)
        tol = 1e-12 * P["b"]
        inside = (np.abs(x) <= P["b"] / 2 + tol) & (np.abs(y) <= yb + tol)
        w = np.zeros(x.shape)
        wy = np.zeros(x.shape)
        if inside.any():
            xs = np.clip(x[inside], -P["b"] / 2, P["b"] / 2)
            ybs = ybar_of(P, xs)
            ys = np.clip(y[inside], -ybs, ybs)
            basis, L = self._basis, self._L
            pts = np.vstack([xs, ys]) / L
            mapping, elem = basis.mapping, basis.elem
            cells, Xr = _locate(self._locator, mapping, P, xs, ys, L)
            vals = np.zeros(len(cells))
            grads = np.zeros(len(cells))
            for k in range(basis.Nbfun):
                f = elem.gbasis(mapping, Xr, k, tind=cells)[0]
                coef = self._u[basis.element_dofs[k, cells]]
                vals += coef * f.value[:, 0]
                grads += coef * f.grad[1][:, 0]
            w[inside] = vals
            wy[inside] = grads / L
        return inside.reshape(shape), w.reshape(shape), wy.reshape(shape), shape

    def deflection(self, x, y):
        """w(x, y) [m]; 0 outside the trapezoid."""
        return self._fields(x, y)[1]

    def pressure_linear(self, x, y):
        """q_lin(x, y) [Pa] (unclipped); 0 outside the trapezoid."""
        inside, w, wy, _ = self._fields(x, y)
        P = self.prm
        x = np.broadcast_to(np.asarray(x, float), inside.shape)
        q = P["K_m"] * (self.omega1 + self.omega2 * x - w) + P["C_m"] * P["V"] * wy
        return np.where(inside, q, 0.0)

    def pressure(self, x, y):
        """Contact pressure q(x, y) [Pa]: q_lin, clipped at 0 for "tensionless"; 0 outside."""
        q = self.pressure_linear(x, y)
        return np.maximum(q, 0.0) if self.foundation == "tensionless" else q


def _locate(locator, mapping, P, x, y, L):
    """Triangle and reference coordinates of points (x, y) inside the structured mesh."""
    Xg, Yg, cell_tris = locator
    Xp = x / (P["b"] / 2)
    Yp = y / ybar_of(P, x)
    i = np.clip(np.searchsorted(Xg, Xp) - 1, 0, len(Xg) - 2)
    j = np.clip(np.searchsorted(Yg, Yp) - 1, 0, len(Yg) - 2)
    pts = np.vstack([x, y])[:, :, None] / L
    best_t = None
    for k in range(2):
        tind = cell_tris[i, j, k]
        Xr = mapping.invF(pts, tind=tind)  # (2, npts, 1)
        lam = np.stack([Xr[0, :, 0], Xr[1, :, 0], 1.0 - Xr[0, :, 0] - Xr[1, :, 0]])
        bad = np.maximum(-lam.min(axis=0), 0.0)
        if best_t is None:
            best_t, best_X, best_bad = tind.copy(), Xr.copy(), bad
        else:
            better = bad < best_bad
            best_t[better] = tind[better]
            best_X[:, better] = Xr[:, better]
            best_bad = np.minimum(bad, best_bad)
    if np.any(best_bad > 1e-8):
        raise RuntimeError("point location failed")
    return best_t, best_X


def _clamp_transform(basis, mesh, L, P, idx):
    """Sparse T with u = T z imposing w = dw/dn = 0 on the oblique sides (see docstring)."""
    N = basis.N
    nd = basis.nodal_dofs  # (6, nverts)
    fd = basis.facet_dofs  # (1, nfacets)
    t = P["tan_beta"]
    removed = np.zeros(N, bool)
    extra_rows, extra_vals, extra_cols = [], [], []
    n_extra = 0
    # top side (last Y index) y = +ybar(x) = c - t x: normal ~ (t, 1);
    # bottom side (Y index 0) y = -ybar(x): normal ~ (-t, 1)
    for side, sgn in ((-1, 1.0), (0, -1.0)):
        verts = idx[:, side]
        n = np.array([sgn * t, 1.0]) / np.hypot(t, 1.0)
        for vtx in verts:
            removed[nd[:, vtx]] = True
            extra_rows += [nd[3, vtx], nd[4, vtx], nd[5, vtx]]
            extra_vals += [n[0] ** 2, n[0] * n[1], n[1] ** 2]
            extra_cols += [n_extra] * 3
            n_extra += 1
    # facets with both vertices on the same oblique side
    on_side = np.zeros(mesh.p.shape[1], np.int8)
    on_side[idx[:, 0]] = -1
    on_side[idx[:, -1]] = 1
    f = mesh.facets
    ob = (on_side[f[0]] != 0) & (on_side[f[0]] == on_side[f[1]])
    removed[fd[0, ob]] = True
    keep = np.flatnonzero(~removed)
    nk = len(keep)
    rows = np.concatenate([keep, np.array(extra_rows, dtype=np.int64)])
    cols = np.concatenate([np.arange(nk), nk + np.array(extra_cols, dtype=np.int64)])
    vals = np.concatenate([np.ones(nk), np.array(extra_vals)])
    return sp.csr_matrix((vals, (rows, cols)), shape=(N, nk + n_extra))


class _Problem:
    """Assembled pieces of one mesh level; the foundation parts depend on the active set."""

    def __init__(self, P, nx, ny, grading, theta, intorder, edge_intorder, extra_load):
        self.P = P
        mesh, L, idx, self.locator = build_mesh(P, nx, ny, grading, theta)
        self.mesh, self.L, self.idx = mesh, L, idx
        elem = ElementTriArgyris()
        basis = CellBasis(mesh, elem, intorder=intorder)
        self.basis = basis
        L2 = L * L
        Dxx, Dyy, Dxy, Dss = P["D_xx"], P["D_yy"], P["D_xy"], P["D_ss"]
        Nx, Ny0, NB, GA = P["N_x"], P["N_y0"], P["N_B"], P["GA_H"]
        rv2 = P["rho"] * P["V"] ** 2
        K, CV = P["K_m"], P["C_m"] * P["V"]
        self.K, self.CV = K, CV

        @BilinearForm
        def stiff(u, v, w):
            x, y = w.x[0] * L, w.x[1] * L
            Hu, Hv = u.hess, v.hess
            uxx, uxy, uyy = Hu[0][0] / L2, Hu[0][1] / L2, Hu[1][1] / L2
            vxx, vxy, vyy = Hv[0][0] / L2, Hv[0][1] / L2, Hv[1][1] / L2
            ux, uy = u.grad[0] / L, u.grad[1] / L
            vx, vy = v.grad[0] / L, v.grad[1] / L
            yb = ybar_of(P, x)
            Nxy = -GA * (y - y ** 3 / (3.0 * yb ** 2))
            Ny = Ny0 + NB * x
            e = (Dxx * uxx * vxx + Dxy * (uxx * vyy + uyy * vxx) + Dyy * uyy * vyy
                 + 4.0 * Dss * uxy * vxy
                 + Nx * ux * vx + Nxy * (ux * vy + uy * vx) + (Ny - rv2) * uy * vy)
            return e * L2

        @BilinearForm
        def found(u, v, w):  # -(q-part in w) * v:  chi (K w - CV w_y) v
            return w.chi * (K * u * v - CV * (u.grad[1] / L) * v) * L2

        @LinearForm
        def v_chi(v, w):  # int chi v dA
            return w.chi * v * L2

        @LinearForm
        def xv_chi(v, w):  # int chi x v dA
            return w.chi * (w.x[0] * L) * v * L2

        @LinearForm
        def vy_chi(v, w):  # int chi v_y dA
            return w.chi * (v.grad[1] / L) * L2

        @LinearForm
        def xvy_chi(v, w):
            return w.chi * (w.x[0] * L) * (v.grad[1] / L) * L2

        self._found, self._lin = found, (v_chi, xv_chi, vy_chi, xvy_chi)

        @LinearForm
        def load(v, w):  # int p v dA (+ extra body load)
            x, y = w.x[0] * L, w.x[1] * L
            f = P["p"]
            if extra_load is not None:
                f = f + extra_load(x, y)
            return f * v * L2

        fb_facets = mesh.facets_satisfying(lambda s: np.isclose(np.abs(s[0]), 1.0),
                                           boundaries_only=True)
        fbasis = FacetBasis(mesh, elem, facets=fb_facets, intorder=edge_intorder)

        @LinearForm
        def edge(v, w):
            x, y = w.x[0] * L, w.x[1] * L
            yb = ybar_of(P, x)
            xi = (yb ** 2 - y ** 2) / (2.0 * P["a"]) + P["zeta"]
            kr = P["K_r0"] * (1.0 - P["kappa_r"] * np.tanh(xi / P["xi_s"]))
            g = 0.5 * P["cos_alpha"] * kr * xi
            return g * v * L

        self.A = asm(stiff, basis).tocsr()
        self.f = -(asm(load, basis) + asm(edge, fbasis))
        self.T = _clamp_transform(basis, mesh, L, P, idx)
        # quadrature points
        self.xq = basis.mapping.F(basis.X)[0] * L  # (nel, nqp)
        self.dA = basis.dx * L2
        self.area, self.xmom = patch_integrals(P)
        diam = np.max(np.linalg.norm(mesh.p[:, mesh.t] - mesh.p[:, np.roll(mesh.t, 1, 0)], axis=0))
        self.h = diam * L

    def solve(self, chi):
        P, K, CV, T = self.P, self.K, self.CV, self.T
        basis = self.basis
        Af = self.A + asm(self._found, basis, chi=chi)
        lv, lxv, lvy, lxvy = (asm(f, basis, chi=chi) for f in self._lin)
        I0 = np.sum(chi * self.dA)
        I1 = np.sum(chi * self.xq * self.dA)
        I2 = np.sum(chi * self.xq ** 2 * self.dA)
        L = self.L
        # unknowns: z, omega1, Omega2 = omega2 * L   (column scaling)
        col1 = -K * lv
        col2 = -K * lxv / L
        row56 = -K * lv + CV * lvy
        row60 = -K * lxv + CV * lxvy
        Tt = T.T.tocsr()
        # bordered system [[A, B], [R, S]] [z; om] = [f; r]: factor the sparse A only
        # (SuperLU fill explodes with the two dense rows/columns in the matrix)
        Ar = (Tt @ Af @ T).tocsc()
        B = np.column_stack([Tt @ col1, Tt @ col2])
        R = np.vstack([row56 @ T, row60 @ T])
        S = np.array([[K * I0, K * I1 / L], [K * I1, K * I2 / L]])
        fr = Tt @ self.f
        r = np.array([P["W"], P["p"] * self.xmom - P["M_ext"]])
        lu = spla.splu(Ar, permc_spec="COLAMD")
        Y = lu.solve(np.column_stack([fr, B]))
        y0, YB = Y[:, 0], Y[:, 1:]
        om = np.linalg.solve(S - R @ YB, r - R @ y0)
        z = y0 - YB @ om
        sol = np.concatenate([z, om])
        return T @ z, sol[-2], sol[-1] / L

    def q_lin_at_qp(self, u, om1, om2):
        fld = self.basis.interpolate(u)
        return (self.K * (om1 + om2 * self.xq - fld.value)
                + self.CV * fld.grad[1] / self.L)


def level_mesh(level, nx=None, ny=None):
    n = 4 * 2 ** int(level)
    return (nx or n), (ny or n)


def primal_active_set(solve, q_lin, chi, max_iter):
    """The tensionless foundation's primal active set: state = solve(chi), then chi = [q_lin(*state)
    > 0] at the quadrature points until it repeats; (state, chi, iterations).  RuntimeError when it
    cycles, empties or runs past max_iter."""
    state = solve(chi)
    seen = {chi.tobytes()}
    for it in range(1, max_iter + 1):
        new = (q_lin(*state) > 0).astype(float)
        if np.array_equal(new, chi):
            return state, chi, it
        key = new.tobytes()
        if key in seen:
            raise RuntimeError("tensionless active-set iteration is cycling")
        if not new.any():
            raise RuntimeError("tensionless active set is empty (no contact)")
        seen.add(key)
        chi = new
        state = solve(chi)
    raise RuntimeError(f"tensionless active set not converged in {max_iter} iterations")


def solve_plate(prm: dict, foundation: str = "bilateral", level: int = 3, *,
                nx: int | None = None, ny: int | None = None, grading: float = 2.0, theta: float = 0.5,
                intorder: int = 10, edge_intorder: int = 14, extra_load=None,
                max_iter: int = 50) -> FESolution:
    """Solve the belt problem by Argyris finite elements.

    level: mesh level, n = 4 * 2**level cells per direction (overridden by nx, ny; even).
    grading, theta: power grading of the X and Y lines towards +-1 (mu = 1: uniform), see _graded.
    extra_load: optional f(x, y) [Pa] added to p (body load, same sign as p) -- only for the
    manufactured-solution test; the problem proper has none.
    """
    if foundation not in ("bilateral", "tensionless"):
        raise ValueError(f"foundation must be 'bilateral' or 'tensionless', not {foundation!r}")
    t0 = time.perf_counter()
    P = _check_prm(prm)
    nx, ny = level_mesh(level, nx, ny)
    pb = _Problem(P, nx, ny, grading, theta, intorder, edge_intorder, extra_load)
    chi = np.ones_like(pb.dA)
    if foundation == "tensionless":
        (u, om1, om2), chi, it = primal_active_set(pb.solve, pb.q_lin_at_qp, chi, max_iter)
    else:
        (u, om1, om2), it = pb.solve(chi), 0
    return FESolution(prm=P, foundation=foundation, level=level, omega1=float(om1),
                      omega2=float(om2), h=pb.h, n_dofs=pb.T.shape[1] + 2,
                      n_elements=pb.mesh.t.shape[1], active_set_iterations=it,
                      wall_time=time.perf_counter() - t0, _basis=pb.basis, _u=u, _L=pb.L,
                      _locator=pb.locator)


def converged_pressure(prm: dict, x, y, foundation: str = "bilateral", levels=(2, 3, 4),
                       **opts):
    """Pressure at the points (x, y) on a sequence of refinement levels, with Richardson
    extrapolation.

    Each level halves h.  With three or more levels the order r is measured from the last
    three, r = log2(max|q_m - q_c| / max|q_f - q_m|), clipped to [1, 4]; with two levels
    r = NOMINAL_ORDER.  Returns a dict:
      q        -- Richardson-extrapolated pressure q_f + (q_f - q_m) / (2^r - 1)
      q_fine   -- the finest-level pressure
      err      -- error estimate of q (max over the points): max|q_f - q_m| / (2^r - 1), i.e.
                  the estimated error of q_fine, kept as a conservative estimate for q as well
                  (an estimate, not a bound)
      order    -- r;  diffs -- max|q_{k+1} - q_k|;  solutions -- the FESolution objects.
    """
    levels = tuple(levels)
    if len(levels) < 2:
        raise ValueError("need at least two levels")
    sols, qs = [], []
    for lev in levels:
        s = solve_plate(prm, foundation, lev, **opts)
        sols.append(s)
        qs.append(s.pressure(x, y))
    diffs = [float(np.max(np.abs(qs[k + 1] - qs[k]))) for k in range(len(qs) - 1)]
    if len(qs) >= 3 and diffs[-1] > 0 and diffs[-2] > 0:
        r = float(np.clip(np.log2(diffs[-2] / diffs[-1]), 1.0, 4.0))
    else:
        r = NOMINAL_ORDER
    fac = 1.0 / (2.0 ** r - 1.0)
    q = qs[-1] + (qs[-1] - qs[-2]) * fac
    if foundation == "tensionless":
        q = np.maximum(q, 0.0)
    return {"q": q, "q_fine": qs[-1], "err": diffs[-1] * fac, "order": r, "diffs": diffs,
            "solutions": sols}
