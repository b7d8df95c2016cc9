#include "app/cli/study_command.h"

#include <cstdio>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/study/case_runner.h"
#include "app/study/results_table.h"
#include "app/study/slurm_jobs.h"
#include "app/study/study_folder.h"
#include "app/study/study_reader.h"

namespace spine::cli {
namespace {

const char* kUsage =
    "usage:\n"
    "  spinesim study run STUDY.xml [--out DIR] [--jobs N] [--retry-failed] [--data DIR]\n"
    "  spinesim study case STUDY.xml --index I [--out DIR] [--retry-failed] [--data DIR]\n"
    "  spinesim study gather STUDY.xml [--out DIR]\n"
    "  spinesim study slurm STUDY.xml [--out DIR] [--partition P] [--time T] [--max-running M] [--submit] [--data DIR]\n"
    "  spinesim study expand STUDY.xml [--out DIR]     (write the case folders only)\n"
    "DIR defaults to results/studies/<study name>; docs/studies.md describes the study file.\n";

struct StudyOptions {
  std::string sub, file, out, data, partition, time_limit;
  int jobs = 2, index = -1, max_running = 0;
  bool retry_failed = false, submit = false;
};

int toInt(const std::string& option, const std::string& v) {
  std::size_t used = 0;
  int n = 0;
  try {
    n = std::stoi(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v.size() || v.empty()) throw std::invalid_argument(option + " needs an integer, got '" + v + "'");
  return n;
}

StudyOptions parse(int argc, char** argv) {
  StudyOptions o;
  if (argc < 3) throw std::invalid_argument("study needs a sub-command");
  o.sub = argv[2];
  const std::vector<std::string> subs = {"run", "case", "gather", "slurm", "expand"};
  bool known = false;
  for (const auto& s : subs) known = known || s == o.sub;
  if (!known) throw std::invalid_argument("unknown study command '" + o.sub + "'; expected run, case, gather, slurm or expand");
  auto value = [&](int& i) -> std::string {
    if (i + 1 >= argc) throw std::invalid_argument(std::string(argv[i]) + " needs a value");
    return argv[++i];
  };
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out") o.out = value(i);
    else if (a == "--data") o.data = value(i);
    else if (a == "--jobs") o.jobs = toInt(a, value(i));
    else if (a == "--index") o.index = toInt(a, value(i));
    else if (a == "--partition") o.partition = value(i);
    else if (a == "--time") o.time_limit = value(i);
    else if (a == "--max-running") o.max_running = toInt(a, value(i));
    else if (a == "--retry-failed") o.retry_failed = true;
    else if (a == "--submit") o.submit = true;
    else if (!a.empty() && a[0] == '-') throw std::invalid_argument("unknown option '" + a + "'");
    else if (o.file.empty()) o.file = a;
    else throw std::invalid_argument("unexpected argument '" + a + "'");
  }
  if (o.file.empty()) throw std::invalid_argument("study " + o.sub + " needs a study file");
  if (o.jobs < 1) throw std::invalid_argument("--jobs must be at least 1");
  if (o.sub == "case" && o.index < 0) throw std::invalid_argument("study case needs --index I (0-based)");
  return o;
}

int gather(const study::Study& s, const study::Expansion& x, const std::string& out) {
  const study::GatherCounts g = study::writeResultsTable(s, x, out);
  std::printf("%s/results.csv: %d ok, %d failed, %d pending\n", out.c_str(), g.ok, g.failed, g.pending);
  return g.failed || g.pending ? 1 : 0;
}

int dispatch(const StudyOptions& o) {
  const study::Study s = study::readStudy(o.file);
  const study::Expansion x = study::expandStudy(s);
  const std::string out = o.out.empty() ? "results/studies/" + s.name : o.out;
  const int n = int(x.cases.size());
  study::RunSettings rs;
  rs.out = out;
  rs.jobs = o.jobs;
  rs.spinesim = study::selfExecutable();
  rs.run_self = true;
  rs.data_dir = o.data;
  rs.retry_failed = o.retry_failed;

  if (o.sub == "gather") return gather(s, x, out);
  if (o.sub == "case") {
    if (o.index >= n)
      throw std::invalid_argument("--index " + std::to_string(o.index) + ": the study has " + std::to_string(n) +
                                  " cases (0.." + std::to_string(n - 1) + ")");
    study::prepareStudyFolder(s, x, out, o.index);
    rs.jobs = 1;
    const study::RunCounts c = study::runCases(x, rs, {o.index});
    if (c.skipped) std::printf("case %s already finished\n", study::caseFolderName(o.index, n).c_str());
    return c.failed ? 1 : 0;
  }
  std::optional<study::FolderLock> lock;
  if (o.sub == "run") lock.emplace(out);
  study::prepareStudyFolder(s, x, out);
  std::printf("study %s: %s design, %d cases -> %s\n", s.name.c_str(), study::toString(s.design.type).c_str(), n, out.c_str());
  std::fflush(stdout);
  if (o.sub == "expand") return 0;
  if (o.sub == "slurm") {
    study::SlurmSettings ss;
    ss.study_file = o.file;
    ss.out = out;
    ss.spinesim = rs.spinesim;
    ss.data_dir = o.data;
    ss.partition = o.partition;
    ss.time_limit = o.time_limit;
    ss.max_running = o.max_running;
    const study::SlurmScripts scripts = study::writeSlurmScripts(s, x, ss);
    std::printf("wrote %s, %s and %s\n", scripts.cases.c_str(), scripts.gather.c_str(), scripts.submit.c_str());
    if (o.submit) std::printf("submitted: case array and gather jobs %s\n", study::submitSlurmJobs(scripts).c_str());
    else std::printf("submit with: sh %s\n", scripts.submit.c_str());
    return 0;
  }
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  const study::RunCounts c = study::runCases(x, rs, all);
  std::printf("%d cases run, %d already finished, %d failed\n", c.ran, c.skipped, c.failed);
  return gather(s, x, out);
}

}  // namespace

int studyCommand(int argc, char** argv) {
  StudyOptions o;
  try {
    if (argc >= 3 && (std::string(argv[2]) == "--help" || std::string(argv[2]) == "-h")) {
      std::printf("%s", kUsage);
      return 0;
    }
    o = parse(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "spinesim: %s\n\n%s", e.what(), kUsage);
    return 2;
  }
  try {
    return dispatch(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "spinesim: %s\n", e.what());
    return 2;
  }
}

}  // namespace spine::cli
