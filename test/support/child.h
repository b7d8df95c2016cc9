// Starting `spinesim` as a child process without a shell, for tests that must act on the running
// process (send it a signal) or set its limits (a file-size limit standing in for a full disk).
// stdout and stderr go to files in a folder; header-only.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "test/support/process.h"

namespace spine_test {

struct ChildOptions {
  long long file_size_limit = -1;   // RLIMIT_FSIZE in bytes (SIGXFSZ ignored: writes fail with EFBIG)
  std::string cwd;                   // working folder ("" = the test's)
};

class Child {
 public:
  Child(const std::vector<std::string>& args, const std::string& dir, const ChildOptions& opt = {})
      : m_out(dir + "/child_stdout.txt"), m_err(dir + "/child_stderr.txt") {
    std::vector<std::string> argv = {spinesimExe()};
    argv.insert(argv.end(), args.begin(), args.end());
    m_pid = ::fork();
    if (m_pid < 0) throw std::runtime_error("fork failed");
    if (m_pid == 0) {
      const int out = ::open(m_out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = ::open(m_err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int in = ::open("/dev/null", O_RDONLY);
      if (out < 0 || err < 0 || in < 0) ::_exit(126);
      ::dup2(out, 1);
      ::dup2(err, 2);
      ::dup2(in, 0);
      if (!opt.cwd.empty() && ::chdir(opt.cwd.c_str()) != 0) ::_exit(126);
      if (opt.file_size_limit >= 0) {
        ::signal(SIGXFSZ, SIG_IGN);
        rlimit lim{rlim_t(opt.file_size_limit), rlim_t(opt.file_size_limit)};
        ::setrlimit(RLIMIT_FSIZE, &lim);
      }
      std::vector<char*> cargv;
      for (std::string& a : argv) cargv.push_back(a.data());
      cargv.push_back(nullptr);
      ::execv(cargv[0], cargv.data());
      ::_exit(127);
    }
  }
  ~Child() {
    if (m_pid > 0 && !m_done) {
      ::kill(m_pid, SIGKILL);
      ::waitpid(m_pid, nullptr, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return m_pid; }
  void signal(int sig) const { ::kill(m_pid, sig); }

  // Waits for the end (at most `timeout_s`; then kills it and the result says signal 9).
  ProcessResult wait(double timeout_s = 300) {
    ProcessResult r;
    int status = 0;
    const auto t0 = std::chrono::steady_clock::now();
    while (true) {
      const pid_t p = ::waitpid(m_pid, &status, WNOHANG);
      if (p == m_pid) break;
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > timeout_s) {
        ::kill(m_pid, SIGKILL);
        ::waitpid(m_pid, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    m_done = true;
    if (WIFEXITED(status)) {
      r.exited = true;
      r.exit_code = WEXITSTATUS(status);
    } else if (WIFSIGNALED(status)) {
      r.signal = WTERMSIG(status);
    }
    r.out = readFile(m_out);
    r.err = readFile(m_err);
    return r;
  }

 private:
  std::string m_out, m_err;
  pid_t m_pid = -1;
  bool m_done = false;
};

// Waits until `path` holds at least `lines` lines (at most `timeout_s`); false on timeout.
inline bool waitForLines(const std::string& path, size_t lines, double timeout_s) {
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < timeout_s) {
    const std::string text = readFile(path);
    size_t n = 0;
    for (char c : text) n += c == '\n';
    if (n >= lines) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

}  // namespace spine_test
