/* t-map: axis specs (good and bad), axis values, eta_eff per point, rows in
   grid order, the same numbers with 1 and 2 threads, failed points. */
#include <config.h>
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "asymjoint.h"
#include "tap.h"

typedef struct
{
  size_t rows, order_ok, nan_points;
  double sum[3];
  double values[64];
} collect;

static int
row_fn (size_t iy, const double x[], double y, const double v[], const int st[], void *data)
{
  collect *c = data;
  (void) x, (void) y;
  c->order_ok += iy == c->rows;
  for (size_t ix = 0; ix < 3; ix++)
    {
      c->nan_points += st[ix] != 0 && isnan (v[ix * 2]);
      c->values[(iy * 3 + ix) * 2] = v[ix * 2];
      c->values[(iy * 3 + ix) * 2 + 1] = v[ix * 2 + 1];
    }
  c->rows++;
  return 0;
}

/* Rows of a selection: their grid indices and values, kept at those indices. */
typedef struct
{
  size_t n, iy[8];
  double values[64];
} picked;

static int
pick_fn (size_t iy, const double x[], double y, const double v[], const int st[], void *data)
{
  picked *c = data;
  (void) x, (void) y, (void) st;
  c->iy[c->n++] = iy;
  memcpy (c->values + iy * 6, v, 6 * sizeof *v);
  return 0;
}

int
main (void)
{
  aj_axis a;
  const char *why;
  plan (33);

  ok (aj_axis_parse ("eta_p:1e-2:1e3:100", &a, &why) == AJ_OK && a.n == 100 && a.log
      && strcmp (aj_axis_names[a.param], "eta_p") == 0, "eta_p:1e-2:1e3:100 (log by default)");
  ok (aj_axis_value (&a, 0) == 1e-2 && aj_axis_value (&a, 99) == 1e3, "ends exact");
  is_rel (aj_axis_value (&a, 33), 1e-2 * pow (1e5, 33.0 / 99), 1e-14, "log spacing");
  /* 600 decades: MAX / MIN overflows, yet every point is finite. */
  ok (aj_axis_parse ("eta_p:1e-300:1e300:5:log", &a, &why) == AJ_OK, "eta_p:1e-300:1e300:5:log");
  ok (aj_axis_value (&a, 0) == 1e-300 && aj_axis_value (&a, 4) == 1e300, "its ends are MIN and MAX");
  is_rel (aj_axis_value (&a, 1), 1e-150, 1e-12, "a point between is finite, in log steps");
  is_rel (aj_axis_value (&a, 2), 1, 1e-12, "the middle is 1");
  is_rel (aj_axis_value (&a, 3), 1e150, 1e-12, "and the next 1e150");
  ok (aj_axis_parse ("mu_m:-1:1:5:lin", &a, &why) == GSL_EDOM, "mu_m below its range: EDOM");
  ok (aj_axis_parse ("amplitude:0:2:5:lin", &a, &why) == AJ_OK && aj_axis_value (&a, 1) == 0.5,
      "a linear axis from 0");
  ok (aj_axis_parse ("freq:1:1:1", &a, &why) == AJ_OK && aj_axis_value (&a, 0) == 1, "one point");
  const char *bad_syntax[] = { "foo:1:2:3", "eta_p:1:2", "eta_p:1:2:3:4:5", "eta_p:x:2:3",
                               "eta_p:1:2:3.5", "eta_p:1:2:0", "eta_p:1:2:3:loglog", "", "eta_p:1:nan:3",
                               "eta_p: 1:2:3", "eta_p:1: 2:3", "eta_p:1:2: 3" };
  int all = 1;
  for (size_t i = 0; i < sizeof bad_syntax / sizeof *bad_syntax; i++)
    all &= aj_axis_parse (bad_syntax[i], &a, &why) == AJ_ESYNTAX && why != NULL;
  ok (all, "malformed specs: AJ_ESYNTAX with a reason");
  ok (aj_axis_parse ("eta_p:0:2:3", &a, &why) == GSL_EDOM, "log axis with MIN = 0: EDOM");
  ok (aj_axis_parse ("eta_p:-1:2:3:log", &a, &why) == GSL_EDOM, "log axis with MIN < 0: EDOM");
  ok (aj_axis_parse ("eta_p:5:2:3", &a, &why) == GSL_EDOM, "MIN > MAX: EDOM");
  ok (aj_axis_parse ("inertia:0:1:3:lin", &a, &why) == GSL_EDOM, "inertia 0 at an end: EDOM");
  ok (aj_axis_parse ("lmin:0:1:3:lin", &a, &why) == GSL_EDOM, "lmin 1 at an end: EDOM");

  /* eta_eff is re-applied with each point's mu_m. */
  aj_map_spec m;
  aj_params base, p;
  aj_map_spec_default (&m);
  aj_params_default (&base);
  aj_axis_parse ("mu_m:0.1:10:3", &m.x, NULL);
  aj_axis_parse ("freq:0.5:2:3", &m.y, NULL);
  m.eta_eff = 1000;
  int good = 1;
  for (size_t ix = 0; ix < 3; ix++)
    {
      aj_map_params (&m, &base, ix, 1, &p);
      double mu = aj_axis_value (&m.x, ix);
      good &= p.mu_m == mu && fabs (p.eta_fl - 2000 / (1 + mu)) < 1e-12
              && p.eta_ext == p.eta_fl && p.freq == 1;
    }
  ok (good, "eta_fl = eta_ext = 2 eta_eff / (1 + mu_m) at each point");
  aj_axis_parse ("eta_eff:10:1000:3", &m.y, NULL);
  m.eta_eff = NAN;
  aj_map_params (&m, &base, 2, 2, &p);
  ok (p.eta_fl == 2000 / 11.0 && p.mu_m == 10, "an eta_eff axis is applied with mu_m");

  /* A 3x3 map, row order, threads. */
  aj_axis_parse ("eta_p:0.5:50:3", &m.x, NULL);
  aj_axis_parse ("freq:0.5:20:3", &m.y, NULL);
  m.metrics[0] = AJ_METRIC_P2P, m.metrics[1] = AJ_METRIC_LIN_P2P, m.nmetrics = 2;
  collect c1 = { 0 }, c2 = { 0 };
  m.threads = 1;
  ok (aj_map_run (&m, &base, row_fn, &c1) == AJ_OK && c1.rows == 3 && c1.order_ok == 3,
      "3 rows, in order, one thread");
  m.threads = 2;
  ok (aj_map_run (&m, &base, row_fn, &c2) == AJ_OK && c2.rows == 3 && c2.order_ok == 3,
      "3 rows, in order, two threads");
  ok (memcmp (c1.values, c2.values, 18 * sizeof (double)) == 0, "the same numbers to the bit");

  /* Row selections (shards, resumed runs, MPI workers): the rows asked for,
     in order, with the full map's numbers. */
  picked sel = { 0 }, one = { 0 };
  m.row_first = 0, m.row_step = 2, m.row_count = 0;
  ok (aj_map_rows (&m) == 2 && aj_map_run (&m, &base, pick_fn, &sel) == AJ_OK
      && sel.n == 2 && sel.iy[0] == 0 && sel.iy[1] == 2
      && memcmp (sel.values, c1.values, 6 * sizeof (double)) == 0
      && memcmp (sel.values + 12, c1.values + 12, 6 * sizeof (double)) == 0,
      "rows 0 and 2 (first 0, step 2): the full map's numbers to the bit");
  m.row_first = 1, m.row_step = 1, m.row_count = 1;
  ok (aj_map_rows (&m) == 1 && aj_map_run (&m, &base, pick_fn, &one) == AJ_OK && one.n == 1
      && one.iy[0] == 1 && memcmp (one.values + 6, c1.values + 6, 6 * sizeof (double)) == 0,
      "row 1 alone (count 1)");
  m.row_first = 3;
  ok (aj_map_rows (&m) == 0 && aj_map_run (&m, &base, pick_fn, &one) == AJ_OK && one.n == 1,
      "a selection past the last row computes nothing");
  m.row_step = 0;
  ok (aj_map_run (&m, &base, pick_fn, &one) == GSL_EINVAL, "row_step 0: EINVAL");
  m.row_first = 0, m.row_step = 1, m.row_count = 0;

  /* Each point equals a direct evaluation. */
  aj_response *r = aj_response_alloc (AJ_RESPONSE_SAMPLES);
  aj_response_point lp;
  aj_map_params (&m, &base, 2, 1, &p);
  aj_response_setup (r, &p);
  aj_response_eval (r, p.freq, 0, NULL, &lp);
  ok (c1.values[(1 * 3 + 2) * 2 + 1] == lp.p2p, "lin_p2p at (2, 1) equals aj_response_eval");
  aj_sim_options so;
  aj_sim_options_default (&so);
  aj_sim *s = aj_sim_alloc (&p, &so);
  aj_steady_ws *w = aj_steady_ws_alloc (256);
  aj_steady_options o;
  aj_steady st;
  double y0[2];
  aj_response_orbit_start (r, p.freq, y0);
  aj_steady_options_default (&o, &p);
  o.decay = aj_linear_decay (aj_response_linear (r));
  aj_sim_reset (s, 0, y0);
  aj_steady_state (s, w, &o, &st);
  ok (c1.values[(1 * 3 + 2) * 2] == st.p2p, "p2p at (2, 1) equals aj_steady_state");

  /* Failed points are NaN with their status; the rest are kept. */
  m.steady.max_periods = 2;
  m.steady.method = AJ_STEADY_INTEGRATE;
  collect c3 = { 0 };
  ok (aj_map_run (&m, &base, row_fn, &c3) == AJ_OK && c3.rows == 3, "a map with failing points runs");
  ok (c3.nan_points > 0 && c3.nan_points < 9, "failed points NaN, %zu of 9", c3.nan_points);
  m.nmetrics = 0;
  ok (aj_map_run (&m, &base, row_fn, &c3) == GSL_EINVAL, "no metric: EINVAL");
  base.inertia = 0;
  m.nmetrics = 1;
  ok (aj_map_run (&m, &base, row_fn, &c3) == GSL_EDOM, "bad base parameters: EDOM");
  ok (aj_metric_is_angle (AJ_METRIC_P2P) && !aj_metric_is_angle (AJ_METRIC_RHO), "angle metrics");
  aj_sim_free (s);
  aj_steady_ws_free (w);
  aj_response_free (r);
  return exit_status ();
}
