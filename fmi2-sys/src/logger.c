/* The fmi2CallbackLogger is C-variadic (FMI 2.0, fmi2FunctionTypes.h) and stable Rust
 * cannot define a variadic function. This shim formats the message with vsnprintf and
 * hands the finished text to a non-variadic sink kept in the component environment. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*tern_sink)(void *user, const char *instance, int status,
                          const char *category, const char *message);

typedef struct {
  tern_sink sink;
  void *user;
} tern_log_env;

void tern_fmi2_logger(void *env, const char *instance, int status,
                      const char *category, const char *format, ...) {
  tern_log_env *e = (tern_log_env *)env;
  if (e == NULL || e->sink == NULL) return;
  if (format == NULL) format = "";
  char small[1024];
  va_list ap, ap2;
  va_start(ap, format);
  va_copy(ap2, ap);
  int n = vsnprintf(small, sizeof small, format, ap);
  va_end(ap);
  if (n < 0) {
    e->sink(e->user, instance, status, category, "(unformattable log message)");
  } else if ((size_t)n < sizeof small) {
    e->sink(e->user, instance, status, category, small);
  } else {
    char *big = (char *)malloc((size_t)n + 1);
    if (big != NULL) {
      vsnprintf(big, (size_t)n + 1, format, ap2);
      e->sink(e->user, instance, status, category, big);
      free(big);
    } else {
      e->sink(e->user, instance, status, category, small);
    }
  }
  va_end(ap2);
}
