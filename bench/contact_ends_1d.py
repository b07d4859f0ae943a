"""Contact ends in 1-D: a belt ring in unilateral contact vs the paper's clamped-plate scheme.

    python bench/contact_ends_1d.py          (~1 min; writes bench/contact_ends_1d.json)

An independent check written from the equations of the paper ("Contact pressure distribution of
radial tire in motion with camber angle", sections 2, 3, 6-8); nothing of tirecasadi's ring or
belt code is used.  The public API (tc.solve at 0 deg, 0 km/h) is called only for the comparison
at the end.  Default tire read from tirecasadi/data/175SR14.toml; N_y from eq (37): 33.0 kN/m
(N_y b = 3961 N, N_y/a = 108 kPa).

1. Unilateral ring (the consistent model)
-----------------------------------------
Whole inextensible belt ring in the wheel plane, theta = 0 the contact centre, symmetry about
theta = 0 and pi (half ring [0, pi]).  w inward, v tangential, w = v'.  Energy per unit angle
    a [ D_x/(2a^4) (w'' + w)^2 + Phi(w) + K_t/2 v^2 + N_y b/(2a^2) (w'^2 - w^2) ]
      + a K_m b/2 max(d, 0)^2,     plus the load potential W h0,
Phi' = f(xi) = K_r0 (1 - kappa_r tanh(xi/xi_s)) xi (literal law, xi = w; for the small outward
xi of the free ring it stiffens slightly, immaterial).  Its Euler-Lagrange equation outside the
contact is eq (1) with K_r -> f'(w) (checked on the discrete solution: residual 3e-5 of K_t v).

Kinematics.  Material point at (a - w) e_r + v e_theta; its depth below the hub is
Z = (a - w) cos(theta) - v sin(theta); the tread column (thickness H) is taken along the road
normal, since the belt is flat where it touches.  Tread compression
    d(theta) = (a - w) cos(theta) - v sin(theta) + H - h0,     q = K_m max(d, 0)  [Pa],
delta = a + H - h0.  With this d the road force is vertical (dd/dw = -cos, dd/dv = -sin) and
the hub check (the springs' vertical resultant, bending and tension being invariant under a
rigid translation) returns W to 1e-9.  The brief's literal d = (a + H - w) cos(theta) - h0
drops v sin(theta) ~ delta theta^2 (1.2 mm at the end at 4 kN, against a tread compression
< 0.5 mm) and shortens H by H(1 - cos theta) (0.3 mm at the end); its road force is radial,
so the hub sees only 98 % of W (3921 N of 4000).  It is kept as a sensitivity row
("radial kinematics"): delta -4 %, c +3 %, peak -2 %.
The road energy is counted per material length a dtheta (tread attached to the inextensible
belt), so W = integral q b a dtheta exactly, and y along the road is the arc length a theta of
the flattened belt (as c = a theta0 in the decomposition).  The road position of the material
point by the linear kinematics, X = (a - w) sin + v cos, runs ahead of a theta by the
second-order stretch that w = v' ignores (0.7 mm at the end at 4 kN; integral q b dX = 1.009 W).

Discretisation.  Mixed finite differences on a uniform grid, N intervals on [0, pi]: w and
k = w'' + w at the half nodes, v at the nodes (v_0 = v_N = 0), h0; the constraints
k = (w_{j+1} - 2 w_j + w_{j-1})/h^2 + w_j (w even at 0, pi) and h w_j = v_{j+1} - v_j by
multipliers.  Energy: midpoint sums.  The discrete energy is convex (f' >= 0.4 K_r0, max(d,0)^2
convex, d linear), so the minimiser is unique: semismooth Newton on the KKT system with an
Armijo line search on the energy, 7-8 steps (31 at N = 8000, where a node at the end toggles).
(A v-only sixth-order scheme stalls at round-off eps (l/h)^6, a w-primal one at eps (l/h)^4
~ 1e-7 m at N = 32000; the mixed form keeps eps (l/h)^2.)  Contact end: linear interpolation of
d between half nodes.  Production N = 16000 (h = 0.060 mm of belt).

Convergence at 4 kN (N = 1000 ... 64000, h = 0.96 ... 0.015 mm):
    delta 23.891383, 23.891110, 23.891122, 23.891123, 23.891118, 23.891119, 23.891119 mm
    c     76.1153,   76.1089,   76.1106,   76.1109,   76.1108,   76.1108,   76.1108 mm
    peak  259.059,   259.062,   259.070,   259.071,   259.072,   259.072,   259.072 kPa
    half-rise 5.7330, 5.7345, 5.7341, 5.7340, 5.7340, 5.7340, 5.7340 mm
The error is O(h^2) with an oscillating part from where the end falls between nodes.  N = 16000
differs from N = 64000 by 1e-8 (delta), 4e-7 (c), 9e-7 (peak), 3e-7 (half-rise), 4e-8
(centre pressure): every stored 4-digit number is converged.

2. The paper's decomposition in 1-D
-----------------------------------
Free ring theta in [theta0, pi]: the sixth-order eq (1) with K_r -> f'(w) (the tangent of the
nonlinear law in place of the paper's stepwise secant), end conditions (12) v'' + v = -a theta0,
(13) w'' + w = 0, (14) v cos - v' sin = a (theta0 - sin theta0), symmetry at pi (v = v'' =
v'''' = 0); scipy solve_bvp, tol 1e-9.  F = D_x/a^3 (w''' + w') at theta0 (> 0: the ring pulls
the contact belt down; the tension has no vertical component at the flat end),
zeta = w cos(theta0) + v sin(theta0) (the end's vertical elastic displacement, (28)).
Contact strip y in [-c, c], c = a theta0, solved exactly by finite differences (M = 2000
intervals on [0, c]; finer meshes lose digits to round-off):
    D_x wbar'''' - N_y b wbar'' + K_m b wbar = K_m b omega1 - p b - f(xi(y)),
    wbar(+-c) = wbar'(+-c) = 0,   q = K_m (omega1 - wbar),
with xi(y) = (c^2 - y^2)/(2a) + zeta, (51) with wbar neglected.  Reading: in 1-D the sidewall
edge shears (49)-(50), 1/2 K_r(xi) xi at each edge, become the line load f(xi) on the strip, and
(57)'s spring share is int_{-c}^{c} f(xi(y)) dy (the two 1/2-integrals added, the nonlinear f
integrated exactly; (59)'s "2 zeta y" per edge reads as twice this integral's zeta term and is not
used).  theta0 from (57): W = 2 p b c + 2F + int f dy (depends on theta0 alone); omega1 from
(56): W = int q b dy.  Solving the strip exactly makes (56) and (57) together equivalent to
continuity of the end shear: D_x wbar'''(c) = F (checked, 188.8 N both at 4 kN).  The moment is
not continuous: the clamped strip ends with D_x wbar'' = 1.39 N m, the ring with 0 by (13).
Deflection: delta_28 = a (1 - cos theta0) + zeta is the belt's; the tire deflection to compare
with a + H - h0 is delta_28 + omega1 (the tread at the end is compressed by omega1).
Convergence: ring tol 1e-6 vs 1e-9 and strip M/2 vs M change theta0 by 4e-13, omega1 by 5e-6.
Without the line load f on the strip (only p b) K_m omega1 would be 455 kPa and the centre 170 kPa
at 4 kN, far from the project: the reading with the line load is the one the project follows.
A variant with N_y/a in place of p on the strip (the uniform load that the ring energy's tension
term leaves on a flat belt) is stored as "decomposition_Ny_over_a"; see 4.

3. Results (y from the centre; all profiles on 41 points in the json)
---------------------------------------------------------------------
 W     model                    delta    c     peak  at y   q_end  half-rise  q(0)
 N                              mm       mm    kPa   mm     kPa    mm         kPa
 3000  unilateral ring          18.93   63.52  232.8  37.9    0     5.68      201.7
       decomposition (p)        16.82*  50.53  287.9  end   287.9    -        223.5
       project tc.solve         16.86   50.53  299.8  edge  285.5    -        224.7 (width avg)
 4000  unilateral ring          23.89   76.11  259.1  50.2    0     5.73      219.3
       decomposition (p)        22.75*  64.96  315.0  end   315.0    -        232.7
       project tc.solve         22.86   64.96  333.6  edge  312.1    -        233.6 (width avg)
 5000  unilateral ring          28.42   86.81  283.6  60.7    0     5.78      240.0
       decomposition (p)        28.78*  78.49  340.6  end   340.6    -        244.3
       project tc.solve         29.01   78.49  366.9  edge  337.3    -        244.9 (width avg)
 * delta_28; delta_28 + omega1 = 17.30 / 23.27 / 29.35 mm.  Project q_end = K_m omega1; its
 peak is the 2-D plate's edge value at the end, its q(0) the width average (1/b) int p dx.
 Force checks: unilateral 2 b int q d(a theta) = W to 1e-6, hub force = W to 1e-9;
 decomposition int q b dy = W by construction, (57) = W to 1e-12; project (64 x 400 Gauss) = W.

4. What the comparison shows
----------------------------
* End behaviour.  In the unilateral ring the pressure leaves the end linearly, 26-31 kPa per mm
  (the belt meets the road at 2.4-2.9 deg: tread slope 0.043-0.051), reaches half its peak
  5.7-5.8 mm inside the end, nearly independent of the load (of the order of the belt-on-tread
  lengths (D_x/(K_m b))^(1/4) = 12 mm and sqrt(N_y/K_m) = 7.4 mm), and peaks at 0.60-0.70 c,
  dropping to the end.  The decomposition's pressure rises towards the end and jumps there from
  K_m omega1 = 288-341 kPa (its maximum) to 0.
* Contact length: the unilateral contact is longer by 26 / 17 / 11 % (3 / 4 / 5 kN).
* Peak pressure: lower by 19 / 18 / 17 % (233-284 kPa against 288-341 kPa), and inside.
* Centre pressure: lower by 10 / 6 / 2 %.
* Deflection: +12.6 / +5.0 / -1.3 % against delta_28 (+9.4 / +2.6 / -3.2 % against
  delta_28 + omega1): the unilateral ring is softer at 3 kN, stiffer at 5 kN; secant stiffness
  3-5 kN 211 N/mm against 167 N/mm (project 165 N/mm).
* Where the difference comes from.  The unilateral ring meets the contact end with nearly the
  paper's free-ring conditions: moment -0.12 / 0.26 / 0.62 N m (against 0 by (13); the flattening
  moment inside the contact is -D_x/a = -4.4 N m) and end shear 162 / 177 / 190 N (F of the
  decomposition 145 / 189 / 232 N).  The difference is in the contact part: (i) the clamped strip
  must put omega1 of tread compression at the end, where the ring lets d fall to 0 over ~6 mm;
  (ii) the uniform part of the contact pressure.  In the ring energy a flat belt gets N_y/a =
  108 kPa from the tension term, plus mu/(a b) from the inextensibility multiplier mu (the
  linearised hoop-force change, 1.5 / 2.0 / 2.6 kN at the centre, 42 / 56 / 70 kPa), plus f/b
  (49-65 kPa): 108 + 42-70 = 150-178 kPa of "inflation" against the full p = 180 kPa of (57).
  The ring's uniform part grows with the load (mu does) towards p, which is why the gaps in c,
  centre pressure and delta shrink from 3 to 5 kN; what is left at 5 kN (c +11 %, peak -17 %) is
  mostly the end treatment (i).  With N_y/a in place of p the decomposition moves far away
  (4 kN: delta_28 31.5 mm, c 84.3 mm), so the paper's 2 p b c is, for this ring energy, closer
  than its obvious alternative.
* The 1-D decomposition reproduces the project: theta0 and c agree to 5e-8 (the project's row
  (57) is this one), delta to +0.2 / +0.5 / +0.8 %, K_m omega1 to -0.8 / -0.9 / -1.0 %, the
  width-averaged centre pressure to +0.5 / +0.4 / +0.2 % and the width-averaged profile to ~1 %
  all along; the project's peak (the plate's edge corners at the end, from the width direction
  and the edge springs) is 4 / 6 / 8 % above the 1-D end value.

5. Doubts
---------
* The multiplier mu: the linear inextensible ring lets the hoop-force change act on the
  reference curvature 1/a also where the belt is flat; a geometrically consistent ring would not
  (there (N_y b + Delta T) times the flat curvature is 0).  mu is 39-64 % of N_y b here, so this is
  not a small correction: it carries 21-29 % of the centre pressure.  The end behaviour (zero
  pressure, the ~6 mm rise) is local belt-on-tread mechanics and should survive a consistent ring
  (not tested); delta, c, the level of the pressure and probably the place of the inner peak would
  move.
* The brief's radial kinematics vs the vertical one used here (see 1): 4 % in delta.
* (57)'s spring share and the spring load on the strip (see 2); the decomposition ignores K_t and
  the hoop multiplier in the contact, as the paper does.
"""
from __future__ import annotations

import json
import math
import sys
import time
import tomllib
from pathlib import Path

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.integrate import solve_bvp
from scipy.optimize import brentq

ROOT = Path(__file__).resolve().parent.parent
TOML = ROOT / "tirecasadi" / "data" / "175SR14.toml"
OUT = Path(__file__).resolve().parent / "contact_ends_1d.json"

LOADS = (3000.0, 4000.0, 5000.0)
N_RING = 16000            # intervals on [0, pi] for the unilateral ring (h = 0.060 mm of belt)
N_LADDER = (1000, 2000, 4000, 8000, 16000, 32000, 64000)
M_STRIP = 2000            # intervals on [0, c] for the clamped strip (finer meshes lose digits to
                          # the round-off of the fourth difference: eps (c/M)^-4 D_x/(K_m b))
NPROF = 41                # points of the printed / stored pressure profiles


# ----------------------------------------------------------------------------- parameters
def load_params(path=TOML):
    raw = tomllib.load(open(path, "rb"))
    P = {}
    for sec in raw.values():
        if isinstance(sec, dict):
            for k, v in sec.items():
                if isinstance(v, dict) and "value" in v:
                    P[k] = float(v["value"])
    # eq (37): circumferential inflation tension per unit width
    P["N_y"] = P["p"] * P["r_D"] * (1.0 - (P["r_D"] ** 2 - P["r_C"] ** 2) / (P["r_D"] * P["b"])
                                     / math.tan(P["phi_D"]))
    P["Nb"] = P["N_y"] * P["b"]          # belt tension [N]
    return P


# ----------------------------------------------------------------------------- sidewall spring law
_GX, _GW = np.polynomial.legendre.leggauss(20)


def spring_f(P, xi):
    """force per unit length f(xi) = K_r0 (1 - kappa tanh(xi/xi_s)) xi"""
    return P["K_r0"] * (1.0 - P["kappa_r"] * np.tanh(xi / P["xi_s"])) * xi


def spring_df(P, xi):
    s = xi / P["xi_s"]
    return P["K_r0"] * (1.0 - P["kappa_r"] * (np.tanh(s) + s / np.cosh(s) ** 2))


def spring_energy(P, xi):
    """Phi(xi) = int_0^xi f, by a 20-point Gauss rule (the integrand is smooth)"""
    xi = np.asarray(xi, float)
    s = 0.5 * xi[..., None] * (1.0 + _GX)
    I = 0.5 * xi * np.sum(_GW * s * np.tanh(s / P["xi_s"]), axis=-1)
    return P["K_r0"] * (0.5 * xi ** 2 - P["kappa_r"] * I)


# ----------------------------------------------------------------------------- unilateral ring
class UnilateralRing:
    """Half ring theta in [0, pi] (symmetry about the contact centre and about the top).

    Unknowns: w and the curvature change k = w'' + w at the half nodes theta_j = (j + 1/2) h
    (j = 0..N-1), v at the nodes theta_i = i h (i = 1..N-1; v_0 = v_N = 0, v odd about 0 and pi)
    and h0.  Two sets of linear constraints, held by multipliers (Newton on the KKT system):
    k_j = (w_{j+1} - 2 w_j + w_{j-1})/h^2 + w_j (ghosts w_{-1} = w_0, w_N = w_{N-1}: w even about 0
    and pi) and the inextensibility h w_j = v_{j+1} - v_j.  Mixed form: no residual differences the
    unknowns more than twice, so the round-off stays at eps (l/h)^2 (a v-only sixth-order scheme
    stalls at eps (l/h)^6, a w-primal fourth-order one at eps (l/h)^4: 1e-7 m at N = 32000)."""

    def __init__(self, P, N, kinematics="vertical"):
        self.P, self.N, self.kin = P, N, kinematics
        a, D, Kt, Nb = P["a"], P["D_x"], P["K_t"], P["Nb"]
        h = math.pi / N
        self.h = h
        self.th = (np.arange(N) + 0.5) * h                       # half nodes
        nv = N - 1
        self.nw, self.nv = N, nv
        self.n = 2 * N + nv + 1                                  # [w, k, v, h0]
        self.Dv = sp.diags([np.full(N, 1.0), np.full(N, -1.0)], [0, -1], shape=(N, nv)).tocsr()
        self.Av = sp.diags([np.full(N, 0.5), np.full(N, 0.5)], [0, -1], shape=(N, nv)).tocsr()
        main = np.full(N, -2.0)
        main[0] = main[-1] = -1.0
        L = sp.diags([np.ones(N - 1), main, np.ones(N - 1)], [-1, 0, 1]) / h ** 2
        self.Cw = (L + sp.identity(N)).tocsr()                   # w'' + w at the half nodes
        self.D1 = (sp.diags([np.full(N - 1, -1.0), np.full(N - 1, 1.0)], [0, 1],
                            shape=(N - 1, N)) / h).tocsr()       # w' at the interior nodes
        self.Tww = ((Nb * h / a) * (self.D1.T @ self.D1 - sp.identity(N))).tocsr()
        self.kb = D * h / a ** 3
        self.kvv = a * Kt * h
        c, s = np.cos(self.th), np.sin(self.th)
        self.cos, self.sin = c, s
        Jv = -(sp.diags(s) @ self.Av) if kinematics == "vertical" else sp.csr_matrix((N, nv))
        self.Jd = sp.hstack([-sp.diags(c), sp.csr_matrix((N, N)), Jv,
                             sp.csr_matrix(-np.ones((N, 1)))]).tocsr()
        s1 = self.kb
        s2 = self.kb * 4.0 / h ** 2
        C1 = sp.hstack([-self.Cw, sp.identity(N), sp.csr_matrix((N, nv + 1))])
        C2 = sp.hstack([h * sp.identity(N), sp.csr_matrix((N, N)), -self.Dv, sp.csr_matrix((N, 1))])
        self.Ccon = sp.vstack([s1 * C1, s2 * C2]).tocsr()

    def split(self, x):
        N, nv = self.nw, self.nv
        return x[:N], x[N:2 * N], x[2 * N:2 * N + nv], x[-1]

    def d_of(self, x):
        P = self.P
        w, k, v, h0 = self.split(x)
        if self.kin == "vertical":
            return (P["a"] - w) * self.cos - (self.Av @ v) * self.sin + P["H"] - h0
        return (P["a"] + P["H"] - w) * self.cos - h0

    def energy(self, x, W):
        P, h, a = self.P, self.h, self.P["a"]
        w, k, v, h0 = self.split(x)
        wp = self.D1 @ w
        d = np.maximum(self.d_of(x), 0.0)
        return (0.5 * self.kb * (k @ k) + 0.5 * (P["Nb"] * h / a) * (wp @ wp - w @ w)
                + 0.5 * self.kvv * (v @ v) + a * h * np.sum(spring_energy(P, w))
                + a * h * 0.5 * P["K_m"] * P["b"] * (d @ d) + 0.5 * W * h0)

    def solve(self, W, x0=None, tol=1e-11, maxit=60):
        P, h, a = self.P, self.h, self.P["a"]
        N, nv = self.nw, self.nv
        if x0 is None:
            x = np.zeros(self.n)
            x[-1] = a + P["H"] - W / 1.75e5
        else:
            x = x0.copy()
        kmb = a * h * P["K_m"] * P["b"]
        Z = sp.csr_matrix((2 * N, 2 * N))
        steps = []
        for it in range(maxit):
            w, k, v, h0 = self.split(x)
            d = self.d_of(x)
            dp = np.maximum(d, 0.0)
            chi = (d > 0).astype(float)
            g = np.concatenate([self.Tww @ w + a * h * spring_f(P, w), self.kb * k, self.kvv * v,
                                [0.5 * W]]) + kmb * (self.Jd.T @ dp)
            Hd = sp.block_diag([self.Tww + sp.diags(a * h * spring_df(P, w)),
                                self.kb * sp.identity(N), self.kvv * sp.identity(nv),
                                sp.csr_matrix((1, 1))])
            Hm = Hd + self.Jd.T @ sp.diags(kmb * chi) @ self.Jd
            KKT = sp.bmat([[Hm, self.Ccon.T], [self.Ccon, Z]], format="csc")
            rhs = np.concatenate([-g, -(self.Ccon @ x)])
            sol = spla.spsolve(KKT, rhs)
            dx = sol[: self.n]
            self.lam = sol[self.n:]
            E0 = self.energy(x, W)
            slope = g @ dx
            t = 1.0
            while True:
                E1 = self.energy(x + t * dx, W)
                if E1 <= E0 + 1e-4 * t * slope or np.max(np.abs(t * dx)) < 1e-10:
                    break
                t *= 0.5
                if t < 1e-8:
                    raise RuntimeError("line search failed")
            x = x + t * dx
            steps.append(float(np.max(np.abs(dx[:N]))))
            if t == 1.0 and steps[-1] < tol:
                break
        else:
            raise RuntimeError(f"Newton did not converge, steps {steps[-5:]}")
        self.iters = it + 1
        self.steps = steps
        return x

    def post(self, x, W):
        P, h, a, b = self.P, self.h, self.P["a"], self.P["b"]
        w, k, v, h0 = self.split(x)
        vb = self.Av @ v
        d = self.d_of(x)
        q = P["K_m"] * np.maximum(d, 0.0)
        if self.kin == "vertical":
            X = (a - w) * self.sin + vb * self.cos
        else:
            X = (a + P["H"] - w) * self.sin
        S = a * self.th                                          # arc length along the belt
        on = d > 0
        nzones = int(on[0]) + int(np.sum(np.diff(on.astype(int)) == 1))
        j = int(np.flatnonzero(~on)[0]) - 1                      # last node of the central zone
        tt = d[j] / (d[j] - d[j + 1])
        Xc = X[j] + tt * (X[j + 1] - X[j])
        thc = self.th[j] + tt * h
        # y along the road = arc length a theta of the flattened (inextensible) belt, as in the
        # decomposition (c = a theta0); X, the road position of the material point by the linear
        # kinematics, runs ahead of it by ~a theta^3/6 (the second-order stretch that w = v'
        # ignores): 0.7 mm at the end at 4 kN.
        Xs = np.concatenate([[0.0], S[: j + 1], [a * thc]])
        q0 = q[0] + (q[0] - q[1]) * 0.5
        qs = np.concatenate([[q0], q[: j + 1], [0.0]])
        kpk = int(np.argmax(qs))
        qpk = qs[kpk]
        kk = int(np.flatnonzero(qs >= 0.5 * qpk)[-1])           # outermost sample at >= half peak
        fr = (qs[kk] - 0.5 * qpk) / (qs[kk] - qs[kk + 1])
        Xhalf = Xs[kk] + fr * (Xs[kk + 1] - Xs[kk])
        M = P["D_x"] / a ** 2 * k                                # bending moment D_x/a^2 (w'' + w)
        W_lagr = 2.0 * a * h * P["K_m"] * b * np.sum(np.maximum(d, 0.0))
        W_arc = 2.0 * b * np.trapezoid(qs, Xs)
        Xr = np.concatenate([[0.0], X[: j + 1], [Xc]])
        W_road = 2.0 * b * np.trapezoid(qs, Xr)
        # end shear of the belt at the contact end, D_x/a^3 (w''' + w') = D_x/a^3 dk/dtheta
        dk = np.gradient(k, h)
        F_end = P["D_x"] / a ** 3 * float(np.interp(thc, self.th, dk))
        # the inextensibility multiplier = linearised hoop-force change; in the flat contact it
        # still acts on the reference curvature 1/a and adds mu/(a b) to the pressure
        mu = getattr(self, "lam", None)
        mu0 = float(self.kb * 4.0 / h ** 2 * mu[self.nw]) if mu is not None else float("nan")
        # hub check: the sidewall springs' vertical resultant (radial f(w) and tangential K_t v);
        # bending and the tension term are invariant under a rigid translation of the ring
        thn = np.arange(1, self.N) * h
        W_hub = 2.0 * a * h * (np.sum(spring_f(P, w) * self.cos)
                               + P["K_t"] * np.sum(v * np.sin(thn)))
        # slope of q at the end (the pressure rises linearly from the contact end)
        # (least squares q = s1 r + s2 r^2 in the distance r from the end over the last 1 mm)
        r_ = Xs[-1] - Xs[1:-1]
        sel = r_ < 1e-3
        A_ = np.column_stack([r_[sel], r_[sel] ** 2])
        slope_end = float(np.linalg.lstsq(A_, qs[1:-1][sel], rcond=None)[0][0])
        return dict(delta=a + P["H"] - h0, h0=h0, theta_c=thc, c=a * thc, c_road_X=Xc, peak=qpk,
                    y_peak=Xs[kpk],
                    q_centre=qs[0], q_end=0.0, half_rise=a * thc - Xhalf, zones=nzones,
                    q_slope_end=slope_end, tread_slope_end=slope_end / P["K_m"],
                    W_lagrangian=W_lagr, W_arc=W_arc, W_road=W_road, W_hub=W_hub,
                    F_end=F_end, mu_centre=mu0, q_share_mu_centre=mu0 / (a * b),
                    q_share_Ny_over_a=P["N_y"] / a,
                    q_share_springs_centre=float(spring_f(P, w[0])) / b, w_centre=w[0],
                    M_end=float(np.interp(thc, self.th, M)), M_centre=M[0],
                    X=X, q=q, Xs=Xs, qs=qs, d=d, w=w)


# ----------------------------------------------------------------------------- decomposition
def ring_bvp(P, theta0, guess=None, tol=1e-9):
    """Free ring theta in [theta0, pi], V = v/a; end conditions (12) (13) (14), symmetry at pi."""
    a, D, Nb, Kt = P["a"], P["D_x"], P["Nb"], P["K_t"]
    c4 = a ** 4 / D

    def fun(x, y):
        V, V1, V2, V3, V4, V5 = y
        fp = spring_df(P, a * V1)
        V6 = -2 * V4 - V2 - c4 * (fp * V2 - Nb / a ** 2 * (V4 + V2) - Kt * V)
        return np.vstack([V1, V2, V3, V4, V5, V6])

    def bc(ya, yb):
        s, c = math.sin(theta0), math.cos(theta0)
        return np.array([ya[2] + ya[0] + theta0,                    # (12) belt flat at the end
                         ya[3] + ya[1],                              # (13) zero moment
                         ya[0] * c - ya[1] * s - (theta0 - s),       # (14) horizontal end position
                         yb[0], yb[2], yb[4]])                       # symmetry at pi (v odd)

    if guess is None:
        x = np.linspace(theta0, math.pi, 600)
        y = np.zeros((6, x.size))
    else:
        xs, ys = guess
        x = theta0 + (xs - xs[0]) * (math.pi - theta0) / (xs[-1] - xs[0])
        y = ys
    sol = solve_bvp(fun, bc, x, y, tol=tol, max_nodes=200000)
    if not sol.success:
        raise RuntimeError(f"ring BVP failed at theta0={theta0}: {sol.message}")
    y0 = sol.y[:, 0]
    F = D / a ** 2 * (y0[4] + y0[2])                  # D_x/a^3 (w''' + w'), w = a V'
    zeta = a * (y0[1] * math.cos(theta0) + y0[0] * math.sin(theta0))
    return dict(F=F, zeta=zeta, w_end=a * y0[1], v_end=a * y0[0], sol=sol,
                guess=(sol.x, sol.y), nodes=sol.x.size)


def spring_share(P, theta0, zeta):
    """(57): the springs under the contact, both belt edges together: int_{-c}^{c} f(xi(y)) dy with
    xi(y) = (c^2 - y^2)/(2a) + zeta (51), wbar neglected as in (51)."""
    a = P["a"]
    c = a * theta0
    gx, gw = np.polynomial.legendre.leggauss(40)
    y = 0.5 * c * (1 + gx)
    xi = (c * c - y * y) / (2 * a) + zeta
    return 2.0 * 0.5 * c * np.sum(gw * spring_f(P, xi))


def strip_solve(P, c, zeta, W, p_strip, M=M_STRIP, springs_on_strip=True):
    """Clamped strip on [-c, c] (solved on [0, c], symmetric):
    D_x w'''' - N_y b w'' + K_m b w = K_m b omega1 - p_strip b - f(xi(y)), w(c) = w'(c) = 0,
    omega1 from W = int q b dy, q = K_m (omega1 - w)."""
    a, b, D, Nb, Km = P["a"], P["b"], P["D_x"], P["Nb"], P["K_m"]
    hy = c / M
    y = np.arange(M + 1) * hy
    n = M                                   # unknowns w_0 .. w_{M-1}; w_M = 0
    # operator rows k = 0..M-1 with ghosts w_{-k} = w_k (symmetry), w_{M+1} = w_{M-1} (clamp)
    rows, cols, vals = [], [], []

    def add(k, j, val):
        if j < 0:
            j = -j
        if j == M + 1:
            j = M - 1
        if j == M:
            return
        rows.append(k)
        cols.append(j)
        vals.append(val)

    s4 = D / hy ** 4
    s2 = Nb / hy ** 2
    for off, c4_, c2_ in ((-2, 1, 0), (-1, -4, 1), (0, 6, -2), (1, -4, 1), (2, 1, 0)):
        for k in range(M):
            add(k, k + off, s4 * c4_ - s2 * c2_)
    Kop = sp.coo_matrix((vals, (rows, cols)), shape=(n, n)).tocsr() + sp.identity(n) * Km * b
    xi = (c * c - y[:M] ** 2) / (2 * a) + zeta
    wa = spla.spsolve(Kop.tocsc(), np.full(n, Km * b))
    load = -p_strip * b - (spring_f(P, xi) if springs_on_strip else 0.0 * xi)
    wb = spla.spsolve(Kop.tocsc(), load)
    wa = np.append(wa, 0.0)
    wb = np.append(wb, 0.0)
    wt = np.full(M + 1, hy)
    wt[0] = wt[-1] = hy / 2
    # W = 2 b K_m int_0^c (omega1 (1 - wa) - wb) dy
    omega1 = (W / (2 * b * Km) + wt @ wb) / (wt @ (1 - wa))
    wbar = omega1 * wa + wb
    q = Km * (omega1 - wbar)
    # end shear and end moment of the strip (one-sided differences of second order)
    w3 = (-2.5 * wbar[-1] + 9 * wbar[-2] - 12 * wbar[-3] + 7 * wbar[-4] - 1.5 * wbar[-5]) / hy ** 3
    w2 = (2 * wbar[-1] - 5 * wbar[-2] + 4 * wbar[-3] - wbar[-4]) / hy ** 2
    return dict(omega1=omega1, y=y, wbar=wbar, q=q, W_check=2 * b * (wt @ q),
                S_end=-D * w3, M_end=D * w2)


def decomposition(P, W, p_strip, theta_bracket=(0.06, 0.45), tol=1e-9, M=M_STRIP,
                  springs_on_strip=True):
    """The paper's scheme in 1-D: theta0 from (57), omega1 from (56)."""
    a, b = P["a"], P["b"]
    cache = {"guess": None}

    def g(th0):
        r = ring_bvp(P, th0, guess=cache["guess"], tol=tol)
        cache["guess"] = r["guess"]
        return 2 * p_strip * b * a * th0 + 2 * r["F"] + spring_share(P, th0, r["zeta"]) - W

    th0 = brentq(g, *theta_bracket, xtol=1e-12, rtol=1e-12)
    r = ring_bvp(P, th0, guess=cache["guess"], tol=tol)
    c = a * th0
    S = spring_share(P, th0, r["zeta"])
    st = strip_solve(P, c, r["zeta"], W, p_strip, M=M, springs_on_strip=springs_on_strip)
    d28 = a * (1 - math.cos(th0)) + r["zeta"]
    qk = st["q"]
    kpk = int(np.argmax(qk))
    return dict(theta0=th0, c=c, zeta=r["zeta"], F=r["F"], spring_share=S,
                inflation_share=2 * p_strip * b * c,
                delta_28=d28, delta_tire=d28 + st["omega1"], omega1=st["omega1"],
                q_end=P["K_m"] * st["omega1"], peak=qk[kpk], y_peak=st["y"][kpk], q_centre=qk[0],
                W_56=st["W_check"], W_57=2 * p_strip * b * c + 2 * r["F"] + S,
                strip_end_shear=st["S_end"], strip_end_moment=st["M_end"], ring_nodes=r["nodes"],
                w_end_ring=r["w_end"], y=st["y"], q=qk)


# ----------------------------------------------------------------------------- project
def project(P, W, ygrid, nx=64):
    sys.path.insert(0, str(ROOT))
    import tirecasadi as tc
    t = tc.load_tire()
    s = tc.solve(t, W, 0.0, 0.0)
    b = P["b"]
    gx, gw = np.polynomial.legendre.leggauss(nx)
    x = 0.5 * b * gx
    X, Y = np.meshgrid(x, ygrid, indexing="ij")
    pr = np.asarray(s.pressure(X.ravel(), Y.ravel()), float).reshape(X.shape)
    qbar = 0.5 * (gw @ pr)                                    # (1/b) int p dx
    # total force of the footprint, same rule in x, 2000-point Gauss in y over [-c, c]
    c = float(s.patch.c)
    gy, gwy = np.polynomial.legendre.leggauss(400)
    yy = c * gy
    X2, Y2 = np.meshgrid(x, yy, indexing="ij")
    p2 = np.asarray(s.pressure(X2.ravel(), Y2.ravel()), float).reshape(X2.shape)
    Wtot = 0.5 * b * c * (gw @ p2 @ gwy)
    qb_end = 0.5 * (gw @ np.asarray(s.pressure(x, np.full(nx, 0.999999 * c)), float))
    return dict(theta0=float(s.theta0), omega1=float(s.omega1), delta=float(s.deflection), c=c,
                peak=float(s.peak_pressure), q_end_Km_omega1=P["K_m"] * float(s.omega1),
                q_end_width_avg=float(qb_end), q_centre_width_avg=float(qbar[0]),
                W_check=float(Wtot), qbar=qbar)


# ----------------------------------------------------------------------------- helpers
def sig(x, n=4):
    if isinstance(x, dict):
        return {k: sig(v, n) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [sig(v, n) for v in x]
    if isinstance(x, np.ndarray):
        return [sig(float(v), n) for v in x]
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (int, np.integer)):
        return int(x)
    if isinstance(x, (float, np.floating)):
        x = float(x)
        if x == 0.0 or not math.isfinite(x):
            return x
        return float(f"{x:.{n - 1}e}")
    return x


def profile_on(ygrid, ys, qs, c):
    """q on ygrid from the samples (ys ascending from the centre), zero beyond the end c"""
    out = np.interp(ygrid, ys, qs)
    out[ygrid > c] = 0.0
    return out


U_KEYS = ("delta", "c", "theta_c", "peak", "y_peak", "q_centre", "q_end", "half_rise",
          "q_slope_end", "tread_slope_end", "zones", "c_road_X", "W_lagrangian", "W_arc", "W_road", "W_hub",
          "M_end", "M_centre", "F_end", "mu_centre", "q_share_Ny_over_a", "q_share_springs_centre",
          "q_share_mu_centre")
UR_KEYS = ("delta", "c", "peak", "y_peak", "q_centre", "half_rise", "W_lagrangian", "W_arc",
           "W_hub")
D_KEYS = ("theta0", "c", "zeta", "F", "spring_share", "inflation_share", "delta_28", "delta_tire",
          "omega1", "q_end", "peak", "y_peak", "q_centre", "W_56", "W_57", "strip_end_shear",
          "strip_end_moment")
NOTES = {
    "units": "SI: m, Pa, N, N m; y from the contact centre along the road (arc length of the belt)",
    "unilateral": "inextensible ring on the nonlinear sidewall springs, tread Winkler layer in "
                  "compression only, d = (a - w) cos(theta) - v sin(theta) + H - h0, "
                  "delta = a + H - h0; q_end = 0; half_rise = distance from the end to where q "
                  "first reaches peak/2; mu_centre = inextensibility multiplier (linearised "
                  "hoop-force change) at the centre, q_share_* = its mu/(a b), N_y/a and f(w)/b",
    "unilateral_radial_kinematics": "the brief's literal d = (a + H - w) cos(theta) - h0 "
                                    "(no v sin(theta), H along the radius): road force radial, "
                                    "W_hub < W",
    "decomposition": "paper's scheme in 1-D: ring on [theta0, pi] with (12) (13) (14), F = D_x/a^3 "
                     "(w''' + w'), clamped strip with p b and the spring line load f(xi(y)); "
                     "theta0 from (57), omega1 from (56); delta_28 = a(1 - cos theta0) + zeta, "
                     "delta_tire = delta_28 + omega1; q_end = K_m omega1",
    "decomposition_Ny_over_a": "as decomposition with N_y/a in place of p (strip and (57)); its "
                               "q_profile is cut at the end of the common y grid",
    "project": "tc.solve(t, W, 0, 0); qbar_profile = (1/b) int p(x, y) dx, 64-point Gauss in x",
}


def rel(a, b):
    return (a - b) / b


def main():
    t0 = time.time()
    P = load_params()
    res = {"notes": NOTES,
           "parameters": {k: P[k] for k in ("a", "b", "p", "D_x", "K_r0", "kappa_r", "xi_s", "K_t",
                                            "K_m", "H", "r_C", "r_D", "phi_D", "N_y", "Nb")}}
    res["parameters"]["N_y_over_a"] = P["N_y"] / P["a"]
    print(f"N_y = {P['N_y']:.1f} N/m (N_y b = {P['Nb']:.1f} N), "
          f"N_y/a = {P['N_y'] / P['a'] / 1e3:.2f} kPa, p = {P['p'] / 1e3:.0f} kPa")

    # ---- mesh convergence of the unilateral ring at 4 kN
    print("unilateral ring, 4 kN, mesh ladder:")
    conv = []
    keys = ("delta", "c", "peak", "y_peak", "half_rise", "q_centre", "q_slope_end", "W_arc",
            "W_hub")
    for N in N_LADDER:
        R = UnilateralRing(P, N)
        r = R.post(R.solve(4000.0), 4000.0)
        conv.append({"N": N, "h_mm": P["a"] * R.h * 1e3, "newton_iterations": R.iters,
                     **{k: r[k] for k in keys}})
        print(f"  N={N:6d} (h={P['a'] * R.h * 1e3:.4f} mm): delta={r['delta'] * 1e3:.6f} mm "
              f"c={r['c'] * 1e3:.5f} mm peak={r['peak'] / 1e3:.4f} kPa "
              f"q0={r['q_centre'] / 1e3:.4f} kPa half={r['half_rise'] * 1e3:.4f} mm "
              f"W_hub={r['W_hub']:.4f} N it={R.iters}")
    fin = conv[-1]
    iN = N_LADDER.index(N_RING)
    est = {}
    for k in ("delta", "c", "peak", "half_rise", "q_centre"):
        dev = [abs(e[k] - fin[k]) / abs(fin[k]) for e in conv[:-1]]
        est[k] = {"relative_deviation_from_finest": dict(zip([str(n) for n in N_LADDER[:-1]], dev)),
                  "relative_error_at_N_RING": dev[iN] if iN < len(dev) else 0.0}
    res["convergence_unilateral_4kN"] = {"N_RING": N_RING, "finest": N_LADDER[-1], "ladder": conv,
                                         "estimate": est}
    print(f"  N_RING = {N_RING} against N = {N_LADDER[-1]}: "
          + ", ".join(f"{k} {v['relative_error_at_N_RING']:.1e}" for k, v in est.items()))

    # ---- decomposition: tolerance / mesh study at 4 kN
    dA = decomposition(P, 4000.0, P["p"], tol=1e-6, M=M_STRIP // 2)
    dB = decomposition(P, 4000.0, P["p"], tol=1e-9, M=M_STRIP)
    cd = {k: {"ring tol 1e-6, strip M/2": dA[k], "ring tol 1e-9, strip M": dB[k],
              "relative_difference": abs(dA[k] - dB[k]) / abs(dB[k])}
          for k in ("theta0", "zeta", "F", "delta_28", "omega1", "q_centre", "strip_end_shear")}
    res["convergence_decomposition_4kN"] = cd
    print("decomposition, 4 kN, ring tol 1e-6 & strip M/2 against tol 1e-9 & M: "
          + ", ".join(f"{k} {v['relative_difference']:.1e}" for k, v in cd.items()))

    # ---- reading check: the strip without the sidewall springs' line load (only p b on it)
    dS = decomposition(P, 4000.0, P["p"], springs_on_strip=False)
    res["decomposition_4kN_without_spring_load_on_strip"] = {
        k: dS[k] for k in ("theta0", "omega1", "q_end", "q_centre", "peak", "delta_tire")}

    # ---- the loads
    loads = {}
    for W in LOADS:
        R = UnilateralRing(P, N_RING)
        U = R.post(R.solve(W), W)
        Rr = UnilateralRing(P, N_RING // 2, kinematics="radial")
        Ur = Rr.post(Rr.solve(W), W)
        D = decomposition(P, W, P["p"])
        Dn = decomposition(P, W, P["N_y"] / P["a"])
        Pj = project(P, W, np.array([0.0]))
        yg = np.linspace(0.0, 1.05 * max(U["c"], D["c"], Pj["c"]), NPROF)
        Pj = project(P, W, yg)
        entry = {"y_profile": yg}
        entry["unilateral"] = {k: U[k] for k in U_KEYS}
        entry["unilateral"]["q_profile"] = profile_on(yg, U["Xs"], U["qs"], U["c"])
        entry["unilateral_radial_kinematics"] = {k: Ur[k] for k in UR_KEYS}
        entry["unilateral_radial_kinematics"]["q_profile"] = profile_on(yg, Ur["Xs"], Ur["qs"],
                                                                        Ur["c"])
        for name, Dd in (("decomposition", D), ("decomposition_Ny_over_a", Dn)):
            entry[name] = {k: Dd[k] for k in D_KEYS}
            entry[name]["q_profile"] = profile_on(yg, Dd["y"], Dd["q"], Dd["c"])
        entry["project"] = {k: Pj[k] for k in Pj if k != "qbar"}
        entry["project"]["qbar_profile"] = Pj["qbar"]
        entry["unilateral_vs_decomposition_relative"] = {
            "delta_vs_delta_28": rel(U["delta"], D["delta_28"]),
            "delta_vs_delta_28_plus_omega1": rel(U["delta"], D["delta_tire"]),
            "c": rel(U["c"], D["c"]), "peak": rel(U["peak"], D["peak"]),
            "q_centre": rel(U["q_centre"], D["q_centre"])}
        entry["project_vs_decomposition_relative"] = {
            "theta0": rel(Pj["theta0"], D["theta0"]), "c": rel(Pj["c"], D["c"]),
            "delta_vs_delta_28": rel(Pj["delta"], D["delta_28"]),
            "Km_omega1": rel(Pj["q_end_Km_omega1"], D["q_end"]),
            "q_centre_width_avg": rel(Pj["q_centre_width_avg"], D["q_centre"]),
            "peak": rel(Pj["peak"], D["peak"])}
        loads[f"{W:.0f}"] = entry
    res["loads"] = loads
    res["runtime_s"] = time.time() - t0
    OUT.write_text(json.dumps(sig(res), indent=1) + "\n")

    # ---- table
    print(f"\n{'W':>5} {'model':<24}{'delta':>8}{'c':>7}{'peak':>7}{'at y':>6}{'q_end':>7}"
          f"{'half':>6}{'q(0)':>7}{'W chk':>8}")
    print(f"{'N':>5} {'':<24}{'mm':>8}{'mm':>7}{'kPa':>7}{'mm':>6}{'kPa':>7}{'mm':>6}{'kPa':>7}"
          f"{'N':>8}")

    def row(W, lab, delta, c, peak, ypk, qend, half, q0, wchk, tail=""):
        ypk = f"{ypk * 1e3:6.1f}" if isinstance(ypk, float) else f"{ypk:>6}"
        half = f"{half * 1e3:6.2f}" if isinstance(half, float) else f"{half:>6}"
        print(f"{W:>5} {lab:<24}{delta * 1e3:8.3f}{c * 1e3:7.2f}{peak / 1e3:7.1f}{ypk}"
              f"{qend / 1e3:7.1f}{half}{q0 / 1e3:7.1f}{wchk:8.1f}{tail}")

    for W in LOADS:
        e = loads[f"{W:.0f}"]
        U, Ur, D, Dn, Pj = (e["unilateral"], e["unilateral_radial_kinematics"], e["decomposition"],
                            e["decomposition_Ny_over_a"], e["project"])
        row(f"{W:.0f}", "unilateral ring", U["delta"], U["c"], U["peak"], U["y_peak"], 0.0,
            U["half_rise"], U["q_centre"], U["W_arc"], f"  hub {U['W_hub']:.1f}")
        row("", " (radial kinematics)", Ur["delta"], Ur["c"], Ur["peak"], Ur["y_peak"], 0.0,
            Ur["half_rise"], Ur["q_centre"], Ur["W_arc"], f"  hub {Ur['W_hub']:.1f}")
        for lab, Dd in (("decomposition (p)", D), ("decomposition (N_y/a)", Dn)):
            row("", lab, Dd["delta_28"], Dd["c"], Dd["peak"], "end", Dd["q_end"], "-",
                Dd["q_centre"], Dd["W_56"], f"  delta_28+omega1 {Dd['delta_tire'] * 1e3:.3f} mm")
        row("", "project tc.solve", Pj["delta"], Pj["c"], Pj["peak"], "edge",
            Pj["q_end_Km_omega1"], "-", Pj["q_centre_width_avg"], Pj["W_check"],
            "  q(0) width average")
    print("delta: a + H - h0 (ring), delta_28 (decomposition), s.deflection (project); "
          "q_end of the project = K_m omega1")
    print(f"\nwrote {OUT.relative_to(ROOT)}  ({time.time() - t0:.1f} s)")


if __name__ == "__main__":
    main()
