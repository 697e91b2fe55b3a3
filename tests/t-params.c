/* t-params: defaults of asymjoint(7) section 1, range checks that name the
   field, setting by name, the eta_eff rule, the reproducible header; numbers
   read and written in the C locale whatever the host program's. */
#include <config.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "asymjoint.h"
#include "tap.h"

static int
rejected (const char *field, double value)
{
  aj_params p;
  const char *bad = NULL;
  aj_params_default (&p);
  int set = aj_params_set (&p, field, value);
  /* Poke the value in directly too: the check must catch it by name. */
  double *slot = NULL;
  if (!strcmp (field, "inertia")) slot = &p.inertia;
  else if (!strcmp (field, "mu_m")) slot = &p.mu_m;
  else if (!strcmp (field, "lmin_fl")) slot = &p.lmin_fl;
  else if (!strcmp (field, "eta_p")) slot = &p.eta_p;
  else if (!strcmp (field, "freq")) slot = &p.freq;
  else if (!strcmp (field, "amplitude")) slot = &p.amplitude;
  else if (!strcmp (field, "gamma")) slot = &p.gamma;
  else if (!strcmp (field, "theta_rest")) slot = &p.theta_rest;
  if (slot)
    *slot = value;
  return set == GSL_EDOM && aj_params_check (&p, &bad) == GSL_EDOM
         && bad != NULL && strcmp (bad, field) == 0;
}

/* A host program under de_DE.UTF-8 (',' the decimal point): the library
   still reads and writes '.'.  The locale is made with localedef in a
   temporary LOCPATH when the system lacks it; without localedef and its
   sources (Debian's locales package) the checks are skipped. */
#define LOCALE_CHECKS 5
static void
host_locale (void)
{
  char dir[] = "/tmp/t-params.XXXXXX", cmd[256];
  const char *why = NULL;
  int made = 0;
  if (setlocale (LC_ALL, "de_DE.UTF-8") == NULL)
    {
      if (mkdtemp (dir) == NULL)
        why = "no temporary directory";
      else
        {
          made = 1;
          snprintf (cmd, sizeof cmd, "localedef -i de_DE -f UTF-8 %s/de_DE.UTF-8 2>/dev/null", dir);
          if (system (cmd) != 0)
            why = "localedef could not make de_DE.UTF-8 (Debian: apt-get install locales)";
          else if (setenv ("LOCPATH", dir, 1) != 0 || setlocale (LC_ALL, "de_DE.UTF-8") == NULL)
            why = "de_DE.UTF-8 made but not loaded";
        }
    }
  if (why)
    for (int i = 0; i < LOCALE_CHECKS; i++)
      ok (1, "host locale de_DE.UTF-8 # SKIP %s", why);
  else
    {
      char text[64], *buf = NULL;
      size_t len = 0;
      aj_axis a;
      aj_params p;
      snprintf (text, sizeof text, "%g", 0.25);
      ok (strcmp (text, "0,25") == 0, "the host prints 0.25 as %s under de_DE.UTF-8", text);
      ok (aj_axis_parse ("amplitude:0.5:1.5:3:lin", &a, NULL) == AJ_OK && a.min == 0.5
          && a.max == 1.5, "aj_axis_parse reads 0.5 and 1.5 under de_DE.UTF-8");
      ok (aj_axis_parse ("amplitude:0,5:1:3:lin", &a, NULL) == AJ_ESYNTAX,
          "and refuses 0,5 there as in the C locale");
      aj_params_default (&p);
      p.lmin_fl = 0.25;
      FILE *f = open_memstream (&buf, &len);
      aj_params_fprint (f, &p);
      fclose (f);
      ok (buf && strstr (buf, "# lmin_fl = 0.25\n") != NULL, "aj_params_fprint writes 0.25");
      snprintf (text, sizeof text, "%g", 0.25);
      ok (strcmp (text, "0,25") == 0, "and the host's locale is as it was (%s)", text);
      free (buf);
      setlocale (LC_ALL, "C");
    }
  if (made)
    {
      snprintf (cmd, sizeof cmd, "rm -rf %s", dir);
      if (system (cmd) != 0)
        diag ("could not remove %s", dir);
    }
}

/* The parameter table (aj_params_info) against the struct and the header:
   every setting is reached by its name, and every header line is a setting
   of the table. */
static void
table_checks (void)
{
  aj_params p, q;
  const aj_param_info *info;
  size_t n = 0, numbers = 0, choices = 0, unique = 1, reach = 1, helped = 1;
  aj_params_default (&p);
  for (; (info = aj_params_info (n)) != NULL; n++)
    {
      for (size_t k = 0; k < n; k++)
        unique &= strcmp (aj_params_info (k)->name, info->name) != 0;
      /* a setting that is shown has a help text and, but for a choice, a value name */
      helped &= info->help == NULL || (info->help[0] != '\0'
                                        && (info->kind == AJ_PARAM_CHOICE) == (info->value_name == NULL));
      double v;
      q = p;
      if (info->kind == AJ_PARAM_NUMBER && info->help != NULL)
        {
          numbers++;
          /* a value in every range: 0.25 (then read back through get) */
          reach &= aj_params_set (&q, info->name, 0.25) == AJ_OK
                   && aj_params_get (&q, info->name, &v) == AJ_OK && v == 0.25
                   && memcmp (&q, &p, sizeof q) != 0;
        }
      else if (info->kind == AJ_PARAM_CHOICE)
        {
          choices++;
          int last = 0;
          while (info->choices[last + 1])
            last++;
          reach &= aj_params_set (&q, info->name, last) == AJ_OK
                   && aj_params_get (&q, info->name, &v) == AJ_OK && v == last
                   && aj_params_set (&q, info->name, last + 1) == GSL_EDOM
                   && aj_params_set (&q, info->name, 0.5) == GSL_EDOM;
        }
      else if (info->kind == AJ_PARAM_EFFECTIVE)   /* the eta_eff rule */
        reach &= aj_params_set (&q, info->name, 1000) == AJ_OK
                 && q.eta_fl == 2000 / (1 + q.mu_m) && q.eta_ext == q.eta_fl
                 && aj_params_set (&q, info->name, -1) == GSL_EDOM;
      else if (info->kind == AJ_PARAM_STOPS)
        reach &= aj_params_set (&q, info->name, 1) == GSL_EINVAL;
    }
  ok (n > 0 && unique, "%zu table entries, each its own name", n);
  ok (helped, "every shown setting has a help text; value names but for choices");
  ok (reach, "every number and choice is set and read by its name, a choice by index");
  q = p;
  ok (aj_params_set (&q, "eta_a", 7) == AJ_OK && q.eta_fl == 7 && q.eta_ext == 7
      && aj_params_set (&q, "lmin", 0.3) == AJ_OK && q.lmin_fl == 0.3 && q.lmin_ext == 0.3,
      "the pair names set both fields");
  q = p;
  ok (aj_params_set (&q, "geometry", AJ_GEOMETRY_PRINTED) == AJ_OK
      && q.geometry == AJ_GEOMETRY_PRINTED && aj_params_set (&q, "drive", AJ_DRIVE_STEP) == AJ_OK
      && q.drive == AJ_DRIVE_STEP, "a choice's index is its enumeration value");
  /* The header: one line a number (angles as _deg), a choice, the stops. */
  char line[256], key[128];
  size_t lines = 0, known = 1;
  FILE *f = tmpfile ();
  aj_params_fprint (f, &p);
  rewind (f);
  while (fgets (line, sizeof line, f) && sscanf (line, "# %127s =", key) == 1)
    {
      size_t len = strlen (key);
      const aj_param_info *found = NULL;
      int deg = len > 4 && strcmp (key + len - 4, "_deg") == 0;
      if (deg)
        key[len - 4] = '\0';
      for (size_t k = 0; (info = aj_params_info (k)) != NULL; k++)
        if (strcmp (info->name, key) == 0)
          found = info;
      known &= found != NULL && deg == (found->angle != 0);
      lines++;
    }
  fclose (f);
  ok (known, "every header key is a table entry, _deg exactly for the angles");
  ok (lines == numbers + choices + 1, "the header: %zu numbers, %zu choices and the stops "
      "(%zu lines)", numbers, choices, lines);
  q = p;
  ok (aj_params_set (&q, "joint_lo", -1) == AJ_OK && q.joint_lo == -1
      && aj_params_expect ("joint_range") != NULL && aj_params_expect ("nonesuch") == NULL,
      "the stops' fields are set by name; joint_range has a range in words");
}

int
main (void)
{
  aj_params p;
  const char *bad = "unset";
  double v;
  plan (54);

  aj_params_default (&p);
  ok (aj_params_check (&p, &bad) == AJ_OK && bad == NULL, "defaults pass the check");
  ok (p.eta_fl == 1000 && p.eta_ext == 1000 && p.eta_p == 1 && p.mu_j == 1
      && p.mu_m == 1 && p.gamma == 1 && p.inertia == 0.1, "model defaults of asymjoint(7)");
  ok (p.lmin_fl == 0.5 && p.lmin_ext == 0.5 && fabs (p.theta_rest - M_PI / 2) < 1e-15
      && p.amplitude == 1 && p.freq == 1, "L_min, theta_rest, a, f defaults");
  ok (p.geometry == AJ_GEOMETRY_EXCURSION && p.gating == AJ_GATING_NONE
      && p.gravity == AJ_GRAVITY_HANGING && p.drive == AJ_DRIVE_ALTERNATING,
      "default conventions and drive");

  ok (rejected ("inertia", 0), "J = 0 rejected and named");
  ok (rejected ("inertia", -0.3), "J < 0 rejected");
  ok (rejected ("mu_m", 0), "mu_m = 0 rejected");
  ok (rejected ("lmin_fl", 1), "L_min = 1 rejected");
  ok (rejected ("eta_p", -1e-9), "negative eta_p rejected");
  ok (rejected ("freq", 0), "f = 0 rejected");
  ok (rejected ("amplitude", -0.5), "negative amplitude rejected");
  ok (rejected ("gamma", NAN), "NaN gamma rejected");
  ok (rejected ("theta_rest", INFINITY), "infinite theta_rest rejected");

  aj_params_default (&p);
  p.stop_db = -2;
  ok (aj_params_check (&p, &bad) == GSL_EDOM && strcmp (bad, "stop_db") == 0,
      "stop_db above pass_db rejected");
  aj_params_default (&p);
  p.geometry = (aj_geometry) 7;
  ok (aj_params_check (&p, &bad) == GSL_EDOM && strcmp (bad, "geometry") == 0,
      "bad enumeration rejected and named");

  aj_params_default (&p);
  ok (aj_params_set (&p, "eta_a", 37.5) == AJ_OK && p.eta_fl == 37.5 && p.eta_ext == 37.5,
      "eta_a sets both muscles");
  ok (aj_params_set (&p, "lmin", 0.27) == AJ_OK && p.lmin_fl == 0.27 && p.lmin_ext == 0.27,
      "lmin sets both muscles");
  ok (aj_params_set (&p, "inertia", -1) == GSL_EDOM && p.inertia == 0.1,
      "an out-of-range set leaves the field unchanged");
  ok (aj_params_set (&p, "no_such", 1) == GSL_EINVAL, "unknown name is EINVAL");
  ok (aj_params_get (&p, "lmin_ext", &v) == AJ_OK && v == 0.27, "get by name");
  ok (aj_params_expect ("mu_m") && strstr (aj_params_expect ("mu_m"), "> 0"),
      "expected range is described");
  ok (aj_params_expect ("lmin") && strstr (aj_params_expect ("lmin"), "[0, 1)"),
      "expected range of an alias");

  aj_params_default (&p);
  p.mu_m = 3.7;
  ok (aj_params_set_eta_eff (&p, 1234) == AJ_OK, "eta_eff accepted");
  is_rel (p.eta_fl, 2 * 1234 / 4.7, 1e-15, "eta_eff rule, flexor");
  is_rel (p.eta_ext, 2 * 1234 / 4.7, 1e-15, "eta_eff rule, extensor");
  ok (aj_params_set_eta_eff (&p, -1) == GSL_EDOM, "negative eta_eff rejected");

  ok (aj_name_lookup (aj_drive_names, "cocontract") == AJ_DRIVE_COCONTRACT
      && aj_name_lookup (aj_gating_names, "activation") == AJ_GATING_ACTIVATION
      && aj_name_lookup (aj_geometry_names, "Printed") == -1,
      "names looked up exactly");

  /* The header round-trips every value exactly. */
  aj_params_default (&p);
  p.inertia = 0.1 + 1e-16 * 3;
  p.theta_rest = 1.234567890123;
  FILE *f = tmpfile ();
  aj_params_fprint (f, &p);
  rewind (f);
  char line[200];
  double inertia = 0, rest = 0;
  int lines = 0, gating = 0, range_none = 0, force = 0;
  while (fgets (line, sizeof line, f))
    {
      lines++;
      sscanf (line, "# inertia = %lf", &inertia);
      sscanf (line, "# theta_rest_deg = %lf", &rest);
      gating |= strcmp (line, "# gating = none\n") == 0;
      range_none |= strcmp (line, "# joint_range_deg = none\n") == 0;
      force |= strcmp (line, "# muscle_force = signed\n") == 0;
    }
  fclose (f);
  ok (inertia == p.inertia, "inertia round-trips through the header");
  is_rel (rest * M_PI / 180, p.theta_rest, 1e-15, "theta_rest printed in degrees");
  /* 19 numbers, 5 names, the two stops on one line */
  ok (gating && range_none && force && lines == 25,
      "conventions printed by name, one line per field, the stops on one line");

  /* The physical options: defaults, ranges, the stops' line. */
  aj_params_default (&p);
  ok (p.muscle_force == AJ_MUSCLE_SIGNED && isinf (p.joint_lo) && p.joint_lo < 0
      && isinf (p.joint_hi) && p.joint_hi > 0 && p.stop_stiffness == 1e5
      && p.stop_damping == 0.5, "defaults: signed forces, no stops, k_s 1e5, zeta_s 0.5");
  ok (aj_params_set (&p, "stop_stiffness", 0) == GSL_EDOM
      && aj_params_set (&p, "stop_damping", -0.1) == GSL_EDOM
      && aj_params_set (&p, "stop_damping", 0) == AJ_OK, "k_s > 0, zeta_s >= 0");
  {
    const char *named = NULL;
    aj_params q = p;
    q.joint_lo = 2, q.joint_hi = 1;
    ok (aj_params_check (&q, &named) == GSL_EDOM && named && strcmp (named, "joint_lo") == 0,
        "joint_lo >= joint_hi rejected and named");
    q.joint_lo = NAN, q.joint_hi = 1;
    ok (aj_params_check (&q, NULL) == GSL_EDOM, "a NaN stop rejected");
    q.joint_lo = INFINITY, q.joint_hi = INFINITY;
    ok (aj_params_check (&q, NULL) == GSL_EDOM, "a low stop at +inf rejected");
    q.joint_lo = -INFINITY, q.joint_hi = 1;
    ok (aj_params_check (&q, NULL) == AJ_OK, "one stop alone accepted");
    q.muscle_force = 2;
    ok (aj_params_check (&q, &named) == GSL_EDOM && strcmp (named, "muscle_force") == 0,
        "bad muscle_force rejected and named");
    q = p;
    q.joint_lo = 0, q.joint_hi = M_PI;
    q.muscle_force = AJ_MUSCLE_TENSION;
    f = tmpfile ();
    aj_params_fprint (f, &q);
    rewind (f);
    int seen = 0;
    while (fgets (line, sizeof line, f))
      seen += strcmp (line, "# joint_range_deg = 0:180\n") == 0
              || strcmp (line, "# muscle_force = tension\n") == 0;
    fclose (f);
    ok (seen == 2, "stops printed in degrees as LO:HI, tension by name");
  }

  table_checks ();

  ok (strcmp (aj_strerror (AJ_ENOEQUIL), aj_strerror (AJ_ENOTSTABLE)) != 0
      && strcmp (aj_strerror (AJ_ESYNTAX), aj_strerror (GSL_EDOM)) != 0,
      "every code has its own message");
  ok (aj_strerror (GSL_EMAXITER) != NULL && strlen (aj_strerror (GSL_EMAXITER)) > 0,
      "GSL codes pass through aj_strerror");
  ok (strcmp (aj_version (), PACKAGE_VERSION) == 0, "aj_version");
  host_locale ();
  return exit_status ();
}
