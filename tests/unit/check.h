/* check.h — a tiny unit-test harness: CHECK(cond), CHECK_NEAR(a, b, tol), and a summary.
 * Each test program returns 0 when every check passed, 1 otherwise (automake's protocol). */
#ifndef PN_CHECK_H
#define PN_CHECK_H
#include <stdio.h>
#include <math.h>

static int check_failures, check_count;

#define CHECK(cond) do { check_count++; if (!(cond)) { check_failures++; \
  fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); } } while (0)

#define CHECK_NEAR(a, b, tol) do { double ca_ = (a), cb_ = (b); check_count++; \
  if (!(fabs(ca_ - cb_) <= (tol))) { check_failures++; \
    fprintf(stderr, "%s:%d: check failed: %s = %.9g, expected %s = %.9g (tol %g)\n", \
            __FILE__, __LINE__, #a, ca_, #b, cb_, (double)(tol)); } } while (0)

static inline int check_summary(const char *name) {
  printf("%s: %d checks, %d failed\n", name, check_count, check_failures);
  return check_failures ? 1 : 0;
}
#endif
