"""Independent finite-element reference solver for the contact belt with the consistent junction.

This module is written from the equations of the problem statement alone; it imports nothing
from ``tirecasadi`` or ``derive/`` (only the mesh, clamping and point-location helpers of the
clamped-plate FE solver tests/fe_plate.py, itself independent).  It cross-checks the Galerkin
solution ``tc.solve(..., ends="junction")`` at a fixed setup (the ring's response frozen).

What is solved (SI units)
-------------------------
Domain: the rectangle Omega = {|x| <= b/2, |y| <= Y}.  Unknowns: w~(x, y), clamped on the ends
y = +-Y (w~ = dw~/dy = 0; the edges x_1 = -b/2, x_2 = +b/2 are free), the end slope s [rad] and
the end section's tilt psi [rad]; the end moment m [N m] follows from its (linear) row.  The
belt's lift off the road is

    w = w~ + s Phi(y) + psi (x + sigma b/2),    Phi = (y^2 - Y^2) / (2 Y)

(Phi = 0 on the ends with slope +-1 there; the tilt turns about the leaning side's edge), and

    q_lin = -K_m w + C_mV w_y,    q = q_lin ("bilateral")  or  max(q_lin, 0) ("tensionless").

With the structural form (the rigid tilt is not strained, it enters q only)

    B(u, v) = int [D_xx u_xx v_xx + D_xy (u_xx v_yy + u_yy v_xx) + D_yy u_yy v_yy + 4 D_ss u_xy v_xy
                   + N_x u_x v_x + N_xy (u_x v_y + u_y v_x) + (N_y0 + N_B x - rhoV2) u_y v_y] dA,
    N_xy = -GA_H (y - y^3 / (3 Y^2)),

edge springs (dead loads) g_i(y) = 0.5 cos(alpha) K_r(xi_i) xi_i on x = x_i,
K_r(xi) = K_r0 (1 - kappa_r tanh(xi / xi_s)), xi_i = (Y^2 - y^2)/(2a) + zeta_i,
zeta_1 = zeta + lift [sigma < 0], zeta_2 = zeta - lift [sigma > 0], lift = (sin(alpha) - psi_s) b
(psi_s: the psi of the setup, a given number), the rows are

  (a) B(w~ + s Phi, v) - int q v dA + int p v dA + sum_i int g_i v(x_i, y) dy = 0  for clamped v,
  (b) the same tested with Phi, plus end_const - 2 m = 0, end_const = -2 b D_yy / a (gives m),
  (c) int q dA = W                          (the row of s),
  (d) int x q dA + M_60 + T_psi psi = 0     (the row of psi).

Two optional readings (keys of prm; absent: the above): ``anticlastic`` [N/m] adds
anticlastic * int v_xx dA to row (a) (the flattened belt's natural curvature 1/a in the D_xy term
of the bending energy, D_xy w_xx (w_yy - 1/a), gives anticlastic = -D_xy/a; nothing on the end
mode, Phi_xx = 0), and ``edge_ref`` = "centre" takes zeta as the end section's centreline value,
the edges at zeta_1,2 = zeta +- lift / 2 (instead of the leaning side's edge, "leaning").

Discretisation
--------------
* w~ on Argyris quintic C1 triangles (``skfem.ElementTriArgyris``) on the union-jack mesh of
  tests/fe_plate.py (``fe_plate.build_mesh`` with c = Y, tan_beta = 0, power-graded towards the
  corners and the ends, coordinates scaled by L = b/2), clamped on y = +-Y by the exact change of
  basis ``fe_plate._clamp_transform``.  Phi and the tilt are exact (analytic) extra trial
  functions: B(Phi, v), B(Phi, Phi) and the foundation's couplings are integrated with the same
  cell rule as the rest.
* Foundation terms by sparse evaluation matrices E (value, y-derivative of every basis function
  at every cell quadrature point, built once): int chi f v dA = E^T (chi f dA), so a new contact
  set costs no re-assembly.
* Linear solve: the sparse (structure + foundation) block by SuperLU, the two dense
  columns/rows of s and psi by their 2 x 2 Schur complement (as fe_plate does for omega1, omega2).
* Tensionless: the contact indicator chi = [q_lin > 0] at the cell quadrature points; a primal
  active-set (semi-smooth Newton) iteration from the bilateral solution, stopping when the active
  set repeats the previous one exactly (then rows (a), (c), (d) hold exactly on the FE
  quadrature); a return to an older set raises RuntimeError.
* Row (b): m = [B(w~, Phi) + s B(Phi, Phi) - int q Phi + int p Phi + sum_i int g_i Phi dy
  + end_const] / 2, the spring integrals by a 160-point composite Gauss-Legendre rule.

Accuracy (measured, tests/test_fe_junction.py; default tire, 4 kN)
------------------------------------------------------------------
The pressure is not smooth: the clamped/free corners carry corner singularities and, tensionless,
the contact line (where the tilted end section lifts side 2 off the road) is a kink of q.  At
2 deg, 10 km/h, tensionless, the max-norm change of q over a grid covering the whole rectangle
(corners included) is 7.3e-3, 5.3e-4, 8.6e-5 p from level 1 to 2 to 3 to 4 (orders 3.8, 2.6; with
the anticlastic load and the centreline springs 5.9e-3, 5.4e-4, 1.4e-4 p); s converges at order
1.4-2.3, psi 1.2-2.2, m 0.3-2 (its level 3 -> 4 change 3e-4 N m).  Level 3
(32 x 32 cells, 2048 triangles, 9278 unknowns) takes ~5 s, level 4 ~25-35 s (the Argyris basis'
per-element setup and one SuperLU factorisation per active-set sweep; 4-5 sweeps at 2 deg).  The
closed-form 1-D case (test_fe_junction.py) is reproduced to 1e-7 p.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from skfem import BilinearForm, CellBasis, FacetBasis, LinearForm
from skfem import asm
from skfem.element import ElementTriArgyris

import fe_plate as fe

PRM_KEYS = ("b", "Y", "a", "D_xx", "D_yy", "D_xy", "D_ss", "N_x", "N_y0", "N_B", "GA_H", "rhoV2",
            "K_m", "C_mV", "p", "W", "M_60", "T_psi", "sigma", "alpha", "zeta", "psi_s", "K_r0",
            "kappa_r", "xi_s")
# optional keys (the problem statement's reading when absent): the anticlastic load's coefficient
# [N/m] and which edge zeta belongs to (EDGE_REFS)
OPTIONAL = {"anticlastic": 0.0, "edge_ref": "leaning"}
EDGE_REFS = ("leaning", "centre")


def prm_from_setup(setup: dict, *, a, K_r0, kappa_r, xi_s, alpha, zeta, psi_s,
                   edge_ref="leaning") -> dict:
    """The problem's parameters from a setup dict (keys as the package's belt setup: b, c = Y,
    D_*, N_*, GA_H, rhoV2, K_m, C_mV, p, W, M_60, T_psi, sigma, and "anticlastic" if it has one)
    and the spring law, camber, zeta, psi_s and the springs' reading (EDGE_REFS) given
    separately."""
    if abs(float(setup.get("tan_beta", 0.0))) > 0:
        raise ValueError("the junction's domain is a rectangle (tan_beta = 0)")
    P = {k: float(setup[k]) for k in ("b", "D_xx", "D_yy", "D_xy", "D_ss", "N_x", "N_y0", "N_B",
                                      "GA_H", "rhoV2", "K_m", "C_mV", "p", "W", "M_60", "T_psi",
                                      "sigma")}
    P.update(Y=float(setup["c"]), a=float(a), K_r0=float(K_r0), kappa_r=float(kappa_r),
             xi_s=float(xi_s), alpha=float(alpha), zeta=float(zeta), psi_s=float(psi_s),
             anticlastic=float(setup.get("anticlastic", 0.0)), edge_ref=edge_ref)
    return P


def _check_prm(prm):
    missing = [k for k in PRM_KEYS if k not in prm]
    extra = [k for k in prm if k not in PRM_KEYS and k not in OPTIONAL]
    if missing or extra:
        raise KeyError(f"prm keys: missing {missing}, unexpected {extra}")
    P = {k: float(prm[k]) for k in PRM_KEYS}
    P["anticlastic"] = float(prm.get("anticlastic", OPTIONAL["anticlastic"]))
    P["edge_ref"] = prm.get("edge_ref", OPTIONAL["edge_ref"])
    if P["edge_ref"] not in EDGE_REFS:
        raise ValueError(f"edge_ref must be one of {EDGE_REFS}, not {P['edge_ref']!r}")
    if not (P["b"] > 0 and P["Y"] > 0):
        raise ValueError("need b > 0 and Y > 0")
    if P["sigma"] not in (-1.0, 1.0):
        raise ValueError("sigma must be +1 or -1")
    return P


def edge_zetas(P):
    """(zeta_1, zeta_2) of the edges x_1 = -b/2, x_2 = +b/2: edge_ref "leaning" (the problem
    statement): zeta is the leaning side's edge's, the other edge lies lift = (sin(alpha) - psi_s) b
    further from its rim; "centre": zeta is the centreline's, the edges at zeta +- lift / 2."""
    lift = (np.sin(P["alpha"]) - P["psi_s"]) * P["b"]
    if P.get("edge_ref", "leaning") == "centre":
        return (P["zeta"] + lift / 2, P["zeta"] - lift / 2)
    return (P["zeta"] + lift * (P["sigma"] < 0), P["zeta"] - lift * (P["sigma"] > 0))


def edge_load(P, y, zeta_i):
    """g_i(y) = 0.5 cos(alpha) K_r(xi) xi [N/m], xi = (Y^2 - y^2)/(2a) + zeta_i."""
    xi = (P["Y"] ** 2 - y ** 2) / (2.0 * P["a"]) + zeta_i
    kr = P["K_r0"] * (1.0 - P["kappa_r"] * np.tanh(xi / P["xi_s"]))
    return 0.5 * np.cos(P["alpha"]) * kr * xi


def phi_end(P, y):
    """Phi(y), Phi_y(y), Phi_yy (the end mode)."""
    Y = P["Y"]
    return (y ** 2 - Y ** 2) / (2 * Y), y / Y, np.full_like(np.asarray(y, float), 1.0 / Y)


def gauss_1d(lo, hi, n_panels=8, n=20):
    g, wg = np.polynomial.legendre.leggauss(n)
    e = np.linspace(lo, hi, n_panels + 1)
    h = 0.5 * np.diff(e)
    m = 0.5 * (e[1:] + e[:-1])
    return (m[:, None] + h[:, None] * g[None, :]).ravel(), (h[:, None] * wg[None, :]).ravel()


def edge_phi_work(P):
    """(int g_1 Phi dy, int g_2 Phi dy) by composite Gauss-Legendre (8 panels x 20 points)."""
    y, wy = gauss_1d(-P["Y"], P["Y"])
    Phi = phi_end(P, y)[0]
    return tuple(float(np.sum(edge_load(P, y, z) * Phi * wy)) for z in edge_zetas(P))


@dataclasses.dataclass
class JunctionSolution:
    """Result of :func:`solve_junction`: s [rad], psi [rad], m [N m]; ``pressure(x, y)`` etc.
    are vectorised (metres), 0 outside the rectangle.  ``h`` the largest cell diameter [m];
    ``rows`` the residuals of (a) (max abs, N), (c) (N), (d) (N m) on the FE quadrature."""

    prm: dict
    foundation: str
    level: int
    s: float
    psi: float
    m: float
    h: float
    n_dofs: int
    n_elements: int
    active_set_iterations: int
    wall_time: float
    contact_fraction: float
    rows: dict
    _basis: object = dataclasses.field(repr=False)
    _u: np.ndarray = dataclasses.field(repr=False)
    _L: float = dataclasses.field(repr=False)
    _locator: tuple = dataclasses.field(repr=False)

    def _fields(self, x, y, hess=False):
        P = self.prm
        x, y = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float))
        shape = x.shape
        x, y = x.ravel(), y.ravel()
        tol = 1e-12 * P["b"]
        inside = (np.abs(x) <= P["b"] / 2 + tol) & (np.abs(y) <= P["Y"] + tol)
        out = np.zeros((5, x.size))   # w~, w~_y, w~_xx, w~_yy, w~_xy
        if inside.any():
            xs = np.clip(x[inside], -P["b"] / 2, P["b"] / 2)
            ys = np.clip(y[inside], -P["Y"], P["Y"])
            basis, L = self._basis, self._L
            Pm = {"b": P["b"], "c": P["Y"], "tan_beta": 0.0}
            cells, Xr = fe._locate(self._locator, basis.mapping, Pm, xs, ys, L)
            acc = np.zeros((5, len(cells)))
            for k in range(basis.Nbfun):
                f = basis.elem.gbasis(basis.mapping, Xr, k, tind=cells)[0]
                coef = self._u[basis.element_dofs[k, cells]]
                acc[0] += coef * f.value[:, 0]
                acc[1] += coef * f.grad[1][:, 0] / L
                if hess:
                    acc[2] += coef * f.hess[0][0][:, 0] / L ** 2
                    acc[3] += coef * f.hess[1][1][:, 0] / L ** 2
                    acc[4] += coef * f.hess[0][1][:, 0] / L ** 2
            out[:, inside] = acc
        return inside, x, y, out, shape

    def wtilde(self, x, y):
        """w~(x, y) [m] (the clamped part), 0 outside."""
        inside, x, y, f, shape = self._fields(x, y)
        return f[0].reshape(shape)

    def deflection(self, x, y):
        """w = w~ + s Phi + psi (x + sigma b/2) [m], 0 outside."""
        inside, x, y, f, shape = self._fields(x, y)
        P = self.prm
        w = f[0] + self.s * phi_end(P, y)[0] + self.psi * (x + P["sigma"] * P["b"] / 2)
        return np.where(inside, w, 0.0).reshape(shape)

    def curvature_yy(self, x, y):
        """w_yy = w~_yy + s / Y [1/m], 0 outside."""
        inside, x, y, f, shape = self._fields(x, y, hess=True)
        return np.where(inside, f[3] + self.s / self.prm["Y"], 0.0).reshape(shape)

    def end_moment_natural(self, n_panels=8, n=20):
        """m from the end mode's natural condition: integrating row (b) by parts (Phi = 0 on the
        ends, slope +-1 there, Phi_xx = 0; the interior and free-edge equations hold) leaves
        m = 1/2 int D_yy [w_yy(x, Y) + w_yy(x, -Y)] dx - b D_yy / a (w~_xx = 0 along the clamped
        ends), here by composite Gauss-Legendre of the FE's w_yy on the ends: an independent
        route to m (it converges slower than the row: a second derivative on the boundary)."""
        P = self.prm
        x, wx = gauss_1d(-P["b"] / 2, P["b"] / 2, n_panels, n)
        k = sum(self.curvature_yy(x, np.full_like(x, sg * P["Y"])) for sg in (1.0, -1.0))
        return 0.5 * P["D_yy"] * float(np.sum(k * wx)) - P["b"] * P["D_yy"] / P["a"]

    def pressure_linear(self, x, y):
        """q_lin = -K_m w + C_mV w_y [Pa] (unclipped), 0 outside."""
        inside, x, y, f, shape = self._fields(x, y)
        P = self.prm
        Phi, Phi_y, _ = phi_end(P, y)
        w = f[0] + self.s * Phi + self.psi * (x + P["sigma"] * P["b"] / 2)
        wy = f[1] + self.s * Phi_y
        q = -P["K_m"] * w + P["C_mV"] * wy
        return np.where(inside, q, 0.0).reshape(shape)

    def pressure(self, x, y):
        """q [Pa]: q_lin, clipped at 0 for "tensionless"; 0 outside."""
        q = self.pressure_linear(x, y)
        return np.maximum(q, 0.0) if self.foundation == "tensionless" else q


def _evaluation_matrices(basis):
    """Sparse E_val, E_y (n_qp_total x N): the basis functions' values and y-derivatives (in
    the scaled mesh coordinates) at every cell quadrature point, row = cell * nqp + point."""
    nel, nqp = basis.dx.shape
    rows = (np.arange(nel)[:, None] * nqp + np.arange(nqp)[None, :]).ravel()
    r, c, dv, dy = [], [], [], []
    for k in range(basis.Nbfun):
        f = basis.basis[k][0]
        r.append(rows)
        c.append(np.repeat(basis.element_dofs[k], nqp))
        dv.append(np.asarray(f.value).ravel())
        dy.append(np.asarray(f.grad[1]).ravel())
    r, c = np.concatenate(r), np.concatenate(c)
    shape = (nel * nqp, basis.N)
    Ev = sp.csr_matrix((np.concatenate(dv), (r, c)), shape=shape)
    Ey = sp.csr_matrix((np.concatenate(dy), (r, c)), shape=shape)
    return Ev, Ey


class _Problem:
    """Assembled pieces of one mesh level; the foundation parts depend on the contact set."""

    def __init__(self, P, nx, ny, grading, theta, intorder, edge_intorder):
        self.P = P
        Pm = {"b": P["b"], "c": P["Y"], "tan_beta": 0.0}
        mesh, L, idx, self.locator = fe.build_mesh(Pm, nx, ny, grading, theta)
        self.mesh, self.L = mesh, L
        elem = ElementTriArgyris()
        basis = CellBasis(mesh, elem, intorder=intorder)
        self.basis = basis
        L2 = L * L
        Y = P["Y"]
        Dxx, Dyy, Dxy, Dss = P["D_xx"], P["D_yy"], P["D_xy"], P["D_ss"]
        Nx, Ny0, NB, GA, rv2 = P["N_x"], P["N_y0"], P["N_B"], P["GA_H"], P["rhoV2"]

        def Nxy_of(y):
            return -GA * (y - y ** 3 / (3.0 * Y ** 2))

        @BilinearForm
        def stiff(u, v, w):  # w.nxy = N_xy, w.nyt = N_y0 + N_B x - rhoV2 at the points
            Hu, Hv = u.hess, v.hess
            uxx, uxy, uyy = Hu[0][0] / L2, Hu[0][1] / L2, Hu[1][1] / L2
            vxx, vxy, vyy = Hv[0][0] / L2, Hv[0][1] / L2, Hv[1][1] / L2
            ux, uy = u.grad[0] / L, u.grad[1] / L
            vx, vy = v.grad[0] / L, v.grad[1] / L
            e = (Dxx * uxx * vxx + Dxy * (uxx * vyy + uyy * vxx) + Dyy * uyy * vyy
                 + 4.0 * Dss * uxy * vxy
                 + Nx * ux * vx + w.nxy * (ux * vy + uy * vx) + w.nyt * uy * vy)
            return e * L2

        @LinearForm
        def b_phi(v, w):  # B(Phi, v): Phi_x = Phi_xx = Phi_xy = 0, Phi_y = y/Y, Phi_yy = 1/Y
            x, y = w.x[0] * L, w.x[1] * L
            vxx, vyy = v.hess[0][0] / L2, v.hess[1][1] / L2
            vx, vy = v.grad[0] / L, v.grad[1] / L
            py = y / Y
            e = (Dxy * vxx / Y + Dyy * vyy / Y + Nxy_of(y) * py * vx
                 + (Ny0 + NB * x - rv2) * py * vy)
            return e * L2

        @LinearForm
        def load(v, w):  # int p v dA + anticlastic int v_xx dA (the latter 0 unless given)
            return (P["p"] * v + P["anticlastic"] * v.hess[0][0] / L2) * L2

        z1, z2 = edge_zetas(P)

        @LinearForm
        def edge(v, w):
            x, y = w.x[0] * L, w.x[1] * L
            g = np.where(x < 0, edge_load(P, y, z1), edge_load(P, y, z2))
            return g * v * L

        fb_facets = mesh.facets_satisfying(lambda s: np.isclose(np.abs(s[0]), 1.0),
                                           boundaries_only=True)
        fbasis = FacetBasis(mesh, elem, facets=fb_facets, intorder=edge_intorder)
        xq, yq = (c * L for c in basis.mapping.F(basis.X))
        self.A = asm(stiff, basis, nxy=Nxy_of(yq), nyt=Ny0 + NB * xq - rv2).tocsr()
        self.bphi = asm(b_phi, basis)
        self.f = -(asm(load, basis) + asm(edge, fbasis))
        self.T = fe._clamp_transform(basis, mesh, L, Pm, idx)
        self.Tt = self.T.T.tocsr()
        Ev, Ey = _evaluation_matrices(basis)
        self.Ev, self.Ey = Ev, Ey / L
        # quadrature points and weights (flattened like the rows of E)
        X = basis.mapping.F(basis.X)
        self.xq = (X[0] * L).ravel()
        self.yq = (X[1] * L).ravel()
        self.dA = (basis.dx * L2).ravel()
        self.Phi, self.Phi_y, _ = phi_end(P, self.yq)
        self.Xs = self.xq + P["sigma"] * P["b"] / 2
        # B(Phi, Phi) by the cell rule (integrand polynomial of low degree: exact)
        Ny = Ny0 + NB * self.xq - rv2
        self.bphiphi = float(np.sum((Dyy / Y ** 2 + Ny * (self.yq / Y) ** 2) * self.dA))
        self.p_phi = float(np.sum(P["p"] * self.Phi * self.dA))
        self.g_phi = edge_phi_work(P)
        diam = np.max(np.linalg.norm(mesh.p[:, mesh.t] - mesh.p[:, np.roll(mesh.t, 1, 0)], axis=0))
        self.h = diam * L

    def q_lin_qp(self, u, s, psi):
        P = self.P
        w = self.Ev @ u + s * self.Phi + psi * self.Xs
        wy = self.Ey @ u + s * self.Phi_y
        return -P["K_m"] * w + P["C_mV"] * wy

    def solve(self, chi):
        """(u, s, psi) at the contact set chi (per quadrature point, 0/1)."""
        P, K, CV = self.P, self.P["K_m"], self.P["C_mV"]
        Ev, Ey, T, Tt = self.Ev, self.Ey, self.T, self.Tt
        cw = chi * self.dA
        # -int chi q_lin v dA = int chi (K w - CV w_y) v dA
        Fm = Ev.T @ sp.diags(cw) @ (K * Ev - CV * Ey)
        Ar = (Tt @ (self.A + Fm) @ T).tocsc()
        qphi = -K * self.Phi + CV * self.Phi_y   # q_lin per unit s
        qpsi = -K * self.Xs                       # q_lin per unit psi
        col_s = self.bphi - Ev.T @ (cw * qphi)
        col_psi = -(Ev.T @ (cw * qpsi))
        Bm = np.column_stack([Tt @ col_s, Tt @ col_psi])
        rq = (cw @ (-K * Ev + CV * Ey))           # int chi q_lin(w~) dA, as a row on u
        rxq = ((cw * self.xq) @ (-K * Ev + CV * Ey))
        R = np.vstack([rq @ T, rxq @ T])
        S = np.array([[np.sum(cw * qphi), np.sum(cw * qpsi)],
                      [np.sum(cw * self.xq * qphi), np.sum(cw * self.xq * qpsi) + P["T_psi"]]])
        r = np.array([P["W"], -P["M_60"]])
        fr = Tt @ self.f
        lu = spla.splu(Ar, permc_spec="COLAMD")
        Ys = lu.solve(np.column_stack([fr, Bm]))
        y0, YB = Ys[:, 0], Ys[:, 1:]
        om = np.linalg.solve(S - R @ YB, r - R @ y0)
        z = y0 - YB @ om
        return T @ z, float(om[0]), float(om[1])

    def rows(self, u, s, psi, chi):
        """Residuals of (a) (max over the clamped test functions), (c), (d), and m from (b)."""
        P = self.P
        q = chi * self.q_lin_qp(u, s, psi)
        ra = self.Tt @ (self.A @ u + s * self.bphi - self.Ev.T @ (q * self.dA) - self.f)
        rc = float(np.sum(q * self.dA)) - P["W"]
        rd = float(np.sum(self.xq * q * self.dA)) + P["M_60"] + P["T_psi"] * psi
        b_row = (float(self.bphi @ u) + s * self.bphiphi - float(np.sum(q * self.Phi * self.dA))
                 + self.p_phi + sum(self.g_phi) - 2.0 * P["b"] * P["D_yy"] / P["a"])
        return {"a": float(np.max(np.abs(ra))), "c": rc, "d": rd}, 0.5 * b_row


def level_mesh(level, nx=None, ny=None):
    n = 4 * 2 ** int(level)
    return (nx or n), (ny or n)


def solve_junction(prm: dict, foundation: str = "tensionless", level: int = 3, *,
                   nx: int | None = None, ny: int | None = None, grading: float = 2.0,
                   theta: float = 0.5, intorder: int = 10, edge_intorder: int = 14,
                   max_iter: int = 50) -> JunctionSolution:
    """Solve the junction problem by Argyris finite elements (level: n = 4 * 2**level cells per
    direction, overridden by nx, ny (even); grading/theta: fe_plate._graded)."""
    if foundation not in ("bilateral", "tensionless"):
        raise ValueError(f"foundation must be 'bilateral' or 'tensionless', not {foundation!r}")
    t0 = time.perf_counter()
    P = _check_prm(prm)
    nx, ny = level_mesh(level, nx, ny)
    pb = _Problem(P, nx, ny, grading, theta, intorder, edge_intorder)
    chi = np.ones_like(pb.dA)
    if foundation == "tensionless":
        (u, s, psi), chi, it = fe.primal_active_set(pb.solve, pb.q_lin_qp, chi, max_iter)
    else:
        (u, s, psi), it = pb.solve(chi), 0
    rows, m = pb.rows(u, s, psi, chi)
    return JunctionSolution(prm=P, foundation=foundation, level=level, s=s, psi=psi, m=m, h=pb.h,
                            n_dofs=pb.T.shape[1] + 2, n_elements=pb.mesh.t.shape[1],
                            active_set_iterations=it, wall_time=time.perf_counter() - t0,
                            contact_fraction=float(np.sum(chi * pb.dA) / np.sum(pb.dA)),
                            rows=rows, _basis=pb.basis, _u=u, _L=pb.L, _locator=pb.locator)


def converged(prm: dict, x, y, foundation: str = "tensionless", levels=(2, 3, 4), **opts):
    """The solution on a sequence of levels (h halves per level) at the points (x, y), with a
    Richardson estimate.  Returns a dict: q_fine (finest level's q at the points), q (Richardson
    extrapolated, order r measured from the last three levels, clipped to [1, 4]; with two
    levels r = fe_plate.NOMINAL_ORDER), err (estimated error of q_fine: max|q_f - q_m| /
    (2^r - 1)), order, diffs (max|q_{k+1} - q_k|), and for each of s, psi, m its list of values
    per level; solutions: the JunctionSolution objects."""
    levels = tuple(levels)
    if len(levels) < 2:
        raise ValueError("need at least two levels")
    sols = [solve_junction(prm, foundation, lev, **opts) for lev in levels]
    qs = [sol.pressure(x, y) for sol in sols]
    diffs = [float(np.max(np.abs(qs[k + 1] - qs[k]))) for k in range(len(qs) - 1)]
    if len(qs) >= 3 and diffs[-1] > 0 and diffs[-2] > 0:
        r = float(np.clip(np.log2(diffs[-2] / diffs[-1]), 1.0, 4.0))
    else:
        r = fe.NOMINAL_ORDER
    fac = 1.0 / (2.0 ** r - 1.0)
    q = qs[-1] + (qs[-1] - qs[-2]) * fac
    if foundation == "tensionless":
        q = np.maximum(q, 0.0)
    return {"q": q, "q_fine": qs[-1], "err": diffs[-1] * fac, "order": r, "diffs": diffs,
            "s": [x_.s for x_ in sols], "psi": [x_.psi for x_ in sols], "m": [x_.m for x_ in sols],
            "solutions": sols}
