/* fmi2CallbackLogger for the Rust master: formats the printf-style message and hands the
 * finished text to a Rust sink. Written in C because stable Rust cannot define variadic
 * functions. Also provides the allocate/free callbacks (calloc/free), which FMUs built from
 * the FMI SDK templates require to be non-NULL. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

extern void gos_master_log_sink(void *env, const char *instance, int status,
                                const char *category, const char *text);

void gos_master_logger(void *env, const char *instance, int status, const char *category,
                       const char *message, ...) {
    char buf[1024];
    va_list ap;
    int n;
    if (message == NULL) {
        gos_master_log_sink(env, instance, status, category, "");
        return;
    }
    va_start(ap, message);
    n = vsnprintf(buf, sizeof buf, message, ap);
    va_end(ap);
    if (n < 0) {
        /* Invalid format: forward it unformatted rather than lose the message. */
        gos_master_log_sink(env, instance, status, category, message);
    } else if ((size_t)n < sizeof buf) {
        gos_master_log_sink(env, instance, status, category, buf);
    } else {
        char *big = (char *)malloc((size_t)n + 1);
        if (big == NULL) {
            gos_master_log_sink(env, instance, status, category, buf);
            return;
        }
        va_start(ap, message);
        vsnprintf(big, (size_t)n + 1, message, ap);
        va_end(ap);
        gos_master_log_sink(env, instance, status, category, big);
        free(big);
    }
}

void *gos_master_calloc(size_t nobj, size_t size) { return calloc(nobj, size); }

void gos_master_free(void *obj) { free(obj); }
