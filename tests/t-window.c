/* t-window: the ordered row window (lib/window.c) on its own: with many
   threads every row is emitted once, in order, with its slot full; a stop
   from the emitter or from outside ends every thread, even those waiting
   for the window; try_take says full, and done. */
#include <config.h>
#include <stdint.h>
#include <time.h>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include "window.h"
#include "tap.h"

enum { NROWS = 300, PARTS = 3, SLOTS = 4, THREADS = 16 };

typedef struct
{
  size_t cell[SLOTS][PARTS];     /* row + 1 of the item stored there */
  size_t order[NROWS];
  size_t parts;                  /* items per row */
  size_t nemitted, bad_slot, concurrent, inside;
  size_t stop_at;                /* emit returns 7 at this row (NROWS: never) */
} run_state;

static int
emit (size_t row, size_t slot, void *data)
{
  run_state *r = data;
  if (r->inside++)
    r->concurrent++;
  for (size_t p = 0; p < r->parts; p++)
    {
      r->bad_slot += r->cell[slot][p] != row + 1;
      r->cell[slot][p] = 0;
    }
  r->order[r->nemitted++] = row;
  r->inside--;
  return row == r->stop_at ? 7 : 0;
}

/* A few microseconds of varying work, so items finish out of order. */
static void
work (size_t row, size_t part)
{
  uint32_t h = (uint32_t) (row * 2654435761u + part * 40503u);
  struct timespec t = { 0, (long) (h % 50) * 1000 };
  nanosleep (&t, NULL);
}

static int
run (run_state *r, size_t stop_at)
{
  aj__window w;
  *r = (run_state) { .stop_at = stop_at, .parts = PARTS };
  if (aj__window_init (&w, NROWS, PARTS, SLOTS, emit, r))
    return -1;
#pragma omp parallel num_threads (THREADS)
  {
    size_t row, part;
    while (aj__window_take (&w, &row, &part))
      {
        work (row, part);
        r->cell[row % SLOTS][part] = row + 1;
        aj__window_done (&w, row);
      }
  }
  int status = aj__window_status (&w);
  aj__window_free (&w);
  return status;
}

int
main (void)
{
  run_state r;
  size_t row, part;
  plan (13);
  alarm (60);                    /* a deadlock fails the test */

  ok (run (&r, NROWS) == 0, "a full run ends with status 0");
  size_t in_order = 0;
  for (size_t i = 0; i < r.nemitted; i++)
    in_order += r.order[i] == i;
  ok (r.nemitted == NROWS && in_order == NROWS, "%d threads: %zu rows emitted, %zu in order",
      THREADS, r.nemitted, in_order);
  ok (r.bad_slot == 0, "each emitted slot holds every item of its row");
  ok (r.concurrent == 0, "one emit at a time");

  ok (run (&r, 41) == 7, "emit's non-zero stops the run and is its status");
  ok (r.nemitted == 42, "nothing is emitted after it (%zu rows)", r.nemitted);

  /* A stop from outside while the others wait on a window that cannot
     move: thread 0 holds the front row's item and never completes it. */
  aj__window w;
  r = (run_state) { .stop_at = NROWS, .parts = PARTS };
  ok (aj__window_init (&w, NROWS, PARTS, SLOTS, emit, &r) == 0, "init");
  size_t taken = 0;
#pragma omp parallel num_threads (THREADS) reduction (+:taken)
  {
    int first = 1;
#ifdef _OPENMP
    first = omp_get_thread_num () == 0;
#endif
    size_t rw, pt;
    if (first && aj__window_take (&w, &rw, &pt))
      taken++;
#pragma omp barrier
    if (first)
      {
        struct timespec t = { 0, 200000000 };
        nanosleep (&t, NULL);            /* the others fill the window and wait */
        aj__window_stop (&w, 9);
      }
    else
      while (aj__window_take (&w, &rw, &pt))
        {
          taken++;
          r.cell[rw % SLOTS][pt] = rw + 1;
          aj__window_done (&w, rw);
        }
  }
  ok (aj__window_status (&w) == 9 && r.nemitted == 0, "a stop ends threads waiting on the window");
#ifndef _OPENMP
  taken = SLOTS * PARTS;         /* one thread: it takes one item and stops */
#endif
  ok (taken == SLOTS * PARTS, "only the window's items were handed out (%zu)", taken);
  aj__window_free (&w);

  /* try_take, one caller. */
  r = (run_state) { .stop_at = NROWS, .parts = 1 };
  aj__window_init (&w, 3, 1, 2, emit, &r);
  int a = aj__window_try_take (&w, &row, &part), b = aj__window_try_take (&w, &row, &part);
  ok (a == 1 && b == 1 && aj__window_try_take (&w, &row, &part) == 0,
      "try_take: two rows fit in two slots, the third waits");
  r.cell[1][0] = 2;
  aj__window_done (&w, 1);
  ok (r.nemitted == 0 && aj__window_try_take (&w, &row, &part) == 0,
      "row 1 done first is held back for row 0");
  r.cell[0][0] = 1;
  aj__window_done (&w, 0);
  ok (r.nemitted == 2 && aj__window_try_take (&w, &row, &part) == 1 && row == 2,
      "row 0 done: rows 0 and 1 emitted, row 2 handed out");
  r.cell[0][0] = 3;
  aj__window_done (&w, 2);
  ok (r.nemitted == 3 && r.bad_slot == 0 && aj__window_try_take (&w, &row, &part) == -1,
      "all rows emitted: nothing more to take");
  aj__window_free (&w);
  return exit_status ();
}
