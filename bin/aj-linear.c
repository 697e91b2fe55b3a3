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

/* --help's own part (the common options follow: aj_cli_options). */
static void
describe (FILE *out)
{
  fprintf (out, "Usage: %s [OPTION]...\n"
                "Linearise the joint about its operating point (the stable equilibrium\n"
                "at constant activations --op-fl, --op-ext nearest the rest angle) and\n"
                "print its summary as 'key value' lines: theta_star_deg k c b_fl b_ext\n"
                "pole1_re pole1_im pole2_re pole2_im wn zeta dc_gain bandwidth\n"
                "resonance_freq resonance_peak p_rigid_deg mag phase_deg lin_p2p_deg\n"
                "rho_db regime regime_name fn mag_deg dc_gain_deg resonance_peak_deg\n"
                "b_drive overshoot peak_time rise_time settling_time.  wn is in rad per\n"
                "unit time, fn = wn / 2 pi, bandwidth and resonance_freq in cycles per\n"
                "unit time; mag, dc_gain and resonance_peak in rad per unit activation\n"
                "(the _deg keys in degrees); mag, phase_deg, lin_p2p_deg, rho_db and\n"
                "regime are at --freq under the --drive; the step keys describe the\n"
                "response to a step of any one input (overshoot in percent, times in\n"
                "the model's unit).  The '# units:' header line names every key's unit.\n\n"
                "Export (instead of the summary):\n"
                "      --export octave|python|ss   the 2-state model about the operating\n"
                "                       point, x = [theta - theta*; omega] (rad, rad per\n"
                "                       unit time), inputs [u_fl; u_ext; drive], output\n"
                "                       theta - theta* (rad): an Octave/MATLAB script\n"
                "                       (control package), a python-control script, or\n"
                "                       the plain matrices A, B, C, D\n\n", cli.prog);
}

/* The keys, in order, for the '# units:' line. */
static const char key_names[] =
  "theta_star_deg k c b_fl b_ext pole1_re pole1_im pole2_re pole2_im wn zeta dc_gain "
  "bandwidth resonance_freq resonance_peak p_rigid_deg mag phase_deg lin_p2p_deg rho_db "
  "regime regime_name fn mag_deg dc_gain_deg resonance_peak_deg b_drive overshoot "
  "peak_time rise_time settling_time";
static const char tau_keys[] = " freq_hz wn_rad_s bandwidth_hz resonance_hz";

enum { OPT_EXPORT = AJ_CLI_TOOL };
enum { EXPORT_NONE = -1, EXPORT_OCTAVE, EXPORT_PYTHON, EXPORT_SS };
static const char *const export_names[] = { "octave", "python", "ss", NULL };

/* The model x' = A x + B u, y = C x + D u about the operating point. */
static void
export_model (const aj_summary *s, int form)
{
  const aj_linear *l = &s->lin;
  double J = l->inertia;
  double A[2][2] = { { 0, 1 }, { -l->k / J, -l->c / J } };
  double B[3] = { l->b[AJ_FL] / J, l->b[AJ_EXT] / J, s->b_drive / J };
  FILE *o = cli.out;
  const char *lb = form == EXPORT_PYTHON ? "np.array([[" : "[";
  const char *sep = form == EXPORT_PYTHON ? "], [" : "; ";
  const char *rb = form == EXPORT_PYTHON ? "]])" : "]";
  const char *col = form == EXPORT_PYTHON ? ", " : " ";
  const char *end = form == EXPORT_OCTAVE ? ";\n" : "\n";
  if (form == EXPORT_PYTHON)
    fputs ("import numpy as np\nimport control\n\n", o);
  if (form == EXPORT_OCTAVE)
    fputs ("pkg load control\n", o);
  fprintf (o, "A = %s%.17g%s%.17g%s%.17g%s%.17g%s%s", lb, A[0][0], col, A[0][1], sep,
           A[1][0], col, A[1][1], rb, end);
  fprintf (o, "B = %s0%s0%s0%s%.17g%s%.17g%s%.17g%s%s", lb, col, col, sep, B[0], col, B[1],
           col, B[2], rb, end);
  fprintf (o, "C = %s1%s0%s%s", lb, col, rb, end);
  fprintf (o, "D = %s0%s0%s0%s%s", lb, col, col, rb, end);
  if (form == EXPORT_OCTAVE)
    fputs ("sys = ss (A, B, C, D, 'inname', {'u_fl', 'u_ext', 'drive'}, "
           "'outname', {'theta'});\n", o);
  if (form == EXPORT_PYTHON)
    fputs ("sys = control.ss(A, B, C, D, inputs=['u_fl', 'u_ext', 'drive'], "
           "outputs=['theta'])\n", o);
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
    /* no linear motion (gating at zero activation): -inf dB, not overflow */
    { "rho_db", s->p_rigid > 0 && s->at.p2p != 0 ? s->at.rho_db : 0 },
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

static int export = EXPORT_NONE;
/* Header keys that are results, not settings. */
static const struct aj_cli_key result_keys[] = { { "theta_star_deg", 0 }, { NULL, 0 } };

static int
option (int c, const char *arg)
{
  if (c != OPT_EXPORT)
    return 0;
  export = aj_cli_choice (&cli, "--export", arg, export_names);
  return 1;
}

/* --export writes the model in another program's language: no JSON, no CSV. */
static void
check_options (void)
{
  if (export != EXPORT_NONE && cli.json)
    aj_cli_usage_error (&cli, "--export writes a script or matrices, not JSON");
  if (export != EXPORT_NONE && cli.csv)
    aj_cli_usage_error (&cli, "--export writes a script or matrices, not CSV");
}

/* Linearise the model at the options' parameters: its summary in S, with
   the warnings about it. */
static void
summarise (aj_summary *s)
{
  aj_response *r = aj_response_alloc (AJ_RESPONSE_SAMPLES);
  if (r == NULL)
    aj_cli_die (&cli, GSL_ENOMEM, "allocating");
  int status = aj_response_summary (r, &cli.p, s);
  if (status)
    aj_cli_die (&cli, status, "linearising");
  aj_response_free (r);         /* the summary is a copy */
  overflow_warning (s);
  aj_cli_kinks_note (&cli, &s->lin);
}

/* The step response of LIN; nan keys (and a warning) when it cannot be had. */
static void
step_response (const aj_linear *lin, aj_step_info *step)
{
  int status = aj_linear_step_info (lin, step);
  if (status)
    {
      /* Out of double range (see overflow_warning): the other keys stand. */
      step->overshoot = step->peak_time = step->rise_time = step->settling_time = NAN;
      aj_cli_warn (&cli, "warning: the step response keys are nan (%s)", aj_strerror (status));
    }
}

/* The header as the target language's comments ('%' for Octave, '#' for
   the others), then what the exported model's variables mean. */
static void
export_header (const aj_summary *s)
{
  char *head = NULL;
  size_t len = 0;
  FILE *out = cli.out, *mem = open_memstream (&head, &len);
  if (mem == NULL)
    aj_cli_die (&cli, GSL_ENOMEM, "allocating");
  cli.out = mem;
  aj_cli_header (&cli);
  aj_cli_comment (&cli, "export", "%s", export_names[export]);
  aj_cli_comment (&cli, "theta_star_deg", "%.17g", s->lin.theta_star * DEG);
  fputs ("# states: x = [theta - theta_star (rad); omega (rad per unit time)]\n"
         "# inputs: u = [u_fl; u_ext; drive] (activation; the drive's fundamental,\n"
         "#   per unit amplitude: b_drive)\n# output: y = theta - theta_star (rad)\n", mem);
  fclose (mem);
  cli.out = out;
  for (char *line = head; line && *line; )
    {
      char *nl = strchr (line, '\n');
      size_t n = nl ? (size_t) (nl - line) : strlen (line);
      fprintf (out, "%s%.*s\n", export == EXPORT_OCTAVE ? "%" : "#", (int) n - 1, line + 1);
      line += n + (nl != NULL);
    }
  free (head);
}

/* The summary's keys up to the step response's, in key_names' order. */
static void
summary_keys (const aj_summary *s)
{
  aj_cli_kv (&cli, "theta_star_deg", s->lin.theta_star * DEG);
  aj_cli_kv (&cli, "k", s->lin.k);
  aj_cli_kv (&cli, "c", s->lin.c);
  aj_cli_kv (&cli, "b_fl", s->lin.b[AJ_FL]);
  aj_cli_kv (&cli, "b_ext", s->lin.b[AJ_EXT]);
  aj_cli_kv (&cli, "pole1_re", GSL_REAL (s->lin.pole[0]));
  aj_cli_kv (&cli, "pole1_im", GSL_IMAG (s->lin.pole[0]));
  aj_cli_kv (&cli, "pole2_re", GSL_REAL (s->lin.pole[1]));
  aj_cli_kv (&cli, "pole2_im", GSL_IMAG (s->lin.pole[1]));
  aj_cli_kv (&cli, "wn", s->lin.wn);
  aj_cli_kv (&cli, "zeta", s->lin.zeta);
  aj_cli_kv (&cli, "dc_gain", s->dc_gain);
  aj_cli_kv (&cli, "bandwidth", s->bandwidth);
  aj_cli_kv (&cli, "resonance_freq", s->resonance_freq);
  aj_cli_kv (&cli, "resonance_peak", s->resonance_peak);
  aj_cli_kv (&cli, "p_rigid_deg", s->p_rigid * DEG);
  aj_cli_kv (&cli, "mag", s->at.mag);
  aj_cli_kv (&cli, "phase_deg", s->at.phase * DEG);
  aj_cli_kv (&cli, "lin_p2p_deg", s->at.p2p * DEG);
  aj_cli_kv (&cli, "rho_db", s->at.rho_db);
  aj_cli_kv (&cli, "regime", s->at.regime);
  aj_cli_kv_text (&cli, "regime_name", regime_names[s->at.regime]);
  aj_cli_kv (&cli, "fn", s->lin.wn / (2 * M_PI));
  aj_cli_kv (&cli, "mag_deg", s->at.mag * DEG);
  aj_cli_kv (&cli, "dc_gain_deg", s->dc_gain * DEG);
  aj_cli_kv (&cli, "resonance_peak_deg", s->resonance_peak * DEG);
  aj_cli_kv (&cli, "b_drive", s->b_drive);
}

/* The header, then every key: the summary's, the step response's and
   with --tau the SI ones. */
static void
write_summary (const aj_summary *s, const aj_step_info *step)
{
  aj_cli_header (&cli);
  char names[sizeof key_names + sizeof tau_keys];
  snprintf (names, sizeof names, "%s%s", key_names, isnan (cli.tau) ? "" : tau_keys);
  aj_cli_units (&cli, names);
  aj_cli_columns (&cli, "key value");
  summary_keys (s);
  aj_cli_kv (&cli, "overshoot", step->overshoot);
  aj_cli_kv (&cli, "peak_time", step->peak_time);
  aj_cli_kv (&cli, "rise_time", step->rise_time);
  aj_cli_kv (&cli, "settling_time", step->settling_time);
  if (!isnan (cli.tau))         /* the same, in SI units */
    {
      aj_cli_kv (&cli, "freq_hz", aj_cli_hz (&cli, cli.p.freq));
      aj_cli_kv (&cli, "wn_rad_s", aj_cli_hz (&cli, s->lin.wn));
      aj_cli_kv (&cli, "bandwidth_hz", aj_cli_hz (&cli, s->bandwidth));
      aj_cli_kv (&cli, "resonance_hz", aj_cli_hz (&cli, s->resonance_freq));
    }
}

int
main (int argc, char **argv)
{
  /* --freq sets where mag, rho and the regime are evaluated; the phase
     moves nothing that aj-linear prints. */
  static const struct option longopts[] = {
    AJ_CLI_OUTPUT_LONGOPTS, AJ_CLI_KV_LONGOPTS, AJ_CLI_MODEL_LONGOPTS, AJ_CLI_DRIVE_LONGOPTS, AJ_CLI_FREQ_LONGOPTS,
    AJ_CLI_OPPOINT_LONGOPTS, AJ_CLI_REGIME_LONGOPTS,
    { "export", required_argument, NULL, OPT_EXPORT },
    { NULL, 0, NULL, 0 }
  };
  aj_cli_init (&cli, "aj-linear");
  cli.keys = result_keys;
  aj_cli_options (&cli, argc, argv, longopts, option, describe);
  check_options ();
  aj_cli_ready (&cli, argc, argv);
  aj_summary s;
  summarise (&s);
  aj_step_info step;
  step_response (&s.lin, &step);
  if (export != EXPORT_NONE)
    {
      export_header (&s);
      export_model (&s, export);
    }
  else
    write_summary (&s, &step);
  return aj_cli_finish (&cli);
}
