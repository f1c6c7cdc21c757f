// The hashire executable: the command line lives in tools/command_line.cpp.

#include "tools/command_line.h"

int main(int argc, char** argv) { return hashire::tools::runCommandLine(argc, argv); }
