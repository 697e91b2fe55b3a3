/* map-mpi.c: aj-map's rows shared among MPI ranks.  Rank 0 hands out rows
   one at a time to whichever rank asks (point costs differ by orders of
   magnitude, so fixed blocks would leave ranks idle), collects the results
   and passes them to the row writer in grid order; the other ranks compute
   each row with their OpenMP threads. */
#include <config.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <mpi.h>
#include <gsl/gsl_errno.h>
#include "map-mpi.h"
#include "window.h"

enum { TAG_RESULT = 1, TAG_ROW = 2 };

/* Only a process started by an MPI launcher joins MPI: a plain run of
   aj-map stays a serial program and needs no MPI runtime. */
int
aj_map_mpi_init (int *argc, char ***argv, int *rank, int *size)
{
  static const char *const launched[] = {
    "OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", NULL
  };
  int found = 0;
  *rank = 0, *size = 1;
  for (int i = 0; launched[i]; i++)
    found |= getenv (launched[i]) != NULL;
  if (!found)
    return 0;
  if (MPI_Init (argc, argv) != MPI_SUCCESS)
    return -1;
  MPI_Comm_rank (MPI_COMM_WORLD, rank);
  MPI_Comm_size (MPI_COMM_WORLD, size);
  return 1;
}

void
aj_map_mpi_finalize (void)
{
  int up = 0, down = 0;
  MPI_Initialized (&up);
  MPI_Finalized (&down);
  if (up && !down)
    MPI_Finalize ();
}

void
aj_map_mpi_abort (int code)
{
  MPI_Abort (MPI_COMM_WORLD, code);
  exit (code);
}

/* A message: the grid row (y index; -1: none yet), nx statuses,
   nx * nmetrics values.  Rows travel as grid indices, so a worker needs
   none of rank 0's bookkeeping (a resumed run's first row, say). */
static size_t
message_len (const aj_map_spec *m)
{
  return 1 + m->x.n + m->x.n * m->nmetrics;
}

typedef struct
{
  double *msg;
  size_t nx, nmetrics;
} collect_state;

static int
collect_row (size_t iy, const double x[], double y, const double values[],
             const int status[], void *data)
{
  (void) iy, (void) x, (void) y;
  collect_state *c = data;
  for (size_t i = 0; i < c->nx; i++)
    c->msg[1 + i] = status[i];
  memcpy (c->msg + 1 + c->nx, values, c->nx * c->nmetrics * sizeof *values);
  return 0;
}

int
aj_map_mpi_work (const aj_map_spec *m, const aj_params *base)
{
  size_t len = message_len (m);
  double *msg = malloc (len * sizeof *msg);
  if (msg == NULL)
    return GSL_ENOMEM;
  collect_state c = { msg, m->x.n, m->nmetrics };
  msg[0] = -1;
  for (;;)
    {
      long row;
      MPI_Send (msg, (int) len, MPI_DOUBLE, 0, TAG_RESULT, MPI_COMM_WORLD);
      MPI_Recv (&row, 1, MPI_LONG, 0, TAG_ROW, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (row < 0)
        break;
      aj_map_spec one = *m;
      one.row_first = (size_t) row, one.row_step = 1, one.row_count = 1;
      int status = aj_map_run (&one, base, collect_row, &c);
      if (status)               /* the whole row failed (workspace allocation) */
        for (size_t i = 0; i < m->x.n; i++)
          {
            msg[1 + i] = status;
            for (size_t k = 0; k < m->nmetrics; k++)
              msg[1 + m->x.n + i * m->nmetrics + k] = NAN;
          }
      msg[0] = (double) row;
    }
  free (msg);
  return 0;
}

/* Rank 0's rows done but not yet written, in the window's slots. */
typedef struct
{
  const aj_map_spec *m;
  aj_map_row_fn fn;
  void *data;
  double *slots, *xs;           /* window * message_len; nx */
  int *status;                  /* nx */
} manage_state;

static int
write_slot (size_t row, size_t slot, void *data)
{
  manage_state *ms = data;
  const aj_map_spec *m = ms->m;
  double *s = ms->slots + slot * message_len (m);
  size_t iy = m->row_first + row * m->row_step;
  for (size_t i = 0; i < m->x.n; i++)
    ms->status[i] = (int) s[1 + i];
  return ms->fn (iy, ms->xs, aj_axis_value (&m->y, iy), s + 1 + m->x.n, ms->status, ms->data);
}

int
aj_map_mpi_manage (const aj_map_spec *m, const aj_params *base, aj_map_row_fn fn,
                   void *data)
{
  int size;
  MPI_Comm_size (MPI_COMM_WORLD, &size);
  size_t workers = (size_t) size - 1, nrows = aj_map_rows (m), nx = m->x.n;
  if (workers == 0)
    return aj_map_run (m, base, fn, data);
  /* Rows done but not yet written wait in a window; a worker asking for a
     row beyond it waits, so memory stays bounded whatever the costs. */
  size_t window = 4 * workers, len = message_len (m);
  manage_state ms = { m, fn, data, malloc (window * len * sizeof (double)),
                      malloc (nx * sizeof (double)), malloc (nx * sizeof (int)) };
  int *waiting = malloc (workers * sizeof *waiting);
  double *msg = malloc (len * sizeof *msg);
  aj__window win;
  int win_failed = aj__window_init (&win, nrows, 1, window, write_slot, &ms);
  if (!ms.slots || !ms.xs || !ms.status || !waiting || !msg || win_failed)
    aj_map_mpi_abort (1);
  for (size_t i = 0; i < nx; i++)
    ms.xs[i] = aj_axis_value (&m->x, i);
  size_t nwaiting = 0, released = 0;
  while (released < workers)
    {
      int flag = 0;
      MPI_Status st;
      /* Poll with a short sleep: rank 0 would otherwise spin a core. */
      MPI_Iprobe (MPI_ANY_SOURCE, TAG_RESULT, MPI_COMM_WORLD, &flag, &st);
      if (!flag)
        {
          struct timespec nap = { 0, 200000 };
          nanosleep (&nap, NULL);
          continue;
        }
      MPI_Recv (msg, (int) len, MPI_DOUBLE, st.MPI_SOURCE, TAG_RESULT, MPI_COMM_WORLD,
                MPI_STATUS_IGNORE);
      if (msg[0] >= 0)
        {
          size_t r = ((size_t) msg[0] - m->row_first) / m->row_step;
          memcpy (ms.slots + (r % window) * len, msg, len * sizeof *msg);
          aj__window_done (&win, r);
        }
      waiting[nwaiting++] = st.MPI_SOURCE;
      /* Answer the waiting workers: a row inside the window, or done. */
      size_t keep = 0;
      for (size_t w = 0; w < nwaiting; w++)
        {
          size_t r, part;
          long row = -1;
          int got = aj__window_try_take (&win, &r, &part);
          if (got == 0)
            {
              waiting[keep++] = waiting[w];
              continue;
            }
          if (got > 0)
            row = (long) (m->row_first + r * m->row_step);
          else
            released++;
          MPI_Send (&row, 1, MPI_LONG, waiting[w], TAG_ROW, MPI_COMM_WORLD);
        }
      nwaiting = keep;
    }
  int stop = aj__window_status (&win);
  aj__window_free (&win);
  free (ms.slots), free (ms.xs), free (ms.status), free (waiting), free (msg);
  return stop;
}
