/* window.c: rows computed out of order, handed on in order (window.h). */
#include <config.h>
#include <stdlib.h>
#include <time.h>
#include "window.h"

#ifdef _OPENMP
#define LOCK(w) omp_set_lock (&(w)->lock)
#define UNLOCK(w) omp_unset_lock (&(w)->lock)
#else
#define LOCK(w) ((void) (w))
#define UNLOCK(w) ((void) (w))
#endif

int
aj__window_init (aj__window *w, size_t nrows, size_t parts, size_t slots,
                 aj__window_emit emit, void *data)
{
  *w = (aj__window) { .nrows = nrows, .parts = parts, .slots = slots, .emit = emit,
                      .data = data };
  w->done = calloc (slots, sizeof *w->done);
  if (w->done == NULL)
    return -1;
#ifdef _OPENMP
  omp_init_lock (&w->lock);
#endif
  return 0;
}

void
aj__window_free (aj__window *w)
{
  if (w->done == NULL)
    return;
#ifdef _OPENMP
  omp_destroy_lock (&w->lock);
#endif
  free (w->done);
  w->done = NULL;
}

/* With the lock held. */
static int
take_locked (aj__window *w, size_t *row, size_t *part)
{
  if (w->stop || w->next >= w->nrows * w->parts)
    return -1;
  size_t r = w->next / w->parts;
  if (r >= w->emitted + w->slots)
    return 0;
  *row = r, *part = w->next % w->parts;
  w->next++;
  return 1;
}

int
aj__window_try_take (aj__window *w, size_t *row, size_t *part)
{
  LOCK (w);
  int got = take_locked (w, row, part);
  UNLOCK (w);
  return got;
}

int
aj__window_take (aj__window *w, size_t *row, size_t *part)
{
  /* The front row is being computed by callers that hold its items, and
     the last of them emits it; meanwhile sleep, a little longer each time
     (up to a millisecond), so that a waiting thread leaves the cores to
     them. */
  long nap_ns = 20000;
  for (;;)
    {
      int got = aj__window_try_take (w, row, part);
      if (got != 0)
        return got > 0;
      struct timespec nap = { 0, nap_ns };
      nanosleep (&nap, NULL);
      if (nap_ns < 1000000)
        nap_ns *= 2;
    }
}

int
aj__window_done (aj__window *w, size_t row)
{
  LOCK (w);
  w->done[row % w->slots]++;
  while (!w->stop && w->emitted < w->nrows
         && w->done[w->emitted % w->slots] == w->parts)
    {
      size_t slot = w->emitted % w->slots;
      int rc = w->emit (w->emitted, slot, w->data);
      w->done[slot] = 0;
      w->emitted++;
      if (rc)
        w->stop = rc;
    }
  int stop = w->stop;
  UNLOCK (w);
  return stop;
}

int
aj__window_stop (aj__window *w, int status)
{
  LOCK (w);
  if (!w->stop)
    w->stop = status;
  int stop = w->stop;
  UNLOCK (w);
  return stop;
}

int
aj__window_status (aj__window *w)
{
  LOCK (w);
  int stop = w->stop;
  UNLOCK (w);
  return stop;
}
