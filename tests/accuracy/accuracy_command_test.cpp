// `hdstylized bench accuracy --quick --out DIR` as CI runs it: exit 0, a CSV + PNG per knob,
// accuracy.json and accuracy.md that parse, and numbers that behave (the exact GPU edge
// field matches the CPU brute force; more samples and levels lower the error).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace fs = std::filesystem;

namespace {

const std::string kBinary = std::string(HDS_BINARY_DIR) + "/bin/hdstylized";

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

double Cell(const nlohmann::json& knob, size_t row, const std::string& column) {
  const auto& columns = knob["columns"];
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == column) return knob["rows"][row][i].get<double>();
  ADD_FAILURE() << "no column " << column << " in " << knob["id"];
  return 0;
}

TEST(BenchAccuracy, QuickRunWritesParsableReport) {
  const fs::path out = fs::temp_directory_path() / ("hds_accuracy_" + std::to_string(getpid()));
  fs::remove_all(out);
  const std::string cmd =
      kBinary + " bench accuracy --quick --res 192x108 --out " + out.string() + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buf[512];
  while (fgets(buf, sizeof buf, pipe)) output += buf;
  ASSERT_EQ(pclose(pipe), 0) << output;

  const nlohmann::json j = nlohmann::json::parse(ReadFile(out / "accuracy.json"));
  EXPECT_EQ(j["resolution"], nlohmann::json({192, 108}));
  EXPECT_TRUE(j["quick"].get<bool>());
  EXPECT_FALSE(j["machine"]["renderer"].get<std::string>().empty());
  const std::string md = ReadFile(out / "accuracy.md");
  EXPECT_NE(md.find(j["machine"]["renderer"].get<std::string>()), std::string::npos);
  EXPECT_NE(md.find("192x108"), std::string::npos);
  EXPECT_NE(md.find("(default)"), std::string::npos);

  std::map<std::string, nlohmann::json> knobs;
  for (const auto& k : j["knobs"]) knobs[k["id"].get<std::string>()] = k;
  for (const char* id :
       {"subdivision", "supersample", "edge_field", "precision", "key_offsets_straight",
        "key_offsets_edge", "texture_filter", "brush_constraints"}) {
    ASSERT_TRUE(knobs.count(id)) << id;
    const auto& k = knobs[id];
    EXPECT_GE(k["rows"].size(), 2u) << id;
    EXPECT_EQ(k["rows"].size(), k["settings"].size()) << id;
    const std::string png = ReadFile(out / (std::string(id) + ".png"));
    EXPECT_EQ(png.substr(0, 4), "\x89PNG") << id;
    const std::string csv = ReadFile(out / (std::string(id) + ".csv"));
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), long(k["rows"].size()) + 1) << csv;
    EXPECT_NE(md.find("](" + std::string(id) + ".png)"), std::string::npos) << id;
    for (size_t r = 0; r < k["rows"].size(); ++r)
      EXPECT_GT(Cell(k, r, k["time_column"].get<std::string>()), 0.0) << id << " row " << r;
  }
  // Subdivision: the cage is farther from its limit than level 1, and so is its silhouette.
  const auto& sub = knobs["subdivision"];
  EXPECT_GT(Cell(sub, 0, "limit_max"), 2 * Cell(sub, 1, "limit_max"));
  EXPECT_GT(Cell(sub, 0, "silhouette_px"), Cell(sub, 1, "silhouette_px"));
  EXPECT_LT(Cell(sub, 0, "draw_mb"), Cell(sub, 1, "draw_mb"));
  EXPECT_GT(Cell(sub, 0, "terminator_px"), Cell(sub, 1, "terminator_px"));
  EXPECT_GT(Cell(sub, 1, "terminator_pixels"), 0.0);
  // Limit evaluation (the last row, N = 2): its samples are on the limit surface up to
  // floating point, and it draws closer to the reference than the cage.
  const size_t lim = sub["rows"].size() - 1;
  EXPECT_EQ(sub["settings"][lim], "limit 2");
  EXPECT_EQ(Cell(sub, lim, "limit_rate"), 2.0);
  EXPECT_LT(Cell(sub, lim, "limit_max_pct"), 1e-3);
  EXPECT_LT(Cell(sub, lim, "silhouette_px"), Cell(sub, 0, "silhouette_px"));
  EXPECT_LT(Cell(sub, lim, "terminator_px"), Cell(sub, 0, "terminator_px"));
  EXPECT_GT(Cell(sub, lim, "eval_ms"), 0.0);
  // Lit-sphere map filtering: bilinear (the default) is closer to the supersampled reference
  // than nearest.
  const auto& tex = knobs["texture_filter"];
  EXPECT_EQ(tex["settings"][tex["default"].get<int>()], "bilinear");
  EXPECT_EQ(tex["error_column"], "surface_mean_abs");
  EXPECT_GT(Cell(tex, 0, "surface_mean_abs"), Cell(tex, 1, "surface_mean_abs"));
  EXPECT_GT(Cell(tex, 1, "surface_mean_abs"), 0.0);
  // Brush constraints: every 4th crossing edge gives about a quarter of the constraints and
  // leaves vertices on the wrong side that every edge does not; stride 1 is the reference.
  const auto& brush = knobs["brush_constraints"];
  EXPECT_EQ(Cell(brush, 0, "stride"), 1.0);
  EXPECT_EQ(Cell(brush, 0, "differs_ref"), 0.0);
  EXPECT_LE(Cell(brush, 1, "constraints"), Cell(brush, 0, "constraints") / 4 + 3);
  EXPECT_GT(Cell(brush, 1, "wrong_side"), Cell(brush, 0, "wrong_side"));
  EXPECT_GT(Cell(brush, 1, "differs_ref"), 0.0);
  // Supersampling: 2×2 is closer to the reference near boundaries than 1×1.
  const auto& ss = knobs["supersample"];
  EXPECT_GT(Cell(ss, 0, "boundary_mean_abs"), Cell(ss, 1, "boundary_mean_abs"));
  EXPECT_GT(Cell(ss, 0, "boundary_pixels"), 0.0);
  // Edge field: the exact GPU transform equals the CPU brute force of its own seeds.
  const auto& edge = knobs["edge_field"];
  EXPECT_EQ(edge["settings"][0], "exact");
  EXPECT_LT(Cell(edge, 0, "E_max_abs"), 1e-5);
  EXPECT_GT(Cell(edge, 0, "band_pixels"), 0.0);
  for (size_t r = 1; r < edge["rows"].size(); ++r)
    EXPECT_LE(Cell(edge, r, "E_max_vs_own_limit"), 1.0) << r;
  // Precision: the Float32 row is the reference; half differs but by little.
  const auto& prec = knobs["precision"];
  EXPECT_EQ(Cell(prec, 0, "max_abs"), 0.0);
  EXPECT_LT(Cell(prec, 1, "max_abs"), 0.05);
  // Key offsets (Tables 7.1, 7.2): 40 keys beat 5, the keys themselves are exact, the
  // delegate draws the blend that was measured, and the thesis' figures ride along.
  for (const char* id : {"key_offsets_straight", "key_offsets_edge"}) {
    const auto& k = knobs[id];
    EXPECT_EQ(Cell(k, 0, "keys"), 5.0) << id;
    EXPECT_EQ(Cell(k, 1, "keys"), 40.0) << id;
    EXPECT_GT(Cell(k, 0, "max_error"), 2 * Cell(k, 1, "max_error")) << id;
    EXPECT_GT(Cell(k, 1, "max_error"), 0.0) << id;
    EXPECT_EQ(Cell(k, 0, "in_between"), 43.0) << id;
    EXPECT_EQ(Cell(k, 1, "in_between"), 8.0) << id;
    for (size_t r = 0; r < 2; ++r) {
      EXPECT_LT(Cell(k, r, "max_at_keys"), 1e-5) << id << " row " << r;
      EXPECT_LT(Cell(k, r, "delegate_blend_diff"), 1e-5) << id << " row " << r;
      EXPECT_GT(Cell(k, r, "sequence_ms"), 0.0) << id << " row " << r;
      EXPECT_GT(Cell(k, r, "procedural_sequence_ms"), 0.0) << id << " row " << r;
    }
  }
  EXPECT_EQ(Cell(knobs["key_offsets_straight"], 0, "thesis_max_error"), 0.386);
  EXPECT_EQ(Cell(knobs["key_offsets_edge"], 1, "thesis_max_error"), 0.0104);
  fs::remove_all(out);
}

// The report's picks (tools/plot_accuracy.py) on a knob with known rows: within budget, of the
// settings about as fast as the fastest (within 10%, run-to-run noise), the most accurate.
TEST(BenchAccuracy, RecommendationsPreferAccuracyAmongEquallyFastSettings) {
  const fs::path out =
      fs::temp_directory_path() / ("hds_accuracy_picks_" + std::to_string(getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  // Budgets of "precision": 0.02 / 1/255 / 0.5/255. "fast" is out of budget but for preview;
  // "half" is 5% faster than "float" (a tie), with a larger error.
  const nlohmann::json knob = {{"id", "precision"},
                               {"title", "Render target precision"},
                               {"stage", "test"},
                               {"reference", "a crafted table"},
                               {"notes", nlohmann::json::array()},
                               {"columns", {"max_abs", "ms_frame"}},
                               {"rows", {{0.0, 15.0}, {0.001, 14.3}, {0.01, 10.0}}},
                               {"settings", {"float", "half", "fast"}},
                               {"default", 0},
                               {"time_column", "ms_frame"},
                               {"error_column", "max_abs"}};
  const nlohmann::json report = {{"quick", true},
                                 {"repeats", 1},
                                 {"machine", {{"cpu", "test"}, {"renderer", "test"}}},
                                 {"resolution", {8, 8}},
                                 {"knobs", {knob}}};
  std::ofstream(out / "accuracy.json") << report.dump();
  // The system python, with python3-matplotlib, as `hdstylized bench accuracy` runs it.
  const std::string cmd = "/usr/bin/python3 " HDS_SOURCE_DIR "/tools/plot_accuracy.py '" +
                          (out / "accuracy.json").string() + "' --out '" + out.string() +
                          "' --md '" + (out / "accuracy.md").string() + "' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string md = ReadFile(out / "accuracy.md");
  // Preview: only "fast" is within 10% of the fastest. Lookdev and final: "half" is the
  // fastest within budget, "float" ties with it and is exact.
  EXPECT_NE(md.find("| fast | float | float |"), std::string::npos) << md;
  fs::remove_all(out);
}

TEST(BenchAccuracy, BadFlagsFailWithUsage) {
  FILE* pipe = popen((kBinary + " bench accuracy --res 12 2>&1").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buf[512];
  while (fgets(buf, sizeof buf, pipe)) output += buf;
  EXPECT_NE(pclose(pipe), 0);
  EXPECT_NE(output.find("--res expects WxH"), std::string::npos) << output;
}

}  // namespace
