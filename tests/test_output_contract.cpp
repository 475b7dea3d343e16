// The reproduction program's CSV files follow the output contract: names, columns (found by name),
// full precision, one row per 1 ms from t = 0, nothing half-written left behind.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    out.push_back(cell);
  }
  return out;
}

class OutputContract : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("ictl_contract_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    const std::string cmd = std::string(ICTL_REPRODUCE_EXE) + " --duration 0.05 --out " +
                            dir_.string() + " all > " + (dir_.string() + ".log") + " 2>&1";
    status_ = std::system(cmd.c_str());
  }
  static void TearDownTestSuite() {
    fs::remove_all(dir_);
    fs::remove(dir_.string() + ".log");
  }
  static fs::path dir_;
  static int status_;
};
fs::path OutputContract::dir_;
int OutputContract::status_ = -1;

TEST_F(OutputContract, EveryImpedanceScenarioWritesItsCsv) {
  ASSERT_EQ(status_, 0);
  for (const char* name :
       {"impedance_t1_lissajous", "impedance_t2_ring", "impedance_t2_ring_phased"}) {
    EXPECT_TRUE(fs::exists(dir_ / (std::string(name) + ".csv"))) << name;
  }
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_NE(entry.path().extension(), ".part") << entry.path();
  }
}

TEST_F(OutputContract, EveryStiffnessScenarioWritesItsCsvWithV) {
  ASSERT_EQ(status_, 0);
  for (const char* name :
       {"stiffness_t1_rotradi", "stiffness_t1_scara", "stiffness_t2_rotradi", "stiffness_t2_scara",
        "stiffness_t3a_rotradi", "stiffness_t3b_rotradi"}) {
    std::ifstream in(dir_ / (std::string(name) + ".csv"));
    std::string line;
    ASSERT_TRUE(std::getline(in, line)) << name;
    const auto header = split(line);
    for (const char* col : {"t", "q1", "q3", "dq3", "u3", "tau3", "x3", "xd3", "fe3", "V"}) {
      EXPECT_NE(std::find(header.begin(), header.end(), col), header.end())
          << name << ": missing " << col;
    }
    int rows = 0;
    while (std::getline(in, line)) {
      ++rows;
    }
    EXPECT_EQ(rows, 51) << name;
  }
}

TEST_F(OutputContract, ColumnsRowsAndPrecision) {
  ASSERT_EQ(status_, 0);
  std::ifstream in(dir_ / "impedance_t2_ring.csv");
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const auto header = split(line);
  const std::vector<std::string> required = {
      "t",   "q1",  "q2",  "dq1", "dq2", "u1",   "u2",   "tau1", "tau2", "x1",   "x2",   "xd1",
      "xd2", "fe1", "fe2", "xi1", "xi2", "thd1", "thd2", "thd3", "thd4", "thd5", "thk1", "thk2"};
  for (const auto& col : required) {
    EXPECT_NE(std::find(header.begin(), header.end(), col), header.end())
        << "missing column " << col;
  }
  // Names are unique, so a reader can find each by name.
  for (std::size_t i = 0; i < header.size(); ++i) {
    for (std::size_t j = i + 1; j < header.size(); ++j) {
      EXPECT_NE(header[i], header[j]);
    }
  }

  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    rows.push_back(split(line));
  }
  ASSERT_EQ(rows.size(), 51u);  // 0 .. 50 ms
  for (std::size_t k = 0; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), header.size());
    EXPECT_NEAR(std::stod(rows[k][0]), 1e-3 * static_cast<double>(k), 1e-15);
    for (const auto& cell : rows[k]) {
      EXPECT_EQ(cell.find(' '), std::string::npos);
      EXPECT_TRUE(std::isfinite(std::stod(cell))) << cell;
    }
  }
  // Full precision: a value prints back to the same double (17 significant digits).
  const double q1 = std::stod(rows[10][1]);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", q1);
  EXPECT_EQ(std::string(buf), rows[10][1]);
}

TEST_F(OutputContract, TauIsTheClippedCommandWhenLimitsApply) {
  const fs::path d = dir_ / "clip";
  const std::string cmd = std::string(ICTL_REPRODUCE_EXE) + " --duration 0.02 --clip --out " +
                          d.string() + " impedance_t1_lissajous > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(d / "impedance_t1_lissajous.csv");
  std::string line;
  std::getline(in, line);
  const auto h = split(line);
  const auto col = [&](const char* n) { return std::find(h.begin(), h.end(), n) - h.begin(); };
  bool clipped = false;
  while (std::getline(in, line)) {
    const auto r = split(line);
    const double u1 = std::stod(r[col("u1")]), tau1 = std::stod(r[col("tau1")]);
    const double u2 = std::stod(r[col("u2")]), tau2 = std::stod(r[col("tau2")]);
    EXPECT_NEAR(tau1, std::clamp(u1, -150.0, 150.0), 1e-12);
    EXPECT_NEAR(tau2, std::clamp(u2, -15.0, 15.0), 1e-12);
    clipped = clipped || std::abs(u1) > 150.0 || std::abs(u2) > 15.0;
  }
  EXPECT_TRUE(clipped);  // the first milliseconds of Test 1 ask for more than the motors give
}

TEST_F(OutputContract, BadArgumentsFailWithAMessage) {
  const std::string base = std::string(ICTL_REPRODUCE_EXE);
  EXPECT_NE(std::system((base + " --step -1 impedance_t1_lissajous > /dev/null 2>&1").c_str()), 0);
  EXPECT_NE(std::system((base + " no_such_scenario > /dev/null 2>&1").c_str()), 0);
  EXPECT_NE(std::system((base + " --step 3e-4 --out " + (dir_ / "bad").string() +
                         " impedance_t1_lissajous > /dev/null 2>&1")
                            .c_str()),
            0);
  EXPECT_FALSE(
      fs::exists(dir_ / "bad" / "impedance_t1_lissajous.csv"));  // no complete-looking file
}

// --help lists every option the program parses (found in its source) and every scenario.
TEST_F(OutputContract, UsageListsEveryOption) {
  const fs::path help = dir_.string() + ".help";
  ASSERT_EQ(std::system((std::string(ICTL_REPRODUCE_EXE) + " --help > " + help.string()).c_str()),
            0);
  std::ifstream h(help);
  const std::string text((std::istreambuf_iterator<char>(h)), std::istreambuf_iterator<char>());
  fs::remove(help);
  std::ifstream src(ICTL_REPRODUCE_SOURCE);
  const std::string code((std::istreambuf_iterator<char>(src)), std::istreambuf_iterator<char>());
  int options = 0;
  for (std::size_t at = code.find("a == \"--"); at != std::string::npos;
       at = code.find("a == \"--", at + 1)) {
    const std::size_t begin = at + 6;
    const std::string flag = code.substr(begin, code.find('"', begin) - begin);
    EXPECT_NE(text.find(flag), std::string::npos) << flag << " is parsed but not in --help";
    ++options;
  }
  EXPECT_GE(options, 12);
  for (const char* name : {"impedance_t2_ring_phased", "stiffness_t3b_rotradi"}) {
    EXPECT_NE(text.find(name), std::string::npos) << name;
  }
}

}  // namespace
