/* aj-linear: the operating point and its linear summary, one key a line. */
#include <config.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_complex.h>
#include <gsl/gsl_errno.h>
#include "cli.h"

#define DEG AJ_CLI_DEG

static struct aj_cli cli;

static void
usage (int status)
{
  if (status != AJ_EXIT_OK)
    aj_cli_usage_error (&cli, "bad usage");
  printf ("Usage: %s [OPTION]...\n"
          "Linearise the joint about its operating point (the stable equilibrium\n"
          "at constant activations --op-fl, --op-ext nearest the rest angle) and\n"
          "print its summary as 'key value' lines: theta_star_deg k c b_fl b_ext\n"
          "pole1_re pole1_im pole2_re pole2_im wn zeta dc_gain bandwidth\n"
          "resonance_freq resonance_peak p_rigid_deg mag phase_deg lin_p2p_deg\n"
          "rho_db regime regime_name.  wn is in rad per unit time; bandwidth and\n"
          "resonance_freq in cycles per unit time; mag, phase_deg, lin_p2p_deg,\n"
          "rho_db and regime are at --freq under the --drive.\n\n", cli.prog);
  aj_cli_help_common (stdout);
  exit (AJ_EXIT_OK);
}

static const char *const regime_names[] = { "undefined", "pass-through",
                                            "low-pass", "stop-band" };

/* At extreme parameters (inertia beyond about 1e304 with k 2002, where
   4 k J overflows) the poles and the response at --freq leave double range:
   those keys print inf or nan, which the model never gives.  Say which. */
static void
overflow_warning (const aj_summary *s)
{
  const struct { const char *key; double v; } keys[] = {
    { "pole1_re", GSL_REAL (s->lin.pole[0]) }, { "pole1_im", GSL_IMAG (s->lin.pole[0]) },
    { "pole2_re", GSL_REAL (s->lin.pole[1]) }, { "pole2_im", GSL_IMAG (s->lin.pole[1]) },
    { "wn", s->lin.wn }, { "zeta", s->lin.zeta }, { "bandwidth", s->dc_gain > 0 ? s->bandwidth : 0 },
    { "mag", s->at.mag }, { "phase_deg", s->at.phase }, { "lin_p2p_deg", s->at.p2p },
    { "rho_db", s->p_rigid > 0 ? s->at.rho_db : 0 },
  };
  char list[256] = "";
  for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
    if (!isfinite (keys[i].v))
      snprintf (list + strlen (list), sizeof list - strlen (list), " %s", keys[i].key);
  if (*list)
    fprintf (stderr, "%s: warning: the linearisation leaves double range at these parameters "
             "(k %g, c %g, inertia %g):%s not finite\n", cli.prog, s->lin.k, s->lin.c,
             cli.p.inertia, list);
}

int
main (int argc, char **argv)
{
  static const struct option longopts[] = { AJ_CLI_LONGOPTS, { NULL, 0, NULL, 0 } };
  int c;
  aj_cli_init (&cli, "aj-linear");
  aj_cli_longopts (&cli, longopts);
  while ((c = getopt_long (argc, argv, AJ_CLI_SHORTOPTS, longopts, NULL)) != -1)
    if (!aj_cli_common (&cli, c, optarg, argv, usage))
      usage (AJ_EXIT_USAGE);
  aj_cli_ready (&cli, argc, argv);

  aj_response *r = aj_response_alloc (AJ_RESPONSE_SAMPLES);
  aj_summary s;
  if (r == NULL)
    aj_cli_die (&cli, GSL_ENOMEM, "allocating");
  int status = aj_summary_eval (r, &cli.p, &s);
  if (status)
    aj_cli_die (&cli, status, "linearising");
  overflow_warning (&s);

  aj_cli_header (&cli);
  aj_cli_columns (&cli, "key value");
  aj_cli_kv (&cli, "theta_star_deg", s.lin.theta_star * DEG);
  aj_cli_kv (&cli, "k", s.lin.k);
  aj_cli_kv (&cli, "c", s.lin.c);
  aj_cli_kv (&cli, "b_fl", s.lin.b[AJ_FL]);
  aj_cli_kv (&cli, "b_ext", s.lin.b[AJ_EXT]);
  aj_cli_kv (&cli, "pole1_re", GSL_REAL (s.lin.pole[0]));
  aj_cli_kv (&cli, "pole1_im", GSL_IMAG (s.lin.pole[0]));
  aj_cli_kv (&cli, "pole2_re", GSL_REAL (s.lin.pole[1]));
  aj_cli_kv (&cli, "pole2_im", GSL_IMAG (s.lin.pole[1]));
  aj_cli_kv (&cli, "wn", s.lin.wn);
  aj_cli_kv (&cli, "zeta", s.lin.zeta);
  aj_cli_kv (&cli, "dc_gain", s.dc_gain);
  aj_cli_kv (&cli, "bandwidth", s.bandwidth);
  aj_cli_kv (&cli, "resonance_freq", s.resonance_freq);
  aj_cli_kv (&cli, "resonance_peak", s.resonance_peak);
  aj_cli_kv (&cli, "p_rigid_deg", s.p_rigid * DEG);
  aj_cli_kv (&cli, "mag", s.at.mag);
  aj_cli_kv (&cli, "phase_deg", s.at.phase * DEG);
  aj_cli_kv (&cli, "lin_p2p_deg", s.at.p2p * DEG);
  aj_cli_kv (&cli, "rho_db", s.at.rho_db);
  aj_cli_kv (&cli, "regime", s.at.regime);
  aj_cli_kv_text (&cli, "regime_name", regime_names[s.at.regime]);
  if (!isnan (cli.tau))         /* the same, in SI units */
    {
      aj_cli_kv (&cli, "freq_hz", aj_cli_hz (&cli, cli.p.freq));
      aj_cli_kv (&cli, "wn_rad_s", aj_cli_hz (&cli, s.lin.wn));
      aj_cli_kv (&cli, "bandwidth_hz", aj_cli_hz (&cli, s.bandwidth));
      aj_cli_kv (&cli, "resonance_hz", aj_cli_hz (&cli, s.resonance_freq));
    }
  aj_response_free (r);
  return aj_cli_finish (&cli);
}
