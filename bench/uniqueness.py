"""Where is the solution unique?  Multi-start study of the ring and the coupled solve towards V_c.

    .venv/bin/python bench/uniqueness.py          (under a minute; prints tables, writes nothing)

The free belt's in-plane equation has a standing-wave onset at V_c (tc.critical_speed);
the package limits speed to V_max = 0.8 V_c.  This script goes beyond V_max through the
low-level compiled entry points and measures, at V/V_c up to 0.9998:

1. the ring alone (compiled.ring_solve) at theta0 = 0.05, 0.15, 0.3 and 0.5 (the model's
   THETA0_MAX): the number of distinct converged answers over a set of Newton starts
   (cold, speed sweeps up and down, other theta0, scaled cold solutions), the speed at which
   each non-physical branch found folds (followed downward by continuation), and a
   conditioning measure of the in-plane Newton Jacobian (below);
2. the coupled problem (compiled.solve_full) at W = 4000 N, camber 0.0349 rad: cold, warm
   from the lower speed (sweep up), warm from the higher speed (sweep down from 1.001 V_c),
   seeded random starts; the monotonicity of the load W(theta0) along the physical ring
   branch (with one ring branch and W increasing in theta0 the coupled root is unique);
   the speed at which the alternative in-range coupled answers fold;
3. the same at 480 intervals at a few speeds (resolution check), and a conclusion.

Conditioning measure (ring).  The in-plane Jacobian at a converged v is J = A + V^2 B with
A, B independent of V at fixed v (the ring coefficients are affine in V^2; the script
checks it).  The generalized eigenvalue s* = V*^2 > V^2 of det(A + s B) = 0 is the speed
V* at which this Jacobian (tangent frozen at the solution) becomes singular; the gap of its
critical mode shrinks as V*^2 - V^2, so kappa = V*^2 / (V*^2 - V^2) is the growth of the
inverse on that mode relative to standstill (1 at V = 0, infinite at a fold).  The
Jacobian is the package's in-process CasADi in-plane Function, differentiated by CasADi,
in double; the raw condition number (~2e9 at 240 intervals) is set by the 7-point stencil
(grows as n^6) and hardly moves with V, so it is not used.
A bound: the foundation's tangent stiffness never falls below g_min K_r0,
g_min = 1 - kappa_r max_t (tanh t + t sech^2 t) = 1 - 1.19968 kappa_r; V_c and the singular
speed of the linear ring with K_r = g_min K_r0 everywhere are printed as "soft" values
(a second solution differs from the first by a solution of a linear ring with a secant
foundation stiffness in [g_min, 1.6] K_r0; below the soft value such a ring is regular if
the in-plane operator's energy is monotone in K_r, which is assumed, not proven here).
"""
from __future__ import annotations

import math
import time

import numpy as np

import tirecasadi as tc
from tirecasadi import compiled, inprocess, layout
from tirecasadi.generated import ring_kernels as RK

T0 = time.time()
TIRE = tc.load_tire()
TV = np.array(TIRE.vector(), float)
VC = compiled.critical_speed(0, TV)
VMAX = tc.speed_max(TIRE)
CAMBER, LOAD = 0.0349, 4000.0
N = 240
FRACS = [0.5, 0.7, 0.8, 0.85, 0.9, 0.95, 0.98, 0.99, 0.995, 0.999, 0.9993, 0.9995, 62.97 / VC, 0.9998]
THETAS = [0.05, 0.15, 0.3, 0.5]
UNIQUE = 1e-6        # two converged answers are distinct above this relative difference
TOL_FULL = 5e-9      # solve.RESIDUAL_TOL_FULL
RNG_SEED, N_RANDOM = 12345, 100   # random starts z_cold (1 + s N(0, 1)), s = 0.3 and 1 alternately
QG = [(0,), (1,), (2, 3), (4, 5)]   # zeta | F | T_alpha, T_tan | M_alpha, M_tan (same units)


def fmt_f(f):
    return f"{f:.5f}" if abs(f * VC - 62.97) > 1e-9 else "62.97"


# ------------------------------------------------------------------ ring helpers
def ring(th, f, n, v0=None):
    """(converged, v, Q) of the ring alone at theta0 th, speed f V_c."""
    st, x, Q, _dQ, _info = compiled.ring_solve(0, TV, th, f * VC, n, CAMBER, v0=v0)
    return st == 0, x[: n + 3].copy(), Q.copy()


def qrel(Q, Qref):
    """Largest difference of Q relative to its group's size (zeta, F, T pair, M pair)."""
    return max(float(np.max(np.abs(Q[list(g)] - Qref[list(g)]))) / max(float(np.max(np.abs(Qref[list(g)]))), 1e-300)
               for g in QG)


def coef(th, V, n, soft=None):
    c = np.array(RK.ring_coef_consistent(np.concatenate([TV, [th, V, n]])), float)
    if soft is not None:   # linear foundation at soft K_r0
        c[RK.RING_COEF.index("K_r0")] *= soft
        c[RK.RING_COEF.index("kappa_r")] = 0.0
    return c


_JAC = {}


def jac(v, c, n):
    if n not in _JAC:
        _JAC[n] = inprocess.ring_functions(n, "consistent")["inplane"].jacobian()
    return np.array(_JAC[n](v, c, np.zeros(n + 3))[0], float)


def singular_speed(th, f, v, n, soft=None, dV=1.0):
    """V*: the lowest speed above V at which A + V*^2 B (tangent frozen at v) is singular."""
    V = f * VC
    J0, J1 = jac(v, coef(th, V, n, soft), n), jac(v, coef(th, V + dV, n, soft), n)
    B = (J1 - J0) / ((V + dV) ** 2 - V ** 2)
    ev = np.linalg.eigvals(np.linalg.solve(J0, B))
    ev = ev[(np.abs(ev) > 0) & (np.abs(ev.imag) <= 1e-6 * np.abs(ev))].real
    s = V ** 2 - 1.0 / ev
    s = s[s > V ** 2]
    return math.sqrt(s.min()) if s.size else math.inf


def affine_check(th=0.15, f=0.8, n=N):
    ok, v, _ = ring(th, f, n)
    V = f * VC
    J0 = jac(v, coef(th, V, n), n)
    B1 = (jac(v, coef(th, V + 1, n), n) - J0) / ((V + 1) ** 2 - V ** 2)
    B5 = (jac(v, coef(th, V + 5, n), n) - J0) / ((V + 5) ** 2 - V ** 2)
    return float(np.max(np.abs(B5 - B1)) / np.max(np.abs(B1)))


def primary_sweep(th, fracs, n):
    """The physical branch: speed continuation from V = 0 (warm from the lower speed)."""
    grid = sorted(set([round(x, 2) for x in np.arange(0.0, min(fracs), 0.05)] + list(fracs)))
    out, v = {}, None
    for g in grid:
        ok, v, Q = ring(th, g, n, v)
        if not ok:
            raise RuntimeError(f"primary ring branch lost at theta0={th}, V/V_c={g}")
        if g in fracs:
            out[g] = (v, Q)
    return out


def down_sweep(th, fracs, n):
    """Warm from the next higher speed, starting cold at 1.001 V_c."""
    out = {}
    ok, v, _ = ring(th, 1.001, n)
    v = v if ok else None
    for g in sorted(fracs, reverse=True):
        ok, v2, Q = ring(th, g, n, v)
        out[g] = (ok, v2, Q)
        if ok:
            v = v2
    return out


def follow_down(th, f, v, n, vprim):
    """Continue a non-physical ring branch downward in speed until it folds (merges or fails)."""
    df = 1e-4
    while df > 1e-6:
        fn = f - df
        ok, v2, Q2 = ring(th, fn, n, v)
        okp, vp, Qp = ring(th, fn, n, vprim)
        if ok and okp and qrel(Q2, Qp) > 1e-4:
            f, v, vprim, df = fn, v2, vp, df * 1.5
        else:
            df /= 2
    return f


def ring_study(n, fracs, thetas, with_kappa=True):
    res = {}
    for th in thetas:
        prim, down = primary_sweep(th, fracs, n), down_sweep(th, fracs, n)
        cold = {f: ring(th, f, n) for f in fracs}
        fs = sorted(fracs)
        for i, f in enumerate(fs):
            vp, Qp = prim[f]
            vc = cold[f][1]
            starts = {"cold": None, "down": down[f][1] if down[f][0] else None}
            if i > 0:
                starts["up"] = prim[fs[i - 1]][0]
            for k, s in (("2x", 2), ("5x", 5), ("-1x", -1), ("-3x", -3), ("0.5x", 0.5)):
                starts[k] = s * vc
            for th2 in thetas:
                if th2 != th:
                    ok2, v2, _ = ring(th2, f, n)
                    if ok2:
                        starts[f"th{th2:g}"] = v2
            answers, fails = [], []
            for k, s in starts.items():
                if k == "down" and s is None:
                    fails.append(k)
                    continue
                ok, v, Q = ring(th, f, n, s)
                (answers.append((k, v, Q)) if ok else fails.append(k))
            spread = max((qrel(Q, Qp) for _, _, Q in answers), default=math.nan)
            alts = []
            for k, v, Q in answers:
                if qrel(Q, Qp) > UNIQUE and all(qrel(Q, a[2]) > UNIQUE for a in alts):
                    alts.append((k, v, Q))
            vs = singular_speed(th, f, vp, n) if with_kappa else math.nan
            kap = vs ** 2 / (vs ** 2 - (f * VC) ** 2) if with_kappa else math.nan
            res[th, f] = dict(n_start=len(starts), n_conv=len(answers), fails=fails, spread=spread, alts=alts,
                              cold_is_primary=cold[f][0] and qrel(cold[f][2], Qp) <= UNIQUE, cold_ok=cold[f][0],
                              vstar=vs, kappa=kap,
                              vprim=vp, zeta=Qp[0])
        # folds: follow every distinct non-physical branch found downward
        folds = []
        for f in fs:
            for k, v, Q in res[th, f]["alts"]:
                folds.append(follow_down(th, f, v, n, res[th, f]["vprim"]))
        res[th, "fold"] = min(folds) if folds else math.nan
    return res


# ------------------------------------------------------------------ coupled helpers
def coupled(f, z0, n):
    op = np.array([LOAD, CAMBER, f * VC])
    st, z, rn, it, Q = compiled.solve_full(0, TV, op, n, 1, None if z0 is None else np.asarray(z0, float),
                                           TOL_FULL, 30)
    if st not in (compiled.CONVERGED, compiled.OUT_OF_RANGE):
        return dict(st=st, it=it)
    _s, rep = compiled.report_q(0, TV, op, z, Q)
    r = dict(zip(layout.REPORT_NAMES, rep))
    return dict(st=st, it=it, z=z.copy(), Q=Q.copy(), th=r["theta0"], qx=r["camber_thrust"], zeta=r["zeta"],
                defl=r["deflection"])


def crel(a, b):
    return max(abs(a["th"] - b["th"]) / abs(b["th"]), abs(a["qx"] - b["qx"]) / abs(b["qx"]))


def load_of(th, f, Q):
    P = np.concatenate([TV, [1.0, CAMBER, f * VC]])
    return float(inprocess.evaluate("upward_load_consistent", th, P, Q)[0].ravel()[0])


def w_monotone(f, n):
    """min over theta0 in [0.02, 0.5] of dW/dtheta0 along the physical ring branch (theta0 continuation)."""
    ths = np.arange(0.02, 0.5001, 0.02)
    v, W = None, []
    for th in ths:
        ok, v, Q = ring(th, f, n, v)
        if not ok:
            return math.nan, math.nan
        W.append(load_of(th, f, Q))
    return float(np.min(np.diff(W) / np.diff(ths)))


def coupled_alt_fold(f, alt, n, ring_pool):
    """Follow an in-range alternative coupled answer downward in speed: on its ring branch
    (found by matching Q), Newton on W(theta0) = LOAD; stops where it folds, merges with the
    physical answer or leaves theta0 in [THETA0_MIN, THETA0_MAX]."""
    th = alt["th"]
    _ok, vp, _ = ring(th, f, n)
    va = None
    beyond = [ring(th, g, n)[1] for g in (1.0, 1.001, 1.01)]
    rng = np.random.default_rng(RNG_SEED)
    noisy = [vp + rng.normal(size=vp.size) * np.abs(vp).max() * sc for sc in (0.3, 1.0, 3.0) for _ in range(10)]
    for s in [None, 2 * vp, 5 * vp, -vp, -3 * vp, 0.5 * vp] + beyond + ring_pool + noisy:
        ok, v, Q = ring(th, f, n, s)
        if ok and qrel(Q, alt["Q"]) < 1e-5:
            va = v
            break
    if va is None:
        return math.nan, math.nan

    def on_branch(fk, th, v):
        th_start = th
        for _ in range(30):
            if not (layout.THETA0_MIN <= th <= layout.THETA0_MAX and abs(th - th_start) <= 0.02):
                return None   # left the model's range, or jumped: not a continuation of an in-range answer
            ok, v2, Q = ring(th, fk, n, v)
            ok3, _v3, Q3 = ring(th + 1e-6, fk, n, v2)
            if not (ok and ok3):
                return None
            g = load_of(th, fk, Q) - LOAD
            if abs(g) < 1e-6:
                return th, v2
            dg = (load_of(th + 1e-6, fk, Q3) - LOAD - g) / 1e-6
            th, v = th - g / dg, v2
        return None

    df, v = 1e-4, va
    while df > 1e-7:
        fn = f - df
        r = on_branch(fn, th, v)
        p = coupled(fn, None, n)
        if r is not None and "th" in p and abs(r[0] - p["th"]) > 1e-5:
            (th, v), f, df = r, fn, df * 1.5
        else:
            df /= 2
    return f, th


def coupled_study(n, fracs, n_random, follow=True):
    rng = np.random.default_rng(RNG_SEED)
    fs = sorted(fracs)
    cold = {f: coupled(f, None, n) for f in fs}
    up, zprev = {}, None
    for f in fs:                                   # sweep up: warm from the lower speed
        up[f] = coupled(f, zprev, n)
        zprev = up[f]["z"] if "z" in up[f] else zprev
    down, d = {}, coupled(1.001, None, n)
    zprev = d.get("z")
    for f in reversed(fs):                         # sweep down from 1.001 V_c
        down[f] = coupled(f, zprev, n)
        zprev = down[f]["z"] if "z" in down[f] else zprev
    rows, folds = {}, []
    for f in fs:
        c = cold[f]
        ref = c if "th" in c else up[f]
        answers = [("up", up[f]), ("down", down[f])]
        for k in range(n_random):
            sig = 0.3 if k % 2 == 0 else 1.0
            answers.append((f"rnd{k}", coupled(f, ref["z"] * (1 + sig * rng.normal(size=layout.N_Z)), n)))
        conv = [(k, a) for k, a in answers if "th" in a]
        distinct = [ref]
        for k, a in conv:
            if all(crel(a, b) > UNIQUE for b in distinct):
                distinct.append(a)
        alts_in = [a for a in distinct[1:] if a["st"] == compiled.CONVERGED]
        alts_out = [a for a in distinct[1:] if a["st"] != compiled.CONVERGED]
        h = 2e-5
        pp, pm = coupled(f + h, ref["z"], n), coupled(f - h, ref["z"], n)
        sens = (math.log(pp["qx"] / pm["qx"]) / math.log((f + h) / (f - h)) if "qx" in pp and "qx" in pm
                else math.nan)
        # re-solving from an alternative's own z: does it come back?  (solve_full restarts the ring at v = 0)
        back = [("th" in (b := coupled(f, a["z"], n))) and crel(b, a) <= UNIQUE for a in alts_in]
        rows[f] = dict(cold=c, up=up[f], down=down[f], n_rand=n_random,
                       n_rand_conv=sum(1 for k, a in conv if k.startswith("rnd")),
                       n_fail_03=sum(1 for k, a in answers if k.startswith("rnd") and int(k[3:]) % 2 == 0
                                     and "th" not in a),
                       d_up=crel(up[f], ref) if "th" in up[f] else math.nan,
                       d_down=crel(down[f], ref) if "th" in down[f] else math.nan,
                       alts_in=alts_in, alts_out=alts_out, sens=sens, wmono=w_monotone(f, n), back=back)
        if follow:
            pool = [ring(a["th"], f, n)[1] for a in alts_in]
            for a in alts_in:
                folds.append(coupled_alt_fold(f, a, n, pool))
    folds = [x for x in folds if x[0] == x[0]]
    rows["fold"], rows["fold_theta0"] = min(folds) if folds else (math.nan, math.nan)
    rows["n_alt_followed"], rows["n_alt_lost"] = len(folds), sum(len(rows[f]["alts_in"]) for f in fs) - len(folds)
    return rows


# ------------------------------------------------------------------ printing
def print_ring(res, fracs, thetas, n, title):
    print(f"\n{title}  (n = {n} intervals; per theta0: converged/starts, distinct answers, spread = largest "
          f"difference of Q to the physical branch relative to its group's size)")
    hdr = "  V/V_c  " + "".join(f"| theta0={th:<4g}  conv  #  spread   " for th in thetas)
    print(hdr)
    for f in sorted(fracs):
        s = f"  {fmt_f(f):>7}"
        for th in thetas:
            r = res[th, f]
            mark = "" if r["cold_is_primary"] else ("c" if r["cold_ok"] else "x")
            s += f"|            {r['n_conv']:2d}/{r['n_start']:<2d} {1 + len(r['alts']):d}{mark:1s} {r['spread']:8.1e}  "
        print(s)
    print("  (c: the cold start converged to a non-physical branch; x: the cold start did not converge)")
    failed = [f"theta0={th:g} V/V_c={fmt_f(f)}: {','.join(res[th, f]['fails'])}"
              for th in thetas for f in sorted(fracs) if res[th, f]["fails"]]
    print("  starts that did not converge: " + ("; ".join(failed) if failed else "none"))
    print("  fold of the non-physical branches found (lowest V/V_c at which a second ring answer exists):")
    print("    " + "   ".join(f"theta0={th:g}: {res[th, 'fold']:.6f}" if res[th, 'fold'] == res[th, 'fold']
                              else f"theta0={th:g}: none found" for th in thetas))


def print_kappa(res, fracs, thetas, n):
    print(f"\nRing conditioning (n = {n}): V*/V_c = singular speed of the frozen-tangent in-plane Jacobian at the "
          f"physical solution; kappa = V*^2/(V*^2 - V^2); zeta = contact-end displacement [mm]")
    print("  V/V_c   " + "".join(f"| th0={th:<4g} V*/V_c   kappa   zeta " for th in thetas) + "| 1/(1-(V/V_c)^2)")
    for f in sorted(fracs):
        s = f"  {fmt_f(f):>7} "
        for th in thetas:
            r = res[th, f]
            s += f"|         {r['vstar'] / VC:8.5f} {r['kappa']:7.1f} {1e3 * r['zeta']:6.3f}"
        print(s + f"| {1 / (1 - f * f):9.1f}")


def print_coupled(rows, fracs, n, title):
    print(f"\n{title}  (n = {n}, W = {LOAD:.0f} N, camber = {CAMBER} rad; d_up/d_down: relative difference of "
          f"(theta0, Q_x) to the cold answer; rand: converged/random starts (f.3: failures among the s = 0.3 half); alt: distinct further answers in range "
          f"[out of range]; S = dln Q_x/dln V; minW' = min dW/dtheta0 over [0.02, 0.5] on the physical ring branch)")
    print("  V/V_c    st it  theta0    Q_x[N]   zeta[mm] defl[mm]   d_up     d_down   rand  (f.3)  alt      S     minW'[N]")
    for f in sorted(fracs):
        r = rows[f]
        c = r["cold"]
        if "th" in c:
            s = (f"  {fmt_f(f):>7}  {c['st']:2d} {c['it']:2d}  {c['th']:.6f} {c['qx']:8.4f} {1e3 * c['zeta']:8.4f} "
                 f"{1e3 * c['defl']:8.4f}")
        else:
            s = f"  {fmt_f(f):>7}  {c['st']:2d} {c['it']:2d}  {'cold start failed':>44}"
        s += (f"  {r['d_up']:8.1e} {r['d_down']:8.1e} {r['n_rand_conv']:3d}/{r['n_rand']:<3d}({r['n_fail_03']:2d}) "
              f"{len(r['alts_in']):2d}[{len(r['alts_out']):d}] {r['sens']:7.3f} {r['wmono']:9.0f}")
        print(s)
        for a in r["alts_in"]:
            print(f"           alternative in range: theta0 {a['th']:.6f}  Q_x {a['qx']:9.3f} N  "
                  f"zeta {1e3 * a['zeta']:8.3f} mm  (rel. diff {crel(a, c if 'th' in c else r['up']):.2e})")
    if rows["fold"] == rows["fold"]:
        print(f"  the in-range alternatives, followed downward on their ring branch (W(theta0) = W), fold at "
              f"V/V_c = {rows['fold']:.6f} (theta0 = {rows['fold_theta0']:.4f} there; {rows['n_alt_followed']} "
              f"followed, {rows['n_alt_lost']} whose ring state was not recovered)")
    nb = sum(len(rows[f]["back"]) for f in fracs)
    if nb:
        print(f"  re-solving from an alternative's own converged z returned that alternative in "
              f"{sum(sum(rows[f]['back']) for f in fracs)} of {nb} cases (solve_full restarts the ring from v = 0)")


def lowest(fracs, pred):
    bad = [f for f in sorted(fracs) if pred(f)]
    return bad[0] if bad else math.nan


def main():
    print(f"tire {TIRE.name if hasattr(TIRE, 'name') else ''}: V_c = {VC:.4f} m/s ({3.6 * VC:.1f} km/h), "
          f"V_max = {VMAX:.4f} m/s = {VMAX / VC:.2f} V_c ({3.6 * VMAX:.1f} km/h); 62.97 m/s = {62.97 / VC:.6f} V_c")
    print(f"check: in-plane Jacobian affine in V^2 at fixed v (B from dV = 1 vs 5): rel. diff {affine_check():.1e}")
    kr = TV[layout.TIRE_NAMES.index("kappa_r")]
    tg = np.linspace(0, 6, 600001)
    gmin = 1 - kr * float(np.max(np.tanh(tg) + tg / np.cosh(tg) ** 2))
    tsoft = TV.copy()
    tsoft[layout.TIRE_NAMES.index("K_r0")] *= gmin
    vc_soft = compiled.critical_speed(0, tsoft)

    # 1. ring alone
    ring240 = ring_study(N, FRACS, THETAS)
    print_ring(ring240, FRACS, THETAS, N, "1. RING ALONE: multi-start")
    print_kappa(ring240, FRACS, THETAS, N)
    vs_soft = {th: singular_speed(th, 0.5, np.zeros(N + 3), N, soft=gmin) for th in THETAS}
    print(f"  soft foundation (K_r = {gmin:.4f} K_r0 everywhere, the smallest tangent of the tanh spring): "
          f"V_c,soft = {vc_soft / VC:.4f} V_c; singular speed of that linear ring: "
          + ", ".join(f"theta0={th:g}: {vs_soft[th] / VC:.4f}" for th in THETAS))
    print(f"  [{time.time() - T0:.0f} s]")

    # resolution check of the ring
    fr480 = [0.8, 0.99, 0.999, 0.9995, 0.9998]
    ring480 = ring_study(2 * N, fr480, THETAS, with_kappa=False)
    print_ring(ring480, fr480, THETAS, 2 * N, "1b. RING ALONE, resolution check")
    k480 = {f: singular_speed(0.15, f, ring480[0.15, f]["vprim"], 2 * N) for f in (0.8, 0.99, 0.9998)}
    print("  V*/V_c at theta0=0.15, n=480 (n=240): " + ", ".join(
        f"{f:g}: {k480[f] / VC:.5f} ({ring240[0.15, f]['vstar'] / VC:.5f})" for f in k480))
    print(f"  [{time.time() - T0:.0f} s]")

    # beyond the model's theta0 range (the coupled Newton may visit theta0 up to 1)
    fr_out = [0.8, 0.9, 0.95, 0.99, 0.995, 0.998]
    out = ring_study(N, fr_out, [0.7, 0.9], with_kappa=False)
    print_ring(out, fr_out, [0.7, 0.9], N, "1c. RING ALONE beyond THETA0_MAX = 0.5 (visited by Newton iterates only)")

    # fine theta0 grid over the model's range (the coupled solution may sit at any theta0 in it)
    fr_fine = [0.8, 0.9, 0.95, 0.99, 0.995, 0.999, 0.9995]
    th_fine = [float(round(x, 2)) for x in np.arange(0.02, 0.5001, 0.04)]
    fine = ring_study(N, fr_fine, th_fine, with_kappa=False)
    print(f"\n1d. RING ALONE on theta0 = 0.02, 0.06, ..., 0.50 ({len(th_fine)} values, n = {N}, same kinds of starts): "
          "theta0 values with a second answer / with the cold start off the physical branch / with a failed start; "
          "largest spread among the unique ones")
    for f in fr_fine:
        multi = [th for th in th_fine if fine[th, f]["alts"]]
        offc = [th for th in th_fine if not fine[th, f]["cold_is_primary"]]
        fail = [th for th in th_fine if fine[th, f]["fails"]]
        sp = max((fine[th, f]["spread"] for th in th_fine if not fine[th, f]["alts"]), default=math.nan)
        print(f"  {fmt_f(f)}: {len(multi):2d} {multi if multi else ''} / {len(offc):2d} {offc if offc else ''} / "
              f"{len(fail):2d} {fail if fail else ''}; spread {sp:.1e}")
    fl = [fine[th, "fold"] for th in th_fine if fine[th, "fold"] == fine[th, "fold"]]
    print(f"  lowest fold over the grid: {min(fl):.6f}" if fl else "  no second branch found on the grid")
    print(f"  [{time.time() - T0:.0f} s]")

    # 2. coupled
    cp = coupled_study(N, FRACS, N_RANDOM)
    print_coupled(cp, FRACS, N, "2. COUPLED: multi-start")
    print(f"  [{time.time() - T0:.0f} s]")
    fc480 = [0.8, 0.99, 0.999, 0.9995, 62.97 / VC, 0.9998]
    cp480 = coupled_study(2 * N, fc480, 30, follow=False)
    print_coupled(cp480, fc480, 2 * N, "2b. COUPLED, resolution check")

    # 3. conclusion
    r_bad = lowest(FRACS, lambda f: any(ring240[th, f]["alts"] or not ring240[th, f]["cold_is_primary"]
                                        for th in THETAS))
    r_fail = lowest(FRACS, lambda f: any(ring240[th, f]["fails"] for th in THETAS))
    c_bad = lowest(FRACS, lambda f: bool(cp[f]["alts_in"] or cp[f]["alts_out"]))
    c_fail = lowest(FRACS, lambda f: "th" not in cp[f]["cold"])
    fold_r = min([ring240[th, "fold"] for th in THETAS if ring240[th, "fold"] == ring240[th, "fold"]] + fl)
    k08 = max(ring240[th, 0.8]["kappa"] for th in THETAS)
    k99 = max(ring240[th, 0.99]["kappa"] for th in THETAS)
    spread_max = max(ring240[th, f]["spread"] for th in THETAS for f in FRACS if f <= 0.99)
    print("\n3. CONCLUSION")
    print(f"  ring (theta0 <= 0.5): lowest listed V/V_c with a second answer (or a cold start off the physical "
          f"branch): {r_bad:.5f}; lowest fold of a second branch: {fold_r:.6f}; lowest listed V/V_c with any "
          f"start failing: " + (f"{r_fail:.5f}" if r_fail == r_fail else "none"))
    print(f"  coupled: lowest listed V/V_c with two answers (in range or flagged out of range): {c_bad:.5f} "
          f"(in-range alternatives fold at "
          f"{cp['fold']:.6f}); cold start failing: "
          + (f"{c_fail:.5f}" if c_fail == c_fail else "never (up to 0.9998)"))
    print(f"  up to 0.99 V_c all converged starts agree within {spread_max:.1e} (round-off floor); kappa at "
          f"0.8 V_c <= {k08:.2f}, at 0.99 V_c <= {k99:.0f} (kappa ~ 1/(1-(V/V_c)^2): 2.78 at 0.8, 50 at 0.99)")
    print(f"  V_max = {VMAX:.2f} m/s = 0.80 V_c: margin to the first non-uniqueness {fold_r - 0.8:.3f} V_c = "
          f"{(fold_r - 0.8) * VC:.1f} m/s ({3.6 * (fold_r - 0.8) * VC:.0f} km/h); to the soft-foundation bound "
          f"{vc_soft / VC:.3f} V_c: {vc_soft / VC - 0.8:.3f} V_c")
    print(f"  total {time.time() - T0:.0f} s")


if __name__ == "__main__":
    main()
