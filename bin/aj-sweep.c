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

enum { OPT_FMIN = AJ_CLI_TOOL, OPT_FMAX, OPT_POINTS, OPT_SWEEP, OPT_CONTINUE, OPT_OVER,
       OPT_BRANCH_SWITCH, OPT_MAX_STEP, OPT_THREADS };

/* --sweep: every frequency from the linear orbit, or each from the orbit
   found at the one before, fmin to fmax or back. */
enum { SWEEP_NONE, SWEEP_UP, SWEEP_DOWN };
static const char *const sweep_names[] = { "none", "up", "down", NULL };

static struct aj_cli cli;

/* --help's own part (the common options follow: aj_cli_options). */
static void
describe (FILE *out)
{
  fprintf (out, "Usage: %s [OPTION]...\n"
          "For each frequency, find the full model's periodic steady state (from\n"
          "the linear prediction's orbit, or the last point's), measure one\n"
          "period, and print it beside the linear prediction for the same drive:\n"
          "  freq p2p_deg bias_deg ext_deg fl_deg amp1_deg phase1_deg thd\n"
          "  lin_p2p_deg lin_amp1_deg lin_phase1_deg regime amp1_err dc_deg\n"
          "  lin_dc_deg amp2_deg lin_amp2_deg periods spins floquet\n"
          "Frequencies are in cycles per unit time; phases are relative to\n"
          "sin(2 pi f t + phase), continuous along the sweep; amp1_err is\n"
          "amp1/lin_amp1 - 1; dc_deg is the mean of theta - theta*; periods counts\n"
          "those integrated to reach the steady state; spins is 1 for an orbit\n"
          "through full turns (past a --spin-limit of 360 or more); floquet is\n"
          "the largest Floquet multiplier modulus.\n"
          "Each point starts on the linear prediction's orbit (--sweep none), or\n"
          "on the orbit found at the frequency swept before (up: fmin to fmax,\n"
          "down: fmax to fmin, rows in that order; after a failed point, on the\n"
          "linear orbit again).  A failed point is a row of nan, reported on\n"
          "stderr; an unstable orbit (floquet > 1) is not the attractor: its\n"
          "measurement columns are nan too.  A point that leaves the joint's\n"
          "range (--spin-limit) or settles on a subharmonic orbit (an orbit of\n"
          "several drive periods) keeps periods: those it took.\n\n"
          "Sweep:\n"
          "      --fmin F         lowest frequency (0.01)\n"
          "      --fmax F         highest frequency (100)\n"
          "      --points N       log-spaced points, inclusive (41); 1: --fmin alone\n"
          "      --sweep none|up|down  start each point from the linear orbit, or\n"
          "                       sweep slowly up or down, each point from the\n"
          "                       last one's orbit (hysteresis) (none)\n\n"
          "Branches (the rows then follow branches of periodic orbits, stable and\n"
          "unstable, a blank line between branches, with the columns branch, stable\n"
          "(1: every Floquet multiplier inside the unit circle) and event (-, LP a\n"
          "fold, BP a branch point, PD period doubling, NS a torus; on its own row at\n"
          "the located value) at the end; the --points grid's steady states seed\n"
          "branches the range's ends do not reach):\n"
          "      --continue       continuation of the harmonic-balance orbit over f\n"
          "      --over NAME:MIN:MAX  over a parameter of aj-map's axes instead, at\n"
          "                       --fmin (its first column is then NAME)\n"
          "      --branch-switch yes|no  follow the crossing branch at each BP and\n"
          "                       the period-2 branch at each PD (yes)\n"
          "      --max-step DS    largest step along a branch (0.05)\n"
          "      --threads N      two branches at a time from 2 threads, or 0 for as\n"
          "                       many as OpenMP offers (OMP_NUM_THREADS, else the\n"
          "                       cores); the rows are the same (0)\n\n",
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
/* Continuation: over which parameter, where, how. */
static int continuing, branch_switch = 1;
static char over_name[64] = "freq";
static double over_min = NAN, over_max = NAN, max_step = 0.05;
static int threads = 0, threads_given = 0;

/* --over NAME:MIN:MAX, NAME a model parameter aj-map's axes take. */
static void
parse_over (const char *arg)
{
  const char *c1 = strchr (arg, ':'), *c2 = c1 ? strchr (c1 + 1, ':') : NULL;
  if (c2 == NULL || c1 == arg || (size_t) (c1 - arg) >= sizeof over_name)
    aj_cli_usage_error (&cli, "--over wants NAME:MIN:MAX, not '%s'", arg);
  memcpy (over_name, arg, (size_t) (c1 - arg));
  over_name[c1 - arg] = 0;
  int known = 0;
  for (int i = 0; aj_axis_names[i]; i++)
    known |= strcmp (aj_axis_names[i], over_name) == 0;
  if (!known)
    aj_cli_usage_error (&cli, "--over: no parameter '%s' (eta_a eta_fl eta_ext eta_eff eta_p mu_j "
                        "mu_m gamma inertia lmin freq amplitude)", over_name);
  char lo[64], hi[64];
  size_t n1 = (size_t) (c2 - c1 - 1);
  if (n1 >= sizeof lo || strlen (c2 + 1) >= sizeof hi)
    aj_cli_usage_error (&cli, "--over: '%s' is too long", arg);
  memcpy (lo, c1 + 1, n1);
  lo[n1] = 0;
  strcpy (hi, c2 + 1);
  over_min = aj_cli_double (&cli, "--over", lo);
  over_max = aj_cli_double (&cli, "--over", hi);
  if (!(over_min < over_max))
    aj_cli_usage_error (&cli, "--over: MIN (%g) must be below MAX (%g)", over_min, over_max);
}

static const char *const yes_no[] = { "yes", "no", NULL };
static int sweep = SWEEP_NONE;

static int
option (int c, const char *arg)
{
  switch (c)
    {
    case OPT_FMIN: freq_min = aj_cli_positive (&cli, "--fmin", arg); return 1;
    case OPT_FMAX: freq_max = aj_cli_positive (&cli, "--fmax", arg); return 1;
    case OPT_POINTS: points = aj_cli_count (&cli, "--points", arg, 1, 1000000); return 1;
    case OPT_CONTINUE: continuing = 1; return 1;
    case OPT_OVER: parse_over (arg); return 1;
    case OPT_BRANCH_SWITCH:
      branch_switch = aj_cli_choice (&cli, "--branch-switch", arg, yes_no) == 0;
      return 1;
    case OPT_MAX_STEP: max_step = aj_cli_positive (&cli, "--max-step", arg); return 1;
    case OPT_THREADS:
      threads = (int) aj_cli_count (&cli, "--threads", arg, 0, AJ_MAP_THREADS_MAX);
      threads_given = 1;
      return 1;
    case OPT_SWEEP: sweep = aj_cli_choice (&cli, "--sweep", arg, sweep_names); return 1;
    default: return 0;
    }
}

/* The row of a steady state beside its linear prediction at F, the
   phases unwrapped along the previous row's (*PHASE, *LIN_PHASE, NaN at
   a start). */
static void
measured_row (const aj_point_result *res, double f, double theta_star, size_t nharm,
              double *phase, double *lin_phase, double v[NCOLS])
{
  const aj_response_point *lp = &res->lin;
  const aj_steady *st = &res->steady;
  const aj_harmonic *lin_h = res->lin_h;
  double ph = st->h[1].phase, lph = lp->phase;
  if (!isnan (*phase))
    ph = aj_phase_unwrap (ph, *phase);
  if (!isnan (*lin_phase))
    lph = aj_phase_unwrap (lph, *lin_phase);
  *phase = ph, *lin_phase = lph;
  double lin_amp1 = lin_h[1].amp;
  double row[NCOLS] = {
    f, st->p2p * DEG, st->bias * DEG, st->ext * DEG, st->fl * DEG,
    st->h[1].amp * DEG, ph * DEG, st->thd, lp->p2p * DEG, lin_amp1 * DEG, lph * DEG,
    lp->regime, lin_amp1 > 0 ? st->h[1].amp / lin_amp1 - 1 : NAN,
    (st->mean - theta_star) * DEG, lp->mean * DEG,
    nharm >= 2 ? st->h[2].amp * DEG : NAN, nharm >= 2 ? lin_h[2].amp * DEG : NAN,
    (double) st->periods, st->spins, st->floquet_max
  };
  memcpy (v, row, sizeof row);
}

/* The I-th of N grid values over [LO, HI]: log-spaced over a decade or
   more of positive values (as the continuation's steps), else even. */
static double
grid_value (double lo, double hi, long i, long n)
{
  if (n == 1)
    return lo;
  double q = (double) i / (double) (n - 1);
  return lo > 0 && hi >= 10 * lo ? lo * pow (hi / lo, q) : lo + q * (hi - lo);
}

/* P with the continued parameter at V (freq: the point's frequency). */
static void
at_value (aj_params *p, double v)
{
  if (aj_params_set (p, over_name, v) != AJ_OK)
    aj_cli_die (&cli, GSL_EDOM, "setting the continued parameter");
}

/* Seeds: the attractors a sweep from the linear orbit finds on the
   --points grid over [LO, HI] (harmonics to 32: Newton's start). */
static int
seed_branches (aj_cont *c, const aj_params *p, const aj_steady_options *so, double lo, double hi)
{
  int is_freq = strcmp (over_name, "freq") == 0;
  aj_steady_options seed_o = *so;
  seed_o.nharm = 32;
  seed_o.phase = p->phase;
  aj_point *sp = aj_point_alloc (p, &cli.sim, &seed_o);
  if (sp == NULL)
    aj_cli_die (&cli, GSL_ENOMEM, "allocating");
  int status = aj_point_set_params (sp, p);
  for (long i = 0; i < points && status == AJ_OK; i++)
    {
      double v = grid_value (lo, hi, i, points);
      aj_params q = *p;
      at_value (&q, v);
      if (!is_freq && (status = aj_point_set_params (sp, &q)))
        break;
      aj_point_result res;
      aj_cli_progress (&cli, (size_t) i, (size_t) points + 1);
      int st = aj_point_eval (sp, q.freq, NULL, AJ_POINT_STEADY, &res);
      if (st == AJ_EINTERRUPTED)
        aj_cli_interrupted (&cli, *aj_cli_stop_flag ());
      if (st == AJ_OK && !res.steady.spins)
        status = aj_cont_seed (c, v, res.steady.h, res.steady.nharm);
    }
  aj_point_free (sp);
  return status;
}

/* --continue: every branch over the parameter, one row a point (and an
   event's row at its located value), a blank line between branches. */
static void
continuation (aj_point *pt, const aj_params *p, const aj_steady_options *so, double theta_star)
{
  int is_freq = strcmp (over_name, "freq") == 0;
  aj_cont_options co;
  aj_cont_options_default (&co);
  co.param = over_name;
  co.min = over_min, co.max = over_max;
  co.accuracy = fmax (cli.sim.rtol, 1e-14);   /* as --method hb: half of p2p's */
  co.spin_limit = so->spin_limit;
  co.branch_switch = branch_switch;
  co.ds_max = max_step;
  co.ds = fmin (co.ds, max_step);
  co.ds_min = fmin (co.ds_min, co.ds);
  co.threads = threads;
  aj_cont *c = aj_cont_alloc (AJ_HB_MAX_HARMONICS);
  if (c == NULL)
    aj_cli_die (&cli, GSL_ENOMEM, "allocating");
  int status = seed_branches (c, p, so, co.min, co.max);
  if (status == AJ_OK)
    status = aj_cont_run (c, p, &co, so);
  aj_cli_progress (&cli, (size_t) points + 1, (size_t) points + 1);
  if (status)
    aj_cli_die (&cli, status, "continuing");
  /* (over freq the point keeps the linearisation main made) */
  for (size_t b = 0; b < aj_cont_branches (c); b++)
    {
      const aj_cont_branch *br = aj_cont_branch_get (c, b);
      if (b > 0)
        aj_cli_blank_line (&cli);
      const aj_cont_point *first = aj_cont_get (c, br->first);
      char period[32] = "";
      if (br->period > 1)
        snprintf (period, sizeof period, ", period %uT", br->period);
      aj_cli_comment (&cli, "branch", "%u from %s%s, %s %g to %g: %s; %zu points, %zu events",
                      first->branch, aj_branch_start_names[br->start], period, over_name,
                      br->value, br->value_end, aj_branch_end_names[br->end], br->count,
                      br->events);
      double phase = NAN, lin_phase = NAN;
      for (size_t i = br->first; i < br->first + br->count; i++)
        {
          const aj_cont_point *cp = aj_cont_get (c, i);
          aj_params q = *p;
          at_value (&q, cp->value);
          if (!is_freq && (status = aj_point_set_params (pt, &q)))
            aj_cli_die (&cli, status, "linearising");
          aj_point_result res;
          if ((status = aj_point_eval (pt, q.freq, NULL, AJ_POINT_LINEAR, &res)))
            aj_cli_die (&cli, status, "the linear prediction");
          res.steady = cp->steady;
          double row[NCOLS];
          measured_row (&res, cp->value, theta_star, so->nharm, &phase, &lin_phase, row);
          for (int k = 0; k < NCOLS; k++)
            aj_cli_field (&cli, row[k]);
          if (!isnan (cli.tau))
            aj_cli_field (&cli, aj_cli_hz (&cli, q.freq));
          aj_cli_field (&cli, cp->branch);
          aj_cli_field (&cli, cp->stable);
          aj_cli_field_text (&cli, aj_event_names[cp->event]);
          aj_cli_end_row (&cli);
          int sig = aj_cli_end_record (&cli);
          if (sig)
            aj_cli_interrupted (&cli, sig);
          if (cli.write_errno)
            break;
        }
    }
  aj_cont_free (c);
}

/* The sweep's and the continuation's options together. */
static void
check_options (void)
{
  if (points > 1 && freq_min > freq_max)
    aj_cli_usage_error (&cli, "--fmin (%g) is above --fmax (%g)", freq_min, freq_max);
  if (!continuing && (!isnan (over_min) || !branch_switch || max_step != 0.05 || threads_given))
    aj_cli_usage_error (&cli, "--over, --branch-switch, --max-step and --threads need --continue");
  if (continuing && sweep != SWEEP_NONE)
    aj_cli_usage_error (&cli, "--continue and --sweep exclude each other");
  if (continuing && cli.resume)
    aj_cli_usage_error (&cli, "--continue cannot --resume (a run of branches is one record)");
  if (continuing && isnan (over_min))
    {
      if (!(freq_min < freq_max))
        aj_cli_usage_error (&cli, "--continue over freq needs --fmin below --fmax");
      over_min = freq_min, over_max = freq_max;
    }
}

/* The sweep: one row a frequency, in the order swept. */
static void
sweep_rows (aj_point *pt, const aj_steady_options *so, double theta_star)
{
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
  int failed = 0, status;
  double fmin = freq_min, fmax = freq_max;
  /* A sweep's start is the orbit of the row before: a resumed sweep finds
     the rows already written again (unprinted) to reach it. */
  unsigned what = AJ_POINT_LINEAR | AJ_POINT_STEADY | (sweep != SWEEP_NONE ? AJ_POINT_FOLLOW : 0);
  for (long i = sweep != SWEEP_NONE ? 0 : (long) cli.records_done; i < points; i++)
    {
      long j = sweep == SWEEP_DOWN ? points - 1 - i : i;   /* the grid's index */
      double f = points == 1 ? fmin : fmin * pow (fmax / fmin, (double) j / (double) (points - 1));
      double row[NCOLS];
      aj_point_result res;
      const aj_steady *st = &res.steady;
      aj_cli_progress (&cli, (size_t) i, (size_t) points);
      status = aj_point_eval (pt, f, NULL, what, &res);
      if (status == AJ_EINTERRUPTED)  /* no result: the row is not written */
        aj_cli_interrupted (&cli, *aj_cli_stop_flag ());
      if (i < (long) cli.records_done)
        continue;               /* written before --resume: only its orbit is wanted */
      if (status)
        {
          if (status == AJ_ESUBHARMONIC)
            aj_cli_warn (&cli, "f = %g: %s: %u drive periods", f, aj_strerror (status),
                         st->subharmonic);
          else
            aj_cli_warn (&cli, "f = %g: %s", f, aj_strerror (status));
          failed = 1;
          for (int k = 0; k < NCOLS; k++)
            row[k] = NAN;
          row[0] = f;
          if (status == AJ_EUNSTABLE)
            row[NCOLS - 1] = st->floquet_max;
          if (status == AJ_ELEAVES || status == AJ_ESUBHARMONIC)   /* how soon it knew */
            row[NCOLS - 3] = (double) st->periods;
        }
      else
        measured_row (&res, f, theta_star, so->nharm, &phase_prev, &lin_phase_prev, row);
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
    { "continue", no_argument, NULL, OPT_CONTINUE },
    { "over", required_argument, NULL, OPT_OVER },
    { "branch-switch", required_argument, NULL, OPT_BRANCH_SWITCH },
    { "max-step", required_argument, NULL, OPT_MAX_STEP },
    { "threads", required_argument, NULL, OPT_THREADS },
    { "sweep", required_argument, NULL, OPT_SWEEP },
    { NULL, 0, NULL, 0 }
  };
  aj_cli_init (&cli, "aj-sweep");
  cli.simulates = 1;
  cli.records = 1;
  cli.keys = result_keys;
  aj_cli_options (&cli, argc, argv, longopts, option, describe);
  check_options ();
  double fmin = freq_min, fmax = freq_max;
  aj_cli_ready (&cli, argc, argv);

  aj_params p = cli.p;
  if (continuing && strcmp (over_name, "freq") != 0)
    p.freq = fmin;              /* --over continues at --fmin */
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
  if (continuing)
    {
      aj_cli_comment (&cli, "continue", "%s:%.17g:%.17g", over_name, over_min, over_max);
      aj_cli_comment (&cli, "branch_switch", "%s", yes_no[!branch_switch]);
      aj_cli_comment (&cli, "max_step", "%.17g", max_step);
    }
  aj_cli_comment (&cli, "sweep", "%s", sweep_names[sweep]);
  aj_cli_comment (&cli, "theta_star_deg", "%.17g", theta_star * DEG);
  if (continuing)
    {
      /* the continued parameter first, and what a row is at the end */
      char names[512];
      snprintf (names, sizeof names, "%s p2p_deg bias_deg ext_deg fl_deg amp1_deg phase1_deg thd "
                "lin_p2p_deg lin_amp1_deg lin_phase1_deg regime amp1_err dc_deg lin_dc_deg "
                "amp2_deg lin_amp2_deg periods spins floquet%s branch stable event", over_name,
                isnan (cli.tau) ? "" : " freq_hz");
      aj_cli_columns (&cli, names);
      aj_cli_begin_records (&cli, 1, (NCOLS + 4) * 20 + 1, 0);
      continuation (pt, &p, &so, theta_star);
      aj_point_free (pt);
      return aj_cli_finish (&cli);
    }
  sweep_rows (pt, &so, theta_star);
  aj_cli_progress (&cli, (size_t) points, (size_t) points);
  aj_point_free (pt);
  return aj_cli_finish (&cli);
}
