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
static int duration_given = 0, theta0_given = 0;

static int
option (int c, const char *arg)
{
  switch (c)
    {
    case OPT_PERIODS: periods = aj_cli_positive (&cli, "--periods", arg); periods_given = 1; return 1;
    case OPT_DURATION:
      duration = aj_cli_positive (&cli, "--duration", arg);
      duration_given = 1;
      return 1;
    case OPT_SAMPLES:
      samples = aj_cli_count (&cli, "--samples-per-period", arg, 1, 1000000);
      samples_given = 1;
      return 1;
    case OPT_SAMPLES_TOTAL:
      samples_total = aj_cli_count (&cli, "--samples", arg, 1, 100000000);
      samples_total_given = 1;
      return 1;
    case OPT_THETA0: theta0 = aj_cli_angle (&cli, "--theta0", arg); theta0_given = 1; return 1;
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
time_grid (const aj_params *p, int step)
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
  if (status == AJ_ESUBHARMONIC)          /* say its period: aj-sim without --steady shows it */
    aj_cli_error (&cli, AJ_EXIT_FAIL, 0, "reaching the steady state: %s: %u drive periods",
                  aj_strerror (status), st->subharmonic);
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

/* Without --theta0 the run starts at theta*, the operating point; --steady
   looks for it after --theta0 too (a joint without one fails here). */
static void
start_angle (const aj_params *p)
{
  if (theta0_given && !steady)
    return;
  double theta_star;
  int status = aj_equilibrium_find (p, &theta_star);
  if (status)
    aj_cli_die (&cli, status, "finding the operating point");
  if (!theta0_given)
    theta0 = theta_star;
}

/* With --steady the steady state's pipeline, as aj-sweep's and aj-map's
   (from the start given here, not the linear orbit), whose simulation
   then prints; without it a plain simulation (no response, steady-state
   or harmonic-balance workspaces to set up).  The one that prints. */
static aj_sim *
open_simulation (const aj_params *p, aj_point **pt, aj_sim **plain)
{
  aj_steady_options so;
  aj_cli_steady_options (&cli, p, &so);
  *pt = steady ? aj_point_alloc (p, &cli.sim, &so) : NULL;
  *plain = steady ? NULL : aj_sim_alloc (p, &cli.sim);
  aj_sim *sim = steady ? (*pt ? aj_point_sim (*pt) : NULL) : *plain;
  if (sim == NULL)
    aj_cli_die (&cli, GSL_ENOMEM, "allocating");
  return sim;
}

/* Put SIM at (theta0, omega0) at t = 0 and, with --steady, on to the
   steady state; the time the printed series starts at. */
static double
start_run (aj_sim *sim, aj_point *pt, const aj_params *p, unsigned long *to_steady)
{
  double y0[AJ_DIM] = { theta0, omega0 };
  int status = aj_sim_reset (sim, 0, y0);
  if (status)
    aj_cli_die (&cli, status, "starting");
  return steady ? reach_steady (pt, p, y0, to_steady) : 0;
}

/* The printed samples: N times and their states. */
typedef struct
{
  size_t n;
  double *t, *y;
} series;

/* Integrate from T0 over the time grid of TOTAL intervals (a step's over
   --duration from 0, a periodic drive's over --periods from T0). */
static series
integrate (aj_sim *sim, const aj_params *p, int step, double t0, double total)
{
  series s;
  s.n = (size_t) llround (total) + 1;
  double period = 1 / p->freq;
  s.t = malloc (s.n * sizeof *s.t);
  s.y = malloc (s.n * AJ_DIM * sizeof *s.y);
  if (s.t == NULL || s.y == NULL)
    aj_cli_die (&cli, GSL_ENOMEM, "allocating");
  for (size_t i = 0; i < s.n; i++)
    s.t[i] = step ? duration * (double) i / (double) samples_total
                  : t0 + period * (double) i / (double) samples;
  s.t[s.n - 1] = step ? duration : t0 + period * periods;   /* the end, unrounded */
  int status = aj_sim_sample (sim, s.t[s.n - 1], s.t, s.n, s.y);
  if (status)
    aj_cli_die (&cli, status, "integrating");
  return s;
}

/* The header: the run's settings, then what the run took (its cost). */
static void
write_header (aj_sim *sim, int step, unsigned long to_steady)
{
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
}

/* A row a sample: the state and the commanded activations at its time. */
static void
write_rows (const aj_params *p, const series *s)
{
  for (size_t i = 0; i < s->n; i++)
    {
      double A[2];
      aj_drive_activation (p, s->t[i], A);
      aj_cli_field (&cli, s->t[i]);
      aj_cli_field (&cli, s->y[AJ_DIM * i] * DEG);
      aj_cli_field (&cli, s->y[AJ_DIM * i + 1] * DEG);
      aj_cli_field (&cli, A[AJ_FL]);
      aj_cli_field (&cli, A[AJ_EXT]);
      if (!isnan (cli.tau))
        {
          aj_cli_field (&cli, aj_cli_seconds (&cli, s->t[i]));
          aj_cli_field (&cli, aj_cli_hz (&cli, s->y[AJ_DIM * i + 1] * DEG));
        }
      aj_cli_end_row (&cli);
    }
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
  int step = p->drive == AJ_DRIVE_STEP;
  double total = time_grid (p, step);
  start_angle (p);
  aj_point *pt;
  aj_sim *plain, *sim = open_simulation (p, &pt, &plain);
  unsigned long to_steady = 0;
  double t0 = start_run (sim, pt, p, &to_steady);
  series s = integrate (sim, p, step, t0, total);
  write_header (sim, step, to_steady);
  write_rows (p, &s);
  free (s.t);
  free (s.y);
  aj_point_free (pt);
  aj_sim_free (plain);
  return aj_cli_finish (&cli);
}
