// dkgrasp: the command line. Everything happens in runCli so that tests can call it.
#include "app/commands/cli.h"

int main(int argc, char** argv) { return dk::runCli(argc, argv); }
