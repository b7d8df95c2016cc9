// The spinesim sub-commands: run, compare, info, bench. Each returns the process exit code:
// 0 success, 1 the simulation failed (diverged), 2 bad input (usage, scenario, data files).
#pragma once

#include <string>
#include <vector>

namespace spine::cli {

struct Options {
  std::string command;         // run | compare | info | bench
  std::string scenario;        // path to the scenario XML
  std::string out_dir;         // --out
  std::string data_dir;        // --data (default: the source tree's data/)
  std::string variant;         // --variant: override the scenario's disc variant
  std::vector<std::string> integrators;   // bench --integrators a,b
  double bench_time = -1;      // bench --time: simulated seconds (default: the scenario's)
  int jobs = 2;                // compare --jobs
  bool json = false;           // info --json
  std::string info_list;       // info --muscles | --ligaments | --coordinates
  bool quiet = false;          // no progress line
  bool report = true;          // compare --no-report
  std::string self;            // argv[0], to start child runs
};

// Parses argv; throws std::invalid_argument with a usage hint on bad arguments.
Options parseArguments(int argc, char** argv);
std::string usage();

int runCommand(const Options& o);
int compareCommand(const Options& o);
int infoCommand(const Options& o);
int benchCommand(const Options& o);
int viewCommand(const Options& o);   // app/cli/view_command.cpp

}  // namespace spine::cli
