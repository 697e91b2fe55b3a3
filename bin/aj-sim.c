/* aj-sim: a time series of the nonlinear model under the drive. */
#include <config.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include "cli.h"

#define DEG AJ_CLI_DEG

enum { OPT_PERIODS = AJ_CLI_TOOL, OPT_SAMPLES, OPT_THETA0, OPT_OMEGA0, OPT_STEADY, OPT_DURATION,
       OPT_SAMPLES_TOTAL };

static struct aj_cli cli;

/* --help's own part (the common options follow: aj_cli_options). */
static void
describe (FILE *out)
{
  fprintf (out, "Usage: %s [OPTION]...\n"
                "Integrate the full model under the drive and print the time series\n"
                "  t theta_deg omega_deg A_fl A_ext\n"
                "(omega in degrees per unit time; A_fl, A_ext the commanded activations,\n"
                "operating point included, before the clip sigma).  The samples come\n"
                "from the integrator's dense output; its steps are not shortened to them.\n\n"
                "Run:\n"
                "      --periods P      drive periods to print (10)\n"
                "      --duration T     or the time to print, in the model's time unit\n"
                "                       (with --drive step: twice the linear 2%% settling\n"
                "                       time at the operating point, or 10 without one)\n"
                "      --samples-per-period N   output samples per period (100)\n"
                "      --samples N      with --drive step: output intervals over T (1000)\n"
                "      --theta0 DEG     initial angle (default: theta*, the operating point)\n"
                "      --omega0 DEG     initial angular velocity, degrees per unit time (0)\n"
                "      --steady         first reach the periodic steady state (as aj-sweep)\n"
                "                       and print from the next drive-period boundary\n\n", cli.prog);
}

static double periods = 10, duration = NAN, theta0 = NAN, omega0 = 0;
static long samples = 100, samples_total = 1000;
static int steady = 0, periods_given = 0, samples_given = 0, samples_total_given = 0;

static int
option (int c, const char *arg)
{
  switch (c)
    {
    case OPT_PERIODS: periods = aj_cli_positive (&cli, "--periods", arg); periods_given = 1; return 1;
    case OPT_DURATION: duration = aj_cli_positive (&cli, "--duration", arg); return 1;
    case OPT_SAMPLES:
      samples = aj_cli_count (&cli, "--samples-per-period", arg, 1, 1000000);
      samples_given = 1;
      return 1;
    case OPT_SAMPLES_TOTAL:
      samples_total = aj_cli_count (&cli, "--samples", arg, 1, 100000000);
      samples_total_given = 1;
      return 1;
    case OPT_THETA0: theta0 = aj_cli_angle (&cli, "--theta0", arg); return 1;
    case OPT_OMEGA0: omega0 = aj_cli_angle (&cli, "--omega0", arg); return 1;
    case OPT_STEADY: steady = 1; return 1;
    default: return 0;
    }
}

/* Header keys that are results, not settings. */
static const struct aj_cli_key result_keys[] = {
  { "periods_to_steady", 0 }, { "steps", 0 }, { "rhs_evals", 0 }, { NULL, 0 }
};

/* The run's time grid from the options (a step's by its duration and
   samples, a periodic drive's by periods and samples per period); the
   number of intervals. */
static double
time_grid (const aj_params *p, int step, int duration_given)
{
  if (periods_given && duration_given)
    aj_cli_usage_error (&cli, "--periods and --duration both give the run's length");
  if (step && (periods_given || samples_given || steady))
    aj_cli_usage_error (&cli, "--drive step has no period: %s", steady ? "no --steady"
                        : "--duration and --samples set its time grid");
  if (!step && samples_total_given)
    aj_cli_usage_error (&cli, "--samples is the step drive's: a periodic drive is sampled by "
                        "--samples-per-period");
  if (step && !duration_given)
    {
      /* Long enough for the linear response to settle to 2 % twice over. */
      aj_linear lin;
      aj_step_info si;
      duration = 10;
      if (aj_linear_at (p, &lin) == AJ_OK && aj_linear_step_info (&lin, &si) == AJ_OK
          && isfinite (si.settling_time) && si.settling_time > 0)
        duration = 2 * si.settling_time;
    }
  if (duration_given && !step)
    periods = duration * p->freq;
  double total = step ? (double) samples_total : periods * (double) samples;
  if (total > 1e8)
    aj_cli_usage_error (&cli, "--%s times --samples-per-period is %g rows, over 1e8",
                        duration_given ? "duration times --freq" : "periods", total);
  return total;
}

/* Reach the steady state from Y0 at t = 0 and put SIM at the first
   drive-period boundary at or after the start of the measured period (a
   transient may have been left to die for a fraction of a period), so that
   the output overlays the drive; its time, and the periods it took. */
static double
reach_steady (aj_point *pt, const aj_params *p, const double y0[AJ_DIM], unsigned long *periods_taken)
{
  aj_point_result res;
  const aj_steady *st = &res.steady;
  aj_sim *sim = aj_point_sim (pt);
  int status = aj_point_set_params (pt, p);
  if (status)
    aj_cli_die (&cli, status, "linearising");
  status = aj_point_eval (pt, p->freq, y0, AJ_POINT_STEADY, &res);
  if (status && status != AJ_EUNSTABLE)    /* an unstable orbit is printed, as before */
    aj_cli_die (&cli, status, "reaching the steady state");
  *periods_taken = st->periods;
  double period = 1 / p->freq, start = period * ceil (st->t0 / period - 1e-9);
  double y1[AJ_DIM] = { st->y0[0], st->y0[1] };
  if ((status = aj_sim_reset (sim, st->t0, st->y0))
      || (start > st->t0 && (status = aj_sim_sample (sim, start, &start, 1, y1)))
      || (status = aj_sim_reset (sim, start, y1)))
    aj_cli_die (&cli, status, "restarting at the steady state");
  return start;
}

int
main (int argc, char **argv)
{
  /* Everything but the regime thresholds: aj-sim prints no regime. */
  static const struct option longopts[] = {
    AJ_CLI_OUTPUT_LONGOPTS, AJ_CLI_TABLE_LONGOPTS, AJ_CLI_MODEL_LONGOPTS, AJ_CLI_DRIVE_LONGOPTS, AJ_CLI_FREQ_LONGOPTS,
    AJ_CLI_PHASE_LONGOPTS, AJ_CLI_OPPOINT_LONGOPTS, AJ_CLI_QUIET_LONGOPTS,
    AJ_CLI_SIM_LONGOPTS, AJ_CLI_STEADY_LONGOPTS,
    { "periods", required_argument, NULL, OPT_PERIODS },
    { "duration", required_argument, NULL, OPT_DURATION },
    { "samples-per-period", required_argument, NULL, OPT_SAMPLES },
    { "samples", required_argument, NULL, OPT_SAMPLES_TOTAL },
    { "theta0", required_argument, NULL, OPT_THETA0 },
    { "omega0", required_argument, NULL, OPT_OMEGA0 },
    { "steady", no_argument, NULL, OPT_STEADY },
    { NULL, 0, NULL, 0 }
  };
  aj_cli_init (&cli, "aj-sim");
  cli.simulates = 1;
  cli.step_drive = 1;
  cli.keys = result_keys;
  aj_cli_options (&cli, argc, argv, longopts, option, describe);
  aj_cli_ready (&cli, argc, argv);
  aj_params *p = &cli.p;
  int theta0_given = !isnan (theta0), step = p->drive == AJ_DRIVE_STEP, duration_given = !isnan (duration);
  double total = time_grid (p, step, duration_given);


  double theta_star = NAN;
  if (isnan (theta0) || steady)
    {
      int status = aj_equilibrium_find (p, &theta_star);
      if (status)
        aj_cli_die (&cli, status, "finding the operating point");
      if (isnan (theta0))
        theta0 = theta_star;
    }
  /* With --steady the steady state's pipeline, as aj-sweep's and aj-map's
     (from the start given here, not the linear orbit), whose simulation
     then prints; without it a plain simulation (no response, steady-state
     or harmonic-balance workspaces to set up). */
  aj_steady_options so;
  aj_cli_steady_options (&cli, p, &so);
  aj_point *pt = steady ? aj_point_alloc (p, &cli.sim, &so) : NULL;
  aj_sim *plain = steady ? NULL : aj_sim_alloc (p, &cli.sim);
  aj_sim *sim = steady ? (pt ? aj_point_sim (pt) : NULL) : plain;
  if (sim == NULL)
    aj_cli_die (&cli, GSL_ENOMEM, "allocating");
  double y0[AJ_DIM] = { theta0, omega0 }, t0 = 0;
  int status = aj_sim_reset (sim, 0, y0);
  if (status)
    aj_cli_die (&cli, status, "starting");
  unsigned long to_steady = 0;
  if (steady)
    t0 = reach_steady (pt, p, y0, &to_steady);

  size_t n = (size_t) llround (total) + 1;
  double period = 1 / p->freq, *times = malloc (n * sizeof *times);
  double *y = malloc (n * AJ_DIM * sizeof *y);
  if (times == NULL || y == NULL)
    aj_cli_die (&cli, GSL_ENOMEM, "allocating");
  for (size_t i = 0; i < n; i++)
    times[i] = step ? duration * (double) i / (double) samples_total
                    : t0 + period * (double) i / (double) samples;
  times[n - 1] = step ? duration : t0 + period * periods;
  if ((status = aj_sim_sample (sim, times[n - 1], times, n, y)))
    aj_cli_die (&cli, status, "integrating");

  aj_sim_stats stats;
  aj_sim_stats_get (sim, &stats);
  aj_cli_header (&cli);
  /* The time grid as it was given: a step's by its duration and samples. */
  if (step || duration_given)
    aj_cli_comment (&cli, "duration", "%.17g", duration);
  else
    aj_cli_comment (&cli, "periods", "%.17g", periods);
  if (step)
    aj_cli_comment (&cli, "samples", "%ld", samples_total);
  else
    aj_cli_comment (&cli, "samples_per_period", "%ld", samples);
  /* Without --theta0 the run starts at theta*, which the parameters fix. */
  if (theta0_given)
    aj_cli_comment (&cli, "theta0_deg", "%.17g", aj_cli_degrees (theta0));
  aj_cli_comment (&cli, "omega0_deg", "%.17g", aj_cli_degrees (omega0));
  aj_cli_comment (&cli, "steady", "%d", steady);
  if (steady)
    aj_cli_comment (&cli, "periods_to_steady", "%lu", to_steady);
  aj_cli_comment (&cli, "steps", "%lu", stats.steps);
  aj_cli_comment (&cli, "rhs_evals", "%lu", stats.rhs_evals);
  /* With --tau the time and rate in seconds follow, as last columns. */
  aj_cli_columns (&cli, isnan (cli.tau) ? "t theta_deg omega_deg A_fl A_ext"
                                         : "t theta_deg omega_deg A_fl A_ext t_s omega_deg_s");
  for (size_t i = 0; i < n; i++)
    {
      double A[2];
      aj_drive_activation (p, times[i], A);
      aj_cli_field (&cli, times[i]);
      aj_cli_field (&cli, y[AJ_DIM * i] * DEG);
      aj_cli_field (&cli, y[AJ_DIM * i + 1] * DEG);
      aj_cli_field (&cli, A[AJ_FL]);
      aj_cli_field (&cli, A[AJ_EXT]);
      if (!isnan (cli.tau))
        {
          aj_cli_field (&cli, aj_cli_seconds (&cli, times[i]));
          aj_cli_field (&cli, aj_cli_hz (&cli, y[AJ_DIM * i + 1] * DEG));
        }
      aj_cli_end_row (&cli);
    }
  free (times);
  free (y);
  aj_point_free (pt);
  aj_sim_free (plain);
  return aj_cli_finish (&cli);
}
