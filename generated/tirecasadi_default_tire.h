/* GENERATED FILE - DO NOT EDIT. Written by derive/generate.py (derive/casadi_c.py) from tirecasadi/data/175SR14.toml: the default tire's parameters in the order of the solver. */
#ifndef TIRECASADI_DEFAULT_TIRE_H
#define TIRECASADI_DEFAULT_TIRE_H
/* a, b, p, r_C, r_D, phi_D, D_x, D_z, Gamma, I, rho, K_r0, kappa_r, xi_s, K_t, K_s, D_xx, D_yy, D_xy, D_ss, h, E_m, alpha0, K_m, C_m, G, H */
static const double TC_DEFAULT_TIRE[] = {
    0.305,  /* a */
    0.12,  /* b */
    180000.0,  /* p */
    0.245,  /* r_C */
    0.3,  /* r_D */
    1.134,  /* phi_D */
    1.338,  /* D_x */
    1570.0,  /* D_z */
    30.0,  /* Gamma */
    0.001728,  /* I */
    12.0,  /* rho */
    500000.0,  /* K_r0 */
    0.5,  /* kappa_r */
    0.02,  /* xi_s */
    817500.0,  /* K_t */
    150000.0,  /* K_s */
    300.0,  /* D_xx */
    11.15,  /* D_yy */
    37.0,  /* D_xy */
    43.0,  /* D_ss */
    0.0018,  /* h */
    120000000.0,  /* E_m */
    0.349,  /* alpha0 */
    600000000.0,  /* K_m */
    100000.0,  /* C_m */
    1000000.0,  /* G */
    0.01,  /* H */
};
#endif
