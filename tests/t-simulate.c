/* t-simulate: the integrator wrapper on linear oscillators with closed-form
   solutions: dense output, free steps, exact values inside a step, the
   steady-state measurement (amplitude, phase, p2p, harmonics), caps. */
#include <config.h>
#include <math.h>
#include <signal.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include "asymjoint.h"
#include "tap.h"

/* The cancel flag, as a signal handler would set it: here after 5 steps. */
static volatile sig_atomic_t cancelled;

static int
cancel_after_5 (aj_sim *s, const aj_sim_segment *seg, void *data)
{
  (void) seg, (void) data;
  aj_sim_stats st;
  aj_sim_stats_get (s, &st);
  if (st.steps == 5)
    cancelled = 15;
  return 0;
}

/* x'' + 2 zeta w0 x' + w0^2 x = F sin (w t + phi) */
typedef struct { double w0, zeta, F, w, phi; } oscillator;

static int
osc_rhs (double t, const double y[], double f[], void *params)
{
  const oscillator *o = params;
  f[0] = y[1];
  f[1] = o->F * sin (o->w * t + o->phi) - 2 * o->zeta * o->w0 * y[1] - o->w0 * o->w0 * y[0];
  return GSL_SUCCESS;
}

static int
osc_jac (double t, const double y[], double *dfdy, double dfdt[], void *params)
{
  (void) y;
  const oscillator *o = params;
  dfdy[0] = 0, dfdy[1] = 1;
  dfdy[2] = -o->w0 * o->w0, dfdy[3] = -2 * o->zeta * o->w0;
  dfdt[0] = 0;
  dfdt[1] = o->F * o->w * cos (o->w * t + o->phi);
  return GSL_SUCCESS;
}

/* The model under an implicit stepper ST on a drive slow for the joint
   (f = 0.01, steps ~ T/50 against the poles' 1/141): its dense output, a
   cubic in theta from the step-end states, against rk8pd's quintic at
   rtol 1e-12, over one period sampled 512 times.  The step cap bounds the
   cubic's error by rtol / 16 of the motion and a step's error is about
   rtol of it, so 4 rtol of the peak-to-peak is the bound. */
static void
implicit_dense_output (aj_stepper st)
{
  enum { N = 512 };
  aj_params p;
  aj_sim_options so;
  static double times[N], yb[2 * N], yr[2 * N];
  aj_params_default (&p);
  p.freq = 0.01;
  double y0[2] = { p.theta_rest, 0 }, lo = INFINITY, hi = -INFINITY, worst = 0;
  for (int i = 0; i < N; i++)
    times[i] = 100 + 100.0 * i / N;   /* the second period */
  aj_sim_options_default (&so);
  so.stepper = st, so.rtol = 1e-8, so.atol = 1e-11;
  aj_sim *s = aj_sim_alloc (&p, &so);
  aj_sim_reset (s, 0, y0);
  int st1 = aj_sim_sample (s, 200, times, N, yb);
  aj_sim_free (s);
  so.stepper = AJ_STEPPER_RK8PD, so.rtol = 1e-12, so.atol = 1e-15;
  s = aj_sim_alloc (&p, &so);
  aj_sim_reset (s, 0, y0);
  int st2 = aj_sim_sample (s, 200, times, N, yr);
  aj_sim_free (s);
  for (int i = 0; i < N; i++)
    {
      lo = fmin (lo, yr[2 * i]), hi = fmax (hi, yr[2 * i]);
      worst = fmax (worst, fabs (yb[2 * i] - yr[2 * i]));
    }
  ok (st1 == 0 && st2 == 0 && worst < 4e-8 * (hi - lo),
      "%s's dense output at f = 0.01 within 4 rtol of the motion of rk8pd's (%.2g rad, %.2g rtol)",
      aj_stepper_names[st], worst, worst / (1e-8 * (hi - lo)));
}

/* rodas4 (lib/rosenbrock.c) on a stiff forced oscillator, poles -10.1 and
   -990 (w0 = 100, zeta = 5), whose steady state is closed form: started on
   it, the state after 10 time units (16 drive periods, 1e4 fast time
   constants) against it.  The angle control holds each step to rtol of
   the state (omega unscaled: rate 1 for a system other than the model),
   and the L-stable, stiffly accurate method damps what earlier steps
   left, so the error stays a small multiple of rtol: 10 rtol of the
   amplitude, at 1e-6 and at 1e-9 (measured 0.011 and 0.0024 rtol). */
static void
rodas4_closed_form (void)
{
  oscillator o = { 100, 5, 2.1, 2 * M_PI * 1.6, 0.3 };
  gsl_odeiv2_system sys = { osc_rhs, osc_jac, 2, &o };
  double re = o.w0 * o.w0 - o.w * o.w, im = 2 * o.zeta * o.w0 * o.w;
  double amp = o.F / hypot (re, im), ph = -atan2 (im, re);
  const double rtols[] = { 1e-6, 1e-9 };
  for (int i = 0; i < 2; i++)
    {
      aj_sim_options so;
      aj_sim_stats cost;
      aj_sim_options_default (&so);
      so.stepper = AJ_STEPPER_RODAS4, so.rtol = rtols[i], so.atol = rtols[i] * amp;
      aj_sim *s = aj_sim_alloc_system (&sys, &so);
      double y0[2] = { amp * sin (o.phi + ph), amp * o.w * cos (o.phi + ph) }, y[2];
      aj_sim_reset (s, 0, y0);
      int st = aj_sim_run (s, 10, NULL, NULL);
      aj_sim_state (s, y);
      aj_sim_stats_get (s, &cost);
      double want = amp * sin (o.w * 10 + o.phi + ph), dwant = amp * o.w * cos (o.w * 10 + o.phi + ph);
      double err = fmax (fabs (y[0] - want), fabs (y[1] - dwant) / o.w0) / amp;
      ok (st == AJ_OK && err < 10 * rtols[i],
          "rodas4, stiff forced oscillator at rtol %g: the closed form to %.2g rtol (%lu steps)",
          rtols[i], err / rtols[i], cost.steps);
      aj_sim_free (s);
    }
}

/* The model from a negative time across the clip's kinks (the steps end
   on them; a run from the linear orbit starts before t = 0): it ends, and
   since the drive has period T, the same run one period later (from t0 +
   T, the same state) reaches the same state at t + T. */
static void
negative_start (void)
{
  aj_params p;
  aj_params_default (&p);
  p.mu_m = 0.1;
  aj_params_set_eta_eff (&p, 1000);   /* unevenly clipped: kinks at four phases */
  p.freq = 1;
  aj_sim_options so;
  aj_sim_options_default (&so);
  so.rtol = 1e-11, so.atol = 1e-14;
  so.max_steps = 100000;        /* a few hundred are needed: a stuck run fails */
  aj_sim *s = aj_sim_alloc (&p, &so);
  double y0[2] = { p.theta_rest + 0.1, 0 }, ya[2], yb[2];
  int s1 = s == NULL || aj_sim_reset (s, -0.7, y0) || aj_sim_run (s, 2.3, NULL, NULL);
  if (!s1)
    aj_sim_state (s, ya);
  int s2 = s == NULL || aj_sim_reset (s, 0.3, y0) || aj_sim_run (s, 3.3, NULL, NULL);
  if (!s2)
    aj_sim_state (s, yb);
  ok (!s1 && !s2 && fabs (ya[0] - yb[0]) < 1e-8 && fabs (ya[1] - yb[1]) < 1e-6,
      "from t = -0.7 across kinks to 2.3, and the same from 0.3 to 3.3 (off by %.2g rad)",
      s1 || s2 ? NAN : fabs (ya[0] - yb[0]));
  aj_sim_free (s);
}

int
main (void)
{
  plan (30);
  aj_sim_options so;
  aj_sim_options_default (&so);
  so.rtol = 1e-12, so.atol = 1e-14;

  /* Free decay: x = e^{-a t} cos (wd t), dense output against it. */
  oscillator free_osc = { 7.3, 0.23, 0, 1, 0 };
  gsl_odeiv2_system sys = { osc_rhs, osc_jac, 2, &free_osc };
  so.hmax = 0.05;
  aj_sim *s = aj_sim_alloc_system (&sys, &so);
  ok (s != NULL, "custom system workspace");
  double a = 0.23 * 7.3, wd = 7.3 * sqrt (1 - 0.23 * 0.23);
  double y0[2] = { 1, -a }, times[1001], y[2002];
  for (int i = 0; i <= 1000; i++)
    times[i] = 3.0 * i / 1000;
  aj_sim_reset (s, 0, y0);
  ok (aj_sim_sample (s, 3.0, times, 1001, y) == AJ_OK, "sampled 1001 points");
  double worst = 0;
  for (int i = 0; i <= 1000; i++)
    {
      double t = times[i];
      double want = exp (-a * t) * cos (wd * t);
      double dwant = exp (-a * t) * (-a * cos (wd * t) - wd * sin (wd * t));
      worst = fmax (worst, fmax (fabs (y[2 * i] - want), fabs (y[2 * i + 1] - dwant) / 7.3));
    }
  /* Quintic Hermite over steps of at most 0.05 (w h <= 0.37): error about
     (w h)^6 / (720 * 64) ~ 6e-8 of the amplitude at worst. */
  ok (worst < 2e-7, "dense output follows the closed form (worst %g)", worst);
  aj_sim_stats st1, st2;
  aj_sim_stats_get (s, &st1);
  aj_sim_reset (s, 0, y0);
  aj_sim_sample (s, 3.0, times, 3, y);
  aj_sim_stats_get (s, &st2);
  ok (st1.steps == st2.steps && st1.steps > 0,
      "the steps do not depend on the output grid (%lu and %lu)", st1.steps, st2.steps);
  ok (st1.rhs_evals > st1.steps, "right-hand sides are counted (%lu)", st1.rhs_evals);

  /* Exact values inside a step. */
  double yend[2];
  aj_sim_state (s, yend);
  is_double (yend[0], exp (-a * 3) * cos (wd * 3), 1e-11, "state at the end is exact");
  aj_sim_free (s);

  /* Forced: the steady state has amplitude F / |w0^2 - w^2 + 2 j zeta w0 w|
     and phase -arg (w0^2 - w^2 + 2 j zeta w0 w), relative to sin (w t + phi). */
  oscillator forced = { 7.3, 0.23, 2.1, 2 * M_PI * 1.3, 0.7 };
  sys.params = &forced;
  so.hmax = 0;
  s = aj_sim_alloc_system (&sys, &so);
  aj_steady_ws *ws = aj_steady_ws_alloc (256);
  aj_steady_options o = { .freq = 1.3, .phase = 0.7, .reference = 0, .tol = 1e-12,
                          .max_periods = 1000, .samples = 256, .nharm = 8,
                          .spin_limit = INFINITY };
  aj_steady out;
  double z0[2] = { 0, 0 };
  aj_sim_reset (s, 0, z0);
  ok (aj_steady_state (s, ws, &o, &out) == AJ_OK, "forced oscillator reaches its steady state");
  double re = 7.3 * 7.3 - forced.w * forced.w, im = 2 * 0.23 * 7.3 * forced.w;
  double amp = 2.1 / hypot (re, im), phase = -atan2 (im, re);
  is_rel (out.h[1].amp, amp, 1e-8, "amplitude to 1e-8");
  is_double (out.h[1].phase, phase, 1e-8, "phase to 1e-8 rad");
  is_rel (out.p2p, 2 * amp, 1e-8, "p2p = 2 amp to 1e-8 (extrema refined)");
  is_double (out.mean, 0, 1e-10, "no DC");
  ok (out.thd < 1e-8, "no harmonics (THD %g)", out.thd);

  /* p2p refinement: with 8 samples per period the largest sample misses the
     peak by ~(pi/8)^2/2 of the amplitude; the refined p2p does not. */
  aj_steady_ws *coarse = aj_steady_ws_alloc (8);
  aj_steady_options oc = o;
  oc.samples = 8, oc.nharm = 3;
  aj_sim_reset (s, 0, z0);
  ok (aj_steady_state (s, coarse, &oc, &out) == AJ_OK, "measured with 8 samples a period");
  double smax = -1e9, smin = 1e9, t0 = out.t0;
  for (int j = 0; j < 8; j++)
    {
      double v = amp * sin (forced.w * (t0 + j / (8 * 1.3)) + 0.7 + phase);
      smax = fmax (smax, v), smin = fmin (smin, v);
    }
  ok (2 * amp - (smax - smin) > 1e-3 * amp, "the samples miss the peak (by %g)", 2 * amp - (smax - smin));
  is_rel (out.p2p, 2 * amp, 1e-9, "but the refined p2p is exact to the tolerance");
  aj_steady_ws_free (coarse);

  /* Non-convergence is an error, not a number. */
  o.max_periods = 2;
  o.method = AJ_STEADY_INTEGRATE;
  aj_sim_reset (s, 0, z0);
  ok (aj_steady_state (s, ws, &o, &out) == AJ_ENOCONVERGE, "2 periods: AJ_ENOCONVERGE");
  aj_sim_free (s);

  /* Caps: steps and simulated time. */
  so.max_steps = 10;
  s = aj_sim_alloc_system (&sys, &so);
  aj_sim_reset (s, 0, z0);
  ok (aj_sim_run (s, 100, NULL, NULL) == GSL_EMAXITER, "step cap: GSL_EMAXITER");
  aj_sim_free (s);
  so.max_steps = 5000000, so.max_time = 5;
  s = aj_sim_alloc_system (&sys, &so);
  aj_sim_reset (s, 0, z0);
  ok (aj_sim_run (s, 100, NULL, NULL) == AJ_ETIMECAP, "time cap: AJ_ETIMECAP");
  aj_sim_free (s);

  /* The cancel flag: read before every step, in every integration. */
  aj_sim_options_default (&so);
  so.cancel = &cancelled;
  s = aj_sim_alloc_system (&sys, &so);
  aj_sim_reset (s, 0, z0);
  aj_sim_stats cost;
  int rc = aj_sim_run (s, 100, cancel_after_5, NULL);
  aj_sim_stats_get (s, &cost);
  ok (rc == AJ_EINTERRUPTED && cost.steps == 5, "cancel: AJ_EINTERRUPTED before step 6 (%lu steps)",
      cost.steps);
  ok (strcmp (aj_strerror (AJ_EINTERRUPTED), "interrupted") == 0, "AJ_EINTERRUPTED: \"interrupted\"");
  o.method = AJ_STEADY_INTEGRATE;
  aj_sim_reset (s, 0, z0);
  ok (aj_steady_state (s, ws, &o, &out) == AJ_EINTERRUPTED, "a steady state is interrupted");
  o.method = AJ_STEADY_SHOOTING;
  aj_sim_reset (s, 0, z0);
  ok (aj_steady_state (s, ws, &o, &out) == AJ_EINTERRUPTED, "so is shooting (the period map)");
  aj_sim_free (s);
  cancelled = 0;

  gsl_odeiv2_system nojac = { osc_rhs, NULL, 2, &forced };
  aj_sim_options_default (&so);
  ok (aj_sim_alloc_system (&nojac, &so) == NULL, "a system without a Jacobian is refused");
  so.rtol = -1;
  const char *bad;
  ok (aj_sim_options_check (&so, &bad) == GSL_EDOM && bad[0] == 'r', "bad rtol named");
  ok (aj_name_lookup (aj_stepper_names, "msbdf") == AJ_STEPPER_MSBDF
      && aj_stepper_is_implicit (AJ_STEPPER_RK4IMP) && !aj_stepper_is_implicit (AJ_STEPPER_RK8PD),
      "stepper names and kinds");
  implicit_dense_output (AJ_STEPPER_BSIMP);
  implicit_dense_output (AJ_STEPPER_RODAS4);
  rodas4_closed_form ();
  negative_start ();
  aj_steady_ws_free (ws);
  aj_sim_free (NULL);
  aj_steady_ws_free (NULL);
  return exit_status ();
}
