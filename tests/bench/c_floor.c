/* The C floor of bench_masters.py: six Passthrough instances in a ring driven by direct FMI 2.0 calls, the
 * least any master can do per macro step (Jacobi: set u_i = y_(i-1) for all, doStep all, get y for all).
 *
 * Build: cc -O2 -o c_floor c_floor.c -ldl
 * Run:   ./c_floor BINARY.so GUID RESOURCE_URI STEPS [H]
 * Prints "c_floor steps=N us_per_step=X checksum=Y" (the checksum keeps the work observable).
 */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
typedef int fmi2Status;
typedef const char *fmi2String;

typedef struct {
    void (*logger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component (*Instantiate)(fmi2String, int, fmi2String, fmi2String, const fmi2CallbackFunctions *,
                                     fmi2Boolean, fmi2Boolean);
typedef fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
typedef fmi2Status (*Simple)(fmi2Component);
typedef fmi2Status (*GetSetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
typedef fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
typedef void (*FreeInstance)(fmi2Component);

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    (void)env;
    if (status == 0) return;
    va_list ap;
    va_start(ap, message);
    fprintf(stderr, "[%s] %s (%d): ", name, category, status);
    vfprintf(stderr, message, ap);
    fprintf(stderr, "\n");
    va_end(ap);
}

static void *sym(void *lib, const char *name) {
    void *p = dlsym(lib, name);
    if (!p) {
        fprintf(stderr, "c_floor: missing symbol %s\n", name);
        exit(2);
    }
    return p;
}

#define N 6

int main(int argc, char **argv) {
    if (argc < 5) {
        fprintf(stderr, "usage: %s BINARY.so GUID RESOURCE_URI STEPS [H]\n", argv[0]);
        return 2;
    }
    long steps = atol(argv[4]);
    double h = argc > 5 ? atof(argv[5]) : 0.1;
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "c_floor: %s\n", dlerror());
        return 2;
    }
    Instantiate inst = (Instantiate)sym(lib, "fmi2Instantiate");
    SetupExperiment setup = (SetupExperiment)sym(lib, "fmi2SetupExperiment");
    Simple enter = (Simple)sym(lib, "fmi2EnterInitializationMode");
    Simple exit_ = (Simple)sym(lib, "fmi2ExitInitializationMode");
    Simple terminate = (Simple)sym(lib, "fmi2Terminate");
    GetSetReal get = (GetSetReal)sym(lib, "fmi2GetReal");
    GetSetReal set = (GetSetReal)sym(lib, "fmi2SetReal");
    DoStep step = (DoStep)sym(lib, "fmi2DoStep");
    FreeInstance free_ = (FreeInstance)sym(lib, "fmi2FreeInstance");
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    fmi2Component c[N];
    const fmi2ValueReference vr_u = 0, vr_y = 1, vr_gain = 2, vr_offset = 3;
    double y[N], u[N];
    for (int i = 0; i < N; i++) {
        char name[16];
        snprintf(name, sizeof name, "p%d", i + 1);
        c[i] = inst(name, 1 /* fmi2CoSimulation */, argv[2], argv[3], &cb, 0, 0);
        if (!c[i]) {
            fprintf(stderr, "c_floor: fmi2Instantiate failed\n");
            return 1;
        }
        double gain = 0.9 + 0.01 * (i + 1), offset = (i % 2 ? 0.25 : -0.25);
        if (setup(c[i], 0, 0.0, 0.0, 0, 0.0) || enter(c[i]) || set(c[i], &vr_gain, 1, &gain) ||
            set(c[i], &vr_offset, 1, &offset) || exit_(c[i]) || get(c[i], &vr_y, 1, &y[i])) {
            fprintf(stderr, "c_floor: initialization failed\n");
            return 1;
        }
    }
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    double t = 0.0;
    for (long k = 0; k < steps; k++) {
        for (int i = 0; i < N; i++) {
            u[i] = y[(i + N - 1) % N];
            if (set(c[i], &vr_u, 1, &u[i])) return 1;
        }
        for (int i = 0; i < N; i++)
            if (step(c[i], t, h, 1)) return 1;
        for (int i = 0; i < N; i++)
            if (get(c[i], &vr_y, 1, &y[i])) return 1;
        t += h;
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    double us = ((t1.tv_sec - t0.tv_sec) * 1e6 + (t1.tv_nsec - t0.tv_nsec) / 1e3) / (double)steps;
    double sum = 0;
    for (int i = 0; i < N; i++) sum += y[i];
    for (int i = 0; i < N; i++) {
        terminate(c[i]);
        free_(c[i]);
    }
    printf("c_floor steps=%ld us_per_step=%.4f checksum=%.17g\n", steps, us, sum);
    return 0;
}
