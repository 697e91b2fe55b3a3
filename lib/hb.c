/* hb.c: the periodic orbit by harmonic balance.  theta(tau), tau = w t +
   phase, is a truncated Fourier series (for continuation's period-q
   orbits, tau = (w t + phase) / q, the drive at q tau); the residual
   J theta'' - T is taken by alternating frequency-time (FFTW, plans made
   once per workspace) with the model's own torque at the samples, and
   solved by Newton with lu.c's LU (GSL's; LAPACK's for long series) on
   the analytic Jacobian (the Galerkin projection of the model's
   dT/dtheta, dT/domega at the samples), from the linear solution or a
   given series; the harmonics grow until the top ones and the
   time-domain residual are below the accuracy asked for.  Stability from
   the Floquet multipliers: the variational equation integrated along the
   series by a fourth-order Magnus method. */
#include <config.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <fftw3.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include "internal.h"
#include "lu.h"
#include "drive.h"
#include "sim.h"
#include "spectrum.h"

#define MIN_SAMPLES 8
#define START_HARMONICS 4
#define MAX_RATIO 32            /* samples per harmonic, at most */
#define MAX_PLANS 16            /* sizes MIN_SAMPLES << i */
#define FLOQUET_TOL 1e-7        /* on the monodromy's trace and determinant */
#define FLOQUET_MAX_STEPS 65536
/* The automatic method's trial (aj__steady_hb_auto): harmonics and Newton
   steps per harmonic count at most.  A smooth orbit of the default joint
   needs 7 to 10 harmonics at the tools' accuracies (1e-3 and 1e-4 deg),
   17 to 20 at 1e-10 rad (t-hb); one that needs more has kinks (an
   unevenly clipped drive), and integration is cheaper there. */
#define AUTO_HARMONICS 16
#define AUTO_NEWTON 10
/* samples per harmonic at most (a smooth orbit needs 4 or 8: more is the
   aliasing of kinks), and torque evaluations before the floquet
   multipliers at most (a smooth orbit takes 150 to 500, the integration
   of its period 1,800 and more) */
#define AUTO_RATIO 8
#define AUTO_EVALS 1500
/* ... and the orbit found is taken only within this distance of the
   linear one, relative to its size (departure): further out the
   nonlinearity may hold several stable orbits, and the one integration
   from the linear orbit reaches (the automatic method's answer before
   harmonic balance) need not be the one Newton reached.  In Fig. 4A's
   map (mu_m, f) the orbits an integration did not reach (it left the
   range) were all further than 0.4 out; 0.25 takes 87% of its balanced
   orbits. */
#define AUTO_DEPARTURE 0.25
/* ... and it is not tried where the linear orbit's residual at its
   harmonics cap (input_tail, the unevenly clipped drive's kinks) is over
   this share of the accuracy: the orbits that balanced left 0.94 to 1.9
   times it at the end, and over Figs. 3B, 3D and 4A's maps no trial
   above 0.275 succeeded, while the 661 above 0.3 failed after 640,000
   torque evaluations (Fig. 4A, f 1..100).  Measured at --accuracy 1e-3:
   at 1e-2 a few trials under it would have balanced (doc/performance.md). */
#define KINK_SHARE 0.3

struct aj_hb
{
  size_t hmax, nmax;
  fftw_plan r2c[MAX_PLANS], c2r[MAX_PLANS];
  double *buf;                  /* nmax reals, the plans' real side */
  fftw_complex *spec;           /* nmax/2 + 1, their complex side */
  double *theta, *omega, *accel, *torque, *d_theta, *d_omega, *u[2];
  fftw_complex *g_theta, *g_omega;  /* 1/N DFT of the derivatives, 0..N/2 */
  double *x, *r, *dx, *xt, *jac;    /* 2 hmax + 1, and its square */
  double *xlin;                 /* the linear solution Newton started from */
  double *sine;                 /* sin (2 pi j / nmax), j < nmax: the drive's samples */
  size_t *perm;
  aj_params p;                  /* the model of the drive samples and series */
  size_t h, n;                  /* harmonics and samples of the series */
  size_t n_drive;               /* samples the drive is sampled at (0: none) */
  unsigned q;                   /* drive periods in the series' period: the series
                                   is in tau = (w t + phase) / q (1; 2 on a
                                   branch from a period doubling) */
  int solved;
  unsigned long evals;
  unsigned long budget;         /* evals at most (0: no limit; the automatic trial's) */
  double top, tres, alias;      /* the last evaluation's criteria, rad */
  /* The variational equation's coefficients T_theta / J and T_omega / J
     at GRID uniform samples of the period (0: none), on the series GRID_X
     of GRID_H harmonics of the workspace's model: kept from the last full
     evaluation, so that a solved orbit's multipliers cost few torques. */
  double *grid_a2, *grid_a3, *grid_x;   /* 2 nmax, 2 nmax, 2 hmax + 1 */
  size_t grid, grid_h;
};

void
aj_hb_options_default (aj_hb_options *o)
{
  *o = (aj_hb_options) { .accuracy = 1e-8, .hmin = 1, .hmax = AJ_HB_MAX_HARMONICS,
                         .max_newton = 40 };
}

/* Samples for H harmonics: a power of two >= RATIO H (RATIO >= 4). */
static size_t
samples_for (size_t h, size_t ratio)
{
  size_t n = MIN_SAMPLES;
  while (n < ratio * h)
    n *= 2;
  return n;
}

static int
plan_index (size_t n)
{
  int i = 0;
  while ((size_t) MIN_SAMPLES << i < n)
    i++;
  return i;
}

/* The series' base frequency, rad per unit time: the drive's over q. */
static inline double
base_w (const aj_hb *hb)
{
  return AJ_TWO_PI * hb->p.freq / (double) hb->q;
}

aj_hb *
aj_hb_alloc (size_t hmax)
{
  if (hmax < 1 || hmax > 1u << 20)
    return NULL;
  aj_hb *hb = calloc (1, sizeof *hb);
  if (hb == NULL)
    return NULL;
  hb->hmax = hmax;
  hb->q = 1;
  /* room for the aliasing check (twice the samples) at up to 8 per harmonic */
  hb->nmax = samples_for (hmax, MAX_RATIO * 2);
  if (plan_index (hb->nmax) >= MAX_PLANS)
    {
      free (hb);
      return NULL;
    }
  size_t n = hb->nmax, m = 2 * hmax + 1;
  hb->buf = fftw_malloc (n * sizeof *hb->buf);
  hb->spec = fftw_malloc ((n / 2 + 1) * sizeof *hb->spec);
  hb->g_theta = fftw_malloc ((n / 2 + 1) * sizeof *hb->g_theta);
  hb->g_omega = fftw_malloc ((n / 2 + 1) * sizeof *hb->g_omega);
  double **arrays[] = { &hb->theta, &hb->omega, &hb->accel, &hb->torque, &hb->d_theta,
                        &hb->d_omega, &hb->u[0], &hb->u[1] };
  int ok = hb->buf && hb->spec && hb->g_theta && hb->g_omega;
  for (size_t i = 0; i < sizeof arrays / sizeof *arrays; i++)
    ok &= (*arrays[i] = malloc (n * sizeof (double))) != NULL;
  ok &= (hb->grid_a2 = malloc (2 * n * sizeof (double))) != NULL;
  ok &= (hb->grid_a3 = malloc (2 * n * sizeof (double))) != NULL;
  double **vectors[] = { &hb->x, &hb->r, &hb->dx, &hb->xt, &hb->xlin, &hb->grid_x };
  for (size_t i = 0; i < sizeof vectors / sizeof *vectors; i++)
    ok &= (*vectors[i] = calloc (m, sizeof (double))) != NULL;
  ok &= (hb->jac = malloc (m * m * sizeof *hb->jac)) != NULL;
  ok &= (hb->sine = malloc (n * sizeof *hb->sine)) != NULL;
  for (size_t j = 0; ok && j < n; j++)
    hb->sine[j] = sin (AJ_TWO_PI * (double) j / (double) n);
  ok &= (hb->perm = malloc (m * sizeof *hb->perm)) != NULL;
  if (!ok)
    {
      aj_hb_free (hb);
      return NULL;
    }
  return hb;
}

void
aj_hb_free (aj_hb *hb)
{
  if (hb == NULL)
    return;
  for (int i = 0; i < MAX_PLANS; i++)
    {
      if (hb->r2c[i])
        fftw_destroy_plan (hb->r2c[i]);
      if (hb->c2r[i])
        fftw_destroy_plan (hb->c2r[i]);
    }
  fftw_free (hb->buf);
  fftw_free (hb->spec);
  fftw_free (hb->g_theta);
  fftw_free (hb->g_omega);
  double *arrays[] = { hb->theta, hb->omega, hb->accel, hb->torque, hb->d_theta,
                       hb->d_omega, hb->u[0], hb->u[1], hb->x, hb->r, hb->dx, hb->xt, hb->jac, hb->sine, hb->xlin,
                       hb->grid_a2, hb->grid_a3, hb->grid_x };
  for (size_t i = 0; i < sizeof arrays / sizeof *arrays; i++)
    free (arrays[i]);
  free (hb->perm);
  free (hb);
}

/* ------------------------------------------------------------ transforms */

/* Run the transform of N samples (the inverse, c2r, with INVERSE) on the
   workspace's arrays: one plan pair per power of two up to nmax, made on
   first use, since most runs use a few of the sizes and planning the
   largest costs milliseconds.  FFTW's planner is not thread-safe: its
   calls are serialised with the library's others (point.c).  Without a
   plan the output is NaN, which no Newton step accepts. */
static void
transform (aj_hb *hb, size_t n, int inverse)
{
  int i = plan_index (n);
  fftw_plan *plan = inverse ? &hb->c2r[i] : &hb->r2c[i];
  if (*plan == NULL)
    {
#pragma omp critical (aj_fftw_planner)
      *plan = inverse ? fftw_plan_dft_c2r_1d ((int) n, hb->spec, hb->buf, FFTW_ESTIMATE)
                      : fftw_plan_dft_r2c_1d ((int) n, hb->buf, hb->spec, FFTW_ESTIMATE);
    }
  if (*plan != NULL)
    fftw_execute (*plan);
  else if (inverse)
    for (size_t j = 0; j < n; j++)
      hb->buf[j] = NAN;
  else
    for (size_t k = 0; k <= n / 2; k++)
      hb->spec[k][0] = hb->spec[k][1] = NAN;
}

/* Samples at tau_j = 2 pi j / N of the series X (layout of aj_hb_residual)
   differentiated D times in tau and multiplied by SCALE. */
static void
synthesise (aj_hb *hb, const double x[], int d, double scale, double out[])
{
  size_t n = hb->n, h = hb->h;
  memset (hb->spec, 0, (n / 2 + 1) * sizeof *hb->spec);
  hb->spec[0][0] = d == 0 ? scale * x[0] : 0;
  for (size_t k = 1; k <= h; k++)
    {
      /* X_k = a - i b; (i k)^d X_k; the c2r sum counts Y_k twice: Y_k = X_k / 2 */
      double re = x[2 * k - 1], im = -x[2 * k], f = 0.5 * scale;
      for (int i = 0; i < d; i++)
        {
          double t = -im * (double) k;
          im = re * (double) k, re = t;
        }
      hb->spec[k][0] = f * re, hb->spec[k][1] = f * im;
    }
  transform (hb, n, 1);
  memcpy (out, hb->buf, n * sizeof *out);
}

/* The 1/N-scaled DFT of IN[0..N-1], coefficients 0..N/2, into OUT. */
static void
analyse (aj_hb *hb, const double in[], fftw_complex *out)
{
  size_t n = hb->n;
  memcpy (hb->buf, in, n * sizeof *in);
  transform (hb, n, 0);
  for (size_t k = 0; k <= n / 2; k++)
    out[k][0] = hb->spec[k][0] / (double) n, out[k][1] = hb->spec[k][1] / (double) n;
}

/* The two-sided coefficient G_m of a real signal, m in (-N/2, N/2). */
static inline double
g_re (const fftw_complex *g, long m)
{
  return g[labs (m)][0];
}

static inline double
g_im (const fftw_complex *g, long m)
{
  return m >= 0 ? g[m][1] : -g[-m][1];
}

/* The harmonic of the product g phi in row ROW (0: mean, 2k - 1: cos k,
   2k: sin k) for phi = cos (l tau) (SINE 0, l = 0 the constant) or
   sin (l tau) (SINE 1): the Galerkin projection of a sample-wise factor,
   exact for the discrete transform while k + l <= N/2. */
static double
project (const fftw_complex *g, size_t row, long l, int sine)
{
  long k = (long) (row + 1) / 2;
  int row_sine = row > 0 && row % 2 == 0;
  if (row == 0)
    return sine ? -g_im (g, l) : g_re (g, l);
  if (!sine)
    return row_sine ? -(g_im (g, k - l) + g_im (g, k + l)) : g_re (g, k - l) + g_re (g, k + l);
  return row_sine ? g_re (g, k - l) - g_re (g, k + l) : g_im (g, k - l) - g_im (g, k + l);
}

/* The drive's clipped activations at the samples, as the model takes them
   (every drive is a function of sin (q tau): the workspace's table). */
static void
sample_drive (aj_hb *hb)
{
  if (hb->n_drive == hb->n)
    return;
  size_t stride = hb->nmax / hb->n;
  for (size_t j = 0; j < hb->n; j++)
    {
      double A[2];
      aj__drive_at_sine (&hb->p, hb->p.amplitude, hb->sine[j * stride * hb->q % hb->nmax], A);
      hb->u[0][j] = aj__clip (A[0]);
      hb->u[1][j] = aj__clip (A[1]);
    }
  hb->n_drive = hb->n;
}

static void
set_size (aj_hb *hb, size_t h, size_t n)
{
  hb->h = h;
  hb->n = n;
  sample_drive (hb);
}

/* Whether the grid kept is that of the series X (the workspace's H
   harmonics; the model is checked where it changes, check_params). */
static int
grid_holds (const aj_hb *hb, const double x[])
{
  return hb->grid > 0 && hb->grid_h == hb->h
         && memcmp (hb->grid_x, x, (2 * hb->h + 1) * sizeof *x) == 0;
}

/* The grid's G / 2 points moved to the even places of G, in place from
   the top (entry j / 2 is still the old one there); the odd places, the
   midpoints, are the caller's to fill. */
static void
spread_grid (aj_hb *hb, size_t g)
{
  for (size_t j = g; j-- > 0;)
    if (j % 2 == 0)
      hb->grid_a2[j] = hb->grid_a2[j / 2], hb->grid_a3[j] = hb->grid_a3[j / 2];
}

/* The torque's derivatives at the samples, as the variational equation's
   coefficients on the grid, for the series X.  HALVES: only the odd
   samples are new, the even ones those of the grid kept at half the
   samples (for the same X: else the grid is dropped). */
static void
keep_grid (aj_hb *hb, const double x[], int halves)
{
  size_t n = hb->n;
  double inv = 1 / hb->p.inertia, *a2 = hb->grid_a2, *a3 = hb->grid_a3;
  if (halves)
    {
      if (!(2 * hb->grid == n && grid_holds (hb, x)))
        {
          hb->grid = 0;
          return;
        }
      spread_grid (hb, n);
      for (size_t j = 1; j < n; j += 2)
        a2[j] = hb->d_theta[j] * inv, a3[j] = hb->d_omega[j] * inv;
    }
  else
    {
      for (size_t j = 0; j < n; j++)
        a2[j] = hb->d_theta[j] * inv, a3[j] = hb->d_omega[j] * inv;
      memcpy (hb->grid_x, x, (2 * hb->h + 1) * sizeof *x);
      hb->grid_h = hb->h;
    }
  hb->grid = n;
}

/* R's rows from T's coefficients G (analyse's) at the series X:
   SCALE (-STIFF k^2 x_k - 2 T_k), the inertia's term and the torque's
   (STIFF J w^2 and SCALE 1 for R itself). */
static void
residual_rows (const aj_hb *hb, const double x[], const fftw_complex *g, double stiff,
               double scale, double r[])
{
  r[0] = -scale * g[0][0];
  for (size_t k = 1; k <= hb->h; k++)
    {
      double k2 = (double) (k * k);
      r[2 * k - 1] = scale * (-stiff * k2 * x[2 * k - 1] - 2 * g[k][0]);
      r[2 * k] = scale * (-stiff * k2 * x[2 * k] + 2 * g[k][1]);
    }
}

/* R = coefficients of J theta-double-dot - T at X, and (JAC not NULL) dR/dX;
   *TRES (when not NULL) the largest |J theta-double-dot - T| at the samples.
   With EVEN (and no JAC), the torque at the even samples is EVEN[j / 2],
   known from an evaluation at half the samples. */
static void
evaluate_known (aj_hb *hb, const double x[], double r[], double *jac, double *tres,
                const double *even)
{
  const aj_params *p = &hb->p;
  size_t n = hb->n, h = hb->h, m = 2 * h + 1;
  double w = base_w (hb), jw2 = p->inertia * w * w;
  synthesise (hb, x, 0, 1, hb->theta);
  synthesise (hb, x, 1, w, hb->omega);
  for (size_t j = 0; j < n; j++)
    {
      if (even && j % 2 == 0)
        {
          hb->torque[j] = even[j / 2];
          continue;
        }
      aj_torque tq;
      double u[2] = { hb->u[0][j], hb->u[1][j] };
      aj_model_torque (p, hb->theta[j], hb->omega[j], u, &tq);
      hb->torque[j] = tq.torque, hb->d_theta[j] = tq.d_theta, hb->d_omega[j] = tq.d_omega;
      hb->evals++;
    }
  keep_grid (hb, x, even != NULL);
  if (tres)
    {
      synthesise (hb, x, 2, jw2, hb->accel);
      double worst = 0;
      for (size_t j = 0; j < n; j++)
        worst = fmax (worst, fabs (hb->accel[j] - hb->torque[j]));
      *tres = worst;
    }
  analyse (hb, hb->torque, hb->g_theta);   /* scratch: T's coefficients */
  residual_rows (hb, x, hb->g_theta, jw2, 1, r);
  if (jac == NULL)
    return;
  analyse (hb, hb->d_theta, hb->g_theta);
  analyse (hb, hb->d_omega, hb->g_omega);
  for (size_t row = 0; row < m; row++)
    {
      long k = (long) (row + 1) / 2;
      for (size_t col = 0; col < m; col++)
        {
          long l = (long) (col + 1) / 2;
          int sine = col > 0 && col % 2 == 0;
          /* d theta / d x_col = phi, d omega / d x_col = w phi' */
          double v = project (hb->g_theta, row, l, sine);
          if (l > 0)
            v += w * (double) l * (sine ? project (hb->g_omega, row, l, 0)
                                        : -project (hb->g_omega, row, l, 1));
          jac[row * m + col] = -v - (row == col && row > 0 ? jw2 * (double) (k * k) : 0);
        }
    }
}

static void
evaluate (aj_hb *hb, const double x[], double r[], double *jac, double *tres)
{
  evaluate_known (hb, x, r, jac, tres, NULL);
}

static int
check_params (aj_hb *hb, const aj_params *p)
{
  int status = aj_params_check (p, NULL);
  if (status)
    return status;
  if (memcmp (&hb->p, p, sizeof *p) != 0)
    hb->n_drive = 0, hb->grid = 0;
  hb->p = *p;
  return AJ_OK;
}

int
aj_hb_residual (aj_hb *hb, const aj_params *p, size_t nharm, const double x[],
                double r[], double *jac)
{
  if (nharm < 1 || nharm > hb->hmax)
    AJ_FAIL (GSL_EINVAL);
  int status = check_params (hb, p);
  if (status)
    return status;
  hb->solved = 0;
  set_size (hb, nharm, samples_for (nharm, 4));
  evaluate (hb, x, r, jac, NULL);
  return AJ_OK;
}

/* ----------------------------------------------------------------- solve */

/* |(a, b)|: hypot without its care for overflow (coefficients are angles). */
static inline double
amp (double a, double b)
{
  return sqrt (a * a + b * b);
}

/* |c0| + sum_k |(a_k, b_k)|: a bound on the largest |theta(t)| of a series. */
static double
series_norm (const double x[], size_t h)
{
  double s = fabs (x[0]);
  for (size_t k = 1; k <= h; k++)
    s += amp (x[2 * k - 1], x[2 * k]);
  return s;
}

static double
vec_norm (const double v[], size_t m)
{
  double s = 0;
  for (size_t i = 0; i < m; i++)
    s += v[i] * v[i];
  return sqrt (s);
}

/* The smallest dynamic stiffness |k - J (n w)^2 + i c n w| of the
   harmonics n = FROM..TO (not below DBL_MIN: it divides a residual into
   an angle). */
static double
least_stiffness (double k, double c, double inertia, double w, size_t from, size_t to)
{
  double least = INFINITY;
  for (size_t n = from; n <= to; n++)
    {
      double nw = (double) n * w;
      least = fmin (least, amp (k - inertia * nw * nw, c * nw));
    }
  return fmax (least, DBL_MIN);
}

/* What a series of H harmonics leaves unbalanced under the linear model,
   as newton's criterion measures it (hb->tres): the input torque's
   harmonics above H, from hb->g_omega as linear_start left it (the clipped
   drive's exact coefficients at its samples), summed over the period and
   taken at its largest, as an angle through the smallest dynamic
   stiffness of a harmonic in (H, 2H].  A drive clipped unevenly (its
   muscles' strengths differ) has a kink at every zero crossing; its
   coefficients fall as k^-2 and the residual as 1/H, which no series of a
   few harmonics brings under the accuracy.  When the sum of the tail's
   amplitudes is no more than ENOUGH, that bound is returned instead (a
   smooth drive's: no transform is needed to know it is small). */
static double
input_tail (aj_hb *hb, const aj_linear *lin, size_t h, double enough)
{
  size_t n = hb->n;
  if (2 * h >= n / 2)
    return 0;
  double kdyn = least_stiffness (lin->k, lin->c, lin->inertia, base_w (hb), h + 1, 2 * h);
  double bound = 0, worst = 0;
  for (size_t k = h + 1; k < n / 2; k++)
    bound += 2 * amp (hb->g_omega[k][0], hb->g_omega[k][1]);
  if (bound / kdyn <= enough)
    return bound / kdyn;
  memset (hb->spec, 0, (n / 2 + 1) * sizeof *hb->spec);
  for (size_t k = h + 1; k < n / 2; k++)
    hb->spec[k][0] = hb->g_omega[k][0], hb->spec[k][1] = hb->g_omega[k][1];
  transform (hb, n, 1);
  for (size_t j = 0; j < n; j++)
    worst = fmax (worst, fabs (hb->buf[j]));
  return worst / kdyn;
}

/* The linear solution (asymjoint(7) section 4: theta_k = sum_i H_i(j k w)
   U_i[k], as lib/response.c has it) of the drive clipped at 4 hmax samples
   into hb->x (all hmax harmonics: a start, so the aliasing does not
   matter), and in *H0 the fewest harmonics whose tail is below ACC; with
   HQ > 0, in *KINK input_tail's residual at HQ harmonics (or its bound,
   when that is under ENOUGH). */
static int
linear_start (aj_hb *hb, double acc, size_t *h0, size_t hq, double enough, double *kink)
{
  aj_linear lin;
  const aj_params *p = &hb->p;
  int status = aj_linear_at (p, &lin);
  if (status)
    return status;
  set_size (hb, hb->hmax, samples_for (hb->hmax, 4));
  size_t n = hb->n;
  double w = base_w (hb), b[2] = { lin.b[AJ_FL], lin.b[AJ_EXT] };
  double u0[2] = { aj__clip (p->op_fl), aj__clip (p->op_ext) };
  /* the input's combined torque sum_i b_i (u_i - u_i*), transformed once */
  for (size_t j = 0; j < n; j++)
    hb->torque[j] = b[0] * (hb->u[0][j] - u0[0]) + b[1] * (hb->u[1][j] - u0[1]);
  analyse (hb, hb->torque, hb->g_omega);
  memset (hb->x, 0, (2 * hb->hmax + 1) * sizeof *hb->x);
  hb->x[0] = lin.theta_star + hb->g_omega[0][0] / lin.k;
  double tail = 0;
  *h0 = hb->hmax;
  for (size_t k = hb->hmax; k >= 1; k--)
    {
      double kw = (double) k * w, dr = lin.k - lin.inertia * kw * kw, di = lin.c * kw;
      double dd = dr * dr + di * di, nr = 2 * hb->g_omega[k][0], ni = 2 * hb->g_omega[k][1];
      double xr = (nr * dr + ni * di) / dd, xi = (ni * dr - nr * di) / dd;
      hb->x[2 * k - 1] = xr, hb->x[2 * k] = -xi;
      if (tail <= acc)
        *h0 = k;
      tail += amp (xr, xi);
    }
  memcpy (hb->xlin, hb->x, (2 * hb->hmax + 1) * sizeof *hb->x);
  if (hq > 0)
    *kink = input_tail (hb, &lin, hq, enough);
  return AJ_OK;
}

/* The amplitudes of the top two harmonics of a series of H. */
static double
top_harmonics (const double x[], size_t h)
{
  double top = amp (x[2 * h - 1], x[2 * h]);
  return h >= 2 ? top + amp (x[2 * h - 3], x[2 * h - 2]) : top;
}

/* Newton at the current size from hb->x: 0 when converged, with the
   criteria of the last evaluation in hb->top and hb->tres. */
static int
newton (aj_hb *hb, const aj_hb_options *o, double acc, double tol, unsigned *steps)
{
  size_t h = hb->h, m = 2 * h + 1;
  double tres, tres_t;
  evaluate (hb, hb->x, hb->r, hb->jac, &tres);
  double rnorm = vec_norm (hb->r, m);
  int converged = 0;
  for (unsigned it = 0; it < o->max_newton && !converged; it++)
    {
      if (hb->budget && hb->evals > hb->budget)
        AJ_FAIL (AJ_ENOBALANCE);
      int sign, status;
      if ((status = aj__lu_decomp (hb->jac, m, hb->perm, &sign))
          || (status = aj__lu_solve (hb->jac, m, hb->perm, hb->r, hb->dx)))
        return status;
      double step = series_norm (hb->dx, h);
      if (!isfinite (step))
        AJ_FAIL (AJ_ENOBALANCE);
      /* Backtrack along -dx until the residual falls (Armijo, halving). */
      double lambda = 1, rnorm_t = INFINITY;
      for (int back = 0; back < 12; back++, lambda /= 2)
        {
          for (size_t i = 0; i < m; i++)
            hb->xt[i] = hb->x[i] - lambda * hb->dx[i];
          evaluate (hb, hb->xt, hb->r, hb->jac, &tres_t);
          rnorm_t = vec_norm (hb->r, m);
          if (rnorm_t <= (1 - 1e-4 * lambda) * rnorm || lambda * step <= tol)
            break;
        }
      (*steps)++;
      if (!(rnorm_t <= rnorm || lambda * step <= tol))
        AJ_FAIL (AJ_ENOBALANCE);
      memcpy (hb->x, hb->xt, m * sizeof *hb->x);
      rnorm = rnorm_t;
      tres = tres_t;
      hb->top = top_harmonics (hb->x, h);
      /* After a step of s Newton's error is of order s^2.  A count whose
         top harmonics already fail the accuracy only seeds the next: a
         tenth of them is enough. */
      converged = lambda * step <= tol
                  || (hb->top > acc / 2 && lambda == 1 && step <= 0.1 * hb->top);
    }
  if (!converged)
    AJ_FAIL (AJ_ENOBALANCE);
  /* The criteria: the top two harmonics, and the residual at the samples
     (what the series leaves unbalanced, above its harmonics) as an angle
     through the smallest dynamic stiffness |k - J (n w)^2 + i c n w| of a
     harmonic n > H, k and c the period's mean -dT/dtheta, -dT/domega. */
  double kbar = -hb->g_theta[0][0], cbar = -hb->g_omega[0][0];
  hb->tres = tres / least_stiffness (kbar, cbar, hb->p.inertia, base_w (hb), h + 1, hb->n / 2);
  return AJ_OK;
}

/* The series' tail beyond H, from the decay of its top harmonics (pairs):
   r1 / (1 - q) for a ratio q per two harmonics, which holds for a
   geometric decay and, q tending to 1 - 2p/H, for an algebraic one k^-p
   (a drive with kinks) too; the top pair itself included. */
static double
tail (const double x[], size_t h)
{
  double r1 = top_harmonics (x, h);
  if (r1 == 0 || h < 4)
    return 2 * r1;
  double r0 = amp (x[2 * h - 5], x[2 * h - 4]) + amp (x[2 * h - 7], x[2 * h - 6]);
  return r1 < r0 ? r1 / (1 - r1 / r0) : INFINITY;
}

/* What the samples miss: the residual at twice the samples, harmonics
   0..H (the aliasing of a kinked drive and of the torque's high
   harmonics), mapped to a change of the series through the Jacobian at
   the samples (hb->jac, as the last evaluation left it). */
static int
aliasing (aj_hb *hb, double *change)
{
  size_t h = hb->h, n = hb->n, m = 2 * h + 1;
  if (2 * n > hb->nmax)
    {
      *change = INFINITY;
      return AJ_OK;
    }
  /* the torque at the samples is the last evaluation's (at hb->x): only
     the midpoints are new */
  memcpy (hb->accel, hb->torque, n * sizeof *hb->accel);
  set_size (hb, h, 2 * n);
  evaluate_known (hb, hb->x, hb->r, NULL, NULL, hb->accel);
  set_size (hb, h, n);
  int sign, status;
  if ((status = aj__lu_decomp (hb->jac, m, hb->perm, &sign))
      || (status = aj__lu_solve (hb->jac, m, hb->perm, hb->r, hb->dx)))
    return status;
  *change = series_norm (hb->dx, h);
  return AJ_OK;
}

/* The next harmonic count: from the decay of the top harmonics (pairs, so
   that a series of odd harmonics alone decays too), else twice as many. */
static size_t
grow (const aj_hb *hb, double acc, size_t hmax, size_t *want)
{
  size_t h = hb->h, next = 2 * h;
  *want = next;
  if (h >= 4)
    {
      double r1 = hb->top;
      double r0 = amp (hb->x[2 * h - 5], hb->x[2 * h - 4]) + amp (hb->x[2 * h - 7], hb->x[2 * h - 6]);
      if (r0 > 0 && r1 > 0 && r1 < 0.9 * r0)
        {
          double more = 2 * log (acc / (4 * r1)) / log (r1 / r0);
          next = h + (size_t) ceil (fmin (fmax (more, 0), 1e6)) + 1;
          *want = next;
          /* at least a quarter more: an algebraic decay (a kinked drive)
             is slower than the geometric one assumed */
          size_t least = h + (h / 4 > 2 ? h / 4 : 2);
          next = next < least ? least : next > 3 * h ? 3 * h : next;
        }
    }
  return next > hmax ? hmax : next;
}

/* aj_hb_solve; QUICK (the automatic method's trial) gives up as soon as
   the harmonics needed are seen to exceed o->hmax: when the linear
   solution's tail already does, and when the decay of the top harmonics
   predicts more than twice it. */
static int
solve (aj_hb *hb, const aj_params *p, const aj_hb_options *o, aj_hb_info *info, int quick)
{
  if (!(o->accuracy > 0 && isfinite (o->accuracy)) || o->hmin < 1 || o->hmin > o->hmax
      || o->max_newton < 1 || (o->start != NULL && o->start_nharm < 1))
    AJ_FAIL (GSL_EINVAL);
  int status = check_params (hb, p);
  if (status)
    return status;
  hb->solved = 0;
  hb->evals = 0;
  hb->budget = quick ? AUTO_EVALS : 0;
  hb->alias = NAN;
  size_t hmax = o->hmax < hb->hmax ? o->hmax : hb->hmax, h;
  double acc = o->accuracy;
  if (o->start != NULL)
    {
      /* A given series (a warm start): its harmonics, as many as the
         options allow; the series grows from there as from the linear one. */
      h = o->start_nharm < o->hmin ? o->hmin : o->start_nharm > hmax ? hmax : o->start_nharm;
      size_t given = o->start_nharm < h ? o->start_nharm : h;
      memset (hb->x, 0, (2 * hb->hmax + 1) * sizeof *hb->x);
      for (size_t i = 0; i < 2 * given + 1; i++)
        if (!isfinite (hb->x[i] = o->start[i]))
          AJ_FAIL (GSL_EINVAL);
    }
  else
    {
      double kink = 0;
      if ((status = linear_start (hb, acc / 2, &h, quick ? hmax : 0, KINK_SHARE * acc, &kink)))
        return status;
      /* The trial also gives up where the drive's own tail at hmax leaves
         KINK_SHARE of the accuracy unbalanced (the criterion is acc / 2). */
      if (quick && (h > hmax || kink > KINK_SHARE * acc))
        {
          if (info)
            *info = (aj_hb_info) { .nharm = h, .evals = 0, .top = NAN, .residual = NAN,
                                   .aliasing = NAN };
          AJ_FAIL (AJ_ENOBALANCE);
        }
      /* Harmonics above the start's are dropped: the series grows from there,
         from at least START_HARMONICS when the drive moves the joint (the
         nonlinearity's first harmonics; fewer levels than growing from one). */
      if (h < START_HARMONICS && series_norm (hb->x, hb->hmax) - fabs (hb->x[0]) > acc / 2)
        h = START_HARMONICS;
      h = h < o->hmin ? o->hmin : h > hmax ? hmax : h;
    }
  memset (hb->x + 2 * h + 1, 0, 2 * (hb->hmax - h) * sizeof *hb->x);
  /* Newton to a hundredth of the accuracy: the next error is far below. */
  double tol = 1e-2 * acc;
  unsigned steps = 0, levels = 0;
  size_t ratio = 4;
  for (;;)
    {
      set_size (hb, h, samples_for (h, ratio));
      levels++;
      if ((status = newton (hb, o, acc, tol, &steps)))
        break;
      if (tail (hb->x, h) <= acc / 2 && hb->tres <= acc / 2)
        {
          /* Enough harmonics; enough samples?  If not, twice as many per
             harmonic from here on. */
          double change = INFINITY;
          if ((status = aliasing (hb, &change)))
            break;
          hb->alias = change;
          if (change <= acc / 2)
            {
              hb->solved = 1;
              break;
            }
          if (ratio >= (quick ? AUTO_RATIO : MAX_RATIO))
            {
              status = aj__fail (AJ_ENOBALANCE);
              break;
            }
          ratio *= 2;
          continue;
        }
      if (h >= hmax)
        {
          status = aj__fail (AJ_ENOBALANCE);
          break;
        }
      size_t want, next = grow (hb, acc, hmax, &want);
      if (quick && want > 2 * hmax)
        {
          status = aj__fail (AJ_ENOBALANCE);
          break;
        }
      memset (hb->x + 2 * h + 1, 0, 2 * (next - h) * sizeof *hb->x);
      h = next;
    }
  if (info)
    *info = (aj_hb_info) { .nharm = hb->h, .samples = hb->n, .newton = steps, .levels = levels,
                           .evals = hb->evals, .top = hb->top, .residual = hb->tres,
                           .aliasing = hb->alias };
  return status;
}

int
aj_hb_solve (aj_hb *hb, const aj_params *p, const aj_hb_options *o, aj_hb_info *info)
{
  return solve (hb, p, o, info, 0);
}

/* -------------------------------------------------------------- the orbit */

/* theta and its first two tau-derivatives at TAU from the series. */
static void
series_at (const aj_hb *hb, double tau, double d[3])
{
  const double *x = hb->x;
  double c1 = cos (tau), s1 = sin (tau), c = c1, s = s1;
  d[0] = x[0], d[1] = 0, d[2] = 0;
  for (size_t k = 1; k <= hb->h; k++)
    {
      double a = x[2 * k - 1], b = x[2 * k], kk = (double) k;
      d[0] += a * c + b * s;
      d[1] += kk * (b * c - a * s);
      d[2] -= kk * kk * (a * c + b * s);
      double cn = c * c1 - s * s1;
      s = s * c1 + c * s1, c = cn;
    }
}

int
aj_hb_state (const aj_hb *hb, double t, double y[AJ_DIM])
{
  if (!hb->solved)
    AJ_FAIL (GSL_EINVAL);
  double w = base_w (hb), d[3];
  series_at (hb, (AJ_TWO_PI * hb->p.freq * t + hb->p.phase) / (double) hb->q, d);
  y[0] = d[0], y[1] = w * d[1];
  return AJ_OK;
}

/* Harmonics 0..NHARM of the series' harmonics STRIDE n into H[n]. */
static void
harmonics (const aj_hb *hb, size_t nharm, size_t stride, aj_harmonic h[])
{
  for (size_t k = 0; k <= nharm; k++)
    {
      size_t ks = k * stride;
      double a = ks == 0 ? hb->x[0] : ks <= hb->h ? hb->x[2 * ks - 1] : 0;
      double b = ks >= 1 && ks <= hb->h ? hb->x[2 * ks] : 0;
      aj__harmonic_from_complex (gsl_complex_rect (a, -b), (int) k, &h[k]);
    }
}

int
aj_hb_harmonics (const aj_hb *hb, size_t nharm, aj_harmonic h[])
{
  if (!hb->solved)
    AJ_FAIL (GSL_EINVAL);
  harmonics (hb, nharm, 1, h);
  return AJ_OK;
}

/* The extremum of the series near sample J (SIGN 1 a maximum, -1 a
   minimum): Newton on theta'(tau) = 0 within the neighbouring samples. */
static double
extremum (const aj_hb *hb, size_t j, double sign)
{
  double dt = AJ_TWO_PI / (double) hb->n, t0 = dt * (double) j, tau = t0, d[3];
  double best = hb->theta[j];
  for (int i = 0; i < 30; i++)
    {
      series_at (hb, tau, d);
      if (sign * d[0] > sign * best)
        best = d[0];
      if (!(sign * d[2] < 0))
        break;                  /* no curvature to follow: keep the best seen */
      double next = tau - d[1] / d[2];
      if (!(fabs (next - t0) <= dt) || fabs (next - tau) <= 8 * DBL_EPSILON * (1 + fabs (tau)))
        {
          if (fabs (next - t0) <= dt)
            {
              series_at (hb, next, d);
              if (sign * d[0] > sign * best)
                best = d[0];
            }
          break;
        }
      tau = next;
    }
  return best;
}

/* ---------------------------------------------------------------- Floquet */

/* exp (W) of a 2 x 2 matrix, and the log of the scale taken out. */
static void
expm2 (const double wm[4], double e[4])
{
  double mu = 0.5 * (wm[0] + wm[3]), b0 = wm[0] - mu, b3 = wm[3] - mu;
  double q = b0 * b0 + wm[1] * wm[2], f0, f1;   /* B^2 = q I */
  if (q > 0)
    {
      double d = sqrt (q), ep = exp (mu + d), em = exp (mu - d);
      f0 = 0.5 * (ep + em);
      f1 = d > 1e-5 ? 0.5 * (ep - em) / d : exp (mu) * (1 + q / 6);
    }
  else
    {
      double d = sqrt (-q), em = exp (mu);
      f0 = em * cos (d);
      f1 = d > 1e-5 ? em * sin (d) / d : em * (1 + q / 6);
    }
  e[0] = f0 + f1 * b0, e[1] = f1 * wm[1], e[2] = f1 * wm[2], e[3] = f0 + f1 * b3;
}

/* theta and d theta / d tau of the series at tau_i = 2 pi i / K + DELTA,
   i < K, by one inverse transform each (K a power of two, 2 H < K <= nmax). */
static void
synthesise_shifted (aj_hb *hb, size_t k, double delta, double theta[], double dtheta[])
{
  const double *x = hb->x;
  double *out[2] = { theta, dtheta };
  for (int d = 0; d < 2; d++)
    {
      memset (hb->spec, 0, (k / 2 + 1) * sizeof *hb->spec);
      hb->spec[0][0] = d == 0 ? x[0] : 0;
      double c1 = cos (delta), s1 = sin (delta), c = c1, s = s1;
      for (size_t j = 1; j <= hb->h; j++)
        {
          /* a cos j(tau + delta) + b sin j(tau + delta) = a' cos j tau + b' sin j tau */
          double a = x[2 * j - 1], b = x[2 * j];
          double ar = a * c + b * s, br = b * c - a * s, jj = (double) j;
          if (d == 1)
            {
              double t = jj * br;
              br = -jj * ar, ar = t;
            }
          hb->spec[j][0] = 0.5 * ar, hb->spec[j][1] = -0.5 * br;
          double cn = c * c1 - s * s1;
          s = s * c1 + c * s1, c = cn;
        }
      transform (hb, k, 1);
      memcpy (out[d], hb->buf, k * sizeof *hb->buf);
    }
}

/* T_theta / J and T_omega / J on the orbit at the K points tau_i + DELTA,
   into A2[] and A3[] (which first hold theta and its tau-derivative). */
static void
variational_samples (aj_hb *hb, size_t k, double delta, double a2[], double a3[])
{
  double w = base_w (hb);
  synthesise_shifted (hb, k, delta, a2, a3);
  for (size_t i = 0; i < k; i++)
    {
      double A[2], tau = AJ_TWO_PI * (double) i / (double) k + delta;
      aj__drive_at_phase (&hb->p, hb->p.amplitude, (double) hb->q * tau, A);
      double u[2] = { aj__clip (A[0]), aj__clip (A[1]) };
      aj_torque tq;
      aj_model_torque (&hb->p, a2[i], w * a3[i], u, &tq);
      a2[i] = tq.d_theta / hb->p.inertia, a3[i] = tq.d_omega / hb->p.inertia;
    }
  hb->evals += k;
}

/* The grid of the variational equation's coefficients at G samples of
   the period for the solved series (G a power of two, 2 H < G <= 2 nmax):
   the one kept when it holds them (every G-th of its points), else G new
   torques (those of a finer grid, at the midpoints of the one kept). */
static int
ensure_grid (aj_hb *hb, size_t g)
{
  int kept = grid_holds (hb, hb->x);
  if (kept && hb->grid >= g && hb->grid % g == 0)
    return AJ_OK;
  if (kept && hb->grid * 2 == g)
    {
      /* the midpoints */
      size_t k = hb->grid;
      variational_samples (hb, k, M_PI / (double) k, hb->theta, hb->omega);
      spread_grid (hb, g);
      for (size_t j = 1; j < g; j += 2)
        hb->grid_a2[j] = hb->theta[j / 2], hb->grid_a3[j] = hb->omega[j / 2];
    }
  else
    {
      if (g > hb->nmax)
        AJ_FAIL (GSL_EINVAL);
      variational_samples (hb, g, 0, hb->grid_a2, hb->grid_a3);
      memcpy (hb->grid_x, hb->x, (2 * hb->h + 1) * sizeof *hb->x);
      hb->grid_h = hb->h;
    }
  hb->grid = g;
  return AJ_OK;
}

/* The monodromy matrix over one period from tau = 0 with K steps of the
   fourth-order Magnus method on equally spaced points (Simpson's rule
   and the commutator of the step's ends), on the grid of 2 K points or
   a finer one kept; *LOGSCALE the log of the factor kept out of M (M
   stays of order 1), *LOGDET the log of its determinant (of the method's
   M, unscaled), the sum of the steps' traces: det exp (W) = exp (tr W),
   with none of the cancellation of M's entries near a saddle.  The
   points are nested: K steps use every other point of 2 K's, so
   refining costs only the new midpoints. */
static int
monodromy (aj_hb *hb, size_t k, double m[4], double *logscale, double *logdet)
{
  int status = ensure_grid (hb, 2 * k);
  if (status)
    return status;
  size_t stride = hb->grid / (2 * k), g = hb->grid;
  const double *a2 = hb->grid_a2, *a3 = hb->grid_a3;
  double h = (double) hb->q / (hb->p.freq * (double) k), cm = h * h / 12;   /* q T / k */
  m[0] = 1, m[1] = 0, m[2] = 0, m[3] = 1;
  *logscale = 0, *logdet = 0;
  for (size_t i = 0; i < k; i++)
    {
      size_t j0 = 2 * i * stride, jm = j0 + stride, j1 = (jm + stride) % g;
      /* A = [[0, 1], [a2, a3]]: the commutator [A1, A0] and Simpson's mean */
      double c2 = a3[j1] * a2[j0] - a3[j0] * a2[j1];
      double c0 = a2[j0] - a2[j1], c1 = a3[j0] - a3[j1];
      double s2 = (a2[j0] + 4 * a2[jm] + a2[j1]) / 6, s3 = (a3[j0] + 4 * a3[jm] + a3[j1]) / 6;
      /* Magnus' series converges for h |lambda| below pi: a step longer
         than the free motion's time (a slow drive of a stiff joint) is
         taken as the exponential of the mean, exact for a frozen A and
         as contracting as it (second order; what it leaves is far below
         the multipliers' tolerance there, their modulus being tiny). */
      double rate = 0;
      size_t at[3] = { j0, jm, j1 };
      for (int q = 0; q < 3; q++)
        rate = fmax (rate, sqrt (fabs (a2[at[q]])) + fabs (a3[at[q]]));
      double cw = h * rate <= 1 ? cm : 0, om[4], e[4];
      om[0] = cw * c0, om[1] = h + cw * c1;
      om[2] = h * s2 + cw * c2, om[3] = h * s3 - cw * c0;
      *logdet += om[0] + om[3];
      expm2 (om, e);
      double n0 = e[0] * m[0] + e[1] * m[2], n1 = e[0] * m[1] + e[1] * m[3];
      double n2 = e[2] * m[0] + e[3] * m[2], n3 = e[2] * m[1] + e[3] * m[3];
      /* rescaled by a power of two (exact) when M drifts from order 1 */
      double big = fmax (fmax (fabs (n0), fabs (n1)), fmax (fabs (n2), fabs (n3)));
      int ex = 0;
      if (big > 0 && isfinite (big) && (big > 0x1p64 || big < 0x1p-64))
        frexp (big, &ex);
      m[0] = ldexp (n0, -ex), m[1] = ldexp (n1, -ex), m[2] = ldexp (n2, -ex), m[3] = ldexp (n3, -ex);
      *logscale += ex * M_LN2;
    }
  return AJ_OK;
}

/* The steps of the first pass: the series' own resolution (its samples,
   which the solve's last evaluation has already put on the grid). */
static size_t
first_steps (const aj_hb *hb)
{
  return hb->n < 32 ? 16 : hb->n / 2;
}

/* Whether a monodromy of trace TR takes its determinant from the steps'
   traces (monodromy's *LOGDET): above 2 the orbit is unstable, and M's
   entries may be far larger than their determinant, whose difference of
   products is then rounding noise. */
static int
det_from_traces (double tr)
{
  return fabs (tr) > 2;
}

/* The trace and determinant of the monodromy M scaled by exp (L); the
   determinant DET instead where det_from_traces. */
static void
trace_det (const double m[4], double l, double det, double td[2])
{
  double s = exp (l);
  td[0] = s * (m[0] + m[3]);
  td[1] = det_from_traces (td[0]) ? det : s * s * (m[0] * m[3] - m[1] * m[2]);
}

/* M (unscaled) given the determinant DET where det_from_traces, by the
   off-diagonal entry of the smaller size. */
static void
set_det (double m[4], double det)
{
  if (!det_from_traces (m[0] + m[3]))
    return;
  if (fabs (m[1]) >= fabs (m[2]) && m[1] != 0)
    m[2] = (m[0] * m[3] - det) / m[1];
  else if (m[2] != 0)
    m[1] = (m[0] * m[3] - det) / m[2];
}

/* M at K steps and M0 at K / 2 (scaled by exp (L), exp (L0)),
   Richardson-extrapolated: the method is symmetric, its error even in
   the step, so what is left is sixth order. */
static void
extrapolate (const double m[4], double l, const double m0[4], double l0, double e[4])
{
  double s = exp (l), s0 = exp (l0);
  for (int q = 0; q < 4; q++)
    e[q] = s * m[q] + (s * m[q] - s0 * m0[q]) / 15;
}

/* How far the trace and determinant A are from B: the trace relative to
   its size when above 1, the determinant relative to the larger
   multiplier's size when above 1 (at least half the trace's), so that
   the smaller one, det / mu1, moves by as little.  (Near a saddle, |tr|
   1e5 and more, an absolute test on M's determinant, rounding noise
   there, sent the steps to the cap at every such point.) */
static double
change (const double a[2], const double b[2])
{
  return fmax (fabs (a[0] - b[0]) / fmax (1, fabs (a[0])),
               fabs (a[1] - b[1]) / fmax (1, fabs (a[0]) / 2));
}

/* A and B within SCALE times FLOQUET_TOL. */
static int
settled (const double a[2], const double b[2], double scale)
{
  return change (a, b) <= scale * FLOQUET_TOL;
}

int
aj_hb_floquet (aj_hb *hb, double mono[4], unsigned long *evals)
{
  if (!hb->solved)
    AJ_FAIL (GSL_EINVAL);
  unsigned long before = hb->evals;
  /* Steps doubled until the trace and determinant (which fix the
     multipliers) settle: the finer of two passes is off by about a
     fifteenth of their difference (a fourth-order method).  From the
     third pass on, the extrapolations of the last two pairs may settle
     first: each is off by about a 63rd of their difference (sixth order),
     provided the passes show the fourth order's sixteenfold fall (at
     least eightfold: the error's leading term has taken over). */
  size_t k = first_steps (hb);
  double m0[4], m1[4], m2[4], l0 = 0, l1, l2, td0[2], td1[2], td2[2], e1[4] = { 0 };
  double det0 = 0, det1, det2, ld, edet1 = 0;   /* determinants by the steps' traces */
  int status = monodromy (hb, k, m1, &l1, &ld), passes = 1;
  if (status == AJ_OK)
    det1 = exp (ld), trace_det (m1, l1, det1, td1);
  for (; status == AJ_OK;)
    {
      if ((status = monodromy (hb, 2 * k, m2, &l2, &ld)))
        break;
      det2 = exp (ld);
      trace_det (m2, l2, det2, td2);
      k *= 2;
      passes++;
      double e2[4], te1[2], te2[2], edet2 = det2 + (det2 - det1) / 15;
      extrapolate (m2, l2, m1, l1, e2);
      int early = 0;
      if (passes >= 3)
        {
          trace_det (e1, 0, edet1, te1);
          trace_det (e2, 0, edet2, te2);
          early = change (td2, td1) <= change (td1, td0) / 8 && settled (te2, te1, 63);
        }
      memcpy (m0, m1, sizeof m0);
      memcpy (m1, m2, sizeof m1);
      memcpy (e1, e2, sizeof e1);
      memcpy (td0, td1, sizeof td0);
      memcpy (td1, td2, sizeof td1);
      l0 = l1, l1 = l2;
      det0 = det1, det1 = det2, edet1 = edet2;
      if (early || settled (td1, td0, 15) || k >= FLOQUET_MAX_STEPS || 2 * k > hb->nmax)
        break;
    }
  if (status)
    return status;
  /* With the last two (K and 2K steps) Richardson-extrapolated, the
     determinant alike. */
  extrapolate (m1, l1, m0, l0, mono);
  set_det (mono, det1 + (det1 - det0) / 15);
  if (evals)
    *evals = hb->evals - before;
  return AJ_OK;
}

/* ---------------------------------------------------------- steady state */

void
aj__hb_from_harmonics (const aj_harmonic h[], size_t nharm, double shift, double x[])
{
  /* theta_k = amp sin (k (tau - shift) + phase) = a cos k tau + b sin k tau */
  x[0] = h[0].cos_coef;
  for (size_t k = 1; k <= nharm; k++)
    {
      double phi = h[k].phase - (double) k * shift, amp = h[k].amp;
      x[2 * k - 1] = amp * sin (phi), x[2 * k] = amp * cos (phi);
    }
}

/* aj_hb_steady, QUICK as for solve. */
static int
steady (aj_hb *hb, const aj_params *p, const aj_hb_options *o, const aj_steady_options *so,
        aj_steady *out, aj_hb_info *info, int quick)
{
  if (so->nharm < 1 || so->nharm > AJ_MAX_HARMONICS)
    AJ_FAIL (GSL_EINVAL);
  aj_hb_info local;
  if (info == NULL)
    info = &local;
  aj_hb_options ho = *o;
  double start[2 * AJ_MAX_HARMONICS + 1];
  if (so->hb_start != NULL)
    {
      aj__hb_from_harmonics (so->hb_start, so->nharm, p->phase - so->phase, start);
      ho.start = start;
      ho.start_nharm = so->nharm;
    }
  int status = solve (hb, p, &ho, info, quick);
  if (status)
    return status;
  unsigned long fevals = 0;
  status = aj__hb_measure (hb, so, 0, out, &fevals);
  info->evals += fevals;
  out->newton = info->newton;
  return status;
}

int
aj__hb_measure (aj_hb *hb, const aj_steady_options *so, int coarse, aj_steady *out,
                unsigned long *evals)
{
  if (so->nharm < 1 || so->nharm > AJ_MAX_HARMONICS)
    AJ_FAIL (GSL_EINVAL);
  const aj_params *p = &hb->p;
  double mono[4];
  int status = AJ_OK;
  if (coarse)
    {
      /* one pass at the series' own resolution */
      unsigned long before = hb->evals;
      double ls, ld;
      if ((status = monodromy (hb, first_steps (hb), mono, &ls, &ld)))
        return status;
      for (int q = 0; q < 4; q++)
        mono[q] *= exp (ls);
      set_det (mono, exp (ld));
      if (evals)
        *evals = hb->evals - before;
    }
  else
    status = aj_hb_floquet (hb, mono, evals);
  if (status)
    return status;
  aj__steady_multipliers (mono, out);
  out->periods = 0;
  out->newton = 0;
  out->shot = 0;
  out->turns = 0;
  out->subharmonic = 0;         /* no integration settled on anything */
  /* The drive's harmonics n are the series' q n (a period-q orbit's
     others, its subharmonics, are not among them). */
  harmonics (hb, so->nharm, hb->q, out->h);
  /* The series is in tau = (w t + p->phase) / q; harmonics are quoted
     relative to sin (n (w t + so->phase)). */
  double shift = p->phase - so->phase;
  for (size_t k = 1; k <= so->nharm; k++)
    {
      aj_harmonic *hk = &out->h[k];
      hk->phase = aj__wrap (hk->phase + (double) k * shift);
      hk->cos_coef = hk->amp * sin (hk->phase);
      hk->sin_coef = hk->amp * cos (hk->phase);
    }
  out->nharm = so->nharm;
  /* Extrema: every local extremum of the samples refined on the series. */
  size_t n = hb->n;
  synthesise (hb, hb->x, 0, 1, hb->theta);
  double hi = -INFINITY, lo = INFINITY;
  for (size_t j = 0; j < n; j++)
    {
      double prev = hb->theta[(j + n - 1) % n], next = hb->theta[(j + 1) % n], v = hb->theta[j];
      if (v >= prev && v >= next)
        hi = fmax (hi, extremum (hb, j, 1));
      if (v <= prev && v <= next)
        lo = fmin (lo, extremum (hb, j, -1));
    }
  out->max = hi, out->min = lo;
  out->p2p = hi - lo;
  out->ext = hi - so->reference;
  out->fl = so->reference - lo;
  out->mean = hb->x[0];
  out->bias = out->mean - so->reference;
  out->thd = aj_spectrum_thd (out->h, so->nharm);
  out->spins = out->p2p >= AJ_TWO_PI;
  out->t0 = 0;
  return aj_hb_state (hb, 0, out->y0);
}

/* Continuation's access to the equations at a size of its choosing. */
int
aj__hb_eval (aj_hb *hb, const aj_params *p, size_t h, size_t n, const double x[],
             double r[], double *jac)
{
  if (h < 1 || h > hb->hmax || n < 4 * h || n > hb->nmax || n != samples_for (n, 1))
    AJ_FAIL (GSL_EINVAL);
  int status = check_params (hb, p);
  if (status)
    return status;
  hb->solved = 0;
  set_size (hb, h, n);
  evaluate (hb, x, r, jac, NULL);
  return AJ_OK;
}

int
aj__hb_adopt (aj_hb *hb, const aj_params *p, size_t h, size_t n, const double x[])
{
  if (h < 1 || h > hb->hmax || n < 4 * h || n > hb->nmax || n != samples_for (n, 1))
    AJ_FAIL (GSL_EINVAL);
  int status = check_params (hb, p);
  if (status)
    return status;
  set_size (hb, h, n);
  memcpy (hb->x, x, (2 * h + 1) * sizeof *x);
  memset (hb->x + 2 * h + 1, 0, 2 * (hb->hmax - h) * sizeof *hb->x);
  hb->solved = 1;
  return AJ_OK;
}

void
aj__hb_dfreq (aj_hb *hb, const double x[], double dr[])
{
  /* w the series' base frequency, 2 pi f / q: dw/df = 2 pi / q; the
     inertia's J w^2 gives 2 J w */
  double w = base_w (hb);
  /* dT/dw = T_omega domega/dw = T_omega dtheta/dtau at the samples (the
     last evaluation's), its coefficients into g_omega (scratch here) */
  for (size_t j = 0; j < hb->n; j++)
    hb->accel[j] = hb->d_omega[j] * hb->omega[j] / w;
  analyse (hb, hb->accel, hb->g_omega);
  residual_rows (hb, x, hb->g_omega, 2 * hb->p.inertia * w, AJ_TWO_PI / (double) hb->q, dr);
}

void
aj__hb_set_periods (aj_hb *hb, unsigned q)
{
  if (q == hb->q || q < 1)
    return;
  hb->q = q;
  hb->n_drive = 0, hb->grid = 0;
  hb->solved = 0;
}

const double *
aj__hb_series (const aj_hb *hb, size_t *h, size_t *n)
{
  *h = hb->h, *n = hb->n;
  return hb->solved ? hb->x : NULL;
}

size_t
aj__hb_samples_for (size_t h, size_t ratio)
{
  return samples_for (h, ratio);
}

int
aj_hb_steady (aj_hb *hb, const aj_params *p, const aj_hb_options *o,
              const aj_steady_options *so, aj_steady *out, aj_hb_info *info)
{
  return steady (hb, p, o, so, out, info, 0);
}

/* How far the orbit found lies from the linear one Newton started from:
   the bound series_norm puts on the largest |theta_hb(t) - theta_lin(t)|,
   relative to the linear orbit's own (its mean left out). */
static double
departure (aj_hb *hb)
{
  size_t m = 2 * hb->hmax + 1;
  for (size_t i = 0; i < m; i++)
    hb->dx[i] = (i < 2 * hb->h + 1 ? hb->x[i] : 0) - hb->xlin[i];
  double lin = series_norm (hb->xlin, hb->hmax) - fabs (hb->xlin[0]);
  return series_norm (hb->dx, hb->hmax) / fmax (lin, DBL_MIN);
}

/* aj__steady_hb, and with QUICK the automatic method's trial. */
static int
steady_sim (aj_sim *s, aj_hb *hb, const aj_steady_options *o, aj_steady *out, int quick,
            double lo, double hi)
{
  const aj_params *p = aj__sim_params (s);
  if (p == NULL)
    AJ_FAIL (GSL_EINVAL);      /* a foreign system has no model to balance */
  aj_hb_options ho;
  aj_hb_info info;
  aj_hb_options_default (&ho);
  /* rtol is half the accuracy asked of p2p (--accuracy): theta within it
     everywhere puts p2p within the accuracy. */
  ho.accuracy = fmax (aj__sim_rtol (s), 1e-14);
  if (quick)
    ho.hmax = AUTO_HARMONICS, ho.max_newton = AUTO_NEWTON;
  int status = steady (hb, p, &ho, o, out, &info, quick);
  aj__sim_count (s, info.evals);
  if (status)
    return status;
  if (quick && out->unstable)
    AJ_FAIL (AJ_EUNSTABLE);
  if (quick && departure (hb) > AUTO_DEPARTURE)
    AJ_FAIL (AJ_ENOBALANCE);
  if (quick && !(out->max <= hi && out->min >= lo))
    AJ_FAIL (AJ_ELEAVES);
  /* On the orbit at the simulation's time, as shooting leaves it. */
  double t0 = aj_sim_time (s);
  out->t0 = t0;
  if ((status = aj_hb_state (hb, t0, out->y0)))
    return status;
  return aj__sim_restart (s, t0, out->y0);
}

int
aj__steady_hb (aj_sim *s, aj_hb *hb, const aj_steady_options *o, aj_steady *out)
{
  return steady_sim (s, hb, o, out, 0, -INFINITY, INFINITY);
}

int
aj__steady_hb_auto (aj_sim *s, aj_hb *hb, const aj_steady_options *o, aj_steady *out,
                    double lo, double hi)
{
  const aj_params *p = aj__sim_params (s);
  /* Not tried where the model has kinks in the state that no series of a
     few harmonics resolves (the activation-gated force is the clipped
     activation times a force, the pull-only muscle clips the force at
     zero), nor without passive stiffness, where an orbit may advance by
     whole turns. */
  if (p == NULL || p->gating == AJ_GATING_ACTIVATION || p->muscle_force == AJ_MUSCLE_TENSION
      || p->eta_p == 0)
    AJ_FAIL (AJ_ENOBALANCE);
  return steady_sim (s, hb, o, out, 1, lo, hi);
}
