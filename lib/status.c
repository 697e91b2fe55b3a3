/* status.c: messages for status codes, and the single error exit. */
#include <config.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include "internal.h"

const char *
aj_strerror (int status)
{
  switch (status)
    {
    case AJ_ENOEQUIL:
      return "no stable equilibrium near the rest angle";
    case AJ_ENOTSTABLE:
      return "the operating point is not a stable equilibrium";
    case AJ_ESYNTAX:
      return "cannot parse the value";
    case AJ_ENOCONVERGE:
      return "no periodic steady state within the period cap";
    case AJ_ESPIN:
      return "no periodic steady state: the joint spins through full turns";
    case AJ_ENORELAX:
      return "never relaxed within the time cap";
    case AJ_EUNSTABLE:
      return "the periodic orbit found is unstable (a Floquet multiplier outside the unit circle)";
    case AJ_ETIMECAP:
      return "simulated-time cap reached";
    case AJ_EINTERRUPTED:
      return "interrupted";
    case AJ_ENOBALANCE:
      return "no harmonic balance within the harmonics cap (Newton failed, or the orbit needs more harmonics or samples)";
    case AJ_ELEAVES:
      return "no periodic steady state: the motion leaves the joint's range "
             "(|theta - theta_rest| over the spin limit)";
    case AJ_ESUBHARMONIC:
      return "no periodic steady state at the drive's period: the motion settles on a "
             "subharmonic orbit (its period several drive periods)";
    default:
      return gsl_strerror (status);
    }
}

const char *
aj_version (void)
{
  return PACKAGE_VERSION;
}

int
aj__fail (int status)
{
  return status;
}

double
aj__wrap (double phase)
{
  double w = remainder (phase, AJ_TWO_PI);
  return w <= -AJ_PI ? w + AJ_TWO_PI : w;
}
