// Quiet stance (the legs-that-stand issue): the full model (discs, ligaments, 124 trunk and 70 leg
// muscles under λ-control) settles and then stands for 5 s of simulated time
// (data/scenarios/stance.xml; ~20 s of CPU). Checked from timeseries.csv after t_SET:
// - the whole-body centre of mass stays over the support (between heel and toe contacts);
// - both heels stay on the ground;
// - no joint drifts away: hip, knee, ankle within their upright range, and no trend over the
//   last seconds.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "test/support/json_value.h"

namespace {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  size_t col(const std::string& name) const {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    throw std::runtime_error("no column " + name);
  }
};

Table readCsv(const std::string& path) {
  Table t;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) t.header.push_back(c);
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) r.push_back(std::strtod(c.c_str(), nullptr));
    if (r.size() == t.header.size()) t.rows.push_back(r);
  }
  return t;
}

}  // namespace

TEST_CASE("stance: the full model settles and stands for 5 s", "[validation][stance]") {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "spinesim_stance_validation";
  std::filesystem::remove_all(out);
  const std::string cmd = std::string("'") + SPINESIM_EXE + "' run '" + SPINE_DATA_DIR + "/scenarios/stance.xml' --out '" +
                          out.string() + "' --quiet > '" + out.string() + ".log' 2>&1";
  INFO(cmd);
  REQUIRE(std::system(cmd.c_str()) == 0);

  std::ifstream js(out / "summary.json");
  std::stringstream ss;
  ss << js.rdbuf();
  const spine_test::JsonValue summary = spine_test::JsonValue::parse(ss.str());
  CHECK(summary["end_reason"].string() == "time_limit");
  CHECK(summary["t_end_s"].number() == Approx(5.0));
  REQUIRE_FALSE(summary["t_set_s"].isNull());
  const double tSet = summary["t_set_s"].number();
  CHECK(tSet > 0);
  CHECK(tSet < 1.0);

  const Table t = readCsv((out / "timeseries.csv").string());
  REQUIRE(t.rows.size() > 4000);   // 1 ms output interval over 5 s
  const size_t iT = t.col("time_s"), iCom = t.col("com_x_m");
  const size_t iHeelR = t.col("contact_heel_r_Fz_N"), iHeelL = t.col("contact_heel_l_Fz_N");
  const size_t iHipR = t.col("q_hip_r_rad"), iKneeR = t.col("q_knee_r_rad"), iAnkR = t.col("q_ankle_r_rad");
  const size_t iFootX = t.col("pos_foot_r_x_m");   // the ankle centre

  // Support (stance.xml: heel-ball-toe layout): heel 0.085 m behind the ankle centre
  // (docs/anthropometry.md), the toe one foot length further, 0.152 H = 0.2706 m (Winter 2009), i.e.
  // 0.186 m in front; we require the COM at least 2 cm inside that base: 6.5 cm behind to 16.5 cm
  // in front.
  // Heels on the ground: each carries at least 3 % of the weight (20 N of 667 N).
  // Joints: within 10 deg of upright (the knee rests on its 5 deg hyperextension stop).
  const double deg = M_PI / 180;
  double comMin = 1e9, comMax = -1e9, heelMin = 1e9, jointMax = 0;
  for (const auto& r : t.rows) {
    if (r[iT] < tSet) continue;
    const double comRel = r[iCom] - r[iFootX];
    comMin = std::min(comMin, comRel);
    comMax = std::max(comMax, comRel);
    heelMin = std::min({heelMin, r[iHeelR], r[iHeelL]});
    jointMax = std::max({jointMax, std::abs(r[iHipR]), std::abs(r[iKneeR]), std::abs(r[iAnkR])});
  }
  INFO("COM relative to the ankle: " << comMin << " .. " << comMax << " m; smallest heel force " << heelMin
                                      << " N; largest hip/knee/ankle angle " << jointMax / deg << " deg");
  CHECK(jointMax < 10 * deg);
  CHECK(comMin > -0.065);
  CHECK(comMax < -0.085 + 0.152 * 1.78 - 0.02);
  CHECK(heelMin > 20);

  // No drift: the mean joint angles of the fourth and fifth second differ by less than 1 deg.
  auto meanOver = [&](size_t col, double t0, double t1) {
    double sum = 0;
    int n = 0;
    for (const auto& r : t.rows)
      if (r[iT] >= t0 && r[iT] < t1) sum += r[col], ++n;
    return sum / n;
  };
  for (size_t col : {iHipR, iKneeR, iAnkR, iCom})
    CHECK(std::abs(meanOver(col, 3, 4) - meanOver(col, 4, 5)) < (col == iCom ? 0.01 : 1 * deg));
}
