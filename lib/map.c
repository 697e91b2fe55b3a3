/* map.c: metrics over a 2-D parameter grid, computed in parallel and
   handed back row by row in grid order. */
#include <config.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include "internal.h"
#include "window.h"

const char *const aj_metric_names[] = { "p2p", "bias", "amp1", "phase1", "thd", "ext",
  "fl", "nl_ratio", "relax", "lin_p2p", "rho", "regime", "floquet", "periods", "evals", "wn", "zeta", "dc_gain",
  "bandwidth", "resonance_freq", "resonance_peak", "overshoot", "settling_time", NULL };
const char *const aj_metric_columns[] = { "p2p_deg", "bias_deg", "amp1_deg", "phase1_deg",
  "thd", "ext_deg", "fl_deg", "nl_ratio", "relax", "lin_p2p_deg", "rho_db", "regime",
  "floquet", "periods", "evals", "wn", "zeta", "dc_gain_deg", "bandwidth", "resonance_freq",
  "resonance_peak_deg", "overshoot", "settling_time", NULL };

int
aj_metric_is_angle (aj_metric m)
{
  switch (m)
    {
    case AJ_METRIC_P2P: case AJ_METRIC_BIAS: case AJ_METRIC_AMP1: case AJ_METRIC_PHASE1:
    case AJ_METRIC_EXT: case AJ_METRIC_FL: case AJ_METRIC_LIN_P2P:
    case AJ_METRIC_DC_GAIN: case AJ_METRIC_RESONANCE_PEAK:
      return 1;
    default:
      return 0;
    }
}

/* ------------------------------------------------------------------ spec */

void
aj_map_spec_default (aj_map_spec *m)
{
  aj_params p;
  aj_params_default (&p);
  memset (m, 0, sizeof *m);
  m->eta_eff = NAN;
  m->relax_passive = 1;
  aj_relax_options_default (&m->relax);
  aj_sim_options_default (&m->sim);
  aj_steady_options_default (&m->steady, &p);
  m->threads = 0;
  m->row_step = 1;
}

int
aj_map_params (const aj_map_spec *m, const aj_params *base, size_t ix, size_t iy,
               aj_params *p)
{
  const aj_axis *axes[2] = { &m->x, &m->y };
  size_t idx[2] = { ix, iy };
  double eta_eff = m->eta_eff;
  *p = *base;
  for (int a = 0; a < 2; a++)
    {
      double v = aj_axis_value (axes[a], idx[a]);
      if (strcmp (aj_axis_names[axes[a]->param], "eta_eff") == 0)   /* sets a pair */
        eta_eff = v;
      else
        {
          int status = aj_params_set (p, aj_axis_names[axes[a]->param], v);
          if (status)
            return status;
        }
    }
  if (!isnan (eta_eff))
    return aj_params_set_eta_eff (p, eta_eff);
  return AJ_OK;
}

/* ------------------------------------------------------- one grid point */

static int
wants (const aj_map_spec *m, aj_metric first, aj_metric last)
{
  for (size_t k = 0; k < m->nmetrics; k++)
    if (m->metrics[k] >= first && m->metrics[k] <= last)
      return 1;
  return 0;
}

/* A thread's point: the spec's steady-state settings, with the Floquet
   multipliers when a metric asks for them. */
static aj_point *
point_for (const aj_map_spec *m, const aj_params *base)
{
  aj_steady_options so = m->steady;
  so.floquet = so.floquet || wants (m, AJ_METRIC_FLOQUET, AJ_METRIC_FLOQUET);
  return aj_point_alloc (base, &m->sim, &so);
}

/* The operating point's linear summary (aj-linear's keys) into V; its
   response at p->freq into *AT, which serves the linear metrics too. */
static int
summary_metrics (aj_point *pt, double v[], aj_response_point *at)
{
  aj_summary sm;
  aj_step_info si;
  int status = aj_point_summary (pt, &sm);
  if (status || (status = aj_linear_step_info (&sm.lin, &si)))
    return status;
  v[AJ_METRIC_WN] = sm.lin.wn;
  v[AJ_METRIC_ZETA] = sm.lin.zeta;
  v[AJ_METRIC_DC_GAIN] = sm.dc_gain;
  v[AJ_METRIC_BANDWIDTH] = sm.bandwidth;
  v[AJ_METRIC_RESONANCE_FREQ] = sm.resonance_freq;
  v[AJ_METRIC_RESONANCE_PEAK] = sm.resonance_peak;
  v[AJ_METRIC_OVERSHOOT] = si.overshoot;
  v[AJ_METRIC_SETTLING_TIME] = si.settling_time;
  *at = sm.at;
  return AJ_OK;
}

/* The steady state's metrics into V (the linear p2p already there). */
static void
steady_metrics (const aj_steady *st, double v[])
{
  v[AJ_METRIC_P2P] = st->p2p;
  v[AJ_METRIC_BIAS] = st->bias;
  v[AJ_METRIC_AMP1] = st->h[1].amp;
  v[AJ_METRIC_PHASE1] = st->h[1].phase;
  v[AJ_METRIC_THD] = st->thd;
  v[AJ_METRIC_EXT] = st->ext;
  v[AJ_METRIC_FL] = st->fl;
  /* No linear motion to compare with (no drive reaches the linear model:
     amplitude 0, mu_j 0, gating at zero activation): undefined. */
  v[AJ_METRIC_NL_RATIO] = v[AJ_METRIC_LIN_P2P] > 0 ? st->p2p / v[AJ_METRIC_LIN_P2P] : NAN;
}

/* The failures whose row still reports what the search measured. */
static int
no_orbit_kept (int status)
{
  return status == AJ_EUNSTABLE || status == AJ_ELEAVES || status == AJ_ESUBHARMONIC;
}

/* The row of a point without an orbit (STATUS): one that left the joint's
   range or settled on a subharmonic reports only the cost of finding out,
   one not the attractor only its multiplier. */
static void
no_orbit (const aj_map_spec *m, const double v[], int status, double out[])
{
  for (size_t k = 0; k < m->nmetrics; k++)
    {
      aj_metric mk = m->metrics[k];
      int kept = status == AJ_EUNSTABLE ? mk == AJ_METRIC_FLOQUET
                                        : mk == AJ_METRIC_PERIODS || mk == AJ_METRIC_EVALS;
      out[k] = kept ? v[mk] : NAN;
    }
}

static int
eval_point (aj_point *pt, const aj_map_spec *m, const aj_params *p, double out[])
{
  double v[AJ_NMETRICS];
  int need_nl = wants (m, AJ_METRIC_P2P, AJ_METRIC_NL_RATIO)
                || wants (m, AJ_METRIC_FLOQUET, AJ_METRIC_EVALS);
  int want_lin = wants (m, AJ_METRIC_LIN_P2P, AJ_METRIC_REGIME) || wants (m, AJ_METRIC_NL_RATIO, AJ_METRIC_NL_RATIO);
  int want_summary = wants (m, AJ_METRIC_WN, AJ_METRIC_SETTLING_TIME);
  int status;
  aj_point_result r;
  for (int k = 0; k < AJ_NMETRICS; k++)
    v[k] = NAN;
  if ((need_nl || want_lin || want_summary) && (status = aj_point_set_params (pt, p)))
    return status;
  if (want_summary && (status = summary_metrics (pt, v, &r.lin)))
    return status;
  /* The prediction only when a metric asks for it (and the summary has
     not given it). */
  unsigned what = (want_lin && !want_summary ? AJ_POINT_LINEAR : 0) | (need_nl ? AJ_POINT_STEADY : 0);
  double rest[AJ_DIM];
  const double *y0 = NULL;      /* the linear orbit */
  if (what && m->start_at_rest)
    rest[0] = aj_point_linear (pt)->theta_star, rest[1] = 0, y0 = rest;
  if (what && (status = aj_point_eval (pt, p->freq, y0, what, &r))
      && !(no_orbit_kept (status) && need_nl))
    return status;
  if (want_lin)
    {
      v[AJ_METRIC_LIN_P2P] = r.lin.p2p;
      v[AJ_METRIC_RHO] = r.lin.rho_db;
      v[AJ_METRIC_REGIME] = r.lin.regime;
    }
  if (need_nl)
    {
      const aj_steady *st = &r.steady;
      v[AJ_METRIC_FLOQUET] = st->floquet_max;
      v[AJ_METRIC_PERIODS] = (double) st->periods;
      v[AJ_METRIC_EVALS] = (double) r.cost.rhs_evals;
      if (no_orbit_kept (status))
        {
          no_orbit (m, v, status, out);
          return status;
        }
      steady_metrics (st, v);
    }
  if (wants (m, AJ_METRIC_RELAX, AJ_METRIC_RELAX))
    {
      aj_params q = *p;
      aj_relax_result rr;
      if (m->relax_passive)
        q.mu_j = 0;
      if ((status = aj_relax_run (aj_point_sim (pt), &q, &m->relax, &rr)))
        return status;
      v[AJ_METRIC_RELAX] = rr.tau_relax;
    }
  for (size_t k = 0; k < m->nmetrics; k++)
    out[k] = v[m->metrics[k]];
  return AJ_OK;
}

/* ------------------------------------------------------------- the grid */

#define WINDOW_ROWS 4   /* rows in flight beyond the next one to be handed out */

typedef struct
{
  const aj_map_spec *m;
  aj_map_row_fn fn;
  void *data;
  size_t nx;
  size_t first, step;          /* local row r is grid row first + r * step */
  double *values, *xs;         /* slots * nx * nmetrics; nx */
  int *status;                 /* slots * nx */
} grid;

/* The window's emit: hand row ROW, complete in SLOT, to the caller's FN. */
static int
emit_row (size_t row, size_t slot, void *data)
{
  grid *g = data;
  size_t iy = g->first + row * g->step;
  return g->fn (iy, g->xs, aj_axis_value (&g->m->y, iy),
                g->values + slot * g->nx * g->m->nmetrics, g->status + slot * g->nx, g->data);
}

size_t
aj_map_rows (const aj_map_spec *m)
{
  if (m->row_step == 0 || m->row_first >= m->y.n)
    return 0;
  size_t n = (m->y.n - m->row_first - 1) / m->row_step + 1;
  return m->row_count && m->row_count < n ? m->row_count : n;
}

/* The threads for NPOINTS points. */
static int
thread_count (const aj_map_spec *m, size_t npoints)
{
  int threads = m->threads;
#ifdef _OPENMP
  if (threads <= 0)
    threads = omp_get_max_threads ();
#else
  threads = 1;
#endif
  /* One cap for both (OMP_NUM_THREADS can ask for more threads than the
     runtime can start: 100000 crashed it), and no thread without a point. */
  if (threads > AJ_MAP_THREADS_MAX)
    threads = AJ_MAP_THREADS_MAX;
  if ((size_t) threads > npoints)
    threads = (int) npoints;
  return threads;
}

/* One thread's share: points from the window WIN until it is empty or
   stopped, each evaluated on the thread's own workspace into its row's
   slot (of SLOTS). */
static void
work (const aj_map_spec *m, const aj_params *base, grid *g, aj__window *win, size_t slots)
{
  aj_point *pt = point_for (m, base);
  int ws_status = pt == NULL ? GSL_ENOMEM : AJ_OK;
  size_t row, ix;
  if (ws_status)
    aj__window_stop (win, ws_status);
  while (!ws_status && aj__window_take (win, &row, &ix))
    {
      size_t slot = (row % slots) * g->nx + ix;
      aj_params p;
      int st = aj_map_params (m, base, ix, g->first + row * g->step, &p);
      double *out = g->values + slot * m->nmetrics;
      if (!st)
        st = eval_point (pt, m, &p, out);
      /* An interrupted point is no result: the run stops before its row. */
      if (st == AJ_EINTERRUPTED)
        {
          aj__window_stop (win, st);
          break;
        }
      if (st && !no_orbit_kept (st))
        for (size_t k = 0; k < m->nmetrics; k++)
          out[k] = NAN;
      g->status[slot] = st;
      aj__window_done (win, row);
    }
  aj_point_free (pt);
}

int
aj_map_run (const aj_map_spec *m, const aj_params *base, aj_map_row_fn fn, void *data)
{
  int status = aj_params_check (base, NULL);
  if (status)
    return status;
  if (m->nmetrics == 0 || m->nmetrics > AJ_NMETRICS || m->x.n == 0 || m->y.n == 0
      || m->row_step == 0)
    AJ_FAIL (GSL_EINVAL);
  size_t nrows = aj_map_rows (m);
  if (nrows == 0)
    return AJ_OK;
  grid g = { .m = m, .fn = fn, .data = data, .nx = m->x.n, .first = m->row_first,
             .step = m->row_step };
  size_t slots = WINDOW_ROWS + 1;
  if (slots > nrows)
    slots = nrows;
  aj__window win;
  g.values = malloc (slots * g.nx * m->nmetrics * sizeof *g.values);
  g.xs = malloc (g.nx * sizeof *g.xs);
  g.status = malloc (slots * g.nx * sizeof *g.status);
  int win_failed = aj__window_init (&win, nrows, g.nx, slots, emit_row, &g);
  if (!g.values || !g.xs || !g.status || win_failed)
    {
      free (g.values), free (g.xs), free (g.status);
      if (!win_failed)
        aj__window_free (&win);
      AJ_FAIL (GSL_ENOMEM);
    }
  for (size_t ix = 0; ix < g.nx; ix++)
    g.xs[ix] = aj_axis_value (&m->x, ix);

#pragma omp parallel num_threads (thread_count (m, nrows * g.nx))
  work (m, base, &g, &win, slots);
  status = aj__window_status (&win);
  aj__window_free (&win);
  free (g.values), free (g.xs), free (g.status);
  return status;
}
