#include "tap.h"
int main(void){plan(0);return exit_status();}
