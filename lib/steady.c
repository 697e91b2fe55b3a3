/* steady.c: the periodic steady state under a drive (period-map
   convergence with the remaining transient extrapolated), and its
   measurement: extrema where omega = 0, harmonics with FFTW, THD. */
#include <config.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include "internal.h"
#include "sim.h"

const char *const aj_steady_method_names[] = { "auto", "integrate", "shooting", "hb", NULL };

#define NEWTON_MAX 12
#define UNSTABLE (1 + 1e-6)

struct aj_steady_ws
{
  size_t n;
  double *theta;
  aj_spectrum *sp;
  aj_hb *hb;                    /* harmonic balance (lib/hb.c) */
};

void
aj_steady_options_default (aj_steady_options *o, const aj_params *p)
{
  *o = (aj_steady_options) { .freq = p->freq, .phase = p->phase,
                             .reference = p->theta_rest, .tol = 1e-9, .atol = 1e-15,
                             .max_periods = 20000, .samples = 256, .nharm = 8,
                             .method = AJ_STEADY_AUTO, .floquet = 0, .decay = 0,
                             .fastest = 0, .spin_limit = AJ_PI, .balance = 1 };
}

void
aj_steady_options_linear (aj_steady_options *o, const aj_linear *lin)
{
  /* c > 0 for the model (unit passive damping), so decay > 0: the clamp
     only keeps a foreign linearisation valid */
  o->decay = fmax (0, aj_linear_decay (lin));
  o->fastest = aj_linear_fastest (lin);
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
  w->hb = aj_hb_alloc (AJ_HB_MAX_HARMONICS);
  if (w->theta == NULL || w->sp == NULL || w->hb == NULL)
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
  aj_hb_free (w->hb);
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
  double lo, hi;                /* the joint's range (spin_limit) */
} period_measure;

/* Start measuring the period that begins now, at state Y. */
static void
start_period (period_measure *m, aj_sim *s, double period, const double y[AJ_DIM],
              aj_steady *out)
{
  *m = (period_measure) { m->w, aj_sim_time (s), period, 1, y[0], y[0], m->lo, m->hi };
  m->w->theta[0] = y[0];
  out->t0 = m->t0;
  out->y0[0] = y[0], out->y0[1] = y[1];
}

/* The extrema's event function: omega, and omega' from the model. */
static int
omega_event (aj_sim *s, double t, const double y[AJ_DIM], void *data, double *g, double *dg)
{
  (void) data;
  double dydt[AJ_DIM];
  int status = dg ? aj__sim_rhs (s, t, y, dydt) : AJ_OK;
  *g = y[1];
  if (dg)
    *dg = dydt[1];
  return status;
}

/* An extremum at (t, y): a maximum where omega falls through zero. */
static int
extremum (double t, const double y[AJ_DIM], int dir, void *data)
{
  (void) t;
  period_measure *m = data;
  if (dir < 0 && y[0] > m->max)
    m->max = y[0];
  if (dir > 0 && y[0] < m->min)
    m->min = y[0];
  return 0;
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
      int status = aj__sim_value (s, seg, t, y);
      if (status)
        return status;
      w->theta[m->next++] = y[0];
    }
  int status = aj__sim_locate (s, seg, omega_event, 0, extremum, m);
  if (status)
    return status;
  if (seg->y1[0] > m->max)
    m->max = seg->y1[0];
  if (seg->y1[0] < m->min)
    m->min = seg->y1[0];
  /* The step's ends are checked by the simulation; an extremum between
     them may be out of range too. */
  if (m->max > m->hi || m->min < m->lo)
    AJ_FAIL (AJ_ELEAVES);
  return 0;
}

/* Eigenvalues of the 2 x 2 monodromy matrix. */
static void
multipliers (const double m[4], aj_steady *out)
{
  double tr = m[0] + m[3], det = m[0] * m[3] - m[1] * m[2], disc = tr * tr / 4 - det;
  if (disc >= 0)
    {
      double r = sqrt (disc);
      out->floquet[0] = gsl_complex_rect (tr / 2 + r, 0);
      out->floquet[1] = gsl_complex_rect (tr / 2 - r, 0);
    }
  else
    {
      double r = sqrt (-disc);
      out->floquet[0] = gsl_complex_rect (tr / 2, r);
      out->floquet[1] = gsl_complex_rect (tr / 2, -r);
    }
  out->floquet_max = fmax (gsl_complex_abs (out->floquet[0]), gsl_complex_abs (out->floquet[1]));
  out->unstable = out->floquet_max > UNSTABLE;
}

typedef struct
{
  double period, w;
  double omega_scale;           /* omega / omega_scale is an angle */
  int angle_periodic;
  double rel, atol;
  double prior;                 /* the contraction per period known in advance (1: none) */
} steady_setup;

/* The period-map residual, scaled: theta, and omega / w (w the larger of
   the drive's and the fastest linear rate: the angle an omega offset
   moves free motion by). */
static double
residual (const steady_setup *ss, const double y0[], const double y1[], double *turns)
{
  double dtheta = y1[0] - y0[0];
  *turns = ss->angle_periodic ? round (dtheta / AJ_TWO_PI) : 0;
  dtheta -= *turns * AJ_TWO_PI;
  return fmax (fabs (dtheta), fabs (y1[1] - y0[1]) / ss->omega_scale);
}

/* The residuals of the periods integrated so far. */
typedef struct
{
  unsigned long k;              /* periods */
  double d, d_prev;             /* the last two residuals */
  double r;                     /* the last period's contraction (NaN: it did not contract) */
  double rate;                  /* the latest contraction seen (NaN: none) */
} contraction;

/* Add the residual D of another period, and return what is left of the
   transient: about d r / (1 - r) for a contraction r per period (small
   steps of a slow decay are not convergence), INFINITY while the periods
   do not contract.  Complex multipliers make the residual oscillate, so
   one small ratio can be luck: r is the larger of the last two.  After a
   first period under a known fast contraction (PRIOR), d itself. */
static double
contraction_add (contraction *c, double d, double prior)
{
  double left = INFINITY;
  c->k++;
  c->r = NAN;
  if (c->k >= 2 && c->d > 0 && d < c->d)
    {
      c->r = d / c->d;
      if (c->k >= 3 && c->d_prev > 0)
        c->r = fmax (c->r, c->d / c->d_prev);
      left = c->r < 1 ? d * fmax (1, c->r / (1 - c->r)) : INFINITY;
      c->rate = c->r;
    }
  else if (c->k == 1 && prior < 0.01)
    left = d;
  c->d_prev = c->d;
  c->d = d;
  return left;
}

/* What plain integration showed. */
typedef struct
{
  int status;                   /* AJ_OK, or the simulation's failure */
  int converged;                /* a measured period settled */
  unsigned subharmonic;         /* the boundary states settled with this period (>= 2) */
  int hopeless;                 /* stopped early: it cannot settle within the cap */
  double rate;                  /* the contraction per period (NaN: none seen) */
  double travel;                /* the range of theta at the period ends */
} integration;

/* The last AJ_SUBHARMONIC_MAX period-boundary states, and the residual of
   each against the one j periods before (j = 2..), to recognise an
   attractor of j drive periods (past a period doubling the map's fixed
   point is unstable, and integration would otherwise run to the cap). */
typedef struct
{
  double y[AJ_SUBHARMONIC_MAX][AJ_DIM];   /* state after period k at k % MAX */
  /* residual j periods back, by the phase k % j of the orbit it ended at */
  double d[AJ_SUBHARMONIC_MAX + 1][AJ_SUBHARMONIC_MAX];
  unsigned settled[AJ_SUBHARMONIC_MAX + 1];/* periods in a row that settled */
} subharmonics;

/* Period K ended at Y, with residual D1 against the previous boundary and
   tolerance TOL: the attractor's period in drive periods when the states
   repeat every j >= 2 periods, else 0.  Settled as one period is: the
   residual under 1e-3 TOL, or what is left of the transient, d r / (1 -
   r) for the contraction r over j periods (taken at the same phase of the
   orbit: successive residuals belong to different phases and differ by
   the phase, not the transient), under TOL; held for 4 j periods in a row
   (every phase settled), with successive states more than 10 TOL apart
   and no divisor i >= 2 of j repeating within 10 TOL (the shorter period
   is reported when it settles).  A slow period-1 transient under a
   multiplier mu near -1 has |y_k - y_{k-2}| = (1 + mu) |y_k - y_{k-1}|
   and contracts by mu^2 over two periods, so what is left stays near D1;
   only within 1e-4 of mu = -1, where the transient needs over 10^4
   periods, can the 1e-3 floor take it for a period-2 orbit.  Noise is not
   settling: where the j-period map's integration error exceeds 1e-3 TOL
   and does not contract (the steps of a subharmonic orbit need not repeat
   from orbit to orbit as one period's do), integration runs to the cap as
   before. */
static unsigned
subharmonic_add (subharmonics *h, unsigned long k, const steady_setup *ss, const double y[],
                 double d1, double tol)
{
  unsigned found = 0;
  double d[AJ_SUBHARMONIC_MAX + 1], turns;
  for (unsigned j = 2; j <= AJ_SUBHARMONIC_MAX && j <= k; j++)
    {
      d[j] = residual (ss, h->y[(k - j) % AJ_SUBHARMONIC_MAX], y, &turns);
      double *back = &h->d[j][k % j], r = k >= 2 * j && *back > 0 ? d[j] / *back : NAN;
      double left = r < 1 ? d[j] * fmax (1, r / (1 - r)) : INFINITY;
      *back = d[j];
      h->settled[j] = d[j] <= 1e-3 * tol || left <= tol ? h->settled[j] + 1 : 0;
    }
  for (unsigned j = 2; j <= AJ_SUBHARMONIC_MAX && j <= k && !found; j++)
    {
      int shorter = 0;
      for (unsigned i = 2; i < j; i++)
        shorter |= j % i == 0 && d[i] <= 10 * tol;
      if (h->settled[j] >= 4 * j && d1 > 10 * tol && !shorter)
        found = j;
    }
  h->y[k % AJ_SUBHARMONIC_MAX][0] = y[0];
  h->y[k % AJ_SUBHARMONIC_MAX][1] = y[1];
  return found;
}

/* The residual's progress, window by window of W = limit / 8 periods:
   the largest residual of the window under way and of the one before,
   and how many windows in a row have not halved the one before's. */
typedef struct
{
  double cur, prev;
  unsigned stalls;
} progress;

/* Period K of at most LIMIT left residual D against tolerance TOL:
   nonzero when the periods left cannot bring it down to TOL at the rate
   it has shown.  Two windows in a row have not halved the largest
   residual of the window before, so at one halving in W periods at best
   it needs W log2 (largest / TOL) more, and that is more than LIMIT - K.
   The windows' largest residuals, not single ones: a start off the orbit
   in theta alone moves little in its first period, and complex
   multipliers make the residual rise and fall, while the envelope of a
   decaying transient halves from window to window.  One that could
   settle within the cap needs about 25 halvings, so its envelope halves
   in a window (W = cap / 8) with room to spare.  Chaos is the case
   (integration otherwise runs to the cap: 0.2 s of Fig. 4A's 1.1 s of
   CPU for one point); a chaotic transient, or a plateau, that lasts over
   two windows before the motion settles is taken for chaos (the cap,
   --max-periods, sets how long one may last).  Not for a cap under 400,
   whose W is too short to tell a rate. */
static int
hopeless (progress *g, unsigned long k, unsigned long limit, double d, double tol)
{
  unsigned long w = limit / 8;
  if (limit < 400)
    return 0;
  g->cur = fmax (g->cur, d);
  if (k % w != 0)
    return 0;
  g->stalls = k > w && !(g->cur <= g->prev / 2) ? g->stalls + 1 : 0;
  int stop = g->stalls >= 2 && g->cur > tol
             && (double) (limit - k) < (double) w * log2 (g->cur / tol);
  g->prev = g->cur, g->cur = 0;
  return stop;
}

/* Plain integration: period after period until the boundary states agree,
   LIMIT periods at the most, or fewer when they cannot agree within it
   (hopeless). */
static integration
integrate (aj_sim *s, const steady_setup *ss, period_measure *m, unsigned long limit,
           aj_steady *out)
{
  integration it = { .status = AJ_OK, .rate = NAN };
  contraction c = { 0, NAN, NAN, NAN, NAN };
  subharmonics sub = { .settled = { 0 } };
  double t_start = aj_sim_time (s), prev[AJ_DIM], y[AJ_DIM], turns = 0;
  progress g = { 0, 0, 0 };
  unsigned long k;
  aj_sim_state (s, prev);
  sub.y[0][0] = prev[0], sub.y[0][1] = prev[1];
  double lowest = prev[0], highest = prev[0], span = NAN, tol_settled = NAN;
  int measured = 1, settled_unmeasured = 0;
  for (k = 1; k <= limit && !it.converged && !it.subharmonic && !it.hopeless; k++)
    {
      /* A period is measured as it goes when it may be the steady one (the
         one that converges then needs no further period); the others take
         the same steps without the dense output (no Hermite derivatives,
         samples or extrema).  The same steps: a period map integrated
         with other steps has its fixed point elsewhere by the integration
         error, and comparing the two would read that as a transient.
         Convergence is only taken on a measured period. */
      if (measured)
        start_period (m, s, ss->period, prev, out);
      double t_end = t_start + (double) k * ss->period;
      it.status = measured ? aj_sim_run (s, t_end, measure_step, m) : aj__sim_run_capped (s, t_end);
      if (it.status)
        {
          if (it.status == AJ_ELEAVES)
            out->periods += k;          /* the period it left in included */
          return it;
        }
      aj_sim_state (s, y);
      lowest = fmin (lowest, y[0]);
      highest = fmax (highest, y[0]);
      if (measured)
        span = m->max - m->min;
      double left = contraction_add (&c, residual (ss, prev, y, &turns), ss->prior);
      double tol = ss->rel * span + ss->atol, d = c.d, r = c.r;
      int stalled = hopeless (&g, k, limit, d, tol);
      int settled = d <= 1e-3 * tol || left <= tol;
      /* A period that starts where an unmeasured one settled is the steady
         one (same steps, so the same map), unless the motion turned out
         smaller than the peak-to-peak the tolerance was taken from. */
      it.converged = measured && (settled || (settled_unmeasured && tol_settled <= 2 * tol));
      /* (every period, to keep the history; a repeat needs d > 10 tol,
         so never on a period that settled) */
      unsigned repeats = subharmonic_add (&sub, k, ss, y, d, tol);
      if (!it.converged)
        it.subharmonic = repeats;
      it.hopeless = !it.converged && !it.subharmonic && stalled;
      settled_unmeasured = settled && !measured;
      tol_settled = tol;
      /* Measure the next period when it may be the steady one: the first
         two, after a period that settled unmeasured, or when the
         contraction predicts it within ten times the tolerance. */
      measured = k < 2 || settled
                 || (r < 1 && (r * d <= 1e-3 * tol || r * d * fmax (1, r / (1 - r)) <= 10 * tol));
      prev[0] = y[0], prev[1] = y[1];
    }
  out->periods += k - 1;
  out->turns = turns;
  it.rate = c.rate;
  it.travel = highest - lowest;
  return it;
}

/* Plain integration to convergence within MAX_PERIODS, else AJ_ESPIN
   (theta travelled a turn or more) or AJ_ENOCONVERGE. */
static int
converge (aj_sim *s, const steady_setup *ss, period_measure *m, unsigned long max_periods,
          aj_steady *out)
{
  integration it = integrate (s, ss, m, max_periods, out);
  if (it.status || it.converged)
    return it.status;
  if (it.subharmonic)
    {
      out->subharmonic = it.subharmonic;
      AJ_FAIL (AJ_ESUBHARMONIC);
    }
  out->spins = it.travel >= AJ_TWO_PI;
  AJ_FAIL (out->spins ? AJ_ESPIN : AJ_ENOCONVERGE);
}

/* Newton on P(y) - y = 0 from the current state; 1 in *FOUND on success,
   with the simulation reset onto the orbit and the multipliers set. */
static int
shoot (aj_sim *s, const steady_setup *ss, aj_steady *out, int *found)
{
  double t0 = aj_sim_time (s), y[AJ_DIM], yT[AJ_DIM], m[4], lo, hi, turns;
  double best[AJ_DIM], step[AJ_DIM] = { 0, 0 }, err_best = INFINITY, lambda = 1;
  int status;
  *found = 0;
  aj_sim_state (s, y);
  best[0] = y[0], best[1] = y[1];
  for (unsigned it = 0; it < NEWTON_MAX; it++)
    {
      status = aj__sim_period_map (s, t0, ss->period, y, yT, m, &lo, &hi);
      out->periods++;
      /* The first trial is the motion from the current state: leaving the
         range there ends the search.  A later one is Newton's guess, and
         one that leaves the range is no orbit: back off from it. */
      if (status && !(status == AJ_ELEAVES && it > 0))
        return status;
      out->newton = it + 1;
      double err = status ? INFINITY : residual (ss, y, yT, &turns);
      if (!(err < err_best))
        {
          /* Damped step: back off along the last Newton direction. */
          lambda /= 4;
          if (lambda < 1e-3)
            break;
          y[0] = best[0] + lambda * step[0], y[1] = best[1] + lambda * step[1];
          continue;
        }
      err_best = err;
      best[0] = y[0], best[1] = y[1];
      /* (M - I) step = -(P(y) - y), with whole turns taken out of theta. */
      double r0 = yT[0] - y[0] - turns * AJ_TWO_PI, r1 = yT[1] - y[1];
      double a = m[0] - 1, b = m[1], c = m[2], dd = m[3] - 1, det = a * dd - b * c;
      if (!(fabs (det) > 1e-14 * (fabs (a * dd) + fabs (b * c))))
        break;
      step[0] = -(dd * r0 - b * r1) / det;
      step[1] = -(-c * r0 + a * r1) / det;
      lambda = 1;
      y[0] += step[0], y[1] += step[1];
      /* The step, not the residual, measures the distance to the orbit: the
         residual understates it by 1 / (1 - mu) when a multiplier mu is
         near 1.  After a small step Newton's error is its square. */
      if (fmax (fabs (step[0]), fabs (step[1]) / ss->omega_scale) <= ss->rel * (hi - lo) + ss->atol)
        {
          multipliers (m, out);
          out->turns = turns;
          out->shot = 1;
          *found = 1;
          return aj__sim_restart (s, t0, y);
        }
    }
  /* Newton failed: fall back from the best point it saw. */
  return aj__sim_restart (s, t0, best);
}

/* The period map's set-up.  Its tolerance is never tighter than half the
   integrator's rtol (relative to the peak-to-peak, so rtol of the
   amplitude): a period of steps leaves errors of about rtol of the state,
   and a tighter target is never met (it ran to the step cap).  Not rtol of
   the peak-to-peak: the state then settles only to within the accuracy
   asked of p2p (--accuracy sets rtol to half of it), and near resonance
   p2p was off by up to 1.1 times it.  With the linear decay rate known,
   the contraction per period is known in advance. */
static steady_setup
setup (const aj_sim *s, const aj_steady_options *o)
{
  const aj_params *p = aj__sim_params (s);
  steady_setup ss = { 1 / o->freq, AJ_TWO_PI * o->freq, fmax (AJ_TWO_PI * o->freq, o->fastest),
                      /* Without passive stiffness the model is 2 pi periodic in theta,
                         and a periodic state may advance by whole turns each period. */
                      p != NULL && p->eta_p == 0,
                      fmax (o->tol, aj__sim_rtol (s) / 2), o->atol, 1 };
  ss.prior = o->decay > 0 ? exp (-o->decay * ss.period) : 1;
  return ss;
}

/* The run-out's time under SS (aj__steady_settle). */
static double
settle_time (const steady_setup *ss, const aj_steady_options *o)
{
  if (!(o->decay > 0) || o->method == AJ_STEADY_SHOOTING || o->method == AJ_STEADY_HB)
    return 0;
  double settle = log (1 / ss->rel) / o->decay;
  return settle < ss->period ? settle : 0;
}

double
aj__steady_settle (const aj_sim *s, const aj_steady_options *o)
{
  steady_setup ss = setup (s, o);
  return settle_time (&ss, o);
}

/* Let a transient die for SETTLE. */
static int
run_out (aj_sim *s, double settle, aj_steady *out)
{
  int status = aj_sim_run (s, aj_sim_time (s) + settle, NULL, NULL);
  if (status == AJ_ELEAVES)
    out->periods = 1;           /* left within the first period */
  return status;
}

/* Nonzero when O is fit for W. */
static int
options_ok (const aj_steady_ws *w, const aj_steady_options *o)
{
  return isfinite (o->freq) && o->freq > 0 && o->tol > 0 && o->atol >= 0 && o->max_periods > 0
         && o->decay >= 0 && isfinite (o->decay) && o->fastest >= 0 && isfinite (o->fastest)
         && o->nharm >= 1 && o->nharm <= AJ_MAX_HARMONICS && 2 * o->nharm < w->n
         && o->samples == w->n && (unsigned) o->method <= AJ_STEADY_HB;
}

/* The results set before an orbit is looked for. */
static void
clear (aj_steady *out)
{
  out->periods = 0;
  out->newton = 0;
  out->shot = 0;
  out->spins = 0;
  out->turns = 0;
  out->floquet_max = NAN;
  out->unstable = 0;
  out->subharmonic = 0;
  out->floquet[0] = out->floquet[1] = gsl_complex_rect (NAN, NAN);
}

/* Measure one period from the current state, on the orbit. */
static int
measure_one (aj_sim *s, const steady_setup *ss, period_measure *m, aj_steady *out)
{
  double y[AJ_DIM];
  aj_sim_state (s, y);
  start_period (m, s, ss->period, y, out);
  int status = aj_sim_run (s, m->t0 + ss->period, measure_step, m);
  if (status == AJ_ELEAVES)
    out->periods++;
  return status;
}

/* The results from the measured period M: harmonics, extrema, THD. */
static int
report (aj_steady_ws *w, const aj_steady_options *o, const steady_setup *ss,
        const period_measure *m, aj_steady *out)
{
  if (m->next != w->n)
    AJ_FAIL (GSL_ESANITY);
  int status = aj_spectrum_harmonics (w->sp, w->theta, o->nharm, out->h);
  if (status)
    return status;
  /* The samples start at w t0; harmonics are quoted relative to
     sin (n (w t + phase)). */
  double shift = o->phase + ss->w * m->t0;
  for (size_t n = 1; n <= o->nharm; n++)
    {
      aj_harmonic *h = &out->h[n];
      h->phase = aj__wrap (h->phase - (double) n * shift);
      h->cos_coef = h->amp * sin (h->phase);
      h->sin_coef = h->amp * cos (h->phase);
    }
  out->nharm = o->nharm;
  out->max = m->max;
  out->min = m->min;
  out->p2p = m->max - m->min;
  out->ext = m->max - o->reference;
  out->fl = o->reference - m->min;
  out->mean = out->h[0].cos_coef;
  out->bias = out->mean - o->reference;
  out->thd = aj_spectrum_thd (out->h, o->nharm);
  out->spins = out->turns != 0 || out->p2p >= AJ_TWO_PI;
  return AJ_OK;
}

/* aj_steady_state within the joint's range, theta in [RANGE_LO, RANGE_HI]. */
static int
steady_state (aj_sim *s, aj_steady_ws *w, const aj_steady_options *o, aj_steady *out,
              double range_lo, double range_hi)
{
  if (!options_ok (w, o))
    AJ_FAIL (GSL_EINVAL);
  const aj_params *p = aj__sim_params (s);
  if (p != NULL && p->drive == AJ_DRIVE_STEP)   /* a step has no periodic state */
    AJ_FAIL (GSL_EINVAL);
  out->subharmonic = 0;         /* harmonic balance below returns before clear () */
  if (o->method == AJ_STEADY_HB)
    {
      /* Nothing is integrated: the orbit found is checked against the
         range as a whole. */
      int status = aj__steady_hb (s, w->hb, o, out);
      if (status == AJ_OK && !(out->max <= range_hi && out->min >= range_lo))
        AJ_FAIL (AJ_ELEAVES);
      return status;
    }
  /* Automatic, from the linear orbit: harmonic balance first (lib/hb.c's
     trial, which gives up early where it would be slow), its orbit taken
     when stable, near the linear one and inside the range; else the
     search below from the state as it was. */
  if (o->method == AJ_STEADY_AUTO && o->balance
      && aj__steady_hb_auto (s, w->hb, o, out, range_lo, range_hi) == AJ_OK)
    return AJ_OK;
  steady_setup ss = setup (s, o);
  int status, converged = 0, found = 0;
  double y[AJ_DIM], prior = ss.prior;
  period_measure m = { .w = w, .period = 1 / o->freq, .next = 1, .lo = range_lo,
                       .hi = range_hi };
  clear (out);
  aj_sim_state (s, y);
  if (!(y[0] >= m.lo && y[0] <= m.hi))
    AJ_FAIL (AJ_ELEAVES);       /* it starts outside */
  /* With the linear decay rate known, let a transient that dies well
     within a period die first (its phase does not matter: harmonics are
     quoted relative to the drive whatever the start). */
  double settle = settle_time (&ss, o);
  if (settle > 0 && (status = run_out (s, settle, out)))
    return status;

  if (o->method == AJ_STEADY_AUTO)
    {
      /* Two periods show the contraction; shoot when many more would be
         needed to reach the tolerance. */
      integration trial = { .status = AJ_OK, .rate = NAN };
      if ((o->decay == 0 || prior < 0.2) && (trial = integrate (s, &ss, &m, 2, out)).status)
        return trial.status;
      converged = trial.converged;
      if (!converged && !(trial.rate < 0.2))
        if ((status = shoot (s, &ss, out, &found)))
          return status;
    }
  else if (o->method == AJ_STEADY_SHOOTING)
    {
      if ((status = shoot (s, &ss, out, &found)))
        return status;
    }
  if (!converged && !found)
    if ((status = converge (s, &ss, &m, o->max_periods, out)))
      return status;
  if (!found && o->floquet)
    {
      /* The multipliers of the orbit integration converged to. */
      double yT[AJ_DIM], mono[4], lo, hi;
      if ((status = aj__sim_period_map (s, out->t0, ss.period, out->y0, yT, mono, &lo, &hi)))
        return status;
      multipliers (mono, out);
    }
  /* Shooting put the simulation on the orbit: measure one period. */
  if (found && (status = measure_one (s, &ss, &m, out)))
    return status;
  return report (w, o, &ss, &m, out);
}

void
aj__steady_multipliers (const double m[4], aj_steady *out)
{
  multipliers (m, out);
}

int
aj_steady_state (aj_sim *s, aj_steady_ws *w, const aj_steady_options *o, aj_steady *out)
{
  if (!(o->spin_limit > 0))
    AJ_FAIL (GSL_EINVAL);
  /* The range about the model's rest angle (another system's: the
     reference), checked at every step of every integration inside. */
  const aj_params *p = aj__sim_params (s);
  double centre = p != NULL ? p->theta_rest : o->reference;
  double lo = centre - o->spin_limit, hi = centre + o->spin_limit;
  aj__sim_set_range (s, lo, hi);
  int status = steady_state (s, w, o, out, lo, hi);
  aj__sim_set_range (s, -INFINITY, INFINITY);
  return status;
}
