// `hector run --telemetry` (app/telemetry_sink.h): a short run streams every log row as one
// JSON datagram to a receiver on loopback, with the log's column names and the same values
// the run writes to log.csv.
#include "hector/app/telemetry_sink.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "hector/hw/udp_link.h"
#include "hector/scenario/log_reader.h"
#include "hector/scenario/runner.h"

namespace hector::app {
namespace {

namespace fs = std::filesystem;

TEST(TelemetrySinkTest, ARunStreamsItsLogRowsAsJson) {
  hw::UdpSocket receiver("127.0.0.1", 0);
  hw::TelemetryConfig config;
  config.enabled = true;
  config.port = receiver.local_port();
  config.decimation = 2;  // every other log row
  TelemetrySink sink(config);

  const char* tmp = std::getenv("TEST_TMPDIR");
  const fs::path dir = fs::path(tmp != nullptr ? tmp : fs::temp_directory_path().string()) /
                       ("telemetry_sink_" + std::to_string(receiver.local_port()));
  fs::remove_all(dir);
  scenario::LoadOptions load;
  load.overrides = {"duration_s=0.2"};
  const scenario::RunConfig run = scenario::LoadRunConfig(
      std::string(HECTOR_SOURCE_DIR) + "/scenarios/fixtures/stand_pd.yaml", load);
  scenario::RunOptions options;
  options.out_dir = dir.string();
  options.plots = false;
  options.row_sink = &sink;
  const scenario::RunResult result = scenario::RunScenario(run, options);
  ASSERT_FALSE(result.error) << result.error_message;

  std::string error;
  const scenario::CsvTable log = scenario::ReadCsvTable(result.log_path, &error);
  ASSERT_TRUE(error.empty()) << error;
  ASSERT_GT(log.num_rows(), 10);
  const int t_col = log.Find("t_s");
  const int z_col = log.Find("com_z_m");
  ASSERT_GE(t_col, 0);
  ASSERT_GE(z_col, 0);

  // the datagrams wait in the socket's buffer: one per other log row, in order
  std::array<std::uint8_t, hw::TelemetrySender::kMaxDatagram> buffer{};
  int received = 0;
  std::size_t size = 0;
  while (receiver.Receive(buffer, 0.5, &size) == hw::ReceiveStatus::kData) {
    const YAML::Node json =
        YAML::Load(std::string(reinterpret_cast<const char*>(buffer.data()), size));
    const int row = 2 * received;
    ASSERT_LT(row, log.num_rows());
    EXPECT_NEAR(json["t_s"].as<double>(), log.values[t_col][row], 1e-9);
    EXPECT_NEAR(json["com_z_m"].as<double>(), log.values[z_col][row], 1e-9);
    EXPECT_TRUE(json["tau_left_knee_Nm"].IsDefined());
    EXPECT_TRUE(json["left_grf_z_N"].IsDefined());
    ++received;
  }
  EXPECT_EQ(received, (log.num_rows() + 1) / 2);
  EXPECT_EQ(static_cast<int>(sink.sent()), received);
}

}  // namespace
}  // namespace hector::app
