/* aj-relax: the passive relaxation time of the joint (paper Fig. 2). */
#include <config.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include "cli.h"

#define DEG AJ_CLI_DEG

static struct aj_cli cli;

/* --help's own part (the common options follow: aj_cli_options). */
static void
describe (FILE *out)
{
  fprintf (out, "Usage: %s [OPTION]...\n"
                "Release the joint at rest from theta* + theta_dev with no drive and\n"
                "print 'key value' lines: tau_relax (the model, by event detection),\n"
                "tau_lin (its linearisation at theta*, in closed form), damping (over,\n"
                "critical or under, from the linear eigenvalues), theta_star_deg, k, c.\n"
                "theta* is theta_rest unless --gravity printed moves it.  The muscles\n"
                "are off (mu_j = 0, the paper's passive joint) unless --mu-j is given;\n"
                "then they act at the operating-point activation.  A joint that has\n"
                "not relaxed by --max-time is a failure (exit 1).\n\n", cli.prog);
}

int
main (int argc, char **argv)
{
  /* No drive and no regime: the joint is released at rest, its muscles
     (with --mu-j) at the operating-point activations. */
  static const struct option longopts[] = {
    AJ_CLI_OUTPUT_LONGOPTS, AJ_CLI_KV_LONGOPTS, AJ_CLI_MODEL_LONGOPTS, AJ_CLI_OPPOINT_LONGOPTS,
    AJ_CLI_QUIET_LONGOPTS, AJ_CLI_INTEGRATOR_LONGOPTS, AJ_CLI_RELAX_LONGOPTS,
    { NULL, 0, NULL, 0 }
  };
  aj_cli_init (&cli, "aj-relax");
  cli.simulates = 1;
  aj_cli_options (&cli, argc, argv, longopts, NULL, describe);
  if (!cli.mu_j_given)
    cli.p.mu_j = 0;
  aj_cli_ready (&cli, argc, argv);
  const aj_relax_options ro = cli.relax;
  cli.p.drive = AJ_DRIVE_NONE;
  cli.p.amplitude = 0;

  aj_sim *sim = aj_sim_alloc (&cli.p, &cli.sim);
  if (sim == NULL)
    aj_cli_die (&cli, GSL_ENOMEM, "allocating");
  aj_relax_result res;
  int status = aj_relax_run (sim, &cli.p, &ro, &res);
  if (status == AJ_ENORELAX)
    aj_cli_error (&cli, AJ_EXIT_FAIL, 0, "never relaxed within --max-time %g", ro.max_time);
  if (status)
    aj_cli_die (&cli, status, "relaxing");
  aj_sim_free (sim);

  aj_cli_header (&cli);
  aj_cli_units (&cli, isnan (cli.tau) ? "tau_relax tau_lin damping theta_star_deg k c"
                      : "tau_relax tau_lin damping theta_star_deg k c tau_relax_s tau_lin_s");
  aj_cli_columns (&cli, "key value");
  aj_cli_kv (&cli, "tau_relax", res.tau_relax);
  aj_cli_kv (&cli, "tau_lin", res.tau_lin);
  aj_cli_kv_text (&cli, "damping", aj_damping_names[res.damping]);
  aj_cli_kv (&cli, "theta_star_deg", res.theta_star * DEG);
  aj_cli_kv (&cli, "k", res.k);
  aj_cli_kv (&cli, "c", res.c);
  if (!isnan (cli.tau))
    {
      aj_cli_kv (&cli, "tau_relax_s", aj_cli_seconds (&cli, res.tau_relax));
      aj_cli_kv (&cli, "tau_lin_s", aj_cli_seconds (&cli, res.tau_lin));
    }
  return aj_cli_finish (&cli);
}
