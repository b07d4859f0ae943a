"""The independent finite-element solver of the junction belt (tests/fe_junction.py) and its
comparison with the Galerkin solution ``tc.solve(..., ends="junction")`` (``pytest -k fe_junction``).

tests/fe_junction.py solves the contact belt's plate problem with the consistent junction at a
fixed setup (the ring's response frozen): w = w~ + s Phi + psi (x + sigma b/2) on the rectangle
|x| <= b/2, |y| <= Y, w~ clamped on the ends, Argyris quintic triangles (tests/fe_plate.py's mesh
and clamping), the end mode Phi and the rigid tilt as exact extra trial functions, rows (a) the
weak form, (b) the end mode's row (gives m), (c) int q dA = W (for s), (d) int x q dA + M_60 +
T_psi psi = 0 (for psi), tensionless by a primal active set at the quadrature points.

Checked here against things that do not come from the package: mesh convergence, the rows by an
independent quadrature, the end moment from the natural boundary condition, a closed-form 1-D
solution (beam on the damped foundation with the end mode, every x-term inactive), exact
symmetry.  Then against the package: its setup (``sol.belt.setup()``) is the FE's input, and
its map and its (s, psi, m) must agree with the FE's to the Galerkin basis' documented accuracy
(1 % of p, docs/model.md: the default basis is within 1 % of p of richer ones) plus the FE's own
error (measured here, from the level 2 -> 3 change).

Scalars: their tolerance is the change that alone would move the map by the same 1 % of p
(``map_equivalent``): the pressure near an end rises as K_m s (Y - |y|) across the end layer of
length l = (D_yy / K_m)^(1/4), so ds = 0.01 p / (K_m l); the tilt lifts the far edge by psi b,
dpsi = 0.01 p / (K_m b); an end moment changes the end curvature by m / (b D_yy), i.e. w by
~ m l^2 / (b D_yy) in the layer, dm = 0.01 p b D_yy / (K_m l^2).  Plus 5x the FE's level 2 -> 3
change (the slowest measured FE order of a scalar, m's 0.34 from level 3 to 4 at 2 deg, makes the
error left after the last level, a geometric tail, r / (1 - r) = 3.8 times the last change,
r = 2^-0.34).

"Measured" below: on three states of the package, 2026-12-18 (all 4 kN, default tire file of the
time): [A] a working tree with the problem statement's springs, no anticlastic load and the tire
recalibrated on the junction (D_x = 4.447 N m^2); [B] commit 1e0d33f: the springs about the end
section's centreline, the anticlastic load -(D_xy/a) int v_xx dA in the setup, D_x = 1.338 N m^2.
In [B] test_fe_junction_matches_package_two_degrees failed: the tensionless default basis' map was
1.27 % of p off the FE, its psi 0.41 % low (the package's rule for the clipped foundation, see
test_fe_junction_matches_richer_basis).  [C]: the default tire recalibrated on the junction (D_x =
4.640 N m^2), the state the tests run on: it passes (0.26 % of p).  [D]: [C] with the contact line
resolved in the package's rows (tc_belt.c, "the clipped foundation on the rule's lines": max(q, 0)
exact along each of the rule's lines, across on panels cut where a lifted interval enters through an
end): 0.07 % of p, and the rows hold for the clipped map by an independent rule
(test_fe_junction_matches_richer_basis).
"""

import math
import time
import warnings

import numpy as np
import pytest

import fe_junction as fj
import tirecasadi as tc

# skfem 12's ElementGlobal writes DiscreteField.value internally (DeprecationWarning per call)
pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")

TIRE = tc.load_tire()
LOAD = 4000.0
MAP_TOL = 0.01          # the default basis' documented map accuracy, fraction of p


def package(camber_deg, speed, foundation="tensionless", basis=None):
    """The package's junction solution, the FE's problem at its setup (psi_s = its psi) and its
    scalars s [rad], psi [rad], m [N m]."""
    with warnings.catch_warnings():
        # the bilateral map's q < 0 where the belt lifts
        warnings.simplefilter("ignore", tc.PressureMapWarning)
        sol = tc.solve(TIRE, LOAD, math.radians(camber_deg), speed, ends="junction",
                       foundation=foundation, basis=basis)
    nx, ny = sol.basis
    nb = 2 * nx * ny
    u = sol.belt.u
    sc = {"s": float(u[nb]), "psi": float(u[nb + 1]), "m": float(u[nb + 2]) * sol.load * TIRE.b}
    S = sol.belt.setup()
    P = fj.prm_from_setup(S, a=TIRE.a, K_r0=TIRE.K_r0, kappa_r=TIRE.kappa_r, xi_s=TIRE.xi_s,
                          alpha=sol.camber, zeta=sol.ring_end.zeta, psi_s=sc["psi"])
    P["edge_ref"] = spring_reading(S, P) or "leaning"
    return sol, P, sc


def spring_reading(S, P, rel=1e-9):
    """Which reading of the edge springs' zeta (fe_junction.EDGE_REFS) reproduces the setup's own
    work of the springs on the end mode, edge1_end and edge2_end (None: neither).  The problem
    statement's is "leaning" (zeta the leaning side's edge's); "centre" (zeta the end section's
    centreline value) is the other the package has used."""
    for ref in fj.EDGE_REFS:
        g = fj.edge_phi_work(dict(P, edge_ref=ref))
        if all(abs(gi - S[k]) <= rel * abs(S[k]) for gi, k in zip(g, ("edge1_end", "edge2_end"))):
            return ref
    return None


def grid(P, n=25, m=41):
    """n x m points covering the whole rectangle (free edges, ends and corners included)."""
    X, Y = np.meshgrid(np.linspace(-1, 1, n) * P["b"] / 2, np.linspace(-1, 1, m) * P["Y"],
                       indexing="ij")
    return X, Y


def gauss_rect(P, panels=10, n=12):
    """Independent composite Gauss-Legendre rule on the rectangle (points, weights)."""
    x, wx = fj.gauss_1d(-P["b"] / 2, P["b"] / 2, panels, n)
    y, wy = fj.gauss_1d(-P["Y"], P["Y"], panels, n)
    X, Y = np.meshgrid(x, y, indexing="ij")
    return X, Y, np.outer(wx, wy)


def map_equivalent(P, frac=MAP_TOL):
    """The change of s, psi, m that alone moves the map by frac * p (module docstring)."""
    ell = (P["D_yy"] / P["K_m"]) ** 0.25
    dq = frac * P["p"]
    return {"s": dq / (P["K_m"] * ell), "psi": dq / (P["K_m"] * P["b"]),
            "m": P["b"] * P["D_yy"] * dq / (P["K_m"] * ell ** 2)}


class Case:
    """One package solution and the FE on its setup at levels (2, 3) (or given)."""

    def __init__(self, camber_deg, speed, foundation="tensionless", basis=None, levels=(2, 3)):
        self.sol, self.P, self.sc = package(camber_deg, speed, foundation, basis)
        self.X, self.Y = grid(self.P)
        t0 = time.perf_counter()
        self.fe = fj.converged(self.P, self.X, self.Y, foundation, levels=levels)
        self.fe_time = time.perf_counter() - t0
        self.fine = self.fe["solutions"][-1]
        self.q_pkg = np.asarray(self.sol.pressure(self.X, self.Y, clip=foundation == "tensionless"))
        # FE error of the finest level's map: <= the last change for any order >= 1 (measured 2.6-3.8)
        self.fe_err_q = self.fe["diffs"][-1]
        self.fe_err = {k: 5.0 * abs(self.fe[k][-1] - self.fe[k][-2]) for k in ("s", "psi", "m")}

    def dq(self):
        return float(np.max(np.abs(self.q_pkg - self.fe["q_fine"])))

    def check(self, label):
        """Map and scalars against the FE, with the tolerances of the module docstring."""
        P = self.P
        dq = self.dq()
        tol_q = MAP_TOL * P["p"] + self.fe_err_q
        meq = map_equivalent(P)
        out = [f"{label}: max|dq| = {dq / P['p']:.4f} p (tol {tol_q / P['p']:.4f} p; FE error "
               f"{self.fe_err_q / P['p']:.1e} p)"]
        bad = dq > tol_q
        for k in ("s", "psi", "m"):
            d = self.sc[k] - getattr(self.fine, k)
            tol = meq[k] + self.fe_err[k]
            out.append(f"  {k}: pkg {self.sc[k]:.6e} fe {getattr(self.fine, k):.6e} diff {d:.2e} "
                       f"(tol {tol:.2e}, {abs(d) / tol:.2f} of it)")
            bad |= abs(d) > tol
        print("\n".join(out))
        return not bad, "\n".join(out)


@pytest.fixture(scope="module")
def cam2():
    """2 deg, 10 km/h, tensionless, default basis; FE levels 1, 2, 3 (the convergence study)."""
    return Case(2.0, 10 / 3.6, levels=(1, 2, 3))


# ------------------------------------------------------------------------ the FE on its own
def test_fe_junction_convergence(cam2):
    """Levels 1, 2, 3 (h halves) at 2 deg, 10 km/h, tensionless (a real contact line: the tilted end
    section lifts side 2 over 11-13 % of the rectangle).  The max-norm change of q over the 25 x 41
    grid (edges, ends, corners included) falls at an order >= 2 (measured [A] 7.3e-3, 5.3e-4 p from
    level 1 to 2 to 3, order 3.8, then 8.6e-5 p to level 4, order 2.6; [B] 5.9e-3, 5.4e-4, 1.4e-4 p,
    orders 3.5, 1.9); s and psi at an order >= 1 (pre-asymptotic on these coarse levels: measured
    [A] s 2.3 then 1.8, psi 1.7, 1.7; [B] s 1.4 then 2.1, psi 1.2 then 2.2; m [A] 1.7 then 0.3, [B]
    0.9 then 2.0: the corners and the contact line's kink in int q Phi).  The level-3 change bounds
    the level-3 map error (order >= 1): it must be well under the 1 % of p the comparison allows
    (< 2e-3 p).  Rows (a), (c), (d) hold on the FE's quadrature to round-off (1e-9 W; measured 2e-8
    N on (a), 2e-12 N on (c))."""
    res, P = cam2.fe, cam2.P
    d = res["diffs"]
    assert math.log2(d[0] / d[1]) >= 2.0, d
    assert d[1] < 2e-3 * P["p"], d
    for k in ("s", "psi"):
        v = np.abs(np.diff(res[k]))
        assert math.log2(v[0] / v[1]) >= 1.0, (k, res[k])
    for sol in res["solutions"]:
        assert sol.rows["a"] < 1e-9 * P["W"] and abs(sol.rows["c"]) < 1e-9 * P["W"]
        assert abs(sol.rows["d"]) < 1e-9 * P["W"] * P["b"]
    n = [s.n_elements for s in res["solutions"]]
    assert n[1] == 4 * n[0] and n[2] == 4 * n[1]
    assert 0.5 < cam2.fine.contact_fraction < 0.99   # the contact really is partial (measured 0.89)
    changes = ", ".join(f"{v / P['p']:.2e}" for v in d)
    print(f"FE levels 1-3: {[round(s.wall_time, 1) for s in res['solutions']]} s, map changes "
          f"{changes} p")


def test_fe_junction_balance_and_natural_end_moment(cam2):
    """Rows (c) and (d) by an independent 120 x 120 composite Gauss rule of the FE's pressure(x, y)
    (not the FE quadrature): the clipped q has a kink on the contact line inside elements, which
    both rules integrate to O(h^2): tolerance 1e-4 W and 1e-4 W b (measured at level 3: [A]
    -3.7e-6 W, -7.6e-7 W b; [B] -2.7e-6 W, -6.0e-7 W b).  And m from the end mode's natural
    condition, 1/2 int D_yy (w_yy(x, Y) + w_yy(x, -Y)) dx - b D_yy / a (the strong form of row (b),
    by the FE's boundary curvature): within 2e-3 N m of row (b)'s m (measured [A] 5.4e-4 at level
    3, 3e-4 at level 4, 1.3e-4 at 0 deg; [B] 2e-5; b D_yy / a = 4.4-14.6 N m, so a wrong end_const
    or factor on m shows)."""
    P, s = cam2.P, cam2.fine
    X, Y, Wt = gauss_rect(P)
    q = s.pressure(X, Y)
    F = float(np.sum(q * Wt))
    M = float(np.sum(X * q * Wt)) + P["M_60"] + P["T_psi"] * s.psi
    print(f"independent rule: int q - W = {(F - P['W']) / P['W']:.2e} W, "
          f"row (d) {M / (P['W'] * P['b']):.2e} W b")
    assert abs(F - P["W"]) < 1e-4 * P["W"]
    assert abs(M) < 1e-4 * P["W"] * P["b"]
    m_nat = s.end_moment_natural()
    print(f"m row (b) {s.m:.6f}, natural {m_nat:.6f} N m")
    assert abs(m_nat - s.m) < 2e-3
    assert q.min() == 0.0 and np.all(q >= 0)


def _damped_beam(P):
    """Closed form of the 1-D junction: D w'''' - N w'' + K w - C w' + p = 0 on [-Y, Y] (N = N_y0 -
    rhoV2, C = C_mV), w(+-Y) = 0, w'(+-Y) = +-s, -K b int w dy = W (int w' = 0); w = -p/K +
    sum C_k exp(r_k y), D r^4 - N r^2 - C r + K = 0.  Returns s, q(y), m = b D ((w''(Y) + w''(-Y))/2
    - 1/a) (row (b) integrated by parts)."""
    D, N, K, C = P["D_yy"], P["N_y0"] - P["rhoV2"], P["K_m"], P["C_mV"]
    p, Y, b = P["p"], P["Y"], P["b"]
    r = np.roots([D, 0.0, -N, -C, K])
    E, Em = np.exp(r * Y), np.exp(-r * Y)
    A = np.zeros((5, 5), complex)
    rhs = np.zeros(5, complex)
    A[0, :4], rhs[0] = E, p / K
    A[1, :4], rhs[1] = Em, p / K
    A[2, :4], A[2, 4] = r * E, -1.0
    A[3, :4], A[3, 4] = r * Em, 1.0
    A[4, :4], rhs[4] = -K * b * (E - Em) / r, P["W"] - 2 * Y * b * p
    c = np.linalg.solve(A, rhs)
    Ck, s = c[:4], c[4].real

    def der(y, k):
        return (Ck * r ** k * np.exp(r * np.asarray(y)[..., None])).sum(-1)

    def q(y):
        return (-K * (-p / K + der(y, 0)) + C * der(y, 1)).real

    m = b * D * ((der(Y, 2) + der(-Y, 2)).real / 2 - 1.0 / P["a"])
    return s, q, float(m)


BEAM = dict(b=0.12, Y=0.065, a=0.305, D_xx=300.0, D_yy=11.15, D_xy=0.0, D_ss=20.0, N_x=9000.0,
            N_y0=33000.0, N_B=0.0, GA_H=0.0, rhoV2=92.6, K_m=6e8, C_mV=2.78e5, p=1.8e5, W=4000.0,
            M_60=0.0, T_psi=-830.0, sigma=1.0, alpha=0.0, zeta=0.01, psi_s=0.0, K_r0=0.0,
            kappa_r=0.5, xi_s=0.02)


def test_fe_junction_beam_closed_form():
    """With D_xy = N_B = GA_H = 0 and no springs (K_r0 = 0), M_60 = 0, every x-term vanishes on an
    x-independent w (D_xx, D_ss, N_x stay, and the free edges' natural conditions hold), psi = 0,
    and the problem is the 1-D beam on the damped foundation with the end mode: a closed form in
    exponentials (``_damped_beam``).  Checks the end mode (Phi's value, slope and curvature in B
    and q), the sign of C_mV w_y on the end mode's slope, row (c) for s and row (b)'s end_const and
    factor 2 on m.  The solution is smooth: tolerances 5e-6 p on q (measured 7e-8), 1e-7
    relative on s (measured 2e-9), 1e-5 N m on m (measured < 1e-6), 1e-8 rad on psi (round-off)."""
    P = BEAM
    s_ref, q_ref, m_ref = _damped_beam(P)
    sol = fj.solve_junction(P, "bilateral", nx=8, ny=32)
    X, Y = grid(P, 9, 41)
    q = sol.pressure(X, Y)
    assert np.ptp(q_ref(Y)) > 0.5 * P["p"]  # not vacuous: the end layers carry the map
    assert abs(q_ref(np.array(P["Y"])) - P["C_mV"] * s_ref) < 1e-6 * P["p"]  # q(Y) = C_mV s
    assert np.max(np.abs(q - q_ref(Y))) < 5e-6 * P["p"]
    assert abs(sol.s - s_ref) < 1e-7 * abs(s_ref)
    assert abs(sol.m - m_ref) < 1e-5
    assert abs(sol.psi) < 1e-8


SYM = dict(BEAM, D_xy=17.35, D_ss=20.24, N_x=8992.5, N_y0=33008.0, rhoV2=0.0, C_mV=0.0,
           W=2000.0, zeta=0.0128, K_r0=5e5)


def test_fe_junction_symmetry():
    """At zero speed and camber (C_mV = N_B = GA_H = M_60 = 0, equal springs) the problem and the
    union-jack mesh are symmetric in x and y: q(x, y) = q(-x, y) = q(x, -y) to round-off (1e-6 p;
    measured 7e-8 p: the LU of the Argyris matrix, whose conditioning grows as h^-4) and psi = 0
    (the tilt turns about side 1's edge, so psi != 0 would break the x-symmetry; 1e-8 rad, measured
    1e-11).  With W = 2000 N on the 4 kN patch the ends lift (s < 0, 27 % of the rectangle off the
    road): a real tensionless contact line, symmetric too."""
    sol = fj.solve_junction(SYM, "tensionless", level=2)
    X, Y = grid(SYM, 17, 17)
    q = sol.pressure(X, Y)
    assert np.max(np.abs(q - sol.pressure(-X, Y))) < 1e-6 * SYM["p"]
    assert np.max(np.abs(q - sol.pressure(X, -Y))) < 1e-6 * SYM["p"]
    assert abs(sol.psi) < 1e-8
    assert sol.s < 0 and 0.5 < sol.contact_fraction < 0.9 and q.min() == 0.0


def test_fe_junction_bad_input():
    with pytest.raises(KeyError):
        fj.solve_junction({k: v for k, v in BEAM.items() if k != "W"})
    with pytest.raises(ValueError):
        fj.solve_junction(BEAM, "unilateral")
    with pytest.raises(ValueError):
        fj.solve_junction(dict(BEAM, sigma=0.5))


# ------------------------------------------------------------------------ against the package
def test_fe_junction_setup_springs_match():
    """The FE's reading of the spring law (xi_i with zeta_1, zeta_2 from zeta and the lift
    (sin alpha - psi_s) b, in one of the two readings of fe_junction.EDGE_REFS, the same at every
    camber) reproduces the setup's own work of the springs on the end mode, edge1_end and
    edge2_end (20-point Gauss in the package, 160-point here, a smooth tanh law): 1e-9 relative.
    The setup's end_const is -2 b D_yy / a and its anticlastic load coefficient, if it has one,
    -D_xy / a (the natural curvature 1/a; 1e-12).  A check of the inputs, not of the solution."""
    refs = set()
    for cam in (0.0, 2.0, -2.0):
        sol, P, _ = package(cam, 10 / 3.6)
        S = sol.belt.setup()
        ref = spring_reading(S, P)
        assert ref is not None, (cam, fj.edge_phi_work(P), S["edge1_end"], S["edge2_end"])
        if cam != 0.0:
            refs.add(ref)            # at 0 deg both readings coincide
        assert S["tan_beta"] == 0.0 and S["junction"] == 1.0
        assert S["end_const"] == pytest.approx(-2 * P["b"] * P["D_yy"] / P["a"], rel=1e-12)
        if "anticlastic" in S:
            assert S["anticlastic"] == pytest.approx(-P["D_xy"] / P["a"], rel=1e-12)
    assert len(refs) == 1, refs
    print(f"springs: zeta read as {refs.pop()!r}; anticlastic load "
          f"{'in' if 'anticlastic' in S else 'not in'} the setup")


def test_fe_junction_matches_package_zero_camber():
    """0 deg, 0 km/h: nothing lifts, so the package's bilateral and tensionless solutions are the
    same (bit for bit) and so are the FE's (its active set never changes: one sweep).  Map within
    1 % of p + the FE's error, s and m within their map-equivalents + 5x the FE's change, psi = 0
    on both sides (1e-8 rad: round-off, the FE's Schur complement).  Measured: max|dq| [A] 0.13 %,
    [B] 0.02 % of p (at the corners), s [A] 1.8e-4, [B] 2e-5 relative, m [A] 1.5e-4, [B] 2e-5 N m."""
    bil = package(0.0, 0.0, "bilateral")
    c = Case(0.0, 0.0, "tensionless")
    assert np.array_equal(bil[0].belt.u, c.sol.belt.u)
    assert all(s.active_set_iterations == 1 and s.contact_fraction == 1.0 for s in c.fe["solutions"])
    ok, msg = c.check("0 deg, 0 km/h")
    assert abs(c.sc["psi"]) < 1e-8 and abs(c.fine.psi) < 1e-8
    assert ok, msg


def test_fe_junction_matches_package_two_degrees(cam2):
    """2 deg, 10 km/h, tensionless, the default basis (11, 6): map within 1 % of p + the FE's error,
    s, psi, m within their map-equivalents + 5x the FE's change.  Measured [A]: 0.29 % of p (near
    side 1's corner at y = -Y), s -4.5e-4 relative, psi -2.4e-4 relative, m -5.7e-3 N m, at most
    0.14 of the tolerance.  [B]: failed, 1.27 % of p (tolerance 1.05 %) in a band inside the contact
    line on side 2 (x = b/2, y = 0.061 of Y = 0.082 m: the package 2.3 kPa higher), psi 0.41 % low
    (-4.6e-5 rad, 1.24 of its tolerance): the package's rule error of the clipped foundation in
    (60), 3.1e-4 W b (test_fe_junction_matches_richer_basis; with that defect in the FE's rows the
    difference falls to 0.37 % of p).  [C] (the tire recalibrated on the junction, D_x = 4.640 N m^2,
    K_t = 5.948e5 N/m^2, the default since): 0.26 % of p, s -4.0e-4 relative, psi -0.15 % (0.39 of
    its tolerance), m -3.8e-3 N m: the stiffer belt's shorter far-side contact line leaves less of
    the rule's defect; it is not resolved (the cut cells), only smaller.  [D] (the contact line
    resolved): 0.07 % of p, s -1.6e-4 relative, psi -3.5e-4 relative (0.09 of its tolerance), m
    -2.2e-3 N m."""
    ok, msg = cam2.check("2 deg, 10 km/h, (11, 6)")
    assert ok, msg


def test_fe_junction_mirror(cam2):
    """camber -> -camber (sigma = -1: the lift on side 1's springs, the tilt about side 2's edge):
    the FE on the package's -2 deg setup is the +2 deg one mirrored in x, q(-x, y) to 1e-6 p
    (round-off and the setups' mirror, 1e-7 relative in test_contact_ends::test_mirror; measured
    5e-8 p), psi -> -psi, s and m the same (1e-9 rad, 1e-6 N m; measured 4e-12, 6e-9)."""
    sol, P, sc = package(-2.0, 10 / 3.6)
    assert P["sigma"] == -1.0
    mir = fj.solve_junction(P, "tensionless", level=2)
    ref = cam2.fe["solutions"][1]                       # level 2 of the +2 deg case
    X, Y = grid(P, 17, 17)
    assert np.max(np.abs(mir.pressure(-X, Y) - ref.pressure(X, Y))) < 1e-6 * P["p"]
    assert abs(mir.psi + ref.psi) < 1e-9 and abs(mir.s - ref.s) < 1e-9 and abs(mir.m - ref.m) < 1e-6


def _rule_defects(sol, P, sc):
    """The package's (56), (60) residuals of its reported (clipped) map by an independent 240 x 240
    composite Gauss rule: what its own integration leaves out at the contact line (with the contact
    set at its rule's points, [B], 3-7e-4; exact along its rule's lines, [C], this rule's own error)."""
    X, Y, Wt = gauss_rect(P, panels=20, n=12)
    q = np.asarray(sol.pressure(X, Y))
    return (float(np.sum(q * Wt)) - P["W"],
            float(np.sum(X * q * Wt)) + P["M_60"] + P["T_psi"] * sc["psi"])


# the rule defects' tolerance: the independent 240 x 240 rule's own error (its cells cut by the contact
# line, where max(q, 0) has a kink: measured 5-7e-7 W, 2-3e-7 W b, falling to 1e-8 W with 160 panels
# along y) plus the package's remaining error in xi (the rule's lines carry the contact line: by an
# 80 x 80-panel rule 1e-8 W at 2 deg, 2e-7 W at 4 deg), with a margin of 5
RULE_DEFECT_TOL = (5e-6, 2e-6)   # W, W b


def test_fe_junction_matches_richer_basis(cam2):
    """The same at (16, 8), tensionless and bilateral (the FE on each solution's own setup, which
    moves with the basis through theta0, s, m).  Bilateral (a smooth solution but for the corners):
    the richer basis is closer to the FE than the default (measured [A] and [B] 0.29 % -> 0.07 % of
    p, the Galerkin converging to the FE solution).  Tensionless: in [A], [B], [C] hardly closer or
    not at all ([A] 0.29 % -> 0.46 % of p; [B] 1.27 % -> 0.84 %, psi 4.1e-3 -> 2.1e-3 relative; [C]
    0.26 % -> 0.17 %): the package integrated max(q_lin, 0) with the contact set at its rule's
    points, and its rows (56), (60) missed the exact integrals of its own clipped map by [A] -3.4e-4 W
    and -1.3e-4 W b at (16, 8) (-3.7e-5 W, 2.4e-5 W b at (11, 6)), [B] 4.8e-4 W, 1.9e-4 W b (6.7e-4 W,
    3.1e-4 W b at (11, 6)), [C] 1.2e-4 W, 4.8e-5 W b (1.7e-4 W, 7.9e-5 W b at (11, 6)), not falling
    with the basis.  [D] the contact line resolved: the defects by the independent 240 x 240 rule
    (_rule_defects) are 7.1e-8 W, -3.2e-9 W b at (11, 6), 5.0e-8 W, -9.7e-9 W b at (16, 8), that
    rule's own error at the kink (RULE_DEFECT_TOL), and the tensionless map converges as the bilateral
    does: 0.07 % -> 0.02 % of p, psi -3.5e-4 -> -1.4e-4 relative.  Within the 1 % of p bound (the
    default's documented accuracy, which a richer basis must keep)."""
    msgs, ok_all = [], True
    cases = {}
    for found, basis in (("bilateral", (11, 6)), ("bilateral", (16, 8)), ("tensionless", (16, 8))):
        c = Case(2.0, 10 / 3.6, found, basis)
        ok, msg = c.check(f"2 deg, 10 km/h, {found}, {basis}")
        ok_all &= ok
        msgs.append(msg)
        cases[found, basis] = c
    assert ok_all, "\n".join(msgs)
    cases["tensionless", (11, 6)] = cam2
    dq = {k: c.dq() / c.P["p"] for k, c in cases.items()}
    assert dq["bilateral", (16, 8)] < dq["bilateral", (11, 6)], dq
    assert dq["tensionless", (16, 8)] < dq["tensionless", (11, 6)], dq
    for basis in ((11, 6), (16, 8)):
        c = cases["tensionless", basis]
        r56, r60 = _rule_defects(c.sol, c.P, c.sc)
        d56, d60 = r56 / c.P["W"], r60 / (c.P["W"] * c.P["b"])
        print(f"{basis} tensionless: rule defects {d56:.2e} W, {d60:.2e} W b; "
              f"max|dq| {dq['tensionless', basis]:.4f} p; psi pkg - fe {c.sc['psi'] - c.fine.psi:.2e}")
        assert abs(d56) < RULE_DEFECT_TOL[0] and abs(d60) < RULE_DEFECT_TOL[1], (basis, d56, d60)
