/* rosenbrock.c: a linearly implicit stepper for GSL's odeiv2 driver,
   Rodas4 (AJ_STEPPER_RODAS4), and its error control.  A Rosenbrock step
   costs one Jacobian, one LU of I - h gamma J (2 x 2 for the model, 6 x 6
   for its variational system) and six right-hand sides (five stages and
   the slope at the end, which the next step and the dense output use).
   GSL's own implicit steppers cost far more on a slow stiff orbit: bsimp
   extrapolates to the order fit for 1e-16 whatever the tolerance (about
   150 evaluations a step), rk4imp and msbdf iterate Newton.  Rodas4's
   order is reduced on stiff components (its omega error on a
   quasi-static orbit is about h^2 omega''), so the error control below
   measures omega as the angle it moves theta by.  Measured on a slow
   stiff orbit's steady state (mu_m 0.1, eta_eff 1000, f 0.01, rtol
   8.7e-6: settling and one period): 520 steps, 3,500 evaluations and 550
   Jacobians, against bsimp's 113 steps and 20,000 evaluations; Rodas3
   (order 3) took 1,255 steps there, Shampine and Reichelt's ode23s
   (order 2, not stiffly accurate) 26,000. */
#include <config.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include "internal.h"
#include "lu.h"
#include "sim.h"

enum { MAXDIM = 6 };            /* the model (2) and its variational system (6) */

typedef struct
{
  size_t dim;
  double jac[MAXDIM * MAXDIM], dfdt[MAXDIM], lu[MAXDIM * MAXDIM];
  double w2[4];                 /* 2 x 2: W's inverse itself */
  size_t perm[MAXDIM];
} ros_state;

static void *
ros_alloc (size_t dim)
{
  if (dim == 0 || dim > MAXDIM)
    return NULL;
  ros_state *st = calloc (1, sizeof *st);
  if (st)
    st->dim = dim;
  return st;
}

/* W = I - g J factored: 2 x 2 (the model's own system) by its inverse,
   larger (its variational system) by lu.c's LU into st->lu; GSL_FAILURE
   when W is singular (the driver then retries a shorter step). */
static int
factor (ros_state *st, double g)
{
  size_t n = st->dim;
  if (n == 2)
    {
      /* the inverse by its cofactors (W = I - g J has det = (1 - g J00)
         (1 - g J11) - g^2 J01 J10; for the model J00 = 0, J01 = 1 and
         J10, J11 < 0 on a stable joint, so det >= 1 with no
         cancellation) */
      double w00 = 1 - g * st->jac[0], w01 = -g * st->jac[1];
      double w10 = -g * st->jac[2], w11 = 1 - g * st->jac[3];
      double det = w00 * w11 - w01 * w10;
      if (!(det != 0 && isfinite (det)))
        return GSL_FAILURE;
      double r = 1 / det;
      st->w2[0] = w11 * r, st->w2[1] = -w01 * r, st->w2[2] = -w10 * r, st->w2[3] = w00 * r;
      return GSL_SUCCESS;
    }
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++)
      st->lu[i * n + j] = (i == j) - g * st->jac[i * n + j];
  int sign;
  if (aj__lu_decomp (st->lu, n, st->perm, &sign))
    return GSL_FAILURE;
  for (size_t k = 0; k < n; k++)
    if (!(st->lu[k * n + k] != 0 && isfinite (st->lu[k * n + k])))
      return GSL_FAILURE;
  return GSL_SUCCESS;
}

/* x = W^-1 x, W factored. */
static void
solve (const ros_state *st, double x[])
{
  size_t n = st->dim;
  if (n == 2)
    {
      double x0 = x[0], x1 = x[1];
      x[0] = st->w2[0] * x0 + st->w2[1] * x1;
      x[1] = st->w2[2] * x0 + st->w2[3] * x1;
      return;
    }
  aj__lu_solve (st->lu, n, st->perm, x, x);
}

/* A Rosenbrock method's tableau (KPP's layout).  Stage i:
     (I / (h gamma) - J) K_i = f (t + alpha_i h, y + sum_j a_ij K_j)
                               + sum_j c_ij K_j / h + h gamma_i df/dt,
   (gamma = gamma_1), y1 = y + sum_i m_i K_i, error = sum_i e_i K_i. */
enum { MAXSTAGES = 6 };
typedef struct
{
  int stages;
  double a[MAXSTAGES][MAXSTAGES], c[MAXSTAGES][MAXSTAGES];
  double m[MAXSTAGES], e[MAXSTAGES], alpha[MAXSTAGES], gamma[MAXSTAGES];
  int newf[MAXSTAGES];
} tableau;

/* Rodas4 (Hairer and Wanner, Solving ODEs II, 1996, section IV.7): six
   stages, order 4, stiffly accurate, L-stable, an embedded third-order
   solution for the error. */
#define A51 1.221224509226641
#define A52 6.019134481288629
#define A53 12.53708332932087
#define A54 -0.6878860361058950
static const tableau rodas4 = {
  6,
  { { 0 }, { 1.544 }, { 0.9466785280815826, 0.2557011698983284 },
    { 3.314825187068521, 2.896124015972201, 0.9986419139977817 },
    { A51, A52, A53, A54 }, { A51, A52, A53, A54, 1 } },
  { { 0 }, { -5.6688 }, { -2.430093356833875, -0.2063599157091915 },
    { -0.1073529058151375, -9.594562251023355, -20.47028614809616 },
    { 7.496443313967647, -10.24680431464352, -33.99990352819905, 11.70890893206160 },
    { 8.083246795921522, -7.981132988064893, -31.52159432874371, 16.31930543123136,
      -6.058818238834054 } },
  { A51, A52, A53, A54, 1, 1 },
  { 0, 0, 0, 0, 0, 1 },
  { 0, 0.386, 0.21, 0.63, 1, 1 },
  { 0.25, -0.1043, 0.1035, -0.3620000000000023e-01, 0, 0 },
  { 1, 1, 1, 1, 1, 1 }
};

static int
ros_apply (void *vstate, size_t dim, double t, double h, double y[], double yerr[],
           const double dydt_in[], double dydt_out[], const gsl_odeiv2_system *sys)
{
  ros_state *st = vstate;
  const tableau *tb = &rodas4;
  double k[MAXSTAGES][MAXDIM], f[MAXDIM], ys[MAXDIM], y1[MAXDIM];
  int status = GSL_SUCCESS;
  if (dydt_in)
    memcpy (f, dydt_in, dim * sizeof *f);
  else
    status = GSL_ODEIV_FN_EVAL (sys, t, y, f);
  if (status == GSL_SUCCESS)
    status = GSL_ODEIV_JA_EVAL (sys, t, y, st->jac, st->dfdt);
  if (status != GSL_SUCCESS)
    return status;
  /* (I / (h gamma) - J) = (I - h gamma J) / (h gamma) */
  double g = h * tb->gamma[0], hinv = 1 / h;
  if ((status = factor (st, g)) != GSL_SUCCESS)
    return status;
  for (int i = 0; i < tb->stages; i++)
    {
      if (i > 0 && tb->newf[i])
        {
          for (size_t n = 0; n < dim; n++)
            {
              ys[n] = y[n];
              for (int j = 0; j < i; j++)
                ys[n] += tb->a[i][j] * k[j][n];
            }
          if ((status = GSL_ODEIV_FN_EVAL (sys, t + tb->alpha[i] * h, ys, f)) != GSL_SUCCESS)
            return status;
        }
      for (size_t n = 0; n < dim; n++)
        {
          double r = f[n] + h * tb->gamma[i] * st->dfdt[n];
          for (int j = 0; j < i; j++)
            r += tb->c[i][j] * hinv * k[j][n];
          k[i][n] = g * r;
        }
      solve (st, k[i]);
    }
  for (size_t n = 0; n < dim; n++)
    {
      y1[n] = y[n], yerr[n] = 0;
      for (int i = 0; i < tb->stages; i++)
        y1[n] += tb->m[i] * k[i][n], yerr[n] += tb->e[i] * k[i][n];
      if (!isfinite (y1[n]) || !isfinite (yerr[n]))
        return GSL_FAILURE;
    }
  /* the slope at the end, for the next step and the dense output */
  if (dydt_out && (status = GSL_ODEIV_FN_EVAL (sys, t + h, y1, dydt_out)) != GSL_SUCCESS)
    return status;
  memcpy (y, y1, dim * sizeof *y);
  return GSL_SUCCESS;
}

/* The stepper and the control need nothing of the driver. */
static int
no_driver (void *vstate, const gsl_odeiv2_driver *d)
{
  (void) vstate, (void) d;
  return GSL_SUCCESS;
}

static int
ros_reset (void *vstate, size_t dim)
{
  (void) vstate, (void) dim;
  return GSL_SUCCESS;
}

/* The order the step adjustment assumes: Rodas4's error on a stiff
   component goes as h^2 (the order reduction above), not h^4, and it is
   that component that sets the step on a slow stiff orbit. */
static unsigned int
ros_order (void *vstate)
{
  (void) vstate;
  return 2;
}

static void
ros_free (void *vstate)
{
  free (vstate);
}

static const gsl_odeiv2_step_type rodas4_type = {
  "rodas4", 1, 1, ros_alloc, ros_apply, no_driver, ros_reset, ros_order, ros_free
};

const gsl_odeiv2_step_type *const aj__step_rodas4 = &rodas4_type;

/* ------------------------------------------------ the error control */

/* The error of a step measured as an angle: omega's (and the variational
   state's omega row) divided by a rate, the joint's fastest linear one.
   On a stiff joint an omega error d relaxes with the fast mode and moves
   theta by about d / rate, which is what the result sees; GSL's standard
   control weighs it as an angle error of d itself, and on a slow stiff
   orbit (omega ~ 1e-3) asks omega to a relative 1e-5, which a
   Rosenbrock method's stiff component (its error ~ h^2 omega'') meets only
   in steps a hundred times shorter than the motion needs.  Each pair
   (theta-like, omega-like) is held to atol + rtol times its own size as
   an angle, max(|theta|, |omega| / rate); steps are adjusted as GSL's
   standard control does (at most x5 up, x0.2 down, safety 0.9).
   The state's own size is never taken below MOTION_FLOOR of the largest
   |theta| an accepted step has reached since the last reset, or of the
   motion the caller expects (aj__sim_expect_motion), whichever is larger
   (theta is the deviation from the rest angle, the motion): where the motion
   crosses zero, as a quasi-static orbit does at each zero crossing of
   the drive, its kink in the clipped activation rings the fast mode, and
   a tolerance relative to the instantaneous deviation held the ringing
   to the absolute floor atol (rtol / 1000 from --accuracy): 80 % of the
   steps of a slow stiff orbit (mu_m 0.1, eta_eff 1000, f 0.01).  At
   0.03 Fig. 4A's map took 5 % fewer evaluations and Fig. 3D's
   integration 2 % fewer, with the same largest p2p error against rtol
   1e-12 on both.  The motion expected from the linear orbit (a search's
   start, which sits at a zero crossing) took 5 % more off Fig. 4A's
   (2,204 to 2,098 evaluations a point), the same largest errors again.
   0.1 was too much while the periods began a transient's run-out after
   a crossing: the boundary state's error reached the steady-state
   tolerance, and integration from the linear orbit on Fig. 3D's f = 0.1
   row took thousands of periods to settle.  Since the periods start on
   the drive's boundaries (aj_point's run-out before t = 0) it is not:
   Fig. 4A auto 1,994 to 1,888 evaluations a point, its largest p2p error
   3.3e-4 deg either way (2.2e-4 to 2.4e-4 over f < 1, where this stepper
   runs), Fig. 3D's integration from the orbit 2,152 to 2,131 with the
   same error and periods. */
#define MOTION_FLOOR 0.1
typedef struct
{
  double atol, rtol, rate;
  double motion;                /* the largest |theta| of an accepted step */
} angle_control;

static void *
angle_alloc (void)
{
  angle_control *c = calloc (1, sizeof *c);
  if (c)
    c->rate = 1;
  return c;
}

static int
angle_init (void *vstate, double eps_abs, double eps_rel, double a_y, double a_dydt)
{
  (void) a_y, (void) a_dydt;
  angle_control *c = vstate;
  c->atol = eps_abs, c->rtol = eps_rel;
  return GSL_SUCCESS;
}

/* The pairs of components: the state (0, 1), and in the 6-D variational
   state (theta, omega, M00, M01, M10, M11) the monodromy's columns. */
static size_t
angle_pairs (size_t dim, size_t theta[3], size_t omega[3])
{
  theta[0] = 0, omega[0] = 1;
  if (dim != 6)
    return 1;
  theta[1] = 2, omega[1] = 4, theta[2] = 3, omega[2] = 5;
  return 3;
}

static int
angle_hadjust (void *vstate, size_t dim, unsigned int ord, const double y[],
               const double yerr[], const double yp[], double *h)
{
  (void) yp;
  angle_control *c = vstate;
  size_t th[3], om[3], np = angle_pairs (dim, th, om);
  double rmax = DBL_MIN;
  for (size_t k = 0; k < np; k++)
    {
      double size = fmax (fabs (y[th[k]]), fabs (y[om[k]]) / c->rate);
      if (k == 0)
        size = fmax (size, MOTION_FLOOR * c->motion);
      double tol = c->atol + c->rtol * size;
      double e = fmax (fabs (yerr[th[k]]), fabs (yerr[om[k]]) / c->rate);
      rmax = fmax (rmax, e / tol);
    }
  if (rmax > 1.1)
    {
      double r = 0.9 / pow (rmax, 1.0 / ord);
      *h *= r < 0.2 ? 0.2 : r;
      return GSL_ODEIV_HADJ_DEC;
    }
  c->motion = fmax (c->motion, fabs (y[th[0]]));   /* accepted: the motion so far */
  if (rmax < 0.5)
    {
      double r = 0.9 / pow (rmax, 1.0 / (ord + 1.0));
      *h *= r > 5 ? 5 : r < 1 ? 1 : r;
      return GSL_ODEIV_HADJ_INC;
    }
  return GSL_ODEIV_HADJ_NIL;
}

static int
angle_errlevel (void *vstate, const double y, const double dydt, const double h,
                const size_t ind, double *errlev)
{
  (void) dydt, (void) h;
  const angle_control *c = vstate;
  /* omega-like as in angle_pairs: omega, and the monodromy's omega row */
  *errlev = c->atol + c->rtol * fabs (y) / (ind == 1 || ind >= 4 ? c->rate : 1);
  return GSL_SUCCESS;
}

static void
angle_free (void *vstate)
{
  free (vstate);
}

static const gsl_odeiv2_control_type angle_type = {
  "angle", angle_alloc, angle_init, angle_hadjust, angle_errlevel, no_driver, angle_free
};

gsl_odeiv2_control *
aj__control_angle_new (double atol, double rtol)
{
  gsl_odeiv2_control *c = gsl_odeiv2_control_alloc (&angle_type);
  if (c && gsl_odeiv2_control_init (c, atol, rtol, 1, 0) != GSL_SUCCESS)
    {
      gsl_odeiv2_control_free (c);
      return NULL;
    }
  return c;
}

void
aj__control_angle_rate (gsl_odeiv2_control *c, double rate)
{
  if (c->type == &angle_type)
    ((angle_control *) c->state)->rate = rate > 0 && isfinite (rate) ? rate : 1;
}

void
aj__control_angle_reset (gsl_odeiv2_control *c, double motion)
{
  if (c->type == &angle_type)
    ((angle_control *) c->state)->motion = motion;
}
