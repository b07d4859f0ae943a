"""`make demo`: the free belt's contact-end quantities for the default tire over theta0."""
from __future__ import annotations

import math

import numpy as np

import tirecasadi as tc


def main() -> int:
    tire = tc.load_tire()
    print(f"tirecasadi demo - contact-free belt ring (paper eqs 1-24), tire {tire.name}")
    print(f"N_x = {tire.N_x:.0f} N/m, N_y = {tire.N_y:.0f} N/m (eqs 36, 37); "
          f"critical speed {tc.critical_speed(tire) * 3.6:.0f} km/h")
    for camber_deg, speed_kmh in ((0.0, 0.0), (1.0, 10.0), (2.0, 60.0)):
        print(f"\ncamber {camber_deg:.0f} deg, speed {speed_kmh:.0f} km/h, compiled backend, "
              f"{tc.ring.DEFAULT_NODES} intervals")
        print(f"{'theta0':>8} {'c=a*theta0':>10} {'zeta':>9} {'F':>9} {'T':>9} {'M':>9} {'|r|':>9}")
        print(f"{'[rad]':>8} {'[mm]':>10} {'[mm]':>9} {'[N]':>9} {'[N m]':>9} {'[N m]':>9} {'':>9}")
        for theta0 in np.arange(0.10, 0.351, 0.05):
            r = tc.solve_ring(tire, theta0=float(theta0), camber=math.radians(camber_deg),
                              speed=speed_kmh / 3.6)
            print(f"{theta0:8.3f} {tire.a * theta0 * 1e3:10.1f} {r.zeta * 1e3:9.3f} {r.shear:9.2f} "
                  f"{r.torque:9.3f} {r.moment:9.3f} {r.residual_norm:9.1e}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
