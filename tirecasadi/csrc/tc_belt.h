/* tc_belt.h - the contact belt's internals shared by tc_belt.c (the weak form's assembly and solve)
 * and tc_junction.c (the consistent junction at its ends); not part of the C API. */
#ifndef TC_BELT_H
#define TC_BELT_H

#include "tirecasadi.h"

/* the belt's workspace at basis (nx, ny), laid out in the caller's work (tc_belt.c belt_layout) */
typedef struct {
  int nx, ny, nb, n, mx, ms, npts;
  double *A, *LU, *r, *pts, *chi, *sc, *H, *Wk, *T, *Z, *vphi, *vh, *d, *px, *ry, *hist, *chi0;
  int warm;   /* 1: the solve starts the tensionless active set from chi0 (the junction's nearby solves) */
  int *perm;
} belt_ws;

/* the belt at a setup S (layout BELT_SETUP): bilateral, one linear solve; tensionless, the damped
 * semi-smooth Newton on the rule's points (tc_belt.c) */
int tc__belt_solve(belt_ws *w, const double *S, int foundation, int odd, double *u, double tol,
                   tc_belt_stats *st, double *work);
/* the setup (and the junction's report, if report) at theta0: clamped ends (junction 0, end may be
 * NULL) or the junction with the ring's response at end = (s, m, psi); 0 ok */
int tc__belt_setup_at(const double *prepared, const double *p, double speed, double theta0, const double *end,
                      int junction, double *S, double *report, double *work);
/* the belt's problem at op with tc_solve_belt's checks (tc_belt.c): p, w, the foundation without
 * its flags, whether the odd modes are solved, the junction's start theta0; TC_CONVERGED when set */
int tc__junction_problem(const double *prepared, const double *op, int nx, int ny, int foundation, double tol,
                         belt_ws *w, double *p, int *fnd, int *odd, double *theta0, double *work);
/* the junction's solve from theta0 (tc_junction.c): u, stats, the report; tc_solve_belt's status */
int tc__junction_solve(const double *prepared, const double *p, const double *op, const double *table, belt_ws *w,
                       int fnd, int odd, double theta0, double *u, double tol, tc_belt_stats *stats, double *rep,
                       double *work);

#endif
