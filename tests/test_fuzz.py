"""Seeded fuzzing of the public API (issue 10, item 6; the invariants in tests/fuzzing.py).

`make test` runs a few hundred points; TIRECASADI_FUZZ_POINTS (and _TIRES) raise it, and
`make fuzz` runs the 10^5-point version (bench/fuzz.py, counts in bench/fuzz_results.json).
"""
import os

import fuzzing

N_POINTS = int(os.environ.get("TIRECASADI_FUZZ_POINTS", "300"))
N_TIRES = int(os.environ.get("TIRECASADI_FUZZ_TIRES", "4"))


def test_fuzz_points_tires_and_bad_arguments():
    out = fuzzing.run(N_POINTS, N_TIRES, points_per_tire=20, n_reference=2, seed=2026)
    pts = out["points"]
    # the run reaches both sides of the envelope (else it tests nothing)
    assert pts.get("converged", 0) > 0.3 * N_POINTS
    assert sum(v for k, v in pts.items() if k.startswith(("InputError", "SpeedError"))) > 0.1 * N_POINTS
    assert out["bad_arguments"].get("accepted", 0) == 2          # camber = 0 and speed = 0 are valid
    assert sum(out["tires"].values()) == N_TIRES


def test_fuzz_converged_belt():
    """The converged contact belt (weak form, default basis) over random points of the default tire
    and beyond its envelope, both foundations: every outcome is converged with its invariants or
    a typed error (tests/fuzzing.py, check_belt_point).  The tensionless SolveErrors sit above
    ~4.5 deg (docs/model.md, "The tensionless foundation")."""
    import math
    import numpy as np
    import tirecasadi as tc
    rng = np.random.default_rng(17)
    tire = tc.load_tire()
    vmax = tc.speed_max(tire)
    out = {}
    for _ in range(N_POINTS // 5):
        W, al, V = fuzzing.random_point(rng, vmax)
        for f in ("tensionless", "bilateral"):
            r = fuzzing.check_belt_point(tire, W, al, V, f)
            out[r] = out.get(r, 0) + 1
            if r == "SolveError":
                assert abs(al) > math.radians(4.0), (W, al, V, f)
    assert out.get("converged", 0) > 0.25 * (2 * (N_POINTS // 5)), out


def test_fuzz_junction():
    """The belt with the junction ends over random points of the default tire and beyond its
    envelope: every outcome is converged with its invariants or a typed error naming the argument
    (tests/fuzzing.py, check_junction_point); no SolveError (a 300-point run had none, docs/model.md)."""
    import numpy as np
    import tirecasadi as tc
    rng = np.random.default_rng(23)
    tire = tc.load_tire()
    vmax = tc.speed_max(tire)
    out = {}
    for _ in range(N_POINTS // 10):
        W, al, V = fuzzing.random_point(rng, vmax)
        r = fuzzing.check_junction_point(tire, W, al, V)
        out[r] = out.get(r, 0) + 1
    assert "SolveError" not in out, out
    assert out.get("converged", 0) > 0.25 * (N_POINTS // 10), out

