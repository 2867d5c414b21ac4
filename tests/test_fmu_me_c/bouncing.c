/* Bouncing ball: h' = v, v' = -g; when h falls through 0 the ball bounces, v := -e v (a state
 * event on the indicator h). From h0 = 1 the first impact is at sqrt(2 h0 / g), the k-th
 * flight after it lasts 2 e^k v1 / g with v1 = sqrt(2 g h0). */
#include "fmume.h"

const char *const MODEL_GUID = "{8c4e4b1a-2f6e-4a35-9d0b-6e1f0c2a3b02}";
enum { H, V, DER_H, DER_V, G, E, NR };
const size_t MODEL_NR = NR;
const double MODEL_START[] = {1.0, 0.0, 0.0, -9.81, 9.81, 0.7};
const size_t MODEL_NX = 2;
const fmi2ValueReference MODEL_X[] = {H, V};
const size_t MODEL_NZ = 1;

void model_derivatives(const Inst *m, double *dx) {
    dx[0] = m->r[V];
    dx[1] = -m->r[G];
}
void model_compute(Inst *m) {
    m->r[DER_H] = m->r[V];
    m->r[DER_V] = -m->r[G];
}
void model_indicators(const Inst *m, double *z) { z[0] = m->r[H]; }
void model_initialize(Inst *m) { (void)m; }
void model_event(Inst *m, fmi2EventInfo *info) {
    if (m->r[H] <= 0 && m->r[V] < 0) {
        m->r[H] = 0;
        m->r[V] = -m->r[E] * m->r[V];
        info->valuesOfContinuousStatesChanged = fmi2True;
    }
}
