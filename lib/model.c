/* model.c: the equations of motion of asymjoint(7) section 2 and their analytic
   derivatives, for every geometry, gating and gravity variant. */
#include <config.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include "internal.h"
#include "drive.h"

/* One-sided values of a derivative D of min (F, 0) where F = 0: F grows
   with the variable at rate D, so the muscle pulls (F < 0) on the side
   the variable decreases when D > 0 and on the side it increases when
   D < 0.  SIDE[0] is the decreasing side, SIDE[1] the increasing one;
   the mean, D / 2, is returned. */
static inline double
clip_sides (double d, double side[2])
{
  side[0] = d > 0 ? d : 0;
  side[1] = d < 0 ? d : 0;
  return d / 2;
}

/* At a kink, what the one-sided derivatives add to the mean ones, and
   which kinks (AJ_KINK_*). */
typedef struct
{
  double theta[2], omega[2];
  unsigned kinks;
} sides;

/* The end stops' part of torque (): added to OUT's torque and, with
   DERIVS, to its derivatives and SD. */
static inline void
stop_torque (const aj_params *p, double theta, double omega, aj_torque *out, const int derivs,
             sides *sd)
{
  /* End stops: a penalty spring k_s and a damper c_s that acts only while
     the joint moves deeper (asymjoint(7) section 2). */
  if (!(theta < p->joint_lo || theta > p->joint_hi
        || (derivs && (theta == p->joint_lo || theta == p->joint_hi))))
    return;
  double ks = p->stop_stiffness;
  double cs_ = aj__stop_c (p);
  int low = theta <= p->joint_lo;
  /* depth into the stop and the velocity that deepens it, both >= 0 */
  double depth = low ? p->joint_lo - theta : theta - p->joint_hi;
  double deeper = low ? -omega : omega;
  double sgn = low ? 1 : -1;        /* the stop's torque pushes back out */
  if (depth > 0)          /* on the stop itself: nothing yet */
    out->torque += sgn * (ks * depth + cs_ * fmax (deeper, 0));
  if (derivs)
    {
      /* d/dtheta of sgn ks depth is -ks on the stop's side; deeper
         motion is omega < 0 at lo, omega > 0 at hi */
      int deep_side = low ? 0 : 1;
      if (depth == 0)
        {
          sd->kinks |= AJ_KINK_STOP;
          out->d_theta -= ks / 2;
          sd->theta[deep_side] -= ks / 2, sd->theta[1 - deep_side] += ks / 2;
        }
      else
        {
          out->d_theta -= ks;
          if (deeper > 0)
            out->d_omega -= cs_;
          else if (deeper == 0)
            {
              sd->kinks |= AJ_KINK_STOP_DAMPING;
              out->d_omega -= cs_ / 2;
              sd->omega[deep_side] -= cs_ / 2, sd->omega[1 - deep_side] += cs_ / 2;
            }
        }
    }
}

/* Forced inlining where the compiler has it: torque_sc's callers pass a
   constant DERIVS, and only inlined does the right-hand side shed the
   derivative arithmetic (gcc 12 at -O2 kept one out-of-line body). */
#if defined __GNUC__
#define ALWAYS_INLINE inline __attribute__ ((always_inline))
#else
#define ALWAYS_INLINE inline
#endif

/* The torque, and with DERIVS its derivatives: one body for both, inlined
   with a constant DERIVS so that the right-hand side (the hot path: every
   stage of every step) does none of the derivative arithmetic.  SIN_DEV
   and COS_DEV are those of the deviation theta - theta_rest.  FORCES,
   when not NULL, receives the muscle forces before the tension clip (the
   clip's event functions). */
static ALWAYS_INLINE void
torque_sc (const aj_params *p, double theta, double omega, double sin_dev, double cos_dev,
           const double u[2], aj_torque *out, const int derivs, double *forces)
{
  /* The geometry is written for theta_rest = pi/2: relabel (asymjoint(7) section 1),
     th = theta - theta_rest + pi/2, with sin th and cos th from the
     deviation so that they are exact at rest. */
  double dev = theta - p->theta_rest;
  double sn = cos_dev, cs = -sin_dev;
  int printed = p->geometry == AJ_GEOMETRY_PRINTED;
  int tension = p->muscle_force == AJ_MUSCLE_TENSION;
  double len[2] = { printed ? -cs : 1 - cs, printed ? cs : 1 + cs };
  double dlen[2] = { sn, -sn };             /* dL_i/dtheta; rate = dlen omega */
  double arm[2] = { sn, -sn }, darm[2] = { cs, -cs };
  double eta[2] = { p->eta_fl, p->eta_ext };
  double lmin[2] = { p->lmin_fl, p->lmin_ext };
  double scale[2] = { p->mu_j, p->mu_j * p->mu_m };

  double muscle = 0, d_theta = 0, d_omega = 0;
  sides sd = { { 0, 0 }, { 0, 0 }, 0 };
  for (int i = 0; i < 2; i++)
    {
      double force = eta[i] * (1 - u[i] * (1 - lmin[i]) - len[i]) - dlen[i] * omega;
      double f_theta = 0, f_omega = 0, f_u = 0;
      if (derivs)
        {
          f_theta = -eta[i] * dlen[i] - darm[i] * omega;  /* dlen' = darm */
          f_omega = -dlen[i];
          f_u = -eta[i] * (1 - lmin[i]);
        }
      if (p->gating == AJ_GATING_ACTIVATION)
        {
          /* Eq. 1's sigma(A) factor: force u F, quadratic in u. */
          if (derivs)
            f_u = force + u[i] * f_u, f_theta *= u[i], f_omega *= u[i];
          force *= u[i];
        }
      if (forces)
        forces[i] = force;
      if (tension && force >= 0)
        {
          /* A Hill muscle only pulls: min (F, 0). */
          if (derivs && force == 0)
            {
              double st[2], so[2];
              sd.kinks |= i == AJ_FL ? AJ_KINK_TENSION_FL : AJ_KINK_TENSION_EXT;
              f_theta = clip_sides (f_theta, st);
              f_omega = clip_sides (f_omega, so);
              /* the activation only grows into tension (dF/du <= 0) */
              f_u = f_u < 0 ? f_u : 0;
              for (int k = 0; k < 2; k++)
                {
                  sd.theta[k] += scale[i] * (st[k] - f_theta) * arm[i];
                  sd.omega[k] += scale[i] * (so[k] - f_omega) * arm[i];
                }
            }
          else
            f_theta = f_omega = f_u = 0;
          force = 0;
        }
      muscle += scale[i] * force * arm[i];
      if (derivs)
        {
          d_theta += scale[i] * (f_theta * arm[i] + force * darm[i]);
          d_omega += scale[i] * f_omega * arm[i];
          out->d_u[i] = scale[i] * f_u * arm[i];
        }
    }

  /* The hanging load is a function of the deviation already at hand. */
  int printed_load = p->gravity == AJ_GRAVITY_PRINTED;
  double load_sin = printed_load ? sin (theta) : sin_dev;
  out->torque = muscle - p->eta_p * dev - omega - p->gamma * load_sin;
  if (derivs)
    {
      double load_cos = printed_load ? cos (theta) : cos_dev;
      out->d_theta = d_theta - p->eta_p - p->gamma * load_cos;
      out->d_omega = d_omega - 1;
    }

  stop_torque (p, theta, omega, out, derivs, &sd);
  if (derivs)
    {
      out->kinks = sd.kinks;
      for (int k = 0; k < 2; k++)
        {
          out->d_theta_side[k] = out->d_theta + sd.theta[k];
          out->d_omega_side[k] = out->d_omega + sd.omega[k];
        }
    }
}

static ALWAYS_INLINE void
torque (const aj_params *p, double theta, double omega, const double u[2], aj_torque *out,
        const int derivs, double *forces)
{
  double dev = theta - p->theta_rest;
  torque_sc (p, theta, omega, sin (dev), cos (dev), u, out, derivs, forces);
}

void
aj_model_torque (const aj_params *p, double theta, double omega,
                 const double u[2], aj_torque *out)
{
  torque (p, theta, omega, u, out, 1, NULL);
}

void
aj__model_memo_clear (aj__model_memo *m)
{
  m->t = m->theta = NAN;
}

/* The clipped activations at T, the drive from M when T is its time. */
static inline void
memo_clipped (aj__model_memo *m, const aj_params *p, double t, double u[2], double slope[2])
{
  if (!(t == m->t))
    {
      /* aj_drive_activation's body: inside the library an exported
         function is called through the PLT */
      aj__drive_at_time (p, t, m->A);
      m->t = t;
    }
  for (int i = 0; i < 2; i++)
    {
      u[i] = aj__clip (m->A[i]);
      if (slope)
        slope[i] = m->A[i] > 0 && m->A[i] < 1;
    }
}

/* sin and cos of the deviation at THETA, from M when THETA is its angle. */
static inline void
memo_angle (aj__model_memo *m, const aj_params *p, double theta)
{
  if (!(theta == m->theta))
    {
      double dev = theta - p->theta_rest;
      m->sin_dev = sin (dev), m->cos_dev = cos (dev);
      m->theta = theta;
    }
}

int
aj__model_rhs_memo (aj__model_memo *m, const aj_params *p, double t, const double y[],
                    double dydt[])
{
  double u[2];
  aj_torque tq;
  memo_clipped (m, p, t, u, NULL);
  memo_angle (m, p, y[0]);
  torque_sc (p, y[0], y[1], m->sin_dev, m->cos_dev, u, &tq, 0, NULL);
  dydt[0] = y[1];
  dydt[1] = tq.torque / p->inertia;
  return GSL_SUCCESS;
}

int
aj__model_jacobian_memo (aj__model_memo *m, const aj_params *p, double t, const double y[],
                         double *dfdy, double dfdt[])
{
  double u[2], slope[2], dA[2];
  aj_torque tq;
  memo_clipped (m, p, t, u, slope);
  memo_angle (m, p, y[0]);
  torque_sc (p, y[0], y[1], m->sin_dev, m->cos_dev, u, &tq, 1, NULL);
  aj__drive_rate (p, t, dA);
  dfdy[0] = 0;
  dfdy[1] = 1;
  dfdy[2] = tq.d_theta / p->inertia;
  dfdy[3] = tq.d_omega / p->inertia;
  dfdt[0] = 0;
  dfdt[1] = (tq.d_u[AJ_FL] * slope[AJ_FL] * dA[AJ_FL]
             + tq.d_u[AJ_EXT] * slope[AJ_EXT] * dA[AJ_EXT]) / p->inertia;
  return GSL_SUCCESS;
}

int
aj_model_rhs (double t, const double y[], double dydt[], void *params)
{
  aj__model_memo m;
  aj__model_memo_clear (&m);
  return aj__model_rhs_memo (&m, params, t, y, dydt);
}

int
aj_model_jacobian (double t, const double y[], double *dfdy, double dfdt[],
                   void *params)
{
  aj__model_memo m;
  aj__model_memo_clear (&m);
  return aj__model_jacobian_memo (&m, params, t, y, dfdy, dfdt);
}

int
aj__model_has_events (const aj_params *p)
{
  return p->muscle_force == AJ_MUSCLE_TENSION || p->joint_lo > -INFINITY
         || p->joint_hi < INFINITY;
}

unsigned
aj__model_branch (const aj_params *p, double t, const double y[AJ_DIM],
                  double g[AJ__NEVENTS])
{
  double theta = y[0], omega = y[1], f[2] = { 0, 0 };
  if (p->muscle_force == AJ_MUSCLE_TENSION)
    {
      double u[2];
      aj_torque tq;
      aj__model_memo m;
      aj__model_memo_clear (&m);
      memo_clipped (&m, p, t, u, NULL);
      torque (p, theta, omega, u, &tq, 0, f);
    }
  int low = theta < p->joint_lo, high = theta > p->joint_hi;
  int tension = p->muscle_force == AJ_MUSCLE_TENSION;
  if (g)
    {
      g[AJ__EVENT_LO] = theta - p->joint_lo;
      g[AJ__EVENT_HI] = theta - p->joint_hi;
      g[AJ__EVENT_FL] = f[AJ_FL];
      g[AJ__EVENT_EXT] = f[AJ_EXT];
      g[AJ__EVENT_DEEPER] = omega;
    }
  return (unsigned) low << AJ__EVENT_LO | (unsigned) high << AJ__EVENT_HI
         | (unsigned) (tension && f[AJ_FL] > 0) << AJ__EVENT_FL
         | (unsigned) (tension && f[AJ_EXT] > 0) << AJ__EVENT_EXT
         | (unsigned) ((low && omega < 0) || (high && omega > 0)) << AJ__EVENT_DEEPER;
}
