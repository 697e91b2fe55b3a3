/* steady.c: the periodic steady state under a drive (period-map
   convergence with the remaining transient extrapolated), and its
   measurement: extrema where omega = 0, harmonics with FFTW, THD. */
#include <config.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "internal.h"
#include "sim.h"

struct aj_steady_ws
{
  size_t n;
  double *theta;
  aj_spectrum *sp;
};

void
aj_steady_options_default (aj_steady_options *o, const aj_params *p)
{
  *o = (aj_steady_options) { .freq = p->freq, .phase = p->phase,
                             .reference = p->theta_rest, .tol = 1e-9, .atol = 1e-15,
                             .max_periods = 20000, .samples = 256, .nharm = 8 };
}

aj_steady_ws *
aj_steady_ws_alloc (size_t samples)
{
  aj_steady_ws *w = calloc (1, sizeof *w);
  if (w == NULL)
    return NULL;
  w->n = samples;
  w->theta = malloc (samples * sizeof *w->theta);
  w->sp = aj_spectrum_alloc (samples);
  if (w->theta == NULL || w->sp == NULL)
    {
      aj_steady_ws_free (w);
      return NULL;
    }
  return w;
}

void
aj_steady_ws_free (aj_steady_ws *w)
{
  if (w == NULL)
    return;
  free (w->theta);
  aj_spectrum_free (w->sp);
  free (w);
}

/* One measured period: samples for the FFT, extrema refined where omega
   changes sign. */
typedef struct
{
  aj_steady_ws *w;
  double t0, period;
  size_t next;
  double max, min;
  int status;
} period_measure;

/* Interpolated omega at fraction x of the segment. */
static double
omega_at (const aj_sim_segment *seg, double t)
{
  double y[AJ_DIM];
  aj_sim_segment_eval (seg, t, y);
  return y[1];
}

/* The extremum between ta and tb, where omega changes sign: bisection on
   the interpolant, then the state there to the integrator's accuracy (an
   error delta in the time moves theta only by theta'' delta^2 / 2). */
static int
refine (aj_sim *s, const aj_sim_segment *seg, double ta, double tb, double *theta)
{
  double wa = omega_at (seg, ta);
  for (int i = 0; i < 60 && tb - ta > 4 * DBL_EPSILON * fabs (tb); i++)
    {
      double tm = 0.5 * (ta + tb), wm = omega_at (seg, tm);
      if ((wm > 0) == (wa > 0))
        ta = tm, wa = wm;
      else
        tb = tm;
    }
  double y[AJ_DIM];
  int status = aj_sim_segment_exact (s, seg, 0.5 * (ta + tb), y);
  *theta = y[0];
  return status;
}

static int
measure_step (aj_sim *s, const aj_sim_segment *seg, void *data)
{
  period_measure *m = data;
  aj_steady_ws *w = m->w;
  while (m->next < w->n)
    {
      double t = m->t0 + m->period * (double) m->next / (double) w->n;
      if (t > seg->t1)
        break;
      double y[AJ_DIM];
      aj_sim_segment_eval (seg, t, y);
      w->theta[m->next++] = y[0];
    }
  /* Sign changes of omega at five points across the step. */
  enum { PROBES = 5 };
  double tp[PROBES], wp[PROBES];
  for (int i = 0; i < PROBES; i++)
    {
      tp[i] = seg->t0 + (seg->t1 - seg->t0) * i / (PROBES - 1);
      wp[i] = i == 0 ? seg->y0[1] : i == PROBES - 1 ? seg->y1[1] : omega_at (seg, tp[i]);
    }
  for (int i = 0; i + 1 < PROBES; i++)
    {
      int is_max = wp[i] > 0 && wp[i + 1] <= 0, is_min = wp[i] < 0 && wp[i + 1] >= 0;
      if (!is_max && !is_min)
        continue;
      double theta;
      int status = refine (s, seg, tp[i], tp[i + 1], &theta);
      if (status)
        return m->status = status;
      if (is_max && theta > m->max)
        m->max = theta;
      if (is_min && theta < m->min)
        m->min = theta;
    }
  if (seg->y1[0] > m->max)
    m->max = seg->y1[0];
  if (seg->y1[0] < m->min)
    m->min = seg->y1[0];
  return 0;
}

/* The range of theta over one period, from the step ends. */
typedef struct
{
  double lo, hi;
} range;

static int
range_step (aj_sim *s, const aj_sim_segment *seg, void *data)
{
  (void) s;
  range *r = data;
  r->lo = fmin (r->lo, seg->y1[0]);
  r->hi = fmax (r->hi, seg->y1[0]);
  return 0;
}

int
aj_steady_state (aj_sim *s, aj_steady_ws *w, const aj_steady_options *o, aj_steady *out)
{
  if (!(isfinite (o->freq) && o->freq > 0 && o->tol > 0 && o->atol >= 0 && o->max_periods > 0)
      || o->nharm < 1 || o->nharm > AJ_MAX_HARMONICS || 2 * o->nharm >= w->n
      || o->samples != w->n)
    AJ_FAIL (GSL_EINVAL);
  const aj_params *p = aj__sim_params (s);
  /* Without passive stiffness the model is 2 pi periodic in theta, and a
     periodic state may advance by whole turns each period. */
  int angle_periodic = p != NULL && p->eta_p == 0;
  double period = 1 / o->freq, w_drive = AJ_TWO_PI * o->freq;
  double t_start = aj_sim_time (s), prev[AJ_DIM], y[AJ_DIM];
  double d_prev = NAN, turns = 0;
  unsigned long k;
  int converged = 0, status;

  aj_sim_state (s, prev);
  double lowest = prev[0], highest = prev[0];
  for (k = 1; k <= o->max_periods && !converged; k++)
    {
      range span = { prev[0], prev[0] };
      if ((status = aj_sim_run (s, t_start + (double) k * period, range_step, &span)))
        return status;
      aj_sim_state (s, y);
      lowest = fmin (lowest, y[0]);
      highest = fmax (highest, y[0]);
      double dtheta = y[0] - prev[0];
      turns = angle_periodic ? round (dtheta / AJ_TWO_PI) : 0;
      dtheta -= turns * AJ_TWO_PI;
      double d = fmax (fabs (dtheta), fabs (y[1] - prev[1]) / w_drive);
      /* What is left of the transient is about d r / (1 - r) for a
         contraction r per period: small steps of a slow decay are not
         convergence. */
      double left = INFINITY;
      if (k >= 2 && d_prev > 0 && d < d_prev)
        {
          double r = d / d_prev;
          left = d * fmax (1, r / (1 - r));
        }
      double tol = o->tol * (span.hi - span.lo) + o->atol;
      converged = d <= 1e-3 * tol || left <= tol;
      d_prev = d;
      prev[0] = y[0], prev[1] = y[1];
    }
  if (!converged)
    {
      out->periods = o->max_periods;
      out->spins = highest - lowest >= AJ_TWO_PI;
      AJ_FAIL (out->spins ? AJ_ESPIN : AJ_ENOCONVERGE);
    }
  out->periods = k - 1;

  /* Measure one more period. */
  period_measure m = { w, aj_sim_time (s), period, 1, y[0], y[0], 0 };
  out->t0 = m.t0;
  out->y0[0] = y[0], out->y0[1] = y[1];
  w->theta[0] = y[0];
  status = aj_sim_run (s, m.t0 + period, measure_step, &m);
  if (status)
    return status;
  if (m.next != w->n)
    AJ_FAIL (GSL_ESANITY);
  if ((status = aj_spectrum_harmonics (w->sp, w->theta, o->nharm, out->h)))
    return status;
  /* The samples start at w t0; harmonics are quoted relative to
     sin (n (w t + phase)). */
  double shift = o->phase + w_drive * m.t0;
  for (size_t n = 1; n <= o->nharm; n++)
    {
      aj_harmonic *h = &out->h[n];
      h->phase = aj__wrap (h->phase - (double) n * shift);
      h->cos_coef = h->amp * sin (h->phase);
      h->sin_coef = h->amp * cos (h->phase);
    }
  out->nharm = o->nharm;
  out->max = m.max;
  out->min = m.min;
  out->p2p = m.max - m.min;
  out->ext = m.max - o->reference;
  out->fl = o->reference - m.min;
  out->mean = out->h[0].cos_coef;
  out->bias = out->mean - o->reference;
  out->thd = aj_spectrum_thd (out->h, o->nharm);
  out->turns = turns;
  out->spins = turns != 0 || out->p2p >= AJ_TWO_PI;
  return AJ_OK;
}
