/* aj-dimless: a physical joint in SI units to the model's dimensionless
   groups (asymjoint(7) section 8), as key-value lines or as options for the
   other tools. */
#include <config.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "cli.h"

enum { OPT_OPTS = AJ_CLI_TOOL, OPT_BASIS, OPT_PARAMS_OUT, OPT_BOTH, OPT_FIELD = AJ_CLI_TOOL + 64 };

/* Options that set a field of both muscles. */
static const char *const both[] = { "kappa_max", "beta_max", "f_max", "l0", "l_min", NULL };

static struct aj_cli cli;

/* "kappa_max_fl" -> "--kappa-max-fl" */
static void
option_name (const char *field, char *buf, size_t size)
{
  snprintf (buf, size, "--%s", field);
  for (char *c = buf + 2; *c; c++)
    if (*c == '_')
      *c = '-';
}

static double
rod_moment (const aj_joint *joint)
{
  aj_joint rod = *joint;
  rod.moment = NAN;
  return aj_joint_moment (&rod);
}

/* --help, all of it (cli.help_complete). */
static void
describe (FILE *out)
{
  aj_joint j;
  aj_joint_default (&j);
  fprintf (out, "Usage: %s [OPTION]...\n"
                "Turn a physical joint (SI units) into the model's dimensionless groups\n"
                "and print them as 'key value' lines: eta_fl eta_ext eta_p mu_j mu_m gamma\n"
                "inertia lmin_fl lmin_ext tau_s.  With --params-out FILE, write them to\n"
                "FILE as a parameter file for the other tools' --params:\n"
                "  %s --mass 0.3 --params-out j.par && aj-bode --params j.par\n"
                "(a bad input writes no FILE and exits 2, so '&&' stops there).\n"
                "Every value has a default (a knee-like joint, see aj-dimless(1)), so\n"
                "give only what you know.\n\n"
                "Joint (defaults in parentheses):\n", cli.prog, cli.prog);
  for (size_t i = 0; i < aj_joint_nfields (); i++)
    {
      const char *name, *unit, *meaning;
      char opt[64], def[64];
      double v;
      aj_joint_field (i, &name, &unit, &meaning);
      aj_joint_get (&j, name, &v);
      option_name (name, opt, sizeof opt);
      if (isnan (v))
        snprintf (def, sizeof def, "m l^2/3");
      else
        snprintf (def, sizeof def, "%g", v);
      fprintf (out, "      %-16s %s, %s (%s)\n", opt, meaning, unit, def);
    }
  fprintf (out, "      --kappa-max, --beta-max, --f-max, --l0, --l-min X\n"
                "                       set the flexor's and the extensor's value at once\n\n"
                "Output:\n"
                "      --mu-j-basis sum|flexor   mu_j from both muscles' torque scales (sum,\n"
                "                       the paper's definition) or the flexor's alone (the\n"
                "                       one that makes the model's torque the SI torque)\n"
                "      --params-out FILE   write the groups to FILE as 'key = value' lines\n"
                "                       (replaced only when the run succeeds)\n"
                "      --opts           print the groups as options of the other tools, on\n"
                "                       one line (in $(...) a failure goes unseen: prefer\n"
                "                       --params-out)\n"
                "      --params FILE    inputs from FILE, 'key = value' lines as this\n"
                "                       tool's header writes them; options after it win\n"
                "  -o, --output FILE    write to FILE (replaced only when the run succeeds;\n"
"                       a device or FIFO is written in place, a symlink\n"
"                       followed)\n"
                "      --json           one JSON object: the tool, its version, every input\n"
                "                       (SI, units dropped) and every group\n"
                "      --help           this help\n"
                "      --version        version\n"
                "Exit status: 0 ok, 2 usage or bad value.\n");
}

enum { NF = 32 };              /* joint fields with an option, at most */
static char names[NF][40], both_names[8][40];
static size_t nfields;
static aj_joint j;
static int opts;
static const char *params_out;
static aj_mu_j_basis basis = AJ_MU_J_SUM;

/* FIELD from OPT's ARG, with the field's own range in the message. */
static void
set_field (const char *field, const char *opt, const char *arg)
{
  double v = aj_cli_double (&cli, opt, arg);
  aj_joint zero = j;
  if (aj_joint_set (&j, field, v) != AJ_OK)
    aj_cli_usage_error (&cli, "%s: invalid value '%s' (expected a finite number %s)", opt, arg,
                        aj_joint_set (&zero, field, 0) == AJ_OK ? ">= 0" : "> 0");
}

static int
option (int c, const char *arg)
{
  if (c >= OPT_FIELD && c < OPT_FIELD + (int) nfields)
    {
      const char *name, *unit, *meaning;
      aj_joint_field ((size_t) (c - OPT_FIELD), &name, &unit, &meaning);
      set_field (name, names[c - OPT_FIELD], arg);
    }
  else if (c >= OPT_BOTH && c < OPT_BOTH + 5)
    for (int m = 0; m < 2; m++)
      {
        char field[48];
        snprintf (field, sizeof field, "%s_%s", both[c - OPT_BOTH], m ? "ext" : "fl");
        set_field (field, both_names[c - OPT_BOTH], arg);
      }
  else if (c == OPT_OPTS)
    opts = 1;
  else if (c == OPT_PARAMS_OUT)
    params_out = arg;
  else if (c == OPT_BASIS)
    basis = aj_cli_choice (&cli, "--mu-j-basis", arg, aj_mu_j_basis_names);
  else
    return 0;
  return 1;
}

/* LONGOPTS: an option a joint field (named after it), one a field of both
   muscles, then the tool's own and the output's; NF + 16 of room. */
static void
make_longopts (struct option longopts[])
{
  size_t n = 0;
  nfields = aj_joint_nfields ();
  for (size_t i = 0; i < nfields && i < NF; i++)
    {
      const char *name, *unit, *meaning;
      aj_joint_field (i, &name, &unit, &meaning);
      option_name (name, names[i], sizeof names[i]);
      longopts[n++] = (struct option) { names[i] + 2, required_argument, NULL, OPT_FIELD + (int) i };
    }
  for (int b = 0; both[b]; b++)
    {
      option_name (both[b], both_names[b], sizeof both_names[b]);
      longopts[n++] = (struct option) { both_names[b] + 2, required_argument, NULL, OPT_BOTH + b };
    }
  longopts[n++] = (struct option) { "opts", no_argument, NULL, OPT_OPTS };
  longopts[n++] = (struct option) { "params-out", required_argument, NULL, OPT_PARAMS_OUT };
  longopts[n++] = (struct option) { "mu-j-basis", required_argument, NULL, OPT_BASIS };
  longopts[n++] = (struct option) { "params", required_argument, NULL, AJ_OPT_PARAMS };
  longopts[n++] = (struct option) { "output", required_argument, NULL, 'o' };
  longopts[n++] = (struct option) { "json", no_argument, NULL, AJ_OPT_JSON };
  longopts[n++] = (struct option) { "help", no_argument, NULL, AJ_OPT_HELP };
  longopts[n++] = (struct option) { "version", no_argument, NULL, AJ_OPT_VERSION };
  longopts[n] = (struct option) { NULL, 0, NULL, 0 };
}

/* The key-value output, --opts and --params-out are three outputs: one at
   a time, --params-out's FILE in -o's place.  The joint must be a joint. */
static void
check_options (void)
{
  if (cli.json && (opts || params_out))
    aj_cli_usage_error (&cli, "--json writes the key-value output, not %s",
                        opts ? "--opts" : "--params-out");
  if (params_out && (opts || cli.out_path))
    aj_cli_usage_error (&cli, "--params-out writes its FILE alone (not with %s)",
                        opts ? "--opts" : "-o");
  if (params_out)
    cli.out_path = params_out;
  const char *bad;
  if (aj_joint_check (&j, &bad) != AJ_OK)
    {
      int m = strcmp (bad, "l_min_ext") == 0;
      aj_cli_usage_error (&cli, "--l-min-%s (%g m) must be below --l0-%s (%g m)",
                          m ? "ext" : "fl", j.l_min[m], m ? "ext" : "fl", j.l0[m]);
    }
}

/* A group: its key (the key-value lines, the other tools' --params), the
   other tools' option for it (--opts), its value. */
typedef struct
{
  const char *key, *option;
  double v;
} group;
enum { NGROUPS = 10 };

/* The groups of P (and the joint's time scale), in output order. */
static void
groups (const aj_params *p, group g[NGROUPS])
{
  const group all[NGROUPS] = {
    { "eta_fl", "eta-fl", p->eta_fl }, { "eta_ext", "eta-ext", p->eta_ext },
    { "eta_p", "eta-p", p->eta_p }, { "mu_j", "mu-j", p->mu_j }, { "mu_m", "mu-m", p->mu_m },
    { "gamma", "gamma", p->gamma }, { "inertia", "inertia", p->inertia },
    { "lmin_fl", "lmin-fl", p->lmin_fl }, { "lmin_ext", "lmin-ext", p->lmin_ext },
    { "tau_s", "tau", j.tau }
  };
  memcpy (g, all, sizeof all);
}

/* --opts: the groups as the other tools' options, on one line. */
static void
write_opts (const group g[NGROUPS])
{
  for (size_t i = 0; i < NGROUPS; i++)
    {
      fprintf (cli.out, "%s--%s ", i ? " " : "", g[i].option);
      aj_fprint_exact (cli.out, g[i].v);
    }
  fputc ('\n', cli.out);
}

/* --params-out: the other tools' --params, their keys, no SI inputs. */
static void
write_params_file (const group g[NGROUPS])
{
  fprintf (cli.out, "# the joint's dimensionless groups, by %s %s\n", cli.prog,
           aj_version ());
  for (size_t i = 0; i < NGROUPS; i++)
    {
      fprintf (cli.out, "%s = ", g[i].key);
      aj_fprint_exact (cli.out, g[i].v);
      fputc ('\n', cli.out);
    }
}

/* The header: every SI input with its unit, and the mu_j basis. */
static void
write_header (void)
{
  fprintf (cli.out, "# %s (%s) %s\n", cli.prog, PACKAGE_NAME, aj_version ());
  for (size_t i = 0; i < nfields; i++)
    {
      const char *name, *unit, *meaning;
      double v;
      aj_joint_field (i, &name, &unit, &meaning);
      aj_joint_get (&j, name, &v);
      fprintf (cli.out, "# %s = ", name);
      aj_fprint_exact (cli.out, isnan (v) ? aj_joint_moment (&j) : v);
      /* the rod's moment, whether computed or given (as --params gives it) */
      fprintf (cli.out, " (%s%s)\n", unit, strcmp (name, "moment") == 0
               && aj_joint_moment (&j) == rod_moment (&j) ? ", m l^2/3" : "");
    }
  fprintf (cli.out, "# mu_j_basis = %s\n", aj_mu_j_basis_names[basis]);
}

/* The default output: the header, then a group a line. */
static void
write_groups (const group g[NGROUPS])
{
  write_header ();
  aj_cli_units (&cli, "eta_fl eta_ext eta_p mu_j mu_m gamma inertia lmin_fl lmin_ext tau_s");
  aj_cli_columns (&cli, "key value");
  for (size_t i = 0; i < NGROUPS; i++)
    aj_cli_kv (&cli, g[i].key, g[i].v);
}

int
main (int argc, char **argv)
{
  struct option longopts[NF + 16];
  make_longopts (longopts);
  aj_joint_default (&j);
  aj_cli_init (&cli, "aj-dimless");
  cli.help_complete = 1;
  aj_cli_options (&cli, argc, argv, longopts, option, describe);
  check_options ();
  aj_params p = cli.p;
  int status = aj_joint_dimless (&j, basis, &p);
  if (status)
    aj_cli_usage_error (&cli, "this joint's dimensionless groups are out of the model's "
                        "range (%s)", aj_strerror (status));
  aj_cli_ready (&cli, argc, argv);
  group g[NGROUPS];
  groups (&p, g);
  if (opts)
    write_opts (g);
  else if (params_out)
    write_params_file (g);
  else
    write_groups (g);
  return aj_cli_finish (&cli);
}
