/* multipliers.h: comparing two pairs of Floquet multipliers (t-hb, t-cont). */
#ifndef AJ_TEST_MULTIPLIERS_H
#define AJ_TEST_MULTIPLIERS_H
#include <math.h>
#include <gsl/gsl_complex_math.h>

/* The distance between two pairs of multipliers, matched either way. */
static inline double
multiplier_gap (const gsl_complex a[2], const gsl_complex b[2])
{
  double d1 = fmax (gsl_complex_abs (gsl_complex_sub (a[0], b[0])), gsl_complex_abs (gsl_complex_sub (a[1], b[1])));
  double d2 = fmax (gsl_complex_abs (gsl_complex_sub (a[0], b[1])), gsl_complex_abs (gsl_complex_sub (a[1], b[0])));
  return fmin (d1, d2);
}
#endif
