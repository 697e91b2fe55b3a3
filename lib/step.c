/* step.c: the linear model's step response in closed form, and its
   characteristics as a control engineer reads them (python-control's
   step_info conventions): overshoot, peak time, 10-90 % rise time, 2 %
   settling time. */
#include <config.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include "internal.h"

/* The normalised step response y(t) / y(inf) of J x'' + c x' + k x = b u
   for a unit step in u at t = 0 from rest:
     y = 1 - e^{-s t} (C(t) + s S(t)),  s = c / (2 J),
   with C = cos (wd t), S = sin (wd t) / wd when underdamped (wd^2 =
   k/J - s^2 > 0), C = cosh (g t), S = sinh (g t) / g when overdamped (g^2 =
   -wd^2), which meet at C = 1, S = t when critically damped.  The
   overdamped form is evaluated as a sum of decaying exponentials, so that
   no cosh overflows. */
typedef struct
{
  double s, w2;          /* decay rate c/2J; wd^2 (negative: overdamped) */
  double level;          /* the root-finder's target: y(t) - level */
} step;

static double
step_value (const step *st, double t)
{
  double s = st->s;
  if (st->w2 > 0)
    {
      double wd = sqrt (st->w2);
      return 1 - exp (-s * t) * (cos (wd * t) + s * sin (wd * t) / wd);
    }
  double g = sqrt (-st->w2), x = g * t;
  if (x < 1e-4)                 /* sinh(x)/x and cosh(x) by their series */
    return 1 - exp (-s * t) * (1 + x * x / 2 + s * t * (1 + x * x / 6));
  /* e^{-st} (cosh(gt) + s/g sinh(gt)) = ((1 + s/g) e^{-(s-g)t} + (1 - s/g) e^{-(s+g)t}) / 2 */
  return 1 - ((1 + s / g) * exp (-(s - g) * t) + (1 - s / g) * exp (-(s + g) * t)) / 2;
}

static double
step_offset (double t, void *data)
{
  const step *st = data;
  return step_value (st, t) - st->level;
}

/* The t in [LO, HI] where y(t) = LEVEL, y - LEVEL changing sign there. */
static int
step_cross (step *st, double level, double lo, double hi, double *t)
{
  st->level = level;
  gsl_function f = { step_offset, st };
  gsl_root_fsolver *solver = gsl_root_fsolver_alloc (gsl_root_fsolver_brent);
  if (solver == NULL)
    AJ_FAIL (GSL_ENOMEM);
  int status = gsl_root_fsolver_set (solver, &f, lo, hi);
  if (status == GSL_SUCCESS)
    status = GSL_CONTINUE;
  for (int iter = 0; status == GSL_CONTINUE && iter < 200; iter++)
    {
      if ((status = gsl_root_fsolver_iterate (solver)) != GSL_SUCCESS)
        break;
      lo = gsl_root_fsolver_x_lower (solver);
      hi = gsl_root_fsolver_x_upper (solver);
      status = gsl_root_test_interval (lo, hi, 0, 4 * GSL_DBL_EPSILON);
    }
  *t = gsl_root_fsolver_root (solver);
  gsl_root_fsolver_free (solver);
  if (status != GSL_SUCCESS)
    AJ_FAIL (status == GSL_CONTINUE ? GSL_EMAXITER : status);
  return AJ_OK;
}

/* A time past which a monotonic response is above LEVEL: the slow mode
   e^{-(s - g) t} has decayed to 1 - LEVEL and below. */
static double
step_horizon (const step *st, double level)
{
  double slow = st->w2 >= 0 ? st->s : st->s - sqrt (-st->w2);
  double t = 1 / slow;
  while (step_value (st, t) < level && t < 1e300)
    t *= 2;
  return t;
}

int
aj_linear_step_info (const aj_linear *lin, aj_step_info *info)
{
  if (!(lin->k > 0 && lin->c > 0 && lin->inertia > 0))
    AJ_FAIL (GSL_EDOM);
  step st = { .s = lin->c / (2 * lin->inertia) };
  st.w2 = lin->k / lin->inertia - st.s * st.s;
  info->final = 1 / lin->k;      /* k > 0: checked above */
  int status;
  double t10, t90;
  if (st.w2 > 0)
    {
      /* Underdamped: extrema at t_n = n pi / wd, where y - 1 = -(-1)^n
         e^{-s t_n}; y rises monotonically to the first. */
      double wd = sqrt (st.w2), t1 = AJ_PI / wd, decay = exp (-st.s * t1);
      info->overshoot = 100 * decay;
      info->peak_time = t1;
      if ((status = step_cross (&st, 0.1, 0, t1, &t10))
          || (status = step_cross (&st, 0.9, 0, t1, &t90)))
        return status;
      /* The last extremum still outside the 2 % band, then the crossing of
         the band's edge on the way to the next. */
      double n = floor (log (0.02) / (-st.s * t1));
      if (n < 1)
        status = step_cross (&st, 0.98, 0, t1, &info->settling_time);
      else
        {
          /* between t_n and t_{n+1}, |y - 1| falls through 0.02 */
          double sign = fmod (n, 2) == 1 ? 1.02 : 0.98;
          status = step_cross (&st, sign, n * t1, (n + 1) * t1, &info->settling_time);
        }
      if (status)
        return status;
    }
  else
    {
      /* Critically or overdamped: monotonic, no overshoot and no peak. */
      info->overshoot = 0;
      info->peak_time = NAN;
      double h = step_horizon (&st, 0.98);
      if ((status = step_cross (&st, 0.1, 0, h, &t10))
          || (status = step_cross (&st, 0.9, 0, h, &t90))
          || (status = step_cross (&st, 0.98, 0, h, &info->settling_time)))
        return status;
    }
  info->rise_time = t90 - t10;
  return AJ_OK;
}
