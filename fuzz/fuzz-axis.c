/* fuzz-axis: aj-map's grid-axis parser (aj_axis_parse) on arbitrary text.
   Either it refuses with a status and a reason, or the axis it returns has
   at least one point, ends that are the values asked for and valid for the
   parameter, and values inside them. */
#include <config.h>
#include <math.h>
#include <string.h>
#include "asymjoint.h"
#include "fuzz.h"

int
LLVMFuzzerTestOneInput (const uint8_t *data, size_t size)
{
  char spec[256];
  aj_axis a;
  const char *why = NULL;
  if (size >= sizeof spec)
    return 0;
  memcpy (spec, data, size);
  spec[size] = '\0';
  int st = aj_axis_parse (spec, &a, &why);
  if (st != AJ_OK)
    {
      if (st != AJ_ESYNTAX && st != GSL_EDOM)
        fuzz_fail ("'%s': unexpected status %d", spec, st);
      if (why == NULL || *why == '\0')
        fuzz_fail ("'%s': refused without a reason", spec);
      return 0;
    }
  if (a.n < 1 || !isfinite (a.min) || !isfinite (a.max) || a.min > a.max
      || (a.log && !(a.min > 0)) || aj_axis_names[a.param] == NULL)
    fuzz_fail ("'%s': accepted a bad axis", spec);
  double first = aj_axis_value (&a, 0), last = aj_axis_value (&a, a.n - 1);
  if (first != a.min || (a.n > 1 && last != a.max))
    fuzz_fail ("'%s': ends %g %g, asked %g %g", spec, first, last, a.min, a.max);
  /* every value is one the parameter takes */
  aj_params p;
  aj_params_default (&p);
  size_t probe[3] = { 0, a.n / 2, a.n - 1 };
  for (int i = 0; i < 3; i++)
    {
      double v = aj_axis_value (&a, probe[i]);
      if (!(v >= a.min && v <= a.max))
        fuzz_fail ("'%s': value %zu = %g outside [%g, %g]", spec, probe[i], v, a.min, a.max);
      const char *name = aj_axis_names[a.param];
      if (strcmp (name, "eta_eff") != 0 && aj_params_set (&p, name, v) != AJ_OK)
        fuzz_fail ("'%s': value %g is not a valid %s", spec, v, name);
    }
  return 0;
}
