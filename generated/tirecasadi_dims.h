/* GENERATED FILE - DO NOT EDIT. Written by derive/generate.py (derive/casadi_c.py): sizes of the generated solvers for the hand-written driver tirecasadi/csrc/tirecasadi.c. */
#ifndef TIRECASADI_DIMS_H
#define TIRECASADI_DIMS_H
#define TC_GEN_NODES 240
#define TC_GEN_N_TIRE 27
#define TC_GEN_N_CONTACT 9
#endif
