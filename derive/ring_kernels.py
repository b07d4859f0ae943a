"""Per-node kernels of the finite-difference ring (eqs 1-24), with their linearisation.

Build time only.  Each kernel is one stencil row (or the rows at the contact end) of the
free belt, written with the expressions of ``derive/ring.py`` and differentiated here by
SymPy, so it carries its own Jacobian block (like SymForce's per-factor residuals).  The
generator prints every kernel twice from the same CSE'd expressions:

* into ``generated/ring_kernels.py`` (plain functions, evaluated by CasADi in process), and
* into ``generated/tirecasadi_ring_kernels.c`` in ``long double`` (the compiled ring: the
  7-point stencil (9) is ill-conditioned, cond ~ n^6, and extended precision moves its
  round-off floor far below the discretisation error that Richardson extrapolation leaves).

The hand-written C loop (tirecasadi/csrc/tc_ring.c) and the in-process assembly
(tirecasadi/inprocess.py) call these kernels node by node; nothing is unrolled.

Units: nodal values are physical (v, u in m, phi in rad); every row is divided by the belt
radius a (the scaling of the coupled system).  The coefficient vector ``c`` of every kernel
is ``RING_COEF`` (computed once per (tire, theta0, speed, n) by the ``ring_coef`` kernel).
The out-of-plane forcing enters only through (20)-(22): phi = -alpha and the two
tan(alpha) terms.  They are written with two forcing symbols ``f_alpha`` (for alpha) and
``f_tan`` (for tan(alpha)): the (u, phi) problem is linear given v, so its solution is
exactly f_alpha X_alpha + f_tan X_tan (docs/model.md, "The seam").
"""
from __future__ import annotations

import sympy as sp

from . import ring as R
from .layout import END_CONDITIONS
from .ring import Gen


class Kernel(Gen):
    """A Gen whose functions take (s, c): s = its stencil values (args), c = RING_COEF."""

    def __init__(self, *a, coef=None, n_rows=None, **k):
        super().__init__(*a, **k)
        self.coef = list(RING_COEF if coef is None else coef)
        self.n_rows = len(self.outs) if n_rows is None else n_rows   # leading outputs: the values
        # outputs = values (n_rows), Jacobian (n_rows x n_wrt, row-major), d/dtheta0 (n_rows)
        self.n_wrt = (len(self.outs) - 2 * self.n_rows) // self.n_rows if n_rows is not None else 0

n_nodes = sp.Symbol("n_nodes", positive=True)
f_alpha, f_tan = sp.symbols("f_alpha f_tan", real=True)
alpha2_0, c_r = sp.symbols("alpha2_0 c_r", real=True)
int_u = sp.Symbol("int_u", real=True)
N_y = R.N_y

# The coefficient vector every node kernel receives (the order is the C array's).
RING_COEF = (R.a, R.b, R.theta0, n_nodes, R.h, R.V, R.alpha1, alpha2_0, R.alpha3, c_r,
             R.delta1, R.delta2, R.delta3, R.delta4, R.K_r0, R.kappa_r, R.xi_s,
             R.D_x, R.D_z, R.Gamma, R.I, R.K_s, R.Gamma_e)
H = (sp.pi - R.theta0) / n_nodes     # grid spacing h of the free belt [theta0, pi]


def _h(e):
    """Kept in the spacing symbol h (a coefficient); d/dtheta0 below adds dh/dtheta0 = -1/n."""
    return e


def d_theta0(e):
    """Total d/dtheta0 at fixed nodal values: the explicit theta0 and the moving grid h(theta0)."""
    return sp.diff(e, R.theta0) - sp.diff(e, R.h) / n_nodes


def _forcing(e):
    """alpha -> f_alpha, tan(alpha) -> f_tan in the end conditions (20)-(22)."""
    e = e.subs(sp.tan(R.alpha), f_tan).subs(R.alpha, f_alpha)
    assert R.alpha not in e.free_symbols
    return e


def _spring(xi_value):
    Ksec, f, ftan = R.sidewall_radial()
    return tuple(q.subs(R.xi, xi_value) for q in (Ksec, f, ftan))


def tire_symbols(names):
    """The tire parameters as the symbols of derive/ring.py (the belt thickness h is not the
    grid spacing h there: it becomes h_belt; parameters the ring does not use get fresh ones)."""
    return [sp.Symbol("h_belt", positive=True) if n == "h" else getattr(R, n, None)
            if isinstance(getattr(R, n, None), sp.Symbol) else sp.Symbol(n, real=True) for n in names]


def ring_coef(formulation, tire_args):
    """RING_COEF from the tire parameters, theta0, speed and n (eqs 3, 5, 37)."""
    Nx, Ny = R.prestress()
    al = R.alphas_derived() if formulation == "consistent" else R.alphas_printed()
    # consistent: (5) derived, in the twist stiffness Gamma_e (torsion, Wagner term, rotary
    # transport); paper: (5) as printed (with N_y b), Gamma_e unused
    d = R.deltas_derived() + (R.deltas()[3],) if formulation == "consistent" else R.deltas()
    values = {R.h: H, R.alpha1: al[0], alpha2_0: al[1], R.alpha3: al[2], c_r: al[3],
              R.delta1: d[0], R.delta2: d[1], R.delta3: d[2], R.delta4: d[3], R.Gamma_e: R.twist_stiffness()}
    out = [values.get(s, s) for s in RING_COEF]
    out = [sp.sympify(e).subs(R.Gamma_e, R.twist_stiffness()).subs(R.N_y, Ny) for e in out]
    args = list(tire_args) + [R.theta0, R.V, n_nodes]
    return Kernel(f"ring_coef_{formulation}", f"RING_COEF from the tire, theta0, speed and n "
               f"({formulation}; eqs 3, 5, 37).", args, out, [str(s) for s in RING_COEF], coef=[])


def _jac(rows, wrt):
    return [sp.diff(r, w) for r in rows for w in wrt]


def inplane_interior(formulation):
    """Eqs (1), (9), (10) at node k: the row over v_(k-3..k+3), its gradient and d/dtheta0."""
    v = [R.v_[k] for k in range(-3, 4)]
    if formulation == "consistent":
        wp, wm = R.staggered_w()
        row = R.inplane_row().subs({R.alpha2: alpha2_0}) + R.spring_row(c_r, _spring(wp)[1], _spring(wm)[1])
    else:
        xi_k = R.fd(1, 1, R.v_)
        row = R.inplane_row().subs({R.alpha2: alpha2_0 + c_r * _spring(xi_k)[0]})
    row = _h(row / R.a)
    outs = [row] + _jac([row], v) + [d_theta0(row)]
    return Kernel(f"ring_ip_row_{formulation}", "Eqs (1), (9), (10): in-plane row at a node "
               "(divided by a), d/dv_(k-3..k+3), d/dtheta0.", v, outs,
               ["r"] + [f"dr_dv{j}" for j in range(7)] + ["dr_dtheta0"], n_rows=1)


def inplane_end(formulation):
    """Eqs (12)-(14) at the contact end over v_(-2..2) and the junction's (rot_end, m_end), with
    gradients in all seven (the last two: the ring's response to the contact belt's end)."""
    v = [R.v_[k] for k in range(-2, 3)]
    wrt = v + [R.rot_end, R.m_end]
    horiz = R.horizontal_exact() if formulation == "consistent" else R.horizontal_printed()
    rows = [_h(r / R.a) for r in R.bc_inplane(horiz)]
    outs = rows + _jac(rows, wrt) + [d_theta0(r) for r in rows]
    return Kernel(f"ring_ip_end_{formulation}", "Eqs (12)-(14) at the contact end (divided by a): "
               "rows, d/d(v_(-2..2), rot_end, m_end) (row-major 3 x 7), d/dtheta0.", wrt, outs,
               [f"r{i}" for i in (12, 13, 14)] + [f"J{i}{j}" for i in range(3) for j in range(7)]
               + [f"dr{i}_dtheta0" for i in range(3)], n_rows=3)


def _twist_gammas(formulation):
    """(7): derived (consistent: torsion resists twist, tangent spring) or as printed (paper, secant)."""
    xi_k = R.fd(1, 1, R.v_)
    Ksec, _, Ktan = _spring(xi_k)
    return R.gammas_derived(Ktan) if formulation == "consistent" else R.gammas(Ksec)


def outofplane_interior(formulation):
    """Eqs (4), (6), (15)-(17) at node k over u_(k-2..k+2), phi_(k-1..k+1); gamma from v_(k+-1)."""
    u = [R.u_[k] for k in range(-2, 3)]
    ph = [R.phi_[k] for k in range(-1, 2)]
    vv = [R.v_[-1], R.v_[1]]
    g1, g2 = _twist_gammas(formulation)
    r4, r6 = R.outofplane_rows()
    rows = [_h(r.subs({R.gamma1: g1, R.gamma2: g2}) / R.a) for r in (r4, r6)]
    wrt = u + ph + vv
    outs = rows + _jac(rows, wrt) + [d_theta0(r) for r in rows]
    return Kernel(f"ring_oop_row_{formulation}", "Eqs (15), (16) at a node (divided by a): rows, "
               "d/d(u_(k-2..k+2), phi_(k-1..k+1), v_(k-1), v_(k+1)) (row-major 2 x 10), d/dtheta0.",
               wrt, outs, ["r15a", "r15b"] + [f"J{i}{j}" for i in range(2) for j in range(10)]
               + ["dr15a_dtheta0", "dr15b_dtheta0"], n_rows=2)


def outofplane_end(end):
    """Eqs (20), (21) and the third end condition `end` (layout END_CONDITIONS: (22) for "shear"),
    with the forcing symbols.  The same rows for both formulations (their (6) enters the interior)."""
    u = [R.u_[k] for k in range(-2, 3)]
    ph = [R.phi_[k] for k in range(-1, 2)]
    vv = [R.v_[k] for k in range(-1, 2)]
    zeta = R.zeta_expr()
    r20, r21 = R.bc_outofplane_common()
    r21 = r21.subs(R.zeta, zeta)
    third = R.bc_shear_printed(int_u) if end == "shear" else R.THIRD_END_CONDITIONS[end]()
    rows = [_h(_forcing(r) / R.a) for r in (r20, r21, third)]
    wrt = u + ph + vv + [int_u]
    outs = rows + _jac(rows, wrt) + [d_theta0(r) for r in rows]
    return Kernel(f"ring_oop_end_{end}", f"Eqs (20), (21) and the third end condition '{end}' "
               "at the contact end (divided by a), forcing f_alpha, f_tan: "
               "rows, d/d(u_(-2..2), phi_(-1..1), v_(-1..1), int_u) (row-major 3 x 12), d/dtheta0.",
               wrt + [f_alpha, f_tan], outs, ["r20", "r21", "r22"]
               + [f"J{i}{j}" for i in range(3) for j in range(12)] + [f"dr{i}_dtheta0" for i in (20, 21, 22)],
                  n_rows=3)


def ring_end(formulation):
    """(zeta, F, T, M) at the contact end, eqs (23), (24), (28) and F, with gradients."""
    v = [R.v_[k] for k in range(-2, 3)]
    u = [R.u_[-1], R.u_[1]]
    ph = [R.phi_[k] for k in range(-1, 2)]
    g1, g2 = _twist_gammas(formulation)
    T = R.torque(R.Gamma_e if formulation == "consistent" else R.Gamma)
    F, M = R.shear_force(), R.moment().subs({R.gamma1: g1, R.gamma2: g2})
    outs0 = [_h(e) for e in (R.zeta_expr(), F, T, M)]
    wrt = v + u + ph
    outs = outs0 + _jac(outs0, wrt) + [d_theta0(e) for e in outs0]
    return Kernel(f"ring_end_{formulation}", "Eqs (23), (24), (28) and F at the contact end: "
               "(zeta [m], F [N], T [N m], M [N m]), d/d(v_(-2..2), u_-1, u_1, phi_(-1..1)) "
               "(row-major 4 x 10), d/dtheta0.", wrt, outs,
               ["zeta", "F", "T", "M"] + [f"J{i}{j}" for i in range(4) for j in range(10)]
               + [f"d{q}_dtheta0" for q in ("zeta", "F", "T", "M")], n_rows=4)


def kernels(tire_names):
    """Every ring kernel of both formulations (order = the generated files')."""
    tire_args = tire_symbols(tire_names)
    out = []
    for form in ("consistent", "paper"):
        out += [ring_coef(form, tire_args), inplane_interior(form), inplane_end(form),
                outofplane_interior(form), ring_end(form)]
    return out + [outofplane_end(end) for end in END_CONDITIONS] + [tire_prestress(tire_args)]


def tire_prestress(tire_args):
    """Eqs (36), (37) from the tire vector: N_x, N_y (tc_check_tire's rule N_y > 0)."""
    return Kernel("tire_prestress", "Eqs (36), (37): the inflation membrane forces N_x, N_y [N/m] "
                  "from the tire vector.", list(tire_args), list(R.prestress()), ["N_x", "N_y"], coef=[])
