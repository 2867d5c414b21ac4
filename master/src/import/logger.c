/* The fmi2CallbackLogger of this project's FMU hosts: formats the printf-style message and
 * hands the finished text to a Rust sink. Written in C because stable Rust cannot define
 * variadic functions. One file, one behaviour, for both hosts: the master's build script
 * compiles it with GOS_LOGGER=gos_master_logger, GOS_LOG_SINK=gos_master_log_sink and the
 * memory callbacks, the system tests' with their own names (two hosts may share a binary).
 *
 * The environment pointer is never dereferenced here: the sink decides what it points to.
 * A NULL format is a bug of the FMU, logged as a placeholder; a format vsnprintf rejects is
 * forwarded unformatted rather than lost; a message longer than the stack buffer is
 * formatted into the heap (or truncated if that fails). */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#if !defined(GOS_LOGGER) || !defined(GOS_LOG_SINK)
#error "define GOS_LOGGER and GOS_LOG_SINK (the symbol names of the logger and its Rust sink)"
#endif

extern void GOS_LOG_SINK(void *env, const char *instance, int status, const char *category,
                         const char *text);

void GOS_LOGGER(void *env, const char *instance, int status, const char *category,
                const char *message, ...) {
    char buf[1024];
    va_list ap;
    int n;
    if (message == NULL) {
        GOS_LOG_SINK(env, instance, status, category, "(the FMU logged a NULL message)");
        return;
    }
    va_start(ap, message);
    n = vsnprintf(buf, sizeof buf, message, ap);
    va_end(ap);
    if (n < 0) {
        GOS_LOG_SINK(env, instance, status, category, message);
    } else if ((size_t)n < sizeof buf) {
        GOS_LOG_SINK(env, instance, status, category, buf);
    } else {
        char *big = (char *)malloc((size_t)n + 1);
        if (big == NULL) {
            GOS_LOG_SINK(env, instance, status, category, buf);
            return;
        }
        va_start(ap, message);
        vsnprintf(big, (size_t)n + 1, message, ap);
        va_end(ap);
        GOS_LOG_SINK(env, instance, status, category, big);
        free(big);
    }
}

#ifdef GOS_MEMORY_CALLBACKS
/* fmi2CallbackAllocateMemory and fmi2CallbackFreeMemory, which FMUs built from the FMI SDK
 * templates require to be non-NULL. */
void *gos_master_calloc(size_t nobj, size_t size) { return calloc(nobj, size); }

void gos_master_free(void *obj) { free(obj); }
#endif
