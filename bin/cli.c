/* cli.c: the option, diagnostic and output module every tool shares. */
#include <config.h>
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <gsl/gsl_complex.h>
#include <gsl/gsl_errno.h>
#include "cli.h"


/* The parameters' options, one an entry of aj_params_info: "--eta-fl"
   for eta_fl, code AJ_OPT_PARAM + i (param_names fills it). */
static char param_opt[AJ_OPT_PARAM_GROUP - AJ_OPT_PARAM][32];
static size_t nparams;

static double from_degrees (double deg);

void
aj_cli_init (struct aj_cli *cli, const char *prog)
{
  memset (cli, 0, sizeof *cli);
  cli->prog = prog;
  cli->out = stdout;
  cli->eta_eff = NAN;
  cli->csv_first = 1;
  aj_params_default (&cli->p);
  aj_sim_options_default (&cli->sim);
  aj_steady_options defaults;
  aj_steady_options_default (&defaults, &cli->p);
  cli->max_periods = defaults.max_periods;
  cli->steady_tol = defaults.tol;
  cli->harmonics = defaults.nharm;
  aj_relax_options_default (&cli->relax);
  cli->method = defaults.method;
  /* the double --spin-limit 180 gives, so that the header replays it */
  cli->spin_limit = from_degrees (aj_cli_degrees (defaults.spin_limit));
  cli->accuracy = 1e-4 / AJ_CLI_DEG;
  cli->tau = NAN;
  cli->progress_unit = 1;
  gsl_set_error_handler_off ();
  opterr = 0;                   /* we word getopt's errors ourselves */
}

/* One diagnostic line on stderr: "PROG: [WHERE: ]MESSAGE[: strerror
   (ERRNUM)][; try 'PROG --help']", the progress line ended first. */
static void
vmessage (struct aj_cli *cli, const char *where, int errnum, int try_help,
          const char *fmt, va_list ap)
{
  aj_cli_progress_end (cli);
  fprintf (stderr, "%s: ", cli->prog);
  if (where)
    fprintf (stderr, "%s: ", where);
  vfprintf (stderr, fmt, ap);
  if (errnum)
    fprintf (stderr, ": %s", strerror (errnum));
  if (try_help)
    fprintf (stderr, "; try '%s --help'", cli->prog);
  fputc ('\n', stderr);
}

void
aj_cli_usage_error (struct aj_cli *cli, const char *fmt, ...)
{
  va_list ap;
  va_start (ap, fmt);
  vmessage (cli, cli->params_where, 0, 1, fmt, ap);
  va_end (ap);
  aj_cli_cleanup (cli);
  aj_cli_exit (AJ_EXIT_USAGE);
}

void
aj_cli_error (struct aj_cli *cli, int status, int errnum, const char *fmt, ...)
{
  va_list ap;
  va_start (ap, fmt);
  vmessage (cli, NULL, errnum, 0, fmt, ap);
  va_end (ap);
  if (status)
    {
      aj_cli_cleanup (cli);
      aj_cli_exit (status);
    }
}

void
aj_cli_die (struct aj_cli *cli, int status, const char *what)
{
  aj_cli_error (cli, AJ_EXIT_FAIL, 0, "%s: %s", what, aj_strerror (status));
  abort ();                     /* not reached: aj_cli_error exits */
}

/* After --help and --version: standard output is closed and a failed write
   (a full disk, /dev/full) is exit 1 with a message, as coreutils'
   close_stdout makes it.  Run at exit, since --help exits. */
static const char *stdout_prog;

static void
close_stdout (void)
{
  int failed = ferror (stdout);
  errno = 0;
  if (fclose (stdout) != 0 || failed)
    {
      fprintf (stderr, "%s: write error%s%s\n", stdout_prog, errno ? ": " : "",
               errno ? strerror (errno) : "");
      _exit (AJ_EXIT_FAIL);
    }
}

static void
check_stdout_at_exit (struct aj_cli *cli)
{
  if (aj_cli_escape || stdout_prog)   /* a harness lives on; or done already */
    return;
  stdout_prog = cli->prog;
  atexit (close_stdout);
}

void
aj_cli_version (struct aj_cli *cli)
{
  check_stdout_at_exit (cli);
  printf ("%s (%s) %s\n", cli->prog, PACKAGE_NAME, aj_version ());
  aj_cli_exit (AJ_EXIT_OK);
}

jmp_buf *aj_cli_escape;

void
aj_cli_exit (int status)
{
  if (aj_cli_escape)
    longjmp (*aj_cli_escape, status + 1);
  exit (status);
}

static void
bad_value (struct aj_cli *cli, const char *opt, const char *arg,
           const char *expected)
{
  aj_cli_usage_error (cli, "%s: invalid value '%s' (expected %s)", opt, arg,
                      expected);
}

/* strtod over the whole string, finite; 0 on failure.  strtod and strtol
   skip leading white space, which is refused as a trailing space is; a
   leading '+' is accepted by both.  ERANGE alone is no failure: an
   underflow (1e-320) gives a subnormal or zero, finite, for the range check
   to judge; an overflow gives HUGE_VAL, which is not finite. */
static int
parse_double (const char *arg, double *v)
{
  char *end;
  *v = strtod (arg, &end);
  return !isspace ((unsigned char) *arg) && end != arg && *end == '\0' && isfinite (*v);
}

double
aj_cli_double (struct aj_cli *cli, const char *opt, const char *arg)
{
  double v;
  if (!parse_double (arg, &v))
    bad_value (cli, opt, arg, "a finite number");
  return v;
}

double
aj_cli_positive (struct aj_cli *cli, const char *opt, const char *arg)
{
  double v;
  if (!parse_double (arg, &v) || !(v > 0))
    bad_value (cli, opt, arg, "a finite number > 0");
  return v;
}

double
aj_cli_nonneg (struct aj_cli *cli, const char *opt, const char *arg)
{
  double v;
  if (!parse_double (arg, &v) || !(v >= 0))
    bad_value (cli, opt, arg, "a finite number >= 0");
  return v;
}

long
aj_cli_count (struct aj_cli *cli, const char *opt, const char *arg, long min,
              long max)
{
  char *end, expected[80];
  errno = 0;
  long v = strtol (arg, &end, 10);
  if (isspace ((unsigned char) *arg) || end == arg || *end != '\0' || errno == ERANGE
      || v < min || v > max)
    {
      snprintf (expected, sizeof expected, "a whole number from %ld to %ld",
                min, max);
      bad_value (cli, opt, arg, expected);
    }
  return v;
}

/* A choice the tool takes: not the drive none, nor its step unless the
   tool takes a step drive. */
static int
choice_offered (const struct aj_cli *cli, const char *const names[], int k)
{
  return !(names == aj_drive_names
           && (k == AJ_DRIVE_NONE || (k == AJ_DRIVE_STEP && !cli->step_drive)));
}

int
aj_cli_choice (struct aj_cli *cli, const char *opt, const char *arg,
               const char *const names[])
{
  int i = aj_name_lookup (names, arg);
  if (i < 0)
    {
      char expected[200] = "one of";
      for (int k = 0; names[k] != NULL; k++)
        if (choice_offered (cli, names, k))
          snprintf (expected + strlen (expected), sizeof expected - strlen (expected),
                    "%s %s", k ? "," : "", names[k]);
      bad_value (cli, opt, arg, expected);
    }
  return i;
}

/* getopt_long says '?' both for an unknown option and for a prefix of
   several (it accepts a unique one): name the candidates of the second. */
static void
ambiguous_option (struct aj_cli *cli, const char *arg)
{
  size_t len = strcspn (arg + 2, "="), used = 0;
  int n = 0;
  char list[2048] = "";
  if (cli->longopts == NULL || strncmp (arg, "--", 2) != 0 || len == 0)
    return;
  for (const struct option *o = cli->longopts; o->name; o++)
    if (strncmp (o->name, arg + 2, len) == 0 && used < sizeof list)
      {
        n++;
        used += (size_t) snprintf (list + used, sizeof list - used, " '--%s'", o->name);
      }
  if (n > 1)
    aj_cli_usage_error (cli, "option '%.*s' is ambiguous; possibilities:%s", (int) len + 2,
                        arg, list);
}

double
aj_cli_degrees (double rad)
{
  return rad * 180 / 3.14159265358979323846;   /* as aj_params_fprint */
}

/* Degrees to radians, so that a header read back gives the same radians:
   the double nearest DEG / (180/pi) whose aj_cli_degrees is DEG, if one is
   near (DEG / (180/pi) alone misses in about one case in five), and of the
   doubles with the same degrees, which are often two, the lowest.  The
   header's degrees then name one double, the one the replay picks too. */
static double
from_degrees (double deg)
{
  double x = deg / AJ_CLI_DEG, up = x, down = x;
  for (int i = 0; i < 4 && aj_cli_degrees (x) != deg; i++)
    {
      up = nextafter (up, INFINITY), down = nextafter (down, -INFINITY);
      if (aj_cli_degrees (up) == deg)
        x = up;
      else if (aj_cli_degrees (down) == deg)
        x = down;
    }
  /* (a few doubles at most; none to look for where degrees overflow:
     a 1e308 deg spin limit walked down ulp by ulp through 1e305 rad) */
  double d = aj_cli_degrees (x);
  for (int i = 0; i < 4 && isfinite (d) && aj_cli_degrees (nextafter (x, -INFINITY)) == d; i++)
    x = nextafter (x, -INFINITY);
  return x;
}

double
aj_cli_angle (struct aj_cli *cli, const char *opt, const char *arg)
{
  return from_degrees (aj_cli_double (cli, opt, arg));
}

/* A number, or both of a pair (--eta-a, --lmin). */
static void
set_param (struct aj_cli *cli, const aj_param_info *info, const char *opt, const char *arg)
{
  const char *field = info->name;
  double v;
  if (!parse_double (arg, &v))
    bad_value (cli, opt, arg, aj_params_expect (field));
  if (info->angle)
    v = from_degrees (v);
  if (aj_params_set (&cli->p, field, v) != AJ_OK)
    bad_value (cli, opt, arg, aj_params_expect (field));
  /* A parameter file's eta_fl and eta_ext are what its eta_eff made them;
     an eta option after the file replaces the file's eta_eff. */
  if (strncmp (field, "eta_", 4) == 0 && strcmp (field, "eta_p") != 0 && !cli->params_where)
    {
      cli->eta_option = opt;
      if (cli->eta_eff_from_file)
        cli->eta_eff = NAN, cli->eta_eff_from_file = 0;
    }
  if (strcmp (field, "mu_j") == 0)
    cli->mu_j_given = 1;
}

/* --eta-eff: applied after the options (aj_cli_ready), from mu_m then. */
static void
set_eta_eff (struct aj_cli *cli, const char *opt, const char *arg)
{
  double v;
  if (!parse_double (arg, &v) || v < 0)
    bad_value (cli, opt, arg, aj_params_expect ("eta_eff"));
  cli->eta_eff = v;
  cli->eta_eff_from_file = cli->params_where != NULL;
  if (cli->params_where)
    cli->eta_option = NULL;     /* the file's eta_eff replaces them */
}

static void
set_choice (struct aj_cli *cli, const aj_param_info *info, const char *opt, const char *arg)
{
  int k = aj_cli_choice (cli, opt, arg, info->choices);
  if (!choice_offered (cli, info->choices, k))
    bad_value (cli, opt, arg,
               k == AJ_DRIVE_STEP
               ? "a periodic drive (only aj-sim takes a step: its response has no period)"
               : "one of alternating, cocontract, extensor, flexor");
  aj_params_set (&cli->p, info->name, k);
}

/* --joint-range LO:HI in degrees, or none: joint_lo and joint_hi. */
static void
set_stops (struct aj_cli *cli, const char *opt, const char *arg)
{
  const char *colon = strchr (arg, ':');
  double lo = 0, hi = 0;
  if (strcmp (arg, "none") == 0)
    {
      cli->p.joint_lo = -INFINITY, cli->p.joint_hi = INFINITY;
      return;
    }
  char first[128];
  if (colon == NULL || (size_t) (colon - arg) >= sizeof first)
    bad_value (cli, opt, arg, "LO:HI in degrees, or none");
  snprintf (first, sizeof first, "%.*s", (int) (colon - arg), arg);
  if (!parse_double (first, &lo) || !parse_double (colon + 1, &hi))
    bad_value (cli, opt, arg, "LO:HI in degrees, or none");
  if (!(lo < hi))
    bad_value (cli, opt, arg, "LO:HI with LO < HI");
  cli->p.joint_lo = from_degrees (lo), cli->p.joint_hi = from_degrees (hi);
}

/* The option of the parameter aj_params_info (I). */
static void
param_option (struct aj_cli *cli, size_t i, const char *arg)
{
  const aj_param_info *info = aj_params_info (i);
  switch (info->kind)
    {
    case AJ_PARAM_EFFECTIVE: set_eta_eff (cli, param_opt[i], arg); break;
    case AJ_PARAM_CHOICE: set_choice (cli, info, param_opt[i], arg); break;
    case AJ_PARAM_STOPS: set_stops (cli, param_opt[i], arg); break;
    default: set_param (cli, info, param_opt[i], arg);
    }
}

/* --help: the tool's text, then the common options it has; exit 0. */
static void __attribute__ ((noreturn))
show_help (struct aj_cli *cli)
{
  check_stdout_at_exit (cli);
  if (cli->describe)            /* a harness has none */
    cli->describe (stdout);
  if (cli->describe && !cli->help_complete)
    {
      if (aj_cli_has (cli, "resume"))
        aj_cli_help_records (stdout);
      aj_cli_help (cli, stdout);
    }
  aj_cli_exit (AJ_EXIT_OK);
}

/* The flags: an option without a value that sets one field to 1. */
static int
flag_option (struct aj_cli *cli, int c)
{
  static const struct { int code; size_t field; } flags[] = {
    { AJ_OPT_CSV, offsetof (struct aj_cli, csv) },
    { AJ_OPT_QUIET, offsetof (struct aj_cli, quiet) },
    { AJ_OPT_STRICT, offsetof (struct aj_cli, strict) },
    { AJ_OPT_RESUME, offsetof (struct aj_cli, resume) },
    { AJ_OPT_JSON, offsetof (struct aj_cli, json) },
    { AJ_OPT_HEADER_ROW, offsetof (struct aj_cli, header_row) },
  };
  for (size_t i = 0; i < sizeof flags / sizeof flags[0]; i++)
    if (flags[i].code == c)
      {
        *(int *) ((char *) cli + flags[i].field) = 1;
        return 1;
      }
  return 0;
}

/* The integrator's settings (--stepper, --rtol, --atol, --accuracy). */
static int
integrator_option (struct aj_cli *cli, int c, const char *arg)
{
  switch (c)
    {
    case AJ_OPT_STEPPER:
      cli->sim.stepper = aj_cli_choice (cli, "--stepper", arg, aj_stepper_names);
      return 1;
    case AJ_OPT_RTOL:
      cli->sim.rtol = aj_cli_double (cli, "--rtol", arg);
      if (!(cli->sim.rtol > 0 && cli->sim.rtol < 1))
        bad_value (cli, "--rtol", arg, "a number in (0, 1)");
      cli->rtol_given = 1;
      return 1;
    case AJ_OPT_ATOL:
      cli->sim.atol = aj_cli_nonneg (cli, "--atol", arg);
      cli->atol_given = 1;
      return 1;
    case AJ_OPT_ACCURACY:
      cli->accuracy = aj_cli_positive (cli, "--accuracy", arg) / AJ_CLI_DEG;
      return 1;
    default:
      return 0;
    }
}

/* The steady state's and the relaxation's settings. */
static int
steady_relax_option (struct aj_cli *cli, int c, const char *arg)
{
  switch (c)
    {
    case AJ_OPT_METHOD:
      cli->method = aj_cli_choice (cli, "--method", arg, aj_steady_method_names);
      return 1;
    case AJ_OPT_SPIN_LIMIT:
      if (strcmp (arg, "inf") == 0)
        cli->spin_limit = INFINITY;
      else if (!parse_double (arg, &cli->spin_limit) || !(cli->spin_limit > 0))
        bad_value (cli, "--spin-limit", arg, "degrees > 0, or inf");
      else
        cli->spin_limit = from_degrees (cli->spin_limit);
      return 1;
    case AJ_OPT_MAX_PERIODS:
      cli->max_periods = aj_cli_count (cli, "--max-periods", arg, 1, 100000000);
      return 1;
    case AJ_OPT_STEADY_TOL:
      cli->steady_tol = aj_cli_positive (cli, "--steady-tol", arg);
      return 1;
    case AJ_OPT_HARMONICS:
      cli->harmonics = aj_cli_count (cli, "--harmonics", arg, 1, AJ_MAX_HARMONICS);
      return 1;
    case AJ_OPT_THETA_DEV:
      cli->relax.theta_dev = aj_cli_angle (cli, "--theta-dev", arg);
      if (cli->relax.theta_dev == 0)
        bad_value (cli, "--theta-dev", arg, "a non-zero angle");
      return 1;
    case AJ_OPT_CRITERION:
      cli->relax.criterion = aj_cli_choice (cli, "--criterion", arg, aj_relax_criterion_names);
      return 1;
    case AJ_OPT_MAX_TIME:
      cli->relax.max_time = aj_cli_positive (cli, "--max-time", arg);
      return 1;
    default:
      return 0;
    }
}

/* getopt_long's complaint C (':' or '?') about the option before optind,
   in words. */
static void __attribute__ ((noreturn))
getopt_error (struct aj_cli *cli, int c, char **argv)
{
  const char *opt = argv[optind - 1];
  if (c == ':')
    aj_cli_usage_error (cli, "option '%s' needs a value", opt);
  if (optopt > 0 && optopt < 256)
    aj_cli_usage_error (cli, "unrecognized option '-%c'", optopt);
  if (optopt >= 256 && strchr (opt, '='))
    /* getopt_long's way of saying that a flag was given a value */
    aj_cli_usage_error (cli, "option '%.*s' takes no value", (int) strcspn (opt, "="), opt);
  ambiguous_option (cli, opt);
  aj_cli_usage_error (cli, "unrecognized option '%s'", opt);
}

int
aj_cli_common (struct aj_cli *cli, int c, const char *arg, char **argv)
{
  switch (c)
    {
    case AJ_OPT_HELP:
      show_help (cli);
    case AJ_OPT_VERSION:
      aj_cli_version (cli);
    case 'o':
      if (*arg == '\0')
        aj_cli_usage_error (cli, "-o needs a file name (it was given '')");
      cli->out_path = arg;
      return 1;
    case AJ_OPT_TAU:
      cli->tau = aj_cli_positive (cli, "--tau", arg);
      return 1;
    case ':':
    case '?':
      getopt_error (cli, c, argv);
    default:
      if (c >= AJ_OPT_PARAM && c < AJ_OPT_PARAM + (int) nparams)
        {
          param_option (cli, (size_t) (c - AJ_OPT_PARAM), arg);
          return 1;
        }
      return flag_option (cli, c) || integrator_option (cli, c, arg)
             || steady_relax_option (cli, c, arg);
    }
}

int
aj_cli_has (const struct aj_cli *cli, const char *name)
{
  for (const struct option *o = cli->longopts; o && o->name; o++)
    if (strcmp (o->name, name) == 0)
      return 1;
  return 0;
}

/* One option, from the command line or a parameter file. */
static void
dispatch (struct aj_cli *cli, int c, const char *arg, char **argv)
{
  if (c == AJ_OPT_PARAMS)
    aj_cli_params (cli, arg);
  else if (!(cli->option && cli->option (c, arg))
           && !aj_cli_common (cli, c, arg, argv))
    aj_cli_usage_error (cli, "bad usage");
}

/* "--eta-fl" for eta_fl, once. */
static void
param_names (void)
{
  const aj_param_info *info;
  for (; (info = aj_params_info (nparams)) != NULL; nparams++)
    {
      if (nparams >= sizeof param_opt / sizeof param_opt[0])
        abort ();               /* more parameters than option codes */
      char *name = param_opt[nparams];
      snprintf (name, sizeof param_opt[0], "--%s", info->name);
      for (char *c = name + 2; *c; c++)
        if (*c == '_')
          *c = '-';
    }
}

const struct option *
aj_cli_longopts (struct aj_cli *cli, const struct option *longopts)
{
  size_t n = 0, max = sizeof cli->opts / sizeof cli->opts[0] - 1;
  param_names ();
  for (const struct option *o = longopts; o->name; o++)
    {
      int group = o->val - AJ_OPT_PARAM_GROUP;
      if (o->name[0] != '\0' || group < 0 || group > AJ_PARAM_REGIME)
        {
          if (n == max)
            abort ();           /* cli->opts is too small */
          cli->opts[n++] = *o;
          continue;
        }
      for (size_t i = 0; i < nparams; i++)
        {
          const aj_param_info *info = aj_params_info (i);
          if ((int) info->group != group || info->help == NULL)
            continue;           /* joint_lo, joint_hi: set as --joint-range */
          if (n == max)
            abort ();
          cli->opts[n++] = (struct option) { param_opt[i] + 2, required_argument, NULL,
                                             AJ_OPT_PARAM + (int) i };
        }
    }
  cli->opts[n] = (struct option) { NULL, 0, NULL, 0 };
  return cli->longopts = cli->opts;
}

int
aj_cli_code (const struct aj_cli *cli, const char *name)
{
  for (const struct option *o = cli->longopts; o && o->name; o++)
    if (strcmp (o->name, name) == 0)
      return o->val;
  return -1;
}

void
aj_cli_options (struct aj_cli *cli, int argc, char **argv, const struct option *longopts,
                int (*option) (int c, const char *arg), void (*describe) (FILE *out))
{
  int c;
  longopts = aj_cli_longopts (cli, longopts);
  cli->option = option;
  cli->describe = describe;
  while ((c = getopt_long (argc, argv, AJ_CLI_SHORTOPTS, longopts, NULL)) != -1)
    dispatch (cli, c, optarg, argv);
}

/* Options that are not settings of a run: never in a parameter file. */
static const char *const not_settings[] = {
  "help", "version", "params", "output", "csv", "json", "header-row", "quiet", "strict", "resume", "merge",
  "threads", "opts", "params-out", NULL
};

/* The option a parameter file's KEY names, or NULL. */
static const struct option *
key_option (const struct aj_cli *cli, const char *key)
{
  char name[64];
  size_t n = strlen (key);
  if (n >= sizeof name)
    return NULL;
  for (size_t i = 0; i <= n; i++)
    name[i] = key[i] == '_' ? '-' : key[i];
  for (int pass = 0; pass < 2; pass++)
    {
      if (aj_name_lookup (not_settings, name) >= 0)
        return NULL;
      for (const struct option *o = cli->longopts; o && o->name; o++)
        if (strcmp (o->name, name) == 0)
          return o;
      /* theta_rest_deg is --theta-rest, tau_s --tau */
      size_t len = strlen (name);
      if (len > 4 && strcmp (name + len - 4, "-deg") == 0)
        name[len - 4] = '\0';
      else if (len > 2 && strcmp (name + len - 2, "-s") == 0)
        name[len - 2] = '\0';
      else
        break;
    }
  return NULL;
}

static char *
trim (char *s)
{
  while (*s == ' ' || *s == '\t')
    s++;
  size_t n = strlen (s);
  while (n > 0 && strchr (" \t\r\n", s[n - 1]))
    s[--n] = '\0';
  return s;
}

void
aj_cli_params (struct aj_cli *cli, const char *path)
{
  FILE *f = fopen (path, "r");
  if (f == NULL)
    aj_cli_usage_error (cli, "--params: %s: %s", path, strerror (errno));
  char *line = NULL, where[512];
  size_t size = 0;
  int output = 0;               /* the file is a tool's output */
  const char *outer = cli->params_where;
  for (long number = 1; getline (&line, &size, f) != -1; number++)
    {
      snprintf (where, sizeof where, "%s:%ld", path, number);
      cli->params_where = where;
      if (number == 1)          /* "# aj-sweep (asymjoint) VERSION" */
        {
          size_t name = strcspn (line + 2, " \n");
          output = strncmp (line, "# aj-", 5) == 0
                   && strncmp (line + 2 + name, " (" PACKAGE_NAME ") ", strlen (PACKAGE_NAME) + 4) == 0;
        }
      int comment = line[0] == '#';
      /* a comment holds a setting only in the header's form, "# key = value"
         with KEY a name (aj-linear's "# units: k=torque/rad ..." is prose) */
      char *text = trim (line + comment), *eq = comment ? strstr (text, " = ") : strchr (text, '=');
      if (eq && comment)
        eq++;
      if (!comment && output)
        break;                  /* the data: the header is over */
      if (*text == '\0' || (comment && eq == NULL))
        continue;
      if (eq == NULL)
        aj_cli_usage_error (cli, "--params: expected 'key = value', not '%s'", text);
      *eq = '\0';
      char *key = trim (text), *value = trim (eq + 1), *note;
      /* a trailing note in parentheses: aj-dimless's units */
      size_t vlen = strlen (value);
      if (vlen > 0 && value[vlen - 1] == ')' && (note = strstr (value, " (")) != NULL)
        *note = '\0';
      if (comment && (*key == '\0' || key[strspn (key, "abcdefghijklmnopqrstuvwxyz"
                                                   "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_")]))
        continue;               /* prose, as "# states: x = [...]" */
      const struct option *o = key_option (cli, key);
      int code = o ? o->val : -1;
      for (const struct aj_cli_key *k = cli->keys; o == NULL && k && k->key; k++)
        if (strcmp (k->key, key) == 0)
          code = k->code;
      if (code < 0)
        aj_cli_usage_error (cli, "--params: unknown key '%s' (%s has no such setting)", key,
                            cli->prog);
      if (code == 0)
        continue;               /* a result of the run that wrote the file */
      if (o && o->has_arg == no_argument)
        {
          /* a flag: 1 gives it, 0 leaves it out */
          if (strcmp (value, "1") != 0 && strcmp (value, "0") != 0)
            aj_cli_usage_error (cli, "--params: %s: invalid value '%s' (expected 0 or 1)",
                                key, value);
          if (strcmp (value, "1") == 0)
            dispatch (cli, code, NULL, NULL);
        }
      else
        dispatch (cli, code, value, NULL);
    }
  int bad = ferror (f);
  free (line);
  fclose (f);
  cli->params_where = outer;
  if (bad)
    aj_cli_usage_error (cli, "--params: reading %s failed", path);
}

/* An explicit stepper on a stiff joint: its steps are bound by stability
   (h |lambda| of order 1) to the fastest decay rate however smooth the
   motion, so say so and name the stepper that steps over it. */
#define STIFF_RATE 1e5          /* per unit time: >= 3e4 explicit steps per unit time */
static void
stiffness_note (struct aj_cli *cli)
{
  aj_linear lin;
  if (cli->quiet || aj_stepper_is_implicit (cli->sim.stepper) || cli->sim.stepper == AJ_STEPPER_AUTO
      || aj_params_check (&cli->p, NULL) != AJ_OK || aj_linear_at (&cli->p, &lin) != AJ_OK)
    return;
  double rate = fmax (fabs (GSL_REAL (lin.pole[0])), fabs (GSL_REAL (lin.pole[1])));
  if (rate > STIFF_RATE)
    fprintf (stderr, "%s: warning: the joint is stiff (a linear decay rate of %.3g per unit "
             "time): the explicit stepper %s must take steps of about 1/%.2g however smooth "
             "the motion; --stepper bsimp (implicit) steps over it\n", cli->prog, rate,
             aj_stepper_names[cli->sim.stepper], rate);
}

void
aj_cli_ready (struct aj_cli *cli, int argc, char **argv)
{
  const char *bad;
  if (optind < argc)
    aj_cli_usage_error (cli, "unexpected argument '%s'", argv[optind]);
  if (!isnan (cli->eta_eff))
    {
      if (cli->eta_option)
        aj_cli_usage_error (cli, "--eta-eff conflicts with %s (eta_eff sets "
                            "both muscle ratios from mu_m)", cli->eta_option);
      aj_params_set_eta_eff (&cli->p, cli->eta_eff);
    }
  /* The accuracy asked for on p2p sets the per-step tolerances: the p2p
     error measured by the benchmark is about rtol/2 of the motion, which
     reaches ~3 rad at resonance, so rtol = accuracy (rad) / 2 keeps it
     below the accuracy. */
  if (!cli->rtol_given)
    cli->sim.rtol = fmin (1e-3, cli->accuracy / 2);
  if (!cli->atol_given)
    cli->sim.atol = cli->sim.rtol * 1e-3;
  if (aj_params_check (&cli->p, &bad) != AJ_OK)
    {
      if (strcmp (bad, "stop_db") == 0)
        aj_cli_usage_error (cli, "--stop-db (%g) must be below --pass-db (%g)",
                            cli->p.stop_db, cli->p.pass_db);
      aj_cli_usage_error (cli, "parameter %s is out of range", bad);
    }
  if (cli->simulates)
    stiffness_note (cli);
  if (cli->json && cli->csv)
    aj_cli_usage_error (cli, "--json and --csv are two formats: choose one");
  if (cli->header_row && cli->csv)
    aj_cli_usage_error (cli, "--csv already writes the column names as its first row "
                        "(--header-row is for the '#' format)");
  if (cli->records)
    {
      if (cli->resume && !cli->out_path)
        aj_cli_usage_error (cli, "--resume needs -o FILE (it continues FILE.part)");
      if (cli->resume && cli->csv)
        aj_cli_usage_error (cli, "--resume needs the '#' header to check the run; "
                            "it cannot be used with --csv");
    }
  if (cli->records)
    {
      /* The header is gathered first, to be checked against a run being
         resumed; with -o the rows go to FILE.part (aj_cli_begin_records). */
      if ((cli->out = open_memstream (&cli->head, &cli->head_len)) == NULL)
        aj_cli_die (cli, GSL_ENOMEM, "allocating");
    }
  aj_cli_open_output (cli);
  if (cli->json)
    {
      /* Gather what the tool writes; aj_cli_finish turns it into JSON. */
      cli->json_dest = cli->out;
      if ((cli->out = open_memstream (&cli->json_text, &cli->json_len)) == NULL)
        aj_cli_die (cli, GSL_ENOMEM, "allocating");
    }
}

/* One JSON value from TEXT: a number when it is one (NaN and infinities,
   which JSON lacks, as null), else a string. */
static void
json_value (FILE *out, const char *text, size_t len)
{
  char buf[512];
  snprintf (buf, sizeof buf, "%.*s", (int) len, text);
  char *end;
  double v = strtod (buf, &end);
  if (end != buf && *end == '\0' && !isspace ((unsigned char) buf[0]))
    {
      if (isfinite (v))
        fputs (buf, out);
      else
        fputs ("null", out);
      return;
    }
  fputc ('"', out);
  for (const char *c = buf; *c; c++)
    if (*c == '"' || *c == '\\')
      fprintf (out, "\\%c", *c);
    else if ((unsigned char) *c < 0x20)
      fprintf (out, "\\u%04x", *c);
    else
      fputc (*c, out);
  fputc ('"', out);
}

/* The "key = value" of a '#' header line LINE of N bytes (an SI value's unit
   in parentheses dropped), or the "key value" of a body line: 1 if it has
   one. */
static int
json_pair (const char *line, size_t n, const char **key, size_t *klen, const char **val,
           size_t *vlen)
{
  if (line[0] == '#')
    {
      const char *eq = memchr (line, '=', n);
      if (!(eq && eq > line + 2 && eq[-1] == ' ' && eq + 2 <= line + n))
        return 0;               /* the tool line, the column names, units */
      *key = line + 2, *klen = (size_t) (eq - 1 - *key);
      *val = eq + 2, *vlen = n - (size_t) (*val - line);
      const char *paren = memchr (*val, '(', *vlen);
      if (paren && paren > *val && paren[-1] == ' ' && line[n - 1] == ')')
        *vlen = (size_t) (paren - 1 - *val);
      return 1;
    }
  *key = line, *klen = strcspn (line, " \n");
  if (n == 0 || *klen >= n)
    return 0;
  *val = line + *klen + 1, *vlen = n - *klen - 1;
  return 1;
}

/* Is KEY (KLEN bytes) the key of one of the body lines in TEXT? */
static int
json_body_has (const char *text, const char *key, size_t klen)
{
  for (const char *line = text; line && *line; )
    {
      const char *nl = strchr (line, '\n');
      size_t n = nl ? (size_t) (nl - line) : strlen (line);
      if (line[0] != '#' && n > klen && line[klen] == ' ' && memcmp (line, key, klen) == 0)
        return 1;
      line += n + (nl != NULL);
    }
  return 0;
}

void
aj_cli_json_flush (struct aj_cli *cli)
{
  if (!cli->json || cli->json_dest == NULL)
    return;
  fclose (cli->out);
  FILE *out = cli->out = cli->json_dest;
  cli->json_dest = NULL;
  /* The '#' header's values, then the keys, flat; a header name that a key
     also uses (aj-linear's phase_deg: the drive's in the header, the
     response's as a key) is written header_NAME. */
  fprintf (out, "{\n  \"tool\": \"%s\", \"version\": \"%s\"", cli->prog, aj_version ());
  for (const char *line = cli->json_text; line && *line; )
    {
      const char *nl = strchr (line, '\n');
      size_t n = nl ? (size_t) (nl - line) : strlen (line);
      const char *key, *val;
      size_t klen, vlen;
      if (json_pair (line, n, &key, &klen, &val, &vlen))
        {
          int clash = line[0] == '#' && json_body_has (cli->json_text, key, klen);
          fprintf (out, ",\n  \"%s%.*s\": ", clash ? "header_" : "", (int) klen, key);
          json_value (out, val, vlen);
        }
      line += n + (nl != NULL);
    }
  fputs ("\n}\n", out);
  free (cli->json_text);
  cli->json_text = NULL;
}

double
aj_cli_hz (const struct aj_cli *cli, double f)
{
  return isnan (cli->tau) ? f : f / cli->tau;
}

double
aj_cli_seconds (const struct aj_cli *cli, double t)
{
  return isnan (cli->tau) ? t : t * cli->tau;
}

void
aj_cli_steady_options (const struct aj_cli *cli, const aj_params *p,
                       aj_steady_options *o)
{
  aj_steady_options_default (o, p);
  o->max_periods = cli->max_periods;
  o->tol = cli->steady_tol;
  o->nharm = cli->harmonics;
  o->method = cli->method;
  o->spin_limit = cli->spin_limit;
}



/* The common part of --help, one entry an option (NULL: a heading, shown
   when an option below it is; NULL text: the parameters, made from their
   table by param_help); the tool shows the entries it has. */
static const struct
{
  const char *option, *text;
} help_lines[] = {
  { NULL, "Steady state:\n" },
  { "method", "      --method auto|integrate|shooting|hb   integrate period after period,\n"
    "                       Newton on the period map with the monodromy matrix,\n"
    "                       or harmonic balance (a Fourier series solved by\n"
    "                       Newton, harmonics grown to the accuracy); auto\n"
    "                       balances from the linear orbit where that is cheap\n"
    "                       and its orbit stable and near the linear one, else\n"
    "                       integrates two periods and shoots when their\n"
    "                       contraction is slow (auto)\n" },
  { "spin-limit", "      --spin-limit DEG the search fails as soon as |theta - theta_rest|\n"
    "                       exceeds DEG, > 0: the joint leaves its range (180,\n"
    "                       where it turns over; inf: no limit)\n" },
  { NULL, "Relaxation (release from theta* + theta_dev with no drive; the muscles are\n"
    "off, mu_j = 0, unless --mu-j is given):\n" },
  { "theta-dev", "      --theta-dev DEG  initial deviation, non-zero; negative flexes (30)\n" },
  { "criterion", "      --criterion first|settle   first time |theta - theta*| <= |theta_dev|/e,\n"
    "                       or the last time it is above (first)\n" },
  { "max-time", "      --max-time T     give up after T units of time (1e5)\n" },
  { NULL, "Simulation (GSL odeiv2):\n" },
  { "stepper", "      --stepper NAME   auto (default), rk8pd, rkf45, rkck, rk4, rk2, rk4imp,\n"
    "                       rk2imp, rk1imp, bsimp, msadams, msbdf, rodas4 (implicit\n"
    "                       ones use the analytic Jacobian); auto: rk8pd, or rodas4\n"
    "                       when a drive period spans more than\n"
    "                       300 (1e-5/rtol)^(1/4) / max|pole| (the joint is stiff\n"
    "                       for the drive; bsimp past 5000 / max|pole| below rtol\n"
    "                       1e-10)\n" },
  { "accuracy", "      --accuracy DEG   accuracy wanted on p2p, degrees (1e-4): sets --rtol\n"
    "                       to DEG/2 in radians (at most 1e-3) and --atol to\n"
    "                       rtol/1000\n" },
  { "rtol", "      --rtol X         relative tolerance per step, in (0, 1) (from --accuracy)\n" },
  { "atol", "      --atol X         absolute tolerance per step, >= 0 (from --accuracy)\n" },
  { "max-periods", "      --max-periods N  periods allowed to reach the steady state (20000;\n"
                   "                       a subharmonic orbit, repeating every 2..8 periods,\n"
                   "                       fails sooner, and so does a motion whose largest\n"
                   "                       residual over N/8 periods has not halved twice in a\n"
                   "                       row, when a halving per N/8 periods cannot reach the\n"
                   "                       tolerance in the periods left; N >= 400)\n" },
  { "steady-tol", "      --steady-tol X   period-to-period convergence, relative to the\n"
    "                       motion's peak-to-peak (1e-9; never tighter than rtol/2)\n" },
  { "harmonics", "      --harmonics K    harmonics measured, 1..64 (8)\n" },
  { NULL, NULL },               /* the parameters (param_help) */
  { NULL, "Output:\n" },
  { "params", "      --params FILE    settings from FILE, 'key = value' lines as the\n"
    "                       output's header writes them ('#' optional): replays\n"
    "                       the run that wrote FILE; options after it override it\n" },
  { "output", "  -o, --output FILE    write to FILE (replaced only when the run succeeds;\n"
    "                       a device or FIFO is written in place, a symlink\n"
    "                       followed)\n" },
  { "tau", "      --tau S          seconds per unit time (aj-dimless prints it): add\n"
    "                       frequencies in hertz and times in seconds, as last\n"
    "                       columns or keys ending _hz and _s (inputs stay\n"
    "                       dimensionless)\n" },
  { "csv", "      --csv            comma-separated, column names as the first row\n" },
  { "json", "      --json           one JSON object: the tool, its version, every header\n"
    "                       value and every key (numbers as numbers, nan as null)\n" },
  { "header-row", "      --header-row     the column names again as the first row after the\n"
    "                       '#' header, for gnuplot's columnheader\n" },
  { "quiet", "      --quiet          no progress on stderr\n" },
  { "strict", "      --strict         any failed point is an error (exit 1)\n" },
  { "help", "      --help           this help\n" },
  { "version", "      --version        version\n" },
};

/* A default as the help shows it: %g, and from 1e5 up as 1e5. */
static void
help_number (char *buf, size_t size, double v)
{
  if (fabs (v) < 1e5)
    {
      snprintf (buf, size, "%g", v);
      return;
    }
  for (int prec = 0; prec <= 16; prec++)
    {
      snprintf (buf, size, "%.*e", prec, v);
      if (strtod (buf, NULL) == v)
        break;
    }
  char *e = strchr (buf, 'e');
  if (e)
    snprintf (e, size - (size_t) (e - buf), "e%d", atoi (e + 1));
}

/* TEXT with its lines after the first under the help's text column. */
static void
help_text (FILE *out, const char *text)
{
  for (const char *c = text; *c; c++)
    if (*c == '\n')
      fputs ("\n                       ", out);
    else
      fputc (*c, out);
}

/* The drive: the periodic kinds, and the step for a tool that takes it. */
static void
drive_help (const struct aj_cli *cli, FILE *out, const aj_param_info *info,
            const aj_params *d)
{
  fputs ("      --drive ", out);
  for (int k = 0, shown = 0; info->choices[k]; k++)
    if (choice_offered (cli, info->choices, k))
      fprintf (out, "%s%s", shown++ ? "|" : "", info->choices[k]);
  fprintf (out, "   (%s)", info->choices[d->drive]);
  if (cli->step_drive)
    {
      fputs (";\n                       ", out);
      help_text (out, info->help);
    }
  fputc ('\n', out);
}

/* One parameter's help line: the option and its value, in a column of 16
   (a choice's names: 30), what it is, its default D in parentheses (a
   choice whose help already names it in parentheses: that). */
static void
param_help_line (const struct aj_cli *cli, FILE *out, size_t i, const aj_params *d)
{
  const aj_param_info *info = aj_params_info (i);
  char left[160], def[80] = "";
  double v = 0;
  if (info->kind == AJ_PARAM_CHOICE && info->choices == aj_drive_names)
    {
      drive_help (cli, out, info, d);
      return;
    }
  int wide = info->kind == AJ_PARAM_CHOICE || info->kind == AJ_PARAM_STOPS;
  snprintf (left, sizeof left, "%s ", param_opt[i]);
  if (info->kind == AJ_PARAM_CHOICE)
    for (int k = 0; info->choices[k]; k++)
      snprintf (left + strlen (left), sizeof left - strlen (left), "%s%s", k ? "|" : "",
                info->choices[k]);
  else
    snprintf (left + strlen (left), sizeof left - strlen (left), "%s", info->value_name);
  aj_params_get (d, info->name, &v);
  if (info->kind == AJ_PARAM_CHOICE)
    snprintf (def, sizeof def, "(%s", info->choices[(int) v]);
  else if (info->kind == AJ_PARAM_STOPS && isinf (d->joint_lo) && isinf (d->joint_hi))
    snprintf (def, sizeof def, "(none");
  else if (info->kind == AJ_PARAM_STOPS)
    {
      char hi[32];
      help_number (def, sizeof def, aj_cli_degrees (d->joint_lo));
      help_number (hi, sizeof hi, aj_cli_degrees (d->joint_hi));
      snprintf (def + strlen (def), sizeof def - strlen (def), ":%s", hi);
    }
  else if (info->kind != AJ_PARAM_EFFECTIVE)   /* eta_eff has none */
    {
      def[0] = '(';
      help_number (def + 1, sizeof def - 1, info->angle ? aj_cli_degrees (v) : v);
    }
  fprintf (out, "      %-*s%s", wide ? 30 : 16, left, !wide && strlen (left) > 16 ? "  " : " ");
  help_text (out, info->help);
  if (*def && !(info->kind == AJ_PARAM_CHOICE && strstr (info->help, def)))
    fprintf (out, " %s)", def);
  fputc ('\n', out);
}

/* The model's options the tool has, then the drive's. */
static void
param_help (const struct aj_cli *cli, FILE *out)
{
  aj_params d;
  aj_params_default (&d);
  for (int joint = 1; joint >= 0; joint--)
    {
      int shown = 0;
      for (size_t i = 0; i < nparams; i++)
        if ((aj_params_info (i)->group == AJ_PARAM_JOINT) == joint
            && aj_params_info (i)->help && aj_cli_has (cli, param_opt[i] + 2))
          {
            if (!shown++)
              fputs (joint ? "Model (dimensionless):\n" : "Drive:\n", out);
            param_help_line (cli, out, i, &d);
          }
    }
}

void
aj_cli_help (const struct aj_cli *cli, FILE *out)
{
  size_t n = sizeof help_lines / sizeof help_lines[0];
  for (size_t i = 0; i < n; i++)
    {
      if (help_lines[i].text == NULL)
        {
          param_help (cli, out);
          continue;
        }
      if (help_lines[i].option)
        {
          if (aj_cli_has (cli, help_lines[i].option))
            fputs (help_lines[i].text, out);
          continue;
        }
      size_t j = i + 1;
      while (j < n && help_lines[j].option && !aj_cli_has (cli, help_lines[j].option))
        j++;
      if (j < n && help_lines[j].option)
        fputs (help_lines[i].text, out);
    }
  fputs ("Exit status: 0 ok, 1 numerical or I/O failure, 2 usage or bad parameter.\n", out);
}

void
aj_cli_help_records (FILE *out)
{
  fputs (
"No lost rows (with -o FILE): rows go to FILE.part, each written whole and\n"
"flushed as it finishes; FILE.part becomes FILE when the run is complete.\n"
"SIGINT, SIGTERM or SIGHUP (unless ignored at start) stop the run after the\n"
"rows being written; an existing FILE.part is never overwritten, and one\n"
"locked by a running run on the same -o is refused (exit 2):\n"
"      --resume         continue FILE.part from its first missing row, after\n"
"                       checking that its header is this run's; without\n"
"                       FILE.part, start from the beginning\n\n",
         out);
}


/* Seconds since an arbitrary start, monotonic. */
static double
now (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

void
aj_cli_progress (struct aj_cli *cli, size_t done, size_t total)
{
  if (cli->quiet || !isatty (STDERR_FILENO))
    return;
  if (done >= total)
    {
      aj_cli_progress_end (cli);
      fflush (stderr);
      return;
    }
  double t = now ();
  if (!cli->progress_shown && cli->progress_start == 0)
    cli->progress_start = t, cli->progress_first = done;
  /* Rate and time left from the work done in this run (a resumed run's
     earlier rows took no time here). */
  double spent = t - cli->progress_start, rate = 0;
  size_t here = done - cli->progress_first;
  if (spent > 0 && here > 0)
    rate = (double) here * cli->progress_unit / spent;
  char eta[32] = "";
  if (rate > 0)
    {
      double left = (double) (total - done) * cli->progress_unit / rate;
      if (left < 3600)
        snprintf (eta, sizeof eta, ", %.0f:%02.0f left", floor (left / 60), fmod (left, 60));
      else
        snprintf (eta, sizeof eta, ", %.1f h left", left / 3600);
    }
  fprintf (stderr, "\r%s: %zu/%zu points", cli->prog, done * cli->progress_unit,
           total * cli->progress_unit);
  if (rate > 0)
    fprintf (stderr, ", %.3g/s%s   ", rate, eta);
  cli->progress_shown = 1;
  fflush (stderr);
}

void
aj_cli_progress_end (struct aj_cli *cli)
{
  if (!cli->progress_shown)
    return;
  fprintf (stderr, "\r%*s\r", (int) strlen (cli->prog) + 72, "");
  cli->progress_shown = 0;
}

void
aj_cli_warn (struct aj_cli *cli, const char *fmt, ...)
{
  va_list ap;
  va_start (ap, fmt);
  vmessage (cli, NULL, 0, 0, fmt, ap);
  va_end (ap);
}

void
aj_cli_kinks_note (struct aj_cli *cli, const aj_linear *lin)
{
  if (!lin->kinks || (lin->k_side[0] == lin->k_side[1] && lin->c_side[0] == lin->c_side[1]))
    return;
  char terms[160] = "";
  static const char *const names[] = { "the flexor's pull-only clip", "the extensor's pull-only clip",
                                       "an end stop's spring", "an end stop's one-way damper" };
  for (int i = 0; i < 4; i++)
    if (lin->kinks & 1u << i)
      snprintf (terms + strlen (terms), sizeof terms - strlen (terms), "%s%s",
                *terms ? ", " : "", names[i]);
  aj_cli_warn (cli, "warning: the operating point is a corner of %s: k = %g and c = %g are "
               "the means of the one-sided values (k %g below theta*, %g above; c %g for "
               "omega < 0, %g for omega > 0), the linear model of a motion about it "
               "(asymjoint(7) section 4)", terms, lin->k, lin->c, lin->k_side[0],
               lin->k_side[1], lin->c_side[0], lin->c_side[1]);
}

/* The option a header line "# key = ..." of aj_params_fprint sets. */
static int
header_key_used (const struct aj_cli *cli, const char *line, size_t len)
{
  char key[64];
  const char *eq = memchr (line, '=', len);
  if (len < 2 || line[0] != '#' || eq == NULL || (size_t) (eq - line) >= sizeof key + 2)
    return 1;
  snprintf (key, sizeof key, "%.*s", (int) (eq - line - 2), line + 2);
  return key_option (cli, trim (key)) != NULL;
}

void
aj_cli_header (struct aj_cli *cli)
{
  if (cli->csv)
    return;
  fprintf (cli->out, "# %s (%s) %s\n", cli->prog, PACKAGE_NAME, aj_version ());
  /* The parameters the tool's options set, and only those: the header is
     the run's identity, and --params reads it back. */
  char *text = NULL;
  size_t len = 0;
  FILE *mem = open_memstream (&text, &len);
  if (mem == NULL)
    aj_cli_die (cli, GSL_ENOMEM, "allocating");
  aj_params_fprint (mem, &cli->p);
  if (fclose (mem) != 0)
    aj_cli_die (cli, GSL_ENOMEM, "allocating");
  for (char *line = text; line < text + len;)
    {
      char *end = memchr (line, '\n', (size_t) (text + len - line));
      size_t n = end ? (size_t) (end - line) + 1 : (size_t) (text + len - line);
      if (header_key_used (cli, line, n))
        fwrite (line, 1, n, cli->out);
      line += n;
    }
  free (text);
  if (!isnan (cli->tau))
    fprintf (cli->out, "# tau_s = %.17g\n", cli->tau);
  if (!isnan (cli->eta_eff))
    fprintf (cli->out, "# eta_eff = %.17g\n", cli->eta_eff);
  if (aj_cli_has (cli, "stepper"))
    fprintf (cli->out, "# stepper = %s\n# rtol = %.17g\n# atol = %.17g\n",
             aj_stepper_names[cli->sim.stepper], cli->sim.rtol, cli->sim.atol);
  if (aj_cli_has (cli, "max-periods"))
    fprintf (cli->out, "# max_periods = %lu\n# steady_tol = %.17g\n# harmonics = %zu\n",
             cli->max_periods, cli->steady_tol, cli->harmonics);
  if (aj_cli_has (cli, "method"))
    fprintf (cli->out, "# method = %s\n", aj_steady_method_names[cli->method]);
  if (aj_cli_has (cli, "spin-limit"))
    fprintf (cli->out, "# spin_limit_deg = %.17g\n", aj_cli_degrees (cli->spin_limit));
  if (aj_cli_has (cli, "theta-dev"))
    fprintf (cli->out, "# theta_dev_deg = %.17g\n# criterion = %s\n# max_time = %.17g\n",
             aj_cli_degrees (cli->relax.theta_dev),
             aj_relax_criterion_names[cli->relax.criterion], cli->relax.max_time);
}

void
aj_cli_comment (struct aj_cli *cli, const char *key, const char *fmt, ...)
{
  if (cli->csv)
    return;
  va_list ap;
  fprintf (cli->out, "# %s = ", key);
  va_start (ap, fmt);
  vfprintf (cli->out, fmt, ap);
  va_end (ap);
  fputc ('\n', cli->out);
}

/* Every column's and key's unit ("1": dimensionless; t: the model's unit
   of time; torque: the model's unit of torque; gains per unit activation),
   by name; names ending _deg, _db, _hz and _s by their ending. */
static const struct
{
  const char *name, *unit;
} units[] = {
  { "freq", "cycles/t" }, { "t", "t" }, { "omega_deg", "deg/t" }, { "omega_deg_s", "deg/s" },
  { "A_fl", "activation" }, { "A_ext", "activation" }, { "mag", "rad" },
  { "thd", "1" }, { "nl_ratio", "1" }, { "relax", "t" }, { "regime", "1" },
  { "floquet", "1" }, { "periods", "periods" }, { "evals", "evaluations" },
  { "spins", "turns" }, { "amp1_err", "1" }, { "branch", "1" }, { "stable", "1" },
  { "event", "word" },
  { "k", "torque/rad" }, { "c", "torque*t/rad" }, { "b_fl", "torque" }, { "b_ext", "torque" },
  { "b_drive", "torque" }, { "pole1_re", "1/t" }, { "pole1_im", "rad/t" },
  { "pole2_re", "1/t" }, { "pole2_im", "rad/t" }, { "wn", "rad/t" }, { "zeta", "1" },
  { "fn", "cycles/t" }, { "dc_gain", "rad" }, { "bandwidth", "cycles/t" },
  { "resonance_freq", "cycles/t" }, { "resonance_peak", "rad" }, { "regime_name", "text" },
  { "overshoot", "percent" }, { "peak_time", "t" }, { "rise_time", "t" },
  { "settling_time", "t" }, { "tau_relax", "t" }, { "tau_lin", "t" }, { "damping", "text" },
  { "wn_rad_s", "rad/s" }, { "relax_s", "s" },
  /* the dimensionless groups (aj-dimless's keys, aj-map's axes) */
  { "eta_a", "1" }, { "eta_fl", "1" }, { "eta_ext", "1" }, { "eta_eff", "1" }, { "eta_p", "1" },
  { "mu_j", "1" }, { "mu_m", "1" }, { "gamma", "1" }, { "inertia", "1" }, { "lmin", "1" },
  { "lmin_fl", "1" }, { "lmin_ext", "1" }, { "amplitude", "activation" },
};

static const char *
unit_of (const char *name, size_t len)
{
  for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
    if (strlen (units[i].name) == len && strncmp (units[i].name, name, len) == 0)
      return units[i].unit;
  static const struct { const char *end, *unit; } ends[] = {
    { "_deg", "deg" }, { "_db", "dB" }, { "_hz", "Hz" }, { "_s", "s" },
  };
  for (size_t i = 0; i < sizeof ends / sizeof ends[0]; i++)
    {
      size_t n = strlen (ends[i].end);
      if (len > n && strncmp (name + len - n, ends[i].end, n) == 0)
        return ends[i].unit;
    }
  return "?";
}

void
aj_cli_units (struct aj_cli *cli, const char *names)
{
  if (cli->csv)
    return;
  fputs ("# units:", cli->out);
  for (const char *c = names; *c;)
    {
      size_t n = strcspn (c, " ");
      if (n)
        fprintf (cli->out, " %.*s=%s", (int) n, c, unit_of (c, n));
      c += n + (c[n] == ' ');
    }
  fputc ('\n', cli->out);
}

void
aj_cli_columns (struct aj_cli *cli, const char *names)
{
  if (!cli->csv)
    {
      if (strcmp (names, "key value") != 0)   /* a key-value tool names its keys' units */
        aj_cli_units (cli, names);
      fprintf (cli->out, "# %s\n", names);
      if (cli->header_row)      /* for gnuplot's columnheader */
        fprintf (cli->out, "%s\n", names);
      return;
    }
  for (const char *c = names; *c; c++)
    fputc (*c == ' ' ? ',' : *c, cli->out);
  fputc ('\n', cli->out);
}

void
aj_cli_field (struct aj_cli *cli, double v)
{
  if (!cli->csv_first)
    fputc (cli->csv ? ',' : ' ', cli->out);
  cli->csv_first = 0;
  if (isnan (v))
    fputs ("nan", cli->out);
  else
    fprintf (cli->out, "%.12g", v);
}

void
aj_cli_field_text (struct aj_cli *cli, const char *text)
{
  if (!cli->csv_first)
    fputc (cli->csv ? ',' : ' ', cli->out);
  cli->csv_first = 0;
  fputs (text, cli->out);
}

void
aj_cli_end_row (struct aj_cli *cli)
{
  fputc ('\n', cli->out);
  cli->csv_first = 1;
}

void
aj_cli_blank_line (struct aj_cli *cli)
{
  if (!cli->csv)
    fputc ('\n', cli->out);
}

void
aj_cli_kv (struct aj_cli *cli, const char *key, double v)
{
  fprintf (cli->out, "%s%c", key, cli->csv ? ',' : ' ');
  cli->csv_first = 1;
  aj_cli_field (cli, v);
  aj_cli_end_row (cli);
}

void
aj_cli_kv_text (struct aj_cli *cli, const char *key, const char *text)
{
  fprintf (cli->out, "%s%c%s\n", key, cli->csv ? ',' : ' ', text);
}
