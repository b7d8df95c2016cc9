#include "app/study/case_runner.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>

#include "app/study/study_folder.h"

extern char** environ;

namespace spine::study {
namespace {

using Clock = std::chrono::steady_clock;

struct Running {
  int index;
  std::string dir;
  Clock::time_point start;
};

// The run's own explanation: the last line of its log that starts with "spinesim: ".
std::string lastMessage(const std::string& log) {
  std::istringstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.rfind("spinesim: ", 0) == 0) last = line.substr(10);
  return last;
}

CaseStatus statusOf(int waitStatus, const std::string& dir, double wall) {
  CaseStatus st;
  st.wall_s = wall;
  if (WIFEXITED(waitStatus)) {
    st.exit_code = WEXITSTATUS(waitStatus);
    if (st.exit_code == 0 && std::filesystem::exists(dir + "/summary.json")) {
      st.status = "ok";
      return st;
    }
    st.status = "failed";
    st.message = lastMessage(readWholeFile(dir + "/log.txt"));
    if (st.message.empty())
      st.message = st.exit_code == 0 ? "the run wrote no summary.json" : "exit code " + std::to_string(st.exit_code);
  } else {
    st.status = "failed";
    const int sig = WIFSIGNALED(waitStatus) ? WTERMSIG(waitStatus) : 0;
    st.message = "killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
  }
  return st;
}

// Starts one case; returns its pid, or -1 with `error` set.
pid_t spawnCase(const RunSettings& s, const std::string& dir, std::string& error) {
  std::vector<std::string> args = {s.spinesim, "run", dir + "/scenario.xml", "--out", dir, "--quiet"};
  if (!s.data_dir.empty()) args.insert(args.end(), {"--data", s.data_dir});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string log = dir + "/log.txt";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  // The running executable itself (also when build/spinesim was rebuilt meanwhile), so that every
  // case of a study runs the same program; argv[0] is its path.
  const std::string exe = s.run_self && ::access("/proc/self/exe", X_OK) == 0 ? "/proc/self/exe" : s.spinesim;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    error = "cannot start " + s.spinesim + ": " + std::strerror(rc);
    return -1;
  }
  return pid;
}

}  // namespace

std::string selfExecutable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("spinesim") : p.string();
}

RunCounts runCases(const Expansion& x, const RunSettings& s, const std::vector<int>& indices) {
  RunCounts counts;
  std::vector<int> pending;
  for (int i : indices) {
    const CaseStatus st = readCaseStatus(caseFolder(s.out, x, i));
    if (st.status == "ok" || (st.status == "failed" && !s.retry_failed)) {
      ++counts.skipped;
      if (st.status == "failed") ++counts.failed;
    } else {
      pending.push_back(i);
    }
  }
  const int total = int(pending.size());
  std::map<pid_t, Running> running;
  int done = 0;
  auto finish = [&](int index, const std::string& dir, const CaseStatus& st) {
    writeCaseStatus(dir, st);
    ++done;
    ++counts.ran;
    if (st.status != "ok") ++counts.failed;
    if (s.progress) {
      std::printf("[%d/%d] case %s %s (%.1f s)%s%s\n", done, total, caseFolderName(index, int(x.cases.size())).c_str(),
                  st.status.c_str(), st.wall_s, st.message.empty() ? "" : ": ", st.message.c_str());
      std::fflush(stdout);
    }
  };
  std::size_t next = 0;
  while (next < pending.size() || !running.empty()) {
    while (next < pending.size() && int(running.size()) < s.jobs) {
      const int index = pending[next++];
      const std::string dir = caseFolder(s.out, x, index);
      std::string error;
      const auto start = Clock::now();
      const pid_t pid = spawnCase(s, dir, error);
      if (pid < 0) {
        CaseStatus st;
        st.status = "failed";
        st.message = error;
        finish(index, dir, st);
        continue;
      }
      running[pid] = {index, dir, start};
    }
    if (running.empty()) continue;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;   // no children left (should not happen while `running` is not empty)
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;   // not one of ours
    const Running r = it->second;
    running.erase(it);
    const double wall = std::chrono::duration<double>(Clock::now() - r.start).count();
    finish(r.index, r.dir, statusOf(status, r.dir, wall));
  }
  return counts;
}

}  // namespace spine::study
