// The Slurm job scripts of `spinesim study slurm` (app/study/slurm_jobs.*): one array index per
// case, the case command with $SLURM_ARRAY_TASK_ID, absolute paths, and a gather job that depends
// on the whole array (afterany). Running them on a real Slurm is scripts/ci_slurm.sh.
#include <catch2/catch.hpp>

#include "app/study/case_builder.h"
#include "app/study/slurm_jobs.h"
#include "app/study/study_reader.h"
#include "test/support/process.h"

using namespace spine::study;

TEST_CASE("slurm: job array over the cases, gather after it", "[study][slurm]") {
  spine_test::TempDir dir("spinesim_slurm");
  spine_test::writeFile(dir.file("s.xml"), "<study name=\"six\" base=\"" + std::string(SPINE_DATA_DIR) +
                                               "/scenarios/static_check.xml\">\n"
                                               "<parameter name=\"m\" path=\"subject@mass\" min=\"60\" max=\"80\" levels=\"3\"/>\n"
                                               "<parameter name=\"sex\" path=\"subject@sex\" values=\"male female\"/>\n"
                                               "<design type=\"grid\"/>\n<output key=\"t_end_s\"/>\n</study>\n");
  const Study s = readStudy(dir.file("s.xml"));
  const Expansion x = expandStudy(s);
  REQUIRE(x.cases.size() == 6);
  SlurmSettings settings;
  settings.study_file = dir.file("s.xml");
  settings.out = dir.file("out");
  settings.spinesim = "/opt/bin/spinesim";
  settings.partition = "short";
  settings.time_limit = "0:30:00";
  settings.max_running = 2;
  const SlurmScripts scripts = writeSlurmScripts(s, x, settings);
  const std::string cases = spine_test::readFile(scripts.cases);
  CHECK(cases.rfind("#!/bin/sh\n", 0) == 0);
  CHECK(cases.find("#SBATCH --array=0-5%2\n") != std::string::npos);
  CHECK(cases.find("#SBATCH --partition=short\n") != std::string::npos);
  CHECK(cases.find("#SBATCH --time=0:30:00\n") != std::string::npos);
  CHECK(cases.find("exec '/opt/bin/spinesim' study case '" + dir.file("s.xml") + "' --out '" + dir.file("out") +
                   "' --index \"$SLURM_ARRAY_TASK_ID\"\n") != std::string::npos);
  const std::string gather = spine_test::readFile(scripts.gather);
  CHECK(gather.find("study gather '" + dir.file("s.xml") + "'") != std::string::npos);
  const std::string submit = spine_test::readFile(scripts.submit);
  CHECK(submit.find("--dependency=afterany:") != std::string::npos);
  CHECK(shellQuoted("it's") == "'it'\\''s'");
}
