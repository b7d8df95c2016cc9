// `spinesim study ...`: parameter studies (docs/studies.md). Parses its own options (the other
// commands' parser is app/cli/arguments.cpp) and returns the exit code: 0 success, 1 some case
// failed (or is still pending after gather), 2 bad input.
#pragma once

namespace spine::cli {

int studyCommand(int argc, char** argv);   // argv[1] == "study"

}  // namespace spine::cli
