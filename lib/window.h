/* window.h: rows computed out of order, handed on in order (internal).

   A run of NROWS rows of PARTS items each (grid points, say) is handed out
   item by item, in order, to whoever asks: with OpenMP threads, any
   thread; without them, one caller.  At most SLOTS rows are in flight, so
   a caller keeps one row's results per slot (slot = row % SLOTS).  The
   caller that completes the last item of the front row -- whichever it is
   -- emits that row and every complete row behind it, in order, one emit
   at a time: no caller depends on another to make progress.  Once the run
   stops (EMIT returned non-zero, or aj__window_stop), nothing more is
   handed out or emitted and every waiting caller returns.

   The state is behind one lock (an OpenMP lock when built with OpenMP),
   held while EMIT runs.  This file is also compiled into aj-map for its
   MPI rank 0, which calls it from one thread. */
#ifndef AJ_WINDOW_H
#define AJ_WINDOW_H

#include <stddef.h>
#ifdef _OPENMP
#include <omp.h>
#endif

/* Emit ROW (0-based, in the run's order), whose results are in SLOT; a
   non-zero return stops the run and becomes its status. */
typedef int (*aj__window_emit) (size_t row, size_t slot, void *data);

typedef struct
{
  size_t nrows, parts, slots;
  size_t next;                  /* the next item to hand out: row next / parts */
  size_t emitted;               /* rows emitted */
  size_t *done;                 /* per slot, items of its row completed */
  int stop;                     /* non-zero once the run has stopped */
  aj__window_emit emit;
  void *data;
#ifdef _OPENMP
  omp_lock_t lock;
#endif
} aj__window;

/* SLOTS >= 1 and PARTS >= 1.  0, or non-zero when out of memory. */
int aj__window_init (aj__window *w, size_t nrows, size_t parts, size_t slots,
                     aj__window_emit emit, void *data);
void aj__window_free (aj__window *w);

/* The next item, waiting (asleep, not spinning) while its row is beyond
   the window: 1 with *ROW and *PART set; 0 when every item has been handed
   out or the run has stopped. */
int aj__window_take (aj__window *w, size_t *row, size_t *part);
/* The same without waiting: 1 taken, 0 the window is full for now, -1 no
   item will ever be handed out again. */
int aj__window_try_take (aj__window *w, size_t *row, size_t *part);

/* One item of ROW is complete (its results stored in slot ROW % SLOTS);
   emits what is complete at the front.  Returns the run's status (0 while
   it goes on). */
int aj__window_done (aj__window *w, size_t row);

/* Stop the run with STATUS (non-zero), unless it has stopped already: the
   first status is kept.  Returns the run's status. */
int aj__window_stop (aj__window *w, int status);

/* The run's status: 0 while it goes on or after it finished cleanly. */
int aj__window_status (aj__window *w);

#endif
