/* t-relax: tau_relax against limits and closed forms: J -> 0 gives
   1/(eta_p + gamma); a small release of an underdamped joint crosses the
   band when the linear solution does; settle >= first; the cap. */
#include <config.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include "asymjoint.h"
#include "tap.h"

static aj_sim *
passive_sim (aj_params *p)
{
  aj_sim_options so;
  aj_params_default (p);
  p->mu_j = 0;
  p->drive = AJ_DRIVE_NONE;
  p->amplitude = 0;
  aj_sim_options_default (&so);
  so.rtol = 1e-12, so.atol = 1e-15;
  return aj_sim_alloc (p, &so);
}

/* x(t) = e^{-s t}(cos wd t + s/wd sin wd t): the first time x = b, by
   bisection on [0, pi/wd], independently of the library. */
static double
first_crossing_under (double J, double c, double k, double b)
{
  double s = c / (2 * J), wd = sqrt (4 * J * k - c * c) / (2 * J), lo = 0, hi = M_PI / wd;
  for (int i = 0; i < 200; i++)
    {
      double t = 0.5 * (lo + hi);
      double x = exp (-s * t) * (cos (wd * t) + s / wd * sin (wd * t));
      if (x > b)
        lo = t;
      else
        hi = t;
    }
  return 0.5 * (lo + hi);
}

int
main (void)
{
  aj_params p;
  aj_relax_options o;
  aj_relax_result r, r2;
  double tau;
  aj_damping d;
  plan (19);
  aj_relax_options_default (&o);

  /* asymjoint(7) section 9. */
  aj_sim *s = passive_sim (&p);
  ok (aj_relax_run (s, &p, &o, &r) == AJ_OK, "default passive release");
  is_double (r.tau_relax, 0.52878, 5e-6, "worked example: tau_relax 0.52878");
  is_double (r.tau_lin, 0.52229, 5e-6, "worked example: tau_lin 0.52229");
  ok (r.damping == AJ_DAMPING_OVER && r.k == 2 && r.c == 1, "overdamped, k = eta_p + gamma, c = 1");

  /* J -> 0: first-order decay with time constant c/k = 1/(eta_p + gamma). */
  p.inertia = 1e-4;
  aj_relax_run (s, &p, &o, &r);
  is_rel (r.tau_relax, 1 / (p.eta_p + p.gamma), 0.01, "J = 1e-4: tau_relax within 1%% of 1/(eta_p + gamma)");
  is_rel (r.tau_lin, 1 / (p.eta_p + p.gamma), 2e-4, "and tau_lin within J c/k of it");
  o.theta_dev = 0.5 * M_PI / 180;
  aj_relax_run (s, &p, &o, &r);
  is_rel (r.tau_relax, 1 / (p.eta_p + p.gamma), 2e-4, "a small release: the nonlinearity goes too");

  /* Underdamped, small release: the crossing of the closed form. */
  p.inertia = 2.3, p.eta_p = 37, p.gamma = 0.4;
  o.theta_dev = 0.01 * M_PI / 180;
  ok (aj_relax_run (s, &p, &o, &r) == AJ_OK && r.damping == AJ_DAMPING_UNDER, "underdamped release");
  double want = first_crossing_under (2.3, 1, 37.4, 1 / M_E);
  is_rel (r.tau_relax, want, 1e-6, "tau_relax = closed-form first crossing to 1e-6");
  is_rel (r.tau_lin, want, 1e-10, "tau_lin = the same");
  o.criterion = AJ_RELAX_SETTLE;
  /* run first: ok ()'s arguments are evaluated in no set order */
  int settled = aj_relax_run (s, &p, &o, &r2) == AJ_OK;
  ok (settled && r2.tau_relax >= r.tau_relax, "settle >= first (%g >= %g)", r2.tau_relax,
      r.tau_relax);
  /* the last extremum above the band is n = ceil (wd / (s pi)) - 1 half periods in */
  double sg = 1 / (2 * 2.3), wd = sqrt (4 * 2.3 * 37.4 - 1) / (2 * 2.3);
  long n = (long) ceil (wd / (sg * M_PI)) - 1;
  ok (r2.tau_relax > n * M_PI / wd && r2.tau_relax < (n + 1) * M_PI / wd,
      "settle falls after the last extremum above the band (n = %ld)", n);
  is_rel (r2.tau_relax, r2.tau_lin, 1e-6, "and matches the linear settle time");

  /* Negative deviation (flexion) relaxes the same way for the symmetric joint. */
  o.criterion = AJ_RELAX_FIRST;
  o.theta_dev = -0.01 * M_PI / 180;
  aj_relax_run (s, &p, &o, &r2);
  is_rel (r2.tau_relax, r.tau_relax, 1e-6, "flexion release, same tau");

  /* Critical damping in the closed form: x = (1 + s t) e^{-s t} = 1/e. */
  ok (aj_relax_linear (1, 2, 1, AJ_RELAX_FIRST, &tau, &d) == AJ_OK && d == AJ_DAMPING_CRITICAL,
      "critical case recognised");
  is_double ((1 + tau) * exp (-tau), 1 / M_E, 1e-12, "critical: (1 + t) e^{-t} = 1/e at tau");
  ok (aj_relax_linear (1, 2, 0, AJ_RELAX_FIRST, &tau, &d) == GSL_EDOM, "k = 0 rejected");

  /* Never relaxed: a cap shorter than the decay. */
  o.theta_dev = 30 * M_PI / 180;
  o.max_time = 0.1;
  p.inertia = 0.1, p.eta_p = 1, p.gamma = 1;
  ok (aj_relax_run (s, &p, &o, &r) == AJ_ENORELAX, "cap below tau: AJ_ENORELAX");
  o.max_time = 1e5;
  o.theta_dev = 0;
  ok (aj_relax_run (s, &p, &o, &r) == GSL_EDOM, "theta_dev 0 rejected");
  aj_sim_free (s);
  return exit_status ();
}
