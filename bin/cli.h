/* cli.h: what every asymjoint tool shares: the common options (model, drive,
   operating point, output), strict number parsing, one-line diagnostics,
   the "# key = value" header, rows and exit codes. */
#ifndef AJ_CLI_H
#define AJ_CLI_H

#include <getopt.h>
#include <setjmp.h>
#include <signal.h>
#include <stdio.h>
#include "asymjoint.h"

enum { AJ_EXIT_OK = 0, AJ_EXIT_FAIL = 1, AJ_EXIT_USAGE = 2 };

/* Option codes: the common ones, then each tool's from AJ_CLI_TOOL up. */
enum
{
  AJ_OPT_HELP = 256, AJ_OPT_VERSION, AJ_OPT_CSV, AJ_OPT_QUIET, AJ_OPT_STRICT,
  AJ_OPT_STEPPER, AJ_OPT_RTOL, AJ_OPT_ATOL, AJ_OPT_MAX_PERIODS,
  AJ_OPT_STEADY_TOL, AJ_OPT_HARMONICS, AJ_OPT_THETA_DEV, AJ_OPT_CRITERION,
  AJ_OPT_MAX_TIME, AJ_OPT_METHOD, AJ_OPT_ACCURACY, AJ_OPT_RESUME, AJ_OPT_TAU,
  AJ_OPT_JSON, AJ_OPT_HEADER_ROW, AJ_OPT_SPIN_LIMIT, AJ_OPT_PARAMS,
  AJ_OPT_PARAM,              /* AJ_OPT_PARAM + i: the parameter aj_params_info (i) */
  AJ_OPT_PARAM_GROUP = AJ_OPT_PARAM + 64,   /* + an aj_param_group: see below */
  AJ_CLI_TOOL = 512
};

/* Options are grouped by what they set; each tool lists the groups it
   uses, and no other option is accepted (or written in its header). */
#define AJ_CLI_OUTPUT_LONGOPTS \
  { "help", no_argument, NULL, AJ_OPT_HELP }, \
  { "version", no_argument, NULL, AJ_OPT_VERSION }, \
  { "params", required_argument, NULL, AJ_OPT_PARAMS }, \
  { "output", required_argument, NULL, 'o' }, \
  { "csv", no_argument, NULL, AJ_OPT_CSV }, \
  { "tau", required_argument, NULL, AJ_OPT_TAU }

/* The model parameters of a group (aj_params_info): a placeholder that
   aj_cli_longopts replaces with one option per parameter of GROUP, named
   after it ("--eta-fl" for eta_fl), in the table's order. */
#define AJ_CLI_PARAM_LONGOPTS(group) { "", no_argument, NULL, AJ_OPT_PARAM_GROUP + (group) }

/* The joint itself: every tool with a model. */
#define AJ_CLI_MODEL_LONGOPTS AJ_CLI_PARAM_LONGOPTS (AJ_PARAM_JOINT)

/* The drive's kind and amplitude; its frequency and phase, for the tools
   that do not sweep or ignore them. */
#define AJ_CLI_DRIVE_LONGOPTS AJ_CLI_PARAM_LONGOPTS (AJ_PARAM_DRIVE)
#define AJ_CLI_FREQ_LONGOPTS AJ_CLI_PARAM_LONGOPTS (AJ_PARAM_FREQ)
#define AJ_CLI_PHASE_LONGOPTS AJ_CLI_PARAM_LONGOPTS (AJ_PARAM_PHASE)
/* The constant activations the drive rides on (and the joint rests at). */
#define AJ_CLI_OPPOINT_LONGOPTS AJ_CLI_PARAM_LONGOPTS (AJ_PARAM_OPPOINT)
/* The thresholds of the regime column. */
#define AJ_CLI_REGIME_LONGOPTS AJ_CLI_PARAM_LONGOPTS (AJ_PARAM_REGIME)
/* Progress and notes on stderr; failed points of a grid. */
#define AJ_CLI_QUIET_LONGOPTS \
  { "quiet", no_argument, NULL, AJ_OPT_QUIET }
#define AJ_CLI_STRICT_LONGOPTS \
  { "strict", no_argument, NULL, AJ_OPT_STRICT }

/* All of the above (aj-map, whose axes reach every parameter; the fuzzer). */
#define AJ_CLI_LONGOPTS \
  AJ_CLI_OUTPUT_LONGOPTS, AJ_CLI_MODEL_LONGOPTS, AJ_CLI_DRIVE_LONGOPTS, \
  AJ_CLI_FREQ_LONGOPTS, AJ_CLI_PHASE_LONGOPTS, AJ_CLI_OPPOINT_LONGOPTS, \
  AJ_CLI_REGIME_LONGOPTS, AJ_CLI_QUIET_LONGOPTS, AJ_CLI_STRICT_LONGOPTS

/* Tools that integrate take these. */
#define AJ_CLI_INTEGRATOR_LONGOPTS \
  { "stepper", required_argument, NULL, AJ_OPT_STEPPER }, \
  { "rtol", required_argument, NULL, AJ_OPT_RTOL }, \
  { "atol", required_argument, NULL, AJ_OPT_ATOL }, \
  { "accuracy", required_argument, NULL, AJ_OPT_ACCURACY }

/* Tools that integrate to a periodic steady state take these too. */
#define AJ_CLI_SIM_LONGOPTS \
  AJ_CLI_INTEGRATOR_LONGOPTS, \
  { "max-periods", required_argument, NULL, AJ_OPT_MAX_PERIODS }, \
  { "steady-tol", required_argument, NULL, AJ_OPT_STEADY_TOL }, \
  { "harmonics", required_argument, NULL, AJ_OPT_HARMONICS }

/* Tools that find periodic steady states (aj-sweep, aj-map) take these. */
#define AJ_CLI_STEADY_LONGOPTS \
  { "method", required_argument, NULL, AJ_OPT_METHOD }, \
  { "spin-limit", required_argument, NULL, AJ_OPT_SPIN_LIMIT }

/* Tools that write independent records (rows) one at a time, flushed as
   they finish, take these: aj-sweep, aj-map. */
#define AJ_CLI_RECORD_LONGOPTS \
  { "resume", no_argument, NULL, AJ_OPT_RESUME }

/* Key-value tools (aj-linear, aj-relax, aj-dimless) take these. */
#define AJ_CLI_KV_LONGOPTS \
  { "json", no_argument, NULL, AJ_OPT_JSON }

/* Table tools (aj-bode, aj-sim, aj-sweep, aj-map) take these. */
#define AJ_CLI_TABLE_LONGOPTS \
  { "header-row", no_argument, NULL, AJ_OPT_HEADER_ROW }

/* Tools that relax the joint (aj-relax, aj-map) take these. */
#define AJ_CLI_RELAX_LONGOPTS \
  { "theta-dev", required_argument, NULL, AJ_OPT_THETA_DEV }, \
  { "criterion", required_argument, NULL, AJ_OPT_CRITERION }, \
  { "max-time", required_argument, NULL, AJ_OPT_MAX_TIME }

/* Radians to degrees, for the columns ending in _deg. */
#define AJ_CLI_DEG (180 / 3.14159265358979323846)

/* getopt_long's short options; a leading ':' lets us word the errors. */
#define AJ_CLI_SHORTOPTS ":o:"

/* A header key that is not an option: a result (CODE 0, skipped by
   --params) or a setting the tool's option function takes as CODE. */
struct aj_cli_key
{
  const char *key;
  int code;
};

struct aj_cli
{
  const char *prog;          /* the tool's name, for messages */
  const struct option *longopts;     /* the tool's options (aj_cli_longopts) */
  struct option opts[192];   /* they, the parameter groups filled in */
  int (*option) (int c, const char *arg);   /* its own, or 0 */
  void (*describe) (FILE *out);      /* --help's own part */
  int help_complete;         /* describe writes all of --help */
  const struct aj_cli_key *keys;     /* its other header keys, NULL-ended */
  const char *params_where;  /* "FILE:LINE" while --params FILE is read */
  int eta_eff_from_file;     /* eta_eff came from --params */
  aj_params p;               /* defaults, then what the options say */
  FILE *out;                 /* stdout, or the temporary behind -o */
  const char *out_path;      /* -o FILE, or NULL */
  char *target;              /* -o FILE with its symlinks followed: what is replaced */
  char *tmp_path;            /* written, then renamed to target at the end */
  int direct;                /* -o names a device, FIFO or socket: written in place */
  int out_fd;                /* its descriptor, until a record tool's rows begin */
  int progress_shown;        /* a progress line is on the terminal */
  size_t progress_unit;      /* points per unit of aj_cli_progress (1; a map: a row's) */
  double progress_start;     /* when the first progress was reported (0: not yet) */
  size_t progress_first;     /* the count done then */
  int csv, quiet, strict;
  int json;                  /* --json: the header and keys as one JSON object */
  int header_row;            /* --header-row: column names as the first data row too */
  FILE *json_dest;           /* with --json, where the object goes (cli->out gathers) */
  char *json_text;           /* what the tool wrote, turned into JSON at the end */
  size_t json_len;
  double tau;                /* --tau, seconds per unit time; NaN: not given */
  double eta_eff;            /* NaN unless --eta-eff was given */
  const char *eta_option;    /* the last --eta-a/--eta-fl/--eta-ext given */
  int mu_j_given;            /* --mu-j was on the command line */
  int csv_first;             /* no field written on the current CSV row yet */
  int simulates;             /* the tool integrates (the stiffness note) */
  int step_drive;            /* --drive step is taken (aj-sim: a time series) */
  aj_sim_options sim;        /* integrator settings */
  unsigned long max_periods; /* steady-state settings, applied by */
  double steady_tol;         /* aj_cli_steady_options */
  size_t harmonics;
  aj_steady_method method;   /* --method */
  double spin_limit;         /* --spin-limit, rad (INFINITY: none) */
  double accuracy;           /* --accuracy, rad: sets rtol and atol unless given */
  int rtol_given, atol_given;
  aj_relax_options relax;    /* --theta-dev, --criterion, --max-time */
  /* Record output (aj_cli_begin_records): with -o FILE the rows go to
     FILE.part, flushed one whole record at a time, renamed to FILE when the
     run is complete; --resume continues FILE.part. */
  int records;               /* the tool writes records */
  int resume;                /* --resume */
  int keep_part;             /* FILE.part holds finished rows: never remove it */
  char *part_path;           /* FILE.part */
  char *head;                /* the header, gathered before it is written */
  size_t head_len;
  size_t records_done;       /* complete records already in FILE.part */
  char *resumed;             /* their text, when the tool asked for it */
  char *rowbuf;              /* the output buffer: one record fits */
  int write_errno;           /* why the first failed write failed, or 0 */
};

/* Defaults, GSL's aborting error handler off. */
void aj_cli_init (struct aj_cli *cli, const char *prog);

/* The tool's options LONGOPTS with each AJ_CLI_PARAM_LONGOPTS placeholder
   replaced by its parameters' options, in cli->opts; they become
   cli->longopts, for getopt_long. */
const struct option *aj_cli_longopts (struct aj_cli *cli, const struct option *longopts);
/* The code of the tool's long option NAME, or -1. */
int aj_cli_code (const struct aj_cli *cli, const char *name);

/* Parse the command line: each option goes to OPTION (the tool's own; it
   returns 0 for one it does not know), then to aj_cli_common; --params FILE
   is read in its place, each "key = value" line given as the option KEY
   names (see aj_cli_params).  LONGOPTS (aj_cli_longopts) decide the tool's
   options, its --help and which parameters its header writes.  --help
   writes DESCRIBE's text, then (unless cli->help_complete) the record
   protocol's for a tool with --resume and the common options the tool has
   (aj_cli_help), and exits 0. */
void aj_cli_options (struct aj_cli *cli, int argc, char **argv,
                     const struct option *longopts,
                     int (*option) (int c, const char *arg),
                     void (*describe) (FILE *out));
/* Apply the parameter file PATH (--params): blank lines and '#' lines
   other than "# NAME = value" (NAME letters, digits, '_') are skipped;
   "key = value" (or "key=value"), and "# NAME = value" as headers write it,
   is the option --KEY (underscores as dashes, a trailing _deg or _s
   dropped when no option has the full name) given VALUE, or one of
   cli->keys; in a tool's output (first line "# TOOL (asymjoint) ...") the
   first line not starting with '#' ends the header.  Anything else, an unknown key, or an
   option that is not a setting (-o, --params, --resume, ...) is a usage
   error naming the file, the line and the key. */
void aj_cli_params (struct aj_cli *cli, const char *path);
/* The tool has the long option NAME. */
int aj_cli_has (const struct aj_cli *cli, const char *name);

/* Handle a common option C (returns 1), or return 0 if C is not one.
   A getopt error ('?' or ':') is a usage error. */
int aj_cli_common (struct aj_cli *cli, int c, const char *arg, char **argv);

/* After the options: apply --eta-eff, check the set, reject stray operands,
   open the output.  Exits 2 on a usage error. */
void aj_cli_ready (struct aj_cli *cli, int argc, char **argv);

/* The steady-state options for the current parameters and the tool's
   --max-periods, --steady-tol, --harmonics, --method, --spin-limit. */
void aj_cli_steady_options (const struct aj_cli *cli, const aj_params *p,
                            aj_steady_options *o);
/* Print the common part of --help: the steady-state, relaxation,
   simulation, model, drive and output options the tool has. */
void aj_cli_help (const struct aj_cli *cli, FILE *out);
void aj_cli_help_records (FILE *out);
/* Progress on stderr when it is a terminal and --quiet is not given:
   "PROG: DONE/TOTAL points, RATE/s, M:SS left" (counts times
   cli->progress_unit), erased when DONE == TOTAL or by aj_cli_progress_end,
   which every diagnostic calls first so that no message shares its line. */
void aj_cli_progress (struct aj_cli *cli, size_t done, size_t total);
void aj_cli_progress_end (struct aj_cli *cli);
/* A warning when LIN's operating point is a corner of the torque (a
   pull-only muscle's force exactly 0, a stop): which term, and the
   one-sided stiffnesses and damping whose means k and c are.  Nothing
   when the one-sided values agree. */
void aj_cli_kinks_note (struct aj_cli *cli, const aj_linear *lin);
/* "PROG: MESSAGE" on stderr, a warning: the run goes on. */
void aj_cli_warn (struct aj_cli *cli, const char *fmt, ...)
  __attribute__ ((format (printf, 2, 3)));

/* Strict numbers: the whole string, finite; exit 2 with one line otherwise. */
double aj_cli_double (struct aj_cli *cli, const char *opt, const char *arg);
double aj_cli_positive (struct aj_cli *cli, const char *opt, const char *arg);
double aj_cli_nonneg (struct aj_cli *cli, const char *opt, const char *arg);
long aj_cli_count (struct aj_cli *cli, const char *opt, const char *arg,
                   long min, long max);
/* An angle in degrees, in radians; the one whose header value
   (aj_cli_degrees) is ARG's number when there is one, so that a header
   read back with --params gives the same radians. */
double aj_cli_angle (struct aj_cli *cli, const char *opt, const char *arg);
/* Radians in degrees, as the header writes them. */
double aj_cli_degrees (double rad);
/* An enumeration by exact name, e.g. aj_drive_names. */
int aj_cli_choice (struct aj_cli *cli, const char *opt, const char *arg,
                   const char *const names[]);

/* The tools' exits (usage errors, aj_cli_die, --version) go through here:
   exit (STATUS), or, when a harness has set aj_cli_escape (the fuzzer, whose
   process must live on), longjmp there with STATUS + 1. */
extern jmp_buf *aj_cli_escape;
void aj_cli_exit (int status) __attribute__ ((noreturn));

/* The one error exit, as coreutils' error(): "PROG: MESSAGE[: strerror
   (ERRNUM)]" on stderr; unless STATUS is 0, remove what the run must not
   leave (aj_cli_cleanup) and exit with STATUS. */
void aj_cli_error (struct aj_cli *cli, int status, int errnum, const char *fmt, ...)
  __attribute__ ((format (printf, 4, 5)));
/* "PROG: MESSAGE; try 'PROG --help'" on stderr, cleanup, exit 2. */
void aj_cli_usage_error (struct aj_cli *cli, const char *fmt, ...)
  __attribute__ ((format (printf, 2, 3), noreturn));
/* "PROG: WHAT: <aj_strerror (status)>" on stderr, exit 1. */
void aj_cli_die (struct aj_cli *cli, int status, const char *what)
  __attribute__ ((noreturn));
/* --version. */
void aj_cli_version (struct aj_cli *cli) __attribute__ ((noreturn));

/* Output: the header (tool, version, every parameter), extra "# key = value"
   lines, the column names, rows, key-value lines. */
void aj_cli_header (struct aj_cli *cli);
void aj_cli_comment (struct aj_cli *cli, const char *key, const char *fmt, ...)
  __attribute__ ((format (printf, 3, 4)));
void aj_cli_columns (struct aj_cli *cli, const char *names);
/* "# units: NAME=UNIT ..." for the space-separated NAMES (aj_cli_columns
   writes it above a table's column names; key-value tools call it with
   their keys). */
void aj_cli_units (struct aj_cli *cli, const char *names);
void aj_cli_field (struct aj_cli *cli, double v);
void aj_cli_field_text (struct aj_cli *cli, const char *text);   /* a word, as a field */
void aj_cli_end_row (struct aj_cli *cli);
void aj_cli_blank_line (struct aj_cli *cli);
void aj_cli_kv (struct aj_cli *cli, const char *key, double v);
void aj_cli_kv_text (struct aj_cli *cli, const char *key, const char *text);

/* Units (--tau): a frequency in hertz and a time in seconds, for the
   columns and keys ending _hz and _s that tools add when --tau is given
   (unchanged without it). */
double aj_cli_hz (const struct aj_cli *cli, double f);
double aj_cli_seconds (const struct aj_cli *cli, double t);

/* Output (record.c).  Open -o's target (after the options, from
   aj_cli_ready): a regular or missing FILE through a temporary (FILE.part
   for record tools) renamed over it at the end; a device, FIFO or socket
   written in place; a symlink followed.  A directory or '' is a usage
   error, before any work. */
void aj_cli_open_output (struct aj_cli *cli);
/* Remove the temporary behind -o; say where a record tool's finished rows
   are.  Every error exit calls it. */
void aj_cli_cleanup (struct aj_cli *cli);
/* The flag the stop signals set (their number; 0: none), for the library's
   cancellation hooks. */
const volatile sig_atomic_t *aj_cli_stop_flag (void);

/* Record output, for tools that set cli->records before aj_cli_ready.
   Between aj_cli_ready and this call the tool writes its header (it is
   gathered in memory); this writes it, or with --resume checks it against
   FILE.part (a mismatch is a usage error) and keeps the complete records
   found there, LINES newlines each: cli->records_done of them, their text in
   cli->resumed if WANT_TEXT.  RECORD_BYTES bounds one record, so that each
   is written whole.  FILE.part is locked (fcntl) for the whole run: a second
   run on the same -o is a usage error naming the holder's process.
   SIGINT, SIGTERM and SIGHUP (those not ignored at start) then stop the run
   at the next record boundary (aj_cli_end_record). */
void aj_cli_begin_records (struct aj_cli *cli, size_t lines, size_t record_bytes,
                           int want_text);
/* After each record: write it out; the signal number if one asked to stop,
   else 0. */
int aj_cli_end_record (struct aj_cli *cli);
/* Stop after a signal: close the output, say where the finished rows are,
   and die of the signal. */
void aj_cli_interrupted (struct aj_cli *cli, int sig) __attribute__ ((noreturn));

/* With --json, turn what the tool wrote into the JSON object and write it
   (aj_cli_finish calls it). */
void aj_cli_json_flush (struct aj_cli *cli);

/* Close the output (renaming -o's temporary or FILE.part into place) and
   return the exit status: 0, or 1 after a write error. */
int aj_cli_finish (struct aj_cli *cli);

#endif
