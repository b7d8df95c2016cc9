// spinesim view RUN_DIR [--out FILE]: the 3-D viewer page of a run folder, written by
// scripts/viewer.py (three.js and the run's poses inlined; docs/output.md "3-D viewer").
#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "app/cli/commands.h"
#include "app/cli/install_paths.h"

namespace spine::cli {

namespace {
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

int viewCommand(const Options& o) {
  const std::string runDir = o.scenario;   // the positional argument
  struct stat st {};
  if (::stat(runDir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw std::invalid_argument(runDir + ": not a folder; expected a run folder written by spinesim run");
  const std::string out = o.out_dir.empty() ? runDir + "/view.html" : o.out_dir;
  const std::string cmd = "python3 " + quoted(installedScriptsDir() + "/viewer.py") + " " + quoted(runDir) +
                          " --out " + quoted(out);
  std::fflush(stdout);
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::fprintf(stderr, "spinesim: the viewer script failed (%s)\n", (installedScriptsDir() + "/viewer.py").c_str());
    return 2;
  }
  return 0;
}

}  // namespace spine::cli
