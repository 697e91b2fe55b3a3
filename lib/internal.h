/* internal.h: helpers shared inside lib/, not installed. */
#ifndef AJ_INTERNAL_H
#define AJ_INTERNAL_H

#include "asymjoint.h"

#define AJ_PI 3.14159265358979323846
#define AJ_TWO_PI (2.0 * AJ_PI)

/* Every error leaves the library through here: one place for a breakpoint. */
int aj__fail (int status);
#define AJ_FAIL(status) return aj__fail (status)

/* Principal value of an angle in (-pi, pi]. */
double aj__wrap (double phase);

#endif
