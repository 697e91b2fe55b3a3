/* axis.c: a map's axes: the parameters a grid may run over, parsing
   NAME:MIN:MAX:N[:log|lin] (each value checked against the parameter's
   range), and the value at a grid index. */
#include <config.h>
#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "internal.h"

const char *const aj_axis_names[] = { "eta_a", "eta_fl", "eta_ext", "eta_eff", "eta_p",
  "mu_j", "mu_m", "gamma", "inertia", "lmin", "freq", "amplitude", NULL };

static int
axis_fail (const char **why, const char *text, int status)
{
  if (why)
    *why = text;
  return aj__fail (status);
}

static int
parse_number (const char *s, size_t len, double *v)
{
  char buf[64], *end;
  if (len == 0 || len >= sizeof buf || isspace ((unsigned char) *s))   /* strtod would skip it */
    return 0;
  memcpy (buf, s, len);
  buf[len] = '\0';
  aj__numeric locale = aj__c_numeric ();
  *v = strtod (buf, &end);
  aj__host_numeric (locale);
  return *end == '\0' && isfinite (*v);
}

int
aj_axis_parse (const char *spec, aj_axis *axis, const char **why)
{
  const char *field[6];
  size_t len[6], nf = 0;
  const char *p = spec;
  while (nf < 6)
    {
      const char *colon = strchr (p, ':');
      field[nf] = p;
      len[nf] = colon ? (size_t) (colon - p) : strlen (p);
      nf++;
      if (!colon)
        break;
      p = colon + 1;
    }
  if (nf < 4 || nf > 5 || (nf == 5 && strchr (field[4], ':')))
    return axis_fail (why, "expected NAME:MIN:MAX:N[:log|lin]", AJ_ESYNTAX);
  aj_axis a = { .param = -1, .log = 1 };
  for (int i = 0; aj_axis_names[i]; i++)
    if (strlen (aj_axis_names[i]) == len[0] && strncmp (aj_axis_names[i], field[0], len[0]) == 0)
      a.param = i;
  if (a.param < 0)
    return axis_fail (why, "unknown parameter (eta_a eta_fl eta_ext eta_eff eta_p mu_j mu_m "
                      "gamma inertia lmin freq amplitude)", AJ_ESYNTAX);
  if (!parse_number (field[1], len[1], &a.min) || !parse_number (field[2], len[2], &a.max))
    return axis_fail (why, "MIN and MAX must be finite numbers", AJ_ESYNTAX);
  char nbuf[32], *end;
  if (len[3] == 0 || len[3] >= sizeof nbuf || isspace ((unsigned char) *field[3]))
    return axis_fail (why, "N must be a whole number >= 1", AJ_ESYNTAX);
  memcpy (nbuf, field[3], len[3]);
  nbuf[len[3]] = '\0';
  long n = strtol (nbuf, &end, 10);
  if (*end != '\0' || n < 1 || n > 100000000)
    return axis_fail (why, "N must be a whole number from 1 to 1e8", AJ_ESYNTAX);
  a.n = (size_t) n;
  if (nf == 5)
    {
      if (strcmp (field[4], "log") == 0)
        a.log = 1;
      else if (strcmp (field[4], "lin") == 0)
        a.log = 0;
      else
        return axis_fail (why, "the scale must be log or lin", AJ_ESYNTAX);
    }
  if (a.min > a.max)
    return axis_fail (why, "MIN is above MAX", GSL_EDOM);
  if (a.log && a.min <= 0)
    return axis_fail (why, "a log axis needs MIN > 0 (say :lin)", GSL_EDOM);
  /* Both ends must be valid values of the parameter. */
  aj_params probe;
  aj_params_default (&probe);
  for (int end_i = 0; end_i < 2; end_i++)
    {
      double v = end_i ? a.max : a.min;
      if (aj_params_set (&probe, aj_axis_names[a.param], v) != AJ_OK)
        return axis_fail (why, "an end is outside the parameter's range", GSL_EDOM);
    }
  *axis = a;
  return AJ_OK;
}

double
aj_axis_value (const aj_axis *a, size_t i)
{
  if (a->n == 1 || i == 0)
    return a->min;
  if (i + 1 >= a->n)
    return a->max;
  double u = (double) i / (double) (a->n - 1);
  if (!a->log)
    return a->min + (a->max - a->min) * u;
  double ratio = a->max / a->min;
  if (isfinite (ratio))
    return a->min * pow (ratio, u);
  /* Over 308 decades the ratio overflows: step in logarithms instead. */
  return exp (log (a->min) + (log (a->max) - log (a->min)) * u);
}

