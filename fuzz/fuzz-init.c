/* fuzz-init.c: libFuzzer's start-up hook: GSL reports errors by status, as
   the tools have it, instead of aborting. */
#include <config.h>
#include "fuzz.h"

int LLVMFuzzerInitialize (int *argc, char ***argv);

int
LLVMFuzzerInitialize (int *argc, char ***argv)
{
  (void) argc, (void) argv;
  gsl_set_error_handler_off ();
  return 0;
}
