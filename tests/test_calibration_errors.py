"""Issue 20, item 2: a calibration that cannot meet its targets says so (CalibrationError, or a
CalibrationWarning with strict=False), names what is unmet, the parameters at their bounds and the
model's bound W/(p b); the CLI exits 3 with that message and writes no file.  The fits use the
clamped ends (the paper's scheme with the full ring, ~0.1 s a trial: the junction's ~2 s a trial
would take minutes); the error path is the same code for both."""
import subprocess
import sys
import warnings

import math

import pytest

import tirecasadi as tc
from tirecasadi.calibration import metrics

TIRE = tc.load_tire()
# 200 mm at 4 kN is beyond W/(p b) = 4000 / (0.18e6 * 0.12) = 185.2 mm for the default tire
UNMEETABLE = dict(load=4000.0, vertical_stiffness=175e3, contact_length=0.200, ends="clamped")


def test_unmeetable_targets_raise_naming_targets_bounds_and_the_model_bound():
    with pytest.raises(tc.CalibrationError) as e:
        tc.calibrate(TIRE, **UNMEETABLE)
    err = e.value
    assert isinstance(err, ValueError)
    msg = str(err)
    assert "unmet contact_length: target 200 mm" in msg
    assert set(err.unmet) >= {"contact_length"}
    achieved, target = err.unmet["contact_length"]
    assert target == 0.2 and achieved < 0.1852
    # D_x ends at the lower bound of its physical range (the softer belt lengthens the patch)
    assert err.at_bounds["D_x"][1:] == ("lower", tc.layout.TIRE_RANGE["D_x"][0])
    assert "D_x = 0.05 N m^2 (lower bound 0.05)" in msg
    assert "cannot exceed W/(p b) = 185.2 mm" in msg
    assert err.result is not None and not err.result.success


def test_strict_false_warns_and_returns_the_result_that_says_the_same():
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        r = tc.calibrate(TIRE, strict=False, **UNMEETABLE)
    cats = [x.category for x in w]
    assert tc.CalibrationWarning in cats and issubclass(tc.CalibrationWarning, UserWarning)
    assert not r.success and "contact_length" in r.unmet
    text = str(r)
    assert text.startswith("calibration FAILED") and r.message in text and "185.2 mm" in text
    assert str(w[cats.index(tc.CalibrationWarning)].message) == r.message
    # the returned tire does not claim to meet the targets
    assert "NOT met" in r.tire.provenance and "NOT met" in r.tire.notes["D_x"]


def test_the_contact_length_bound_holds_for_the_softest_tires():
    """The message's bound: with the clamped ends (57) is W = 2pbc + 2F + S1 + S2 and the patch stays
    below W/(p b) even with D_x and K_t at the lower ends of their ranges (measured 0.82 of it at
    2 kN, the most; the junction's tension term lets it reach 1.0014 there, docs/model.md)."""
    lo = tc.layout.TIRE_RANGE
    soft = TIRE.replace(D_x=lo["D_x"][0], K_t=lo["K_t"][0])
    for W in (2000.0, 6000.0):
        L = metrics(soft, W, "clamped")["contact_length"]
        assert 0.5 < soft.p * soft.b * L / W < 1.0


def test_a_met_calibration_says_what_it_was_fitted_to_and_round_trips(tmp_path):
    r = tc.calibrate(TIRE, load=4000.0, vertical_stiffness=190e3, contact_length=0.135, ends="clamped")
    assert r.success and r.message == "" and not r.unmet
    for k in r.free:
        assert "target 190 N/mm, achieved 190 N/mm" in r.tire.notes[k]
    assert "target 135 mm, achieved 135 mm" in r.tire.provenance and "(targets met" in r.tire.provenance
    p = tmp_path / "fit.toml"
    p.write_text(tc.tire_template(r.tire.name, r.tire))
    back = tc.load_tire(p)
    assert back.vector() == r.tire.vector() and back.provenance == r.tire.provenance
    assert back.notes["K_t"] == r.tire.notes["K_t"]
    assert "calibrated" not in back.notes["D_x"]       # the default's "calibrated to 175 N/mm" note is gone


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "tirecasadi.cli", *args], capture_output=True, text=True,
                          timeout=300)


def test_cli_failed_calibration_exits_3_with_the_reason_and_writes_nothing(tmp_path):
    out = tmp_path / "fit.toml"
    r = _cli("tire", "calibrate", "--vertical-stiffness", "175 N/mm", "--contact-length", "200 mm", "--ends",
             "clamped", "--out", str(out))
    assert r.returncode == 3, r.stderr
    assert "unmet contact_length" in r.stderr and "W/(p b) = 185.2 mm" in r.stderr and "D_x" in r.stderr
    assert "Traceback" not in r.stderr and not out.exists()
    assert list(tmp_path.iterdir()) == []                    # no temporary file left either
    r = _cli("tire", "calibrate", "--vertical-stiffness", "190 N/mm", "--contact-length", "135 mm", "--ends",
             "clamped", "--out", str(out))
    assert r.returncode == 0, r.stderr
    text = out.read_text()
    assert "# provenance:" in text and "target 190 N/mm, achieved 190 N/mm" in text and "targets met" in text
    t = tc.load_tire(out)
    assert metrics(t, 4000.0, "clamped")["vertical_stiffness"] == pytest.approx(190e3, rel=2e-3)


def test_a_fit_steps_back_from_trial_tires_it_cannot_solve(monkeypatch):
    """A trial tire that cannot be solved is a rejected step, not the end of the fit (a stand-in model
    whose tires below K_r0 = 4.2e5 fail, as one whose table has a pole): a target met at K_r0 = 4.51e5
    is reached although the fit's steps cross into the failing region; one that needs 3.2e5 is a
    CalibrationError that says trial tires were stepped back from."""
    import tirecasadi.calibration as cal
    from tirecasadi.errors import SolveError

    def fake(t, load, ends=None):
        if t.K_r0 < 4.2e5:
            raise SolveError("ring table build (a pole)", math.inf, 0.0, {})
        return {"vertical_stiffness": 175e3 * (t.K_r0 / 5e5) ** 0.5}

    monkeypatch.setattr(cal, "metrics", fake)
    base = tc.load_tire()
    r = tc.calibrate(base, load=4000.0, vertical_stiffness=175e3 * 0.95, free=("K_r0",))
    assert r.success and r.tire.K_r0 == pytest.approx(5e5 * 0.95 ** 2, rel=2e-3)
    with pytest.raises(tc.CalibrationError) as e:     # beyond the solvable region: it says what it met
        tc.calibrate(base, load=4000.0, vertical_stiffness=175e3 * 0.8, free=("K_r0",))
    assert "stepped back" in str(e.value)
