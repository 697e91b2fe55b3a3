/* joint.c: AUTO-07p equations of the default asymjoint joint under the
   alternating drive, made autonomous for continuation of its periodic
   orbits (asymjoint(7) sections 1-3, written out independently of the
   library).

   State: U(1) = x = theta - theta_rest (rad), U(2) = omega (rad per unit
   time), U(3), U(4) = X, Y, an oscillator whose stable limit cycle is the
   unit circle, X = -cos (w t), Y = sin (w t) from (X, Y) = (-1, 0), with
   w = 2 pi f: the drive's sine is s = Y.  The oscillator is the usual
   X' = X + w Y - X r^2, Y' = -w X + Y - Y r^2 (r^2 = X^2 + Y^2) with its
   radial terms scaled by lambda = 10 f: the circle and the motion on it
   are the same, but its transverse Floquet multiplier is exp (-2 lambda /
   f) = exp (-20) at every f instead of exp (-2 / f) (0.86 at f = 14).
   AUTO classifies a bifurcation by the multiplier nearest the unit
   circle other than the trivial one; a multiplier of 0.86 was that one
   just before the joint's multiplier reached -1, and the period doubling
   went undetected.

   Parameters: PAR(1) = f (cycles per unit time), PAR(2) = a (activation
   amplitude), PAR(11) = the period (AUTO's), and, set by pvls on every
   point: PAR(12) = max x, PAR(13) = min x (rad, the extrema of the
   collocation polynomials), PAR(14) = the mean of x over a period (rad,
   AUTO's integral of the solution).  The other model parameters are the defaults:
   eta_fl = eta_ext = 1000, eta_p = 1, mu_j = 1, mu_m = 1, gamma = 1,
   J = 0.1, L_min = 0.5, theta_rest = 90 deg, signed muscles, no stops,
   excursion geometry, no gating, hanging load. */
#include "auto_f2c.h"

static const double ETA_FL = 1000, ETA_EXT = 1000, ETA_P = 1, MU_J = 1, MU_M = 1,
  GAMMA = 1, INERTIA = 0.1, LMIN_FL = 0.5, LMIN_EXT = 0.5;
static const double PI = 3.14159265358979323846;
/* the oscillator's radial rate per unit frequency, lambda = OSC_RATE f */
static const double OSC_RATE = 10;

static double
clip01 (double v)
{
  return v < 0 ? 0 : v > 1 ? 1 : v;
}

/* d omega / dt of the joint at deviation x, rate om, drive sine s. */
static double
joint_accel (double x, double om, double s, double a)
{
  /* relabelled angle th = x + pi/2: sin th = cos x, cos th = -sin x */
  double sn = cos (x), cs = -sin (x);
  double u_fl = clip01 (-a * s), u_ext = clip01 (a * s);   /* alternating */
  double l_fl = 1 - cs, l_ext = 1 + cs;                     /* lengths */
  double dl_fl = sn * om, dl_ext = -sn * om;                /* their rates */
  double f_fl = ETA_FL * (1 - u_fl * (1 - LMIN_FL) - l_fl) - dl_fl;
  double f_ext = ETA_EXT * (1 - u_ext * (1 - LMIN_EXT) - l_ext) - dl_ext;
  double torque = MU_J * (f_fl * sn + MU_M * f_ext * (-sn))
    - ETA_P * x - om - GAMMA * sin (x);
  return torque / INERTIA;
}

static int
func (integer ndim, const doublereal *u, const integer *icp, const doublereal *par,
      integer ijac, doublereal *f, doublereal *dfdu, doublereal *dfdp)
{
  (void) ndim, (void) icp, (void) ijac, (void) dfdu, (void) dfdp;
  double w = 2 * PI * par[0], a = par[1];
  double X = u[2], Y = u[3], rad = OSC_RATE * par[0] * (1 - (X * X + Y * Y));
  f[0] = u[1];
  f[1] = joint_accel (u[0], u[1], Y, a);
  f[2] = rad * X + w * Y;
  f[3] = -w * X + rad * Y;
  return 0;
}

/* The start: the linear orbit at f = 1 and a = 0.01, where it is exact to
   O(a^2) relative (asymptotically as a -> 0; AUTO's Newton corrects it);
   the driver continues from there in a and in f.  For mu_m = 1 the
   clipped inputs' net torque is b (u_ext - u_fl) = b a s, a pure sine
   (a <= 1), with b = mu_j eta_ext (1 - L_min); k and c as asymjoint(7)
   section 4 derives them. */
static int
stpnt (integer ndim, doublereal t, doublereal *u, doublereal *par)
{
  (void) ndim;
  const double f = 1, a = 0.01;
  par[0] = f, par[1] = a, par[10] = 1 / f;
  double w = 2 * PI * f, ph = 2 * PI * t;   /* t in [0, 1]: one period */
  double k = ETA_P + GAMMA + MU_J * (ETA_FL + MU_M * ETA_EXT);
  double c = 1 + MU_J * (1 + MU_M);
  double b = MU_J * MU_M * ETA_EXT * (1 - LMIN_EXT) * a;
  double re = k - INERTIA * w * w, im = c * w, den = re * re + im * im;
  /* x = Im (b e^{j ph} / (re + j im)) */
  double gr = b * re / den, gi = -b * im / den;
  u[0] = gr * sin (ph) + gi * cos (ph);
  u[1] = w * (gr * cos (ph) - gi * sin (ph));
  u[2] = -cos (ph);
  u[3] = sin (ph);
  return 0;
}

/* The collocation polynomial of one mesh interval at local s in [0, 1]:
   AUTO stores NCOL + 1 equally spaced values per interval (the mesh
   points and NCOL - 1 points between), which determine the degree-NCOL
   polynomial exactly; Y points at the first, with stride NDIM. */
static double
interval_value (const double *y, int ndim, int ncol, double s)
{
  double v = 0;
  for (int k = 0; k <= ncol; k++)
    {
      double l = 1;
      for (int m = 0; m <= ncol; m++)
        if (m != k)
          l *= (s * ncol - m) / (k - m);
      v += l * y[k * ndim];
    }
  return v;
}

/* The largest value of SIGN * U(1) on the orbit, from the polynomials of
   the intervals around the largest stored value: 64 samples per interval,
   then golden-section search on the best sample's bracket. */
static double
orbit_extreme (const double *u, int ndim, int ntst, int ncol, double sign)
{
  int n = ntst * ncol, best = 0;
  for (int j = 1; j < n; j++)
    if (sign * u[j * ndim] > sign * u[best * ndim])
      best = j;
  double top = sign * u[best * ndim];
  for (int d = -1; d <= 1; d++)
    {
      int iv = ((best / ncol + d) % ntst + ntst) % ntst;
      const double *y = u + (long) iv * ncol * ndim;
      const int m = 64;
      int kb = 0;
      double vb = -HUGE_VAL;
      for (int k = 0; k <= m; k++)
        {
          double v = sign * interval_value (y, ndim, ncol, (double) k / m);
          if (v > vb)
            vb = v, kb = k;
        }
      double lo = kb > 0 ? (kb - 1.0) / m : 0, hi = kb < m ? (kb + 1.0) / m : 1;
      const double g = 0.6180339887498949;
      double s1 = hi - g * (hi - lo), s2 = lo + g * (hi - lo);
      double v1 = sign * interval_value (y, ndim, ncol, s1);
      double v2 = sign * interval_value (y, ndim, ncol, s2);
      for (int it = 0; it < 80; it++)
        if (v1 > v2)
          hi = s2, s2 = s1, v2 = v1, s1 = hi - g * (hi - lo),
            v1 = sign * interval_value (y, ndim, ncol, s1);
        else
          lo = s1, s1 = s2, v1 = v2, s2 = lo + g * (hi - lo),
            v2 = sign * interval_value (y, ndim, ncol, s2);
      double v = v1 > v2 ? v1 : v2;
      if (vb > v)
        v = vb;
      if (v > top)
        top = v;
    }
  return sign * top;
}

/* PAR(12), PAR(13): max and min of x over the orbit; PAR(14): its mean.
   U is AUTO's whole solution array, U(NDIM, 0:NTST*NCOL). */
static int
pvls (integer ndim, const doublereal *u, doublereal *par)
{
  int ntst = (int) getp ("NTST", 0, u), ncol = (int) getp ("NCOL", 0, u);
  par[11] = orbit_extreme (u, (int) ndim, ntst, ncol, 1);
  par[12] = orbit_extreme (u, (int) ndim, ntst, ncol, -1);
  par[13] = getp ("INT", 1, u);
  return 0;
}

static int
bcnd (integer ndim, const doublereal *par, const integer *icp, integer nbc,
      const doublereal *u0, const doublereal *u1, integer ijac,
      doublereal *fb, doublereal *dbc)
{
  (void) ndim, (void) par, (void) icp, (void) nbc, (void) u0, (void) u1, (void) ijac,
    (void) fb, (void) dbc;
  return 0;
}

static int
icnd (integer ndim, const doublereal *par, const integer *icp, integer nint,
      const doublereal *u, const doublereal *uold, const doublereal *udot,
      const doublereal *upold, integer ijac, doublereal *fi, doublereal *dint)
{
  (void) ndim, (void) par, (void) icp, (void) nint, (void) u, (void) uold, (void) udot,
    (void) upold, (void) ijac, (void) fi, (void) dint;
  return 0;
}

static int
fopt (integer ndim, const doublereal *u, const integer *icp, const doublereal *par,
      integer ijac, doublereal *fs, doublereal *dfdu, doublereal *dfdp)
{
  (void) ndim, (void) u, (void) icp, (void) par, (void) ijac, (void) fs, (void) dfdu,
    (void) dfdp;
  return 0;
}
