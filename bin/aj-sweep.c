/* aj-sweep: the nonlinear steady-state response over a log frequency grid,
   beside the linear prediction for the same drive. */
#include <config.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_complex.h>
#include <gsl/gsl_errno.h>
#include "cli.h"

#define DEG AJ_CLI_DEG

enum { OPT_FMIN = AJ_CLI_TOOL, OPT_FMAX, OPT_POINTS };

static struct aj_cli cli;

/* --help's own part (the common options follow: aj_cli_options). */
static void
describe (FILE *out)
{
  fprintf (out, "Usage: %s [OPTION]...\n"
                "For each frequency, find the full model's periodic steady state (from\n"
                "the linear prediction's orbit), measure one period, and print it beside\n"
                "the linear prediction for the same drive:\n"
                "  freq p2p_deg bias_deg ext_deg fl_deg amp1_deg phase1_deg thd\n"
                "  lin_p2p_deg lin_amp1_deg lin_phase1_deg regime amp1_err dc_deg\n"
                "  lin_dc_deg amp2_deg lin_amp2_deg periods spins floquet\n"
                "Frequencies are in cycles per unit time; phases are relative to\n"
                "sin(2 pi f t + phase), continuous along the sweep; amp1_err is\n"
                "amp1/lin_amp1 - 1; dc_deg is the mean of theta - theta*; periods counts\n"
                "those integrated to reach the steady state; spins is 1 for an orbit\n"
                "through full turns (past a --spin-limit of 360 or more); floquet is\n"
                "the largest Floquet multiplier modulus.\n"
                "Each point starts on the linear prediction's orbit.  A failed point is\n"
                "a row of nan, reported on stderr; an unstable orbit (floquet > 1) is\n"
                "not the attractor: its measurement columns are nan too.  A point that\n"
                "leaves the joint's range (--spin-limit) keeps periods: those it took.\n\n"
                "Sweep:\n"
                "      --fmin F         lowest frequency (0.01)\n"
                "      --fmax F         highest frequency (100)\n"
                "      --points N       log-spaced points, inclusive (41); 1: --fmin alone\n\n",
                cli.prog);
}

#define NCOLS 20

/* The phases of the last measured row of a resumed run, so that the
   phase columns continue on the same branch as an uninterrupted run. */
static void
resumed_phases (const char *text, double *phase, double *lin_phase)
{
  const char *line = text;
  while (line && *line)
    {
      double v[NCOLS];
      int n = 0;
      const char *c = line;
      char *end;
      while (n < NCOLS && *c && *c != '\n')
        {
          v[n++] = strtod (c, &end);
          if (end == c)
            break;
          c = end;
        }
      if (n == NCOLS && !isnan (v[6]))
        *phase = v[6] / DEG, *lin_phase = v[10] / DEG;
      line = strchr (line, '\n');
      line = line ? line + 1 : NULL;
    }
}

static double freq_min = 0.01, freq_max = 100;
static long points = 41;

static int
option (int c, const char *arg)
{
  switch (c)
    {
    case OPT_FMIN: freq_min = aj_cli_positive (&cli, "--fmin", arg); return 1;
    case OPT_FMAX: freq_max = aj_cli_positive (&cli, "--fmax", arg); return 1;
    case OPT_POINTS: points = aj_cli_count (&cli, "--points", arg, 1, 1000000); return 1;
    default: return 0;
    }
}

/* Header keys that are results, not settings. */
static const struct aj_cli_key result_keys[] = { { "theta_star_deg", 0 }, { NULL, 0 } };

int
main (int argc, char **argv)
{
  /* The frequency is swept: no --freq. */
  static const struct option longopts[] = {
    AJ_CLI_OUTPUT_LONGOPTS, AJ_CLI_TABLE_LONGOPTS, AJ_CLI_MODEL_LONGOPTS, AJ_CLI_DRIVE_LONGOPTS, AJ_CLI_PHASE_LONGOPTS,
    AJ_CLI_OPPOINT_LONGOPTS, AJ_CLI_REGIME_LONGOPTS, AJ_CLI_QUIET_LONGOPTS,
    AJ_CLI_STRICT_LONGOPTS, AJ_CLI_SIM_LONGOPTS, AJ_CLI_STEADY_LONGOPTS,
    AJ_CLI_RECORD_LONGOPTS,
    { "fmin", required_argument, NULL, OPT_FMIN },
    { "fmax", required_argument, NULL, OPT_FMAX },
    { "points", required_argument, NULL, OPT_POINTS },
    { NULL, 0, NULL, 0 }
  };
  aj_cli_init (&cli, "aj-sweep");
  cli.simulates = 1;
  cli.records = 1;
  cli.keys = result_keys;
  aj_cli_options (&cli, argc, argv, longopts, option, describe);
  double fmin = freq_min, fmax = freq_max;
  if (points > 1 && fmin > fmax)
    aj_cli_usage_error (&cli, "--fmin (%g) is above --fmax (%g)", fmin, fmax);
  aj_cli_ready (&cli, argc, argv);

  aj_params p = cli.p;
  aj_steady_options so;
  aj_cli_steady_options (&cli, &p, &so);
  so.floquet = 1;
  cli.sim.cancel = aj_cli_stop_flag ();   /* a signal ends a point mid-way */
  aj_point *pt = aj_point_alloc (&p, &cli.sim, &so);
  if (pt == NULL)
    aj_cli_die (&cli, GSL_ENOMEM, "allocating");
  /* One model at every f: linearised once. */
  int status = aj_point_set_params (pt, &p);
  if (status)
    aj_cli_die (&cli, status, "linearising");
  double theta_star = aj_point_linear (pt)->theta_star;
  aj_cli_kinks_note (&cli, aj_point_linear (pt));   /* the lin_ columns */

  aj_cli_header (&cli);
  /* The grid: a run resumed or replayed with another is a different run. */
  aj_cli_comment (&cli, "fmin", "%.17g", fmin);
  aj_cli_comment (&cli, "fmax", "%.17g", fmax);
  aj_cli_comment (&cli, "points", "%ld", points);
  aj_cli_comment (&cli, "theta_star_deg", "%.17g", theta_star * DEG);
  /* With --tau the frequency in hertz follows, as a last column. */
  aj_cli_columns (&cli, isnan (cli.tau) ? "freq p2p_deg bias_deg ext_deg fl_deg amp1_deg "
                        "phase1_deg thd lin_p2p_deg lin_amp1_deg lin_phase1_deg regime amp1_err "
                        "dc_deg lin_dc_deg amp2_deg lin_amp2_deg periods spins floquet"
                        : "freq p2p_deg bias_deg ext_deg fl_deg amp1_deg phase1_deg thd "
                        "lin_p2p_deg lin_amp1_deg lin_phase1_deg regime amp1_err dc_deg "
                        "lin_dc_deg amp2_deg lin_amp2_deg periods spins floquet freq_hz");
  aj_cli_begin_records (&cli, 1, (NCOLS + 1) * 20 + 1, 1);
  double phase_prev = NAN, lin_phase_prev = NAN;
  if (cli.records_done)
    resumed_phases (cli.resumed, &phase_prev, &lin_phase_prev);
  int failed = 0;
  for (long i = (long) cli.records_done; i < points; i++)
    {
      double f = points == 1 ? fmin : fmin * pow (fmax / fmin, (double) i / (double) (points - 1));
      double row[NCOLS];
      aj_point_result res;
      const aj_response_point *lp = &res.lin;
      const aj_steady *st = &res.steady;
      const aj_harmonic *lin_h = res.lin_h;
      aj_cli_progress (&cli, (size_t) i, (size_t) points);
      status = aj_point_eval (pt, f, NULL, AJ_POINT_LINEAR | AJ_POINT_STEADY, &res);
      if (status == AJ_EINTERRUPTED)  /* no result: the row is not written */
        aj_cli_interrupted (&cli, *aj_cli_stop_flag ());
      if (status)
        {
          aj_cli_warn (&cli, "f = %g: %s", f, aj_strerror (status));
          failed = 1;
          for (int k = 0; k < NCOLS; k++)
            row[k] = NAN;
          row[0] = f;
          if (status == AJ_EUNSTABLE)
            row[NCOLS - 1] = st->floquet_max;
          if (status == AJ_ELEAVES)   /* how soon it left */
            row[NCOLS - 3] = (double) st->periods;
        }
      else
        {
          double ph = st->h[1].phase, lph = lp->phase;
          if (!isnan (phase_prev))
            ph = aj_phase_unwrap (ph, phase_prev);
          if (!isnan (lin_phase_prev))
            lph = aj_phase_unwrap (lph, lin_phase_prev);
          phase_prev = ph, lin_phase_prev = lph;
          double lin_amp1 = lin_h[1].amp;
          double v[NCOLS] = {
            f, st->p2p * DEG, st->bias * DEG, st->ext * DEG, st->fl * DEG,
            st->h[1].amp * DEG, ph * DEG, st->thd, lp->p2p * DEG, lin_amp1 * DEG, lph * DEG,
            lp->regime, lin_amp1 > 0 ? st->h[1].amp / lin_amp1 - 1 : NAN,
            (st->mean - theta_star) * DEG, lp->mean * DEG,
            so.nharm >= 2 ? st->h[2].amp * DEG : NAN, so.nharm >= 2 ? lin_h[2].amp * DEG : NAN,
            (double) st->periods, st->spins, st->floquet_max
          };
          for (int k = 0; k < NCOLS; k++)
            row[k] = v[k];
        }
      for (int k = 0; k < NCOLS; k++)
        aj_cli_field (&cli, row[k]);
      if (!isnan (cli.tau))
        aj_cli_field (&cli, aj_cli_hz (&cli, f));
      aj_cli_end_row (&cli);
      int sig = aj_cli_end_record (&cli);
      if (sig)
        aj_cli_interrupted (&cli, sig);
      if (cli.write_errno)
        break;                  /* aj_cli_finish says why */
      if (failed && cli.strict)
        aj_cli_die (&cli, status, "a point failed (--strict)");
    }
  aj_cli_progress (&cli, (size_t) points, (size_t) points);
  aj_point_free (pt);
  return aj_cli_finish (&cli);
}
