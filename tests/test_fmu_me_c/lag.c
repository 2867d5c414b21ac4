/* First-order lag: x' = (u - x) / tau with the input u (held by a master between its
 * communication points), output x. */
#include "fmume.h"

const char *const MODEL_GUID = "{8c4e4b1a-2f6e-4a35-9d0b-6e1f0c2a3b08}";
enum { X, DER_X, U, TAU, NR };
const size_t MODEL_NR = NR;
const double MODEL_START[] = {0.0, 0.0, 0.0, 0.5};
const size_t MODEL_NX = 1;
const fmi2ValueReference MODEL_X[] = {X};
const size_t MODEL_NZ = 0;

void model_derivatives(const Inst *m, double *dx) { dx[0] = (m->r[U] - m->r[X]) / m->r[TAU]; }
void model_compute(Inst *m) { model_derivatives(m, &m->r[DER_X]); }
void model_indicators(const Inst *m, double *z) { (void)m; (void)z; }
void model_initialize(Inst *m) { (void)m; }
void model_event(Inst *m, fmi2EventInfo *info) { (void)m; (void)info; }
