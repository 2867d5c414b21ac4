/* The FMI 2.0 Model Exchange functions shared by the C test FMUs: every call is checked
 * against the Model Exchange state machine (FMI 2.0 section 3.2.3, the table of the functions
 * allowed in each state). A call in a wrong state logs its name and the state and returns
 * fmi2Error, so a master's call sequence is judged by the standard's text. */
#include "fmume.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define EXPORT __attribute__((visibility("default")))

enum {
    M_INST = 1 << S_INSTANTIATED,
    M_INIT = 1 << S_INITIALIZATION,
    M_EVENT = 1 << S_EVENT,
    M_CONT = 1 << S_CONTINUOUS,
    M_TERM = 1 << S_TERMINATED,
    M_ERR = 1 << S_ERROR,
    M_ANY = M_INST | M_INIT | M_EVENT | M_CONT | M_TERM | M_ERR,
    /* Where values and the model's vectors can be read (3.2.3: after initialization started). */
    M_READ = M_INIT | M_EVENT | M_CONT | M_TERM | M_ERR,
};

static const char *const STATE_NAMES[] = {
    "Instantiated", "Initialization Mode", "Event Mode", "Continuous-Time Mode", "Terminated",
    "Error",
};

static void logf_(const Inst *m, fmi2Status s, const char *cat, const char *fmt, const char *a,
                  const char *b) {
    if (m->log) m->log(m->env, m->name, s, cat, fmt, a, b);
}

/* False (and the instance in Error) if `fn` is not allowed in the current state. Every call
 * on an instance passes here: it is counted. */
static bool allowed(Inst *m, const char *fn, int mask) {
    if (!m) return false;
    count_call(m, fn);
    if ((1 << m->state) & mask) return true;
    logf_(m, fmi2Error, "logStatusError",
          "%s: not allowed in %s (FMI 2.0 section 3.2.3)", fn, STATE_NAMES[m->state]);
    m->state = S_ERROR;
    return false;
}

static fmi2Status fail(Inst *m, const char *fn, const char *why) {
    logf_(m, fmi2Error, "logStatusError", "%s: %s", fn, why);
    m->state = S_ERROR;
    return fmi2Error;
}

EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
EXPORT const char *fmi2GetVersion(void) { return "2.0"; }

EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n,
                                      const fmi2String cats[]) {
    (void)on; (void)n; (void)cats;
    return allowed(c, "fmi2SetDebugLogging", M_ANY) ? fmi2OK : fmi2Error;
}

static void reset_values(Inst *m) {
    memcpy(m->r, MODEL_START, MODEL_NR * sizeof(double));
    m->time = 0;
    m->counter = 0;
    m->state = S_INSTANTIATED;
}

EXPORT fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid,
                                     fmi2String resources, const fmi2CallbackFunctions *cb,
                                     fmi2Boolean visible, fmi2Boolean logging) {
    (void)resources; (void)visible; (void)logging;
    if (!cb || !cb->logger || !name || !guid) return NULL;
    Inst tmp = {.name = (char *)name, .log = cb->logger, .env = cb->componentEnvironment};
    if (type != fmi2ModelExchange) {
        logf_(&tmp, fmi2Error, "logStatusError",
              "fmi2Instantiate: %s: only fmi2ModelExchange is supported%s", name, "");
        return NULL;
    }
    if (strcmp(guid, MODEL_GUID) != 0) {
        logf_(&tmp, fmi2Error, "logStatusError", "fmi2Instantiate: wrong GUID %s%s", guid, "");
        return NULL;
    }
    Inst *m = calloc(1, sizeof(Inst));
    if (!m) return NULL;
    m->name = strdup(name);
    m->log = cb->logger;
    m->env = cb->componentEnvironment;
    reset_values(m);
    count_call(m, "fmi2Instantiate");
    return m;
}

EXPORT void fmi2FreeInstance(fmi2Component c) {
    Inst *m = c;
    if (!m) return;
    write_call_counts(m);
    free(m->name);
    free(m);
}

EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tol_defined, fmi2Real tol,
                                      fmi2Real start, fmi2Boolean stop_defined, fmi2Real stop) {
    (void)tol_defined; (void)tol; (void)stop_defined; (void)stop;
    Inst *m = c;
    if (!allowed(m, "fmi2SetupExperiment", M_INST)) return fmi2Error;
    m->time = start;
    return fmi2OK;
}

EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    Inst *m = c;
    if (!allowed(m, "fmi2EnterInitializationMode", M_INST)) return fmi2Error;
    m->state = S_INITIALIZATION;
    return fmi2OK;
}

EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Inst *m = c;
    if (!allowed(m, "fmi2ExitInitializationMode", M_INIT)) return fmi2Error;
    model_initialize(m);
    m->state = S_EVENT;
    return fmi2OK;
}

EXPORT fmi2Status fmi2Terminate(fmi2Component c) {
    Inst *m = c;
    if (!allowed(m, "fmi2Terminate", M_EVENT | M_CONT)) return fmi2Error;
    m->state = S_TERMINATED;
    return fmi2OK;
}

EXPORT fmi2Status fmi2Reset(fmi2Component c) {
    Inst *m = c;
    if (!allowed(m, "fmi2Reset", M_ANY)) return fmi2Error;
    reset_values(m);
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                              fmi2Real v[]) {
    Inst *m = c;
    if (!allowed(m, "fmi2GetReal", M_READ)) return fmi2Error;
    model_compute(m);
    for (size_t i = 0; i < n; i++) {
        if (vr[i] >= MODEL_NR) return fail(m, "fmi2GetReal", "unknown value reference");
        v[i] = m->r[vr[i]];
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                              const fmi2Real v[]) {
    Inst *m = c;
    if (!allowed(m, "fmi2SetReal", M_INST | M_INIT | M_EVENT | M_CONT)) return fmi2Error;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] >= MODEL_NR) return fail(m, "fmi2SetReal", "unknown value reference");
        m->r[vr[i]] = v[i];
    }
    return fmi2OK;
}

/* The models have Real variables only. */
#define NO_VARIABLES(NAME, T, MASK)                                                          \
    EXPORT fmi2Status NAME(fmi2Component c, const fmi2ValueReference vr[], size_t n, T v) {  \
        (void)vr; (void)v;                                                                   \
        if (!allowed(c, #NAME, MASK)) return fmi2Error;                                      \
        return n == 0 ? fmi2OK : fail(c, #NAME, "the model has no such variable");           \
    }
NO_VARIABLES(fmi2GetInteger, fmi2Integer *, M_READ)
NO_VARIABLES(fmi2GetBoolean, fmi2Boolean *, M_READ)
NO_VARIABLES(fmi2GetString, fmi2String *, M_READ)
NO_VARIABLES(fmi2SetInteger, const fmi2Integer *, M_INST | M_INIT | M_EVENT | M_CONT)
NO_VARIABLES(fmi2SetBoolean, const fmi2Boolean *, M_INST | M_INIT | M_EVENT | M_CONT)
NO_VARIABLES(fmi2SetString, const fmi2String *, M_INST | M_INIT | M_EVENT | M_CONT)

/* FMU states: a copy of the instance's values and state (the name stays the instance's). */
EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s) {
    Inst *m = c;
    if (!allowed(m, "fmi2GetFMUstate", M_ANY)) return fmi2Error;
    Inst *copy = *s ? *s : malloc(sizeof(Inst));
    if (!copy) return fail(m, "fmi2GetFMUstate", "out of memory");
    *copy = *m;
    *s = copy;
    return fmi2OK;
}

EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) {
    Inst *m = c;
    if (!allowed(m, "fmi2SetFMUstate", M_ANY)) return fmi2Error;
    if (!s) return fail(m, "fmi2SetFMUstate", "NULL state");
    char *name = m->name;
    CallCounts calls = m->calls;
    *m = *(Inst *)s;
    m->name = name;
    m->calls = calls;
    return fmi2OK;
}

EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s) {
    if (!allowed(c, "fmi2FreeFMUstate", M_ANY)) return fmi2Error;
    if (s) {
        free(*s);
        *s = NULL;
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *size) {
    (void)s;
    if (!allowed(c, "fmi2SerializedFMUstateSize", M_ANY)) return fmi2Error;
    *size = sizeof(Inst);
    return fmi2OK;
}

EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[],
                                        size_t size) {
    if (!allowed(c, "fmi2SerializeFMUstate", M_ANY)) return fmi2Error;
    if (size != sizeof(Inst)) return fail(c, "fmi2SerializeFMUstate", "wrong size");
    memcpy(b, s, sizeof(Inst));
    return fmi2OK;
}

EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t size,
                                          fmi2FMUstate *s) {
    if (!allowed(c, "fmi2DeSerializeFMUstate", M_ANY)) return fmi2Error;
    if (size != sizeof(Inst)) return fail(c, "fmi2DeSerializeFMUstate", "wrong size");
    Inst *copy = malloc(sizeof(Inst));
    if (!copy) return fail(c, "fmi2DeSerializeFMUstate", "out of memory");
    memcpy(copy, b, sizeof(Inst));
    *s = copy;
    return fmi2OK;
}

/* The ME Jacobian (FMI 2.0 section 3.2.2), see me_directional. */
EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[],
                                               size_t nu, const fmi2ValueReference z[],
                                               size_t nz, const fmi2Real dz[], fmi2Real du[]) {
    Inst *m = c;
    if (!allowed(m, "fmi2GetDirectionalDerivative", M_READ)) return fmi2Error;
    const char *why = me_directional(m, u, nu, z, nz, dz, du);
    return why ? fail(m, "fmi2GetDirectionalDerivative", why) : fmi2OK;
}

EXPORT fmi2Status fmi2EnterEventMode(fmi2Component c) {
    Inst *m = c;
    if (!allowed(m, "fmi2EnterEventMode", M_CONT)) return fmi2Error;
    m->state = S_EVENT;
    return fmi2OK;
}

EXPORT fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *info) {
    Inst *m = c;
    if (!allowed(m, "fmi2NewDiscreteStates", M_EVENT)) return fmi2Error;
    memset(info, 0, sizeof(*info));
    model_event(m, info);
    return fmi2OK;
}

EXPORT fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) {
    Inst *m = c;
    if (!allowed(m, "fmi2EnterContinuousTimeMode", M_EVENT)) return fmi2Error;
    m->state = S_CONTINUOUS;
    return fmi2OK;
}

EXPORT fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean no_set_prior,
                                              fmi2Boolean *enter_event, fmi2Boolean *terminate) {
    (void)no_set_prior;
    Inst *m = c;
    if (!allowed(m, "fmi2CompletedIntegratorStep", M_CONT)) return fmi2Error;
    *enter_event = fmi2False;
    *terminate = fmi2False;
    return fmi2OK;
}

EXPORT fmi2Status fmi2SetTime(fmi2Component c, fmi2Real t) {
    Inst *m = c;
    if (!allowed(m, "fmi2SetTime", M_EVENT | M_CONT)) return fmi2Error;
    if (!isfinite(t)) return fail(m, "fmi2SetTime", "time is not finite");
    m->time = t;
    return fmi2OK;
}

static fmi2Status check_n(Inst *m, const char *fn, size_t n, size_t expected) {
    if (n == expected) return fmi2OK;
    char why[80];
    snprintf(why, sizeof why, "%zu elements, the model has %zu", n, expected);
    return fail(m, fn, why);
}

EXPORT fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t n) {
    Inst *m = c;
    if (!allowed(m, "fmi2SetContinuousStates", M_CONT)) return fmi2Error;
    if (check_n(m, "fmi2SetContinuousStates", n, MODEL_NX)) return fmi2Error;
    for (size_t i = 0; i < n; i++) m->r[MODEL_X[i]] = x[i];
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real dx[], size_t n) {
    Inst *m = c;
    if (!allowed(m, "fmi2GetDerivatives", M_READ)) return fmi2Error;
    if (check_n(m, "fmi2GetDerivatives", n, MODEL_NX)) return fmi2Error;
    model_derivatives(m, dx);
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real z[], size_t n) {
    Inst *m = c;
    if (!allowed(m, "fmi2GetEventIndicators", M_READ)) return fmi2Error;
    if (check_n(m, "fmi2GetEventIndicators", n, MODEL_NZ)) return fmi2Error;
    if (n) model_indicators(m, z);
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t n) {
    Inst *m = c;
    if (!allowed(m, "fmi2GetContinuousStates", M_READ)) return fmi2Error;
    if (check_n(m, "fmi2GetContinuousStates", n, MODEL_NX)) return fmi2Error;
    for (size_t i = 0; i < n; i++) x[i] = m->r[MODEL_X[i]];
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x[], size_t n) {
    Inst *m = c;
    if (!allowed(m, "fmi2GetNominalsOfContinuousStates", M_READ)) return fmi2Error;
    if (check_n(m, "fmi2GetNominalsOfContinuousStates", n, MODEL_NX)) return fmi2Error;
    for (size_t i = 0; i < n; i++) x[i] = 1.0;
    return fmi2OK;
}
