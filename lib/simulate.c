/* simulate.c: the aj_sim workspace around a GSL odeiv2 driver: free steps
   (never shrunk to an output grid), dense output by quintic Hermite
   interpolation (cubic from the states for implicit steppers), exact
   evaluation inside a step, event location (the model's state events
   inside the stepper, an observer's events inside a step), caps on steps
   and time, and the automatic choice between an explicit and an implicit
   stepper. */
#include <config.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include "internal.h"
#include "sim.h"

const char *const aj_stepper_names[] = { "rk8pd", "rkf45", "rkck", "rk4", "rk2",
  "rk4imp", "rk2imp", "rk1imp", "bsimp", "msadams", "msbdf", "rodas4", "auto", NULL };

static const gsl_odeiv2_step_type *
stepper_type (aj_stepper st)
{
  switch (st)
    {
    case AJ_STEPPER_RK8PD: return gsl_odeiv2_step_rk8pd;
    case AJ_STEPPER_RKF45: return gsl_odeiv2_step_rkf45;
    case AJ_STEPPER_RKCK: return gsl_odeiv2_step_rkck;
    case AJ_STEPPER_RK4: return gsl_odeiv2_step_rk4;
    case AJ_STEPPER_RK2: return gsl_odeiv2_step_rk2;
    case AJ_STEPPER_RK4IMP: return gsl_odeiv2_step_rk4imp;
    case AJ_STEPPER_RK2IMP: return gsl_odeiv2_step_rk2imp;
    case AJ_STEPPER_RK1IMP: return gsl_odeiv2_step_rk1imp;
    case AJ_STEPPER_BSIMP: return gsl_odeiv2_step_bsimp;
    case AJ_STEPPER_MSADAMS: return gsl_odeiv2_step_msadams;
    case AJ_STEPPER_MSBDF: return gsl_odeiv2_step_msbdf;
    case AJ_STEPPER_RODAS4: return aj__step_rodas4;
    default: return NULL;
    }
}

int
aj_stepper_is_implicit (aj_stepper st)
{
  return st == AJ_STEPPER_RK4IMP || st == AJ_STEPPER_RK2IMP || st == AJ_STEPPER_RK1IMP
         || st == AJ_STEPPER_BSIMP || st == AJ_STEPPER_MSBDF
         || st == AJ_STEPPER_RODAS4;
}

void
aj_sim_options_default (aj_sim_options *o)
{
  *o = (aj_sim_options) { .stepper = AJ_STEPPER_AUTO, .rtol = 1e-10, .atol = 1e-12,
                          .h0 = 0, .hmax = 0, .max_steps = 5000000, .max_time = 1e7,
                          .cancel = NULL };
}

int
aj_sim_options_check (const aj_sim_options *o, const char **bad_field)
{
  const char *bad = NULL;
  if (stepper_type (o->stepper) == NULL && o->stepper != AJ_STEPPER_AUTO)
    bad = "stepper";
  else if (!(isfinite (o->rtol) && o->rtol >= 0 && o->rtol < 1))
    bad = "rtol";
  else if (!(isfinite (o->atol) && o->atol >= 0) || (o->atol == 0 && o->rtol == 0))
    bad = "atol";
  else if (!(isfinite (o->h0) && o->h0 >= 0))
    bad = "h0";
  else if (!(isfinite (o->hmax) && o->hmax >= 0))
    bad = "hmax";
  else if (o->max_steps == 0)
    bad = "max_steps";
  else if (!(o->max_time > 0))
    bad = "max_time";
  if (bad_field)
    *bad_field = bad;
  if (bad)
    AJ_FAIL (GSL_EDOM);
  return AJ_OK;
}

struct aj_sim
{
  aj_params p;                  /* the model's parameters, when is_model */
  int is_model;
  double offset;                /* the model is integrated in theta - offset
                                   (theta_rest), so that the tolerances act on
                                   the motion rather than on the rest angle */
  gsl_odeiv2_system user;       /* what is integrated */
  gsl_odeiv2_system sys;        /* the same, counting evaluations */
  /* One engine per stepper in use: two for AJ_STEPPER_AUTO (explicit,
     implicit), chosen per parameter set; one otherwise. */
  struct engine
  {
    aj_stepper kind;
    gsl_odeiv2_driver *driver;  /* owns the stepper, control and evolve */
    gsl_odeiv2_step *aux;       /* a one-step stepper for exact values */
    const gsl_odeiv2_step_type *aux_type;
    gsl_odeiv2_driver *var_driver;  /* state + variational equations, made on first use */
    gsl_odeiv2_step *var_aux;   /* and a one-step stepper for them (events) */
  } eng[2], *e;
  gsl_odeiv2_system var;        /* state + variational equations, 6-D */
  aj_sim_options o;
  double hmax;
  double rate;                  /* omega's scale in the angle error control */
  double motion;                /* the motion expected (aj__sim_expect_motion) */
  double range_lo, range_hi;    /* aj__sim_set_range, in theta - offset */
  /* Phases (rad, in [0, 2 pi)) where an activation crosses 0 or 1: the
     right-hand side has a kink there, so steps end on them. */
  double kinks[8];
  int nkinks;
  int events;                   /* the model has state events (tension, stops) */
  double t, t_reset, h;
  double y[AJ_DIM], dy[AJ_DIM], ddy[AJ_DIM];   /* y[0] is theta - offset */
  int have_derivs;                             /* dy, ddy are those of y */
  aj__model_memo memo;          /* the model's repeated drive and angle values */
  int jac_kept;                 /* the last Jacobian (counted_jac), at jac_t, jac_x */
  double jac_t, jac_x[AJ_DIM], jac[AJ_DIM * AJ_DIM], jac_dt[AJ_DIM];
  aj_sim_stats stats;
};

static int
counted_rhs (double t, const double x[], double f[], void *data)
{
  aj_sim *s = data;
  double y[AJ_DIM] = { x[0] + s->offset, x[1] };
  s->stats.rhs_evals++;
  if (s->is_model)
    return aj__model_rhs_memo (&s->memo, &s->p, t, y, f);
  return s->user.function (t, y, f, s->user.params);
}

/* The Jacobian at (t, x), the last one kept: an implicit stepper's step
   starts with the Jacobian where the dense output took it at the end of
   the step before (the same t and state, bit for bit), and is given that
   one rather than a second evaluation. */
static int
counted_jac (double t, const double x[], double *dfdy, double dfdt[], void *data)
{
  aj_sim *s = data;
  if (!(s->jac_kept && t == s->jac_t && x[0] == s->jac_x[0] && x[1] == s->jac_x[1]))
    {
      double y[AJ_DIM] = { x[0] + s->offset, x[1] };
      s->stats.jac_evals++;
      s->jac_kept = 0;
      int status = s->is_model
                   ? aj__model_jacobian_memo (&s->memo, &s->p, t, y, s->jac, s->jac_dt)
                   : s->user.jacobian (t, y, s->jac, s->jac_dt, s->user.params);
      if (status != GSL_SUCCESS)
        return status;
      s->jac_kept = 1, s->jac_t = t, s->jac_x[0] = x[0], s->jac_x[1] = x[1];
    }
  memcpy (dfdy, s->jac, sizeof s->jac);
  memcpy (dfdt, s->jac_dt, sizeof s->jac_dt);
  return GSL_SUCCESS;
}

/* y' and y'' = (df/dy) y' + df/dt at (t, y), for the Hermite interpolant;
   y' is taken as given when KNOWN_DY (a stepper's exact dydt_out). */
static int
derivatives (aj_sim *s, double t, const double y[], double dy[], double ddy[], int known_dy)
{
  double jac[AJ_DIM * AJ_DIM], dfdt[AJ_DIM];
  int status = known_dy ? GSL_SUCCESS : counted_rhs (t, y, dy, s);
  if (status == GSL_SUCCESS)
    status = counted_jac (t, y, jac, dfdt, s);
  if (status != GSL_SUCCESS)
    return status;
  for (int i = 0; i < AJ_DIM; i++)
    {
      ddy[i] = dfdt[i];
      for (int j = 0; j < AJ_DIM; j++)
        ddy[i] += jac[i * AJ_DIM + j] * dy[j];
    }
  return GSL_SUCCESS;
}

/* The drive phases where sigma(A_i) has a kink: A_i = alpha + beta sin tau
   crosses 0 or 1. */
static void
find_kinks (aj_sim *s)
{
  s->nkinks = 0;
  if (!s->is_model || s->p.drive == AJ_DRIVE_NONE || s->p.amplitude == 0)
    return;
  for (int i = 0; i < 2; i++)
    {
      double A0[2], A1[2];
      aj_params q = s->p;
      q.phase = 0;
      /* alpha = A at s = 0 (tau = 0), beta = A(s = 1) - alpha (tau = pi/2). */
      aj_drive_activation (&q, 0, A0);
      aj_drive_activation (&q, 0.25 / q.freq, A1);
      double alpha = A0[i], beta = A1[i] - A0[i];
      if (beta == 0)
        continue;
      for (int level = 0; level <= 1; level++)
        {
          double v = (level - alpha) / beta;
          if (!(fabs (v) < 1))
            continue;
          double a = asin (v), phases[2] = { a, AJ_PI - a };
          for (int k = 0; k < 2; k++)
            {
              double ph = fmod (phases[k] + 2 * AJ_TWO_PI, AJ_TWO_PI);
              int dup = 0;
              for (int j = 0; j < s->nkinks; j++)
                dup |= fabs (s->kinks[j] - ph) < 1e-12;
              if (!dup && s->nkinks < 8)
                s->kinks[s->nkinks++] = ph;
            }
        }
    }
}

/* The first kink time after t (or INFINITY). */
static double
next_kink (const aj_sim *s, double t)
{
  if (s->p.drive == AJ_DRIVE_STEP)    /* its one kink, at t = 0 */
    return t < 0 ? 0 : INFINITY;
  double w = AJ_TWO_PI * s->p.freq, tau = w * t + s->p.phase, best = INFINITY;
  for (int j = 0; j < s->nkinks; j++)
    {
      double d = fmod (s->kinks[j] - tau, AJ_TWO_PI);
      if (d < 0)
        d += AJ_TWO_PI;
      double tk = t + d / w;
      /* on the kink now (t may be negative: a search from the linear
         orbit starts before t = 0) */
      if (tk <= t * (t >= 0 ? 1 + 4 * DBL_EPSILON : 1 - 4 * DBL_EPSILON) + 4 * DBL_MIN)
        tk += AJ_TWO_PI / w;
      best = fmin (best, tk);
    }
  return best;
}

/* The cubic Hermite in theta through the states (theta, omega) Y0 and Y1
   a step H apart, at the fraction X of the step: theta and its
   derivative there. */
static void
cubic (double h, double x, const double y0[], const double y1[], double y[AJ_DIM])
{
  double x2 = x * x, x3 = x2 * x;
  double h00 = 2 * x3 - 3 * x2 + 1, h10 = x3 - 2 * x2 + x, h01 = -2 * x3 + 3 * x2, h11 = x3 - x2;
  double d00 = 6 * x2 - 6 * x, d10 = 3 * x2 - 4 * x + 1, d11 = 3 * x2 - 2 * x;
  y[0] = h00 * y0[0] + h01 * y1[0] + h * (h10 * y0[1] + h11 * y1[1]);
  y[1] = d00 * (y0[0] - y1[0]) / h + d10 * y0[1] + d11 * y1[1];
}

/* ------------------------------------------------------- state events */

/* The model's branch at Z (integration coordinates, z[0] = theta - offset;
   only z[0], z[1] are read, so Z may be the variational state). */
static unsigned
branch_at (const aj_sim *s, double t, const double z[], double g[AJ__NEVENTS])
{
  double y[AJ_DIM] = { z[0] + s->offset, z[1] };
  return aj__model_branch (&s->p, t, y, g);
}

/* Z at T by one step of AUX over SYS from (t0, z0), DZ0 the slope there. */
static int
single_step (gsl_odeiv2_step *aux, const gsl_odeiv2_system *sys, double t0,
             const double z0[], const double dz0[], double t, double z[])
{
  double err[6];
  memcpy (z, z0, sys->dimension * sizeof *z);
  gsl_odeiv2_step_reset (aux);
  int status = gsl_odeiv2_step_apply (aux, t0, t - t0, z, err, dz0, NULL, sys);
  /* bsimp reports a step it could not take (its sub-steps ran away) as
     success with an infinite error estimate and the state unchanged */
  for (size_t i = 0; i < sys->dimension && status == GSL_SUCCESS; i++)
    if (!isfinite (err[i]))
      status = GSL_EFAILED;
  return status;
}

/* ------------------------------------------------------- event location */

/* An evaluation inside a bracket at T: in *PAST whether T lies past the
   event (the side of the bracket's end) rather than before it, and into
   *GA, *GB the event function at the bracket's ends once T has replaced
   one of them (what the regula falsi interpolates). */
typedef int (*bracket_fn) (double t, void *data, int *past, double *ga, double *gb);

/* Shrink the bracket [*A, *B] about an event, GA and GB the event function
   at its ends: regula falsi with the Illinois weights, bisection where it
   gives no point inside, until the bracket is TOL wide (200 evaluations at
   the most).  A point F cannot evaluate is bisected instead, and at the
   third failure the bracket found so far is kept. */
static void
bracket (double *a, double *b, double ga, double gb, double tol, bracket_fn f, void *data)
{
  double wa = 1, wb = 1;
  int last = 0, failures = 0;   /* which end moved last: -1 a, +1 b */
  for (int it = 0; it < 200 && *b - *a > tol; it++)
    {
      double fa = wa * ga, fb = wb * gb, tm = NAN;
      int past;
      if (fa != fb)
        tm = *a + (*b - *a) * fa / (fa - fb);
      if (!(tm > *a && tm < *b))
        tm = 0.5 * (*a + *b);
      if (f (tm, data, &past, &ga, &gb) != GSL_SUCCESS)
        {
          if (++failures == 3)
            break;
          tm = 0.5 * (*a + *b);
          if (f (tm, data, &past, &ga, &gb) != GSL_SUCCESS)
            continue;
        }
      if (!past)
        {
          *a = tm;
          wa = 1, wb = last < 0 ? wb / 2 : 1, last = -1;
        }
      else
        {
          *b = tm;
          wb = 1, wa = last > 0 ? wa / 2 : 1, last = 1;
        }
    }
}

/* A state event inside a step from (t0, z0) of SYS, the states each one
   step of AUX from t0 (so that all of them lie on one integration of the
   smooth branch BR0).  The event function interpolated is that of the
   first event in the list whose bit differs between BR0 and the branch BB
   at the bracket's end. */
typedef struct
{
  aj_sim *s;
  gsl_odeiv2_step *aux;
  const gsl_odeiv2_system *sys;
  double t0, dz0[6];
  const double *z0;
  unsigned br0, bb;
  double *za, *zb;              /* the states at the bracket's ends */
  double ga[AJ__NEVENTS], gb[AJ__NEVENTS];   /* and their event functions */
} state_event;

/* The interpolated event function at the bracket's ends. */
static void
state_event_values (const state_event *ev, double *ga, double *gb)
{
  unsigned diff = ev->br0 ^ ev->bb;
  int k = 0;
  while (k < AJ__NEVENTS - 1 && !(diff >> k & 1))
    k++;
  *ga = ev->ga[k], *gb = ev->gb[k];
}

static int
state_event_at (double t, void *data, int *past, double *ga, double *gb)
{
  state_event *ev = data;
  double zm[6], gm[AJ__NEVENTS];
  int status = single_step (ev->aux, ev->sys, ev->t0, ev->z0, ev->dz0, t, zm);
  if (status != GSL_SUCCESS)
    return status;
  unsigned bm = branch_at (ev->s, t, zm, gm);
  *past = bm != ev->br0;
  if (*past)
    ev->bb = bm;
  memcpy (*past ? ev->zb : ev->za, zm, ev->sys->dimension * sizeof *zm);
  memcpy (*past ? ev->gb : ev->ga, gm, sizeof gm);
  state_event_values (ev, ga, gb);
  return GSL_SUCCESS;
}

/* The event between (t0, z0), on branch BR0, and (*tb, zb), on another,
   located by bracket () on states each one step from t0, until the
   bracket is a few ulps wide.  On return (*ta, za) is on BR0, (*tb, zb)
   is past the event, on branch *BRB. */
static int
locate_event (aj_sim *s, gsl_odeiv2_step *aux, const gsl_odeiv2_system *sys, double t0,
              const double z0[], unsigned br0, double *ta, double za[], double *tb,
              double zb[], unsigned *brb)
{
  state_event ev = { .s = s, .aux = aux, .sys = sys, .t0 = t0, .z0 = z0, .br0 = br0,
                      .za = za, .zb = zb };
  int status = sys->function (t0, z0, ev.dz0, sys->params);
  if (status != GSL_SUCCESS)
    return status;
  memcpy (za, z0, sys->dimension * sizeof *za);
  branch_at (s, t0, za, ev.ga);
  ev.bb = branch_at (s, *tb, zb, ev.gb);
  double ga, gb;
  state_event_values (&ev, &ga, &gb);
  *ta = t0;
  bracket (ta, tb, ga, gb, 8 * DBL_EPSILON * (fabs (t0) + (*tb - t0)), state_event_at, &ev);
  *brb = ev.bb;
  return GSL_SUCCESS;
}

/* After a step from (t0, z0) to (*t, z) of SYS: if the branch changed
   (at the end, or at one of three probes of the cubic through the end
   states, confirmed by an exact step), move the end back to just past
   the event and set *LANDED; (*ta, za) is then on the old branch, just
   before it.  *BRANCH is the branch at the (new) end. */
static int
step_events (aj_sim *s, gsl_odeiv2_step *aux, const gsl_odeiv2_system *sys, double t0,
             const double z0[], double *t, double z[], unsigned *branch, double *ta,
             double za[], int *landed)
{
  size_t dim = sys->dimension;
  double tb = *t, zb[6], h = *t - t0;
  unsigned br0 = *branch, brb = branch_at (s, tb, z, NULL);
  *landed = 0;
  if (brb == br0)
    {
      /* Enter and leave within one step: probe the cubic in theta. */
      int found = 0;
      for (int j = 1; j <= 3 && !found; j++)
        {
          double x = j / 4.0, yp[AJ_DIM];
          cubic (h, x, z0, z, yp);
          double tp = t0 + x * h;
          if (branch_at (s, tp, yp, NULL) == br0)
            continue;
          /* a probe the exact state does not confirm (or cannot: a
             failed single step) is no event */
          double dz0[6];
          int status = sys->function (t0, z0, dz0, sys->params);
          if (status != GSL_SUCCESS)
            return status;
          if (single_step (aux, sys, t0, z0, dz0, tp, zb) == GSL_SUCCESS
              && branch_at (s, tp, zb, NULL) != br0)
            found = 1, tb = tp;
        }
      if (!found)
        return GSL_SUCCESS;
    }
  else
    memcpy (zb, z, dim * sizeof *zb);
  int status = locate_event (s, aux, sys, t0, z0, br0, ta, za, &tb, zb, &brb);
  if (status != GSL_SUCCESS)
    return status;
  *t = tb;
  memcpy (z, zb, dim * sizeof *z);
  /* The damper's corner is omega = 0 inside a stop, and the state is
     within rounding of it: where the joint turns out of the stop, make
     omega that 0 (the outward branch holds there too).  A tiny omega
     would be bsimp's weight for omega (|omega|), and every step from it
     would look like a runaway to bsimp and be refused.  (Turning back in,
     omega = 0 would be the old branch again: it is left as it is.) */
  if ((br0 ^ brb) == 1u << AJ__EVENT_DEEPER && !(brb & 1u << AJ__EVENT_DEEPER))
    z[1] = 0;
  *branch = brb;
  *landed = 1;
  return GSL_SUCCESS;
}

/* The largest step: the user's, else what keeps the dense output within
   rtol / 16 of the motion at the drive frequency w: (w h)^6 / 46080 for
   the quintic Hermite, (w h)^4 / 384 for an implicit stepper's cubic, and
   never over an 8th of the period (the extrema probes). */
static double
step_cap (const aj_sim *s)
{
  if (s->o.hmax > 0)
    return s->o.hmax;
  if (!s->is_model)
    return INFINITY;
  double w = AJ_TWO_PI * s->p.freq, rtol = fmax (s->o.rtol, 1e-14), longest = 1 / (8 * s->p.freq);
  aj_linear lin;
  /* A step has no drive frequency: the motion's own fastest rate instead. */
  if (s->p.drive == AJ_DRIVE_STEP && aj_linear_at (&s->p, &lin) == AJ_OK
      && aj_linear_fastest (&lin) > 0)
    w = aj_linear_fastest (&lin), longest = AJ_TWO_PI / (8 * w);
  double cap = fmin (longest, pow (2880 * rtol, 1.0 / 6) / w);
  if (aj_stepper_is_implicit (s->e->kind))
    cap = fmin (cap, pow (24 * rtol, 0.25) / w);
  return cap;
}

static aj_sim *
alloc_common (const gsl_odeiv2_system *user, const aj_sim_options *o)
{
  if (aj_sim_options_check (o, NULL) != AJ_OK || user->dimension != AJ_DIM
      || user->jacobian == NULL)
    return NULL;
  aj_sim *s = calloc (1, sizeof *s);
  if (s == NULL)
    return NULL;
  s->o = *o;
  s->range_lo = -INFINITY, s->range_hi = INFINITY;
  s->rate = 1;
  s->user = *user;
  s->sys = (gsl_odeiv2_system) { counted_rhs, counted_jac, AJ_DIM, s };
  return s;
}

/* Rodas4's driver D takes the angle error control (rosenbrock.c) in place
   of GSL's standard one; 0 when memory runs out. */
static int
angle_control (aj_sim *s, const struct engine *e, gsl_odeiv2_driver *d)
{
  if (e->kind != AJ_STEPPER_RODAS4)
    return 1;
  gsl_odeiv2_control *c = aj__control_angle_new (s->o.atol, s->o.rtol);
  if (c == NULL)
    return 0;
  gsl_odeiv2_control_free (d->c);
  d->c = c;
  aj__control_angle_rate (c, s->rate);
  return gsl_odeiv2_control_set_driver (c, d) == GSL_SUCCESS;
}

/* The rate that makes omega an angle for the angle control, from the
   model's linearisation LIN (NULL: none): the larger of the drive's and
   the fastest linear rate (1 for another system). */
static void
set_rate (aj_sim *s, const aj_linear *lin)
{
  s->rate = lin != NULL ? fmax (AJ_TWO_PI * s->p.freq, aj_linear_fastest (lin)) : 1;
  for (int i = 0; i < 2; i++)
    {
      if (s->eng[i].driver)
        aj__control_angle_rate (s->eng[i].driver->c, s->rate);
      if (s->eng[i].var_driver)
        aj__control_angle_rate (s->eng[i].var_driver->c, s->rate);
    }
}

static int
engine_alloc (aj_sim *s, struct engine *e, aj_stepper kind)
{
  const gsl_odeiv2_step_type *type = stepper_type (kind);
  e->kind = kind;
  /* The driver's own first step is never used: aj_sim_run steps with s->h,
     set by each reset. */
  e->driver = gsl_odeiv2_driver_alloc_y_new (&s->sys, type, 1e-3, s->o.atol, s->o.rtol);
  /* The multistep methods carry history, so exact values inside a step come
     from a one-step method: the A-stable rk4imp for BDF, else the same type. */
  const gsl_odeiv2_step_type *aux = kind == AJ_STEPPER_MSBDF ? gsl_odeiv2_step_rk4imp
                                    : kind == AJ_STEPPER_MSADAMS ? gsl_odeiv2_step_rk8pd
                                    : type;
  e->aux_type = aux;
  e->aux = gsl_odeiv2_step_alloc (aux, AJ_DIM);
  return e->driver != NULL && e->aux != NULL
         && gsl_odeiv2_step_set_driver (e->aux, e->driver) == GSL_SUCCESS
         && angle_control (s, e, e->driver);
}

/* The engine for the model's parameters.  Automatic choice: an explicit
   stepper's steps are bound by stability to about 1 / max|pole| however
   slow the drive, so past stiff_cycles () of the fastest linear rate per
   drive period the implicit one, whose steps follow the motion, is
   cheaper.  The implicit one is rodas4 down to rtol 1e-10 and bsimp
   below: rodas4's cost a period grows as rtol^(-1/4) (order 4), bsimp's
   extrapolation works at the order fit for 1e-16 whatever the tolerance
   (about 150 evaluations a step), and one period of the slow stiff orbit
   of aj-map's Fig. 4A workload (mu_m 0.1, eta_eff 1000, f 0.01) costs
   rodas4 4,400 evaluations and Jacobians at rtol 8.7e-6, 220,000 at
   1e-10, 730,000 at 1e-12, bsimp 20,000, 317,000 and 528,000.  Against
   rk8pd, whose cost grows as the cycles, the crossover measured over that
   map at rtol 8.7e-6 is near 300 cycles (rk8pd 3,100 evaluations a point
   at 100..316, rodas4 3,000 and 700 Jacobians; at 316..1000 5,300 and
   3,000), and it grows with rodas4's cost: 300 (1e-5 / rtol)^(1/4), 5300
   at 1e-10.  bsimp's crossover was timed near 4000 at rtol 1e-10. */
#define AJ_RODAS_RTOL 1e-10
static double
stiff_cycles (const aj_sim *s)
{
  return s->eng[1].kind == AJ_STEPPER_RODAS4 ? 300 * pow (1e-5 / s->o.rtol, 0.25) : 5000;
}

/* The engine for the parameters, and the angle control's rate when
   rodas4 may run (one linearisation for both). */
static void
choose_engine (aj_sim *s)
{
  s->e = &s->eng[0];
  int rodas = s->eng[0].kind == AJ_STEPPER_RODAS4 || s->eng[1].kind == AJ_STEPPER_RODAS4;
  int autochoice = s->o.stepper == AJ_STEPPER_AUTO && s->p.drive != AJ_DRIVE_NONE
                   && s->p.drive != AJ_DRIVE_STEP && s->p.amplitude > 0 && s->p.freq > 0;
  aj_linear lin;
  int have = s->is_model && (rodas || autochoice) && aj_linear_at (&s->p, &lin) == AJ_OK;
  if (have && autochoice && aj_linear_fastest (&lin) / s->p.freq > stiff_cycles (s))
    s->e = &s->eng[1];
  if (rodas)
    set_rate (s, have ? &lin : NULL);
}

static aj_sim *
finish_alloc (aj_sim *s)
{
  int ok = s->o.stepper == AJ_STEPPER_AUTO
           ? engine_alloc (s, &s->eng[0], AJ_STEPPER_RK8PD)
               && engine_alloc (s, &s->eng[1], s->o.rtol >= AJ_RODAS_RTOL ? AJ_STEPPER_RODAS4
                                               : AJ_STEPPER_BSIMP)
           : engine_alloc (s, &s->eng[0], s->o.stepper);
  if (!ok)
    {
      aj_sim_free (s);
      return NULL;
    }
  choose_engine (s);
  s->hmax = step_cap (s);
  double y0[AJ_DIM] = { 0, 0 };
  if (aj_sim_reset (s, 0, y0) != AJ_OK)
    {
      aj_sim_free (s);
      return NULL;
    }
  return s;
}

aj_sim *
aj_sim_alloc (const aj_params *p, const aj_sim_options *o)
{
  if (aj_params_check (p, NULL) != AJ_OK)
    return NULL;
  gsl_odeiv2_system model = { aj_model_rhs, aj_model_jacobian, AJ_DIM, NULL };
  aj_sim *s = alloc_common (&model, o);
  if (s == NULL)
    return NULL;
  s->p = *p;
  s->is_model = 1;
  aj__model_memo_clear (&s->memo);
  s->offset = p->theta_rest;
  s->user.params = &s->p;
  s->events = aj__model_has_events (p);
  find_kinks (s);
  return finish_alloc (s);
}

aj_sim *
aj_sim_alloc_system (const gsl_odeiv2_system *sys, const aj_sim_options *o)
{
  aj_sim *s = alloc_common (sys, o);
  return s ? finish_alloc (s) : NULL;
}

void
aj_sim_free (aj_sim *s)
{
  if (s == NULL)
    return;
  for (int i = 0; i < 2; i++)
    {
      if (s->eng[i].driver)
        gsl_odeiv2_driver_free (s->eng[i].driver);
      if (s->eng[i].aux)
        gsl_odeiv2_step_free (s->eng[i].aux);
      if (s->eng[i].var_driver)
        gsl_odeiv2_driver_free (s->eng[i].var_driver);
      if (s->eng[i].var_aux)
        gsl_odeiv2_step_free (s->eng[i].var_aux);
    }
  free (s);
}

int
aj_sim_set_params (aj_sim *s, const aj_params *p)
{
  if (!s->is_model)
    AJ_FAIL (GSL_EINVAL);
  int status = aj_params_check (p, NULL);
  if (status)
    AJ_FAIL (status);
  s->p = *p;
  s->offset = p->theta_rest;
  s->jac_kept = 0;
  s->motion = 0;
  aj__model_memo_clear (&s->memo);
  choose_engine (s);
  s->hmax = step_cap (s);
  s->events = aj__model_has_events (p);
  find_kinks (s);
  return AJ_OK;
}

void
aj__sim_expect_motion (aj_sim *s, double motion)
{
  s->motion = isfinite (motion) && motion > 0 ? motion : 0;
}

int
aj_sim_reset (aj_sim *s, double t0, const double y0[AJ_DIM])
{
  if (!(isfinite (t0) && isfinite (y0[0]) && isfinite (y0[1])))
    AJ_FAIL (GSL_EDOM);
  int status = gsl_odeiv2_driver_reset (s->e->driver);
  if (status)
    AJ_FAIL (status);
  aj__control_angle_reset (s->e->driver->c, s->motion);
  gsl_odeiv2_step_reset (s->e->aux);
  memset (&s->stats, 0, sizeof s->stats);
  s->jac_kept = 0;              /* a caller's system may have changed */
  s->t = s->t_reset = t0;
  s->y[0] = y0[0] - s->offset, s->y[1] = y0[1];
  s->h = s->o.h0 > 0 ? s->o.h0 : isfinite (s->hmax) ? s->hmax / 100 : 1e-3;
  if ((status = derivatives (s, s->t, s->y, s->dy, s->ddy, 0)) != GSL_SUCCESS)
    AJ_FAIL (status);
  s->have_derivs = 1;
  return AJ_OK;
}

double
aj_sim_time (const aj_sim *s)
{
  return s->t;
}

void
aj_sim_state (const aj_sim *s, double y[AJ_DIM])
{
  y[0] = s->y[0] + s->offset, y[1] = s->y[1];
}

aj_stepper
aj_sim_stepper (const aj_sim *s)
{
  return s->e->kind;
}

void
aj_sim_stats_get (const aj_sim *s, aj_sim_stats *st)
{
  *st = s->stats;
}

void
aj_sim_segment_eval (const aj_sim_segment *seg, double t, double y[AJ_DIM])
{
  double h = seg->t1 - seg->t0;
  if (h == 0)
    {
      y[0] = seg->y0[0], y[1] = seg->y0[1];
      return;
    }
  double x = (t - seg->t0) / h, x2 = x * x, x3 = x2 * x, x4 = x3 * x, x5 = x4 * x;
  /* Quintic Hermite basis on [0, 1]: values, slopes and curvatures at both ends. */
  double h00 = 1 - 10 * x3 + 15 * x4 - 6 * x5, h01 = 10 * x3 - 15 * x4 + 6 * x5;
  double h10 = x - 6 * x3 + 8 * x4 - 3 * x5, h11 = -4 * x3 + 7 * x4 - 3 * x5;
  double h20 = 0.5 * (x2 - 3 * x3 + 3 * x4 - x5), h21 = 0.5 * (x3 - 2 * x4 + x5);
  for (int i = 0; i < AJ_DIM; i++)
    y[i] = h00 * seg->y0[i] + h01 * seg->y1[i] + h * (h10 * seg->dy0[i] + h11 * seg->dy1[i])
           + h * h * (h20 * seg->ddy0[i] + h21 * seg->ddy1[i]);
}

/* Cubic Hermite for theta from the states alone (omega is theta's exact
   derivative), omega its derivative: no model derivative at the step
   ends, whose error on a stiff implicit step is lambda times the state's. */
static void
state_hermite (const aj_sim_segment *seg, double t, double y[AJ_DIM])
{
  double h = seg->t1 - seg->t0;
  if (h == 0)
    {
      y[0] = seg->y0[0], y[1] = seg->y0[1];
      return;
    }
  cubic (h, (t - seg->t0) / h, seg->y0, seg->y1, y);
}

int
aj__sim_value (aj_sim *s, const aj_sim_segment *seg, double t, double y[AJ_DIM])
{
  if (!aj_stepper_is_implicit (s->e->kind))
    aj_sim_segment_eval (seg, t, y);
  else if (s->is_model)
    state_hermite (seg, t, y);  /* the model's step cap keeps it within rtol/16 */
  else
    return aj_sim_segment_exact (s, seg, t, y);   /* no cap known: an exact step */
  return AJ_OK;
}

int
aj_sim_segment_exact (aj_sim *s, const aj_sim_segment *seg, double t, double y[AJ_DIM])
{
  double yerr[AJ_DIM], dydt_in[AJ_DIM] = { seg->dy0[0], seg->dy0[1] };
  double h = t - seg->t0;
  y[0] = seg->y0[0] - s->offset, y[1] = seg->y0[1];
  if (h != 0)
    {
      gsl_odeiv2_step_reset (s->e->aux);
      int status = gsl_odeiv2_step_apply (s->e->aux, seg->t0, h, y, yerr, dydt_in, NULL, &s->sys);
      if (status)
        AJ_FAIL (status);
    }
  y[0] += s->offset;
  return AJ_OK;
}

/* An event function inside a step for bracket (): its values at the
   bracket's ends, and the sign at the start (the side before the zero). */
typedef struct
{
  aj_sim *s;
  const aj_sim_segment *seg;
  aj__sim_event_fn g;
  void *data;
  int positive;                 /* g > 0 before the zero */
  double ga, gb;
} step_event;

static int
step_event_at (double t, void *data, int *past, double *ga, double *gb)
{
  step_event *ev = data;
  double y[AJ_DIM], g;
  int status = aj__sim_value (ev->s, ev->seg, t, y);
  if (status == AJ_OK)
    status = ev->g (ev->s, t, y, ev->data, &g, NULL);
  if (status != AJ_OK)
    return status;
  *past = (g > 0) != ev->positive;
  *(*past ? &ev->gb : &ev->ga) = g;
  *ga = ev->ga, *gb = ev->gb;
  return AJ_OK;
}

/* The zero of G in [ta, tb] inside SEG, GA and GB its values there: the
   bracket on aj__sim_value to a few ulps, then at most three Newton steps
   on exact states, each kept only if |g| falls.  An error delta in the
   time moves a state by its second derivative times delta^2 / 2, and at a
   sharp turn (a bounce off a muscle's limit, theta'' of order 1e5) the
   interpolant's delta is not small enough for that. */
static int
step_zero (aj_sim *s, const aj_sim_segment *seg, aj__sim_event_fn g, void *data, double ta,
           double tb, double ga, double gb, double *t, double y[AJ_DIM])
{
  step_event ev = { s, seg, g, data, ga > 0, ga, gb };
  bracket (&ta, &tb, ga, gb, 4 * DBL_EPSILON * fmax (fabs (ta), fabs (tb)), step_event_at, &ev);
  *t = 0.5 * (ta + tb);
  int status = aj_sim_segment_exact (s, seg, *t, y);
  for (int i = 0; i < 3 && status == AJ_OK; i++)
    {
      double gt, dg, gn, yn[AJ_DIM];
      if ((status = g (s, *t, y, data, &gt, &dg)))
        return status;
      double next = *t - gt / dg;
      if (!(next > seg->t0 && next < seg->t1) || fabs (next - *t) <= 4 * DBL_EPSILON * fabs (*t))
        break;
      if ((status = aj_sim_segment_exact (s, seg, next, yn))
          || (status = g (s, next, yn, data, &gn, NULL)))
        return status;
      if (fabs (gn) >= fabs (gt))
        break;          /* no better: keep what the bracket found */
      *t = next, y[0] = yn[0], y[1] = yn[1];
    }
  return status;
}

int
aj__sim_locate (aj_sim *s, const aj_sim_segment *seg, aj__sim_event_fn g, int dir,
                aj__sim_zero_fn zero, void *data)
{
  enum { PROBES = 5 };
  double tp[PROBES], gp[PROBES];
  for (int i = 0; i < PROBES; i++)
    {
      double y[AJ_DIM];
      int status = AJ_OK;
      tp[i] = seg->t0 + (seg->t1 - seg->t0) * i / (PROBES - 1);
      if (i > 0 && i < PROBES - 1)
        status = aj__sim_value (s, seg, tp[i], y);
      if (status == AJ_OK)
        status = g (s, tp[i], i == 0 ? seg->y0 : i == PROBES - 1 ? seg->y1 : y, data, &gp[i], NULL);
      if (status != AJ_OK)
        return status;
    }
  for (int i = 0; i + 1 < PROBES; i++)
    {
      int down = gp[i] > 0 && gp[i + 1] <= 0, up = gp[i] < 0 && gp[i + 1] >= 0;
      if (!((down && dir <= 0) || (up && dir >= 0)))
        continue;
      double t, y[AJ_DIM];
      int status = step_zero (s, seg, g, data, tp[i], tp[i + 1], gp[i], gp[i + 1], &t, y);
      if (status == AJ_OK)
        status = zero (t, y, down ? -1 : 1, data);
      if (status != AJ_OK)
        return status;
    }
  return AJ_OK;
}

/* One step of driver D over SYS from (*t, z) toward TARGET, within the
   caps on steps and interruption. */
static int
evolve (aj_sim *s, gsl_odeiv2_driver *d, const gsl_odeiv2_system *sys, double *t,
        double target, double *h, double z[])
{
  if (s->stats.steps >= s->o.max_steps)
    AJ_FAIL (GSL_EMAXITER);
  if (s->o.cancel && *s->o.cancel)
    AJ_FAIL (AJ_EINTERRUPTED);
  int status = gsl_odeiv2_evolve_apply (d->e, d->c, d->s, sys, t, target, h, z);
  if (status != GSL_SUCCESS)
    AJ_FAIL (status);
  if (!(isfinite (z[0]) && isfinite (z[1])))
    AJ_FAIL (GSL_EBADFUNC);
  s->stats.steps++;
  return AJ_OK;
}

/* The end of the step just taken, for an observer: y' and y'' there (into
   s->dy, s->ddy) and SEG's end.  A step that LANDED just past an event
   ends its segment with the old branch's derivatives, taken just before
   it, at (t_before, y_before). */
static int
end_segment (aj_sim *s, int landed, double t_before, const double y_before[],
             aj_sim_segment *seg)
{
  gsl_odeiv2_driver *d = s->e->driver;
  /* A one-step stepper that evaluated f at the step's end already has y'
     there (the multistep ones' dydt_out is their own). */
  int known = d->s->type->gives_exact_dydt_out && s->e->kind != AJ_STEPPER_MSADAMS
              && s->e->kind != AJ_STEPPER_MSBDF && !landed;
  if (known)
    memcpy (s->dy, d->e->dydt_out, sizeof s->dy);
  int status = derivatives (s, s->t, s->y, s->dy, s->ddy, known);
  if (status != GSL_SUCCESS)
    AJ_FAIL (status);
  s->have_derivs = 1;
  seg->t1 = s->t;
  aj_sim_state (s, seg->y1);
  memcpy (seg->dy1, s->dy, sizeof seg->dy1);
  memcpy (seg->ddy1, s->ddy, sizeof seg->ddy1);
  if (landed && (status = derivatives (s, t_before, y_before, seg->dy1, seg->ddy1, 0)))
    AJ_FAIL (status);
  return AJ_OK;
}

static int
run (aj_sim *s, double t_end, aj_sim_observer obs, void *data, int capped)
{
  gsl_odeiv2_driver *d = s->e->driver;
  if (!(isfinite (t_end) && t_end >= s->t))
    AJ_FAIL (GSL_EDOM);
  if (t_end - s->t_reset > s->o.max_time)
    AJ_FAIL (AJ_ETIMECAP);
  /* Without an observer no dense output is needed: no derivatives at the
     step ends, and no step cap unless asked for. */
  double hmax = capped ? s->hmax : (s->o.hmax > 0 ? s->o.hmax : INFINITY);
  double kink = next_kink (s, s->t);
  unsigned branch = s->events ? branch_at (s, s->t, s->y, NULL) : 0;
  if (obs != NULL && !s->have_derivs)
    {
      int status = derivatives (s, s->t, s->y, s->dy, s->ddy, 0);
      if (status != GSL_SUCCESS)
        AJ_FAIL (status);
      s->have_derivs = 1;
    }
  while (s->t < t_end)
    {
      aj_sim_segment seg;
      if (obs != NULL)
        {
          seg.t0 = s->t;
          aj_sim_state (s, seg.y0);
          memcpy (seg.dy0, s->dy, sizeof seg.dy0);
          memcpy (seg.ddy0, s->ddy, sizeof seg.ddy0);
        }
      if (s->h > hmax)
        s->h = hmax;
      double t_prev = s->t, y_prev[AJ_DIM] = { s->y[0], s->y[1] };
      int status = evolve (s, d, &s->sys, &s->t, fmin (t_end, kink), &s->h, s->y);
      if (status)
        return status;
      /* A step that crossed a state event ends just past it instead: the
         stepper restarts there on the new branch. */
      int landed = 0;
      double t_before, y_before[AJ_DIM];
      if (s->events)
        {
          if ((status = step_events (s, s->e->aux, &s->sys, t_prev, y_prev, &s->t, s->y,
                                     &branch, &t_before, y_before, &landed)))
            AJ_FAIL (status);
          if (landed)
            {
              gsl_odeiv2_step_reset (d->s);
              gsl_odeiv2_evolve_reset (d->e);
            }
        }
      if (s->t >= kink)
        kink = next_kink (s, s->t);
      s->have_derivs = 0;
      if (s->y[0] < s->range_lo || s->y[0] > s->range_hi)
        AJ_FAIL (AJ_ELEAVES);   /* the state stays valid to run on from */
      if (obs != NULL)
        {
          if ((status = end_segment (s, landed, t_before, y_before, &seg)))
            return status;
          if ((status = obs (s, &seg, data)) != 0)
            return status;
        }
    }
  return AJ_OK;
}

int
aj_sim_run (aj_sim *s, double t_end, aj_sim_observer obs, void *data)
{
  return run (s, t_end, obs, data, obs != NULL);
}

int
aj__sim_run_capped (aj_sim *s, double t_end)
{
  return run (s, t_end, NULL, NULL, 1);
}

typedef struct
{
  const double *times;
  size_t n, next;
  double *y;
} sampler;

static int
sample_step (aj_sim *s, const aj_sim_segment *seg, void *data)
{
  sampler *sm = data;
  while (sm->next < sm->n && sm->times[sm->next] <= seg->t1)
    {
      int status = aj__sim_value (s, seg, sm->times[sm->next], sm->y + AJ_DIM * sm->next);
      if (status)
        return status;
      sm->next++;
    }
  return 0;
}

int
aj_sim_sample (aj_sim *s, double t_end, const double times[], size_t n, double y[])
{
  sampler sm = { times, n, 0, y };
  for (size_t i = 0; i < n; i++)
    if (!(times[i] >= s->t && times[i] <= t_end) || (i > 0 && times[i] < times[i - 1]))
      AJ_FAIL (GSL_EDOM);
  while (sm.next < n && times[sm.next] == s->t)
    {
      aj_sim_state (s, y + AJ_DIM * sm.next);
      sm.next++;
    }
  return aj_sim_run (s, t_end, sample_step, &sm);
}

const aj_params *
aj__sim_params (const aj_sim *s)
{
  return s->is_model ? &s->p : NULL;
}

int
aj__sim_rhs (aj_sim *s, double t, const double y[AJ_DIM], double dydt[AJ_DIM])
{
  double x[AJ_DIM] = { y[0] - s->offset, y[1] };
  int status = counted_rhs (t, x, dydt, s);
  if (status != GSL_SUCCESS)
    AJ_FAIL (status);
  return AJ_OK;
}

void
aj__sim_set_range (aj_sim *s, double lo, double hi)
{
  s->range_lo = lo - s->offset, s->range_hi = hi - s->offset;
}

void
aj__sim_set_hmax (aj_sim *s, double hmax)
{
  s->hmax = hmax > 0 ? hmax : step_cap (s);
}

double
aj__sim_rtol (const aj_sim *s)
{
  return s->o.rtol;
}

/* z = (x, omega, M00, M01, M10, M11): y' = f, M' = A(t, y) M. */
static int
variational_rhs (double t, const double z[], double dz[], void *data)
{
  aj_sim *s = data;
  double jac[4], dfdt[2];
  int status = counted_rhs (t, z, dz, s);
  if (status == GSL_SUCCESS)
    status = counted_jac (t, z, jac, dfdt, s);
  if (status != GSL_SUCCESS)
    return status;
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++)
      dz[2 + 2 * i + j] = jac[2 * i] * z[2 + j] + jac[2 * i + 1] * z[4 + j];
  return GSL_SUCCESS;
}

/* For the implicit steppers: exact in M, with the y-dependence of A (second
   derivatives of the model) left out; that only slows their Newton loop. */
static int
variational_jac (double t, const double z[], double *dfdz, double dfdt[], void *data)
{
  aj_sim *s = data;
  double jac[4], jdt[2];
  int status = counted_jac (t, z, jac, jdt, s);
  if (status != GSL_SUCCESS)
    return status;
  memset (dfdz, 0, 36 * sizeof *dfdz);
  /* y block */
  dfdz[0 * 6 + 0] = jac[0], dfdz[0 * 6 + 1] = jac[1];
  dfdz[1 * 6 + 0] = jac[2], dfdz[1 * 6 + 1] = jac[3];
  /* M rows: dM_ij/dt = A_i0 M_0j + A_i1 M_1j; z index of M_ij is 2 + 2i + j */
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++)
      for (int k = 0; k < 2; k++)
        dfdz[(2 + 2 * i + j) * 6 + (2 + 2 * k + j)] = jac[2 * i + k];
  dfdt[0] = jdt[0], dfdt[1] = jdt[1];
  for (int k = 2; k < 6; k++)
    dfdt[k] = 0;
  return GSL_SUCCESS;
}

/* The current engine's variational driver (and, with state events, its
   one-step stepper), made on first use. */
static int
var_engine (aj_sim *s, double period)
{
  if (s->e->var_driver == NULL)
    {
      s->var = (gsl_odeiv2_system) { variational_rhs, variational_jac, 6, s };
      s->e->var_driver = gsl_odeiv2_driver_alloc_y_new (&s->var, stepper_type (s->e->kind),
                                                        period / 100, s->o.atol, s->o.rtol);
      if (s->e->var_driver == NULL || !angle_control (s, s->e, s->e->var_driver))
        AJ_FAIL (GSL_ENOMEM);
    }
  if (s->events && s->e->var_aux == NULL)
    {
      s->e->var_aux = gsl_odeiv2_step_alloc (s->e->aux_type, 6);
      if (s->e->var_aux == NULL
          || gsl_odeiv2_step_set_driver (s->e->var_aux, s->e->var_driver) != GSL_SUCCESS)
        AJ_FAIL (GSL_ENOMEM);
    }
  return AJ_OK;
}

/* The monodromy's jump at an event from branch BEFORE to AFTER, in the
   variational state Z.  Entering a stop switches its damper on: the
   vector field jumps by (0, -c_s omega / J) across theta = lo or hi, and
   the monodromy by the saltation matrix I + (f+ - f-) n^T / (n^T f-) =
   [1 0; -c_s/J 1] (n = (1, 0), n^T f- = omega).  Leaving it, and the
   other events, are continuous. */
static void
saltation (const aj_sim *s, unsigned before, unsigned after, double z[6])
{
  unsigned stops = 1u << AJ__EVENT_LO | 1u << AJ__EVENT_HI;
  if (after & stops & ~before)
    {
      double r = aj__stop_c (&s->p) / s->p.inertia;
      z[4] -= r * z[2], z[5] -= r * z[3];
    }
}

int
aj__sim_period_map (aj_sim *s, double t0, double period, const double y0[AJ_DIM],
                    double yT[AJ_DIM], double m[4], double *lo, double *hi)
{
  int status = var_engine (s, period);
  if (status)
    return status;
  gsl_odeiv2_driver *d = s->e->var_driver;
  status = gsl_odeiv2_driver_reset (d);
  if (status)
    AJ_FAIL (status);
  aj__control_angle_reset (d->c, s->motion);
  double z[6] = { y0[0] - s->offset, y0[1], 1, 0, 0, 1 };
  double t = t0, t_end = t0 + period, h = period / 100;
  double kink = next_kink (s, t);
  unsigned branch = s->events ? branch_at (s, t, z, NULL) : 0;
  *lo = *hi = y0[0];
  while (t < t_end)
    {
      double t_prev = t, z_prev[6];
      memcpy (z_prev, z, sizeof z_prev);
      if ((status = evolve (s, d, &s->var, &t, fmin (t_end, kink), &h, z)))
        return status;
      if (s->events)
        {
          double t_before, z_before[6];
          unsigned before = branch;
          int landed;
          if ((status = step_events (s, s->e->var_aux, &s->var, t_prev, z_prev, &t, z, &branch,
                                     &t_before, z_before, &landed)))
            AJ_FAIL (status);
          if (landed)
            {
              gsl_odeiv2_step_reset (d->s);
              gsl_odeiv2_evolve_reset (d->e);
              saltation (s, before, branch, z);
            }
        }
      if (z[0] < s->range_lo || z[0] > s->range_hi)
        AJ_FAIL (AJ_ELEAVES);
      if (t >= kink)
        kink = next_kink (s, t);
      *lo = fmin (*lo, z[0] + s->offset);
      *hi = fmax (*hi, z[0] + s->offset);
    }
  yT[0] = z[0] + s->offset, yT[1] = z[1];
  memcpy (m, z + 2, 4 * sizeof *m);
  return AJ_OK;
}

int
aj__sim_restart (aj_sim *s, double t0, const double y0[AJ_DIM])
{
  aj_sim_stats kept = s->stats;
  double t_reset = s->t_reset;
  int status = aj_sim_reset (s, t0, y0);
  kept.rhs_evals += s->stats.rhs_evals;
  kept.jac_evals += s->stats.jac_evals;
  s->stats = kept;
  s->t_reset = t_reset;
  return status;
}

void
aj__sim_count (aj_sim *s, unsigned long n)
{
  s->stats.rhs_evals += n;
}
