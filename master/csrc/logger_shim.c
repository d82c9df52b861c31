/* The fmi2CallbackLogger of cosim-master.
 *
 * FMI 2.0 declares the logger as a C variadic function (printf-style message and arguments).
 * This shim formats the message with vsnprintf and hands the finished string to a plain,
 * non-variadic sink whose address is the first field of the component environment.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*cosim_log_sink)(void *env, const char *instance, int status,
                               const char *category, const char *message);

/* The component environment handed to fmi2Instantiate starts with the sink. */
typedef struct {
    cosim_log_sink sink;
} cosim_env_head;

void cosim_master_logger(void *env, const char *instance, int status, const char *category,
                         const char *fmt, ...) {
    if (env == NULL) return;
    cosim_log_sink sink = ((cosim_env_head *)env)->sink;
    if (sink == NULL) return;
    if (fmt == NULL) {
        sink(env, instance, status, category, "");
        return;
    }
    char small[1024];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(small, sizeof small, fmt, ap);
    va_end(ap);
    if (n < 0) {
        sink(env, instance, status, category, fmt);
        return;
    }
    if ((size_t)n < sizeof small) {
        sink(env, instance, status, category, small);
        return;
    }
    char *big = malloc((size_t)n + 1);
    if (big == NULL) {
        sink(env, instance, status, category, small); /* truncated, better than nothing */
        return;
    }
    va_start(ap, fmt);
    vsnprintf(big, (size_t)n + 1, fmt, ap);
    va_end(ap);
    sink(env, instance, status, category, big);
    free(big);
}

void *cosim_master_calloc(size_t nobj, size_t size) { return calloc(nobj, size); }

void cosim_master_free(void *obj) { free(obj); }
