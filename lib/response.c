/* response.c: the linear prediction of theta(t) under a periodic, clipped
   drive (all harmonics), the rigid reference P_rigid, rho and the regime,
   and the operating-point summary. */
#include <config.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <fftw3.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include "internal.h"
#include "drive.h"
#include "spectrum.h"

/* With a = 0 the response is evaluated at this amplitude and scaled: the
   clipped inputs are exactly linear in a this close to the operating point. */
#define LIMIT_AMPLITUDE 1e-6
#define ORBIT_HARMONICS 128

struct aj_response
{
  size_t n;
  double *signal;              /* n samples over one period */
  double *sine;                /* sin (2 pi j / n), made once */
  double *u[2];                /* the clipped inputs over one period */
  fftw_complex *spec;          /* n/2 + 1 coefficients */
  fftw_complex *input[2];      /* DFT of the clipped inputs u_i */
  fftw_plan forward, backward; /* signal -> spec, spec -> signal */
  aj_params p;
  aj_linear lin;
  double a_eff;                /* amplitude used (a, or the limit one) */
  double scale;                /* 1, or 0 when a = 0: what is reported */
  double p_rigid_eff;          /* P_rigid at a_eff */
  int ready;
  int rigid_ready;             /* p_rigid_eff computed (on first use: a
                                  nonlinear map needs only the orbit start) */
};

aj_response *
aj_response_alloc (size_t n)
{
  if (n < 64)
    return NULL;
  aj_response *r = calloc (1, sizeof *r);
  if (r == NULL)
    return NULL;
  r->n = n;
  r->signal = fftw_malloc (n * sizeof *r->signal);
  r->sine = malloc (n * sizeof *r->sine);
  r->u[0] = malloc (n * sizeof (double));
  r->u[1] = malloc (n * sizeof (double));
  r->spec = fftw_malloc ((n / 2 + 1) * sizeof *r->spec);
  r->input[0] = fftw_malloc ((n / 2 + 1) * sizeof (fftw_complex));
  r->input[1] = fftw_malloc ((n / 2 + 1) * sizeof (fftw_complex));
  if (r->sine)
    for (size_t j = 0; j < n; j++)
      r->sine[j] = sin (AJ_TWO_PI * (double) j / (double) n);
  if (r->signal && r->sine && r->u[0] && r->u[1] && r->spec && r->input[0] && r->input[1])
    {
      r->forward = fftw_plan_dft_r2c_1d ((int) n, r->signal, r->spec, FFTW_ESTIMATE);
      r->backward = fftw_plan_dft_c2r_1d ((int) n, r->spec, r->signal, FFTW_ESTIMATE);
    }
  if (r->forward == NULL || r->backward == NULL)
    {
      aj_response_free (r);
      return NULL;
    }
  return r;
}

void
aj_response_free (aj_response *r)
{
  if (r == NULL)
    return;
  if (r->forward)
    fftw_destroy_plan (r->forward);
  if (r->backward)
    fftw_destroy_plan (r->backward);
  fftw_free (r->signal);
  free (r->sine);
  free (r->u[0]);
  free (r->u[1]);
  fftw_free (r->spec);
  fftw_free (r->input[0]);
  fftw_free (r->input[1]);
  free (r);
}

/* Peak-to-peak of a periodic sampled signal, each extremum refined by the
   parabola through it and its neighbours (error O(h^3) at a smooth peak). */
static double
refined_extremum (const double *x, size_t n, size_t i, double sign)
{
  double xm = x[(i + n - 1) % n], x0 = x[i], xp = x[(i + 1) % n];
  double curv = xm - 2 * x0 + xp;
  if (!(sign * curv < 0))
    return x0;                 /* flat or kinked: the sample is the extremum */
  double delta = 0.5 * (xm - xp) / curv;
  return x0 - 0.25 * (xm - xp) * delta;
}

static double
p2p_sampled (const double *x, size_t n)
{
  size_t imax = 0, imin = 0;
  for (size_t i = 1; i < n; i++)
    {
      if (x[i] > x[imax])
        imax = i;
      if (x[i] < x[imin])
        imin = i;
    }
  return refined_extremum (x, n, imax, 1) - refined_extremum (x, n, imin, -1);
}

/* theta's complex harmonic X_k = sum_i H_i(j k w) U_i[k], DFT-scaled. */
static gsl_complex
theta_dft (const aj_response *r, size_t k, double w)
{
  const aj_linear *lin = &r->lin;
  double kw = (double) k * w;
  double dr = lin->k - lin->inertia * kw * kw, di = lin->c * kw, dd = dr * dr + di * di;
  double nr = lin->b[AJ_FL] * r->input[AJ_FL][k][0] + lin->b[AJ_EXT] * r->input[AJ_EXT][k][0];
  double ni = lin->b[AJ_FL] * r->input[AJ_FL][k][1] + lin->b[AJ_EXT] * r->input[AJ_EXT][k][1];
  /* num / den without hypot: dd cannot overflow for a valid model */
  return gsl_complex_rect ((nr * dr + ni * di) / dd, (ni * dr - nr * di) / dd);
}

/* X_n (x = Re sum X_n e^{i n tau}) from a DFT coefficient. */
static gsl_complex
coefficient (double re, double im, size_t k, size_t n)
{
  double scale = (k == 0 ? 1.0 : 2.0) / (double) n;
  return gsl_complex_rect (scale * re, scale * im);
}

int
aj_response_setup (aj_response *r, const aj_params *p)
{
  r->ready = 0;
  if (p->drive == AJ_DRIVE_STEP)     /* no periodic response to describe */
    AJ_FAIL (GSL_EINVAL);
  int status = aj_linear_at (p, &r->lin);
  if (status)
    return status;
  r->p = *p;
  r->a_eff = p->amplitude > 0 ? p->amplitude : LIMIT_AMPLITUDE;
  r->scale = p->amplitude > 0 ? 1 : 0;

  /* Clipped inputs u_i(tau) = sigma(A_i) - sigma(A_i*) over one period;
     every drive is affine in s = sin tau: A_i = alpha_i + beta_i s. */
  size_t n = r->n, nh = n / 2 + 1;
  double u0[2] = { aj_clip (p->op_fl), aj_clip (p->op_ext) }, A0[2], A1[2];
  aj__drive_at_sine (p, r->a_eff, 0, A0);
  aj__drive_at_sine (p, r->a_eff, 1, A1);
  for (int i = 0; i < 2; i++)
    {
      double alpha = A0[i], beta = A1[i] - A0[i];
      for (size_t j = 0; j < n; j++)
        r->u[i][j] = aj__clip (alpha + beta * r->sine[j]) - u0[i];
      memcpy (r->signal, r->u[i], n * sizeof *r->signal);
      fftw_execute (r->forward);
      for (size_t k = 0; k < nh; k++)
        r->input[i][k][0] = r->spec[k][0], r->input[i][k][1] = r->spec[k][1];
    }

  r->ready = 1;
  r->rigid_ready = 0;
  return AJ_OK;
}

/* The rigid reference: no passive stiffness, no load, its own equilibrium,
   quasi-static, so theta_rigid(tau) = sum_i b_i u_i(tau) / k. */
static double
rigid_p2p (aj_response *r)
{
  if (r->rigid_ready)
    return r->p_rigid_eff;
  aj_params rigid = r->p;
  aj_linear rl;
  rigid.eta_p = rigid.gamma = 0;
  r->p_rigid_eff = 0;
  if (aj_linear_at (&rigid, &rl) == AJ_OK && (rl.b[0] != 0 || rl.b[1] != 0))
    {
      /* signal is scratch between calls */
      for (size_t j = 0; j < r->n; j++)
        r->signal[j] = (rl.b[AJ_FL] * r->u[AJ_FL][j] + rl.b[AJ_EXT] * r->u[AJ_EXT][j]) / rl.k;
      r->p_rigid_eff = p2p_sampled (r->signal, r->n);
    }
  r->rigid_ready = 1;
  return r->p_rigid_eff;
}

const aj_linear *
aj_response_linear (const aj_response *r)
{
  return &r->lin;
}

int
aj_response_input (const aj_response *r, int input, size_t nharm,
                   aj_harmonic h[])
{
  if (!r->ready || (input != AJ_FL && input != AJ_EXT) || 2 * nharm >= r->n)
    AJ_FAIL (GSL_EINVAL);
  for (size_t k = 0; k <= nharm; k++)
    {
      gsl_complex x = coefficient (r->input[input][k][0], r->input[input][k][1], k, r->n);
      aj__harmonic_from_complex (gsl_complex_mul_real (x, 1 / r->a_eff), (int) k, &h[k]);
    }
  return AJ_OK;
}

double
aj_response_rigid_p2p (aj_response *r)
{
  return r->ready ? rigid_p2p (r) * r->scale : NAN;
}

int
aj_response_eval (aj_response *r, double freq, size_t nharm, aj_harmonic h[],
                  aj_response_point *pt)
{
  if (!r->ready || (h != NULL && 2 * nharm >= r->n))
    AJ_FAIL (GSL_EINVAL);
  if (!(isfinite (freq) && freq > 0))
    AJ_FAIL (GSL_EDOM);
  size_t n = r->n, half = n / 2;
  double w = AJ_TWO_PI * freq;
  for (size_t k = 0; k < half; k++)
    {
      gsl_complex y = theta_dft (r, k, w);
      r->spec[k][0] = GSL_REAL (y), r->spec[k][1] = GSL_IMAG (y);
    }
  r->spec[half][0] = r->spec[half][1] = 0;  /* Nyquist: negligible, ambiguous */

  gsl_complex x1 = coefficient (r->spec[1][0], r->spec[1][1], 1, n);
  for (size_t k = 0; h != NULL && k <= nharm; k++)
    {
      gsl_complex x = coefficient (r->spec[k][0], r->spec[k][1], k, n);
      aj__harmonic_from_complex (gsl_complex_mul_real (x, r->scale), (int) k, &h[k]);
    }
  pt->freq = freq;
  pt->mag = gsl_complex_abs (x1) / r->a_eff;
  /* amp sin (tau + ph) = Re (amp e^{i ph} (-i) e^{i tau}): ph = arg (i X_1). */
  pt->phase = aj__wrap (gsl_complex_arg (gsl_complex_mul_imag (x1, 1)));
  pt->mean = r->spec[0][0] / (double) n * r->scale;

  fftw_execute (r->backward);   /* destroys spec; theta_j = signal_j / n */
  double p2p_eff = p2p_sampled (r->signal, n) / (double) n, rigid = rigid_p2p (r);
  pt->p2p = p2p_eff * r->scale;
  pt->rho_db = rigid > 0 ? 20 * log10 (p2p_eff / rigid) : NAN;
  pt->regime = aj_regime_classify (pt->rho_db, r->p.pass_db, r->p.stop_db);
  return AJ_OK;
}

int
aj_response_summary (aj_response *r, const aj_params *p, aj_summary *s)
{
  int status = aj_response_setup (r, p);
  if (status)
    return status;
  return aj__summary_of (r, p->freq, s);
}

int
aj__summary_of (aj_response *r, double freq, aj_summary *s)
{
  if (!r->ready)
    AJ_FAIL (GSL_EINVAL);
  const aj_linear *lin = &r->lin;
  double k = lin->k, c = lin->c, J = lin->inertia;
  s->lin = *lin;

  /* Every input shares the denominator D(jw) = k - J w^2 + j c w, so the
     drive magnitude is |B| / |D| with B = sum_i b_i U_i[1] / a. */
  gsl_complex b = gsl_complex_rect (0, 0);
  for (int i = 0; i < 2; i++)
    b = gsl_complex_add (b, gsl_complex_mul_real (
            coefficient (r->input[i][1][0], r->input[i][1][1], 1, r->n),
            lin->b[i] / r->a_eff));
  double bmag = gsl_complex_abs (b);
  s->dc_gain = bmag / k;
  /* X_1 of a sin (tau) input is -i a (x = Re sum X_n e^{i n tau}): the
     in-phase gain is -Im B, the cos (quadrature) part Re B. */
  s->b_drive = -GSL_IMAG (b);
  s->b_drive_quad = GSL_REAL (b);

  /* Half power: |D|^2 = 2 k^2, a quadratic in W = w^2 with one positive root;
     the form is chosen to avoid cancellation. */
  double q = c * c - 2 * k * J, disc = sqrt (q * q + 4 * J * J * k * k);
  double W = q > 0 ? 2 * k * k / (q + disc) : (disc - q) / (2 * J * J);
  s->bandwidth = bmag > 0 ? sqrt (W) / AJ_TWO_PI : NAN;

  if (lin->zeta < 1 / sqrt (2.0))
    {
      double wr = sqrt (k / J - c * c / (2 * J * J));
      s->resonance_freq = wr / AJ_TWO_PI;
      s->resonance_peak = bmag / hypot (k - J * wr * wr, c * wr);
    }
  else
    s->resonance_freq = s->resonance_peak = NAN;

  s->p_rigid = aj_response_rigid_p2p (r);
  return aj_response_eval (r, freq, 0, NULL, &s->at);
}

int
aj_response_orbit_start (aj_response *r, double freq, double y0[AJ_DIM])
{
  return aj_response_orbit_at (r, freq, 0, y0);
}

int
aj_response_orbit_at (aj_response *r, double freq, double t, double y0[AJ_DIM])
{
  double reach;
  if (!isfinite (t))
    AJ_FAIL (GSL_EDOM);
  return aj__response_orbit (r, freq, t, y0, &reach);
}

int
aj__response_orbit (aj_response *r, double freq, double t, double y0[AJ_DIM], double *reach)
{
  if (!r->ready)
    AJ_FAIL (GSL_EINVAL);
  if (!(isfinite (freq) && freq > 0))
    AJ_FAIL (GSL_EDOM);
  /* theta(tau) = Re sum X_k e^{i k tau} at tau = w t + phase, and its
     time derivative, w Re sum i k X_k e^{i k tau}. */
  double w = AJ_TWO_PI * freq, tau = w * t + r->p.phase, theta = 0, omega = 0;
  double c1 = cos (tau), s1 = sin (tau), c = 1, s = 0;
  /* A start, not a measurement: the first harmonics carry it (theta's fall
     off as n^-2 or faster). */
  size_t nk = r->n / 2 < ORBIT_HARMONICS ? r->n / 2 : ORBIT_HARMONICS;
  double amplitudes = 0;
  for (size_t k = 0; k < nk; k++)
    {
      gsl_complex y = theta_dft (r, k, w);
      gsl_complex x = coefficient (GSL_REAL (y), GSL_IMAG (y), k, r->n);
      theta += GSL_REAL (x) * c - GSL_IMAG (x) * s;
      amplitudes += gsl_complex_abs (x);
      omega += (double) k * w * (-GSL_REAL (x) * s - GSL_IMAG (x) * c);
      /* e^{i (k+1) tau} by rotation; the drift over n/2 terms is ~n eps */
      double cn = c * c1 - s * s1;
      s = s * c1 + c * s1, c = cn;
    }
  y0[0] = r->lin.theta_star + theta * r->scale;
  y0[1] = omega * r->scale;
  /* the harmonics' amplitudes (the mean's included) bound the deviation
     from theta* */
  *reach = fabs (r->lin.theta_star - r->p.theta_rest) + amplitudes * r->scale;
  return AJ_OK;
}
