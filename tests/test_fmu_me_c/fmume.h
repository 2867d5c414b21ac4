/* What the shared Model Exchange code (fmume.c) and one model file (decay.c, ...) share. Every
 * variable is a Real; its value reference is its index in Inst.r. */
#ifndef GOS_FMUME_H
#define GOS_FMUME_H

#include "fmi2me.h"
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>

/* The states of the Model Exchange state machine (FMI 2.0 section 3.2.3). */
typedef enum {
    S_INSTANTIATED, S_INITIALIZATION, S_EVENT, S_CONTINUOUS, S_TERMINATED, S_ERROR
} State;

#define MAX_REALS 16
#define MAX_FUNCTIONS 40

/* The FMI calls on an instance, the instantiate and free functions included; by function
 * (names are the faces' string literals) for the benchmark. */
typedef struct {
    unsigned long total;
    const char *fn_name[MAX_FUNCTIONS];
    unsigned long fn_calls[MAX_FUNCTIONS];
} CallCounts;

typedef struct {
    char *name;
    fmi2CallbackLogger log;
    fmi2ComponentEnvironment env;
    State state;
    double time;
    double r[MAX_REALS];
    int counter; /* free for the model (Sampled: samples taken) */
    CallCounts calls; /* not part of an FMU state: restoring one keeps them */
} Inst;

/* Counts one call of `fn` on m. */
static inline void count_call(Inst *m, const char *fn) {
    m->calls.total++;
    for (size_t i = 0; i < MAX_FUNCTIONS; i++) {
        if (m->calls.fn_name[i] == fn || !m->calls.fn_name[i]) {
            m->calls.fn_name[i] = fn;
            m->calls.fn_calls[i]++;
            return;
        }
    }
}

/* With $GOS_FMU_CALL_COUNTS set to a file, the free function appends "<instance> <calls>" to
 * it, so that a benchmark counts the FMI calls of any importer (tests/bench/bench_me.py); with
 * $GOS_FMU_CALL_TABLE set to a file, it appends "<instance> <function> <calls>" lines. */
static inline void write_call_counts(const Inst *m) {
    const char *path = getenv("GOS_FMU_CALL_COUNTS");
    FILE *f = path && *path ? fopen(path, "a") : NULL;
    if (f) {
        fprintf(f, "%s %lu\n", m->name, m->calls.total + 1);
        fclose(f);
    }
    path = getenv("GOS_FMU_CALL_TABLE");
    f = path && *path ? fopen(path, "a") : NULL;
    if (f) {
        for (size_t i = 0; i < MAX_FUNCTIONS && m->calls.fn_name[i]; i++)
            fprintf(f, "%s %s %lu\n", m->name, m->calls.fn_name[i], m->calls.fn_calls[i]);
        fclose(f);
    }
}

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

/* The index of `vr` in MODEL_X (a state), or -1. */
static inline int state_index(fmi2ValueReference vr) {
    for (size_t i = 0; i < MODEL_NX; i++)
        if (MODEL_X[i] == vr) return (int)i;
    return -1;
}

/* Directional derivatives of the state derivatives with respect to the states (the ME
 * Jacobian of FMI 2.0 section 3.2.2 and FMI 3.0 section 3.2.2: du = J dz); a derivative is
 * named by its own value reference, that of its state plus MODEL_NX (the models that provide
 * a Jacobian declare them so). NULL, or why the request is refused. */
static inline const char *me_directional(Inst *m, const fmi2ValueReference u[], size_t nu,
                                         const fmi2ValueReference z[], size_t nz,
                                         const double dz[], double du[]) {
    if (!model_jacobian) return "not provided";
    double J[MAX_REALS * MAX_REALS];
    model_jacobian(m, J);
    for (size_t i = 0; i < nu; i++) {
        int row = u[i] >= MODEL_NX ? state_index(u[i] - (fmi2ValueReference)MODEL_NX) : -1;
        if (row < 0) return "an unknown is not a derivative";
        du[i] = 0;
        for (size_t j = 0; j < nz; j++) {
            int col = state_index(z[j]);
            if (col < 0) return "a known is not a state";
            du[i] += J[row * MODEL_NX + (size_t)col] * dz[j];
        }
    }
    return NULL;
}

#endif
