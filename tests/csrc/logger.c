/* The C-variadic fmi2CallbackLogger for the system tests (a variadic function can not be
 * defined in stable Rust). It formats the message with vsnprintf and forwards it to the sink
 * whose pointer is the first field of the component environment. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*gos_sink_fn)(void *env, const char *instance, int status, const char *category,
                            const char *message);

struct gos_env {
    gos_sink_fn sink;
};

void gos_test_logger(void *env, const char *instance, int status, const char *category,
                     const char *fmt, ...) {
    char small[1024];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(small, sizeof small, fmt ? fmt : "", ap);
    va_end(ap);
    if (env == NULL) return;
    struct gos_env *e = (struct gos_env *)env;
    if (n < 0) {
        e->sink(env, instance, status, category, "<vsnprintf failed>");
    } else if ((size_t)n < sizeof small) {
        e->sink(env, instance, status, category, small);
    } else {
        char *big = malloc((size_t)n + 1);
        if (big == NULL) return;
        va_start(ap, fmt);
        vsnprintf(big, (size_t)n + 1, fmt, ap);
        va_end(ap);
        e->sink(env, instance, status, category, big);
        free(big);
    }
}
