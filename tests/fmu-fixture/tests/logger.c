/* A test logger for the C API tests: formats the variadic message like a real importer and
   keeps the last one and a count, so Rust tests can assert what the FMU reported. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static char last_message[4096];
static char last_instance[256];
static char last_category[256];
static int last_status = -1;
static int message_count = 0;

void fixture_test_logger(void *env, const char *instance, int status, const char *category,
                         const char *fmt, ...) {
    va_list ap;
    (void)env;
    va_start(ap, fmt);
    vsnprintf(last_message, sizeof last_message, fmt, ap);
    va_end(ap);
    snprintf(last_instance, sizeof last_instance, "%s", instance ? instance : "(null)");
    snprintf(last_category, sizeof last_category, "%s", category ? category : "(null)");
    last_status = status;
    message_count++;
}

const char *fixture_test_last_message(void) { return last_message; }
const char *fixture_test_last_instance(void) { return last_instance; }
const char *fixture_test_last_category(void) { return last_category; }
int fixture_test_last_status(void) { return last_status; }
int fixture_test_message_count(void) { return message_count; }
