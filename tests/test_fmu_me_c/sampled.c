/* Sampled feedback: x' = u with u := -k x sampled every T seconds (time events through
 * nextEventTime), so x(n T) = x0 (1 - k T)^n and x is linear between the samples. */
#include "fmume.h"

const char *const MODEL_GUID = "{8c4e4b1a-2f6e-4a35-9d0b-6e1f0c2a3b03}";
enum { X, DER_X, U, K, T, NR };
const size_t MODEL_NR = NR;
const double MODEL_START[] = {1.0, 0.0, 0.0, 1.0, 0.1};
const size_t MODEL_NX = 1;
const fmi2ValueReference MODEL_X[] = {X};
const size_t MODEL_NZ = 0;

void model_derivatives(const Inst *m, double *dx) { dx[0] = m->r[U]; }
void model_compute(Inst *m) { m->r[DER_X] = m->r[U]; }
void model_indicators(const Inst *m, double *z) { (void)m; (void)z; }
void model_initialize(Inst *m) { m->counter = 0; }
void model_event(Inst *m, fmi2EventInfo *info) {
    /* Initialization (counter 0) and every time event take one sample. */
    m->r[U] = -m->r[K] * m->r[X];
    m->counter++;
    info->nextEventTimeDefined = fmi2True;
    info->nextEventTime = m->counter * m->r[T];
}
