/* The Co-Simulation side every C test FMU shares: all functions of the FMI 3.0 API, the
 * state machine of FMI 3.0 section 4.3 checked on every call, and the values of the model's
 * variable table. A call in the wrong state, an unknown value reference, a wrong type or count
 * returns fmi3Error and logs the function's name and the state; an unsupported function
 * returns fmi3Error with a log line. Nothing here aborts the host. */
#include "fmu3.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const STATE_NAMES[] = {
    "Instantiated", "Configuration Mode", "Initialization Mode", "Event Mode", "Step Mode",
    "Reconfiguration Mode", "Terminated", "Error"};

#define B(s) (1u << (s))
#define ANY_LIVE 0xffffffffu

void log_msg(Inst *m, fmi3Status st, const char *fmt, ...) {
    if (!m || !m->log || (st < fmi3Error && !m->logging_on)) return;
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    m->log(m->env, st, st >= fmi3Error ? "logStatusError" : "logEvents", buf);
}

/* The call is allowed in these states (FMI 3.0 section 4.3); else fmi3Error, Error state. */
static bool allowed(Inst *m, const char *fn, unsigned mask) {
    if (mask & B(m->state)) return true;
    log_msg(m, fmi3Error, "%s: not allowed in state %s (FMI 3.0 section 4.3)", fn,
            STATE_NAMES[m->state]);
    m->state = S_ERROR;
    return false;
}

static fmi3Status fail(Inst *m, const char *fn, const char *why) {
    log_msg(m, fmi3Error, "%s: %s (state %s)", fn, why, STATE_NAMES[m->state]);
    m->state = S_ERROR;
    return fmi3Error;
}

static fmi3Status unsupported(fmi3Instance inst, const char *fn) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    log_msg(m, fmi3Error, "%s: not supported by %s (state %s)", fn, MODEL_ID,
            STATE_NAMES[m->state]);
    return fmi3Error;
}

static int var_index(fmi3ValueReference vr) {
    for (size_t i = 0; i < MODEL_NVARS; i++)
        if (MODEL_VARS[i].vr == vr) return (int)i;
    return -1;
}

Cell *cells_of(Inst *m, fmi3ValueReference vr, size_t *n) {
    int i = var_index(vr);
    if (i < 0) return NULL;
    if (n) *n = m->count[i];
    return m->cells[i];
}

static void free_cell(Cell *c) {
    free(c->s);
    free(c->bin);
    c->s = NULL;
    c->bin = NULL;
    c->bin_len = 0;
}

static int hexval(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

/* One element from its start text (the model description's syntax, FMI 3.0 section 2.4.7). */
static const char *parse_elem(VType t, const char *s, Cell *c) {
    char *end = (char *)s;
    while (*s == ' ') s++;
    switch (t) {
    case T_FLOAT32: c->v.f32 = strtof(s, &end); break;
    case T_FLOAT64: c->v.f64 = strtod(s, &end); break;
    case T_INT8: case T_INT16: case T_INT32: case T_INT64: case T_ENUM:
        c->v.i = strtoll(s, &end, 10); break;
    case T_UINT8: case T_UINT16: case T_UINT32: case T_UINT64:
        c->v.u = strtoull(s, &end, 10); break;
    case T_BOOLEAN: case T_CLOCK:
        if (!strncmp(s, "true", 4)) { c->v.b = true; end = (char *)s + 4; }
        else if (!strncmp(s, "false", 5)) { c->v.b = false; end = (char *)s + 5; }
        else { c->v.b = *s == '1'; end = (char *)s + (*s ? 1 : 0); }
        break;
    case T_STRING: c->s = strdup(s); end = (char *)s + strlen(s); break;
    case T_BINARY: {
        size_t n = strlen(s) / 2;
        c->bin = calloc(n ? n : 1, 1);
        for (size_t i = 0; i < n; i++)
            c->bin[i] = (uint8_t)(hexval(s[2 * i]) * 16 + hexval(s[2 * i + 1]));
        c->bin_len = n;
        end = (char *)s + 2 * n;
        break;
    }
    }
    return end;
}

/* (Re)sizes variable i to n elements, filling them from the start text (or zeros). */
static bool resize(Inst *m, size_t i, size_t n) {
    const VarDef *d = &MODEL_VARS[i];
    for (size_t k = 0; k < m->count[i]; k++) free_cell(&m->cells[i][k]);
    free(m->cells[i]);
    m->cells[i] = calloc(n ? n : 1, sizeof(Cell));
    m->count[i] = n;
    if (!m->cells[i]) return false;
    const char *s = d->start;
    for (size_t k = 0; k < n; k++) {
        if (s && *s) s = parse_elem(d->type, s, &m->cells[i][k]);
        else if (d->type == T_STRING) m->cells[i][k].s = strdup("");
    }
    return true;
}

static size_t dim_of(Inst *m, const VarDef *d) {
    if (!d->dim_vr) return d->len;
    size_t n = 0;
    Cell *c = cells_of(m, d->dim_vr, &n);
    return c ? (size_t)c[0].v.u : 0;
}

/* Start values of every variable (at instantiation and fmi3Reset). */
static bool set_starts(Inst *m) {
    for (size_t pass = 0; pass < 2; pass++)
        for (size_t i = 0; i < MODEL_NVARS; i++) {
            const VarDef *d = &MODEL_VARS[i];
            if ((pass == 0) != (d->dim_vr == 0)) continue; /* sizes first */
            if (!resize(m, i, dim_of(m, d))) return false;
        }
    m->time = 0;
    m->steps = 0;
    m->terminated_by_model = false;
    m->model_counter = 0;
    return true;
}

static void free_values(Inst *m) {
    for (size_t i = 0; i < MODEL_NVARS; i++) {
        for (size_t k = 0; k < m->count[i]; k++) free_cell(&m->cells[i][k]);
        free(m->cells[i]);
        m->cells[i] = NULL;
        m->count[i] = 0;
    }
}

/* ---- Section 2.3.1: version and logging ---- */

const char *fmi3GetVersion(void) { return "3.0"; }

fmi3Status fmi3SetDebugLogging(fmi3Instance inst, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[]) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    for (size_t i = 0; i < nCategories; i++)
        if (!categories || !categories[i] ||
            (strcmp(categories[i], "logStatusError") && strcmp(categories[i], "logEvents")))
            return fail(m, "fmi3SetDebugLogging", "unknown log category");
    m->logging_on = loggingOn;
    return fmi3OK;
}

/* ---- Section 2.3.2: instantiation ---- */

fmi3Instance fmi3InstantiateModelExchange(fmi3String name, fmi3String token, fmi3String res,
                                          fmi3Boolean visible, fmi3Boolean loggingOn,
                                          fmi3InstanceEnvironment env,
                                          fmi3LogMessageCallback logMessage) {
    (void)name; (void)token; (void)res; (void)visible; (void)loggingOn;
    if (logMessage)
        logMessage(env, fmi3Error, "logStatusError",
                   "fmi3InstantiateModelExchange: this FMU is Co-Simulation only");
    return NULL;
}

fmi3Instance fmi3InstantiateScheduledExecution(
    fmi3String name, fmi3String token, fmi3String res, fmi3Boolean visible,
    fmi3Boolean loggingOn, fmi3InstanceEnvironment env, fmi3LogMessageCallback logMessage,
    fmi3ClockUpdateCallback clockUpdate, fmi3LockPreemptionCallback lock,
    fmi3UnlockPreemptionCallback unlock) {
    (void)name; (void)token; (void)res; (void)visible; (void)loggingOn;
    (void)clockUpdate; (void)lock; (void)unlock;
    if (logMessage)
        logMessage(env, fmi3Error, "logStatusError",
                   "fmi3InstantiateScheduledExecution: this FMU is Co-Simulation only");
    return NULL;
}

fmi3Instance fmi3InstantiateCoSimulation(
    fmi3String name, fmi3String token, fmi3String res, fmi3Boolean visible,
    fmi3Boolean loggingOn, fmi3Boolean eventModeUsed, fmi3Boolean earlyReturnAllowed,
    const fmi3ValueReference required[], size_t nRequired, fmi3InstanceEnvironment env,
    fmi3LogMessageCallback logMessage, fmi3IntermediateUpdateCallback intermediateUpdate) {
    (void)res; (void)visible; (void)earlyReturnAllowed; (void)required; (void)intermediateUpdate;
    const char *why = NULL;
    if (!name || !*name) why = "the instance name is empty";
    else if (!token || strcmp(token, MODEL_TOKEN)) why = "wrong instantiation token";
    else if (eventModeUsed && !MODEL_HAS_EVENT_MODE)
        why = "eventModeUsed = true but the model description says hasEventMode = false";
    else if (nRequired) why = "no intermediate variables (providesIntermediateUpdate = false)";
    if (why) {
        if (logMessage) {
            char buf[256];
            snprintf(buf, sizeof buf, "fmi3InstantiateCoSimulation: %s", why);
            logMessage(env, fmi3Error, "logStatusError", buf);
        }
        return NULL;
    }
    Inst *m = calloc(1, sizeof *m);
    if (!m) return NULL;
    m->name = strdup(name);
    m->env = env;
    m->log = logMessage;
    m->logging_on = loggingOn;
    m->event_mode_used = eventModeUsed;
    m->cells = calloc(MODEL_NVARS, sizeof *m->cells);
    m->count = calloc(MODEL_NVARS, sizeof *m->count);
    m->state = S_INSTANTIATED;
    if (!m->name || !m->cells || !m->count || !set_starts(m)) {
        if (logMessage)
            logMessage(env, fmi3Error, "logStatusError", "fmi3InstantiateCoSimulation: out of memory");
        fmi3FreeInstance(m);
        return NULL;
    }
    return m;
}

void fmi3FreeInstance(fmi3Instance inst) {
    Inst *m = inst;
    if (!m) return;
    if (m->cells) free_values(m);
    free(m->cells);
    free(m->count);
    free(m->name);
    free(m);
}

/* ---- Section 2.3.3/2.3.4: initialization, configuration, termination, reset ---- */

fmi3Status fmi3EnterInitializationMode(fmi3Instance inst, fmi3Boolean toleranceDefined,
                                       fmi3Float64 tolerance, fmi3Float64 startTime,
                                       fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) {
    Inst *m = inst;
    (void)toleranceDefined; (void)tolerance;
    if (!m) return fmi3Error;
    if (!allowed(m, "fmi3EnterInitializationMode", B(S_INSTANTIATED))) return fmi3Error;
    if (stopTimeDefined && stopTime < startTime)
        return fail(m, "fmi3EnterInitializationMode", "stopTime < startTime");
    m->time = startTime;
    m->state = S_INITIALIZATION;
    return fmi3OK;
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance inst) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    if (!allowed(m, "fmi3ExitInitializationMode", B(S_INITIALIZATION))) return fmi3Error;
    /* FMI 3.0 section 4.3: with eventModeUsed the FMU goes to Event Mode, else to Step Mode. */
    m->state = m->event_mode_used ? S_EVENT : S_STEP;
    return fmi3OK;
}

fmi3Status fmi3EnterEventMode(fmi3Instance inst) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    if (!allowed(m, "fmi3EnterEventMode", B(S_STEP))) return fmi3Error;
    if (!m->event_mode_used)
        return fail(m, "fmi3EnterEventMode", "instantiated with eventModeUsed = false");
    m->state = S_EVENT;
    return fmi3OK;
}

fmi3Status fmi3EnterStepMode(fmi3Instance inst) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    if (!allowed(m, "fmi3EnterStepMode", B(S_EVENT))) return fmi3Error;
    m->state = S_STEP;
    return fmi3OK;
}

fmi3Status fmi3Terminate(fmi3Instance inst) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    if (!allowed(m, "fmi3Terminate", B(S_STEP) | B(S_EVENT)))
        return fmi3Error;
    m->state = S_TERMINATED;
    return fmi3OK;
}

fmi3Status fmi3Reset(fmi3Instance inst) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    free_values(m);
    if (!set_starts(m)) return fail(m, "fmi3Reset", "out of memory");
    m->state = S_INSTANTIATED;
    return fmi3OK;
}

static bool has_tunable_structural(void) {
    for (size_t i = 0; i < MODEL_NVARS; i++)
        if (MODEL_VARS[i].causality == C_STRUCTURAL && MODEL_VARS[i].variability == V_TUNABLE)
            return true;
    return false;
}

fmi3Status fmi3EnterConfigurationMode(fmi3Instance inst) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    if (!allowed(m, "fmi3EnterConfigurationMode", B(S_INSTANTIATED) | B(S_STEP) | B(S_EVENT)))
        return fmi3Error;
    if (m->state == S_INSTANTIATED) {
        m->state = S_CONFIGURATION;
        return fmi3OK;
    }
    if (!has_tunable_structural())
        return fail(m, "fmi3EnterConfigurationMode",
                    "Reconfiguration Mode needs a tunable structural parameter");
    m->state = S_RECONFIGURATION;
    return fmi3OK;
}

fmi3Status fmi3ExitConfigurationMode(fmi3Instance inst) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    if (!allowed(m, "fmi3ExitConfigurationMode", B(S_CONFIGURATION) | B(S_RECONFIGURATION)))
        return fmi3Error;
    m->state = m->state == S_CONFIGURATION ? S_INSTANTIATED : S_STEP;
    return fmi3OK;
}

/* ---- Section 2.3.5: getting and setting values ---- */

#define GET_STATES                                                                             \
    (B(S_CONFIGURATION) | B(S_INITIALIZATION) | B(S_EVENT) | B(S_STEP) | B(S_RECONFIGURATION) | \
     B(S_TERMINATED) | B(S_ERROR))

static bool type_matches(VType declared, VType api) {
    return declared == api || (declared == T_ENUM && api == T_INT64);
}

/* May variable d be set in the current state? (FMI 3.0 section 2.3, the allowed calls of each
 * state.) Instantiated and Initialization Mode: variability != constant and initial exact or
 * approx, but no structural parameter: "If the importer needs to change structural
 * parameters, it must move the FMU into Configuration Mode" (section 2.3.2), and causality
 * structuralParameter changes only in Configuration or Reconfiguration Mode (2.4.7.4). */
static bool settable(Inst *m, const VarDef *d) {
    bool exact_or_approx = d->causality == C_PARAMETER || d->causality == C_INPUT;
    switch (m->state) {
    case S_INSTANTIATED:
        return d->variability != V_CONSTANT && exact_or_approx && d->type != T_CLOCK;
    case S_INITIALIZATION:
        return d->variability != V_CONSTANT && exact_or_approx && d->type != T_CLOCK;
    case S_CONFIGURATION:
        return d->causality == C_STRUCTURAL;
    case S_RECONFIGURATION:
        return d->causality == C_STRUCTURAL && d->variability == V_TUNABLE;
    case S_STEP:
        return (d->causality == C_INPUT && d->type != T_CLOCK) ||
               (d->causality == C_PARAMETER && d->variability == V_TUNABLE);
    case S_EVENT:
        return d->causality == C_INPUT ||
               (d->causality == C_PARAMETER && d->variability == V_TUNABLE);
    default:
        return false;
    }
}

/* Resolves value references and checks types, the element count and (for a set) the state.
 * On success every vr is known and the counts add up to nValues. */
static bool check_access(Inst *m, const char *fn, VType api, const fmi3ValueReference vrs[],
                         size_t nvr, size_t nValues, bool set) {
    char why[160];
    if (!allowed(m, fn, set ? ANY_LIVE : GET_STATES)) return false;
    if (nvr && !vrs) return fail(m, fn, "valueReferences is NULL"), false;
    size_t total = 0;
    if (!set && m->state != S_ERROR) model_compute(m);
    for (size_t k = 0; k < nvr; k++) {
        int i = var_index(vrs[k]);
        if (i < 0) {
            snprintf(why, sizeof why, "unknown value reference %u", vrs[k]);
            return fail(m, fn, why), false;
        }
        const VarDef *d = &MODEL_VARS[i];
        if (!type_matches(d->type, api)) {
            snprintf(why, sizeof why, "variable \"%s\" (vr %u) has another type", d->name, d->vr);
            return fail(m, fn, why), false;
        }
        if (set && !settable(m, d)) {
            snprintf(why, sizeof why, "variable \"%s\" (vr %u) cannot be set in this state",
                     d->name, d->vr);
            return fail(m, fn, why), false;
        }
        total += m->count[i];
    }
    if (api != T_CLOCK && total != nValues) {
        snprintf(why, sizeof why, "nValues = %zu but the variables have %zu elements", nValues,
                 total);
        return fail(m, fn, why), false;
    }
    return true;
}

/* After a structural parameter changed: the arrays it sizes get its new length. */
static fmi3Status resize_dependents(Inst *m, fmi3ValueReference vr, const char *fn) {
    for (size_t i = 0; i < MODEL_NVARS; i++) {
        if (MODEL_VARS[i].dim_vr != vr) continue;
        size_t n = dim_of(m, &MODEL_VARS[i]);
        if (n > 1000000 || !resize(m, i, n))
            return fail(m, fn, "a structural parameter's value is too large");
    }
    return fmi3OK;
}

#define NUMERIC_GETSET(T, TAG, FIELD, CTYPE)                                                   \
    fmi3Status fmi3Get##T(fmi3Instance inst, const fmi3ValueReference vrs[], size_t nvr,      \
                          fmi3##T values[], size_t nValues) {                                  \
        Inst *m = inst;                                                                        \
        if (!m) return fmi3Error;                                                              \
        if (!check_access(m, "fmi3Get" #T, TAG, vrs, nvr, nValues, false)) return fmi3Error;   \
        size_t o = 0;                                                                          \
        for (size_t k = 0; k < nvr; k++) {                                                     \
            size_t n = 0;                                                                        \
            Cell *c = cells_of(m, vrs[k], &n);                                                 \
            for (size_t e = 0; e < n; e++) values[o++] = (CTYPE)c[e].v.FIELD;                  \
        }                                                                                      \
        return fmi3OK;                                                                         \
    }                                                                                          \
    fmi3Status fmi3Set##T(fmi3Instance inst, const fmi3ValueReference vrs[], size_t nvr,      \
                          const fmi3##T values[], size_t nValues) {                            \
        Inst *m = inst;                                                                        \
        if (!m) return fmi3Error;                                                              \
        if (!check_access(m, "fmi3Set" #T, TAG, vrs, nvr, nValues, true)) return fmi3Error;    \
        size_t o = 0;                                                                          \
        for (size_t k = 0; k < nvr; k++) {                                                     \
            size_t n = 0;                                                                        \
            Cell *c = cells_of(m, vrs[k], &n);                                                 \
            for (size_t e = 0; e < n; e++) c[e].v.FIELD = values[o++];                         \
            if (MODEL_VARS[var_index(vrs[k])].causality == C_STRUCTURAL &&                     \
                resize_dependents(m, vrs[k], "fmi3Set" #T) != fmi3OK)                          \
                return fmi3Error;                                                              \
        }                                                                                      \
        return fmi3OK;                                                                         \
    }

NUMERIC_GETSET(Float32, T_FLOAT32, f32, fmi3Float32)
NUMERIC_GETSET(Float64, T_FLOAT64, f64, fmi3Float64)
NUMERIC_GETSET(Int8, T_INT8, i, fmi3Int8)
NUMERIC_GETSET(UInt8, T_UINT8, u, fmi3UInt8)
NUMERIC_GETSET(Int16, T_INT16, i, fmi3Int16)
NUMERIC_GETSET(UInt16, T_UINT16, u, fmi3UInt16)
NUMERIC_GETSET(Int32, T_INT32, i, fmi3Int32)
NUMERIC_GETSET(UInt32, T_UINT32, u, fmi3UInt32)
NUMERIC_GETSET(Int64, T_INT64, i, fmi3Int64)
NUMERIC_GETSET(UInt64, T_UINT64, u, fmi3UInt64)
NUMERIC_GETSET(Boolean, T_BOOLEAN, b, fmi3Boolean)

fmi3Status fmi3GetString(fmi3Instance inst, const fmi3ValueReference vrs[], size_t nvr,
                         fmi3String values[], size_t nValues) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    if (!check_access(m, "fmi3GetString", T_STRING, vrs, nvr, nValues, false)) return fmi3Error;
    size_t o = 0;
    for (size_t k = 0; k < nvr; k++) {
        size_t n = 0;
        Cell *c = cells_of(m, vrs[k], &n);
        for (size_t e = 0; e < n; e++) values[o++] = c[e].s ? c[e].s : "";
    }
    return fmi3OK;
}

fmi3Status fmi3SetString(fmi3Instance inst, const fmi3ValueReference vrs[], size_t nvr,
                         const fmi3String values[], size_t nValues) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    if (!check_access(m, "fmi3SetString", T_STRING, vrs, nvr, nValues, true)) return fmi3Error;
    size_t o = 0;
    for (size_t k = 0; k < nvr; k++) {
        size_t n = 0;
        Cell *c = cells_of(m, vrs[k], &n);
        for (size_t e = 0; e < n; e++, o++) {
            if (!values[o]) return fail(m, "fmi3SetString", "a value is NULL");
            char *copy = strdup(values[o]);
            if (!copy) return fail(m, "fmi3SetString", "out of memory");
            free(c[e].s);
            c[e].s = copy;
        }
    }
    return fmi3OK;
}

fmi3Status fmi3GetBinary(fmi3Instance inst, const fmi3ValueReference vrs[], size_t nvr,
                         size_t valueSizes[], fmi3Binary values[], size_t nValues) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    if (!check_access(m, "fmi3GetBinary", T_BINARY, vrs, nvr, nValues, false)) return fmi3Error;
    size_t o = 0;
    for (size_t k = 0; k < nvr; k++) {
        size_t n = 0;
        Cell *c = cells_of(m, vrs[k], &n);
        for (size_t e = 0; e < n; e++, o++) {
            valueSizes[o] = c[e].bin_len;
            values[o] = c[e].bin;
        }
    }
    return fmi3OK;
}

fmi3Status fmi3SetBinary(fmi3Instance inst, const fmi3ValueReference vrs[], size_t nvr,
                         const size_t valueSizes[], const fmi3Binary values[], size_t nValues) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    if (!check_access(m, "fmi3SetBinary", T_BINARY, vrs, nvr, nValues, true)) return fmi3Error;
    size_t o = 0;
    for (size_t k = 0; k < nvr; k++) {
        size_t n = 0;
        Cell *c = cells_of(m, vrs[k], &n);
        for (size_t e = 0; e < n; e++, o++) {
            if (valueSizes[o] && !values[o]) return fail(m, "fmi3SetBinary", "a value is NULL");
            uint8_t *copy = malloc(valueSizes[o] ? valueSizes[o] : 1);
            if (!copy) return fail(m, "fmi3SetBinary", "out of memory");
            if (valueSizes[o]) memcpy(copy, values[o], valueSizes[o]);
            free(c[e].bin);
            c[e].bin = copy;
            c[e].bin_len = valueSizes[o];
        }
    }
    return fmi3OK;
}

fmi3Status fmi3GetClock(fmi3Instance inst, const fmi3ValueReference vrs[], size_t nvr,
                        fmi3Clock values[]) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    if (!check_access(m, "fmi3GetClock", T_CLOCK, vrs, nvr, 0, false)) return fmi3Error;
    for (size_t k = 0; k < nvr; k++) values[k] = cells_of(m, vrs[k], NULL)[0].v.b;
    return fmi3OK;
}

fmi3Status fmi3SetClock(fmi3Instance inst, const fmi3ValueReference vrs[], size_t nvr,
                        const fmi3Clock values[]) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    if (!allowed(m, "fmi3SetClock", B(S_EVENT))) return fmi3Error;
    if (!check_access(m, "fmi3SetClock", T_CLOCK, vrs, nvr, 0, true)) return fmi3Error;
    for (size_t k = 0; k < nvr; k++) cells_of(m, vrs[k], NULL)[0].v.b = values[k];
    return fmi3OK;
}

/* ---- Section 2.3.6-2.3.9: optional capabilities; variable dependencies are not declared ---- */

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance i, fmi3ValueReference vr,
                                               size_t *n) {
    (void)vr; (void)n;
    return unsupported(i, "fmi3GetNumberOfVariableDependencies");
}
fmi3Status fmi3GetVariableDependencies(fmi3Instance i, fmi3ValueReference d, size_t e[],
                                       fmi3ValueReference ind[], size_t ei[],
                                       fmi3DependencyKind k[], size_t n) {
    (void)d; (void)e; (void)ind; (void)ei; (void)k; (void)n;
    return unsupported(i, "fmi3GetVariableDependencies");
}
/* FMU state (section 2.3.6.3; AllTypes3 declares it, the others refuse it). */

/* A saved FMU state: the values of every variable and the model's own counters. The
 * state-machine state is not part of it: fmi3SetFMUState keeps the current mode. */
typedef struct {
    double time;
    uint64_t steps;
    bool terminated_by_model;
    int model_counter;
    Cell **cells;
    size_t *count;
} Snapshot;

#define STATE_STATES                                                                           \
    (B(S_INSTANTIATED) | B(S_INITIALIZATION) | B(S_EVENT) | B(S_STEP) | B(S_TERMINATED) |      \
     B(S_ERROR))

static bool state_allowed(Inst *m, const char *fn) {
    if (!MODEL_HAS_FMU_STATE) {
        log_msg(m, fmi3Error, "%s: not supported by %s (canGetAndSetFMUState = false)", fn,
                MODEL_ID);
        return false;
    }
    return allowed(m, fn, STATE_STATES);
}

static bool copy_cell(VType t, const Cell *from, Cell *to) {
    *to = *from;
    to->s = NULL;
    to->bin = NULL;
    if (t == T_STRING && from->s && !(to->s = strdup(from->s))) return false;
    if (t == T_BINARY) {
        to->bin = malloc(from->bin_len ? from->bin_len : 1);
        if (!to->bin) return false;
        if (from->bin_len) memcpy(to->bin, from->bin, from->bin_len);
    }
    return true;
}

static void free_snapshot(Snapshot *s) {
    if (!s) return;
    for (size_t i = 0; s->cells && i < MODEL_NVARS; i++) {
        for (size_t k = 0; s->cells[i] && k < s->count[i]; k++) free_cell(&s->cells[i][k]);
        free(s->cells[i]);
    }
    free(s->cells);
    free(s->count);
    free(s);
}

static Snapshot *new_snapshot(void) {
    Snapshot *s = calloc(1, sizeof *s);
    if (!s) return NULL;
    s->cells = calloc(MODEL_NVARS, sizeof *s->cells);
    s->count = calloc(MODEL_NVARS, sizeof *s->count);
    if (!s->cells || !s->count) {
        free_snapshot(s);
        return NULL;
    }
    return s;
}

/* Copies variable i's n elements from `from` into a fresh array at *to. */
static bool copy_var(size_t i, Cell *from, size_t n, Cell **to) {
    *to = calloc(n ? n : 1, sizeof(Cell));
    if (!*to) return false;
    for (size_t k = 0; k < n; k++)
        if (!copy_cell(MODEL_VARS[i].type, &from[k], &(*to)[k])) return false;
    return true;
}

fmi3Status fmi3GetFMUState(fmi3Instance inst, fmi3FMUState *state) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    if (!state_allowed(m, "fmi3GetFMUState")) return fmi3Error;
    if (!state) return fail(m, "fmi3GetFMUState", "FMUState is NULL");
    Snapshot *s = *state ? *state : new_snapshot();
    if (!s) return fail(m, "fmi3GetFMUState", "out of memory");
    for (size_t i = 0; i < MODEL_NVARS; i++) {
        for (size_t k = 0; s->cells[i] && k < s->count[i]; k++) free_cell(&s->cells[i][k]);
        free(s->cells[i]);
        s->count[i] = m->count[i];
        if (!copy_var(i, m->cells[i], m->count[i], &s->cells[i])) {
            if (!*state) free_snapshot(s);
            return fail(m, "fmi3GetFMUState", "out of memory");
        }
    }
    s->time = m->time;
    s->steps = m->steps;
    s->terminated_by_model = m->terminated_by_model;
    s->model_counter = m->model_counter;
    *state = s;
    return fmi3OK;
}

fmi3Status fmi3SetFMUState(fmi3Instance inst, fmi3FMUState state) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    if (!state_allowed(m, "fmi3SetFMUState")) return fmi3Error;
    if (!state) return fail(m, "fmi3SetFMUState", "FMUState is NULL");
    Snapshot *s = state;
    Cell **fresh = calloc(MODEL_NVARS, sizeof *fresh);
    bool ok = fresh != NULL;
    for (size_t i = 0; ok && i < MODEL_NVARS; i++)
        ok = copy_var(i, s->cells[i], s->count[i], &fresh[i]);
    if (!ok) {
        for (size_t i = 0; fresh && i < MODEL_NVARS; i++) {
            for (size_t k = 0; fresh[i] && k < s->count[i]; k++) free_cell(&fresh[i][k]);
            free(fresh[i]);
        }
        free(fresh);
        return fail(m, "fmi3SetFMUState", "out of memory");
    }
    free_values(m);
    for (size_t i = 0; i < MODEL_NVARS; i++) {
        m->cells[i] = fresh[i];
        m->count[i] = s->count[i];
    }
    free(fresh);
    m->time = s->time;
    m->steps = s->steps;
    m->terminated_by_model = s->terminated_by_model;
    m->model_counter = s->model_counter;
    return fmi3OK;
}

fmi3Status fmi3FreeFMUState(fmi3Instance inst, fmi3FMUState *state) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    if (!state_allowed(m, "fmi3FreeFMUState")) return fmi3Error;
    if (!state) return fail(m, "fmi3FreeFMUState", "FMUState is NULL");
    free_snapshot(*state);
    *state = NULL;
    return fmi3OK;
}

/* The serialized form: a header (magic, the number of variables, counters), then per variable
 * its element count and per element 8 value bytes and, for String and Binary, a length and the
 * bytes. Little or big endian as the host: a state is read back by the same binary. */
static const uint8_t MAGIC[8] = {'g', 'o', 's', 'f', 'm', 'u', '3', 1};

typedef struct {
    uint8_t *at; /* NULL: only count */
    const uint8_t *in;
    size_t len, pos;
    bool bad;
} Buf;

static void put(Buf *b, const void *p, size_t n) {
    if (b->at) memcpy(b->at + b->pos, p, n);
    b->pos += n;
}

static void take(Buf *b, void *p, size_t n) {
    if (b->bad || b->len - b->pos < n) {
        b->bad = true;
        memset(p, 0, n);
        return;
    }
    memcpy(p, b->in + b->pos, n);
    b->pos += n;
}

static void write_snapshot(const Snapshot *s, Buf *b) {
    uint64_t nvars = MODEL_NVARS, term = s->terminated_by_model;
    int64_t counter = s->model_counter;
    put(b, MAGIC, sizeof MAGIC);
    put(b, &nvars, 8);
    put(b, &s->time, 8);
    put(b, &s->steps, 8);
    put(b, &term, 8);
    put(b, &counter, 8);
    for (size_t i = 0; i < MODEL_NVARS; i++) {
        uint64_t n = s->count[i];
        put(b, &n, 8);
        for (size_t k = 0; k < n; k++) {
            const Cell *c = &s->cells[i][k];
            put(b, &c->v, 8);
            if (MODEL_VARS[i].type == T_STRING) {
                uint64_t l = c->s ? strlen(c->s) : 0;
                put(b, &l, 8);
                put(b, c->s ? c->s : "", l);
            } else if (MODEL_VARS[i].type == T_BINARY) {
                uint64_t l = c->bin_len;
                put(b, &l, 8);
                if (l) put(b, c->bin, l);
            }
        }
    }
}

fmi3Status fmi3SerializedFMUStateSize(fmi3Instance inst, fmi3FMUState state, size_t *size) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    if (!state_allowed(m, "fmi3SerializedFMUStateSize")) return fmi3Error;
    if (!state || !size) return fail(m, "fmi3SerializedFMUStateSize", "an argument is NULL");
    Buf b = {0};
    write_snapshot(state, &b);
    *size = b.pos;
    return fmi3OK;
}

fmi3Status fmi3SerializeFMUState(fmi3Instance inst, fmi3FMUState state, fmi3Byte bytes[],
                                 size_t size) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    if (!state_allowed(m, "fmi3SerializeFMUState")) return fmi3Error;
    if (!state || !bytes) return fail(m, "fmi3SerializeFMUState", "an argument is NULL");
    Buf count = {0};
    write_snapshot(state, &count);
    if (size < count.pos) return fail(m, "fmi3SerializeFMUState", "size is too small");
    Buf b = {.at = bytes};
    write_snapshot(state, &b);
    return fmi3OK;
}

fmi3Status fmi3DeserializeFMUState(fmi3Instance inst, const fmi3Byte bytes[], size_t size,
                                   fmi3FMUState *state) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    if (!state_allowed(m, "fmi3DeserializeFMUState")) return fmi3Error;
    if (!bytes || !state) return fail(m, "fmi3DeserializeFMUState", "an argument is NULL");
    Buf b = {.in = bytes, .len = size};
    uint8_t magic[sizeof MAGIC];
    uint64_t nvars = 0, term = 0;
    int64_t counter = 0;
    take(&b, magic, sizeof magic);
    take(&b, &nvars, 8);
    if (b.bad || memcmp(magic, MAGIC, sizeof MAGIC) || nvars != MODEL_NVARS)
        return fail(m, "fmi3DeserializeFMUState", "not a serialized state of this FMU");
    Snapshot *s = new_snapshot();
    if (!s) return fail(m, "fmi3DeserializeFMUState", "out of memory");
    take(&b, &s->time, 8);
    take(&b, &s->steps, 8);
    take(&b, &term, 8);
    take(&b, &counter, 8);
    s->terminated_by_model = term != 0;
    s->model_counter = (int)counter;
    for (size_t i = 0; i < MODEL_NVARS && !b.bad; i++) {
        uint64_t n = 0;
        take(&b, &n, 8);
        /* Each element takes at least 8 bytes: a larger count cannot be in the buffer. */
        if (b.bad || n > (size - b.pos) / 8) {
            b.bad = true;
            break;
        }
        s->count[i] = n;
        s->cells[i] = calloc(n ? n : 1, sizeof(Cell));
        if (!s->cells[i]) {
            b.bad = true;
            break;
        }
        for (size_t k = 0; k < n && !b.bad; k++) {
            Cell *c = &s->cells[i][k];
            take(&b, &c->v, 8);
            VType t = MODEL_VARS[i].type;
            if (t != T_STRING && t != T_BINARY) continue;
            uint64_t l = 0;
            take(&b, &l, 8);
            if (b.bad || l > size - b.pos) {
                b.bad = true;
                break;
            }
            uint8_t *p = malloc(l + 1);
            if (!p) {
                b.bad = true;
                break;
            }
            take(&b, p, l);
            p[l] = 0;
            if (t == T_STRING) c->s = (char *)p;
            else {
                c->bin = p;
                c->bin_len = l;
            }
        }
    }
    if (b.bad || b.pos != size) {
        free_snapshot(s);
        return fail(m, "fmi3DeserializeFMUState", "the bytes are truncated or malformed");
    }
    if (*state) free_snapshot(*state);
    *state = s;
    return fmi3OK;
}

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance i, const fmi3ValueReference u[], size_t nu,
                                        const fmi3ValueReference k[], size_t nk,
                                        const fmi3Float64 s[], size_t ns, fmi3Float64 r[],
                                        size_t nr) {
    (void)u; (void)nu; (void)k; (void)nk; (void)s; (void)ns; (void)r; (void)nr;
    return unsupported(i, "fmi3GetDirectionalDerivative (providesDirectionalDerivatives = false)");
}
fmi3Status fmi3GetAdjointDerivative(fmi3Instance i, const fmi3ValueReference u[], size_t nu,
                                    const fmi3ValueReference k[], size_t nk,
                                    const fmi3Float64 s[], size_t ns, fmi3Float64 r[],
                                    size_t nr) {
    (void)u; (void)nu; (void)k; (void)nk; (void)s; (void)ns; (void)r; (void)nr;
    return unsupported(i, "fmi3GetAdjointDerivative (providesAdjointDerivatives = false)");
}

/* ---- Section 2.3.10: clocks (intervals and shifts are not declared by any of these FMUs) ---- */

fmi3Status fmi3GetIntervalDecimal(fmi3Instance i, const fmi3ValueReference v[], size_t n,
                                  fmi3Float64 x[], fmi3IntervalQualifier q[]) {
    (void)v; (void)n; (void)x; (void)q;
    return unsupported(i, "fmi3GetIntervalDecimal");
}
fmi3Status fmi3GetIntervalFraction(fmi3Instance i, const fmi3ValueReference v[], size_t n,
                                   fmi3UInt64 c[], fmi3UInt64 r[], fmi3IntervalQualifier q[]) {
    (void)v; (void)n; (void)c; (void)r; (void)q;
    return unsupported(i, "fmi3GetIntervalFraction");
}
fmi3Status fmi3GetShiftDecimal(fmi3Instance i, const fmi3ValueReference v[], size_t n,
                               fmi3Float64 s[]) {
    (void)v; (void)n; (void)s;
    return unsupported(i, "fmi3GetShiftDecimal");
}
fmi3Status fmi3GetShiftFraction(fmi3Instance i, const fmi3ValueReference v[], size_t n,
                                fmi3UInt64 c[], fmi3UInt64 r[]) {
    (void)v; (void)n; (void)c; (void)r;
    return unsupported(i, "fmi3GetShiftFraction");
}
fmi3Status fmi3SetIntervalDecimal(fmi3Instance i, const fmi3ValueReference v[], size_t n,
                                  const fmi3Float64 x[]) {
    (void)v; (void)n; (void)x;
    return unsupported(i, "fmi3SetIntervalDecimal");
}
fmi3Status fmi3SetIntervalFraction(fmi3Instance i, const fmi3ValueReference v[], size_t n,
                                   const fmi3UInt64 c[], const fmi3UInt64 r[]) {
    (void)v; (void)n; (void)c; (void)r;
    return unsupported(i, "fmi3SetIntervalFraction");
}
fmi3Status fmi3SetShiftDecimal(fmi3Instance i, const fmi3ValueReference v[], size_t n,
                               const fmi3Float64 s[]) {
    (void)v; (void)n; (void)s;
    return unsupported(i, "fmi3SetShiftDecimal");
}
fmi3Status fmi3SetShiftFraction(fmi3Instance i, const fmi3ValueReference v[], size_t n,
                                const fmi3UInt64 c[], const fmi3UInt64 r[]) {
    (void)v; (void)n; (void)c; (void)r;
    return unsupported(i, "fmi3SetShiftFraction");
}
fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance i) {
    return unsupported(i, "fmi3EvaluateDiscreteStates");
}

fmi3Status fmi3UpdateDiscreteStates(fmi3Instance inst, fmi3Boolean *needUpdate,
                                    fmi3Boolean *terminate, fmi3Boolean *nominalsChanged,
                                    fmi3Boolean *valuesChanged, fmi3Boolean *nextDefined,
                                    fmi3Float64 *nextTime) {
    Inst *m = inst;
    if (!m) return fmi3Error;
    if (!allowed(m, "fmi3UpdateDiscreteStates", B(S_EVENT))) return fmi3Error;
    if (!needUpdate || !terminate || !nominalsChanged || !valuesChanged || !nextDefined ||
        !nextTime)
        return fail(m, "fmi3UpdateDiscreteStates", "an output argument is NULL");
    model_compute(m);
    *needUpdate = false;
    *terminate = false;
    *nominalsChanged = false;
    *valuesChanged = false;
    *nextDefined = false;
    *nextTime = 0;
    return fmi3OK;
}

/* ---- Section 3.2: Model Exchange (not declared) ---- */

fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance i) {
    return unsupported(i, "fmi3EnterContinuousTimeMode (no ModelExchange)");
}
fmi3Status fmi3CompletedIntegratorStep(fmi3Instance i, fmi3Boolean n, fmi3Boolean *e,
                                       fmi3Boolean *t) {
    (void)n; (void)e; (void)t;
    return unsupported(i, "fmi3CompletedIntegratorStep (no ModelExchange)");
}
fmi3Status fmi3SetTime(fmi3Instance i, fmi3Float64 t) {
    (void)t;
    return unsupported(i, "fmi3SetTime (no ModelExchange)");
}
fmi3Status fmi3SetContinuousStates(fmi3Instance i, const fmi3Float64 x[], size_t n) {
    (void)x; (void)n;
    return unsupported(i, "fmi3SetContinuousStates (no ModelExchange)");
}
fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance i, fmi3Float64 x[], size_t n) {
    (void)x; (void)n;
    return unsupported(i, "fmi3GetContinuousStateDerivatives (no ModelExchange)");
}
fmi3Status fmi3GetEventIndicators(fmi3Instance i, fmi3Float64 x[], size_t n) {
    (void)x; (void)n;
    return unsupported(i, "fmi3GetEventIndicators (no ModelExchange)");
}
fmi3Status fmi3GetContinuousStates(fmi3Instance i, fmi3Float64 x[], size_t n) {
    (void)x; (void)n;
    return unsupported(i, "fmi3GetContinuousStates (no ModelExchange)");
}
fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance i, fmi3Float64 x[], size_t n) {
    (void)x; (void)n;
    return unsupported(i, "fmi3GetNominalsOfContinuousStates (no ModelExchange)");
}
fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance i, size_t *n) {
    (void)n;
    return unsupported(i, "fmi3GetNumberOfEventIndicators (no ModelExchange)");
}
fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance i, size_t *n) {
    (void)n;
    return unsupported(i, "fmi3GetNumberOfContinuousStates (no ModelExchange)");
}

/* ---- Section 4.2: Co-Simulation ---- */

fmi3Status fmi3GetOutputDerivatives(fmi3Instance i, const fmi3ValueReference v[], size_t n,
                                    const fmi3Int32 o[], fmi3Float64 x[], size_t nx) {
    (void)v; (void)n; (void)o; (void)x; (void)nx;
    return unsupported(i, "fmi3GetOutputDerivatives (maxOutputDerivativeOrder = 0)");
}

fmi3Status fmi3DoStep(fmi3Instance inst, fmi3Float64 t, fmi3Float64 h,
                      fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                      fmi3Boolean *eventHandlingNeeded, fmi3Boolean *terminateSimulation,
                      fmi3Boolean *earlyReturn, fmi3Float64 *lastSuccessfulTime) {
    Inst *m = inst;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!m) return fmi3Error;
    if (!allowed(m, "fmi3DoStep", B(S_STEP))) return fmi3Error;
    if (!eventHandlingNeeded || !terminateSimulation || !earlyReturn || !lastSuccessfulTime)
        return fail(m, "fmi3DoStep", "an output argument is NULL");
    char why[160];
    if (m->terminated_by_model)
        return fail(m, "fmi3DoStep", "called after terminateSimulation = true");
    if (!(h > 0)) {
        snprintf(why, sizeof why, "communicationStepSize = %g is not > 0", h);
        return fail(m, "fmi3DoStep", why);
    }
    /* Without FMU states the communication points must follow each other (section 4.2.1). */
    if (fabs(t - m->time) > 1e-9 * (1 + fabs(t))) {
        snprintf(why, sizeof why, "currentCommunicationPoint = %.17g but the FMU is at %.17g",
                 t, m->time);
        return fail(m, "fmi3DoStep", why);
    }
    *eventHandlingNeeded = false;
    *terminateSimulation = false;
    *earlyReturn = false;
    double last = t + h;
    bool terminate = false;
    fmi3Status st = model_step(m, h, &terminate, &last);
    if (st == fmi3Discard) {
        m->time = last;
        *lastSuccessfulTime = last;
        log_msg(m, fmi3Discard, "fmi3DoStep: discarded at t = %.17g", last);
        return fmi3Discard;
    }
    if (st != fmi3OK && st != fmi3Warning) return fail(m, "fmi3DoStep", "the model failed");
    m->steps++;
    m->time = t + h;
    *lastSuccessfulTime = m->time;
    if (terminate) {
        m->terminated_by_model = true;
        *terminateSimulation = true;
    }
    return st;
}

/* ---- Section 5.2: Scheduled Execution (not declared) ---- */

fmi3Status fmi3ActivateModelPartition(fmi3Instance i, fmi3ValueReference c, fmi3Float64 t) {
    (void)c; (void)t;
    return unsupported(i, "fmi3ActivateModelPartition (no ScheduledExecution)");
}
