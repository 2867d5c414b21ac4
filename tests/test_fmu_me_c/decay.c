/* Decay: x' = -k x + q x^2, x(0) = x0; with q = 0, x(t) = x0 exp(-k t). After t = nan_at the
 * derivative is NaN (a model error the master must name). With k = 0, q = 1, x0 = 1, x(t) =
 * 1 / (1 - t) blows up at t = 1, where a variable-step solver cannot proceed. */
#include "fmume.h"
#include <math.h>

const char *const MODEL_GUID = "{8c4e4b1a-2f6e-4a35-9d0b-6e1f0c2a3b01}";
enum { X, DER_X, K, NAN_AT, Q, NR };
const size_t MODEL_NR = NR;
const double MODEL_START[] = {1.0, -1.0, 1.0, 1e300, 0.0};
const size_t MODEL_NX = 1;
const fmi2ValueReference MODEL_X[] = {X};
const size_t MODEL_NZ = 0;

void model_derivatives(const Inst *m, double *dx) {
    dx[0] = m->time > m->r[NAN_AT] ? NAN : -m->r[K] * m->r[X] + m->r[Q] * m->r[X] * m->r[X];
}
void model_compute(Inst *m) { model_derivatives(m, &m->r[DER_X]); }
void model_indicators(const Inst *m, double *z) { (void)m; (void)z; }
void model_initialize(Inst *m) { (void)m; }
void model_event(Inst *m, fmi2EventInfo *info) { (void)m; (void)info; }
