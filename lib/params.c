/* params.c: defaults, range checks by field name, the eta_eff rule, and the
   "# name = value" header that makes every output reproducible. */
#include <config.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "internal.h"

const char *const aj_geometry_names[] = { "excursion", "printed", NULL };
const char *const aj_gating_names[] = { "none", "activation", NULL };
const char *const aj_gravity_names[] = { "hanging", "printed", NULL };
const char *const aj_muscle_force_names[] = { "signed", "tension", NULL };
const char *const aj_drive_names[] = { "alternating", "cocontract", "extensor",
                                       "flexor", "none", "step", NULL };

int
aj_name_lookup (const char *const names[], const char *name)
{
  for (int i = 0; names[i] != NULL; i++)
    if (strcmp (names[i], name) == 0)
      return i;
  return -1;
}

/* The ranges of asymjoint(7) section 1. */
typedef enum { RANGE_ANY, RANGE_NONNEG, RANGE_POS, RANGE_UNIT, RANGE_STOP,
               RANGE_CHOICE } range;

static const char *const range_words[] = {
  [RANGE_ANY] = "a finite number",
  [RANGE_NONNEG] = "a finite number >= 0",
  [RANGE_POS] = "a finite number > 0",
  [RANGE_UNIT] = "a number in [0, 1)",
  [RANGE_STOP] = "a number, or -inf or inf for no stop",
  [RANGE_CHOICE] = "the index of one of its names",
};

/* The one list of the parameters: what aj_params_set/get/check/fprint
   work from, and what aj_params_info shows front ends (options, help).
   In the order a help text lists them; the header writes the numbers in
   this order, then the choices, then the end stops. */
typedef struct
{
  aj_param_info info;
  size_t offset;      /* NUMBER, CHOICE: the field */
  range range;
  const char *first, *second;   /* BOTH, STOPS: the two fields */
} field;

#define AT(name) offsetof (aj_params, name)
#define NUM(group, name, range, angle, value_name, help) \
  { { #name, AJ_PARAM_NUMBER, group, angle, NULL, value_name, help }, AT (name), range, NULL, NULL }
#define BOTH(name, first, second, value_name, help) \
  { { #name, AJ_PARAM_BOTH, AJ_PARAM_JOINT, 0, NULL, value_name, help }, 0, RANGE_ANY, \
    #first, #second }
#define CHOICE(group, name, names, help) \
  { { #name, AJ_PARAM_CHOICE, group, 0, names, NULL, help }, AT (name), RANGE_CHOICE, NULL, NULL }
#define J AJ_PARAM_JOINT
static const field fields[] = {
  BOTH (eta_a, eta_fl, eta_ext, "X", "both muscles' stiffness-to-damping ratio"),
  NUM (J, eta_fl, RANGE_NONNEG, 0, "X", "flexor's eta_a"),
  NUM (J, eta_ext, RANGE_NONNEG, 0, "X", "extensor's eta_a"),
  { { "eta_eff", AJ_PARAM_EFFECTIVE, J, 0, NULL, "X",
      "fixed total capacity: eta_fl = eta_ext = 2X/(1+mu_m)" }, 0, RANGE_NONNEG, NULL, NULL },
  NUM (J, eta_p, RANGE_NONNEG, 0, "X", "passive stiffness-to-damping ratio"),
  NUM (J, mu_j, RANGE_NONNEG, 0, "X", "active-to-passive torque ratio"),
  NUM (J, mu_m, RANGE_POS, 0, "X", "extensor-to-flexor strength ratio, > 0"),
  NUM (J, gamma, RANGE_NONNEG, 0, "X", "load"),
  NUM (J, inertia, RANGE_POS, 0, "X", "moment of inertia J, > 0"),
  BOTH (lmin, lmin_fl, lmin_ext, "X", "both muscles' length at full activation, [0, 1)"),
  NUM (J, lmin_fl, RANGE_UNIT, 0, "X", "flexor's L_min"),
  NUM (J, lmin_ext, RANGE_UNIT, 0, "X", "extensor's L_min"),
  NUM (J, theta_rest, RANGE_ANY, 1, "DEG", "rest angle in degrees"),
  CHOICE (J, geometry, aj_geometry_names, "muscle lengths"),
  CHOICE (J, gating, aj_gating_names, "sigma(A) factor on force"),
  CHOICE (J, gravity, aj_gravity_names, "load gamma sin(theta - theta_rest)"),
  /* the drive's help explains the step, which only time series take */
  CHOICE (AJ_PARAM_DRIVE, drive, aj_drive_names,
          "step: from t = 0 the extensor at op-ext + A and the\n"
          "flexor at op-fl - A (the alternating drive's s = 1)"),
  CHOICE (J, muscle_force, aj_muscle_force_names,
          "tension: muscles only pull, F <- min(F, 0)\n(signed: as Eq. 4, they may push)"),
  { { "joint_range", AJ_PARAM_STOPS, J, 1, NULL, "LO:HI|none",
      "end stops at absolute angles LO < HI,\n"
      "degrees: a penalty spring and a one-way damper" }, 0, RANGE_STOP, "joint_lo", "joint_hi" },
  NUM (J, joint_lo, RANGE_STOP, 1, NULL, NULL),     /* set as joint_range */
  NUM (J, joint_hi, RANGE_STOP, 1, NULL, NULL),
  NUM (J, stop_stiffness, RANGE_POS, 0, "K", "end-stop stiffness k_s, > 0"),
  NUM (J, stop_damping, RANGE_NONNEG, 0, "Z", "end-stop damping ratio zeta_s, >= 0: c_s =\n"
       "2 Z sqrt(k_s J), only while moving deeper"),
  NUM (AJ_PARAM_DRIVE, amplitude, RANGE_NONNEG, 0, "A", "activation amplitude, >= 0"),
  NUM (AJ_PARAM_FREQ, freq, RANGE_POS, 0, "F", "frequency, cycles per unit time, > 0"),
  NUM (AJ_PARAM_PHASE, phase, RANGE_ANY, 1, "DEG", "drive phase: s = sin(2 pi F t + phase)"),
  NUM (AJ_PARAM_OPPOINT, op_fl, RANGE_ANY, 0, "A", "operating-point flexor activation"),
  NUM (AJ_PARAM_OPPOINT, op_ext, RANGE_ANY, 0, "A", "operating-point extensor activation"),
  NUM (AJ_PARAM_REGIME, pass_db, RANGE_ANY, 0, "DB", "regime I when rho >= DB"),
  NUM (AJ_PARAM_REGIME, stop_db, RANGE_ANY, 0, "DB", "regime III when rho <= DB"),
};
#undef J
#undef CHOICE
#undef BOTH
#undef NUM
#undef AT
#define NFIELDS (sizeof fields / sizeof fields[0])

/* The choices are read and written as int through their offset. */
_Static_assert (sizeof (aj_geometry) == sizeof (int) && sizeof (aj_gating) == sizeof (int)
                && sizeof (aj_gravity) == sizeof (int) && sizeof (aj_drive_kind) == sizeof (int)
                && sizeof (aj_muscle_force) == sizeof (int), "enumerations are ints");

const aj_param_info *
aj_params_info (size_t i)
{
  return i < NFIELDS ? &fields[i].info : NULL;
}

void
aj_params_default (aj_params *p)
{
  *p = (aj_params) {
    .eta_fl = 1000, .eta_ext = 1000, .eta_p = 1, .mu_j = 1, .mu_m = 1,
    .gamma = 1, .inertia = 0.1, .lmin_fl = 0.5, .lmin_ext = 0.5,
    .theta_rest = AJ_PI / 2,
    .geometry = AJ_GEOMETRY_EXCURSION, .gating = AJ_GATING_NONE,
    .gravity = AJ_GRAVITY_HANGING, .muscle_force = AJ_MUSCLE_SIGNED,
    .joint_lo = -INFINITY, .joint_hi = INFINITY, .stop_stiffness = 1e5,
    .stop_damping = 0.5,
    .drive = AJ_DRIVE_ALTERNATING, .amplitude = 1, .freq = 1, .phase = 0,
    .op_fl = 0, .op_ext = 0, .pass_db = -3, .stop_db = -20,
  };
}

static int
in_range (range r, double v)
{
  if (r == RANGE_STOP)
    return !isnan (v);
  if (!isfinite (v))
    return 0;
  switch (r)
    {
    case RANGE_NONNEG: return v >= 0;
    case RANGE_POS: return v > 0;
    case RANGE_UNIT: return v >= 0 && v < 1;
    default: return 1;
    }
}

static double *
slot (aj_params *p, const field *f)
{
  return (double *) ((char *) p + f->offset);
}

static int *
choice_slot (aj_params *p, const field *f)
{
  return (int *) ((char *) p + f->offset);
}

/* The number of names of a choice. */
static int
nchoices (const field *f)
{
  int n = 0;
  while (f->info.choices[n] != NULL)
    n++;
  return n;
}

static const field *
find (const char *name)
{
  for (size_t i = 0; i < NFIELDS; i++)
    if (strcmp (fields[i].info.name, name) == 0)
      return &fields[i];
  return NULL;
}

/* A field's value is in its range (a choice: one of its names). */
static int
field_ok (const aj_params *p, const field *f)
{
  if (f->info.kind == AJ_PARAM_CHOICE)
    return (unsigned) *choice_slot ((aj_params *) p, f) < (unsigned) nchoices (f);
  return f->info.kind != AJ_PARAM_NUMBER || in_range (f->range, *slot ((aj_params *) p, f));
}

int
aj_params_check (const aj_params *p, const char **bad_field)
{
  const char *bad = NULL;
  for (size_t i = 0; i < NFIELDS && bad == NULL; i++)
    if (!field_ok (p, &fields[i]))
      bad = fields[i].info.name;
  if (bad == NULL && !(p->stop_db < p->pass_db))
    bad = "stop_db";
  /* lo < hi; a side is absent only as -inf below or inf above */
  if (bad == NULL && !(p->joint_lo < p->joint_hi && p->joint_lo < INFINITY))
    bad = "joint_lo";
  if (bad == NULL && !(p->joint_hi > -INFINITY))
    bad = "joint_hi";
  if (bad_field != NULL)
    *bad_field = bad;
  if (bad != NULL)
    AJ_FAIL (GSL_EDOM);
  return AJ_OK;
}

int
aj_params_set (aj_params *p, const char *name, double value)
{
  const field *f = find (name);
  if (f != NULL && f->info.kind == AJ_PARAM_BOTH)
    {
      int status = aj_params_set (p, f->first, value);
      return status ? status : aj_params_set (p, f->second, value);
    }
  if (f != NULL && f->info.kind == AJ_PARAM_EFFECTIVE)
    return aj_params_set_eta_eff (p, value);
  if (f == NULL || (f->info.kind != AJ_PARAM_NUMBER && f->info.kind != AJ_PARAM_CHOICE))
    AJ_FAIL (GSL_EINVAL);
  if (f->info.kind == AJ_PARAM_CHOICE)
    {
      if (!(value >= 0 && value < nchoices (f) && value == floor (value)))
        AJ_FAIL (GSL_EDOM);
      *choice_slot (p, f) = (int) value;
      return AJ_OK;
    }
  if (!in_range (f->range, value))
    AJ_FAIL (GSL_EDOM);
  *slot (p, f) = value;
  return AJ_OK;
}

int
aj_params_get (const aj_params *p, const char *name, double *value)
{
  const field *f = find (name);
  if (f != NULL && f->info.kind == AJ_PARAM_BOTH)
    f = find (f->first);
  if (f == NULL || (f->info.kind != AJ_PARAM_NUMBER && f->info.kind != AJ_PARAM_CHOICE))
    AJ_FAIL (GSL_EINVAL);
  if (f->info.kind == AJ_PARAM_CHOICE)
    *value = *choice_slot ((aj_params *) p, f);
  else
    *value = *slot ((aj_params *) p, f);
  return AJ_OK;
}

const char *
aj_params_expect (const char *name)
{
  const field *f = find (name);
  if (f != NULL && f->info.kind == AJ_PARAM_BOTH)
    f = find (f->first);
  return f ? range_words[f->range] : NULL;
}

int
aj_params_set_eta_eff (aj_params *p, double eta_eff)
{
  if (!in_range (RANGE_NONNEG, eta_eff) || !in_range (RANGE_POS, p->mu_m))
    AJ_FAIL (GSL_EDOM);
  p->eta_fl = p->eta_ext = 2 * eta_eff / (1 + p->mu_m);
  return AJ_OK;
}

void
aj_fprint_exact (FILE *out, double v)
{
  char buf[40];
  aj__numeric locale = aj__c_numeric ();
  for (int prec = 6; prec <= 17; prec++)
    {
      snprintf (buf, sizeof buf, "%.*g", prec, v);
      if (strtod (buf, NULL) == v)
        break;
    }
  aj__host_numeric (locale);
  fputs (buf, out);
}

void
aj_params_fprint (FILE *out, const aj_params *p)
{
  for (size_t i = 0; i < NFIELDS; i++)
    {
      const field *f = &fields[i];
      if (f->info.kind != AJ_PARAM_NUMBER || f->range == RANGE_STOP)
        continue;               /* the stops: one line, below */
      double v = *slot ((aj_params *) p, f);
      fprintf (out, "# %s%s = ", f->info.name, f->info.angle ? "_deg" : "");
      aj_fprint_exact (out, f->info.angle ? v * 180 / AJ_PI : v);
      fputc ('\n', out);
    }
  for (size_t i = 0; i < NFIELDS; i++)
    if (fields[i].info.kind == AJ_PARAM_CHOICE)
      fprintf (out, "# %s = %s\n", fields[i].info.name,
               fields[i].info.choices[*choice_slot ((aj_params *) p, &fields[i])]);
  fputs ("# joint_range_deg = ", out);
  if (isinf (p->joint_lo) && isinf (p->joint_hi))
    fputs ("none", out);
  else
    {
      aj_fprint_exact (out, p->joint_lo * 180 / AJ_PI);
      fputc (':', out);
      aj_fprint_exact (out, p->joint_hi * 180 / AJ_PI);
    }
  fputc ('\n', out);
}
