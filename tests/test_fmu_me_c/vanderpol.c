/* Van der Pol: x0' = x1, x1' = mu (1 - x0^2) x1 - x0, x(0) = (2, 0); stiff for large mu. It
 * provides directional derivatives and counts the Jacobians asked for (jacobians). */
#include "fmume.h"

const char *const MODEL_GUID = "{8c4e4b1a-2f6e-4a35-9d0b-6e1f0c2a3b05}";
enum { X0, X1, D0, D1, MU, JACOBIANS, NR };
const size_t MODEL_NR = NR;
const double MODEL_START[] = {2.0, 0.0, 0.0, 0.0, 1.0, 0.0};
const size_t MODEL_NX = 2;
const fmi2ValueReference MODEL_X[] = {X0, X1};
const size_t MODEL_NZ = 0;

void model_derivatives(const Inst *m, double *dx) {
    dx[0] = m->r[X1];
    dx[1] = m->r[MU] * (1 - m->r[X0] * m->r[X0]) * m->r[X1] - m->r[X0];
}
void model_compute(Inst *m) { model_derivatives(m, &m->r[D0]); }
void model_jacobian(Inst *m, double *J) {
    const double x0 = m->r[X0], x1 = m->r[X1], mu = m->r[MU];
    J[0] = 0;
    J[1] = 1;
    J[2] = -2 * mu * x0 * x1 - 1;
    J[3] = mu * (1 - x0 * x0);
    m->r[JACOBIANS] += 1;
}
void model_indicators(const Inst *m, double *z) { (void)m; (void)z; }
void model_initialize(Inst *m) { (void)m; }
void model_event(Inst *m, fmi2EventInfo *info) { (void)m; (void)info; }
