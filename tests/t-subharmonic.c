/* t-subharmonic: integration recognises an attractor of several drive
   periods (AJ_ESUBHARMONIC) instead of running to the period cap, and does
   not take a slow period-1 transient, or chaos, for one.  Points of the
   Fig. 4A workload (eta_eff 1000, mu_m and f as below, the search from
   the linear orbit as aj-map's): the period reported is checked by an
   independent integration at rtol 1e-11 from where the search stopped,
   whose period-boundary states must repeat after k periods and not
   before. */
#include <config.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include "asymjoint.h"
#include "tap.h"

#define DEG (180 / M_PI)

static void
fig4a (aj_params *p, double mu_m, double freq)
{
  aj_params_default (p);
  p->mu_m = mu_m;
  p->eta_fl = p->eta_ext = 2 * 1000 / (1 + mu_m);   /* --eta-eff 1000 */
  p->freq = freq;
}

/* The steady-state search at P as the tools run it (aj_point, --accuracy
   ACC deg, METHOD, at most MAX_PERIODS); the state it stopped in, in Y. */
static int
search (const aj_params *p, double acc, aj_steady_method method, unsigned long max_periods,
        aj_steady *st, double *t, double y[AJ_DIM])
{
  aj_sim_options so;
  aj_steady_options o;
  aj_point_result r;
  aj_sim_options_default (&so);
  so.rtol = acc / DEG / 2, so.atol = so.rtol / 1000;
  aj_steady_options_default (&o, p);
  o.method = method, o.max_periods = max_periods, o.floquet = 1;
  aj_point *pt = aj_point_alloc (p, &so, &o);
  int status = pt == NULL ? GSL_ENOMEM : aj_point_set_params (pt, p);
  if (!status)
    status = aj_point_eval (pt, p->freq, NULL, AJ_POINT_STEADY, &r);
  if (pt != NULL)
    {
      *st = r.steady;
      *t = aj_sim_time (aj_point_sim (pt));
      aj_sim_state (aj_point_sim (pt), y);
    }
  aj_point_free (pt);
  return status;
}

/* From (T, Y) at rtol 1e-11: settle 40 k periods from the next period
   boundary, then the largest distance (rad, omega over the drive's rate)
   between boundary states LAG periods apart over 4 k periods. */
static double
recurrence (const aj_params *p, double t, const double y[AJ_DIM], unsigned k, unsigned lag)
{
  aj_sim_options so;
  aj_sim_options_default (&so);
  so.rtol = 1e-11, so.atol = 1e-14;
  aj_sim *s = aj_sim_alloc (p, &so);
  double period = 1 / p->freq, w = 2 * M_PI * p->freq, hist[64][AJ_DIM], worst = 0;
  double t0 = period * ceil (t / period + 1e-9);
  if (s == NULL || aj_sim_reset (s, t, y) || aj_sim_run (s, t0 + 40 * k * period, NULL, NULL))
    worst = NAN;
  for (unsigned n = 0; n <= 4 * k + lag && !isnan (worst); n++)
    {
      if (n > 0 && aj_sim_run (s, t0 + (40 * k + n) * period, NULL, NULL))
        {
          worst = NAN;
          break;
        }
      aj_sim_state (s, hist[n % 64]);
      if (n >= lag)
        {
          const double *a = hist[n % 64], *b = hist[(n - lag) % 64];
          worst = fmax (worst, fmax (fabs (a[0] - b[0]), fabs (a[1] - b[1]) / w));
        }
    }
  aj_sim_free (s);
  return worst;
}

static void
subharmonic (double mu_m, double freq, double acc, unsigned want)
{
  aj_params p;
  aj_steady st;
  double t, y[AJ_DIM];
  fig4a (&p, mu_m, freq);
  int status = search (&p, acc, AJ_STEADY_AUTO, 20000, &st, &t, y);
  ok (status == AJ_ESUBHARMONIC && st.subharmonic == want && st.periods < 2000,
      "mu_m %g, f %g, accuracy %g deg: AJ_ESUBHARMONIC, %u drive periods (%d: %s; %u, after %lu "
      "periods)", mu_m, freq, acc, want, status, aj_strerror (status), st.subharmonic, st.periods);
  double same = recurrence (&p, t, y, want, want);
  ok (same < 1e-6, "rtol 1e-11 from there: states %u periods apart agree (%.2g rad)", want, same);
  for (unsigned lag = 1; lag < want; lag++)
    {
      double apart = recurrence (&p, t, y, want, lag);
      ok (apart > 1e-2, "and %u period(s) apart they do not (%.2g rad)", lag, apart);
    }
}

int
main (void)
{
  gsl_set_error_handler_off ();
  plan (17);
  /* Past the period doublings of Fig. 4A's f = 20.6 row: periods 2 and,
     further along the cascade, 4. */
  subharmonic (0.0367838, 20.5651230835, 1e-3, 2);
  subharmonic (0.0253536, 20.5651230835, 1e-3, 4);
  /* A period-3 orbit (at 1e-3 deg its 3-period map's integration error,
     1.7 times the tolerance, does not contract, and the search runs to
     the cap as a non-converging one: not tested there). */
  subharmonic (0.070548, 9.54095, 1e-5, 3);

  /* Chaos (the period-boundary states over 20000 periods repeat at no lag
     up to 40) is no subharmonic: AJ_ENOCONVERGE, before the cap once two
     windows of an eighth of it in a row have not halved the largest
     residual of the window before. */
  aj_params p;
  aj_steady st;
  double t, y[AJ_DIM];
  fig4a (&p, 0.0367838, 9.54095);
  int status = search (&p, 1e-3, AJ_STEADY_AUTO, 3000, &st, &t, y);
  ok (status == AJ_ENOCONVERGE && st.subharmonic == 0 && st.periods > 375 && st.periods < 3000,
      "chaotic mu_m 0.0367838, f 9.54095, cap 3000: AJ_ENOCONVERGE after %lu periods (%d: %s)",
      st.periods, status, aj_strerror (status));

  /* Slow period-1 transients next to a period doubling (a real multiplier
     of -0.988 and -0.9987, from the measured orbit), where states two
     periods apart are close long before the orbit settles: period 1, as
     before. */
  const double mus[] = { 0.0132194114847, 0.0120450354026 };
  for (int i = 0; i < 2; i++)
    {
      fig4a (&p, mus[i], 10.235310219);
      status = search (&p, 1e-3, AJ_STEADY_INTEGRATE, 20000, &st, &t, y);
      /* the multiplier of largest modulus */
      gsl_complex mu = st.floquet[gsl_complex_abs (st.floquet[0]) < gsl_complex_abs (st.floquet[1])];
      ok (status == AJ_OK && GSL_REAL (mu) < -0.98 && GSL_REAL (mu) > -1 && GSL_IMAG (mu) == 0
          && st.periods > 500,
          "mu_m %.6g, f 10.2353, integrate: period 1 after %lu periods (%d: %s), multiplier %.5g%+.2gi",
          mus[i], st.periods, status, aj_strerror (status), GSL_REAL (mu), GSL_IMAG (mu));
    }
  /* One point reused, as a map's thread does: after a subharmonic point,
     an orbit harmonic balance finds (the default joint at f = 0.1) says 0. */
  {
    aj_sim_options so;
    aj_steady_options o;
    aj_point_result r;
    aj_sim_options_default (&so);
    so.rtol = 1e-3 / DEG / 2, so.atol = so.rtol / 1000;
    fig4a (&p, 0.0367838, 20.5651230835);
    aj_steady_options_default (&o, &p);
    aj_point *pt = aj_point_alloc (&p, &so, &o);
    int s1 = pt == NULL || aj_point_set_params (pt, &p) ? -1
             : aj_point_eval (pt, p.freq, NULL, AJ_POINT_STEADY, &r);
    unsigned k1 = r.steady.subharmonic;
    aj_params_default (&p);
    p.freq = 0.1;
    int s2 = pt == NULL || aj_point_set_params (pt, &p) ? -1
             : aj_point_eval (pt, p.freq, NULL, AJ_POINT_STEADY, &r);
    ok (s1 == AJ_ESUBHARMONIC && k1 == 2 && s2 == AJ_OK && r.steady.periods == 0
        && r.steady.subharmonic == 0,
        "one point reused: subharmonic %u, then a balanced orbit (%lu periods): subharmonic %u",
        k1, r.steady.periods, r.steady.subharmonic);
    aj_point_free (pt);
  }
  ok (strstr (aj_strerror (AJ_ESUBHARMONIC), "subharmonic") != NULL, "AJ_ESUBHARMONIC: \"%s\"",
      aj_strerror (AJ_ESUBHARMONIC));
  return exit_status ();
}
