/* examples/embed_c/main.c - tirecasadi from C, with no Python and no CasADi runtime.
 *
 * Uses only the hand-written API tirecasadi.h (caller-owned memory, int status) over the
 * CasADi-generated C, and the default tire's parameters (generated from the TOML file).
 * Solves the paper's worked example W = 4 kN, camber 2 deg, V = 60 km/h and prints the
 * outputs and the contact pressure at a few points, with 17 significant digits.
 *
 * Build and run: make embed-example
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tirecasadi.h"
#include "tirecasadi_default_tire.h"

static const char *REPORT[] = {"theta0", "omega1", "omega2", "a0", "a1", "a2", "a3", "a4", "a5",
                               "deflection", "camber_thrust", "ybar1", "ybar2", "beta", "zeta",
                               "shear", "torque", "moment"};

int main(int argc, char **argv) {
  double load = 4000.0, camber_deg = 2.0, speed_kmh = 60.0;
  if (argc == 4) {
    load = atof(argv[1]);
    camber_deg = atof(argv[2]);
    speed_kmh = atof(argv[3]);
  }
  const int np = tc_n_params(), nt = tc_n_tire_params(), nu = tc_n_unknowns(), nr = tc_n_report();
  double *params = malloc(sizeof(double) * np);
  double *z = malloc(sizeof(double) * nu);
  double *report = malloc(sizeof(double) * nr);
  double *work = malloc(sizeof(double) * tc_work_size());
  if (!params || !z || !report || !work) return 3;
  memcpy(params, TC_DEFAULT_TIRE, sizeof(double) * nt);
  params[nt] = load;
  params[nt + 1] = camber_deg * M_PI / 180.0;
  params[nt + 2] = speed_kmh / 3.6;

  double rn;
  int iters;
  if (tc_initial_guess(params, z) != TC_CONVERGED) return 2;
  int status = tc_solve(TC_CONSISTENT, params, z, 1e-10, 30, &rn, &iters, NULL, work);
  printf("status %d\niterations %d\nresidual_norm %.17g\n", status, iters, rn);
  if (status != TC_CONVERGED) return 1;
  if (tc_report(TC_CONSISTENT, params, z, report, work) != TC_CONVERGED) return 2;
  for (int i = 0; i < nr; ++i) printf("%s %.17g\n", REPORT[i], report[i]);

  const double xs[4] = {-0.0415, -0.015, 0.015, 0.0415};
  double x[12], y[12], q[12];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) {
      x[3 * i + j] = xs[i];
      y[3 * i + j] = (j - 1) * 0.03;
    }
  if (tc_pressure(TC_CONSISTENT, params, z, 12, x, y, 0, q, work) != TC_CONVERGED) return 2;
  for (int i = 0; i < 12; ++i) printf("pressure %.17g %.17g %.17g\n", x[i], y[i], q[i]);
  free(params);
  free(z);
  free(report);
  free(work);
  return 0;
}
