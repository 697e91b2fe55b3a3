/* aj-bode: Bode data of the linearised joint over a log frequency grid. */
#include <config.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include "cli.h"

#define PI 3.14159265358979323846
#define DEG AJ_CLI_DEG
#define RESONANCE_POINTS 41    /* extra points across a lightly damped peak */

enum { OPT_FMIN = AJ_CLI_TOOL, OPT_FMAX, OPT_POINTS, OPT_INPUT };
enum { INPUT_DRIVE, INPUT_FL, INPUT_EXT };
static const char *const input_names[] = { "drive", "fl", "ext", NULL };

static struct aj_cli cli;

/* --help's own part (the common options follow: aj_cli_options). */
static void
describe (FILE *out)
{
  fprintf (out, "Usage: %s [OPTION]...\n"
                "Frequency response of the joint linearised about its operating point,\n"
                "one row per frequency: freq mag mag_db phase_deg rho_db regime\n"
                "lin_p2p_deg.  Frequencies are in cycles per unit (dimensionless) time.\n"
                "mag is |theta_1|/a in rad per unit activation for the drive, or |H_i|\n"
                "for --input fl|ext; phase_deg is relative to sin(2 pi f t + phase) and\n"
                "continuous along the sweep; rho_db, regime and lin_p2p_deg always\n"
                "describe the drive (all its harmonics).\n\n"
                "Sweep:\n"
                "      --fmin F         lowest frequency (default: where the magnitude is\n"
                "                       still within 0.1 %% of its DC value, or a decade\n"
                "                       below the slowest pole if that is lower)\n"
                "      --fmax F         highest frequency (default: a decade above the\n"
                "                       fastest pole)\n"
                "      --points N       exactly N log-spaced points, inclusive; 1 evaluates\n"
                "                       --fmin alone.  Without --fmin, --fmax and --points:\n"
                "                       200, and up to %d more across a resonance peak\n"
                "      --input drive|fl|ext   transfer function to report (drive)\n\n",
                cli.prog, RESONANCE_POINTS + 1);
}

static int
compare (const void *a, const void *b)
{
  double x = *(const double *) a, y = *(const double *) b;
  return (x > y) - (x < y);
}

/* The highest frequency below which |D(0)| / |D(j w)| stays within REL of 1
   (D = k - J w^2 + j c w, every input's denominator): |D|^2 / k^2 =
   1 + a W + b W^2 in W = w^2, a = (c^2 - 2 k J) / k^2, b = J^2 / k^2, leaves
   [1/(1+REL)^2, 1/(1-REL)^2] first at the smallest positive root. */
static double
flat_freq (const aj_linear *lin, double rel)
{
  double k = lin->k, J = lin->inertia, c = lin->c;
  double a = (c * c - 2 * k * J) / (k * k), b = J * J / (k * k);
  double g = a < 0 ? 1 / ((1 + rel) * (1 + rel)) : 1 / ((1 - rel) * (1 - rel));
  /* b W^2 + a W + (1 - g) = 0; the root nearest 0 on the side the curve moves */
  double q = 1 - g, disc = a * a - 4 * b * q;
  double W = disc < 0 ? -a / (2 * b) : 2 * -q / (a + (a < 0 ? -1 : 1) * sqrt (disc));
  if (!(W > 0) || !isfinite (W))
    W = sqrt (fabs (q) / b);
  return sqrt (W) / (2 * PI);
}

/* The frequency grid: log-spaced, and with an automatic range, points
   across a lightly damped resonance (at FR, NaN when there is none) so
   that the peak is resolved. */
static double *
frequency_grid (const aj_linear *lin, double fr, double fmin, double fmax, long points,
                int automatic, size_t *count)
{
  double *f = malloc ((points + RESONANCE_POINTS + 1) * sizeof *f);
  size_t n = 0;
  if (f == NULL)
    return NULL;
  for (long i = 0; i < points; i++)
    f[n++] = points == 1 ? fmin
             : fmin * pow (fmax / fmin, (double) i / (double) (points - 1));
  if (automatic && !isnan (fr))
    {
      double half = 4 * lin->zeta * fr;
      f[n++] = fr;
      for (int i = 0; i < RESONANCE_POINTS; i++)
        {
          double x = fr - half + 2 * half * i / (RESONANCE_POINTS - 1);
          if (x > fmin && x < fmax)
            f[n++] = x;
        }
    }
  qsort (f, n, sizeof *f, compare);
  size_t m = 0;
  for (size_t i = 0; i < n; i++)
    if (m == 0 || f[i] > f[m - 1] * (1 + 1e-12))
      f[m++] = f[i];
  *count = m;
  return f;
}

static double freq_min = NAN, freq_max = NAN;
static long points = 200;
static int fmin_given = 0, fmax_given = 0, points_given = 0;
static int input = INPUT_DRIVE;

static int
option (int c, const char *arg)
{
  switch (c)
    {
    case OPT_FMIN: freq_min = aj_cli_positive (&cli, "--fmin", arg); fmin_given = 1; return 1;
    case OPT_FMAX: freq_max = aj_cli_positive (&cli, "--fmax", arg); fmax_given = 1; return 1;
    case OPT_POINTS:
      points = aj_cli_count (&cli, "--points", arg, 1, 10000000);
      points_given = 1;
      return 1;
    case OPT_INPUT: input = aj_cli_choice (&cli, "--input", arg, input_names); return 1;
    default: return 0;
    }
}

/* Header keys that are results, not settings. */
static const struct aj_cli_key result_keys[] = {
  { "theta_star_deg", 0 }, { "p_rigid_deg", 0 }, { NULL, 0 }
};

/* Linearise the model: its response workspace, the summary in S (the
   resonance that the default grid resolves). */
static aj_response *
linearise (aj_summary *s)
{
  aj_response *r = aj_response_alloc (AJ_RESPONSE_SAMPLES);
  if (r == NULL)
    aj_cli_die (&cli, GSL_ENOMEM, "allocating");
  int status = aj_response_summary (r, &cli.p, s);
  if (status)
    aj_cli_die (&cli, status, "linearising");
  aj_cli_kinks_note (&cli, aj_response_linear (r));
  return r;
}

/* The range not given from the poles: from where the magnitude is still
   flat (or a decade below the slowest pole) to a decade above the fastest. */
static void
frequency_range (const aj_linear *lin)
{
  double p0 = gsl_complex_abs (lin->pole[0]), p1 = gsl_complex_abs (lin->pole[1]);
  if (!fmin_given)
    freq_min = fmin (flat_freq (lin, 1e-3), (p0 < p1 ? p0 : p1) / (2 * PI) / 10);
  if (!fmax_given)
    freq_max = points == 1 ? freq_min : (p0 > p1 ? p0 : p1) / (2 * PI) * 10;
  if (freq_min > freq_max)
    aj_cli_usage_error (&cli, "--fmin (%g) is above --fmax (%g)", freq_min, freq_max);
}

/* The header: the grid as given, the input, the operating point. */
static void
write_header (aj_response *r, const aj_linear *lin)
{
  aj_cli_header (&cli);
  /* The grid as given: without --fmin, --fmax and --points it follows
     from the poles, which the parameters above fix. */
  if (fmin_given)
    aj_cli_comment (&cli, "fmin", "%.17g", freq_min);
  if (fmax_given)
    aj_cli_comment (&cli, "fmax", "%.17g", freq_max);
  if (points_given)               /* without it the default grid (and its resonance points) */
    aj_cli_comment (&cli, "points", "%ld", points);
  aj_cli_comment (&cli, "input", "%s", input_names[input]);
  aj_cli_comment (&cli, "theta_star_deg", "%.17g", lin->theta_star * DEG);
  aj_cli_comment (&cli, "p_rigid_deg", "%.17g", aj_response_rigid_p2p (r) * DEG);
  /* With --tau the frequency in hertz follows, as a last column. */
  aj_cli_columns (&cli, isnan (cli.tau) ? "freq mag mag_db phase_deg rho_db regime lin_p2p_deg"
                       : "freq mag mag_db phase_deg rho_db regime lin_p2p_deg freq_hz");
}

/* --input fl|ext: that muscle's H_i at F instead of the drive's response,
   its phase in (-pi, pi] as the drive's. */
static void
input_response (const aj_linear *lin, double f, double *mag, double *phase)
{
  gsl_complex h = aj_linear_h (lin, input == INPUT_FL ? AJ_FL : AJ_EXT, f);
  *mag = gsl_complex_abs (h);
  *phase = gsl_complex_arg (h);
  if (*phase <= -PI)
    *phase += 2 * PI;
}

/* A row a frequency, the phase unwrapped along the grid. */
static void
write_rows (aj_response *r, const aj_linear *lin, const double freq[], size_t n)
{
  double previous = 0;
  for (size_t i = 0; i < n; i++)
    {
      aj_response_point pt;
      int status = aj_response_eval (r, freq[i], 0, NULL, &pt);
      if (status)
        aj_cli_die (&cli, status, "evaluating the response");
      double mag = pt.mag, phase = pt.phase;
      if (input != INPUT_DRIVE)
        input_response (lin, freq[i], &mag, &phase);
      if (i > 0)
        phase = aj_phase_unwrap (phase, previous);
      previous = phase;
      aj_cli_field (&cli, freq[i]);
      aj_cli_field (&cli, mag);
      aj_cli_field (&cli, 20 * log10 (mag));
      aj_cli_field (&cli, phase * DEG);
      aj_cli_field (&cli, pt.rho_db);
      aj_cli_field (&cli, pt.regime);
      aj_cli_field (&cli, pt.p2p * DEG);
      if (!isnan (cli.tau))
        aj_cli_field (&cli, aj_cli_hz (&cli, freq[i]));
      aj_cli_end_row (&cli);
    }
}

int
main (int argc, char **argv)
{
  /* The frequency is swept, and the phase moves nothing that is printed. */
  static const struct option longopts[] = {
    AJ_CLI_OUTPUT_LONGOPTS, AJ_CLI_TABLE_LONGOPTS, AJ_CLI_MODEL_LONGOPTS, AJ_CLI_DRIVE_LONGOPTS,
    AJ_CLI_OPPOINT_LONGOPTS, AJ_CLI_REGIME_LONGOPTS,
    { "fmin", required_argument, NULL, OPT_FMIN },
    { "fmax", required_argument, NULL, OPT_FMAX },
    { "points", required_argument, NULL, OPT_POINTS },
    { "input", required_argument, NULL, OPT_INPUT },
    { NULL, 0, NULL, 0 }
  };
  aj_cli_init (&cli, "aj-bode");
  cli.keys = result_keys;
  aj_cli_options (&cli, argc, argv, longopts, option, describe);
  aj_cli_ready (&cli, argc, argv);
  aj_summary summary;
  aj_response *r = linearise (&summary);
  const aj_linear *lin = aj_response_linear (r);
  frequency_range (lin);
  /* Only the default grid adds points across a resonance peak. */
  int automatic = !fmin_given && !fmax_given && !points_given;
  size_t n;
  double *freq = frequency_grid (lin, summary.resonance_freq, freq_min, freq_max, points, automatic, &n);
  if (freq == NULL)
    aj_cli_die (&cli, GSL_ENOMEM, "allocating");
  write_header (r, lin);
  write_rows (r, lin, freq, n);
  free (freq);
  aj_response_free (r);
  return aj_cli_finish (&cli);
}
