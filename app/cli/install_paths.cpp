#include "app/cli/install_paths.h"

#include <sys/stat.h>
#include <unistd.h>

#include <climits>

namespace spine::cli {

namespace {

bool isDir(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

// <prefix>/share/spinesim when the executable is <prefix>/bin/spinesim and that folder exists.
std::string installedShare() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  std::string exe(buf, size_t(n));
  const auto slash = exe.rfind('/');
  if (slash == std::string::npos) return "";
  const std::string share = exe.substr(0, slash) + "/../share/spinesim";
  return isDir(share + "/data") ? share : "";
}

}  // namespace

std::string installedDataDir() {
  const std::string share = installedShare();
  return share.empty() ? std::string(SPINE_DATA_DIR) : share + "/data";
}

std::string installedScriptsDir() {
  const std::string share = installedShare();
  return share.empty() ? std::string(SPINE_SCRIPTS_DIR) : share + "/scripts";
}

}  // namespace spine::cli
