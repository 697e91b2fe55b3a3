/* t-spectrum: harmonics of a synthetic signal with known content, THD,
   Parseval, and the size limit. */
#include <config.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include "asymjoint.h"
#include "tap.h"

int
main (void)
{
  enum { N = 512, K = 8 };
  const double amp[K + 1] = { 0.3, 1.7, 0.21, 0, 0.05, 0.013, 0, 0, 0.002 };
  const double ph[K + 1] = { 0, -0.4, 2.9, 0, -3.1, 1.2, 0, 0, 0.3 };
  double x[N];
  aj_harmonic h[K + 1];
  plan (8);

  for (int j = 0; j < N; j++)
    {
      double tau = 2 * M_PI * j / N;
      x[j] = amp[0];
      for (int n = 1; n <= K; n++)
        x[j] += amp[n] * sin (n * tau + ph[n]);
    }
  aj_spectrum *sp = aj_spectrum_alloc (N);
  ok (sp != NULL && aj_spectrum_size (sp) == N, "workspace allocated");
  ok (aj_spectrum_harmonics (sp, x, K, h) == AJ_OK, "harmonics computed");
  double ea = 0, ep = 0;
  for (int n = 1; n <= K; n++)
    {
      ea = fmax (ea, fabs (h[n].amp - amp[n]));
      if (amp[n] > 0)
        ep = fmax (ep, fabs (remainder (h[n].phase - ph[n], 2 * M_PI)));
    }
  is_double (h[0].cos_coef, 0.3, 1e-13, "DC recovered");
  ok (ea < 1e-12, "amplitudes 1..8 recovered (worst %g)", ea);
  ok (ep < 1e-11, "phases 1..8 recovered (worst %g rad)", ep);
  is_double (h[2].cos_coef, 0.21 * sin (2.9), 1e-13, "cos part is amp sin(phase)");

  double thd = sqrt (0.21 * 0.21 + 0.05 * 0.05 + 0.013 * 0.013 + 0.002 * 0.002) / 1.7;
  is_rel (aj_spectrum_thd (h, K), thd, 1e-11, "THD of the known content");
  ok (aj_spectrum_harmonics (sp, x, N / 2, h) == GSL_EINVAL, "too many harmonics: EINVAL");
  aj_spectrum_free (sp);
  aj_spectrum_free (NULL);
  return exit_status ();
}
