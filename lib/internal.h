/* internal.h: helpers shared inside lib/, not installed. */
#ifndef AJ_INTERNAL_H
#define AJ_INTERNAL_H

#include <locale.h>
#include <math.h>
#include "asymjoint.h"

#define AJ_PI 3.14159265358979323846
#define AJ_TWO_PI (2.0 * AJ_PI)

/* Every error leaves the library through here: one place for a breakpoint. */
int aj__fail (int status);
#define AJ_FAIL(status) return aj__fail (status)

/* The library reads and writes numbers in the C locale ('.' the decimal
   point) whatever the host program's setlocale: aj__c_numeric switches the
   calling thread to it (uselocale is per thread, so other threads keep
   theirs) and aj__host_numeric switches back.  Should newlocale fail (out
   of memory), the host's locale stays. */
typedef struct { locale_t c, host; } aj__numeric;

static inline aj__numeric
aj__c_numeric (void)
{
  aj__numeric n = { newlocale (LC_NUMERIC_MASK, "C", (locale_t) 0), (locale_t) 0 };
  if (n.c)
    n.host = uselocale (n.c);
  return n;
}

static inline void
aj__host_numeric (aj__numeric n)
{
  if (n.c)
    {
      uselocale (n.host);
      freelocale (n.c);
    }
}

/* State events of the model: the torque's pieces end there, and a step
   must not cross one (simulate.c locates them).  Bit k of the branch is
   set while event function k is on its far side: theta below the low
   stop (g = theta - lo < 0), above the high stop (g = theta - hi > 0),
   the flexor's or extensor's force pushing and clipped (g = F_i > 0,
   tension only), and the stop's damper acting (inside a stop and moving
   deeper, g = omega).  Entering a stop switches its damper on, a jump of
   the torque by c_s |omega|; the others are continuous. */
enum
{
  AJ__EVENT_LO, AJ__EVENT_HI, AJ__EVENT_FL, AJ__EVENT_EXT, AJ__EVENT_DEEPER,
  AJ__NEVENTS
};
/* The end stops' damping coefficient c_s = 2 zeta_s sqrt (k_s J). */
static inline double
aj__stop_c (const aj_params *p)
{
  return 2 * p->stop_damping * sqrt (p->stop_stiffness * p->inertia);
}
/* Nonzero when P's model has state events (tension or a stop). */
int aj__model_has_events (const aj_params *p);
/* The branch at (t, y) (y[0] the absolute theta) and, when G is not
   NULL, the event functions there. */
unsigned aj__model_branch (const aj_params *p, double t, const double y[AJ_DIM],
                           double g[AJ__NEVENTS]);

/* What the model's last right-hand side computed of the drive at time T
   and of the geometry at angle THETA (NaN: nothing).  Rodas4's last two
   stages and the slope at a step's end are taken at the same time, and
   the next step's Jacobian at that time and state again, so that 3 of a
   step's 7 drive evaluations and 1 of its 7 angle ones are repeats. */
typedef struct
{
  double t, A[2];
  double theta, sin_dev, cos_dev;
} aj__model_memo;
/* Forget what M holds (the parameters changed). */
void aj__model_memo_clear (aj__model_memo *m);
/* aj_model_rhs and aj_model_jacobian of P, the repeats from M: the same
   values bit for bit. */
int aj__model_rhs_memo (aj__model_memo *m, const aj_params *p, double t, const double y[],
                        double dydt[]);
int aj__model_jacobian_memo (aj__model_memo *m, const aj_params *p, double t,
                             const double y[], double *dfdy, double dfdt[]);

/* Principal value of an angle in (-pi, pi]. */
double aj__wrap (double phase);

/* aj_response_orbit_at, and into *REACH a bound on the linear orbit's
   largest |theta - theta_rest| (response.c). */
int aj__response_orbit (aj_response *r, double freq, double t, double y0[AJ_DIM],
                        double *reach);
/* aj_response_summary of R as it is set up, at FREQ (response.c). */
int aj__summary_of (aj_response *r, double freq, aj_summary *s);

#endif
