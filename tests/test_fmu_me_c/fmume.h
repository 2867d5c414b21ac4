/* What the shared Model Exchange code (fmume.c) and one model file (decay.c, ...) share. Every
 * variable is a Real; its value reference is its index in Inst.r. */
#ifndef GOS_FMUME_H
#define GOS_FMUME_H

#include "fmi2me.h"
#include <stdbool.h>

/* The states of the Model Exchange state machine (FMI 2.0 section 3.2.3). */
typedef enum {
    S_INSTANTIATED, S_INITIALIZATION, S_EVENT, S_CONTINUOUS, S_TERMINATED, S_ERROR
} State;

#define MAX_REALS 16

typedef struct {
    char *name;
    fmi2CallbackLogger log;
    fmi2ComponentEnvironment env;
    State state;
    double time;
    double r[MAX_REALS];
    int counter; /* free for the model (Sampled: samples taken) */
    unsigned long calls; /* FMI calls on the instance, fmi2Instantiate and fmi2FreeInstance included */
} Inst;

/* Supplied by the model file. */
extern const char *const MODEL_GUID;
extern const size_t MODEL_NR;          /* number of Real variables */
extern const double MODEL_START[];     /* their start values */
extern const size_t MODEL_NX;          /* continuous states */
extern const fmi2ValueReference MODEL_X[]; /* their value references */
extern const size_t MODEL_NZ;          /* event indicators */
/* Derivatives of the states at m->time and m->r. */
void model_derivatives(const Inst *m, double *dx);
/* Event indicators (MODEL_NZ of them). */
void model_indicators(const Inst *m, double *z);
/* Updates the derived variables (derivatives, outputs) before fmi2GetReal. */
void model_compute(Inst *m);
/* Called once at the end of initialization. */
void model_initialize(Inst *m);
/* Optional (weak: a model without it provides no directional derivatives): the Jacobian
 * d(derivative i)/d(state j) into J[i * MODEL_NX + j]; may count its calls in m. */
void model_jacobian(Inst *m, double *J) __attribute__((weak));
/* One fmi2NewDiscreteStates: the model fills *info (zeroed before). */
void model_event(Inst *m, fmi2EventInfo *info);

#endif
