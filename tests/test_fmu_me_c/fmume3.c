/* The FMI 3.0 Model Exchange face of the C test models (decay.c, bouncing.c, ...): the same
 * model code as the FMI 2.0 face (fmume.c), called through the FMI 3.0 ME API. Every call is
 * checked against the FMI 3.0 Model Exchange state machine (FMI 3.0 section 3.2, the table of
 * the functions allowed in each state): a call in a wrong state logs its name and the state
 * and returns fmi3Error, so a master's call sequence is judged by the standard's text.
 * Variables are Float64 only; the other types' get/set exist (the standard's header declares
 * them) and accept no value reference. */
#include "fmume.h"
#include "../test_fmu3_c/fmi3.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The model's instance and the FMI 3.0 logger (Inst first: the model code sees an Inst). */
typedef struct {
    Inst m;
    fmi3LogMessageCallback log;
    fmi3InstanceEnvironment env;
} Inst3;

enum {
    M_INST = 1 << S_INSTANTIATED,
    M_INIT = 1 << S_INITIALIZATION,
    M_EVENT = 1 << S_EVENT,
    M_CONT = 1 << S_CONTINUOUS,
    M_TERM = 1 << S_TERMINATED,
    M_ERR = 1 << S_ERROR,
    M_ANY = M_INST | M_INIT | M_EVENT | M_CONT | M_TERM | M_ERR,
    M_READ = M_INIT | M_EVENT | M_CONT | M_TERM | M_ERR,
    M_WRITE = M_INST | M_INIT | M_EVENT | M_CONT,
};

/* The independent variable of every model description (FMI 3.0 section 2.4.7.4). */
#define TIME_VR 100u

static const char *const STATE_NAMES[] = {
    "Instantiated", "Initialization Mode", "Event Mode", "Continuous-Time Mode", "Terminated",
    "Error",
};

static void log3(const Inst3 *w, fmi3Status s, const char *fmt, const char *a, const char *b) {
    if (!w->log) return;
    char buf[256];
    snprintf(buf, sizeof buf, fmt, a, b);
    w->log(w->env, s, "logStatusError", buf);
}

/* False (and the instance in Error) if `fn` is not allowed in the current state; counted. */
static bool allowed(fmi3Instance c, const char *fn, int mask) {
    Inst3 *w = c;
    if (!w) return false;
    count_call(&w->m, fn);
    if ((1 << w->m.state) & mask) return true;
    log3(w, fmi3Error, "%s: not allowed in %s (FMI 3.0 section 3.2)", fn,
         STATE_NAMES[w->m.state]);
    w->m.state = S_ERROR;
    return false;
}

static fmi3Status fail(fmi3Instance c, const char *fn, const char *why) {
    Inst3 *w = c;
    log3(w, fmi3Error, "%s: %s", fn, why);
    w->m.state = S_ERROR;
    return fmi3Error;
}

static void reset_values(Inst *m) {
    memcpy(m->r, MODEL_START, MODEL_NR * sizeof(double));
    m->time = 0;
    m->counter = 0;
    m->state = S_INSTANTIATED;
}

FMI3_EXPORT const char *fmi3GetVersion(void) { return "3.0"; }

FMI3_EXPORT fmi3Status fmi3SetDebugLogging(fmi3Instance c, fmi3Boolean on, size_t n,
                                           const fmi3String cats[]) {
    (void)on; (void)n; (void)cats;
    return allowed(c, "fmi3SetDebugLogging", M_ANY) ? fmi3OK : fmi3Error;
}

FMI3_EXPORT fmi3Instance fmi3InstantiateModelExchange(
    fmi3String name, fmi3String token, fmi3String resources, fmi3Boolean visible,
    fmi3Boolean logging, fmi3InstanceEnvironment env, fmi3LogMessageCallback logger) {
    (void)resources; (void)visible; (void)logging;
    if (!name || !token) return NULL;
    Inst3 tmp = {.log = logger, .env = env};
    if (strcmp(token, MODEL_GUID) != 0) {
        log3(&tmp, fmi3Error, "fmi3InstantiateModelExchange: wrong instantiationToken %s%s",
             token, "");
        return NULL;
    }
    Inst3 *w = calloc(1, sizeof(Inst3));
    if (!w) return NULL;
    w->m.name = strdup(name);
    w->log = logger;
    w->env = env;
    reset_values(&w->m);
    count_call(&w->m, "fmi3InstantiateModelExchange");
    return w;
}

FMI3_EXPORT void fmi3FreeInstance(fmi3Instance c) {
    Inst3 *w = c;
    if (!w) return;
    write_call_counts(&w->m);
    free(w->m.name);
    free(w);
}

FMI3_EXPORT fmi3Status fmi3EnterInitializationMode(fmi3Instance c, fmi3Boolean tol_defined,
                                                   fmi3Float64 tol, fmi3Float64 start,
                                                   fmi3Boolean stop_defined, fmi3Float64 stop) {
    (void)tol_defined; (void)tol; (void)stop_defined; (void)stop;
    Inst3 *w = c;
    if (!allowed(c, "fmi3EnterInitializationMode", M_INST)) return fmi3Error;
    w->m.time = start;
    w->m.state = S_INITIALIZATION;
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3ExitInitializationMode(fmi3Instance c) {
    Inst3 *w = c;
    if (!allowed(c, "fmi3ExitInitializationMode", M_INIT)) return fmi3Error;
    model_initialize(&w->m);
    /* FMI 3.0 section 3.2.1: Model Exchange goes on in Event Mode. */
    w->m.state = S_EVENT;
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3EnterEventMode(fmi3Instance c) {
    Inst3 *w = c;
    if (!allowed(c, "fmi3EnterEventMode", M_CONT)) return fmi3Error;
    w->m.state = S_EVENT;
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3Terminate(fmi3Instance c) {
    Inst3 *w = c;
    if (!allowed(c, "fmi3Terminate", M_EVENT | M_CONT)) return fmi3Error;
    w->m.state = S_TERMINATED;
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3Reset(fmi3Instance c) {
    Inst3 *w = c;
    if (!allowed(c, "fmi3Reset", M_ANY)) return fmi3Error;
    reset_values(&w->m);
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3GetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t n,
                                      fmi3Float64 v[], size_t nv) {
    Inst3 *w = c;
    if (!allowed(c, "fmi3GetFloat64", M_READ)) return fmi3Error;
    if (nv != n) return fail(c, "fmi3GetFloat64", "nValues differs from nValueReferences");
    model_compute(&w->m);
    for (size_t i = 0; i < n; i++) {
        if (vr[i] == TIME_VR) {
            v[i] = w->m.time;
            continue;
        }
        if (vr[i] >= MODEL_NR) return fail(c, "fmi3GetFloat64", "unknown value reference");
        v[i] = w->m.r[vr[i]];
    }
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3SetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t n,
                                      const fmi3Float64 v[], size_t nv) {
    Inst3 *w = c;
    if (!allowed(c, "fmi3SetFloat64", M_WRITE)) return fmi3Error;
    if (nv != n) return fail(c, "fmi3SetFloat64", "nValues differs from nValueReferences");
    for (size_t i = 0; i < n; i++) {
        if (vr[i] >= MODEL_NR) return fail(c, "fmi3SetFloat64", "unknown value reference");
        w->m.r[vr[i]] = v[i];
    }
    return fmi3OK;
}

/* The models have Float64 variables only. */
#define NO_VARIABLES(NAME, T, MASK)                                                             \
    FMI3_EXPORT fmi3Status NAME(fmi3Instance c, const fmi3ValueReference vr[], size_t n, T v,  \
                                size_t nv) {                                                    \
        (void)vr; (void)v; (void)nv;                                                            \
        if (!allowed(c, #NAME, MASK)) return fmi3Error;                                         \
        return n == 0 ? fmi3OK : fail(c, #NAME, "the model has no such variable");              \
    }
#define NO_TYPE(T)                                                                              \
    NO_VARIABLES(fmi3Get##T, fmi3##T *, M_READ)                                                 \
    NO_VARIABLES(fmi3Set##T, const fmi3##T *, M_WRITE)
NO_TYPE(Float32)
NO_TYPE(Int8)
NO_TYPE(UInt8)
NO_TYPE(Int16)
NO_TYPE(UInt16)
NO_TYPE(Int32)
NO_TYPE(UInt32)
NO_TYPE(Int64)
NO_TYPE(UInt64)
NO_TYPE(Boolean)
NO_TYPE(String)

FMI3_EXPORT fmi3Status fmi3GetBinary(fmi3Instance c, const fmi3ValueReference vr[], size_t n,
                                     size_t sizes[], fmi3Binary v[], size_t nv) {
    (void)vr; (void)sizes; (void)v; (void)nv;
    if (!allowed(c, "fmi3GetBinary", M_READ)) return fmi3Error;
    return n == 0 ? fmi3OK : fail(c, "fmi3GetBinary", "the model has no such variable");
}

FMI3_EXPORT fmi3Status fmi3SetBinary(fmi3Instance c, const fmi3ValueReference vr[], size_t n,
                                     const size_t sizes[], const fmi3Binary v[], size_t nv) {
    (void)vr; (void)sizes; (void)v; (void)nv;
    if (!allowed(c, "fmi3SetBinary", M_WRITE)) return fmi3Error;
    return n == 0 ? fmi3OK : fail(c, "fmi3SetBinary", "the model has no such variable");
}

/* FMU states: a copy of the instance (the name stays the instance's). */
FMI3_EXPORT fmi3Status fmi3GetFMUState(fmi3Instance c, fmi3FMUState *s) {
    if (!allowed(c, "fmi3GetFMUState", M_ANY)) return fmi3Error;
    Inst3 *copy = *s ? *s : malloc(sizeof(Inst3));
    if (!copy) return fail(c, "fmi3GetFMUState", "out of memory");
    *copy = *(Inst3 *)c;
    *s = copy;
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3SetFMUState(fmi3Instance c, fmi3FMUState s) {
    Inst3 *w = c;
    if (!allowed(c, "fmi3SetFMUState", M_ANY)) return fmi3Error;
    if (!s) return fail(c, "fmi3SetFMUState", "NULL state");
    char *name = w->m.name;
    CallCounts calls = w->m.calls;
    *w = *(Inst3 *)s;
    w->m.name = name;
    w->m.calls = calls;
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3FreeFMUState(fmi3Instance c, fmi3FMUState *s) {
    if (!allowed(c, "fmi3FreeFMUState", M_ANY)) return fmi3Error;
    if (s) {
        free(*s);
        *s = NULL;
    }
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3SerializedFMUStateSize(fmi3Instance c, fmi3FMUState s, size_t *size) {
    (void)s;
    if (!allowed(c, "fmi3SerializedFMUStateSize", M_ANY)) return fmi3Error;
    *size = sizeof(Inst3);
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3SerializeFMUState(fmi3Instance c, fmi3FMUState s, fmi3Byte b[],
                                             size_t size) {
    if (!allowed(c, "fmi3SerializeFMUState", M_ANY)) return fmi3Error;
    if (size != sizeof(Inst3)) return fail(c, "fmi3SerializeFMUState", "wrong size");
    memcpy(b, s, sizeof(Inst3));
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3DeserializeFMUState(fmi3Instance c, const fmi3Byte b[], size_t size,
                                               fmi3FMUState *s) {
    if (!allowed(c, "fmi3DeserializeFMUState", M_ANY)) return fmi3Error;
    if (size != sizeof(Inst3)) return fail(c, "fmi3DeserializeFMUState", "wrong size");
    Inst3 *copy = malloc(sizeof(Inst3));
    if (!copy) return fail(c, "fmi3DeserializeFMUState", "out of memory");
    memcpy(copy, b, sizeof(Inst3));
    *s = copy;
    return fmi3OK;
}

/* The ME Jacobian (FMI 3.0 section 3.2.2), see me_directional. */
FMI3_EXPORT fmi3Status fmi3GetDirectionalDerivative(fmi3Instance c, const fmi3ValueReference u[],
                                                    size_t nu, const fmi3ValueReference k[],
                                                    size_t nk, const fmi3Float64 seed[],
                                                    size_t nseed, fmi3Float64 out[],
                                                    size_t nout) {
    Inst3 *w = c;
    if (!allowed(c, "fmi3GetDirectionalDerivative", M_READ)) return fmi3Error;
    if (nseed != nk || nout != nu) return fail(c, "fmi3GetDirectionalDerivative", "wrong sizes");
    const char *why = me_directional(&w->m, u, nu, k, nk, seed, out);
    return why ? fail(c, "fmi3GetDirectionalDerivative", why) : fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3UpdateDiscreteStates(fmi3Instance c, fmi3Boolean *update_needed,
                                                fmi3Boolean *terminate,
                                                fmi3Boolean *nominals_changed,
                                                fmi3Boolean *values_changed,
                                                fmi3Boolean *next_defined,
                                                fmi3Float64 *next_time) {
    Inst3 *w = c;
    if (!allowed(c, "fmi3UpdateDiscreteStates", M_EVENT)) return fmi3Error;
    fmi2EventInfo info;
    memset(&info, 0, sizeof info);
    model_event(&w->m, &info);
    *update_needed = info.newDiscreteStatesNeeded != 0;
    *terminate = info.terminateSimulation != 0;
    *nominals_changed = info.nominalsOfContinuousStatesChanged != 0;
    *values_changed = info.valuesOfContinuousStatesChanged != 0;
    *next_defined = info.nextEventTimeDefined != 0;
    *next_time = info.nextEventTime;
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance c) {
    Inst3 *w = c;
    if (!allowed(c, "fmi3EnterContinuousTimeMode", M_EVENT)) return fmi3Error;
    w->m.state = S_CONTINUOUS;
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3CompletedIntegratorStep(fmi3Instance c, fmi3Boolean no_set_prior,
                                                   fmi3Boolean *enter_event,
                                                   fmi3Boolean *terminate) {
    (void)no_set_prior;
    if (!allowed(c, "fmi3CompletedIntegratorStep", M_CONT)) return fmi3Error;
    *enter_event = fmi3False;
    *terminate = fmi3False;
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3SetTime(fmi3Instance c, fmi3Float64 t) {
    Inst3 *w = c;
    if (!allowed(c, "fmi3SetTime", M_EVENT | M_CONT)) return fmi3Error;
    if (!isfinite(t)) return fail(c, "fmi3SetTime", "time is not finite");
    w->m.time = t;
    return fmi3OK;
}

static fmi3Status check_n(fmi3Instance c, const char *fn, size_t n, size_t expected) {
    if (n == expected) return fmi3OK;
    char why[80];
    snprintf(why, sizeof why, "%zu elements, the model has %zu", n, expected);
    return fail(c, fn, why);
}

FMI3_EXPORT fmi3Status fmi3SetContinuousStates(fmi3Instance c, const fmi3Float64 x[],
                                               size_t n) {
    Inst3 *w = c;
    if (!allowed(c, "fmi3SetContinuousStates", M_CONT)) return fmi3Error;
    if (check_n(c, "fmi3SetContinuousStates", n, MODEL_NX)) return fmi3Error;
    for (size_t i = 0; i < n; i++) w->m.r[MODEL_X[i]] = x[i];
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance c, fmi3Float64 dx[],
                                                         size_t n) {
    Inst3 *w = c;
    if (!allowed(c, "fmi3GetContinuousStateDerivatives", M_READ)) return fmi3Error;
    if (check_n(c, "fmi3GetContinuousStateDerivatives", n, MODEL_NX)) return fmi3Error;
    model_derivatives(&w->m, dx);
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3GetEventIndicators(fmi3Instance c, fmi3Float64 z[], size_t n) {
    Inst3 *w = c;
    if (!allowed(c, "fmi3GetEventIndicators", M_READ)) return fmi3Error;
    if (check_n(c, "fmi3GetEventIndicators", n, MODEL_NZ)) return fmi3Error;
    if (n) model_indicators(&w->m, z);
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3GetContinuousStates(fmi3Instance c, fmi3Float64 x[], size_t n) {
    Inst3 *w = c;
    if (!allowed(c, "fmi3GetContinuousStates", M_READ)) return fmi3Error;
    if (check_n(c, "fmi3GetContinuousStates", n, MODEL_NX)) return fmi3Error;
    for (size_t i = 0; i < n; i++) x[i] = w->m.r[MODEL_X[i]];
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance c, fmi3Float64 x[],
                                                         size_t n) {
    if (!allowed(c, "fmi3GetNominalsOfContinuousStates", M_READ)) return fmi3Error;
    if (check_n(c, "fmi3GetNominalsOfContinuousStates", n, MODEL_NX)) return fmi3Error;
    for (size_t i = 0; i < n; i++) x[i] = 1.0;
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance c, size_t *n) {
    if (!allowed(c, "fmi3GetNumberOfEventIndicators", M_ANY)) return fmi3Error;
    *n = MODEL_NZ;
    return fmi3OK;
}

FMI3_EXPORT fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance c, size_t *n) {
    if (!allowed(c, "fmi3GetNumberOfContinuousStates", M_ANY)) return fmi3Error;
    *n = MODEL_NX;
    return fmi3OK;
}

static fmi3Status unsupported(fmi3Instance c, const char *fn) {
    if (!allowed(c, fn, M_ANY)) return fmi3Error;
    log3(c, fmi3Error, "%s: not supported by this Model Exchange FMU%s", fn, "");
    return fmi3Error;
}

/* The rest of the common API (FMI 3.0 section 2.3), declared by the header: not supported. */
#pragma GCC diagnostic ignored "-Wunused-parameter"
#define UNSUPPORTED(NAME, ...)                                                                  \
    FMI3_EXPORT fmi3Status NAME(fmi3Instance c, __VA_ARGS__) { return unsupported(c, #NAME); }
UNSUPPORTED(fmi3GetClock, const fmi3ValueReference vr[], size_t n, fmi3Clock v[])
UNSUPPORTED(fmi3SetClock, const fmi3ValueReference vr[], size_t n, const fmi3Clock v[])
UNSUPPORTED(fmi3GetNumberOfVariableDependencies, fmi3ValueReference vr, size_t *n)
UNSUPPORTED(fmi3GetVariableDependencies, fmi3ValueReference dep, size_t ei[],
            fmi3ValueReference ind[], size_t eii[], fmi3DependencyKind k[], size_t n)
UNSUPPORTED(fmi3GetAdjointDerivative, const fmi3ValueReference u[], size_t nu,
            const fmi3ValueReference k[], size_t nk, const fmi3Float64 s[], size_t ns,
            fmi3Float64 out[], size_t no)
UNSUPPORTED(fmi3GetIntervalDecimal, const fmi3ValueReference vr[], size_t n, fmi3Float64 i[],
            fmi3IntervalQualifier q[])
UNSUPPORTED(fmi3GetIntervalFraction, const fmi3ValueReference vr[], size_t n, fmi3UInt64 i[],
            fmi3UInt64 r[], fmi3IntervalQualifier q[])
UNSUPPORTED(fmi3GetShiftDecimal, const fmi3ValueReference vr[], size_t n, fmi3Float64 s[])
UNSUPPORTED(fmi3GetShiftFraction, const fmi3ValueReference vr[], size_t n, fmi3UInt64 s[],
            fmi3UInt64 r[])
UNSUPPORTED(fmi3SetIntervalDecimal, const fmi3ValueReference vr[], size_t n,
            const fmi3Float64 i[])
UNSUPPORTED(fmi3SetIntervalFraction, const fmi3ValueReference vr[], size_t n,
            const fmi3UInt64 i[], const fmi3UInt64 r[])
UNSUPPORTED(fmi3SetShiftDecimal, const fmi3ValueReference vr[], size_t n, const fmi3Float64 s[])
UNSUPPORTED(fmi3SetShiftFraction, const fmi3ValueReference vr[], size_t n, const fmi3UInt64 s[],
            const fmi3UInt64 r[])
UNSUPPORTED(fmi3ActivateModelPartition, fmi3ValueReference clock, fmi3Float64 t)

#define UNSUPPORTED0(NAME)                                                                      \
    FMI3_EXPORT fmi3Status NAME(fmi3Instance c) { return unsupported(c, #NAME); }
UNSUPPORTED0(fmi3EnterConfigurationMode)
UNSUPPORTED0(fmi3ExitConfigurationMode)
UNSUPPORTED0(fmi3EvaluateDiscreteStates)

/* Co-Simulation and Scheduled Execution (sections 4 and 5): exported because the header
 * declares them (fmpy resolves every function), never instantiated. */
UNSUPPORTED0(fmi3EnterStepMode)
UNSUPPORTED(fmi3GetOutputDerivatives, const fmi3ValueReference vr[], size_t n,
            const fmi3Int32 orders[], fmi3Float64 v[], size_t nv)
UNSUPPORTED(fmi3DoStep, fmi3Float64 t, fmi3Float64 h, fmi3Boolean no_prior, fmi3Boolean *event,
            fmi3Boolean *terminate, fmi3Boolean *early, fmi3Float64 *last)

FMI3_EXPORT fmi3Instance fmi3InstantiateCoSimulation(
    fmi3String name, fmi3String token, fmi3String resources, fmi3Boolean visible,
    fmi3Boolean logging, fmi3Boolean event_mode, fmi3Boolean early,
    const fmi3ValueReference req[], size_t n_req, fmi3InstanceEnvironment env,
    fmi3LogMessageCallback logger, fmi3IntermediateUpdateCallback update) {
    Inst3 tmp = {.log = logger, .env = env};
    log3(&tmp, fmi3Error, "fmi3InstantiateCoSimulation: %s: a Model Exchange only FMU%s",
         name ? name : "", "");
    return NULL;
}

FMI3_EXPORT fmi3Instance fmi3InstantiateScheduledExecution(
    fmi3String name, fmi3String token, fmi3String resources, fmi3Boolean visible,
    fmi3Boolean logging, fmi3InstanceEnvironment env, fmi3LogMessageCallback logger,
    fmi3ClockUpdateCallback clock, fmi3LockPreemptionCallback lock,
    fmi3UnlockPreemptionCallback unlock) {
    Inst3 tmp = {.log = logger, .env = env};
    log3(&tmp, fmi3Error, "fmi3InstantiateScheduledExecution: %s: a Model Exchange only FMU%s",
         name ? name : "", "");
    return NULL;
}
