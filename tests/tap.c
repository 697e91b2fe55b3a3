/* tap.c: plan, ok, is_double (absolute), is_rel (relative), diag. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include "tap.h"

static int planned, run, failed;

void
plan (int n)
{
  planned = n;
  printf ("1..%d\n", n);
  fflush (stdout);
}

static int
report (int pass, const char *fmt, va_list ap)
{
  run++;
  if (!pass)
    failed++;
  printf ("%sok %d - ", pass ? "" : "not ", run);
  vprintf (fmt, ap);
  putchar ('\n');
  fflush (stdout);
  return pass;
}

int
ok (int pass, const char *fmt, ...)
{
  va_list ap;
  va_start (ap, fmt);
  report (pass, fmt, ap);
  va_end (ap);
  return pass;
}

int
is_double (double got, double want, double tol, const char *fmt, ...)
{
  va_list ap;
  int pass = fabs (got - want) <= tol;
  va_start (ap, fmt);
  report (pass, fmt, ap);
  va_end (ap);
  if (!pass)
    diag ("got %.17g, want %.17g (abs tol %g, off by %g)", got, want, tol, fabs (got - want));
  return pass;
}

int
is_rel (double got, double want, double rel, const char *fmt, ...)
{
  va_list ap;
  int pass = fabs (got - want) <= rel * fabs (want);
  va_start (ap, fmt);
  report (pass, fmt, ap);
  va_end (ap);
  if (!pass)
    diag ("got %.17g, want %.17g (rel tol %g, off by %g)", got, want, rel,
          fabs (got - want) / fabs (want));
  return pass;
}

void
diag (const char *fmt, ...)
{
  va_list ap;
  printf ("# ");
  va_start (ap, fmt);
  vprintf (fmt, ap);
  va_end (ap);
  putchar ('\n');
  fflush (stdout);
}

int
exit_status (void)
{
  if (run != planned)
    diag ("planned %d tests but ran %d", planned, run);
  return failed == 0 && run == planned ? 0 : 1;
}
