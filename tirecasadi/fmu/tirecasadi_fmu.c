/* tirecasadi_fmu.c - FMI 2.0 co-simulation and model-exchange wrapper of the compiled solver
 * (docs/fmu.md).
 *
 * One instance = one prepared tire (resources/table.bin: the TC_N_PREPARED doubles of
 * tirecasadi.condensed.prepared(tire, "consistent"), little-endian) and the last solution z.
 * The model is static (no states): the outputs are a function of the inputs (Fz, gamma, V),
 * a direct feedthrough.  They are computed when asked for after an input changed (fmi2Get*,
 * fmi2DoStep, fmi2NewDiscreteStates, fmi2CompletedIntegratorStep): the steady contact solved
 * with tc_solve, warm-started from the last converged z, and from its report and the
 * model's pressure q (built with a basis, FMU_BELT_NX > 0: the converged contact belt, tc_solve_belt,
 * tc_belt_moments, tc_belt_pressure_grid):
 *   Mx, centre of pressure: the closed-form moments of q (tc_pressure_moments)
 *     (exact: q is a polynomial of degree 9 in x and 4 in y/ybar);
 *   peak pressure, lifted area: as Solution.peak_pressure and Solution.lifted.area, from the
 *     solution itself (tc_pressure_extrema, csrc/tc_pressure_extrema.c; the converged belt: its
 *     grid, tc_belt_pressure_grid);
 *   clipped load fraction: tc_clipped_load_fraction (the closed-form load where q >= 0).
 * An evaluation that fails leaves the outputs at their last valid values, sets `status` and
 * logs why: fmi2Error for bad input (Fz <= 0, V < 0 or non-finite), fmi2Warning outside the
 * envelope (TC_OUT_OF_RANGE) or when the solve does not converge.
 *
 * Co-simulation: fmi2DoStep(t, h) gives the outputs at the inputs held over [t, t + h].
 * Model exchange: `status` is a discrete output, so in continuous-time mode it keeps its value
 * of the last event; when the evaluation's status differs, fmi2CompletedIntegratorStep asks for
 * a (step) event, in which it takes the new value.
 *
 * Parameters: the tire's (tire.<name>, order TC_TIRE_*); if they differ from the resource
 * table's at fmi2ExitInitializationMode, the ring table is rebuilt there (tc_prepare,
 * about 1 s) after the checks of tirecasadi.tire (schema bounds, physical ranges, the
 * geometric conditions, the standing-wave floor).
 *
 * Sizes and value references come from tirecasadi_fmu_config.h, written by
 * tirecasadi.fmu.build_fmu from the same lists as modelDescription.xml.  No globals: every
 * instance owns its memory (allocated through the importer's callbacks).
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "tc_ring.h"
#include "tirecasadi.h"
#include "tirecasadi_fmu_config.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

typedef enum { ST_INSTANTIATED, ST_INIT, ST_STEP, ST_EVENT, ST_CONT, ST_TERMINATED, ST_ERROR } fmu_state;
static const char *const STATE_NAME[] = {"instantiated", "initialization mode", "step mode", "event mode",
                                         "continuous-time mode", "terminated", "error"};
#define M_INSTANTIATED (1 << ST_INSTANTIATED)
#define M_INIT (1 << ST_INIT)
#define M_STEP (1 << ST_STEP)    /* co-simulation */
#define M_EVENT (1 << ST_EVENT)  /* model exchange */
#define M_CONT (1 << ST_CONT)    /* model exchange */
#define M_RUN (M_STEP | M_EVENT | M_CONT)
#define M_TERMINATED (1 << ST_TERMINATED)
#define M_ERROR (1 << ST_ERROR)
#define M_ANY (M_INSTANTIATED | M_INIT | M_RUN | M_TERMINATED | M_ERROR)

enum { CAT_WARNING, CAT_ERROR, CAT_ALL, N_CAT };
static const char *const CATEGORY[N_CAT] = {"logStatusWarning", "logStatusError", "logAll"};

typedef struct {
  fmi2CallbackFunctions cb;
  char *name;
  int log_on[N_CAT];
  fmu_state state;
  fmi2Type type;           /* fmi2CoSimulation or fmi2ModelExchange */
  double time;
  double tire[TC_N_TIRE];  /* the parameters' values (FMI tire.<name>) */
  double in[FMU_N_IN];     /* Fz, gamma, V */
  double out[FMU_N_OUT];   /* the last valid outputs (NaN before the first) */
  int use_deflection;      /* FMI use_deflection_input: the input delta drives the model, not Fz */
  int status;              /* tc_solve's status of the last evaluation */
  int status_out;          /* FMI `status`: = status, but in continuous-time mode the last event's */
  int dirty;               /* inputs or parameters set since the outputs were computed */
  int have_z;
  double z[TC_N_Z];        /* the last converged solution: the next warm start */
#if FMU_BELT_NX > 0
  double u[TC_BELT_NU(FMU_BELT_NX, FMU_BELT_NY)]; /* the weak-form belt's unknowns (tc_solve_belt) */
#endif
  const char *logged_fmt;  /* the message template of the last logged evaluation warning (warn_eval) */
  int lifted;              /* the last step's clipped map carried more than (1 + TC_CLIP_WARN) W */
  double *work;            /* tc_work_size() doubles (tc_belt_work_size with the weak-form belt) */
  double *grid;            /* tc_grid_size() doubles: the floating-up grid (tc_grid_init) */
  double prep_start[TC_N_PREPARED]; /* the resource table (the start values' tire) */
  double prep[TC_N_PREPARED];       /* the prepared tire in use */
} Fmu;

/* ------------------------------------------------------------------ logging */
static void logv(Fmu *c, fmi2Status st, int cat, const char *fmt, va_list ap) {
  if (!c || !c->cb.logger || !c->log_on[cat]) return;
  char buf[1024];
  vsnprintf(buf, sizeof buf, fmt, ap);
  for (char *p = buf; *p; ++p)
    if (*p == '#') *p = ' '; /* '#' starts a variable reference in FMI log messages */
  c->cb.logger(c->cb.componentEnvironment, c->name, st, CATEGORY[cat], "%s", buf);
}

static void info(Fmu *c, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  logv(c, fmi2OK, CAT_ALL, fmt, ap);
  va_end(ap);
}

static fmi2Status warn(Fmu *c, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  logv(c, fmi2Warning, CAT_WARNING, fmt, ap);
  va_end(ap);
  return fmi2Warning;
}

/* fmi2Error: logged, and the instance enters the error state (FMI 2.0: then only fmi2Get*,
 * fmi2Reset and fmi2FreeInstance) */
static fmi2Status fail(Fmu *c, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  logv(c, fmi2Error, CAT_ERROR, fmt, ap);
  va_end(ap);
  c->state = ST_ERROR;
  return fmi2Error;
}

static int allowed(Fmu *c, const char *fn, int mask) {
  if (mask & (1 << c->state)) return 1;
  fail(c, "%s: not allowed in state '%s'", fn, STATE_NAME[c->state]);
  return 0;
}

#define CHECK(fn, mask)                          \
  do {                                           \
    if (!c) return fmi2Error;                    \
    if (!allowed(c, fn, mask)) return fmi2Error; \
  } while (0)

/* ------------------------------------------------------------------ the outputs of a solution */
static int outputs(Fmu *c, const double *op, const double *z, const double *rep, double *out) {
  const double a = c->prep[TC_PREP_TIRE + TC_TIRE_a], b = c->prep[TC_PREP_TIRE + TC_TIRE_b];
  const double cc = a * rep[TC_REPORT_theta0];
  /* moments int int q, int int x q, int int y q (paper frame), in closed form */
  double mom[3], grid[TC_N_GRID_OUT], clipped = NAN;
#if FMU_BELT_NX > 0
  /* the weak-form belt: moments of the reported q by the solve's rule, the one floating-up grid */
  (void)z;
  double mclip[3];
  if (tc_belt_moments(c->prep, op, FMU_BELT_NX, FMU_BELT_NY, FMU_BELT_FOUNDATION, c->u, mom, c->work) != TC_CONVERGED ||
      tc_belt_moments(c->prep, op, FMU_BELT_NX, FMU_BELT_NY, TC_FOUNDATION_TENSIONLESS | (FMU_BELT_FOUNDATION & TC_BELT_FLAGS),
                      c->u, mclip, c->work) !=
          TC_CONVERGED ||
      tc_belt_pressure_grid(c->prep, op, FMU_BELT_NX, FMU_BELT_NY, FMU_BELT_FOUNDATION, c->u, c->grid, grid, NULL,
                            c->work) != TC_CONVERGED)
    return 1;
  clipped = mclip[0] / op[TC_OP_load];
#else
  /* the paper's scheme: the map's extremes from the solution itself (tc_pressure_extrema); where
   * q >= 0 everywhere the clipped map is q, whose load is the closed-form moment (the 24 x 24 rule
   * of tc_clipped_load_fraction is exact there too, to round-off) */
  double ext[TC_N_MAP_EXTREMA];
  if (tc_pressure_moments(c->prep, op, z, mom, c->work) != TC_CONVERGED) return 1;
  if (tc_pressure_extrema(c->prep, op, z, ext, c->work) != TC_CONVERGED) return 1;
  grid[TC_GRID_peak_pressure] = ext[TC_MX_peak_pressure];
  grid[TC_GRID_lifted_area] = ext[TC_MX_lifted_area];
  if (ext[TC_MX_min_pressure] >= 0.0) clipped = mom[0] / op[TC_OP_load];
  else if (tc_clipped_load_fraction(c->prep, op, z, &clipped, c->work) != TC_CONVERGED) return 1;
#endif
  const double W = mom[0], M = mom[1], Y = mom[2];

  out[FMU_OUT_deflection] = rep[TC_REPORT_deflection];
  out[FMU_OUT_Fy] = rep[TC_REPORT_camber_thrust];   /* F_y,ISO = Q_x (tirecasadi/iso.py) */
  out[FMU_OUT_Mx] = -M;                              /* int int Y_ISO q = -int int x q */
  out[FMU_OUT_contact_length] = 2 * cc;
  out[FMU_OUT_contact_width] = b;
  out[FMU_OUT_contact_area] = 2 * b * cc;
  out[FMU_OUT_cop_x] = Y / W;                        /* X_ISO = y */
  out[FMU_OUT_cop_y] = -M / W;                       /* Y_ISO = -x */
  out[FMU_OUT_peak_pressure] = grid[TC_GRID_peak_pressure];
  out[FMU_OUT_lifted_area] = grid[TC_GRID_lifted_area];
  out[FMU_OUT_clipped_load_fraction] = clipped;
  out[FMU_OUT_load] = op[TC_OP_load];
  for (int k = 0; k < FMU_N_REPORT_OUT; ++k) out[FMU_OUT_REPORT0 + k] = rep[FMU_REPORT_INDEX[k]];  /* the schema's */
  for (int k = 0; k < FMU_N_OUT; ++k)
    if (!isfinite(out[k])) return 1;
  return 0;
}

/* ------------------------------------------------------------------ one evaluation */
static double speed_max(const Fmu *c) { return c->prep[TC_PREP_TABLE + TC_TD_speed_max]; }

/* A warning of an evaluation: logged unless the previous evaluation failed the same way (the same
 * message template, e.g. every step of a ramp below the envelope): logged once until the reason
 * changes or an evaluation succeeds (logAll logs every one). */
static fmi2Status warn_eval(Fmu *c, const char *fmt, ...) {
  if (fmt == c->logged_fmt && !c->log_on[CAT_ALL]) return fmi2Warning;
  c->logged_fmt = fmt;
  va_list ap;
  va_start(ap, fmt);
  logv(c, fmi2Warning, CAT_WARNING, fmt, ap);
  va_end(ap);
  return fmi2Warning;
}

/* The envelope of the FMU's solve: the weak-form belt's (the junction's found on the junction:
 * tc_belt_load_range, tc_belt_load_at_deflection) or the paper scheme's */
static int load_range(Fmu *c, const double *op, double *range) {
#if FMU_BELT_NX > 0
  return tc_belt_load_range(c->prep, op, FMU_BELT_NX, FMU_BELT_NY, FMU_BELT_FOUNDATION, range, TC_RESIDUAL_TOL,
                            c->work);
#else
  return load_range(c, op, range);
#endif
}
static int load_at_deflection(Fmu *c, const double *op, double delta, double *Fz) {
#if FMU_BELT_NX > 0
  return tc_belt_load_at_deflection(c->prep, op, FMU_BELT_NX, FMU_BELT_NY, FMU_BELT_FOUNDATION, delta, Fz, NULL,
                                    TC_RESIDUAL_TOL, c->work);
#else
  return tc_load_at_deflection(c->prep, op, delta, Fz, NULL, c->work);
#endif
}

/* Solve at the current inputs.  at_init: a bad input is a warning (the outputs stay NaN; the
 * master may not have connected its signals yet), in a step it is an error. */
static fmi2Status solve_outputs(Fmu *c, int at_init) {
  const double gamma = c->in[FMU_IN_gamma], V = c->in[FMU_IN_V], delta = c->in[FMU_IN_delta];
  double Fz = c->in[FMU_IN_Fz];
  const char *keep = at_init ? "the outputs are NaN (no valid values yet)" : "the outputs keep their last valid values";
  /* the driving input: Fz, or with use_deflection_input the deflection delta */
  const char *drive = c->use_deflection ? "delta" : "Fz", *unit = c->use_deflection ? "m" : "N";
  const double x = c->use_deflection ? delta : Fz;
  c->dirty = 0;
  if (!isfinite(x) || !isfinite(gamma) || !isfinite(V) || !(x > 0.0) || V < 0.0) {
    c->status = TC_BAD_INPUT;
    const char *fmt = "bad input at t = %.9g s: %s = %.9g %s (must be finite and > 0), gamma = %.9g rad (finite), "
                      "V = %.9g m/s (finite, >= 0); status = %d, %s";
    if (at_init) return warn_eval(c, fmt, c->time, drive, x, unit, gamma, V, TC_BAD_INPUT, keep);
    return fail(c, fmt, c->time, drive, x, unit, gamma, V, TC_BAD_INPUT, keep);
  }
  if (fabs(gamma) > TC_CAMBER_MAX) {
    c->status = TC_OUT_OF_RANGE;
    return warn_eval(c, "outside the model's envelope at t = %.9g s: |gamma| = %.6g deg is above %.6g deg; status = %d, %s",
                c->time, fabs(gamma) * 180 / M_PI, TC_CAMBER_MAX * 180 / M_PI, TC_OUT_OF_RANGE, keep);
  }
  if (V > speed_max(c)) {
    c->status = TC_OUT_OF_RANGE;
    return warn_eval(c, "outside the model's envelope at t = %.9g s: V = %.9g m/s is above the model's limit %.9g m/s "
                "(%.2g x the standing-wave onset); status = %d, %s",
                c->time, V, speed_max(c), TC_SPEED_MAX_FRACTION, TC_OUT_OF_RANGE, keep);
  }
  if (c->use_deflection) { /* the load at the deflection (load_at_deflection) */
    const double op1[TC_N_OP] = {1.0, -gamma, V};
    const int sd = load_at_deflection(c, op1, delta, &Fz);
    if (sd == TC_OUT_OF_RANGE) {
      c->status = TC_OUT_OF_RANGE;
      double range[2] = {NAN, NAN};
      load_range(c, op1, range);
      return warn_eval(c, "outside the model's envelope at t = %.9g s: delta = %.9g m is outside the deflections of the "
                       "model's load range [%.6g, %.6g] N at gamma = %.6g deg, V = %.6g m/s; status = %d, %s",
                       c->time, delta, range[0], range[1], gamma * 180 / M_PI, V, TC_OUT_OF_RANGE, keep);
    }
    if (sd != TC_CONVERGED) {
      c->status = TC_NOT_CONVERGED;
      return warn_eval(c, "the load at delta = %.9g m could not be found at t = %.9g s (gamma = %.6g deg, V = %.6g m/s; "
                       "load_at_deflection status %d); status = %d, %s",
                       delta, c->time, gamma * 180 / M_PI, V, sd, TC_NOT_CONVERGED, keep);
    }
  }
  const double op[TC_N_OP] = {Fz, -gamma, V}; /* paper camber alpha = -gamma (ISO inclination) */
  double z[TC_N_Z], rep[TC_N_REPORT];
  tc_stats stats = {0, INFINITY};
  int st = TC_NOT_CONVERGED;
  const int warm = c->have_z, continued = op[TC_OP_camber] != 0.0;
#if FMU_BELT_NX > 0
  /* the weak-form belt: theta0 from (57), then the belt (no start, no continuation) */
  tc_belt_stats bst;
  st = tc_solve_belt(c->prep, op, FMU_BELT_NX, FMU_BELT_NY, FMU_BELT_FOUNDATION, c->u, TC_RESIDUAL_TOL, &bst, rep,
                     c->work);
  stats.residual_norm = bst.residual_norm;
  (void)warm, (void)continued;
  for (int k = 0; k < TC_N_Z; ++k) z[k] = 0.0;
  if (st == TC_NOT_CONVERGED) {   /* load_range tells whether the load has a root in the envelope */
    double range[2] = {NAN, NAN};
    if (load_range(c, op, range) == TC_CONVERGED && (Fz < range[0] || Fz > range[1])) {
      st = TC_OUT_OF_RANGE;
      rep[TC_REPORT_theta0] = NAN;
    }
  }
#else
  /* the library's fallbacks (TC_CONTINUE: a failed warm start retries cold, then the
   * continuations in camber and load), as every entry */
  if (warm) memcpy(z, c->z, sizeof z);
  st = tc_solve(c->prep, op, z, (warm ? TC_WARM : 0) | TC_CONTINUE, TC_RESIDUAL_TOL, TC_MAX_ITER, &stats, rep,
                c->work);
#endif
  if (st == TC_CONVERGED || (st == TC_OUT_OF_RANGE && isfinite(rep[TC_REPORT_theta0]))) { /* a root: the next warm start */
    memcpy(c->z, z, sizeof z);
    c->have_z = 1;
  }
  if (st == TC_OUT_OF_RANGE && !isfinite(rep[TC_REPORT_theta0])) { /* no root inside the envelope */
    c->status = st;
    double range[2] = {NAN, NAN};
    load_range(c, op, range);
    return warn_eval(c, "outside the model's envelope at t = %.9g s: Fz = %.9g N is outside the model's load range "
                "[%.6g, %.6g] N at gamma = %.6g deg, V = %.6g m/s (below it the patch's short side is under %g of "
                "the long side or theta0 under the table's range; above it theta0 is over %g rad); status = %d, %s",
                c->time, Fz, range[0], range[1], gamma * 180 / M_PI, V, TC_SIDE_RATIO_MIN, TC_THETA0_MAX, st, keep);
  }
  if (st == TC_OUT_OF_RANGE) {
    c->status = st;
    const double th = rep[TC_REPORT_theta0], y1 = rep[TC_REPORT_ybar1], y2 = rep[TC_REPORT_ybar2];
    const double lo = c->prep[TC_PREP_TABLE + TC_TD_theta_min], hi = c->prep[TC_PREP_TABLE + TC_TD_theta_max];
    const double ys = y1 < y2 ? y1 : y2, yl = y1 < y2 ? y2 : y1;
    if (!(th >= lo && th <= hi))
      return warn_eval(c, "outside the model's envelope at t = %.9g s (Fz = %.9g N, gamma = %.6g deg, V = %.6g m/s): "
                  "theta0 = %.6g rad is outside the ring table's range [%g, %g] (load too %s); status = %d, %s",
                  c->time, Fz, gamma * 180 / M_PI, V, th, lo, hi, th > hi ? "large" : "small", st, keep);
    return warn_eval(c, "outside the model's envelope at t = %.9g s (Fz = %.9g N, gamma = %.6g deg, V = %.6g m/s): "
                "the patch's short side (%.4g mm) is below %g of the long side (%.4g mm): the load is too small for "
                "this inclination; status = %d, %s",
                c->time, Fz, gamma * 180 / M_PI, V, 1e3 * ys, TC_SIDE_RATIO_MIN, 1e3 * yl, st, keep);
  }
  if (st != TC_CONVERGED) {
    c->status = st == TC_BAD_INPUT ? TC_BAD_INPUT : TC_NOT_CONVERGED;
    if (st == TC_BAD_INPUT && !at_init)
      return fail(c, "tc_solve rejected the input at t = %.9g s (Fz = %.9g N, gamma = %.9g rad, V = %.9g m/s); "
                  "status = %d, %s", c->time, Fz, gamma, V, st, keep);
    return warn_eval(c, "the contact solve did not converge at t = %.9g s (Fz = %.9g N, gamma = %.6g deg, V = %.6g m/s; "
                "residual %.3g; tried: %scold start%s, continuation in load; the load may be outside the model's range, tc.min_load to "
                "the load at theta0 = %g); status = %d, %s",
                c->time, Fz, gamma * 180 / M_PI, V, stats.residual_norm, warm ? "warm start, " : "",
                continued ? ", continuation in camber" : "", TC_THETA0_MAX, c->status, keep);   /* and in load */
  }
  double out[FMU_N_OUT];
  if (outputs(c, op, z, rep, out)) {
    c->status = TC_NOT_CONVERGED;
    return warn_eval(c, "the outputs of a converged point could not be evaluated at t = %.9g s (Fz = %.9g N); "
                "status = %d, %s", c->time, Fz, TC_NOT_CONVERGED, keep);
  }
  memcpy(c->out, out, sizeof out);
  c->status = TC_CONVERGED;
  c->logged_fmt = NULL;
  const int lifted = out[FMU_OUT_clipped_load_fraction] > 1.0 + TC_CLIP_WARN;
  if (lifted != c->lifted)
    info(c, lifted ? "t = %.9g s: the model's q < 0 over part of the patch: the clipped pressure map carries %.4g W "
                     "(clipped_load_fraction; the model's q carries W)"
                   : "t = %.9g s: the clipped pressure map carries %.4g W again (within 1 + %g)",
         c->time, out[FMU_OUT_clipped_load_fraction], TC_CLIP_WARN);
  c->lifted = lifted;
  return fmi2OK;
}

/* solve_outputs, and `status` follows unless in continuous-time mode (model exchange: a discrete
 * output changes at events only; fmi2CompletedIntegratorStep asks for one) */
static fmi2Status evaluate(Fmu *c, int at_init) {
  const fmi2Status st = solve_outputs(c, at_init);
  if (c->state != ST_CONT) c->status_out = c->status;
  return st;
}

/* ------------------------------------------------------------------ parameters and the table */
/* the tire's rules: tc_check_tire (the library's one copy, shared with Python); the message
 * text of each rule here (tirecasadi/rules.py has Python's) */
static fmi2Status check_tire(Fmu *c, const double *t) {
  static const char *const names[TC_N_TIRE] = TC_TIRE_NAMES;
  static const double LO[TC_N_TIRE] = TC_TIRE_RANGE_LO, HI[TC_N_TIRE] = TC_TIRE_RANGE_HI;
  int i = -1;
  double v = NAN;
  const int rule = tc_check_tire(t, TC_TIRE_CHECK_PHYSICAL, &i, &v);
  const char *n = i >= 0 ? names[i] : "";
  switch (rule) {
  case TC_TIRE_RULE_ok: return fmi2OK;
  case TC_TIRE_RULE_bound:
    return fail(c, "parameter tire.%s = %.9g is outside its mathematical bounds (tirecasadi.layout.TIRE) or not "
                "finite", n, v);
  case TC_TIRE_RULE_range:
    return fail(c, "parameter tire.%s = %.9g is outside its physical range [%g, %g] (tirecasadi.layout.TIRE_RANGE)",
                n, v, LO[i], HI[i]);
  case TC_TIRE_RULE_r_C_below_r_D:
    return fail(c, "parameter tire.r_C = %.9g m must be smaller than tire.r_D = %.9g m", t[TC_TIRE_r_C], t[TC_TIRE_r_D]);
  case TC_TIRE_RULE_b_below_a:
    return fail(c, "parameter tire.b = %.9g m must be smaller than the radius tire.a = %.9g m", t[TC_TIRE_b], t[TC_TIRE_a]);
  case TC_TIRE_RULE_cord_fraction:
    return fail(c, "parameters tire.n_c tire.A_c = %.6g m of steel per ply must be less than a ply's thickness "
                "tire.h / 2 = %.6g m", v, t[TC_TIRE_h] / 2);
  case TC_TIRE_RULE_tension:
    return fail(c, "parameter tire.phi_D = %.9g gives a non-positive circumferential tension N_y = %.4g N/m by "
                "eq (37); check tire.phi_D, r_C, r_D, b", t[TC_TIRE_phi_D], v);
  case TC_TIRE_RULE_r_D_inside_a:
    return fail(c, "parameter tire.r_D = %.9g m lies outside the belt radius tire.a = %.9g m", t[TC_TIRE_r_D], t[TC_TIRE_a]);
  case TC_TIRE_RULE_critical_speed:
    return fail(c, "these tire parameters give a standing-wave onset V_c = %.4g m/s, below %g m/s: no useful speed range",
                v, TC_CRITICAL_SPEED_MIN);
  default: return fail(c, "tc_check_tire refused the tire parameters (rule %d)", rule);
  }
}

/* The prepared tire of the current parameters: the resource table if they are its tire's,
 * else a table rebuilt by tc_prepare (the domain of tirecasadi/condensed.py). */
static fmi2Status ensure_prepared(Fmu *c) {
  if (memcmp(c->tire, c->prep + TC_PREP_TIRE, sizeof c->tire) == 0) return fmi2OK;
  if (memcmp(c->tire, c->prep_start + TC_PREP_TIRE, sizeof c->tire) == 0) {
    memcpy(c->prep, c->prep_start, sizeof c->prep);
    c->have_z = 0;
    return fmi2OK;
  }
  if (check_tire(c, c->tire) != fmi2OK) return fmi2Error;
  const int f = (int)c->prep_start[TC_PREP_FORMULATION];
  double domain[TC_N_TABLE_DOMAIN];
  if (tc_table_domain(f, c->tire, domain) != TC_CONVERGED)
    return fail(c, "no ring table domain for these tire parameters (tc_table_domain)");
  info(c, "the tire parameters differ from the resource table's: rebuilding the ring table (tc_prepare, about 1 s)");
  const long long bytes = tc_prepare_work_bytes(FMU_PREPARE_THREADS);
  void *work = bytes > 0 ? c->cb.allocateMemory((size_t)bytes, 1) : NULL;
  if (!work) return fail(c, "out of memory for the ring table build (%lld bytes)", bytes);
  double *prep = c->cb.allocateMemory(TC_N_PREPARED, sizeof(double));
  if (!prep) {
    c->cb.freeMemory(work);
    return fail(c, "out of memory for the ring table build");
  }
  const int st = tc_prepare(f, c->tire, domain, FMU_PREPARE_THREADS, prep, work);
  c->cb.freeMemory(work);
  if (st != TC_CONVERGED) {
    c->cb.freeMemory(prep);
    return fail(c, "ring table build failed for these tire parameters (tc_prepare status %d): the free belt's "
                "response Q(theta0, V) has a singularity (a pole) in the table's domain, or a node's ring solve "
                "failed (docs/model.md, Readings: the table check)", st);
  }
  memcpy(c->prep, prep, sizeof c->prep);
  c->cb.freeMemory(prep);
  c->have_z = 0;
  info(c, "ring table rebuilt: theta0 in [%g, %g] rad, V <= %.6g m/s", domain[0], domain[1], domain[2]);
  return fmi2OK;
}

/* ------------------------------------------------------------------ resources */
/* the path of a file:// URI (file:///p, file://localhost/p, file:/p), percent-decoded */
static int uri_path(const char *uri, char *out, size_t n) {
  const char *p = uri;
  if (strncmp(p, "file://localhost/", 17) == 0) p += 16;
  else if (strncmp(p, "file:///", 8) == 0) p += 7;
  else if (strncmp(p, "file:/", 6) == 0) p += 5;
  else return 1;
  size_t k = 0;
  for (; *p; ++p) {
    char ch = *p;
    if (ch == '%' && p[1] && p[2]) {
      char hex[3] = {p[1], p[2], 0};
      char *end;
      long v = strtol(hex, &end, 16);
      if (*end) return 1;
      ch = (char)v;
      p += 2;
    }
    if (k + 1 >= n) return 1;
    out[k++] = ch;
  }
  while (k > 1 && out[k - 1] == '/') --k;
  out[k] = 0;
  return 0;
}

static int read_table(Fmu *c, const char *location) {
  char dir[4096], path[4200];
  if (!location || uri_path(location, dir, sizeof dir)) {
    fail(c, "fmi2Instantiate: fmuResourceLocation '%s' is not a file:// URI", location ? location : "(null)");
    return 1;
  }
  snprintf(path, sizeof path, "%s/%s", dir, FMU_TABLE_FILE);
  FILE *fp = fopen(path, "rb");
  if (!fp) {
    fail(c, "fmi2Instantiate: cannot open the ring table %s", path);
    return 1;
  }
  unsigned char buf[8];
  size_t i = 0;
  for (; i < TC_N_PREPARED && fread(buf, 1, 8, fp) == 8; ++i) { /* little-endian float64 */
    unsigned long long u = 0;
    for (int k = 7; k >= 0; --k) u = (u << 8) | buf[k];
    memcpy(&c->prep_start[i], &u, 8);
  }
  const int extra = fread(buf, 1, 1, fp) != 0;
  fclose(fp);
  if (i != TC_N_PREPARED || extra) {
    fail(c, "fmi2Instantiate: %s does not hold %d doubles (a prepared tire of this library's layout)", path,
         TC_N_PREPARED);
    return 1;
  }
  double tmp[TC_N_PREPARED];
  const int f = (int)c->prep_start[TC_PREP_FORMULATION];
  if (c->prep_start[TC_PREP_FORMULATION] != f ||
      tc_prepare_from_table(f, c->prep_start + TC_PREP_TIRE, c->prep_start + TC_PREP_TABLE, tmp) != TC_CONVERGED) {
    fail(c, "fmi2Instantiate: %s is not a valid prepared tire", path);
    return 1;
  }
  return 0;
}

/* ------------------------------------------------------------------ FMI: common functions */
const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

static void start_values(Fmu *c) {
  static const double in0[FMU_N_IN] = FMU_IN_START;
  memcpy(c->in, in0, sizeof c->in);
  memcpy(c->prep, c->prep_start, sizeof c->prep);
  memcpy(c->tire, c->prep_start + TC_PREP_TIRE, sizeof c->tire);
  for (int k = 0; k < FMU_N_OUT; ++k) c->out[k] = NAN;
  c->status = c->status_out = FMU_STATUS_NONE; /* no evaluation yet */
  c->use_deflection = 0;
  c->dirty = 1;
  c->have_z = 0;
  c->lifted = 0;
  c->logged_fmt = NULL;
  c->time = 0.0;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn) {
  (void)visible;
  if (!functions || !functions->allocateMemory || !functions->freeMemory) return NULL;
  Fmu *c = functions->allocateMemory(1, sizeof(Fmu));
  if (!c) return NULL;
  c->cb = *functions;
  c->log_on[CAT_WARNING] = c->log_on[CAT_ERROR] = 1; /* warnings and errors are always logged */
  c->log_on[CAT_ALL] = loggingOn ? 1 : 0;
  const char *name = instanceName ? instanceName : FMU_MODEL_IDENTIFIER;
  c->name = functions->allocateMemory(strlen(name) + 1, 1);
  if (c->name) strcpy(c->name, name);
  c->state = ST_INSTANTIATED;
#if FMU_BELT_NX > 0
  const long long nw = tc_belt_work_size(FMU_BELT_NX, FMU_BELT_NY);
#else
  const long long nw = tc_work_size();
#endif
  c->work = nw > 0 ? functions->allocateMemory((size_t)nw, sizeof(double)) : NULL;
  c->grid = functions->allocateMemory((size_t)tc_grid_size(), sizeof(double));
  int bad = !c->name || !c->work || !c->grid;
  if (bad) fail(c, "fmi2Instantiate: out of memory");
  if (!bad && fmuType != fmi2CoSimulation && fmuType != fmi2ModelExchange) {
    fail(c, "fmi2Instantiate: unknown fmuType %d (fmi2ModelExchange or fmi2CoSimulation)", (int)fmuType);
    bad = 1;
  }
  c->type = fmuType;
  if (!bad && (!fmuGUID || strcmp(fmuGUID, FMU_GUID) != 0)) {
    fail(c, "fmi2Instantiate: GUID %s does not match this FMU's %s", fmuGUID ? fmuGUID : "(null)", FMU_GUID);
    bad = 1;
  }
  if (!bad) bad = read_table(c, fmuResourceLocation);
  if (!bad && tc_grid_init(c->grid, TC_GRID_CHECK_TOL) != TC_CONVERGED) {
    fail(c, "fmi2Instantiate: tc_grid_init failed");
    bad = 1;
  }
  if (bad) {
    if (c->grid) functions->freeMemory(c->grid);
    if (c->work) functions->freeMemory(c->work);
    if (c->name) functions->freeMemory(c->name);
    functions->freeMemory(c);
    return NULL;
  }
  start_values(c);
  info(c, "instantiated: %s", FMU_DESCRIPTION);
  return c;
}

void fmi2FreeInstance(fmi2Component comp) {
  Fmu *c = comp;
  if (!c) return;
  fmi2CallbackFreeMemory freemem = c->cb.freeMemory;
  if (c->grid) freemem(c->grid);
  if (c->work) freemem(c->work);
  if (c->name) freemem(c->name);
  freemem(c);
}

fmi2Status fmi2SetDebugLogging(fmi2Component comp, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
  Fmu *c = comp;
  CHECK("fmi2SetDebugLogging", M_ANY);
  if (nCategories == 0) {
    for (int k = 0; k < N_CAT; ++k) c->log_on[k] = loggingOn ? 1 : 0;
    return fmi2OK;
  }
  for (size_t i = 0; i < nCategories; ++i) {
    int found = 0;
    for (int k = 0; k < N_CAT; ++k)
      if (categories[i] && strcmp(categories[i], CATEGORY[k]) == 0) {
        c->log_on[k] = loggingOn ? 1 : 0;
        found = 1;
      }
    if (!found)
      return fail(c, "fmi2SetDebugLogging: unknown log category '%s' (logStatusWarning, logStatusError, logAll)",
                  categories[i] ? categories[i] : "(null)");
  }
  return fmi2OK;
}

fmi2Status fmi2SetupExperiment(fmi2Component comp, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
  Fmu *c = comp;
  (void)toleranceDefined, (void)tolerance, (void)stopTimeDefined, (void)stopTime;
  CHECK("fmi2SetupExperiment", M_INSTANTIATED);
  c->time = startTime;
  return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component comp) {
  Fmu *c = comp;
  CHECK("fmi2EnterInitializationMode", M_INSTANTIATED);
  c->state = ST_INIT;
  return fmi2OK;
}

/* the outputs at the initial inputs and parameters (the table rebuilt first if they changed) */
static fmi2Status init_outputs(Fmu *c) {
  if (ensure_prepared(c) != fmi2OK) return fmi2Error;
  return c->dirty ? evaluate(c, 1) : fmi2OK;
}

/* the outputs at the current inputs (direct feedthrough): evaluated if an input or parameter
 * changed since the last evaluation */
static fmi2Status refresh(Fmu *c) {
  const fmi2Status held = c->status == TC_CONVERGED ? fmi2OK : fmi2Warning; /* held or NaN outputs */
  if (c->state == ST_INIT) return c->dirty ? init_outputs(c) : held;
  if (!((1 << c->state) & M_RUN)) return fmi2OK;
  /* a bad input kept from initialization is an error from the first evaluation after it */
  return c->dirty || c->status == TC_BAD_INPUT ? evaluate(c, 0) : held;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component comp) {
  Fmu *c = comp;
  CHECK("fmi2ExitInitializationMode", M_INIT);
  const fmi2Status st = init_outputs(c);
  if (st == fmi2Error) return st;
  c->state = c->type == fmi2CoSimulation ? ST_STEP : ST_EVENT;
  return st;
}

fmi2Status fmi2Terminate(fmi2Component comp) {
  Fmu *c = comp;
  CHECK("fmi2Terminate", M_RUN);
  c->state = ST_TERMINATED;
  return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component comp) {
  Fmu *c = comp;
  CHECK("fmi2Reset", M_ANY);
  start_values(c);
  c->state = ST_INSTANTIATED;
  return fmi2OK;
}

/* ------------------------------------------------------------------ get and set */
static int in_block(fmi2ValueReference r, unsigned base, unsigned n) { return r >= base && r - base < n; }

fmi2Status fmi2GetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
  Fmu *c = comp;
  CHECK("fmi2GetReal", M_ANY);
  if (nvr > 0 && (!vr || !value)) return fail(c, "fmi2GetReal: NULL arguments");
  fmi2Status status = fmi2OK;
  for (size_t i = 0; i < nvr; ++i) {
    const fmi2ValueReference r = vr[i];
    if (in_block(r, FMU_VR_IN0, FMU_N_IN)) {
      value[i] = c->in[r - FMU_VR_IN0];
    } else if (in_block(r, FMU_VR_OUT0, FMU_N_OUT)) {
      const fmi2Status st = refresh(c); /* computed on demand */
      if (st == fmi2Error) return st;
      if (st > status) status = st;
      value[i] = c->out[r - FMU_VR_OUT0];
    } else if (in_block(r, FMU_VR_TIRE0, TC_N_TIRE)) {
      value[i] = c->tire[r - FMU_VR_TIRE0];
    } else {
      return fail(c, "fmi2GetReal: unknown value reference %u", r);
    }
  }
  return status;
}

fmi2Status fmi2GetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
  Fmu *c = comp;
  CHECK("fmi2GetInteger", M_ANY);
  if (nvr > 0 && (!vr || !value)) return fail(c, "fmi2GetInteger: NULL arguments");
  for (size_t i = 0; i < nvr; ++i) {
    if (vr[i] != FMU_VR_STATUS) return fail(c, "fmi2GetInteger: unknown value reference %u", vr[i]);
    if (refresh(c) == fmi2Error) return fmi2Error; /* a failed evaluation's warning: `status` says it */
    value[i] = c->status_out;
  }
  return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
  Fmu *c = comp;
  CHECK("fmi2GetBoolean", M_ANY);
  if (nvr > 0 && (!vr || !value)) return fail(c, "fmi2GetBoolean: NULL arguments");
  for (size_t i = 0; i < nvr; ++i) {
    if (vr[i] != FMU_VR_USE_DEFLECTION) return fail(c, "fmi2GetBoolean: unknown value reference %u", vr[i]);
    value[i] = c->use_deflection ? fmi2True : fmi2False;
  }
  return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2String value[]) {
  Fmu *c = comp;
  (void)vr, (void)value;
  CHECK("fmi2GetString", M_ANY);
  return nvr ? fail(c, "fmi2GetString: this FMU has no String variables") : fmi2OK;
}

/* a derived tire parameter that this FMU's tire does not override: a calculatedParameter */
static int calculated(int k) {
  for (int d = 0; d < TC_N_DERIVED; ++d)
    if (FMU_DERIVED_TIRE[d] == k) return !FMU_DERIVED_OVERRIDE[d];
  return 0;
}

fmi2Status fmi2SetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
  Fmu *c = comp;
  static const char *const names[TC_N_TIRE] = TC_TIRE_NAMES;
  int tire_set = 0;
  CHECK("fmi2SetReal", M_INSTANTIATED | M_INIT | M_RUN);
  if (nvr > 0 && (!vr || !value)) return fail(c, "fmi2SetReal: NULL arguments");
  for (size_t i = 0; i < nvr; ++i) {
    const fmi2ValueReference r = vr[i];
    if (in_block(r, FMU_VR_IN0, FMU_N_IN)) {
      if (c->in[r - FMU_VR_IN0] != value[i]) c->dirty = 1;
      c->in[r - FMU_VR_IN0] = value[i];
    } else if (in_block(r, FMU_VR_TIRE0, TC_N_TIRE)) {
      if ((1 << c->state) & M_RUN)
        return fail(c, "fmi2SetReal: tire.%s is a fixed parameter: set it before fmi2ExitInitializationMode",
                    names[r - FMU_VR_TIRE0]);
      if (calculated(r - FMU_VR_TIRE0))
        return fail(c, "fmi2SetReal: tire.%s is a calculated parameter (derived from its sources, "
                    "tirecasadi.layout.DERIVED): set its sources instead", names[r - FMU_VR_TIRE0]);
      if (memcmp(&c->tire[r - FMU_VR_TIRE0], &value[i], sizeof(double)) != 0) c->dirty = tire_set = 1;
      c->tire[r - FMU_VR_TIRE0] = value[i];
    } else if (in_block(r, FMU_VR_OUT0, FMU_N_OUT)) {
      return fail(c, "fmi2SetReal: value reference %u is an output", r);
    } else {
      return fail(c, "fmi2SetReal: unknown value reference %u", r);
    }
  }
  /* the calculated parameters follow their sources (a non-finite source leaves them; check_tire
   * then names the source) */
  if (tire_set) tc_tire_derived(c->tire, FMU_DERIVED_OVERRIDE, c->tire, c->work);
  return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
  Fmu *c = comp;
  (void)vr, (void)value;
  CHECK("fmi2SetInteger", M_INSTANTIATED | M_INIT | M_RUN);
  return nvr ? fail(c, "fmi2SetInteger: the only Integer variable, status, is an output") : fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[]) {
  Fmu *c = comp;
  CHECK("fmi2SetBoolean", M_INSTANTIATED | M_INIT | M_RUN);
  if (nvr > 0 && (!vr || !value)) return fail(c, "fmi2SetBoolean: NULL arguments");
  for (size_t i = 0; i < nvr; ++i) {
    if (vr[i] != FMU_VR_USE_DEFLECTION) return fail(c, "fmi2SetBoolean: unknown value reference %u", vr[i]);
    if ((1 << c->state) & M_RUN)
      return fail(c, "fmi2SetBoolean: use_deflection_input is a fixed parameter: set it before "
                  "fmi2ExitInitializationMode");
    const int v = value[i] != fmi2False;
    if (v != c->use_deflection) c->dirty = 1;
    c->use_deflection = v;
  }
  return fmi2OK;
}

fmi2Status fmi2SetString(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[]) {
  Fmu *c = comp;
  (void)vr, (void)value;
  CHECK("fmi2SetString", M_INSTANTIATED | M_INIT | M_RUN);
  return nvr ? fail(c, "fmi2SetString: this FMU has no String variables") : fmi2OK;
}

/* ------------------------------------------------------------------ not supported (capabilities false) */
static fmi2Status unsupported(fmi2Component comp, const char *fn, const char *why) {
  Fmu *c = comp;
  if (!c) return fmi2Error;
  return fail(c, "%s: not supported (%s)", fn, why);
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s) {
  (void)s;
  return unsupported(c, "fmi2GetFMUstate", "canGetAndSetFMUstate is false");
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) {
  (void)s;
  return unsupported(c, "fmi2SetFMUstate", "canGetAndSetFMUstate is false");
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s) {
  (void)s;
  return unsupported(c, "fmi2FreeFMUstate", "canGetAndSetFMUstate is false");
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) {
  (void)s, (void)n;
  return unsupported(c, "fmi2SerializedFMUstateSize", "canSerializeFMUstate is false");
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) {
  (void)s, (void)b, (void)n;
  return unsupported(c, "fmi2SerializeFMUstate", "canSerializeFMUstate is false");
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s) {
  (void)s, (void)b, (void)n;
  return unsupported(c, "fmi2DeSerializeFMUstate", "canSerializeFMUstate is false");
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                        const fmi2ValueReference z[], size_t nz, const fmi2Real du[], fmi2Real dz[]) {
  (void)u, (void)nu, (void)z, (void)nz, (void)du, (void)dz;
  return unsupported(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative is false");
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[]) {
  (void)vr, (void)nvr, (void)order, (void)value;
  return unsupported(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs is false");
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[]) {
  (void)vr, (void)nvr, (void)order, (void)value;
  return unsupported(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder is 0");
}
fmi2Status fmi2CancelStep(fmi2Component c) {
  return unsupported(c, "fmi2CancelStep", "canRunAsynchronuously is false: doStep never returns fmi2Pending");
}

/* ------------------------------------------------------------------ co-simulation */
fmi2Status fmi2DoStep(fmi2Component comp, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
  Fmu *c = comp;
  (void)noSetFMUStatePriorToCurrentPoint;
  if (c && c->type != fmi2CoSimulation) return fail(c, "fmi2DoStep: this instance is model exchange");
  CHECK("fmi2DoStep", M_STEP);
  if (!isfinite(currentCommunicationPoint) || !isfinite(communicationStepSize) || communicationStepSize < 0.0)
    return fail(c, "fmi2DoStep: bad communication point %g or step size %g", currentCommunicationPoint,
                communicationStepSize);
  c->time = currentCommunicationPoint;
  /* the steady solution at the inputs held over [t, t + h]: the outputs at t + h (nothing to do if
   * neither the inputs nor the result's validity changed) */
  const fmi2Status st = (c->dirty || c->status != TC_CONVERGED) ? evaluate(c, 0) : fmi2OK;
  if (st != fmi2Error) c->time = currentCommunicationPoint + communicationStepSize;
  return st;
}

fmi2Status fmi2GetStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Status *value) {
  Fmu *c = comp;
  (void)s, (void)value;
  CHECK("fmi2GetStatus", M_ANY);
  return fmi2Discard; /* fmi2DoStepStatus: only for asynchronous steps (none here) */
}

fmi2Status fmi2GetRealStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Real *value) {
  Fmu *c = comp;
  CHECK("fmi2GetRealStatus", M_ANY);
  if (s == fmi2LastSuccessfulTime && value) {
    *value = c->time;
    return fmi2OK;
  }
  return fmi2Discard;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Integer *value) {
  Fmu *c = comp;
  (void)s, (void)value;
  CHECK("fmi2GetIntegerStatus", M_ANY);
  return fmi2Discard;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Boolean *value) {
  Fmu *c = comp;
  CHECK("fmi2GetBooleanStatus", M_ANY);
  if (s == fmi2Terminated && value) {
    *value = fmi2False; /* the FMU never asks to end the simulation */
    return fmi2OK;
  }
  return fmi2Discard;
}

fmi2Status fmi2GetStringStatus(fmi2Component comp, const fmi2StatusKind s, fmi2String *value) {
  Fmu *c = comp;
  (void)s, (void)value;
  CHECK("fmi2GetStringStatus", M_ANY);
  return fmi2Discard;
}

/* ------------------------------------------------------------------ model exchange (no states) */
#define CHECK_ME(fn, mask)                                                              \
  do {                                                                                  \
    if (!c) return fmi2Error;                                                           \
    if (c->type != fmi2ModelExchange) return fail(c, "%s: this instance is co-simulation", fn); \
    if (!allowed(c, fn, mask)) return fmi2Error;                                        \
  } while (0)

/* the vectors of states, derivatives and event indicators have no element */
static fmi2Status none(Fmu *c, const char *fn, const char *what, size_t n) {
  return n == 0 ? fmi2OK : fail(c, "%s: the model has no %s (n = 0), got n = %zu", fn, what, n);
}

fmi2Status fmi2EnterEventMode(fmi2Component comp) {
  Fmu *c = comp;
  CHECK_ME("fmi2EnterEventMode", M_EVENT | M_CONT);
  c->state = ST_EVENT;
  return fmi2OK;
}

fmi2Status fmi2NewDiscreteStates(fmi2Component comp, fmi2EventInfo *info) {
  Fmu *c = comp;
  CHECK_ME("fmi2NewDiscreteStates", M_EVENT);
  if (!info) return fail(c, "fmi2NewDiscreteStates: NULL eventInfo");
  const fmi2Status st = refresh(c);
  if (st == fmi2Error) return st;
  c->status_out = c->status; /* the event takes the evaluation's status */
  info->newDiscreteStatesNeeded = fmi2False;
  info->terminateSimulation = fmi2False;
  info->nominalsOfContinuousStatesChanged = fmi2False;
  info->valuesOfContinuousStatesChanged = fmi2False;
  info->nextEventTimeDefined = fmi2False;
  info->nextEventTime = 0.0;
  return st;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component comp) {
  Fmu *c = comp;
  CHECK_ME("fmi2EnterContinuousTimeMode", M_EVENT);
  c->state = ST_CONT;
  return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component comp, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode, fmi2Boolean *terminateSimulation) {
  Fmu *c = comp;
  (void)noSetFMUStatePriorToCurrentPoint;
  CHECK_ME("fmi2CompletedIntegratorStep", M_CONT);
  if (!enterEventMode || !terminateSimulation) return fail(c, "fmi2CompletedIntegratorStep: NULL arguments");
  const fmi2Status st = refresh(c);
  if (st == fmi2Error) return st;
  *enterEventMode = c->status != c->status_out ? fmi2True : fmi2False; /* a step event: `status` changes */
  *terminateSimulation = fmi2False;
  return st;
}

fmi2Status fmi2SetTime(fmi2Component comp, fmi2Real time) {
  Fmu *c = comp;
  CHECK_ME("fmi2SetTime", M_EVENT | M_CONT);
  if (!isfinite(time)) return fail(c, "fmi2SetTime: time %g is not finite", time);
  c->time = time;
  return fmi2OK;
}

fmi2Status fmi2SetContinuousStates(fmi2Component comp, const fmi2Real x[], size_t nx) {
  Fmu *c = comp;
  (void)x;
  CHECK_ME("fmi2SetContinuousStates", M_CONT);
  return none(c, "fmi2SetContinuousStates", "continuous states", nx);
}

#define M_ME_GET (M_INIT | M_EVENT | M_CONT | M_TERMINATED | M_ERROR)

fmi2Status fmi2GetDerivatives(fmi2Component comp, fmi2Real derivatives[], size_t nx) {
  Fmu *c = comp;
  (void)derivatives;
  CHECK_ME("fmi2GetDerivatives", M_ME_GET);
  return none(c, "fmi2GetDerivatives", "continuous states", nx);
}

fmi2Status fmi2GetEventIndicators(fmi2Component comp, fmi2Real eventIndicators[], size_t ni) {
  Fmu *c = comp;
  (void)eventIndicators;
  CHECK_ME("fmi2GetEventIndicators", M_ME_GET);
  return none(c, "fmi2GetEventIndicators", "event indicators", ni);
}

fmi2Status fmi2GetContinuousStates(fmi2Component comp, fmi2Real x[], size_t nx) {
  Fmu *c = comp;
  (void)x;
  CHECK_ME("fmi2GetContinuousStates", M_ME_GET);
  return none(c, "fmi2GetContinuousStates", "continuous states", nx);
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component comp, fmi2Real x_nominal[], size_t nx) {
  Fmu *c = comp;
  (void)x_nominal;
  CHECK_ME("fmi2GetNominalsOfContinuousStates", M_ME_GET);
  return none(c, "fmi2GetNominalsOfContinuousStates", "continuous states", nx);
}
