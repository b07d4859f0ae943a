/* tc_sensitivities.h - exact derivatives of a converged weak-form belt solution in C (issue 21).
 *
 * In the tangent library (libtirecasadi_tangent.so, csrc/tc_belt_tangent.cpp: the belt's own C over
 * dual numbers; built beside libtirecasadi.so when a C++ compiler is found; it needs no C++ runtime).
 * The Python side's tc.sensitivities composes the same tangent (tirecasadi/belt_sensitivity.py).
 *
 * Given tc_solve_belt's converged u at op (the same prepared tire, basis, foundation code), the
 * directional derivatives along n_dir directions (dtire[j] in the tire vector's TC_TIRE_* order, the
 * derived entries as given: to follow a source, include its derived entries' change; dop[j] in
 * TC_OP_* order) of the report (dreport[j][TC_N_REPORT]; a0..a5 NaN: the quintic's slots are not the
 * weak form's), the moments int int q dA, int int x q dA, int int y q dA of the reported map
 * (dmoments[j][3], as tc_belt_moments) and u itself (du[j][TC_BELT_NU(nx, ny)], may be NULL; theta0
 * its last slot).  theta0 from (57) with the clamped ends, the junction's (theta0, s, m, psi) with
 * TC_BELT_JUNCTION: both by the implicit function theorem, every partial derivative exact; Q's theta0
 * and speed derivatives are the table's.
 *
 * Not in C yet: the tire parameters the ring reads (TC_TIRE_RING_READS; their derivatives need the
 * full ring's, which Python's tc.sensitivities takes in process): a direction that moves one is
 * TC_BAD_INPUT.  At camber 0 the junction is even in camber with a kink (docs/model.md,
 * "Sensitivities"): the derivative returned is the one from camber >= 0.
 *
 * work: tc_sensitivities_work_bytes(nx, ny) bytes, caller-owned (any alignment).  Returns TC_CONVERGED,
 * TC_BAD_INPUT (NULL, a formulation other than the consistent one, a non-finite u or op, a ring
 * parameter's direction, a u that is not tc_solve_belt's at op: the belt's solve at u's contact line
 * does not give it back to 1e-8, or the outer rows, (57) or the junction's, do not hold there to
 * 1e-6 of their scales) or TC_NOT_CONVERGED (a kernel, the belt's linear solve or the outer rows'
 * solve failed; a non-finite derivative).
 */
#ifndef TC_SENSITIVITIES_H
#define TC_SENSITIVITIES_H

#ifdef __cplusplus
extern "C" {
#endif

long long tc_sensitivities_work_bytes(int nx, int ny);
int tc_sensitivities(const double *prepared, const double *op, int nx, int ny, int foundation, const double *u,
                     int n_dir, const double *dtire, const double *dop, double *dreport, double *dmoments,
                     double *du, void *work);

#ifdef __cplusplus
}
#endif

#endif
