"""The coupled solve from the load: tc.solve(tire, load, camber, speed) (paper eqs 1-73)."""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from . import contact, ring
from .errors import InputError, SolveError
from .ring import RingSolution
from .tire import Tire

BACKENDS = ("compiled", "casadi", "reference")


def _cx():
    from .generated import contact_expr
    return contact_expr


@dataclass(frozen=True)
class Patch:
    """Trapezoidal contact patch (eqs 27, 32, 53); side 1 at x = -b/2."""

    ybar1: float   # half length on side 1 (x = -b/2) [m]
    ybar2: float   # half length on side 2 (x = +b/2) [m]
    width: float   # b [m]
    beta: float    # taper angle (27) [rad]
    c: float       # mean half length a theta0 [m]

    @property
    def area(self) -> float:
        """2 b c [m^2]."""
        return 2 * self.width * self.c

    def ybar(self, x):
        """Eq (32): half length at x [m]."""
        return self.c - np.asarray(x, float) * math.tan(self.beta)

    def contains(self, x, y):
        x, y = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float))
        return (np.abs(x) <= self.width / 2) & (np.abs(y) <= self.ybar(x))


@dataclass(frozen=True)
class Lifted:
    """Where the model's q(x, y) < 0 (floating-up; pressure reported as 0 there)."""

    area: float          # [m^2]
    fraction: float      # of the patch area
    x: np.ndarray        # sample grid (x, y) over the patch [m]
    y: np.ndarray
    mask: np.ndarray     # True where q < 0

    def __bool__(self) -> bool:
        return self.area > 0


@dataclass(frozen=True)
class Solution:
    """Converged coupled solution at one operating point (SI units)."""

    load: float
    camber: float
    speed: float
    formulation: str
    backend: str
    converged: bool
    residual_norm: float
    iterations: int
    theta0: float
    omega1: float            # uniform tread compression (45) [m]
    omega2: float            # rotation about y (45) [rad]
    coefficients: np.ndarray  # a0..a5 of f(x) (63), SI: a_k in m^(-3-k)
    deflection: float        # delta (28) of the longer (front) side [m]
    camber_thrust: float     # Q_x (35) [N]
    patch: Patch
    ring: RingSolution
    tire: Tire = field(repr=False)
    z: np.ndarray = field(repr=False)
    q_model: object = field(default=None, repr=False, compare=False)  # reference backend's own q(x, y)

    def _wbar(self, x, y):
        """Eq (61) and its y-derivative at (x, y) (no patch mask)."""
        return _cx().wbar_value(*self.coefficients, self.patch.c, math.tan(self.patch.beta), x, y)

    def wbar(self, x, y):
        """Eq (61): additional deflection w_bar(x, y) [m] (0 outside the patch)."""
        x, y = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float))
        return np.where(self.patch.contains(x, y), self._wbar(x, y)[0], 0.0)

    def pressure(self, x, y, clip: bool = True):
        """Eq (48): contact pressure q(x, y) [Pa]; 0 outside the patch and (clip) where q < 0."""
        x, y = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float))
        t = self.tire
        if self.q_model is not None:
            q = self.q_model(x, y)
        else:
            w, wy = self._wbar(x, y)
            q = t.K_m * (self.omega1 + self.omega2 * x - w) + t.C_m * self.speed * wy
        q = np.where(self.patch.contains(x, y), q, 0.0)
        return np.maximum(q, 0.0) if clip else q

    def membrane_force_y(self, x, y):
        """Eqs (39)-(42): N_y = N_y_bar + N_B x over the contact belt [N/m] (nan outside the patch)."""
        x, y = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float))
        t = self.tire
        N_B = _cx().membrane_bending(t.h, t.E_m, t.alpha0, self.camber, t.a)[0]
        return np.where(self.patch.contains(x, y), t.N_y + N_B * x, np.nan)

    @cached_property
    def lifted(self) -> Lifted:
        """Floating-up region: q < 0 on a 201 x 201 grid in (x, s), y = ybar(x) s."""
        n = 201
        xs = np.linspace(-self.patch.width / 2, self.patch.width / 2, n)
        ss = np.linspace(-1, 1, n)
        X, S = np.meshgrid(xs, ss, indexing="ij")
        Y = self.patch.ybar(X) * S
        mask = self.pressure(X, Y, clip=False) < 0
        # trapezoidal rule for the area of {q < 0}: dA = ybar(x) ds dx
        wx = np.full(n, xs[1] - xs[0]); wx[[0, -1]] /= 2
        ws = np.full(n, ss[1] - ss[0]); ws[[0, -1]] /= 2
        dA = wx[:, None] * ws[None, :] * self.patch.ybar(X)
        area = float(np.sum(dA * mask))
        return Lifted(area=area, fraction=area / self.patch.area, x=X, y=Y, mask=mask)

    @property
    def peak_pressure(self) -> float:
        """Largest q over the patch sample grid [Pa]."""
        lf = self.lifted
        return float(np.max(self.pressure(lf.x, lf.y)))


# ------------------------------------------------------------------ inputs
def check_inputs(tire, load, camber, speed, formulation, backend, nodes):
    """Validate a solve's arguments (InputError naming the argument); returns the node count."""
    ring.check_tire(tire)
    ring.check_real("load", load)
    if load <= 0:
        raise InputError("load", f"must be > 0 N, got {load!r}")
    ring.check_formulation(formulation)
    if backend not in BACKENDS:
        raise InputError("backend", f"must be one of {BACKENDS}, got {backend!r}")
    n = ring.check_nodes(nodes, backend)
    ring.check_camber_speed(camber, speed, tire, formulation)
    return n


# ------------------------------------------------------------------ Newton
def _initial_guess(tire, load, n):
    """Cheap start: theta0 from the default tire's load-theta0 trend, uniform compression."""
    th = float(np.clip(0.19 * (load / 4000.0) ** 0.9, 0.03, 0.45))
    z = np.zeros(contact.n_unknowns(n))
    nr = ring.n_unknowns(n)
    z[nr + 6] = load / (tire.K_m * 2 * tire.b * tire.a * th) / tire.a
    z[nr + 8] = th
    return z


def _newton_casadi(formulation, n, P, z0, tol, max_iter):
    """The same iteration as csrc/tirecasadi.c, evaluating the Functions in process."""
    step = contact.casadi_functions(n, formulation)["step"]
    z = np.array(z0, float)
    k = 0
    while True:
        zn, rn = step(z, P)
        rn = float(rn)
        if not math.isfinite(rn):
            return 1, z, rn, k
        if rn <= tol:
            return 0, z, rn, k
        if k >= max_iter:
            return 1, z, rn, k
        zn = np.asarray(zn, float).ravel()
        if not np.all(np.isfinite(zn)):
            return 1, z, rn, k
        z = zn
        k += 1


def _run(backend, formulation, n, P, z0):
    """(status, z, residual norm, iterations, report at z: contact.REPORT_NAMES)."""
    if backend == "compiled":
        from .compiled import coupled_solve
        status, z, rn, it, report = coupled_solve(formulation, P, z0, contact.RESIDUAL_TOL, contact.MAX_ITER)
        if status == 2:
            raise InputError("load", "the compiled solver rejected the input (non-finite or non-positive)")
        return status, z, rn, it, report
    status, z, rn, it = _newton_casadi(formulation, n, P, z0, contact.RESIDUAL_TOL, contact.MAX_ITER)
    report = np.asarray(contact.casadi_functions(n, formulation)["report"](z, P), float).ravel()
    return status, z, rn, it, report


def min_load_both_shoulders(tire, camber, speed=0.0, formulation="consistent"):
    """Load at which ybar2 = 0 (side 2 just touches): theta0^2 = b tan|alpha| / (2a), eq (53)."""
    if camber == 0:
        return 0.0
    th = math.sqrt(tire.b * math.tan(abs(camber)) / (2 * tire.a))
    return load_from_theta0(tire, th, abs(camber), speed, formulation)


def load_from_theta0(tire, theta0, camber=0.0, speed=0.0, formulation="consistent"):
    """Eq (57)/(59): the upward load W carried at a contact half angle theta0 [N]."""
    cx = _cx()
    r = ring.solve_ring(tire, theta0, camber, speed, formulation=formulation)
    _, c, y1, y2, _ = cx.patch_geometry(tire.a, tire.b, theta0, camber)
    law = (tire.a, tire.K_r0, tire.kappa_r, tire.xi_s)
    base = 2 * tire.p * tire.b * c + 2 * r.shear
    if formulation == "consistent":
        side = sum(0.5 * math.cos(camber) * cx.sidewall_integrals(y, r.zeta, *law)[0] for y in (y1, max(y2, 0.0)))
    else:
        side = sum(cx.sidewall_paper59(y, r.zeta, *law)[0] for y in (y1, max(y2, 0.0)))
    return float(base + side)


def solve(tire: Tire, load: float, camber: float = 0.0, speed: float = 0.0, *,
          backend: str = "compiled", formulation: str = "consistent", nodes: int | None = None,
          z0=None) -> Solution:
    """Contact pressure of the tire at load W [N], camber [rad], speed [m/s] (eqs 1-73).

    Newton on the coupled ring + contact-belt system; raises SolveError (never an
    unconverged result), InputError naming a bad argument.
    """
    n = check_inputs(tire, load, camber, speed, formulation, backend, nodes)
    load, camber, speed = float(load), float(camber), float(speed)
    if backend == "reference":
        return _solve_reference(tire, load, camber, speed, formulation, n)
    P = np.array(tire.vector() + [load, camber, speed])
    z = _initial_guess(tire, load, n) if z0 is None else np.asarray(z0, float)
    if z.shape != (contact.n_unknowns(n),):
        raise InputError("z0", f"must have {contact.n_unknowns(n)} entries for nodes={n}")
    status, z, rn, it, report = _run(backend, formulation, n, P, z)
    total = it
    if status != 0:
        # fallbacks: continuation in camber from the symmetric solution; then in load,
        # from half the load (kept above the load at which both shoulders touch)
        paths = [[(load, camber * f) for f in (0.0, 0.25, 0.5, 0.75, 1.0)]]
        w_lo = max(0.5 * load, 1.2 * min_load_both_shoulders(tire, camber, speed, formulation))
        if w_lo < load:
            paths.append([(w_lo + f * (load - w_lo), camber) for f in (0.0, 0.25, 0.5, 0.75, 1.0)])
        for path in paths:
            zc = _initial_guess(tire, path[0][0], n)
            for W_k, al_k in path:
                Pk = np.array(tire.vector() + [W_k, al_k, speed])
                status, zc, rn, it, report = _run(backend, formulation, n, Pk, zc)
                total += it
                if status != 0:
                    break
            if status == 0:
                z = zc
                break
    if status != 0:
        raise SolveError("coupled Newton solve", rn, contact.RESIDUAL_TOL,
                         {"load": load, "camber": camber, "speed": speed, "iterations": total})
    return _package(tire, load, camber, speed, formulation, backend, n, z, rn, total, report)


def _package(tire, load, camber, speed, formulation, backend, n, z, rn, iterations, report):
    """Solution from z and its report (contact.report_rows, the one definition of the outputs)."""
    r = dict(zip(contact.REPORT_NAMES, (float(v) for v in report)))
    y1, y2, theta0 = r["ybar1"], r["ybar2"], r["theta0"]
    if y2 <= 0 or y1 <= 0:
        wmin = min_load_both_shoulders(tire, camber, speed, formulation)
        raise InputError("load", f"{load:.6g} N is too small for both shoulders to touch the road at camber "
                         f"{math.degrees(camber):.3g} deg (the patch's short side has zero length); "
                         f"the model needs a load above about {wmin:.0f} N here (paper, Fig 8 remark)")
    if not (0 < theta0 <= ring.THETA0_MAX):
        raise SolveError(f"coupled solve gave theta0 = {theta0:.4g} outside (0, {ring.THETA0_MAX}]", rn,
                         contact.RESIDUAL_TOL, {"load": load, "camber": camber, "speed": speed})
    nr = ring.n_unknowns(n)
    rs = ring.solution_from_x(tire, z[:nr], theta0, camber, speed, n, formulation, backend, rn,
                              [r["zeta"], r["shear"], r["torque"], r["moment"]])
    patch = Patch(ybar1=y1, ybar2=y2, width=tire.b, beta=r["beta"], c=tire.a * theta0)
    return Solution(load=load, camber=camber, speed=speed, formulation=formulation, backend=backend,
                    converged=True, residual_norm=float(rn), iterations=int(iterations),
                    theta0=theta0, omega1=r["omega1"], omega2=r["omega2"],
                    coefficients=np.array([r[f"a{k}"] for k in range(6)]), deflection=r["deflection"],
                    camber_thrust=r["camber_thrust"], patch=patch, ring=rs, tire=tire, z=np.asarray(z, float))


def _solve_reference(tire, load, camber, speed, formulation, n):
    if formulation != "consistent":
        raise InputError("formulation", "the reference backend implements formulation='consistent' only")
    from . import reference
    r = reference.solve_reference(tire, load, camber, speed, nodes=n)
    rg = reference.solve_ring_reference(tire, r["theta0"], camber, speed, nodes=n)
    rs = RingSolution(theta=rg["theta"], v=rg["v"], w=rg["w"], u=rg["u"], phi=rg["phi"], zeta=rg["zeta"],
                      shear=rg["shear"], torque=rg["torque"], moment=rg["moment"],
                      residual_norm=rg["residual_norm"], converged=True, theta0=r["theta0"],
                      camber=camber, speed=speed, nodes=n, formulation=formulation, backend="reference",
                      x=np.array([]))
    patch = Patch(ybar1=float(r["ybar1"]), ybar2=float(r["ybar2"]), width=tire.b, beta=float(r["beta"]),
                  c=float(r["c"]))
    return Solution(load=load, camber=camber, speed=speed, formulation=formulation, backend="reference",
                    converged=True, residual_norm=float(r["residual_norm"]),
                    iterations=int(r.get("iterations", -1)),
                    theta0=float(r["theta0"]), omega1=float(r["omega1"]), omega2=float(r["omega2"]),
                    coefficients=np.asarray(r["coefficients"], float), deflection=float(r["deflection"]),
                    camber_thrust=float(r["camber_thrust"]), patch=patch, ring=rs, tire=tire, z=np.array([]),
                    q_model=r["pressure"])


# ------------------------------------------------------------------ batched
@dataclass(frozen=True)
class Batch:
    """Results of tc.solve_many, arrays of the broadcast shape (NaN where not converged)."""

    load: np.ndarray
    camber: np.ndarray
    speed: np.ndarray
    theta0: np.ndarray
    omega1: np.ndarray
    omega2: np.ndarray
    coefficients: np.ndarray   # shape + (6,)
    deflection: np.ndarray
    camber_thrust: np.ndarray
    ybar1: np.ndarray
    ybar2: np.ndarray
    converged: np.ndarray      # bool
    residual_norm: np.ndarray
    iterations: np.ndarray
    reason: np.ndarray         # "" where converged, else why not
    z: np.ndarray = field(repr=False)   # shape + (n_unknowns,): warm starts / pressure


def solve_many(tire: Tire, load, camber=0.0, speed=0.0, *, formulation: str = "consistent",
               threads: int = 2, block: int = 16) -> Batch:
    """Batched compiled solves over broadcast arrays of load, camber, speed (C, both cores).

    Points are solved in the flattened (C) order in blocks of ``block``: each block starts
    from the default guess and warm-starts along the sweep, so the results do not depend
    on ``threads`` (bit for bit).  A point that does not converge, or whose short side has
    no contact (load too small), is marked (converged False, reason) and its values NaN.
    """
    ring.check_tire(tire)
    ring.check_formulation(formulation)
    for name, val in (("threads", threads), ("block", block)):
        if isinstance(val, bool) or not isinstance(val, (int, np.integer)) or val < 1:
            raise InputError(name, f"must be an integer >= 1, got {val!r}")
    try:
        W, al, V = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (load, camber, speed)))
    except ValueError as e:
        raise InputError("load", f"load, camber and speed do not broadcast together: {e}") from None
    except TypeError as e:
        raise InputError("load", f"load, camber and speed must be numbers or arrays of numbers: {e}") from None
    shape = W.shape
    W, al, V = W.ravel(), al.ravel(), V.ravel()
    for name, arr in (("load", W), ("camber", al), ("speed", V)):
        if not np.all(np.isfinite(arr)):
            raise InputError(name, f"must be finite (index {int(np.argmin(np.isfinite(arr)))})")
    if np.any(W <= 0):
        raise InputError("load", f"must be > 0 N (got {W[W <= 0][0]!r})")
    if np.any(np.abs(al) > ring.CAMBER_MAX):
        raise InputError("camber", f"|camber| must be <= {ring.CAMBER_MAX:.6g} rad (6 deg)")
    if np.any(V < 0):
        raise InputError("speed", "must be >= 0 m/s")
    vc = ring.critical_speed(tire, formulation)
    if np.any(V >= vc):
        from .errors import SpeedError
        raise SpeedError(float(V[V >= vc][0]), vc)
    from .compiled import solve_many as c_solve_many
    P = np.column_stack([np.tile(tire.vector(), (W.size, 1)), W, al, V])
    _, z, rep, rn, it, st = c_solve_many(formulation, P, contact.RESIDUAL_TOL, contact.MAX_ITER,
                                         int(block), int(threads))
    col = {k: rep[:, i] for i, k in enumerate(contact.REPORT_NAMES)}
    ok = (st == 0) & (rn <= contact.RESIDUAL_TOL)
    reason = np.where(ok, "", np.where(st == 2, "bad input", "Newton did not converge")).astype(object)
    shoulder = ok & ((col["ybar1"] <= 0) | (col["ybar2"] <= 0))
    reason[shoulder] = "load too small for both shoulders to touch"
    badth = ok & ~((col["theta0"] > 0) & (col["theta0"] <= ring.THETA0_MAX))
    reason[badth] = "theta0 outside its range"
    ok = ok & ~shoulder & ~badth

    def out(a):
        a = np.where(ok, a, np.nan)
        return a.reshape(shape)

    coeffs = np.where(ok[:, None], rep[:, 3:9], np.nan).reshape(shape + (6,))
    return Batch(load=W.reshape(shape), camber=al.reshape(shape), speed=V.reshape(shape),
                 theta0=out(col["theta0"]), omega1=out(col["omega1"]), omega2=out(col["omega2"]),
                 coefficients=coeffs, deflection=out(col["deflection"]),
                 camber_thrust=out(col["camber_thrust"]), ybar1=out(col["ybar1"]), ybar2=out(col["ybar2"]),
                 converged=ok.reshape(shape), residual_norm=rn.reshape(shape),
                 iterations=it.reshape(shape).astype(int), reason=reason.reshape(shape),
                 z=z.reshape(shape + (z.shape[1],)))
