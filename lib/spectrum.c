/* spectrum.c: harmonics of a periodic signal with FFTW (plan made once per
   workspace), and total harmonic distortion. */
#include <config.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <fftw3.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include "internal.h"
#include "spectrum.h"

struct aj_spectrum
{
  size_t n;
  double *in;
  fftw_complex *out;
  fftw_plan plan;
};

aj_spectrum *
aj_spectrum_alloc (size_t n)
{
  if (n < 4)
    return NULL;
  aj_spectrum *sp = calloc (1, sizeof *sp);
  if (sp == NULL)
    return NULL;
  sp->n = n;
  sp->in = fftw_malloc (n * sizeof *sp->in);
  sp->out = fftw_malloc ((n / 2 + 1) * sizeof *sp->out);
  if (sp->in && sp->out)
    sp->plan = fftw_plan_dft_r2c_1d ((int) n, sp->in, sp->out, FFTW_ESTIMATE);
  if (sp->plan == NULL)
    {
      aj_spectrum_free (sp);
      return NULL;
    }
  return sp;
}

void
aj_spectrum_free (aj_spectrum *sp)
{
  if (sp == NULL)
    return;
  if (sp->plan)
    fftw_destroy_plan (sp->plan);
  fftw_free (sp->in);
  fftw_free (sp->out);
  free (sp);
}

size_t
aj_spectrum_size (const aj_spectrum *sp)
{
  return sp->n;
}

void
aj__harmonic_from_complex (gsl_complex x, int n, aj_harmonic *h)
{
  /* x is X_n of x(tau) = Re sum X_n e^{i n tau}: cos part Re X, sin part -Im X. */
  h->cos_coef = GSL_REAL (x);
  h->sin_coef = n == 0 ? 0 : -GSL_IMAG (x);
  h->amp = n == 0 ? fabs (h->cos_coef) : hypot (h->cos_coef, h->sin_coef);
  h->phase = n == 0 ? 0 : aj__wrap (atan2 (h->cos_coef, h->sin_coef));
}

int
aj_spectrum_harmonics (aj_spectrum *sp, const double x[], size_t nharm,
                       aj_harmonic h[])
{
  if (2 * nharm >= sp->n)
    AJ_FAIL (GSL_EINVAL);
  memcpy (sp->in, x, sp->n * sizeof *x);
  fftw_execute (sp->plan);
  for (size_t k = 0; k <= nharm; k++)
    {
      double scale = (k == 0 ? 1.0 : 2.0) / (double) sp->n;
      gsl_complex xk = gsl_complex_rect (scale * sp->out[k][0], scale * sp->out[k][1]);
      aj__harmonic_from_complex (xk, (int) k, &h[k]);
    }
  return AJ_OK;
}

double
aj_spectrum_thd (const aj_harmonic h[], size_t nharm)
{
  double sum = 0;
  for (size_t k = 2; k <= nharm; k++)
    sum += h[k].amp * h[k].amp;
  return sqrt (sum) / h[1].amp;
}
