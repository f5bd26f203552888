// pace: motion preview renderer. The command line itself is the pace_cli library (tools/cli/).
#include "pace/cli/app.h"

int main(int argc, char** argv) { return pace::cli::run_command_line(argc, argv); }
