// The executable `vecsym` (cli.h does the work).
#include "cli.h"

int main(int argc, char** argv) { return vecsym::run_cli(argc, argv); }
