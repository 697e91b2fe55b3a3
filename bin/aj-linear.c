/* aj-linear: the operating point and its linear summary, one key a line. */
#include <config.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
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
  aj_cli_help (&cli, stdout);
  exit (AJ_EXIT_OK);
}

static const char *const regime_names[] = { "undefined", "pass-through",
                                            "low-pass", "stop-band" };

int
main (int argc, char **argv)
{
  /* --freq sets where mag, rho and the regime are evaluated; the phase
     moves nothing that aj-linear prints. */
  static const struct option longopts[] = {
    AJ_CLI_OUTPUT_LONGOPTS, AJ_CLI_MODEL_LONGOPTS, AJ_CLI_DRIVE_LONGOPTS, AJ_CLI_FREQ_LONGOPTS,
    AJ_CLI_OPPOINT_LONGOPTS, AJ_CLI_REGIME_LONGOPTS, { NULL, 0, NULL, 0 }
  };
  aj_cli_init (&cli, "aj-linear");
  aj_cli_options (&cli, argc, argv, longopts, NULL, usage);
  aj_cli_ready (&cli, argc, argv);

  aj_response *r = aj_response_alloc (AJ_RESPONSE_SAMPLES);
  aj_summary s;
  if (r == NULL)
    aj_cli_die (&cli, GSL_ENOMEM, "allocating");
  int status = aj_summary_eval (r, &cli.p, &s);
  if (status)
    aj_cli_die (&cli, status, "linearising");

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
