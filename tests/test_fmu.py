"""The FMI 2.0 co-simulation FMU of the compiled solver (issue 12; tirecasadi/fmu/, docs/fmu.md).

The FMU is built once for the module (about 6 s of compiling) and loaded with FMPy: its
modelDescription validates and is generated from the layout schema; a simulation that ramps
Fz from 2 to 6 kN and sweeps the inclination from -2 to 2 deg gives at every output step
what tc.solve gives at the inputs the FMU held over that step (1e-9); bad input stops the
simulation with fmi2Error and a logged message; a step outside the envelope is an
fmi2Warning with the outputs held and `status` 3; changed parameters rebuild the ring table
(or are refused with a message); calls out of order are errors.
"""
from __future__ import annotations

import math
import shutil
import warnings

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy", reason="fmpy is not installed (pip install fmpy): the FMU tests load the FMU "
                           "with it")

import tirecasadi as tc  # noqa: E402
from tirecasadi import layout  # noqa: E402
from tirecasadi.fmu import INPUTS, OUTPUTS, REPORT_OUTPUTS, STATUS, build_fmu  # noqa: E402
from fmpy import read_model_description, simulate_fmu  # noqa: E402
from fmpy.fmi1 import FMICallException  # noqa: E402
from ctypes import byref  # noqa: E402
from fmpy import calloc, free  # noqa: E402
from fmpy.fmi2 import (FMU2Model, FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,  # noqa: E402
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
from fmpy.logging import addLoggerProxy  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

OUT = [o[0] for o in OUTPUTS]
IN = [i[0] for i in INPUTS]
SIG = ("Fz", "gamma", "V")         # the inputs of signal(); delta only drives with use_deflection_input
RTOL = 1e-9


@pytest.fixture(scope="module")
def fmu_path(tmp_path_factory):
    return build_fmu(tmp_path_factory.mktemp("fmu") / "tirecasadi.fmu")


@pytest.fixture(scope="module")
def tire():
    return tc.load_tire()


def expected(tire, Fz, gamma, V, **belt) -> dict:
    """The FMU's outputs from tc.solve at the same inputs (ISO axes); belt: basis/foundation."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", tc.PressureMapWarning)   # the FMU reports it as clipped_load_fraction
        s = tc.solve(tire, float(Fz), inclination=float(gamma), speed=float(V), **belt)
    v = s.iso
    return {"deflection": s.deflection, "Fy": v.Fy, "Mx": v.Mx, "contact_length": v.contact_length,
            "contact_width": v.contact_width, "contact_area": v.contact_area, "cop_x": v.center_of_pressure[0],
            "cop_y": v.center_of_pressure[1], "peak_pressure": s.peak_pressure, "lifted_area": s.lifted.area,
            "clipped_load_fraction": s.clipped_load_fraction, "load": float(Fz),
            # the report schema's scalars (tirecasadi.fmu.REPORT_OUTPUTS): what tc.solve reports
            **{f"report.{k}": s.report[k] for k in REPORT_OUTPUTS}}


def signal(t, Fz, gamma, V):
    sig = np.zeros(len(t), dtype=[("time", float), ("Fz", float), ("gamma", float), ("V", float)])
    sig["time"], sig["Fz"], sig["gamma"], sig["V"] = t, Fz, gamma, V
    return sig


class Slave:
    """An FMU instance through FMPy's low-level API (value references by name): co-simulation,
    or model exchange with model_exchange=True."""

    def __init__(self, path, tmp_path, name="t", model_exchange=False):
        self.md = read_model_description(str(path))
        self.dir = fmpy.extract(str(path), unzipdir=str(tmp_path / name))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages = []

        def logger(env, instance, status, category, message):
            self.messages.append((status, category.decode(), message.decode()))

        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(logger)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(cb))
        self._keep = (cb, logger)
        kind, ident = ((FMU2Model, self.md.modelExchange.modelIdentifier) if model_exchange
                       else (FMU2Slave, self.md.coSimulation.modelIdentifier))
        self.fmu = kind(guid=self.md.guid, unzipDirectory=self.dir, modelIdentifier=ident, instanceName=name)
        self.fmu.instantiate(callbacks=cb)

    def step(self, t, h):
        """fmi2DoStep's status (0 OK, 1 warning; FMPy raises from 2 on)."""
        return self.fmu.fmi2DoStep(self.fmu.component, t, h, 1)

    def set(self, **values):
        self.fmu.setReal([self.vr[k] for k in values], list(values.values()))

    def get(self, *names):
        return dict(zip(names, self.fmu.getReal([self.vr[k] for k in names])))

    @property
    def status(self):
        return self.fmu.getInteger([self.vr[STATUS[0]]])[0]

    def init(self, **inputs):
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.set(**inputs)
        self.fmu.exitInitializationMode()

    def close(self):
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def natural_scale(Fz, b) -> dict:
    """Absolute floors of the comparison where an output crosses zero (at gamma = 0): Mx against
    Fz b, the centre of pressure against b, Fy against 1e-3 Fz (about its value per degree)."""
    # the report's: those that vanish at gamma = 0 against their natural units (a camber thrust, an
    # end torque or moment of Fz b, a taper and a rotation of a milliradian, a deflection scale of b)
    rep = {"report.camber_thrust": 1e-3 * Fz, "report.torque": Fz * b, "report.moment": Fz * b,
           "report.beta": 1e-3, "report.omega2": 1e-3, "report.omega1": 1e-3 * b, "report.shear": 1e-3 * Fz}
    return {"Mx": Fz * b, "cop_x": b, "cop_y": b, "Fy": 1e-3 * Fz, **rep}


def assert_close(got: dict, want: dict, scale: dict | None = None, rtol=RTOL):
    for k, w in want.items():
        s = max(abs(w), (scale or {}).get(k, 0.0))
        assert abs(got[k] - w) <= rtol * s, f"{k}: FMU {got[k]!r}, tc.solve {w!r} (scale {s:g})"


# ------------------------------------------------------------------ the description
def test_validates(fmu_path):
    assert validate_fmu(str(fmu_path)) == []


def test_model_description_from_the_schema(fmu_path, tire):
    md = read_model_description(str(fmu_path))
    assert md.fmiVersion == "2.0" and md.coSimulation is not None and md.modelExchange is not None
    by = {v.causality: [] for v in md.modelVariables}
    for v in md.modelVariables:
        by[v.causality].append(v)
    assert [v.name for v in by["input"]] == IN
    assert [v.name for v in by["output"]] == OUT + [STATUS[0]]
    params = [v for v in md.modelVariables if v.name.startswith("tire.")]
    (switch,) = [v for v in by["parameter"] if not v.name.startswith("tire.")]
    assert switch.name == "use_deflection_input" and switch.type == "Boolean" and switch.variability == "fixed"
    assert [p.name for p in params] == [f"tire.{n}" for n in layout.TIRE_NAMES]
    for p, (name, section, unit, *_b, meaning), value in zip(params, layout.TIRE, tire.vector()):
        assert meaning in p.description and p.variability == "fixed"
        assert p.unit.replace(".", "") == unit.replace(" ", "").replace("^", "")
        if name in layout.DERIVED:      # computed by the wrapper (no start, no bounds to set)
            assert p.causality == "calculatedParameter" and p.initial == "calculated" and p.start is None
            continue
        assert p.causality == "parameter" and p.initial == "exact"
        assert float(p.start) == value
        assert (float(p.min), float(p.max)) == layout.TIRE_RANGE[name]
    assert {u.name for u in md.unitDefinitions} >= {v.unit for v in md.modelVariables if v.unit}
    # a static model: every output depends directly on the three inputs (and on nothing else)
    assert len(md.outputs) == len(OUT) + 1 and all(u.dependencies == by["input"] for u in md.outputs)


def test_model_description_template_escapes():
    """The jinja2 template escapes what it is given (a tire label or description with XML's
    special characters still gives well-formed XML that carries them)."""
    import xml.etree.ElementTree as ET
    from tirecasadi.fmu import _units, _variables, model_description
    text = 'a "quoted" <tire> & co\'s'
    variables = _variables(tc.load_tire().vector())
    md = model_description(model_name=text, guid="{0}", description=text, version="0", date="2026-01-01T00:00:00Z",
                           model_identifier="m", units=_units({v["unit"] for v in variables if v["unit"]}),
                           variables=variables)
    root = ET.fromstring(md.encode())
    assert root.get("modelName") == text and root.get("description") == text
    names = [v.get("name") for v in root.iter("ScalarVariable")]
    assert names == [v["name"] for v in variables]
    outputs = [int(u.get("index")) for u in root.find("ModelStructure/Outputs")]
    assert [names[i - 1] for i in outputs] == OUT + [STATUS[0]]


# ------------------------------------------------------------------ the simulation
def test_ramp_matches_solve(fmu_path, tire):
    # Fz 2 -> 6 kN, gamma -2 -> 2 deg, V 10 -> 30 m/s over [0, 1] s, held to 1.01 s (the last step's inputs)
    t = np.append(np.linspace(0.0, 1.0, 11), 1.01)
    u = np.minimum(t, 1.0)
    sig = signal(t, 2000.0 + 4000.0 * u, np.radians(-2.0 + 4.0 * u), 10.0 + 20.0 * u)
    res = simulate_fmu(str(fmu_path), stop_time=1.01, output_interval=0.01, input=sig, output=IN + OUT + [STATUS[0]])
    assert len(res) == 102 and np.all(res["status"] == 0)
    # the outputs at t_k are the solution at the inputs held over the step [t_(k-1), t_k]: fmpy sets
    # the inputs at t_(k-1) before the step (and the inputs at 0 before initialization)
    held = np.concatenate([[0.0], res["time"][:-1]])
    for name in SIG:
        np.testing.assert_allclose(res[name], np.interp(held, sig["time"], sig[name]), rtol=1e-12, atol=1e-15)
    want = [expected(tire, r["Fz"], r["gamma"], r["V"]) for r in res]
    # relative to each output's range over the run (Mx, Fy and cop_y cross zero with gamma)
    scale = {k: max(abs(w[k]) for w in want) for k in OUT}
    for r, w in zip(res, want):
        assert_close({k: r[k] for k in OUT}, w, scale)
    assert res["Fz"][0] == 2000.0 and res["Fz"][-1] == 6000.0 and res["gamma"][-1] == np.radians(2.0)
    assert np.ptp(res["Mx"]) > 50                                # the sweep moved
    # floats up at |gamma| = 2 deg; at 0 only the free edges' corners at the contact ends (the junction's
    # anticlastic curl: 0.8 cm^2 at 4 kN, against 21 cm^2 at 2 deg)
    assert res["lifted_area"][0] > 0 and res["lifted_area"][50] < 0.2 * res["lifted_area"][0]


def _steps_match_solve(s, tire, belt):
    """Three steps of an FMU instance s against tc.solve with the same belt options, to RTOL."""
    s.init(Fz=4000.0, gamma=math.radians(-2.0), V=10.0)
    for k, (Fz, g, V) in enumerate([(4000.0, -2.0, 10.0), (5500.0, 3.0, 30.0), (3000.0, 0.0, 0.0)]):
        s.set(Fz=Fz, gamma=math.radians(g), V=V)
        assert s.step(k * 1e-3, 1e-3) == 0 and s.status == 0
        want = expected(tire, Fz, math.radians(g), V, **belt)
        assert_close(s.get(*want), want, natural_scale(Fz, tire.b))


def test_converged_belt_fmu_matches_solve(tmp_path, tire):
    """build_fmu(basis=, foundation=): the FMU solves the converged contact belt (tc_solve_belt,
    tc_belt_moments, tc_belt_pressure_grid) and its outputs are tc.solve's with the same basis, to
    the same RTOL; outside the envelope a warning with held outputs."""
    belt = {"basis": (8, 3), "foundation": "tensionless"}
    path = build_fmu(tmp_path / "belt.fmu", **belt)
    assert "weak form on basis (8, 3), tensionless" in read_model_description(str(path)).description
    s = Slave(path, tmp_path)
    try:
        _steps_match_solve(s, tire, belt)
        assert abs(s.get("clipped_load_fraction")["clipped_load_fraction"] - 1.0) < 1e-12
        s.set(Fz=800.0, gamma=math.radians(-4.0), V=10.0)
        assert s.step(3e-3, 1e-3) == 1 and s.status == 3
    finally:
        s.close()


def test_junction_fmu_matches_solve(tmp_path, tire):
    """build_fmu(ends="junction"): the FMU solves the belt with the consistent junction at its ends
    (tc_solve_belt's TC_BELT_JUNCTION flag, kept in its clipped moments) and its outputs are
    tc.solve's with the same ends, to the same RTOL."""
    belt = {"basis": (8, 3), "foundation": "tensionless", "ends": "junction"}
    path = build_fmu(tmp_path / "junction.fmu", **belt)
    assert "tensionless, junction ends" in read_model_description(str(path)).description
    s = Slave(path, tmp_path)
    try:
        _steps_match_solve(s, tire, belt)
    finally:
        s.close()
    # the deflection input: the junction's own load at a deflection (tc_belt_load_at_deflection, found
    # on the junction: its delta follows from the belt, not from theta0 alone)
    want = tc.solve(tire, 4000.0, inclination=math.radians(-2.0), speed=10.0, **belt)
    s = Slave(path, tmp_path, name="d")
    try:
        f = s.fmu
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
        f.setBoolean([s.vr["use_deflection_input"]], [True])
        s.set(delta=want.deflection, Fz=-1.0, gamma=math.radians(-2.0), V=10.0)     # Fz is not used
        f.exitInitializationMode()
        got = s.get("load", "deflection")
        assert s.status == 0
        # the root in theta0 to 1e-12 of delta, each evaluation's rows to 1e-10 (JUNCTION_TOL): the load
        # to ~1e-9 (dlnW/dln(delta) ~ 1.5); 1e-8 leaves room for the solve's own 1e-10 rows
        assert got["load"] == pytest.approx(4000.0, rel=1e-8)
        assert got["deflection"] == pytest.approx(want.deflection, rel=1e-10)
    finally:
        s.close()


def test_direct_feedthrough_in_co_simulation(fmu_path, tmp_path, tire):
    """The outputs depend directly on the inputs (as declared): after fmi2SetReal they are the
    solution at the new inputs, before any step."""
    s = Slave(fmu_path, tmp_path)
    try:
        s.init(Fz=3000.0, gamma=np.radians(1.0), V=10.0)
        s.set(Fz=5000.0, gamma=np.radians(-1.5), V=20.0)
        assert_close(s.get(*OUT), expected(tire, 5000.0, np.radians(-1.5), 20.0), natural_scale(5000.0, tire.b))
        assert s.step(0.0, 0.01) == 0 and s.status == 0
    finally:
        s.close()


# ------------------------------------------------------------------ model exchange
@pytest.mark.parametrize("solver", ["Euler", "CVode"])
def test_model_exchange_matches_solve(fmu_path, tire, solver):
    """Model exchange (no states): at every output time the outputs are tc.solve's at the inputs
    of that time (FMPy interpolates the input signal linearly)."""
    t = np.linspace(0.0, 1.0, 11)
    sig = signal(t, 2000.0 + 4000.0 * t, np.radians(-2.0 + 4.0 * t), 10.0 + 20.0 * t)
    res = simulate_fmu(str(fmu_path), fmi_type="ModelExchange", solver=solver, stop_time=1.0, output_interval=0.05,
                       input=sig, output=IN + OUT + [STATUS[0]])
    assert len(res) == 21 and np.all(res["status"] == 0)
    for name in SIG:
        np.testing.assert_allclose(res[name], np.interp(res["time"], sig["time"], sig[name]), rtol=1e-12)
    want = [expected(tire, r["Fz"], r["gamma"], r["V"]) for r in res]
    scale = {k: max(abs(w[k]) for w in want) for k in OUT}
    for r, w in zip(res, want):
        assert_close({k: r[k] for k in OUT}, w, scale)


def test_model_exchange_status_changes_at_an_event(fmu_path, tmp_path, tire):
    """`status` is a discrete output: in continuous-time mode it keeps the last event's value; an
    evaluation outside the envelope is an fmi2Warning with the outputs held, and
    fmi2CompletedIntegratorStep asks for the event in which `status` takes the new value."""
    s = Slave(fmu_path, tmp_path, model_exchange=True)
    try:
        f = s.fmu
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
        s.set(Fz=4000.0, gamma=np.radians(-2.0), V=10.0)
        f.exitInitializationMode()
        info = f.newDiscreteStates()
        assert not info[0] and s.status == 0                      # newDiscreteStatesNeeded
        f.enterContinuousTimeMode()
        empty = (fmpy.fmi2.fmi2Real * 1)()
        assert f.getDerivatives(empty, 0) == 0 and f.getEventIndicators(empty, 0) == 0     # no states
        before = s.get(*OUT)
        f.setTime(0.5)
        s.set(Fz=300.0)                                           # below tc.min_load at 2 deg
        vr = [s.vr[k] for k in OUT]
        assert f.fmi2GetReal(f.component, (fmpy.fmi2.fmi2ValueReference * len(vr))(*vr), len(vr),
                             (fmpy.fmi2.fmi2Real * len(vr))()) == 1        # fmi2Warning
        assert s.get(*OUT) == before and s.status == 0            # held; status frozen between events
        assert "short side" in s.messages[-1][2]
        enter, terminate = f.completedIntegratorStep()
        assert enter and not terminate
        f.enterEventMode()
        f.newDiscreteStates()
        assert s.status == 3                                      # the event took the new status
        f.enterContinuousTimeMode()
        s.set(Fz=4500.0, gamma=np.radians(1.0))
        assert_close(s.get(*OUT), expected(tire, 4500.0, np.radians(1.0), 10.0), natural_scale(4500.0, tire.b))
        assert s.status == 3 and f.completedIntegratorStep()[0]   # back inside: the next event takes 0
        f.enterEventMode()
        f.newDiscreteStates()
        assert s.status == 0
        import ctypes
        do_step = f.dll.fmi2DoStep                                # an ME instance has no doStep
        do_step.argtypes, do_step.restype = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int], ctypes.c_int
        assert do_step(f.component, 0.0, 0.01, 1) == 3            # fmi2Error
        assert "model exchange" in s.messages[-1][2]
        with pytest.raises(FMICallException):
            f.getDerivatives(empty, 1)
        assert "no continuous states" in s.messages[-1][2]
    finally:
        s.close()


def test_model_exchange_bad_input_from_the_start_is_an_error(fmu_path):
    """A bad input already at initialization (a warning there: signals may not be connected yet)
    is an error at the first evaluation after it, in model exchange as in co-simulation: never
    NaN outputs with fmi2OK."""
    for kind in ("ModelExchange", "CoSimulation"):
        with pytest.raises(FMICallException, match="status 3"):
            simulate_fmu(str(fmu_path), fmi_type=kind, stop_time=0.1, output_interval=0.05,
                         start_values={"Fz": -1000.0}, logger=lambda *a: None)


def test_no_root_inside_the_envelope_and_repeated_warnings(fmu_path, tmp_path):
    """Far outside the envelope (no root: theta0 beyond the table, C's TC_OUT_OF_RANGE with the
    belt's load range, tc_belt_load_range for the default junction ends) the status is 3 and the
    message names the load range; a run of steps failing the same way logs once."""
    lo, hi = tc.load_range(tc.load_tire(), math.radians(-2.0), 0.0)      # gamma = 2 deg: camber -2 deg
    s = Slave(fmu_path, tmp_path)
    try:
        s.init(Fz=4000.0, gamma=np.radians(2.0), V=0.0)
        n0 = len(s.messages)
        for k, Fz in enumerate((2.0e4, 2.01e4, 2.02e4, 2.03e4)):
            s.set(Fz=Fz)
            assert s.step(0.01 * k, 0.01) == 1 and s.status == 3
        new = s.messages[n0:]
        assert len(new) == 1 and f"outside the model's load range [{lo:.6g}, {hi:.6g}] N" in new[0][2], new
        s.set(Fz=4000.0)
        assert s.step(0.04, 0.01) == 0 and s.status == 0
        s.set(Fz=2.0e4)
        assert s.step(0.05, 0.01) == 1 and len(s.messages) == n0 + 2      # after a success: logged again
    finally:
        s.close()


@pytest.mark.parametrize("kind", ["ModelExchange", "CoSimulation"])
def test_deflection_drives_the_model(fmu_path, tire, kind):
    """use_deflection_input: the deflection delta drives the model; the output load is
    tc.load_at_deflection's and the other outputs tc.solve's at that load; the output deflection
    returns the input (the same (28))."""
    t = np.linspace(0.0, 1.0, 11)
    sig = np.zeros(t.size, dtype=[("time", float), ("gamma", float), ("V", float), ("delta", float)])
    sig["time"], sig["gamma"], sig["V"], sig["delta"] = t, np.radians(-2.0 + 4.0 * t), 10.0, 0.015 + 0.015 * t
    res = simulate_fmu(str(fmu_path), fmi_type=kind, stop_time=1.0, output_interval=0.1, input=sig,
                       start_values={"use_deflection_input": True}, output=IN + OUT + [STATUS[0]])
    assert np.all(res["status"] == 0)
    for r in res[1:]:
        W = tc.load_at_deflection(tire, float(r["delta"]), inclination=float(r["gamma"]), speed=float(r["V"]))
        # theta0 from delta to 1e-13, then (57): the same arithmetic in C and Python
        assert r["load"] == pytest.approx(W, rel=1e-12)
        assert r["deflection"] == pytest.approx(r["delta"], rel=1e-12)
        assert_close({k: r[k] for k in OUT}, expected(tire, W, r["gamma"], r["V"]), natural_scale(W, tire.b))


def test_deflection_input_errors(fmu_path, tmp_path):
    """With use_deflection_input a bad delta is the error, one outside the load range's
    deflections a warning naming it; the switch is fixed after initialization."""
    s = Slave(fmu_path, tmp_path)
    try:
        f = s.fmu
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
        f.setBoolean([s.vr["use_deflection_input"]], [True])
        s.set(delta=0.02, Fz=-1.0, gamma=np.radians(2.0))            # Fz is not used
        f.exitInitializationMode()
        assert s.status == 0 and s.get("deflection")["deflection"] == pytest.approx(0.02, rel=1e-12)
        s.set(delta=0.002)                                          # below the envelope at 2 deg
        assert s.step(0.0, 0.01) == 1 and s.status == 3
        assert "delta = 0.002 m is outside the deflections" in s.messages[-1][2]
        with pytest.raises(FMICallException):
            f.setBoolean([s.vr["use_deflection_input"]], [False])
        assert "fixed parameter" in s.messages[-1][2]
    finally:
        s.close()
    s = Slave(fmu_path, tmp_path, name="u")
    try:
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.enterInitializationMode()
        s.fmu.setBoolean([s.vr["use_deflection_input"]], [True])
        s.set(delta=0.02)
        s.fmu.exitInitializationMode()
        s.set(delta=-0.01)
        with pytest.raises(FMICallException):
            s.step(0.0, 0.01)
        assert "delta = -0.01 m (must be finite and > 0)" in s.messages[-1][2]
    finally:
        s.close()


def test_bad_input_stops_with_an_error(fmu_path):
    messages = []

    def logger(env, instance, status, category, message):
        messages.append((status, category.decode(), message.decode()))

    sig = signal([0.0, 0.5, 0.51, 1.0], [4000.0, 4000.0, -1.0, -1.0], 0.0, 0.0)
    with pytest.raises(FMICallException, match=r"fmi2DoStep failed with status 3 \(error\)"):
        simulate_fmu(str(fmu_path), stop_time=1.0, output_interval=0.1, input=sig, logger=logger)
    ((status, category, text),) = messages
    assert status == 3 and category == "logStatusError"
    assert "bad input" in text and "Fz = -1 N" in text and "status = 2" in text


def test_bad_input_status_and_held_outputs(fmu_path, tmp_path):
    s = Slave(fmu_path, tmp_path)
    try:
        s.init(Fz=4000.0, gamma=np.radians(1.0), V=10.0)
        assert s.status == 0
        before = s.get(*OUT)
        s.set(Fz=math.nan)
        with pytest.raises(FMICallException):
            s.fmu.doStep(0.0, 0.01)
        assert s.status == 2 and s.get(*OUT) == before          # Get stays allowed in the error state
        with pytest.raises(FMICallException):                   # the instance is in the error state
            s.fmu.doStep(0.01, 0.01)
        assert "not allowed in state 'error'" in s.messages[-1][2]
        s.fmu.reset()                                           # back to a fresh instance
        s.init(Fz=3000.0, gamma=0.0, V=0.0)
        assert s.status == 0
    finally:
        s.close()


def test_outside_envelope_is_a_warning_with_held_outputs(fmu_path, tmp_path, tire):
    s = Slave(fmu_path, tmp_path)
    try:
        s.init(Fz=4000.0, gamma=np.radians(-2.0), V=10.0)
        before = s.get(*OUT)
        cases = [dict(Fz=300.0, gamma=np.radians(-2.0), V=10.0, why="short side"),    # below tc.min_load
                 dict(Fz=4000.0, gamma=np.radians(-7.0), V=10.0, why="above 6 deg"),
                 dict(Fz=4000.0, gamma=0.0, V=1.01 * tc.speed_max(tire), why="above the model's limit")]
        for k, case in enumerate(cases):
            why = case.pop("why")
            s.set(**case)
            assert s.step(0.01 * k, 0.01) == 1                      # fmi2Warning
            assert s.status == 3 and s.get(*OUT) == before
            status, category, text = s.messages[-1]
            assert status == 1 and category == "logStatusWarning" and why in text, text
        s.set(Fz=5000.0, gamma=np.radians(1.5), V=20.0)             # and back
        assert s.step(0.04, 0.01) == 0 and s.status == 0
        assert_close(s.get(*OUT), expected(tire, 5000.0, np.radians(1.5), 20.0), natural_scale(5000.0, tire.b))
    finally:
        s.close()


def test_calls_out_of_order_are_errors(fmu_path, tmp_path):
    s = Slave(fmu_path, tmp_path)
    try:
        with pytest.raises(FMICallException):
            s.fmu.doStep(0.0, 0.01)                                 # before initialization
        assert "fmi2DoStep: not allowed in state 'instantiated'" in s.messages[-1][2]
        s.fmu.reset()
        s.init(Fz=4000.0, gamma=0.0, V=0.0)
        with pytest.raises(FMICallException):
            s.set(**{"tire.K_m": 7e8})                              # a fixed parameter after initialization
        assert "tire.K_m is a fixed parameter" in s.messages[-1][2]
    finally:
        s.close()


# ------------------------------------------------------------------ parameters
def test_changed_parameter_rebuilds_the_table(fmu_path, tire, tmp_path, monkeypatch):
    monkeypatch.setenv("TIRECASADI_CACHE", str(tmp_path / "cache"))
    K = 0.9 * tire.K_r0
    t = np.array([0.0, 1.0])
    sig = signal(t, [3000.0, 5000.0], np.radians([1.0, -1.0]), [5.0, 25.0])
    res = simulate_fmu(str(fmu_path), stop_time=1.0, output_interval=0.25, input=sig,
                       start_values={"tire.K_r0": K}, output=IN + OUT + [STATUS[0]])
    assert np.all(res["status"] == 0)
    other = tire.replace(K_r0=K)
    for r in res:
        assert_close({k: r[k] for k in OUT}, expected(other, r["Fz"], r["gamma"], r["V"]), natural_scale(r["Fz"], tire.b))
    # ... which differ from the default tire's
    r = res[-1]
    assert abs(r["deflection"] - expected(tire, r["Fz"], r["gamma"], r["V"])["deflection"]) > 1e-5


def test_derived_parameters_are_calculated_from_their_sources(fmu_path, tmp_path, tire):
    """tire.D_yy, I, D_z, D_xy, D_ss are calculatedParameters (layout DERIVED): the wrapper computes
    them by tc_tire_derived (the rule tirecasadi.Tire uses), so setting D_x moves D_yy, and setting
    D_yy itself is an error naming it."""
    md = read_model_description(str(fmu_path))
    caus = {v.name: v.causality for v in md.modelVariables}
    assert all(caus[f"tire.{k}"] == "calculatedParameter" for k in tc.layout.DERIVED)
    assert caus["tire.D_x"] == "parameter"
    s = Slave(fmu_path, tmp_path)
    try:
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.enterInitializationMode()
        s.set(**{"tire.D_x": 1.5, "tire.b": 0.125})
        other = tire.replace(D_x=1.5, b=0.125)
        got = s.fmu.getReal([s.vr[f"tire.{k}"] for k in tc.layout.DERIVED])
        assert got == [getattr(other, k) for k in tc.layout.DERIVED]      # the one rule: bit-equal
        with pytest.raises(FMICallException):
            s.set(**{"tire.D_yy": 20.0})
        assert "tire.D_yy is a calculated parameter" in s.messages[-1][2]
    finally:
        s.close()


@pytest.mark.parametrize("name, factor, text", [
    ("D_x", 0.04 / 4.640, "tire.D_x = 0.04 is outside its physical range"),
    ("b", 0.5 / 0.12, "tire.b = 0.5 m must be smaller than the radius"),   # in range, but b >= a (first)
    ("r_D", 0.35 / 0.3, "lies outside the belt radius"),   # in its range, but r_D > a
])
def test_bad_parameters_are_refused(fmu_path, tmp_path, tire, name, factor, text):
    changes = {f"tire.{name}": getattr(tire, name) * factor}
    s = Slave(fmu_path, tmp_path)
    try:
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.enterInitializationMode()
        s.set(**changes)
        with pytest.raises(FMICallException):
            s.fmu.exitInitializationMode()
        status, category, msg = s.messages[-1]
        assert status == 3 and category == "logStatusError" and text in msg, msg
    finally:
        s.close()


def test_documentation_and_bad_identifier(fmu_path, tmp_path):
    """documentation/index.html gives plain numbers and FMI unit names; a bad model identifier
    is a bad input (exit 2), not an I/O error."""
    import subprocess
    import sys
    import zipfile
    html = zipfile.ZipFile(fmu_path).read("documentation/index.html").decode()
    assert "np.float64" not in html and "N.m2" in html and "^" not in html
    r = subprocess.run([sys.executable, "-m", "tirecasadi.cli", "fmu", "--out", str(tmp_path / "x.fmu"),
                        "--model-identifier", "1bad-id"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "model_identifier" in r.stderr


def test_cli_writes_an_fmu(tmp_path):
    """`tirecasadi fmu --out FILE` writes a valid FMU (the issue's command line)."""
    import subprocess
    import sys
    out = tmp_path / "cli.fmu"
    r = subprocess.run([sys.executable, "-m", "tirecasadi.cli", "fmu", "--out", str(out)], capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert validate_fmu(str(out)) == []


def test_cli_fmu_of_the_converged_belt(tmp_path):
    """`tirecasadi fmu --basis NX,NY [--foundation F]` builds the weak-form belt's FMU; a bad
    basis is one line naming it, exit 2."""
    import subprocess
    import sys
    out = tmp_path / "belt.fmu"
    cmd = [sys.executable, "-m", "tirecasadi.cli", "fmu", "--out", str(out)]
    r = subprocess.run(cmd + ["--basis", "8,3", "--foundation", "bilateral"], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    assert validate_fmu(str(out)) == []
    assert "basis (8, 3), bilateral" in read_model_description(str(out)).description
    for bad in ("17,2", "a,b"):
        r = subprocess.run(cmd + ["--basis", bad], capture_output=True, text=True, timeout=120)
        assert r.returncode == 2 and "basis" in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr


def _tire_refused(msg: str) -> bool:
    """An FMU message of its check_tire (tc_check_tire's rules), not of a later solve."""
    return msg.startswith(("parameter tire.", "parameters tire.", "these tire parameters give a standing-wave"))


def test_random_tires_are_accepted_and_refused_alike(fmu_path, tmp_path, tire):
    """Issue 19: one copy of the tire's rules (tc_check_tire).  Random tires, three sources each
    scaled by a log-uniform factor in [1/30, 30] (about half leave a range or break a cross rule), go
    through Python (Tire.replace, then the physical check every solve runs) and the FMU (its
    parameters, then exitInitializationMode): both accept or both refuse, naming the same key."""
    from tirecasadi.tire import check_physical
    rng = np.random.default_rng(19)
    sources = [k for k in tc.layout.TIRE_NAMES if k not in tc.layout.DERIVED]
    verdicts = []
    for i in range(10):
        keys = rng.choice(sources, 3, replace=False)
        ch = {str(k): getattr(tire, k) * float(np.exp(rng.uniform(-np.log(30), np.log(30)))) for k in keys}
        try:
            check_physical(tire.replace(**ch))
            key = None
        except tc.TireFileError as e:
            key = e.argument
        s = Slave(fmu_path, tmp_path, name=f"r{i}")
        try:
            s.fmu.setupExperiment(startTime=0.0)
            s.fmu.enterInitializationMode()
            s.set(**{f"tire.{k}": v for k, v in ch.items()})
            try:
                s.fmu.exitInitializationMode()
            except FMICallException:
                pass
            refused = [m for _, _, m in s.messages if _tire_refused(m)]
        finally:
            s.close()
        verdicts.append(key is not None)
        assert (key is None) == (not refused), (ch, key, refused)
        if key is not None:
            named = "standing-wave" if key == "critical_speed" else f"tire.{key} "
            assert named in refused[0], (ch, key, refused)
    assert 2 <= sum(verdicts) <= 8, verdicts       # both kinds were drawn (the seed's)
