/* t-dimless: a physical joint's dimensionless groups (asymjoint(7) section 8):
   a hand-computed example, the paper's definitions term by term, the SI
   equation of motion against the dimensionless one (the independent
   check of every group), a round trip from groups to a joint and back,
   the uniform rod's inertia, and validation. */
#include <config.h>
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "asymjoint.h"
#include "tap.h"

static aj_joint
example (void)
{
  aj_joint j;
  aj_joint_default (&j);
  j.mass = 2, j.length = 0.5, j.gravity = 10, j.kappa_p = 4, j.beta_p = 0.5;
  j.kappa_max[AJ_FL] = 100, j.kappa_max[AJ_EXT] = 200;
  j.beta_max[AJ_FL] = 0.5, j.beta_max[AJ_EXT] = 0.25;
  j.f_max[AJ_FL] = 100, j.f_max[AJ_EXT] = 300;
  j.l0[AJ_FL] = 0.1, j.l0[AJ_EXT] = 0.2, j.l_min[AJ_FL] = 0.05, j.l_min[AJ_EXT] = 0.1;
  j.tau = 2, j.moment = NAN;
  return j;
}

/* The SI torque of paper Eqs. 1-2 with the default conventions (excursion
   geometry about theta_rest = pi/2, no gating, hanging load), written out
   from the physical quantities alone. */
static double
si_muscles (const aj_joint *j, double theta, double omega, const double u[2])
{
  double sum = 0;
  for (int i = 0; i < 2; i++)
    {
      double sign = i == AJ_FL ? 1 : -1;                 /* flexor, extensor */
      double L = j->l0[i] * (1 - sign * cos (theta));    /* L0 (1 -/+ cos theta) */
      double Ldot = sign * j->l0[i] * sin (theta) * omega;
      double r = sign * j->l0[i] * sin (theta);          /* dL/dtheta */
      double Lt = j->l0[i] - u[i] * (j->l0[i] - j->l_min[i]);
      double F = j->f_max[i] * (j->kappa_max[i] * (Lt - L) - j->beta_max[i] * Ldot);
      sum += F * r;
    }
  return sum;
}

static double
si_torque (const aj_joint *j, double theta, double omega, const double u[2])
{
  return si_muscles (j, theta, omega, u) - j->kappa_p * (theta - M_PI / 2) - j->beta_p * omega
         - j->mass * j->gravity * j->length / 2 * sin (theta - M_PI / 2);
}

int
main (void)
{
  plan (24);
  aj_joint j = example ();
  aj_params p;
  aj_params_default (&p);
  ok (aj_joint_dimless (&j, AJ_MU_J_SUM, &p) == AJ_OK, "the example converts");
  /* By hand:
     eta_fl  = kappa_max tau / beta_max = 100 * 2 / 0.5           = 400
     eta_ext =                          = 200 * 2 / 0.25          = 1600
     c_fl    = beta_max F_max L0^2 / beta_p = 0.5 * 100 * 0.01 / 0.5  = 1
     c_ext   =                              = 0.25 * 300 * 0.04 / 0.5 = 6
     mu_j    = c_fl + c_ext = 7 (sum), 1 (flexor);  mu_m = c_ext / c_fl = 6
     eta_p   = kappa_p tau / beta_p = 4 * 2 / 0.5                 = 16
     gamma   = m g l tau / (2 beta_p) = 2 * 10 * 0.5 * 2 / 1      = 20
     I       = m l^2 / 3 = 2 * 0.25 / 3                           = 1/6
     inertia = I / (beta_p tau) = (1/6) / 1                       = 1/6
     lmin    = L_min / L0 = 0.05 / 0.1 = 0.1 / 0.2                = 0.5 */
  is_rel (p.eta_fl, 400, 1e-15, "eta_fl = 400");
  is_rel (p.eta_ext, 1600, 1e-15, "eta_ext = 1600");
  is_rel (p.mu_j, 7, 1e-15, "mu_j = 7 (sum)");
  is_rel (p.mu_m, 6, 1e-15, "mu_m = 6");
  is_rel (p.eta_p, 16, 1e-15, "eta_p = 16");
  is_rel (p.gamma, 20, 1e-15, "gamma = 20");
  is_rel (p.inertia, 1.0 / 6, 1e-15, "inertia = 1/6 (uniform rod about its end)");
  ok (p.lmin_fl == 0.5 && p.lmin_ext == 0.5, "lmin = 0.5, 0.5");
  ok (p.freq == 1 && p.amplitude == 1 && p.theta_rest == M_PI / 2, "the other fields untouched");
  aj_joint_dimless (&j, AJ_MU_J_FLEXOR, &p);
  is_rel (p.mu_j, 1, 1e-15, "mu_j = 1 (flexor basis)");
  j.moment = 0.25;
  aj_joint_dimless (&j, AJ_MU_J_SUM, &p);
  is_rel (p.inertia, 0.25, 1e-15, "a measured moment of inertia is used (0.25 / (0.5 * 2))");

  /* The paper's definitions (section 2.4), term by term, on an uneven joint. */
  aj_joint_default (&j);
  j.kappa_max[AJ_EXT] = 450, j.beta_max[AJ_EXT] = 0.9, j.f_max[AJ_FL] = 2500,
  j.l0[AJ_EXT] = 0.04, j.l_min[AJ_EXT] = 0.03, j.tau = 0.7, j.moment = 0.31;
  aj_joint_dimless (&j, AJ_MU_J_SUM, &p);
  double eta_a[2], sum = 0;
  for (int i = 0; i < 2; i++)
    {
      eta_a[i] = j.kappa_max[i] / j.beta_max[i] * j.tau;
      sum += j.beta_max[i] * j.f_max[i] * pow (j.l0[i], 2);
    }
  int terms = fabs (p.eta_fl - eta_a[AJ_FL]) <= 1e-13 * eta_a[AJ_FL]
    && fabs (p.eta_ext - eta_a[AJ_EXT]) <= 1e-13 * eta_a[AJ_EXT]
    && fabs (p.mu_j - sum / j.beta_p) <= 1e-13 * p.mu_j
    && fabs (p.mu_m - j.beta_max[AJ_EXT] * pow (j.l0[AJ_EXT], 2) * j.f_max[AJ_EXT]
             / (j.beta_max[AJ_FL] * pow (j.l0[AJ_FL], 2) * j.f_max[AJ_FL])) <= 1e-13 * p.mu_m
    && fabs (p.eta_p - j.kappa_p / j.beta_p * j.tau) <= 1e-13 * p.eta_p
    && fabs (p.gamma - j.mass * j.gravity * j.length / (2 * j.beta_p) * j.tau) <= 1e-13 * p.gamma
    && fabs (p.inertia - j.moment / (j.beta_p * j.tau)) <= 1e-13 * p.inertia
    && p.lmin_ext == j.l_min[AJ_EXT] / j.l0[AJ_EXT];
  ok (terms, "eta_a, mu_j (sum), mu_m, eta_p, gamma, J-hat, L_min/L0 as printed");

  /* The SI equation of motion: with mu_j from the flexor alone the model's
     torque times beta_p / tau is the SI torque, with omega-hat = omega tau;
     with the sum it is (1 + mu_m) times too large in the muscles' part. */
  aj_params pf = p, ps = p;
  aj_joint_dimless (&j, AJ_MU_J_FLEXOR, &pf);
  aj_joint_dimless (&j, AJ_MU_J_SUM, &ps);
  double worst = 0, worst_sum = 0;
  for (int k = 0; k < 40; k++)
    {
      double theta = 0.3 + 2.5 * k / 39, omega = 3 * sin (7.0 * k), u[2] = { (k % 5) / 4.0, (k % 3) / 2.0 };
      aj_torque t;
      aj_model_torque (&pf, theta, omega * j.tau, u, &t);
      double want = si_torque (&j, theta, omega, u);
      worst = fmax (worst, fabs (t.torque * j.beta_p / j.tau - want) / (1 + fabs (want)));
      /* the muscles' part alone (the torque less that with mu_j = 0), from
         the sum basis, over (1 + mu_m) */
      aj_torque ts, tp;
      aj_params pp = ps;
      pp.mu_j = 0;
      aj_model_torque (&ps, theta, omega * j.tau, u, &ts);
      aj_model_torque (&pp, theta, omega * j.tau, u, &tp);
      double muscles_si = si_muscles (&j, theta, omega, u);
      double muscles = (ts.torque - tp.torque) * j.beta_p / j.tau / (1 + ps.mu_m);
      worst_sum = fmax (worst_sum, fabs (muscles - muscles_si) / (1 + fabs (muscles_si)));
    }
  ok (worst < 1e-12, "flexor basis: beta_p/tau * T-hat = the SI torque (worst %.2g)", worst);
  ok (worst_sum < 1e-12, "sum basis: the muscles' torque is (1 + mu_m) times the SI one (worst %.2g)",
      worst_sum);
  /* and the acceleration: theta'' / tau^2 = T_SI / I */
  aj_torque t;
  double u0[2] = { 0.3, 0.8 };
  aj_model_torque (&pf, 1.2, 0.4 * j.tau, u0, &t);
  is_rel (t.torque / pf.inertia / (j.tau * j.tau), si_torque (&j, 1.2, 0.4, u0) / j.moment, 1e-12,
          "theta''/tau^2 = T_SI / I");

  /* Round trip: a dimensionless set, a joint built for it, and back. */
  aj_params want;
  aj_params_default (&want);
  want.eta_fl = 730, want.eta_ext = 2.5, want.eta_p = 0.03, want.mu_j = 4.2, want.mu_m = 0.37;
  want.gamma = 12, want.inertia = 0.002, want.lmin_fl = 0.2, want.lmin_ext = 0.65;
  aj_joint b;
  aj_joint_default (&b);
  b.tau = 0.25, b.beta_p = 0.8, b.mass = 1.5, b.length = 0.3, b.moment = NAN;
  b.gravity = want.gamma * 2 * b.beta_p / (b.mass * b.length * b.tau);
  b.moment = want.inertia * b.beta_p * b.tau;
  b.kappa_p = want.eta_p * b.beta_p / b.tau;
  double c_fl = want.mu_j / (1 + want.mu_m), c[2] = { c_fl, c_fl * want.mu_m };
  double lm[2] = { want.lmin_fl, want.lmin_ext }, eta[2] = { want.eta_fl, want.eta_ext };
  for (int i = 0; i < 2; i++)
    {
      b.l0[i] = 0.03 + 0.02 * i, b.beta_max[i] = 0.5 + i;
      b.f_max[i] = c[i] * b.beta_p / (b.beta_max[i] * b.l0[i] * b.l0[i]);
      b.kappa_max[i] = eta[i] * b.beta_max[i] / b.tau;
      b.l_min[i] = lm[i] * b.l0[i];
    }
  aj_params got = want;
  ok (aj_joint_dimless (&b, AJ_MU_J_SUM, &got) == AJ_OK, "round trip: the built joint converts");
  double err = 0;
  const char *names[] = { "eta_fl", "eta_ext", "eta_p", "mu_j", "mu_m", "gamma", "inertia",
                          "lmin_fl", "lmin_ext" };
  for (size_t i = 0; i < 9; i++)
    {
      double g, w;
      aj_params_get (&got, names[i], &g);
      aj_params_get (&want, names[i], &w);
      err = fmax (err, fabs (g - w) / w);
    }
  ok (err < 1e-14, "round trip: every group back to 1e-14 (worst %.2g)", err);

  /* Validation: each field's range, L_min below L0, names. */
  int all = 1;
  for (size_t i = 0; i < aj_joint_nfields (); i++)
    {
      const char *name, *unit, *meaning;
      aj_joint_field (i, &name, &unit, &meaning);
      aj_joint k;
      aj_joint_default (&k);
      all &= aj_joint_set (&k, name, -1) == GSL_EDOM && aj_joint_set (&k, name, NAN) == GSL_EDOM
             && aj_joint_set (&k, name, INFINITY) == GSL_EDOM && *unit && *meaning;
    }
  ok (all, "every field refuses -1, NaN and inf");
  aj_joint_default (&j);
  ok (aj_joint_set (&j, "mass", 0) == GSL_EDOM && aj_joint_set (&j, "beta_p", 0) == GSL_EDOM
      && aj_joint_set (&j, "gravity", 0) == AJ_OK && aj_joint_set (&j, "kappa_p", 0) == AJ_OK,
      "zero: refused where it must be positive, kept where >= 0");
  ok (aj_joint_set (&j, "weight", 1) == GSL_EINVAL, "an unknown name: EINVAL");
  const char *bad = NULL;
  aj_joint_default (&j);
  j.l_min[AJ_EXT] = j.l0[AJ_EXT];
  ok (aj_joint_check (&j, &bad) == GSL_EDOM && bad && strcmp (bad, "l_min_ext") == 0,
      "L_min = L0: EDOM, named l_min_ext");
  ok (aj_joint_dimless (&j, AJ_MU_J_SUM, &p) == GSL_EDOM, "and the conversion refuses it");
  aj_joint_default (&j);
  j.beta_p = -2;
  ok (aj_joint_check (&j, &bad) == GSL_EDOM && strcmp (bad, "beta_p") == 0,
      "a field poked out of range is caught by name");
  return exit_status ();
}
