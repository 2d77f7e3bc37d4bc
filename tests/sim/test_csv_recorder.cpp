// CsvRecorder (include/hosm/sim/csv_recorder.hpp): the header, one row per sample, values that
// read back bit for bit, vector columns named per channel, telemetry columns, nothing
// allocated per sample (glibc's malloc statistics), and errors: a path that cannot be opened,
// a write that fails.

#include "hosm/paper/laws.hpp"
#include "hosm/plants/sliding_variable_plant.hpp"
#include "hosm/sim/csv_recorder.hpp"
#include "hosm/sim/sampled_data_loop.hpp"

#include <Eigen/Core>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_exception.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "hosm_test_csv_recorder";
  fs::create_directories(dir);
  return dir / name;
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
  return out;
}

}  // namespace

TEST_CASE("CsvRecorder: header, one row per sample, values read back bit for bit",
          "[sim][csv_recorder]") {
  const fs::path path = scratch("scalar.csv");
  hosm::SampledDataLoop loop(hosm::SlidingVariablePlant<double>(1.0), hosm::paper::eq14<double>(1e-3),
                             hosm::IdealActuator<double>{}, 10);
  using Observer = hosm::SuperTwistingObserver<double>;
  hosm::CsvRecorder recorder(
      path, hosm::record::time(), hosm::record::sigma(), hosm::record::u(),
      hosm::record::u_act(),
      hosm::column("f_hat", [](const auto& s) { return s.controller.law().template get<Observer>().telemetry().estimate; }),
      hosm::column("k", [](const auto& s) { return s.index; }));
  std::vector<double> sigma, u, f_hat;
  loop.run(0.05, [&](const auto& s) {
    recorder(s);
    sigma.push_back(s.sigma);
    u.push_back(s.u);
    f_hat.push_back(s.controller.law().template get<Observer>().telemetry().estimate);
  });
  REQUIRE(recorder.rows() == 50);
  REQUIRE(recorder.ok());
  REQUIRE(recorder.close());
  REQUIRE_FALSE(recorder.close());  // already closed

  const auto lines = lines_of(path);
  REQUIRE(lines.size() == 51);
  CHECK(lines[0] == "t,sigma,u,u_act,f_hat,k");
  for (std::size_t k = 0; k < 50; ++k) {
    const auto f = fields(lines[k + 1]);
    REQUIRE(f.size() == 6);
    CHECK(std::strtod(f[0].c_str(), nullptr) == static_cast<double>(k) * 1e-3);
    CHECK(std::strtod(f[1].c_str(), nullptr) == sigma[k]);
    CHECK(std::strtod(f[2].c_str(), nullptr) == u[k]);
    CHECK(std::strtod(f[3].c_str(), nullptr) == u[k]);  // the ideal actuator
    CHECK(std::strtod(f[4].c_str(), nullptr) == f_hat[k]);
    CHECK(f[5] == std::to_string(k));
  }
  CHECK(sigma.front() == 1.0);
  CHECK(std::fabs(f_hat.back()) > 0.0);  // the telemetry column is live, not a constant
}

TEST_CASE("CsvRecorder: vector signals get one column per channel, float values round-trip",
          "[sim][csv_recorder]") {
  using V = Eigen::Vector2f;
  const fs::path path = scratch("vector.csv");
  hosm::SampledDataLoop loop(hosm::SlidingVariablePlant<V>(V(1.0f, -0.5f)),
                             hosm::paper::eq19<V>(1e-3f), hosm::IdealActuator<V>{}, 10);
  hosm::CsvRecorder recorder(path, hosm::record::sigma(), hosm::record::plant_state());
  std::vector<V> sigma;
  loop.run(0.02f, [&](const auto& s) {
    recorder(s);
    sigma.push_back(s.sigma);
  });
  REQUIRE(recorder.close());
  REQUIRE(sigma.size() >= 20);
  const auto lines = lines_of(path);
  REQUIRE(lines.size() == sigma.size() + 1);
  CHECK(lines[0] == "sigma[0],sigma[1],x[0],x[1]");
  for (std::size_t k = 0; k < sigma.size(); ++k) {
    const auto f = fields(lines[k + 1]);
    REQUIRE(f.size() == 4);
    CHECK(std::strtof(f[0].c_str(), nullptr) == sigma[k][0]);
    CHECK(std::strtof(f[1].c_str(), nullptr) == sigma[k][1]);
  }
  CHECK(lines[1].substr(0, 6) == "1,-0.5");
}

TEST_CASE("CsvRecorder: non-finite values are written as nan and inf", "[sim][csv_recorder]") {
  const fs::path path = scratch("nonfinite.csv");
  struct FakeSample {
    double value;
  };
  hosm::CsvRecorder recorder(path, hosm::column("v", [](const FakeSample& s) { return s.value; }));
  recorder(FakeSample{std::numeric_limits<double>::quiet_NaN()});
  recorder(FakeSample{std::numeric_limits<double>::infinity()});
  recorder(FakeSample{-std::numeric_limits<double>::infinity()});
  REQUIRE(recorder.close());
  const auto lines = lines_of(path);
  REQUIRE(lines.size() == 4);
  CHECK(lines[1] == "nan");
  CHECK(lines[2] == "inf");
  CHECK(lines[3] == "-inf");
  CHECK(std::isnan(std::strtod(lines[1].c_str(), nullptr)));
}

#if defined(__GLIBC__)
TEST_CASE("CsvRecorder: a loop step with the recorder allocates nothing", "[sim][csv_recorder]") {
  const fs::path path = scratch("alloc.csv");
  hosm::SampledDataLoop loop(hosm::SlidingVariablePlant<double>(1.0), hosm::paper::eq14<double>(1e-3),
                             hosm::IdealActuator<double>{}, 10);
  hosm::CsvRecorder recorder(path, hosm::record::time(), hosm::record::sigma(), hosm::record::u(),
                             hosm::record::plant_state());
  const struct mallinfo2 before = mallinfo2();
  for (int k = 0; k < 5000; ++k) loop.step(recorder);  // 5000 rows, through several buffer flushes
  const struct mallinfo2 after = mallinfo2();
  CHECK(after.uordblks == before.uordblks);  // bytes in use by malloc, operator new included
  CHECK(after.hblkhd == before.hblkhd);      // bytes in mmap'ed blocks
  REQUIRE(recorder.rows() == 5000);
  REQUIRE(recorder.close());
  CHECK(lines_of(path).size() == 5001);
}
#endif

TEST_CASE("CsvRecorder: a path that cannot be opened throws, naming it", "[sim][csv_recorder]") {
  const fs::path path = scratch("no_such_dir") / "sub" / "x.csv";
  REQUIRE_THROWS_MATCHES(hosm::CsvRecorder(path, hosm::record::time()), std::system_error,
                         Catch::Matchers::MessageMatches(
                             Catch::Matchers::ContainsSubstring("CsvRecorder: cannot open '") &&
                             Catch::Matchers::ContainsSubstring("x.csv")));
}

#if defined(__linux__)
TEST_CASE("CsvRecorder: a write that fails is reported by close, not thrown", "[sim][csv_recorder]") {
  // /dev/full accepts the open and fails every write with ENOSPC.
  REQUIRE(fs::exists("/dev/full"));
  struct FakeSample {
    double value;
  };
  hosm::CsvRecorder recorder("/dev/full", hosm::column("v", [](const FakeSample& s) { return s.value; }));
  for (int k = 0; k < 20000; ++k) recorder(FakeSample{1.0 / 3.0});  // more than the 64 KiB buffer
  CHECK_FALSE(recorder.ok());
  CHECK_FALSE(recorder.close());
}
#endif
