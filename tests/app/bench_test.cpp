// `lancer bench`: its CSV figures, the analytic reference, the trace-only replay, bad input.
#include "support/test_scenes.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace lancer {
namespace {

using test::run_lancer;

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

size_t column(const std::vector<std::string>& header, const std::string& name) {
  return size_t(std::find(header.begin(), header.end(), name) - header.begin());
}

const std::string scene = std::string(LANCER_SOURCE_DIR) + "/scenes/bench/lambert-plane.json";

TEST(Bench, ErrorFallsWithSamplesAgainstTheAnalyticReference) {
  const std::string dir = test::temp_dir("bench");
  const auto r = run_lancer("bench " + scene + " --width 32 --height 32 --spp 1,4,16 --light-sampling area,solid-angle --repeat 2 --csv " +
                            dir + "/b.csv --markdown " + dir + "/b.md --plot-dir " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = read_csv(dir + "/b.csv");
  ASSERT_EQ(rows.size(), 7u);  // header + 2 strategies x 3 spp
  const auto& h = rows[0];
  const size_t relmse = column(h, "relmse"), spp = column(h, "spp"), ref = column(h, "reference"), cam = column(h, "camera_rays");
  ASSERT_LT(relmse, h.size());
  for (size_t i = 1; i < rows.size(); i += 3) {
    EXPECT_EQ(rows[i][ref], "analytic");
    EXPECT_EQ(rows[i][spp], "1");
    EXPECT_EQ(rows[i][cam], "1024");  // 32 x 32 pixels x 1 spp
    EXPECT_GT(std::stod(rows[i][relmse]), std::stod(rows[i + 1][relmse]));
    EXPECT_GT(std::stod(rows[i + 1][relmse]), std::stod(rows[i + 2][relmse]));
  }
  EXPECT_TRUE(test::file_exists(dir + "/lambert-plane.svg"));
  std::ifstream md(dir + "/b.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("slope of log relMSE"), std::string::npos);
}

TEST(Bench, TraceOnlyReplaysEveryQueryTheRenderMade) {
  const std::string dir = test::temp_dir("bench-trace");
  const auto r = run_lancer("bench --trace-only " + std::string(LANCER_SOURCE_DIR) +
                            "/scenes/cornell.json --width 32 --height 32 --spp 2 --repeat 1 --csv " + dir + "/t.csv");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = read_csv(dir + "/t.csv");
  ASSERT_EQ(rows.size(), 2u);
  const size_t rays = column(rows[0], "rays"), camera = column(rows[0], "camera_rays"), ratio = column(rows[0], "ratio");
  EXPECT_EQ(rows[1][camera], "2048");
  EXPECT_GT(std::stoull(rows[1][rays]), 2048u);  // shadow and specular rays too
  EXPECT_GT(std::stod(rows[1][ratio]), 0.0);
}

TEST(Bench, BadArgumentsExitWith2AndNameTheProblem) {
  const auto missing = run_lancer("bench /nonexistent/scene.json --spp 1");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("/nonexistent/scene.json"), std::string::npos) << missing.output;
  const auto sampler = run_lancer("bench " + scene + " --sampler halton");
  EXPECT_EQ(sampler.exit_code, 2);
  EXPECT_NE(sampler.output.find("halton"), std::string::npos) << sampler.output;
  const auto accel = run_lancer("bench --trace-only " + scene + " --accel medium+fast");
  EXPECT_EQ(accel.exit_code, 2);
  EXPECT_NE(accel.output.find("fast"), std::string::npos) << accel.output;
  const auto analytic = run_lancer("bench " + std::string(LANCER_SOURCE_DIR) + "/scenes/cornell.json --reference analytic --spp 1");
  EXPECT_EQ(analytic.exit_code, 2);
  EXPECT_NE(analytic.output.find("no analytic image"), std::string::npos) << analytic.output;
}

}  // namespace
}  // namespace lancer
