/* fuzz-options: the command-line parser every tool shares (bin/cli.c) on
   arbitrary argument vectors: one argument per line of the input.  Either
   the parser refuses (a usage error, caught here instead of exiting) or the
   parameter set and integrator settings it produces are valid. */
#include <config.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "fuzz.h"

static jmp_buf escape;

static void
usage (int status)
{
  longjmp (escape, status + 1);
}

int
LLVMFuzzerTestOneInput (const uint8_t *data, size_t size)
{
  enum { MAXARGS = 24, MAXLEN = 512 };
  static char text[MAXARGS * MAXLEN];
  static struct option longopts[] = {
    AJ_CLI_LONGOPTS, AJ_CLI_SIM_LONGOPTS, AJ_CLI_STEADY_LONGOPTS, AJ_CLI_RELAX_LONGOPTS,
    AJ_CLI_RECORD_LONGOPTS, { NULL, 0, NULL, 0 }
  };
  char *argv[MAXARGS + 2];
  int argc = 0;
  if (size >= sizeof text)
    return 0;
  memcpy (text, data, size);
  text[size] = '\0';
  argv[argc++] = "aj-fuzz";
  for (char *s = text, *nl; s && argc <= MAXARGS; s = nl)
    {
      nl = strchr (s, '\n');
      if (nl)
        *nl++ = '\0';
      argv[argc++] = s;
      if (!nl)
        break;
    }
  argv[argc] = NULL;

  struct aj_cli cli;
  /* Redirect the parser's exits here; stderr stays, as a tool's would. */
  aj_cli_escape = &escape;
  if (setjmp (escape) == 0)
    {
      int c;
      aj_cli_init (&cli, "aj-fuzz");
      const struct option *opts = aj_cli_longopts (&cli, longopts);
      cli.simulates = 1;
      optind = 0;               /* GNU getopt: start over */
      while ((c = getopt_long (argc, argv, AJ_CLI_SHORTOPTS, opts, NULL)) != -1)
        if (!aj_cli_common (&cli, c, optarg, argv))
          usage (AJ_EXIT_USAGE);
      /* Nothing is written: no output file, no records. */
      cli.out_path = NULL, cli.resume = 0;
      aj_cli_ready (&cli, argc, argv);
      const char *bad = NULL;
      if (aj_params_check (&cli.p, &bad) != AJ_OK || aj_sim_options_check (&cli.sim, &bad) != AJ_OK)
        fuzz_fail ("the parser accepted an invalid set (%s)", bad);
      if (!(cli.spin_limit > 0))
        fuzz_fail ("the parser accepted --spin-limit %g", cli.spin_limit);
      aj_linear lin;
      int st = aj_linear_at (&cli.p, &lin);
      if (st == AJ_OK && !(isfinite (lin.k) && isfinite (lin.c) && isfinite (lin.theta_star)))
        fuzz_fail ("aj_linear_at returned OK with k %g, c %g", lin.k, lin.c);
    }
  aj_cli_escape = NULL;
  return 0;
}
