#pragma once
// `pace compare A B [options]`: idiff's comparison for frames and frame sequences.
//
// Exit codes are idiff's own (CompareResult in compare.h):
//   0 pass, 1 warning, 2 failure, 3 size mismatch, 4 a file missing or unreadable;
// a sequence exits with its worst frame's code. Bad input — a usage error (an unknown option, a
// missing argument), a malformed --frames list or pattern, --frames for two single files, a --diff
// without a frame token for a sequence — exits with exit_compare_bad_input (5, command.h): it
// cannot share 2 with idiff's "failure".

#include <CLI/CLI.hpp>

#include "pace/cli/command.h"
#include "pace/compare/compare.h"
#include "pace/compare/compare_sequence.h"

namespace pace::cli {

// Runs a parsed request: prints one line per frame (only those that do not pass when quiet)
// and the summary to stdout, and returns the exit code.
int run_compare(const compare::SequenceRequest& request, bool quiet);

}  // namespace pace::cli
