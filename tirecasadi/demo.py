"""`make demo`: the paper's worked example (175SR14, p = 0.18 MPa, W = 4 kN) and the free belt."""
from __future__ import annotations

import math
import sys

import numpy as np

import tirecasadi as tc
from tirecasadi.inputs import DEFAULT_NODES


def worked_example(tire) -> None:
    print(f"\nThe paper's worked example: {tire.label}, W = 4 kN (compiled backend, formulation='consistent')")
    head = (f"{'camber':>6} {'V':>5} {'theta0':>8} {'delta':>7} {'ybar1':>7} {'ybar2':>7} {'Q_x':>7} "
            f"{'q_max':>7} {'lifted':>8} {'it':>3} {'|r|':>8}")
    units = (f"{'[deg]':>6} {'[km/h]':>5} {'[rad]':>8} {'[mm]':>7} {'[mm]':>7} {'[mm]':>7} {'[N]':>7} "
             f"{'[kPa]':>7} {'[cm^2]':>8} {'':>3} {'':>8}")
    print(head)
    print(units)
    for camber_deg in (0.0, 1.0, 2.0):
        for speed_kmh in (0.0, 10.0, 60.0):
            s = tc.solve(tire, 4000.0, math.radians(camber_deg), speed_kmh / 3.6)
            print(f"{camber_deg:6.0f} {speed_kmh:5.0f} {s.theta0:8.4f} {s.deflection * 1e3:7.2f} "
                  f"{s.patch.ybar1 * 1e3:7.2f} {s.patch.ybar2 * 1e3:7.2f} {s.camber_thrust:7.2f} "
                  f"{s.peak_pressure / 1e3:7.0f} {s.lifted.area * 1e4:8.2f} {s.iterations:3d} "
                  f"{s.residual_norm:8.1e}")


def converged_belt(tire) -> None:
    """The contact belt's weak form (docs/model.md) beside the paper's scheme, W = 4 kN."""
    basis = tc.belt.DEFAULT_BASIS
    print(f"\nThe converged contact belt (weak form, basis {basis}, tensionless tread) beside the paper's scheme, "
          f"W = 4 kN: q [kPa] at the crown, the front-centre (x = -41.5 mm) and the front edge (x = -b/2), y = 0")
    print(f"{'camber':>6} {'V':>5}  {'crown':>13} {'front-centre':>13} {'edge':>13} {'lifted cm^2':>13}")
    x = np.array([0.0, -0.0415, -tire.b / 2])
    for camber_deg, speed_kmh in ((0.0, 10.0), (2.0, 10.0), (2.0, 60.0)):
        op = (4000.0, math.radians(camber_deg), speed_kmh / 3.6)
        w = tc.solve(tire, *op, basis=basis, foundation="tensionless")
        p = tc.solve(tire, *op, basis="paper")
        qw, qp = w.pressure(x, 0 * x) / 1e3, p.pressure(x, 0 * x) / 1e3
        cells = " ".join(f"{a:6.0f} ({b:4.0f})" for a, b in zip(qw, qp))
        print(f"{camber_deg:6.0f} {speed_kmh:5.0f}  {cells} {w.lifted.area * 1e4:6.2f} ({p.lifted.area * 1e4:4.2f})")
    print("(in brackets: the paper's scheme (67)-(70); docs/results.md, 'Convergence of the contact belt')")


def free_belt(tire) -> None:
    print(f"\nContact-free belt ring alone (eqs 1-24), camber 1 deg, 10 km/h, {DEFAULT_NODES} intervals")
    print(f"{'theta0':>8} {'c=a*theta0':>10} {'zeta':>9} {'F':>9} {'T':>9} {'M':>9} {'|r|':>9}")
    print(f"{'[rad]':>8} {'[mm]':>10} {'[mm]':>9} {'[N]':>9} {'[N m]':>9} {'[N m]':>9} {'':>9}")
    for theta0 in np.arange(0.10, 0.351, 0.05):
        r = tc.solve_ring(tire, theta0=float(theta0), camber=math.radians(1.0), speed=10 / 3.6)
        print(f"{theta0:8.3f} {tire.a * theta0 * 1e3:10.1f} {r.zeta * 1e3:9.3f} {r.shear:9.2f} "
              f"{r.torque:9.3f} {r.moment:9.3f} {r.residual_norm:9.1e}")


def main() -> int:
    tire = tc.load_tire()
    print(f"tirecasadi demo - tire {tire.label}")
    print(f"N_x = {tire.N_x:.0f} N/m, N_y = {tire.N_y:.0f} N/m (eqs 36, 37); "
          f"critical speed {tc.critical_speed(tire) * 3.6:.0f} km/h; "
          f"both shoulders touch at 2 deg from {tc.min_load_both_shoulders(tire, math.radians(2)):.0f} N, "
          f"the model's envelope starts at {tc.min_load(tire, math.radians(2)):.0f} N")
    worked_example(tire)
    converged_belt(tire)
    free_belt(tire)
    return 0


def run() -> int:
    """main, quiet when the reader closes the pipe (`python -m tirecasadi.demo | head`), as the CLI."""
    from .cli import _quiet_pipe
    try:
        code = main()
        sys.stdout.flush()
        return code
    except BrokenPipeError:
        return _quiet_pipe()


if __name__ == "__main__":
    raise SystemExit(run())
