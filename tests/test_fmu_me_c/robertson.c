/* Robertson's stiff chemical kinetics: y1' = -0.04 y1 + 1e4 y2 y3,
 * y2' = 0.04 y1 - 1e4 y2 y3 - 3e7 y2^2, y3' = 3e7 y2^2, y(0) = (1, 0, 0). */
#include "fmume.h"

const char *const MODEL_GUID = "{8c4e4b1a-2f6e-4a35-9d0b-6e1f0c2a3b04}";
enum { Y1, Y2, Y3, D1, D2, D3, NR };
const size_t MODEL_NR = NR;
const double MODEL_START[] = {1.0, 0.0, 0.0, 0.0, 0.0, 0.0};
const size_t MODEL_NX = 3;
const fmi2ValueReference MODEL_X[] = {Y1, Y2, Y3};
const size_t MODEL_NZ = 0;

void model_derivatives(const Inst *m, double *dx) {
    const double *y = m->r;
    dx[0] = -0.04 * y[Y1] + 1e4 * y[Y2] * y[Y3];
    dx[2] = 3e7 * y[Y2] * y[Y2];
    dx[1] = -dx[0] - dx[2];
}
void model_compute(Inst *m) { model_derivatives(m, &m->r[D1]); }
void model_indicators(const Inst *m, double *z) { (void)m; (void)z; }
void model_initialize(Inst *m) { (void)m; }
void model_event(Inst *m, fmi2EventInfo *info) { (void)m; (void)info; }
