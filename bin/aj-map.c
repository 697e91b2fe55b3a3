/* aj-map: metrics over a 2-D parameter grid, in gnuplot's grid format. */
#include <config.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "cli.h"
#include "map-merge.h"
#ifdef HAVE_MPI
#include "map-mpi.h"
#endif

#define DEG AJ_CLI_DEG

enum { OPT_X = AJ_CLI_TOOL, OPT_Y, OPT_METRIC, OPT_THREADS, OPT_START, OPT_SHARD,
       OPT_MERGE, OPT_RELAX_PASSIVE };

static struct aj_cli cli;

/* --help's own part (the common options follow: aj_cli_options). */
static void
describe (FILE *out)
{
  fprintf (out, "Usage: %s --x NAME:MIN:MAX:N[:log|lin] --y NAME:MIN:MAX:N[:log|lin] [OPTION]...\n"
                "  or:  %s --merge [-o FILE] SHARD...\n"
                "Evaluate metrics at every point of a 2-D parameter grid and print them\n"
                "in gnuplot's grid format: columns named after the two axes, then one\n"
                "per metric; x varies fastest and a blank line ends each run of x.\n"
                "Points run in parallel (OpenMP); rows are written in order as soon as\n"
                "they are complete.  A failed point is written as nan and reported on\n"
                "stderr.\n\n"
                "Grid:\n"
                "      --x SPEC, --y SPEC   axes: NAME one of eta_a eta_fl eta_ext eta_eff\n"
                "                       eta_p mu_j mu_m gamma inertia lmin freq amplitude;\n"
                "                       N points, log-spaced (default) or lin; a log axis\n"
                "                       needs MIN > 0\n"
                "      --metric LIST    comma list of p2p bias amp1 phase1 thd ext fl\n"
                "                       nl_ratio relax lin_p2p rho regime floquet periods\n"
                "                       evals (p2p); columns p2p_deg bias_deg amp1_deg\n"
                "                       phase1_deg thd ext_deg fl_deg nl_ratio relax\n"
                "                       lin_p2p_deg rho_db regime floquet periods evals\n"
                "                       (periods, evals: the cost of the steady state);\n"
                "                       the linear summary (as aj-linear): wn zeta dc_gain\n"
                "                       bandwidth resonance_freq resonance_peak overshoot\n"
                "                       settling_time, columns wn zeta dc_gain_deg\n"
                "                       bandwidth resonance_freq resonance_peak_deg\n"
                "                       overshoot settling_time\n"
                "      --threads N      threads, 1 to 4096, or 0 for as many as OpenMP\n"
                "                       offers (OMP_NUM_THREADS, else the cores),\n"
                "                       capped at 4096 too (0)\n"
                "      --start orbit|rest   start each steady state on the linear orbit\n"
                "                       (orbit) or at rest at theta* (rest)\n"
                "The relax metric relaxes each point as aj-relax does (mu_j = 0 there\n"
                "unless --mu-j is given or mu_j is an axis).\n\n"
                "Splitting a study:\n"
                "      --shard K/N      compute only rows K, K+N, K+2N, ... of the grid\n"
                "                       (1 <= K <= N), for a job array or GNU parallel\n"
                "      --merge SHARD... join the N shard files of one run (any order)\n"
                "                       into the grid a single run writes, byte for\n"
                "                       byte; refuses shards of different runs, a\n"
                "                       missing or an incomplete shard\n"
                "Under mpirun (when built with MPI), rank 0 hands rows out to the other\n"
                "ranks as they finish and writes the output a single run writes.\n\n",
                cli.prog, cli.prog);
}

static void
parse_axis (const char *opt, const char *arg, aj_axis *axis)
{
  const char *why = NULL;
  if (aj_axis_parse (arg, axis, &why) != AJ_OK)
    aj_cli_usage_error (&cli, "%s: invalid axis '%s' (%s)", opt, arg, why);
}

static void
parse_metrics (const char *arg, aj_map_spec *m)
{
  char buf[512];
  if (strlen (arg) >= sizeof buf || *arg == '\0')
    aj_cli_usage_error (&cli, "--metric: invalid value '%s'", arg);
  strcpy (buf, arg);
  m->nmetrics = 0;
  for (char *tok = strtok (buf, ","); tok; tok = strtok (NULL, ","))
    {
      int k = aj_name_lookup (aj_metric_names, tok);
      if (k < 0)
        aj_cli_usage_error (&cli, "--metric: unknown metric '%s' (expected p2p bias amp1 "
                            "phase1 thd ext fl nl_ratio relax lin_p2p rho regime floquet "
                            "periods evals wn zeta dc_gain bandwidth resonance_freq resonance_peak "
                            "overshoot settling_time)", tok);
      for (size_t j = 0; j < m->nmetrics; j++)
        if (m->metrics[j] == (aj_metric) k)
          aj_cli_usage_error (&cli, "--metric: '%s' is listed twice", tok);
      m->metrics[m->nmetrics++] = k;
    }
  if (m->nmetrics == 0 || arg[strlen (arg) - 1] == ',' || arg[0] == ',' || strstr (arg, ",,"))
    aj_cli_usage_error (&cli, "--metric: invalid value '%s'", arg);
}

/* Axes that would set the same parameter twice. */
static int
overlap (int a, int b)
{
  const char *n1 = aj_axis_names[a], *n2 = aj_axis_names[b];
  if (a == b)
    return 1;
  const char *eta[] = { "eta_a", "eta_fl", "eta_ext", "eta_eff" };
  int e1 = 0, e2 = 0;
  for (int i = 0; i < 4; i++)
    e1 |= strcmp (n1, eta[i]) == 0, e2 |= strcmp (n2, eta[i]) == 0;
  return e1 && e2 && !((strcmp (n1, "eta_fl") == 0 && strcmp (n2, "eta_ext") == 0)
                       || (strcmp (n1, "eta_ext") == 0 && strcmp (n2, "eta_fl") == 0));
}

static int
wants_relax (const aj_map_spec *m)
{
  for (size_t k = 0; k < m->nmetrics; k++)
    if (m->metrics[k] == AJ_METRIC_RELAX)
      return 1;
  return 0;
}

typedef struct
{
  const aj_map_spec *m;
  int failed;
  int signal;                   /* a signal asked the run to stop */
  size_t rows, total;           /* rows written, rows this run writes */
} row_state;

enum { STOPPED_BY_SIGNAL = -1000, WRITE_FAILED = -1001 };

static int
is_freq (const char *axis)
{
  return strcmp (axis, "freq") == 0;
}

static int
write_row (size_t iy, const double x[], double y, const double values[],
           const int status[], void *data)
{
  row_state *rs = data;
  const aj_map_spec *m = rs->m;
  (void) iy;                    /* the rows arrive in order */
  for (size_t ix = 0; ix < m->x.n; ix++)
    {
      if (status[ix])
        {
          aj_cli_warn (&cli, "%s = %g, %s = %g: %s", aj_axis_names[m->x.param],
                   x[ix], aj_axis_names[m->y.param], y, aj_strerror (status[ix]));
          rs->failed = status[ix];
        }
      aj_cli_field (&cli, x[ix]);
      aj_cli_field (&cli, y);
      for (size_t k = 0; k < m->nmetrics; k++)
        {
          double v = values[ix * m->nmetrics + k];
          aj_cli_field (&cli, aj_metric_is_angle (m->metrics[k]) ? v * DEG : v);
        }
      if (!isnan (cli.tau))       /* the SI columns, last */
        {
          if (is_freq (aj_axis_names[m->x.param]))
            aj_cli_field (&cli, aj_cli_hz (&cli, x[ix]));
          if (is_freq (aj_axis_names[m->y.param]))
            aj_cli_field (&cli, aj_cli_hz (&cli, y));
          for (size_t k = 0; k < m->nmetrics; k++)
            if (m->metrics[k] == AJ_METRIC_RELAX)
              aj_cli_field (&cli, aj_cli_seconds (&cli, values[ix * m->nmetrics + k]));
        }
      aj_cli_end_row (&cli);
    }
  aj_cli_blank_line (&cli);
  rs->signal = aj_cli_end_record (&cli);
  aj_cli_progress (&cli, ++rs->rows, rs->total);
  if (rs->signal)
    return STOPPED_BY_SIGNAL;
  if (rs->failed && cli.strict)
    return rs->failed;
  return ferror (cli.out) ? WRITE_FAILED : 0;
}

/* "K/N" with 1 <= K <= N. */
static void
parse_shard (const char *arg, long *k, long *n)
{
  char *slash = strchr (arg, '/');
  char buf[64];
  if (slash == NULL || (size_t) (slash - arg) >= sizeof buf)
    aj_cli_usage_error (&cli, "--shard: invalid value '%s' (expected K/N, 1 <= K <= N)", arg);
  memcpy (buf, arg, (size_t) (slash - arg));
  buf[slash - arg] = '\0';
  *k = aj_cli_count (&cli, "--shard", buf, 1, 1000000);
  *n = aj_cli_count (&cli, "--shard", slash + 1, 1, 1000000);
  if (*k > *n)
    aj_cli_usage_error (&cli, "--shard: invalid value '%s' (expected K/N, 1 <= K <= N)", arg);
}

static const char *const starts[] = { "orbit", "rest", NULL };
static aj_map_spec m;
static int have_x, have_y, merge;
static long shard_k = 1, shard_n = 0;  /* shard_n 0: no --shard */
static const char *run_option;         /* an option that only a computing run takes */
static int relax_passive = -1;         /* from a header's relax_passive, or -1 */
static char **args;

static int
option (int c, const char *arg)
{
  if (c != 'o' && c != AJ_OPT_QUIET && c != OPT_MERGE && c != AJ_OPT_HELP
      && c != AJ_OPT_VERSION && c != '?' && c != ':')
    run_option = cli.params_where ? "--params" : args[optind - 1];
  if (c == aj_cli_code (&cli, "mu-j") && !cli.params_where)
    relax_passive = -1;         /* --mu-j on the command line decides again */
  switch (c)
    {
    case OPT_X: parse_axis ("--x", arg, &m.x); have_x = 1; return 1;
    case OPT_Y: parse_axis ("--y", arg, &m.y); have_y = 1; return 1;
    case OPT_METRIC: parse_metrics (arg, &m); return 1;
    case OPT_THREADS: m.threads = (int) aj_cli_count (&cli, "--threads", arg, 0,
                                                        AJ_MAP_THREADS_MAX); return 1;
    case OPT_START: m.start_at_rest = aj_cli_choice (&cli, "--start", arg, starts); return 1;
    case OPT_SHARD: parse_shard (arg, &shard_k, &shard_n); return 1;
    case OPT_MERGE: merge = 1; return 1;
    case OPT_RELAX_PASSIVE:
      relax_passive = (int) aj_cli_count (&cli, "relax_passive", arg, 0, 1);
      return 1;
    default: return 0;
    }
}

/* Header keys that are not options. */
static const struct aj_cli_key header_keys[] = {
  { "relax_passive", OPT_RELAX_PASSIVE }, { NULL, 0 }
};

/* --merge: the shard files after the options. */
static int
merge_shards (int argc, char **argv, int ranks)
{
  if (run_option)
    aj_cli_usage_error (&cli, "--merge takes only -o, --quiet and the shard files "
                        "(not %s)", run_option);
  if (ranks > 1)
    aj_cli_usage_error (&cli, "--merge runs alone, not under mpirun");
  aj_cli_ready (&cli, optind, argv);
  return aj_map_merge (&cli, argc - optind, argv + optind);
}

/* The grid's options agree with each other and with the model's. */
static void
check_grid (void)
{
  if (!have_x || !have_y)
    aj_cli_usage_error (&cli, "both --x and --y are required");
  if (overlap (m.x.param, m.y.param))
    aj_cli_usage_error (&cli, "--x %s and --y %s set the same parameter",
                        aj_axis_names[m.x.param], aj_axis_names[m.y.param]);
  for (int a = 0; a < 2; a++)
    {
      const char *name = aj_axis_names[a ? m.y.param : m.x.param];
      int eta_axis = strncmp (name, "eta_", 4) == 0 && strcmp (name, "eta_p") != 0;
      if (eta_axis && !isnan (cli.eta_eff))
        aj_cli_usage_error (&cli, "--eta-eff conflicts with the axis %s", name);
      if (strcmp (name, "eta_eff") == 0 && cli.eta_option)
        aj_cli_usage_error (&cli, "the axis eta_eff conflicts with %s", cli.eta_option);
    }
  if (shard_n && cli.header_row)
    aj_cli_usage_error (&cli, "--shard writes the '#' header that --merge joins; "
                        "it cannot be used with --header-row");
  if (shard_n && cli.csv)
    aj_cli_usage_error (&cli, "--shard needs the '#' header that --merge checks; "
                        "it cannot be used with --csv");
}

/* The map's settings from the common options. */
static void
spec_from_options (void)
{
  m.eta_eff = cli.eta_eff;
  m.relax = cli.relax;
  m.sim = cli.sim;
  m.sim.cancel = aj_cli_stop_flag ();   /* a signal ends a point mid-way */
  aj_cli_steady_options (&cli, &cli.p, &m.steady);   /* as aj-sweep's and aj-sim's */
  m.relax_passive = relax_passive >= 0 ? relax_passive
                    : !cli.mu_j_given && strcmp (aj_axis_names[m.x.param], "mu_j") != 0
                      && strcmp (aj_axis_names[m.y.param], "mu_j") != 0;
  m.row_first = (size_t) shard_k - 1;
  m.row_step = shard_n ? (size_t) shard_n : 1;
}

/* The header and the column names; the number of SI columns (--tau). */
static int
write_header (void)
{
  aj_cli_header (&cli);
  const aj_axis *axes[2] = { &m.x, &m.y };
  for (int a = 0; a < 2; a++)
    aj_cli_comment (&cli, a ? "y" : "x", "%s:%.17g:%.17g:%zu:%s", aj_axis_names[axes[a]->param],
                    axes[a]->min, axes[a]->max, axes[a]->n, axes[a]->log ? "log" : "lin");
  char metrics[512] = "";
  for (size_t k = 0; k < m.nmetrics; k++)
    snprintf (metrics + strlen (metrics), sizeof metrics - strlen (metrics), "%s%s",
              k ? "," : "", aj_metric_names[m.metrics[k]]);
  aj_cli_comment (&cli, "metric", "%s", metrics);
  aj_cli_comment (&cli, "start", "%s", starts[m.start_at_rest]);
  if (wants_relax (&m))         /* the relax metric's muscles: off (1) or as given */
    aj_cli_comment (&cli, "relax_passive", "%d", m.relax_passive);
  if (shard_n)
    aj_cli_comment (&cli, "shard", "%ld/%ld", shard_k, shard_n);
  char names[512];
  snprintf (names, sizeof names, "%s %s", aj_axis_names[m.x.param], aj_axis_names[m.y.param]);
  for (size_t k = 0; k < m.nmetrics; k++)
    snprintf (names + strlen (names), sizeof names - strlen (names), " %s",
              aj_metric_columns[m.metrics[k]]);
  int si_columns = 0;           /* with --tau: a freq axis in hertz, relax in seconds */
  if (!isnan (cli.tau))
    {
      for (int a = 0; a < 2; a++)
        if (is_freq (aj_axis_names[axes[a]->param]))
          snprintf (names + strlen (names), sizeof names - strlen (names), " freq_hz"), si_columns++;
      if (wants_relax (&m))
        snprintf (names + strlen (names), sizeof names - strlen (names), " relax_s"), si_columns++;
    }
  aj_cli_columns (&cli, names);
  return si_columns;
}

/* Rank 0's run: compute (or hand out) the rows and write them in order. */
static int
write_rows (int ranks, int si_columns)
{
  int status;
  (void) ranks;                 /* without MPI, one */
  /* A row is nx lines of up to 2 + nmetrics fields of %.12g (at most 19
     characters and a separator) and the blank line after them. */
  aj_cli_begin_records (&cli, cli.csv ? m.x.n : m.x.n + 1,
                        m.x.n * (20 * (2 + m.nmetrics + si_columns) + 1) + 1, 0);
  m.row_first += cli.records_done * m.row_step;   /* --resume: the rows left */
  row_state rs = { &m, 0, 0, 0, aj_map_rows (&m) };
  cli.progress_unit = m.x.n;     /* progress in points, a row at a time */
#ifdef HAVE_MPI
  status = ranks > 1 ? aj_map_mpi_manage (&m, &cli.p, write_row, &rs)
                     : aj_map_run (&m, &cli.p, write_row, &rs);
  aj_map_mpi_finalize ();
#else
  status = aj_map_run (&m, &cli.p, write_row, &rs);
#endif
  if (rs.signal)
    aj_cli_interrupted (&cli, rs.signal);
  if (status == AJ_EINTERRUPTED)  /* inside a point: its row is not written */
    aj_cli_interrupted (&cli, *aj_cli_stop_flag ());
  if (status == WRITE_FAILED)
    return aj_cli_finish (&cli);  /* says why, exit 1 */
  if (status)
    aj_cli_die (&cli, status, rs.failed ? "a point failed (--strict)" : "mapping");
  return aj_cli_finish (&cli);
}

int
main (int argc, char **argv)
{
  static const struct option longopts[] = {
    AJ_CLI_LONGOPTS, AJ_CLI_TABLE_LONGOPTS, AJ_CLI_SIM_LONGOPTS, AJ_CLI_RELAX_LONGOPTS, AJ_CLI_STEADY_LONGOPTS,
    AJ_CLI_RECORD_LONGOPTS,
    { "x", required_argument, NULL, OPT_X },
    { "y", required_argument, NULL, OPT_Y },
    { "metric", required_argument, NULL, OPT_METRIC },
    { "threads", required_argument, NULL, OPT_THREADS },
    { "start", required_argument, NULL, OPT_START },
    { "shard", required_argument, NULL, OPT_SHARD },
    { "merge", no_argument, NULL, OPT_MERGE },
    { NULL, 0, NULL, 0 }
  };
  int rank = 0, ranks = 1;
  aj_map_spec_default (&m);
  m.metrics[0] = AJ_METRIC_P2P;
  m.nmetrics = 1;
  aj_cli_init (&cli, "aj-map");
  cli.simulates = 1;
#ifdef HAVE_MPI
  if (aj_map_mpi_init (&argc, &argv, &rank, &ranks) < 0)
    {
      fprintf (stderr, "%s: MPI_Init failed\n", cli.prog);
      return AJ_EXIT_FAIL;
    }
  /* Every rank parses the same options: one copy of a usage error is enough. */
  if (rank > 0 && freopen ("/dev/null", "w", stderr) == NULL)
    return AJ_EXIT_FAIL;
#endif
  cli.keys = header_keys;
  args = argv;
  aj_cli_options (&cli, argc, argv, longopts, option, describe);
  if (merge)
    return merge_shards (argc, argv, ranks);
  check_grid ();
  cli.records = 1;
  if (rank > 0)                 /* rank 0 writes; the others only compute */
    cli.out_path = NULL, cli.resume = 0, cli.quiet = 1;
  aj_cli_ready (&cli, argc, argv);
  spec_from_options ();
  int si_columns = write_header ();
#ifdef HAVE_MPI
  if (rank > 0)
    {
      int status = aj_map_mpi_work (&m, &cli.p);
      aj_map_mpi_finalize ();
      return status ? AJ_EXIT_FAIL : AJ_EXIT_OK;
    }
#endif
  return write_rows (ranks, si_columns);
}
