#include "app/study/slurm_jobs.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "app/study/study_folder.h"

extern char** environ;

namespace spine::study {

namespace fs = std::filesystem;

std::string shellQuoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

namespace {

std::string absolute(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

std::string studyCommand(const SlurmSettings& s, const std::string& sub, const std::string& extra) {
  std::string cmd = "exec " + shellQuoted(absolute(s.spinesim)) + " study " + sub + " " + shellQuoted(absolute(s.study_file)) +
                    " --out " + shellQuoted(absolute(s.out)) + extra;
  if (!s.data_dir.empty()) cmd += " --data " + shellQuoted(absolute(s.data_dir));
  return cmd + "\n";
}

void writeScript(const std::string& path, const std::string& text) {
  writeFileAtomically(path, text);
  ::chmod(path.c_str(), 0755);
}

// Runs argv (searched in PATH), returns its stdout; throws with its stderr when it fails.
std::string capture(const std::vector<std::string>& args) {
  int outPipe[2], errPipe[2];
  if (::pipe(outPipe) != 0 || ::pipe(errPipe) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  std::vector<char*> argv;
  std::vector<std::string> copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, outPipe[1], 1);
  posix_spawn_file_actions_adddup2(&actions, errPipe[1], 2);
  posix_spawn_file_actions_addclose(&actions, outPipe[0]);
  posix_spawn_file_actions_addclose(&actions, errPipe[0]);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(outPipe[1]);
  ::close(errPipe[1]);
  auto drain = [](int fd) {
    std::string s;
    char buf[4096];
    for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) s.append(buf, std::size_t(n));
    ::close(fd);
    return s;
  };
  // sbatch prints little; reading stdout to the end, then stderr, cannot block on a full pipe.
  const std::string out = drain(outPipe[0]);
  const std::string err = drain(errPipe[0]);
  if (rc != 0) throw std::runtime_error("cannot start " + args[0] + ": " + std::strerror(rc));
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(args[0] + " failed: " + (err.empty() ? "exit status " + std::to_string(status) : err));
  return out;
}

std::string jobId(const std::string& parsable) {
  // --parsable prints "<id>" or "<id>;<cluster>"
  std::string id = parsable.substr(0, parsable.find_first_of(";\n"));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error("sbatch printed no job id: \"" + parsable + "\"");
  return id;
}

}  // namespace

SlurmScripts writeSlurmScripts(const Study& s, const Expansion& x, const SlurmSettings& settings) {
  const std::string dir = absolute(settings.out) + "/slurm";
  fs::create_directories(dir);
  SlurmScripts paths{dir + "/cases.sbatch", dir + "/gather.sbatch", dir + "/submit.sh"};
  const int n = int(x.cases.size());
  std::string common;
  if (!settings.partition.empty()) common += "#SBATCH --partition=" + settings.partition + "\n";

  std::string cases = "#!/bin/sh\n# " + s.name + ": " + std::to_string(n) + " cases, one array index each (written by spinesim study slurm)\n";
  cases += "#SBATCH --job-name=" + s.name + "-cases\n";
  cases += "#SBATCH --array=0-" + std::to_string(n - 1) + (settings.max_running > 0 ? "%" + std::to_string(settings.max_running) : "") + "\n";
  cases += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  cases += "#SBATCH --output=" + dir + "/case-%a.out\n";
  if (!settings.time_limit.empty()) cases += "#SBATCH --time=" + settings.time_limit + "\n";
  cases += common;
  cases += studyCommand(settings, "case", " --index \"$SLURM_ARRAY_TASK_ID\"");
  writeScript(paths.cases, cases);

  std::string gather = "#!/bin/sh\n# " + s.name + ": results.csv from the case folders, after the array job\n";
  gather += "#SBATCH --job-name=" + s.name + "-gather\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  gather += "#SBATCH --output=" + dir + "/gather.out\n";
  gather += common;
  gather += studyCommand(settings, "gather", "");
  writeScript(paths.gather, gather);

  std::string submit = "#!/bin/sh\n# Submits the case array and the gather job that waits for it.\nset -e\n";
  submit += "cases=$(sbatch --parsable " + shellQuoted(paths.cases) + ")\n";
  submit += "gather=$(sbatch --parsable --dependency=afterany:\"${cases%%;*}\" " + shellQuoted(paths.gather) + ")\n";
  submit += "echo \"case array job ${cases%%;*}, gather job ${gather%%;*}\"\n";
  writeScript(paths.submit, submit);
  return paths;
}

std::string submitSlurmJobs(const SlurmScripts& scripts) {
  const std::string cases = jobId(capture({"sbatch", "--parsable", scripts.cases}));
  const std::string gather = jobId(capture({"sbatch", "--parsable", "--dependency=afterany:" + cases, scripts.gather}));
  return cases + " " + gather;
}

}  // namespace spine::study
