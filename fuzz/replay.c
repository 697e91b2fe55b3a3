/* replay.c: run a fuzz target on files, without libFuzzer: the corpus and
   the regression inputs, in make check.  Prints one TAP line per file. */
#include <config.h>
#include <stdio.h>
#include <stdlib.h>
#include "fuzz.h"

int
main (int argc, char **argv)
{
  static uint8_t buf[1 << 16];
  gsl_set_error_handler_off ();
  printf ("1..%d\n", argc - 1);
  for (int i = 1; i < argc; i++)
    {
      FILE *f = fopen (argv[i], "rb");
      size_t n = f ? fread (buf, 1, sizeof buf, f) : 0;
      if (f == NULL)
        {
          printf ("not ok %d - %s: cannot read\n", i, argv[i]);
          continue;
        }
      fclose (f);
      LLVMFuzzerTestOneInput (buf, n);  /* aborts on a broken invariant */
      printf ("ok %d - %s\n", i, argv[i]);
      fflush (stdout);
    }
  return 0;
}
