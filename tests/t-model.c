/* t-model: the torque of asymjoint(7) section 2 against a literal second
   implementation, and every analytic derivative against central finite
   differences, for every variant (geometry x gating x gravity), asymmetric
   mu_m and non-zero operating points. */
#include <config.h>
#include <math.h>
#include <stdio.h>
#include "asymjoint.h"
#include "tap.h"

static double
sigma (double y)
{
  return y < 0 ? 0 : y > 1 ? 1 : y;
}

/* asymjoint(7) section 2 written out term by term, independently of lib/. */
static double
reference_torque (const aj_params *p, double theta, double omega, double ufl, double uext)
{
  double th = theta - p->theta_rest + M_PI / 2;
  double Lfl, Lext;
  if (p->geometry == AJ_GEOMETRY_EXCURSION)
    Lfl = 1 - cos (th), Lext = 1 + cos (th);
  else
    Lfl = -cos (th), Lext = cos (th);
  double dLfl = sin (th) * omega, dLext = -sin (th) * omega;
  double rfl = sin (th), rext = -sin (th);
  double Ltfl = 1 - ufl * (1 - p->lmin_fl), Ltext = 1 - uext * (1 - p->lmin_ext);
  double Ffl = p->eta_fl * (Ltfl - Lfl) - dLfl;
  double Fext = p->eta_ext * (Ltext - Lext) - dLext;
  if (p->gating == AJ_GATING_ACTIVATION)
    Ffl *= ufl, Fext *= uext;
  double G = p->gravity == AJ_GRAVITY_HANGING ? p->gamma * sin (theta - p->theta_rest)
                                              : p->gamma * sin (theta);
  return p->mu_j * (Ffl * rfl + p->mu_m * Fext * rext)
         - p->eta_p * (theta - p->theta_rest) - omega - G;
}

static double
torque (const aj_params *p, double theta, double omega, double ufl, double uext)
{
  double u[2] = { ufl, uext };
  aj_torque tq;
  aj_model_torque (p, theta, omega, u, &tq);
  return tq.torque;
}

/* |analytic - fd| <= 1e-6 max(|fd|, 1): central differences with h = 1e-5
   have truncation error ~h^2 |T'''| ~ 1e-7 and rounding ~eps |T| / h ~ 1e-8
   for |T| ~ 1e3, so 1e-6 relative is a real test. */
static int
close_to (double analytic, double fd)
{
  return fabs (analytic - fd) <= 1e-6 * fmax (fabs (fd), 1);
}

int
main (void)
{
  const double thetas[] = { 1.9, 0.7 }, omegas[] = { 0.37, -2.3 };
  const double ops[][2] = { { 0, 0 }, { 0.31, 0.64 } };
  const double mus[] = { 1, 3.7 };
  int ntests = 2 * 2 * 2 * 2 * 2 * 5 + 4;
  plan (ntests);

  for (int geo = 0; geo < 2; geo++)
    for (int gat = 0; gat < 2; gat++)
      for (int grav = 0; grav < 2; grav++)
        for (int m = 0; m < 2; m++)
          for (int o = 0; o < 2; o++)
            {
              aj_params p;
              aj_params_default (&p);
              p.geometry = geo, p.gating = gat, p.gravity = grav;
              p.mu_m = mus[m];
              p.eta_fl = 713.2, p.eta_ext = 391.7, p.eta_p = 3.9, p.gamma = 0.37;
              p.mu_j = 1.3, p.lmin_fl = 0.41, p.lmin_ext = 0.63, p.theta_rest = 1.43;
              double th = thetas[o], om = omegas[o];
              double u[2] = { sigma (ops[o][0] + 0.2), sigma (ops[o][1] + 0.15) };
              aj_torque tq;
              aj_model_torque (&p, th, om, u, &tq);
              char name[160];
              snprintf (name, sizeof name, "geometry %s gating %s gravity %s mu_m %g op %g,%g",
                        aj_geometry_names[geo], aj_gating_names[gat],
                        aj_gravity_names[grav], p.mu_m, ops[o][0], ops[o][1]);

              double want = reference_torque (&p, th, om, u[0], u[1]);
              is_double (tq.torque, want, 1e-11 * fmax (1, fabs (want)), "T: %s", name);

              double h = 1e-5;
              double fd_th = (torque (&p, th + h, om, u[0], u[1])
                              - torque (&p, th - h, om, u[0], u[1])) / (2 * h);
              double fd_om = (torque (&p, th, om + h, u[0], u[1])
                              - torque (&p, th, om - h, u[0], u[1])) / (2 * h);
              double fd_fl = (torque (&p, th, om, u[0] + h, u[1])
                              - torque (&p, th, om, u[0] - h, u[1])) / (2 * h);
              double fd_ext = (torque (&p, th, om, u[0], u[1] + h)
                               - torque (&p, th, om, u[0], u[1] - h)) / (2 * h);
              ok (close_to (tq.d_theta, fd_th), "dT/dtheta: %s", name);
              ok (close_to (tq.d_omega, fd_om), "dT/domega: %s", name);
              ok (close_to (tq.d_u[AJ_FL], fd_fl), "dT/du_fl: %s", name);
              ok (close_to (tq.d_u[AJ_EXT], fd_ext), "dT/du_ext: %s", name);
            }

  /* The ODE right-hand side and its Jacobian, including d/dt of the drive,
     at a time where no activation is clipped (A_fl = -a s with s < 0). */
  aj_params p;
  aj_params_default (&p);
  p.mu_m = 2.9, p.amplitude = 0.7, p.freq = 1.3, p.phase = 0.4;
  p.op_fl = 0.1, p.op_ext = 0.2;
  double t = 0.715, y[2] = { 1.7, 0.9 }, f[2], dfdy[4], dfdt[2];
  aj_model_rhs (t, y, f, &p);
  aj_model_jacobian (t, y, dfdy, dfdt, &p);
  double h = 1e-6, yp[2] = { y[0] + h, y[1] }, ym[2] = { y[0] - h, y[1] }, fp[2], fm[2];
  aj_model_rhs (t, yp, fp, &p);
  aj_model_rhs (t, ym, fm, &p);
  ok (close_to (dfdy[2], (fp[1] - fm[1]) / (2 * h)) && dfdy[0] == 0 && dfdy[1] == 1,
      "Jacobian row d/dtheta");
  double yq[2] = { y[0], y[1] + h }, yr[2] = { y[0], y[1] - h };
  aj_model_rhs (t, yq, fp, &p);
  aj_model_rhs (t, yr, fm, &p);
  ok (close_to (dfdy[3], (fp[1] - fm[1]) / (2 * h)), "Jacobian row d/domega");
  aj_model_rhs (t + h, y, fp, &p);
  aj_model_rhs (t - h, y, fm, &p);
  double A[2];
  aj_drive_activation (&p, t, A);
  ok (A[0] > 0 && A[0] < 1 && A[1] > 0 && A[1] < 1
      && close_to (dfdt[1], (fp[1] - fm[1]) / (2 * h)) && dfdt[0] == 0,
      "dfdt: the drive's rate through the unclipped activations");
  ok (f[0] == y[1] && fabs (f[1] * p.inertia - reference_torque (&p, y[0], y[1], sigma (A[0]),
                                                                  sigma (A[1]))) < 1e-9,
      "rhs is (omega, T / J)");
  return exit_status ();
}
