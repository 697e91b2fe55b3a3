/* t-shooting: Newton on the period map.  On linear oscillators the
   Floquet multipliers are exp (T lambda) of the system's eigenvalues, and an
   orbit of a negatively damped one is found and flagged unstable; on the
   model, shooting and integration agree on p2p across the benchmark's
   workloads, and shooting needs far fewer periods at light damping. */
#include <config.h>
#include <math.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include "asymjoint.h"
#include "tap.h"

typedef struct { double w0, c, F, w; } oscillator;   /* x'' + c x' + w0^2 x = F sin w t */

static int
rhs (double t, const double y[], double f[], void *params)
{
  const oscillator *o = params;
  f[0] = y[1];
  f[1] = o->F * sin (o->w * t) - o->c * y[1] - o->w0 * o->w0 * y[0];
  return GSL_SUCCESS;
}

static int
jac (double t, const double y[], double *dfdy, double dfdt[], void *params)
{
  (void) y;
  const oscillator *o = params;
  dfdy[0] = 0, dfdy[1] = 1, dfdy[2] = -o->w0 * o->w0, dfdy[3] = -o->c;
  dfdt[0] = 0, dfdt[1] = o->F * o->w * cos (o->w * t);
  return GSL_SUCCESS;
}

/* exp (T lambda) for the eigenvalues of [[0, 1], [-w0^2, -c]], the larger
   modulus first. */
static void
expected (const oscillator *o, double T, gsl_complex mu[2])
{
  gsl_complex l1, l2;
  double disc = o->c * o->c - 4 * o->w0 * o->w0;
  if (disc < 0)
    l1 = gsl_complex_rect (-o->c / 2, sqrt (-disc) / 2), l2 = gsl_complex_conjugate (l1);
  else
    l1 = gsl_complex_rect ((-o->c + sqrt (disc)) / 2, 0), l2 = gsl_complex_rect ((-o->c - sqrt (disc)) / 2, 0);
  mu[0] = gsl_complex_exp (gsl_complex_mul_real (l1, T));
  mu[1] = gsl_complex_exp (gsl_complex_mul_real (l2, T));
}

/* The steady state of O from Y0 (NULL: rest) at FREQ: METHOD, at most
   MAX_PERIODS, the period map's tolerance TOL, the integrator's RTOL. */
static int
run_from (oscillator *o, double freq, aj_steady_method method, unsigned long max_periods,
          double tol, double rtol, const double *y0, aj_steady *out)
{
  gsl_odeiv2_system sys = { rhs, jac, 2, o };
  aj_sim_options so;
  aj_sim_options_default (&so);
  so.rtol = rtol, so.atol = 1e-14;
  aj_sim *s = aj_sim_alloc_system (&sys, &so);
  aj_steady_ws *w = aj_steady_ws_alloc (256);
  aj_steady_options opt = { .freq = freq, .phase = 0, .reference = 0, .tol = tol,
                            .max_periods = max_periods, .samples = 256, .nharm = 4,
                            .method = method, .floquet = 1, .spin_limit = INFINITY };
  double rest[2] = { 0, 0 };
  aj_sim_reset (s, 0, y0 ? y0 : rest);
  int status = aj_steady_state (s, w, &opt, out);
  aj_sim_free (s);
  aj_steady_ws_free (w);
  return status;
}

static int
run_with (oscillator *o, double freq, aj_steady_method method, unsigned long max_periods,
          double tol, double rtol, aj_steady *out)
{
  return run_from (o, freq, method, max_periods, tol, rtol, NULL, out);
}

static int
run (oscillator *o, double freq, aj_steady_method method, aj_steady *out)
{
  return run_with (o, freq, method, 1000, 1e-12, 1e-12, out);
}

/* An overdamped oscillator (c = 1, period 1) whose slow mode contracts by
   RHO a period: lambda1 = ln rho, w0^2 = -(lambda1^2 + lambda1). */
static oscillator
slow_mode (double rho)
{
  double l1 = log (rho);
  return (oscillator) { sqrt (-(l1 * l1 + l1)), 1, 1, 2 * M_PI };
}

/* The periods integration from rest needs on it to meet TOL (relative to
   p2p), in closed form.  x = Im (X e^{i w t}) + B1 e^{l1 t} + B2 e^{l2 t}
   with x(0) = x'(0) = 0; once the fast mode has died the residual of
   period k is B1 rho^(k-1) (1 - rho), and what is left of the transient,
   that times rho / (1 - rho), is B1 rho^k: under tol = TOL p2p (p2p = 2 |X|)
   from k = ln (B1 / tol) / -ln rho. */
static double
periods_needed (const oscillator *o, double rho, double tol)
{
  double c = o->c, k = o->w0 * o->w0, w = o->w;
  gsl_complex X = gsl_complex_div (gsl_complex_rect (o->F, 0), gsl_complex_rect (k - w * w, c * w));
  double x0 = GSL_IMAG (X), v0 = w * GSL_REAL (X);
  double l1 = log (rho), l2 = -c - l1;      /* l1 + l2 = -c */
  double b1 = fabs ((-v0 + l2 * x0) / (l1 - l2));
  return log (b1 / (tol * 2 * gsl_complex_abs (X))) / -l1;
}

int
main (void)
{
  plan (19);
  aj_steady out;
  gsl_complex mu[2];

  /* Underdamped: complex pair, |mu| = exp (-c T / 2). */
  oscillator o = { 7.3, 0.9, 2.1, 2 * M_PI * 1.3 };
  ok (run (&o, 1.3, AJ_STEADY_SHOOTING, &out) == AJ_OK && out.shot, "shooting finds the forced orbit");
  expected (&o, 1 / 1.3, mu);
  double e = fmin (gsl_complex_abs (gsl_complex_sub (out.floquet[0], mu[0])),
                   gsl_complex_abs (gsl_complex_sub (out.floquet[0], mu[1])));
  ok (e < 1e-9, "a Floquet multiplier is exp (T lambda) (off by %g)", e);
  is_rel (out.floquet_max, exp (-0.9 / 2 / 1.3), 1e-9, "|mu| = exp (-c T / 2)");
  double re = 7.3 * 7.3 - o.w * o.w, im = 0.9 * o.w;
  is_rel (out.p2p, 2 * 2.1 / hypot (re, im), 1e-9, "and its p2p is the closed form");
  ok (!out.unstable && out.newton <= 3, "stable, found in %u Newton steps (linear: one)", out.newton);

  /* Overdamped: two real multipliers. */
  oscillator od = { 2, 9, 1, 2 * M_PI * 0.7 };
  run (&od, 0.7, AJ_STEADY_SHOOTING, &out);
  expected (&od, 1 / 0.7, mu);
  is_rel (GSL_REAL (out.floquet[0]), GSL_REAL (mu[0]), 1e-8, "overdamped: the larger real multiplier");
  is_rel (GSL_REAL (out.floquet[1]), GSL_REAL (mu[1]), 1e-6, "and the smaller");

  /* Floquet from the integration path too. */
  ok (run (&o, 1.3, AJ_STEADY_INTEGRATE, &out) == AJ_OK && !out.shot
      && fabs (out.floquet_max - exp (-0.9 / 2 / 1.3)) < 1e-9, "integration reports the same multipliers");

  /* Negative damping: the forced orbit exists but repels. */
  oscillator un = { 7.3, -0.4, 2.1, 2 * M_PI * 1.3 };
  ok (run (&un, 1.3, AJ_STEADY_SHOOTING, &out) == AJ_OK && out.shot, "shooting finds the repelling orbit");
  ok (out.unstable && fabs (out.floquet_max - exp (0.4 / 2 / 1.3)) < 1e-8,
      "and flags it unstable (|mu| %g = exp (-c T / 2))", out.floquet_max);

  /* Integration stops early where the residual's progress shows it cannot
     settle within the cap (chaos), and only there.  A slow mode of rho =
     0.95 halves the residual every 13.5 periods, under the eighth (50) of
     a cap of 400: it runs to convergence, at the closed form's period.
     (tol 1e-6 keeps the residual it must reach, 2.6e-9 rad, far above the
     integration's noise, about 1e-11 rad a period at rtol 1e-12, so that
     the contraction r it measures, and the d r / (1 - r) left, hold.) */
  oscillator sm = slow_mode (0.95);
  double need = periods_needed (&sm, 0.95, 1e-6);
  int status = run_with (&sm, 1, AJ_STEADY_INTEGRATE, 400, 1e-6, 1e-12, &out);
  ok (status == AJ_OK && fabs ((double) out.periods - need) <= 2,
      "slow mode rho 0.95, cap 400: settles after %lu periods (closed form %.1f; %d: %s)",
      out.periods, need, status, aj_strerror (status));
  /* rho = 0.9998 halves it every 3466 periods, over the cap's eighth (2500
     of 20000), and needs far more than the cap: it stops at the end of the
     second window in a row whose largest residual is over half the one
     before's (the first window holds the fast mode's decay): period 10000. */
  sm = slow_mode (0.9998);
  need = periods_needed (&sm, 0.9998, 1e-9);
  status = run_with (&sm, 1, AJ_STEADY_INTEGRATE, 20000, 1e-9, 1e-10, &out);
  ok (status == AJ_ENOCONVERGE && out.periods == 10000 && need > 20000,
      "rho 0.9998, cap 20000: AJ_ENOCONVERGE after %lu periods (%d), where %.0f are needed",
      out.periods, status, need);
  /* A start off the orbit in theta alone moves little in its first period,
     and a slowly turning complex pair makes the residual rise and fall: the
     rule, by the windows' largest residuals, stops neither.  Underdamped,
     the transient turning once in 200 periods and halving every 10, from
     0.01 rad off the orbit (a review's case, which the rule by single
     residuals stopped after 51 periods): a cap of 400 settles after as
     many periods as a cap of 399, under the rule's reach. */
  {
    double wd = 2 * M_PI / 200, c = 2 * log (2) / 10;
    oscillator ud = { sqrt (wd * wd + c * c / 4), c, 1, 2 * M_PI };
    double k = ud.w0 * ud.w0 - ud.w * ud.w, cw = c * ud.w, den = k * k + cw * cw;
    ud.F = sqrt (den);          /* the orbit's amplitude |X| = 1 */
    double y0[2] = { -ud.F * cw / den + 0.01, ud.w * ud.F * k / den };   /* X's state, theta + 0.01 */
    aj_steady a, b;
    int sa = run_from (&ud, 1, AJ_STEADY_INTEGRATE, 400, 1e-8, 1e-12, y0, &a);
    int sb = run_from (&ud, 1, AJ_STEADY_INTEGRATE, 399, 1e-8, 1e-12, y0, &b);
    ok (sa == AJ_OK && sb == AJ_OK && a.periods == b.periods && a.p2p == b.p2p,
        "turning transient from a theta offset: cap 400 as cap 399 (%lu, %lu periods; %d, %d)",
        a.periods, b.periods, sa, sb);
  }
  /* ... and with a cap of 399, under the rule's 400, it runs to the cap. */
  status = run_with (&sm, 1, AJ_STEADY_INTEGRATE, 399, 1e-9, 1e-10, &out);
  ok (status == AJ_ENOCONVERGE && out.periods == 399, "cap 399: the cap (%lu periods)", out.periods);

  /* The model: shooting and integration agree, across the workloads. */
  const double pts[][4] = {   /* eta_a, eta_p, freq, mu_m (eta_eff 1000 when mu_m != 1) */
    { 1000, 1, 1, 1 }, { 10, 100, 1, 1 }, { 3000, 0.01, 1, 1 }, { 1000, 1, 40, 1 },
    { 1000, 300, 0.03, 1 }, { 1000, 1, 100, 1 }, { 1000, 1, 3, 10 }, { 1000, 1, 0.1, 0.1 } };
  double worst = 0;
  unsigned long periods_int = 0, periods_shoot = 0;
  int failures = 0;
  for (size_t i = 0; i < sizeof pts / sizeof *pts; i++)
    {
      aj_params p;
      aj_params_default (&p);
      p.eta_fl = p.eta_ext = pts[i][0], p.eta_p = pts[i][1], p.freq = pts[i][2], p.mu_m = pts[i][3];
      if (p.mu_m != 1)
        aj_params_set_eta_eff (&p, 1000);
      aj_sim_options so;
      aj_sim_options_default (&so);
      so.rtol = 1e-10;
      aj_steady_options opt;
      aj_steady_options_default (&opt, &p);
      aj_steady_ws *w = aj_steady_ws_alloc (256);
      aj_sim *s = aj_sim_alloc (&p, &so);
      double y0[2] = { p.theta_rest, 0 }, p2p[2];
      for (int m = 0; m < 2; m++)
        {
          aj_steady st;
          opt.method = m ? AJ_STEADY_SHOOTING : AJ_STEADY_INTEGRATE;
          aj_sim_reset (s, 0, y0);
          failures += aj_steady_state (s, w, &opt, &st) != AJ_OK || st.unstable;
          p2p[m] = st.p2p;
          *(m ? &periods_shoot : &periods_int) += st.periods;
        }
      worst = fmax (worst, fabs (p2p[1] - p2p[0]) * 180 / M_PI);
      aj_sim_free (s);
      aj_steady_ws_free (w);
    }
  ok (failures == 0, "8 model points from the workloads: both methods converge, stable");
  ok (worst < 1e-6, "shooting and integration agree on p2p (worst %g deg)", worst);
  ok (periods_shoot * 5 < periods_int, "shooting: %lu periods against %lu", periods_shoot, periods_int);

  /* An unstable orbit of the model: the gated joint at parametric resonance. */
  aj_params p;
  aj_params_default (&p);
  p.gating = AJ_GATING_ACTIVATION, p.freq = 14, p.amplitude = 1;
  aj_sim_options so;
  aj_sim_options_default (&so);
  aj_steady_options opt;
  aj_steady_options_default (&opt, &p);
  opt.method = AJ_STEADY_SHOOTING;
  aj_sim *s = aj_sim_alloc (&p, &so);
  aj_steady_ws *w = aj_steady_ws_alloc (256);
  double y0[2] = { p.theta_rest, 0 };
  aj_sim_reset (s, 0, y0);
  aj_steady st;
  status = aj_steady_state (s, w, &opt, &st);
  ok (status == AJ_OK && st.shot, "gated joint at f = 14: shooting finds an orbit");
  ok (st.unstable && st.floquet_max > 1, "which is unstable (|mu| = %g): flagged, not the attractor",
      st.floquet_max);
  aj_sim_free (s);
  aj_steady_ws_free (w);
  return exit_status ();
}
