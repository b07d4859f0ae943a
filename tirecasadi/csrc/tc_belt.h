/* tc_belt.h - the contact belt's internals shared by tc_belt.c (the weak form's assembly and solve)
 * and tc_junction.c (the consistent junction at its ends); not part of the C API. */
#ifndef TC_BELT_H
#define TC_BELT_H

#include "tirecasadi.h"

/* the belt's workspace at basis (nx, ny), laid out in the caller's work (tc_belt.c belt_layout) */
typedef struct {
  int nx, ny, nb, n, mx, ms, npts;
  double *A, *LU, *r, *pts, *sc, *H, *Wk, *T, *Z, *vphi, *vh, *d, *px, *ry;
  /* the tensionless foundation's contact line (tc_belt.c, "the clipped foundation on the rule's lines"):
   * A0 the matrix with every point in contact; the description A has (the panels' cuts across, ncut of
   * them, the lifted intervals of its nv virtual lines, vseg, from the linear law qA at the rule's
   * points; q0 a solve's start); the rule's tables along s (lts, smps) and across (ltx, smpx); scratch:
   * a virtual line's data (vl), its foundation vectors (F0, F1, G1), the contact patterns met (hist,
   * uint64_t hashes) */
  double *A0, *qA, *q0, *cuts, *vseg, *lts, *smps, *ltx, *smpx, *F0, *F1, *G1, *hist, *vl;
  int ncut, nv;
  int warm;   /* 1: the solve starts the tensionless contact line from q0's (the junction's nearby solves) */
  int *perm;
} belt_ws;

/* the belt at a setup S (layout BELT_SETUP): bilateral, one linear solve; tensionless, the damped
 * Newton with the contact line exact along the rule's lines (tc_belt.c) */
int tc__belt_solve(belt_ws *w, const double *S, int foundation, int odd, double *u, double tol,
                   tc_belt_stats *st, double *work);
/* the last solve's contact line as the next one's start (w->warm) */
void tc__belt_keep_contact(belt_ws *w);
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
