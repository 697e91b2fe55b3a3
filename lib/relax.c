/* relax.c: passive release (asymjoint(7) section 5, paper Fig. 2): tau_relax of
   the model by event detection, tau_lin of its linearisation in closed
   form. */
#include <config.h>
#include <float.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include "internal.h"
#include "sim.h"

const char *const aj_relax_criterion_names[] = { "first", "settle", NULL };
const char *const aj_damping_names[] = { "over", "critical", "under", NULL };

#define BAND (1 / M_E)        /* |x| <= |x0| / e */
#define STOP (AJ_ELAST + 1)   /* an observer's "found it" */

void
aj_relax_options_default (aj_relax_options *o)
{
  *o = (aj_relax_options) { .theta_dev = 30 * AJ_PI / 180, .criterion = AJ_RELAX_FIRST,
                            .max_time = 1e5 };
}

/* ------------------------------------------------ the linear closed form */

typedef struct
{
  aj_damping kind;
  double r1, r2;          /* over: the real roots, r2 < r1 < 0 */
  double sigma, wd;       /* under: decay rate and damped frequency */
  double target;          /* solve x(t) = target */
} linear_free;

static double
linear_x (double t, const linear_free *l)
{
  switch (l->kind)
    {
    case AJ_DAMPING_OVER:
      return (l->r2 * exp (l->r1 * t) - l->r1 * exp (l->r2 * t)) / (l->r2 - l->r1);
    case AJ_DAMPING_CRITICAL:
      return (1 + l->sigma * t) * exp (-l->sigma * t);
    default:
      return exp (-l->sigma * t) * (cos (l->wd * t) + l->sigma / l->wd * sin (l->wd * t));
    }
}

static double
linear_g (double t, void *data)
{
  const linear_free *l = data;
  return linear_x (t, l) - l->target;
}

/* The root of x(t) = target in [lo, hi], where x is monotone. */
static int
bracketed (linear_free *l, double lo, double hi, double *t)
{
  gsl_function fn = { linear_g, l };
  gsl_root_fsolver *s = gsl_root_fsolver_alloc (gsl_root_fsolver_brent);
  if (s == NULL)
    AJ_FAIL (GSL_ENOMEM);
  int status = gsl_root_fsolver_set (s, &fn, lo, hi);
  for (int i = 0; status == GSL_SUCCESS && i < 200; i++)
    {
      status = gsl_root_fsolver_iterate (s);
      double a = gsl_root_fsolver_x_lower (s), b = gsl_root_fsolver_x_upper (s);
      if (gsl_root_test_interval (a, b, 0, 4 * DBL_EPSILON) == GSL_SUCCESS)
        break;
    }
  *t = gsl_root_fsolver_root (s);
  gsl_root_fsolver_free (s);
  if (status)
    AJ_FAIL (status);
  return AJ_OK;
}

int
aj_relax_linear (double J, double c, double k, aj_relax_criterion criterion,
                 double *tau, aj_damping *damping)
{
  if (!(J > 0 && c > 0 && k > 0 && isfinite (J * c * k)))
    AJ_FAIL (GSL_EDOM);
  double disc = c * c - 4 * J * k;
  linear_free l = { .target = BAND };
  if (fabs (disc) <= 1e-12 * c * c)
    l.kind = AJ_DAMPING_CRITICAL, l.sigma = c / (2 * J);
  else if (disc > 0)
    {
      double q = c + sqrt (disc);
      l.kind = AJ_DAMPING_OVER, l.r1 = -2 * k / q, l.r2 = -q / (2 * J);
    }
  else
    l.kind = AJ_DAMPING_UNDER, l.sigma = c / (2 * J), l.wd = sqrt (-disc) / (2 * J);
  *damping = l.kind;

  if (l.kind != AJ_DAMPING_UNDER)
    {
      /* Monotone decay: bracket by doubling from the slow time scale. */
      double hi = l.kind == AJ_DAMPING_OVER ? -1 / l.r1 : 1 / l.sigma;
      while (linear_x (hi, &l) > BAND)
        hi *= 2;
      return bracketed (&l, 0, hi, tau);
    }
  /* Underdamped: x falls monotonically between extrema t_n = n pi / wd,
     where |x| = exp (-sigma n pi / wd). */
  double half = AJ_PI / l.wd;
  long n = criterion == AJ_RELAX_SETTLE ? (long) ceil (l.wd / (l.sigma * AJ_PI)) - 1 : 0;
  if (n < 0)
    n = 0;
  l.target = (n % 2 ? -1 : 1) * BAND;
  return bracketed (&l, (double) n * half, (double) (n + 1) * half, tau);
}

/* ------------------------------------------------ the model, by events */

typedef struct
{
  double center, band;      /* theta*, |theta_dev| / e */
  double k, J;              /* for the energy bound of settle */
  aj_relax_criterion criterion;
  double last_down;         /* the latest time |x| fell through the band */
} relax_events;

static double
excess (const relax_events *ev, const double y[AJ_DIM])
{
  return fabs (y[0] - ev->center) - ev->band;
}

/* The release's event function: |x| - band, g' = sign(x) omega. */
static int
band_event (aj_sim *s, double t, const double y[AJ_DIM], void *data, double *g, double *dg)
{
  (void) s, (void) t;
  const relax_events *ev = data;
  *g = excess (ev, y);
  if (dg)
    *dg = (y[0] - ev->center > 0 ? 1 : -1) * y[1];
  return AJ_OK;
}

/* |x| fell through the band at t. */
static int
fell (double t, const double y[AJ_DIM], int dir, void *data)
{
  (void) y, (void) dir;
  relax_events *ev = data;
  ev->last_down = t;
  return ev->criterion == AJ_RELAX_FIRST ? STOP : 0;
}

static int
relax_step (aj_sim *s, const aj_sim_segment *seg, void *data)
{
  relax_events *ev = data;
  int status = aj__sim_locate (s, seg, band_event, -1, fell, ev);
  if (status)
    return status;
  /* settle: done once the linear energy bound keeps |x| well inside. */
  double x = seg->y1[0] - ev->center, w = seg->y1[1];
  if (!isnan (ev->last_down) && excess (ev, seg->y1) < 0
      && sqrt (x * x + ev->J * w * w / ev->k) < 0.5 * ev->band)
    return STOP;
  return 0;
}

int
aj_relax_run (aj_sim *s, const aj_params *p, const aj_relax_options *o,
              aj_relax_result *out)
{
  if (!(isfinite (o->theta_dev) && o->theta_dev != 0 && o->max_time > 0))
    AJ_FAIL (GSL_EDOM);
  aj_params q = *p;
  q.drive = AJ_DRIVE_NONE;
  q.amplitude = 0;
  aj_linear lin;
  int status = aj_linear_at (&q, &lin);
  if (status)
    return status;
  out->theta_star = lin.theta_star;
  out->k = lin.k, out->c = lin.c;
  if ((status = aj_relax_linear (q.inertia, lin.c, lin.k, o->criterion, &out->tau_lin,
                                 &out->damping)))
    return status;

  if ((status = aj_sim_set_params (s, &q)))
    return status;
  /* Steps short against the decay and the ringing, for the event probes. */
  double scale = fmin (lin.c / lin.k, 1 / lin.wn);
  aj__sim_set_hmax (s, scale / 8);
  double y0[AJ_DIM] = { lin.theta_star + o->theta_dev, 0 };
  if ((status = aj_sim_reset (s, 0, y0)))
    return status;
  relax_events ev = { lin.theta_star, fabs (o->theta_dev) * BAND, lin.k, q.inertia,
                      o->criterion, NAN };
  status = aj_sim_run (s, o->max_time, relax_step, &ev);
  if (status == STOP)
    {
      out->tau_relax = ev.last_down;
      return AJ_OK;
    }
  if (status)
    return status;
  AJ_FAIL (AJ_ENORELAX);
}
