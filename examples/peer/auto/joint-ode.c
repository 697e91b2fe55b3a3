/* joint-ode.c: integrate joint.c's right-hand side (the AUTO problem's
   func, oscillator included) by classical RK4 with a fixed step.

     joint-ode series F PERIODS SAMPLES SUB [THETA0_DEG [OMEGA0_DEG]]
       t theta_deg omega_deg at SAMPLES points per drive period, for
       comparison with aj-sim's time series;
     joint-ode orbit F PERIODS SAMPLES SUB [THETA0_DEG [OMEGA0_DEG]]
       after PERIODS periods, one period as an AUTO data file: t x omega X Y
       (t from 0 to 1/F, x = theta - theta_rest in rad), and on stderr
       the change of the state over that last period (its convergence).

   SUB steps per sample.  The oscillator starts on its cycle at
   (X, Y) = (-1, 0), so that the drive's sine Y is sin (2 pi F t) as
   aj-sim's; the joint starts at THETA0_DEG (default theta_rest, 90) with
   OMEGA0_DEG (0).  With SAMPLES even, the clip's kinks at s = 0 (every half
   period) fall on step boundaries, so RK4 keeps its fourth order. */
#include "joint.c"

static void
rk4 (double *u, const double *par, double h)
{
  integer icp[1] = { 1 };
  double k1[4], k2[4], k3[4], k4[4], v[4];
  func (4, u, icp, par, 0, k1, NULL, NULL);
  for (int i = 0; i < 4; i++) v[i] = u[i] + h / 2 * k1[i];
  func (4, v, icp, par, 0, k2, NULL, NULL);
  for (int i = 0; i < 4; i++) v[i] = u[i] + h / 2 * k2[i];
  func (4, v, icp, par, 0, k3, NULL, NULL);
  for (int i = 0; i < 4; i++) v[i] = u[i] + h * k3[i];
  func (4, v, icp, par, 0, k4, NULL, NULL);
  for (int i = 0; i < 4; i++) u[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

int
main (int argc, char **argv)
{
  if (argc < 6 || argc > 8 || (strcmp (argv[1], "series") && strcmp (argv[1], "orbit")))
    {
      fprintf (stderr, "usage: joint-ode series|orbit F PERIODS SAMPLES SUB "
               "[THETA0_DEG [OMEGA0_DEG]]\n");
      return 2;
    }
  int orbit = !strcmp (argv[1], "orbit");
  double par[36] = { 0 };
  par[0] = atof (argv[2]), par[1] = 1;
  int periods = atoi (argv[3]), samples = atoi (argv[4]), sub = atoi (argv[5]);
  double theta0 = argc > 6 ? atof (argv[6]) : 90, omega0 = argc > 7 ? atof (argv[7]) : 0;
  if (!(par[0] > 0) || periods < 0 || samples < 2 || sub < 1)
    {
      fprintf (stderr, "joint-ode: bad F, PERIODS, SAMPLES or SUB\n");
      return 2;
    }
  double h = 1 / (par[0] * samples * sub);
  double u[4] = { (theta0 - 90) * PI / 180, omega0 * PI / 180, -1, 0 };
  if (!orbit)
    printf ("%.17g %.17g %.17g\n", 0.0, theta0, omega0);
  double last[4] = { 0 };
  for (long n = 1; n <= (long) periods * samples; n++)
    {
      if (n == (long) (periods - 1) * samples + 1)
        memcpy (last, u, sizeof u);
      for (int k = 0; k < sub; k++)
        rk4 (u, par, h);
      if (!orbit)
        printf ("%.17g %.17g %.17g\n", (double) n / (par[0] * samples),
                90 + u[0] * 180 / PI, u[1] * 180 / PI);
    }
  if (orbit)
    {
      fprintf (stderr, "joint-ode: last period moved x by %.3g rad, omega by %.3g rad/t\n",
               fabs (u[0] - last[0]), fabs (u[1] - last[1]));
      for (int n = 0; n <= samples; n++)
        {
          printf ("%.17g %.17g %.17g %.17g %.17g\n", (double) n / (par[0] * samples),
                  u[0], u[1], u[2], u[3]);
          if (n < samples)
            for (int k = 0; k < sub; k++)
              rk4 (u, par, h);
        }
    }
  return 0;
}

/* getp is AUTO's; this program never calls pvls. */
doublereal
getp (const char *code, integer ic, const doublereal *u)
{
  (void) code, (void) ic, (void) u;
  return 0;
}
