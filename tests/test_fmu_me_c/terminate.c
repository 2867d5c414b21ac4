/* x' = 1; the time event at terminate_at sets terminateSimulation. */
#include "fmume.h"

const char *const MODEL_GUID = "{8c4e4b1a-2f6e-4a35-9d0b-6e1f0c2a3b06}";
enum { X, DER_X, AT, NR };
const size_t MODEL_NR = NR;
const double MODEL_START[] = {0.0, 1.0, 0.5};
const size_t MODEL_NX = 1;
const fmi2ValueReference MODEL_X[] = {X};
const size_t MODEL_NZ = 0;

void model_derivatives(const Inst *m, double *dx) { (void)m; dx[0] = 1.0; }
void model_compute(Inst *m) { m->r[DER_X] = 1.0; }
void model_indicators(const Inst *m, double *z) { (void)m; (void)z; }
void model_initialize(Inst *m) { (void)m; }
void model_event(Inst *m, fmi2EventInfo *info) {
    if (m->time >= m->r[AT]) {
        info->terminateSimulation = fmi2True;
        return;
    }
    info->nextEventTimeDefined = fmi2True;
    info->nextEventTime = m->r[AT];
}
