#include "hector/hw/telemetry.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "common/alloc_counter.h"
#include "hector/common/error.h"

namespace hector::hw {
namespace {

constexpr double kWait = 2.0;  // s, generous: the datagram was already sent

// receives one telemetry datagram and parses it (JSON is a YAML flow mapping)
YAML::Node ReceiveJson(UdpSocket* socket, std::string* text) {
  std::array<std::uint8_t, TelemetrySender::kMaxDatagram> buffer{};
  std::size_t size = 0;
  EXPECT_EQ(socket->Receive(buffer, kWait, &size), ReceiveStatus::kData);
  text->assign(reinterpret_cast<const char*>(buffer.data()), size);
  return YAML::Load(*text);
}

TEST(TelemetryTest, RowArrivesAsOneJsonObjectWithTheLogNames) {
  UdpSocket receiver("127.0.0.1", 0);
  TelemetryConfig config;
  config.port = receiver.local_port();
  config.decimation = 1;
  const std::vector<std::string> columns = {"t_s", "com_x_m", "tau_left_knee_Nm", "fsm_state",
                                            "bad_value"};
  TelemetrySender sender(config, columns);
  const std::array<double, 5> row = {12.345, 0.1 + 0.2, -8.5, 3.0,
                                     std::numeric_limits<double>::quiet_NaN()};
  ASSERT_TRUE(sender.Send(row[0], row));
  std::string text;
  const YAML::Node json = ReceiveJson(&receiver, &text);
  EXPECT_EQ(text.rfind("{\"t_s\":", 0), 0u) << text;  // the time first
  ASSERT_TRUE(json.IsMap()) << text;
  EXPECT_EQ(json.size(), 5u) << text;  // t_s once, four columns
  EXPECT_EQ(json["t_s"].as<double>(), 12.345);
  EXPECT_EQ(json["com_x_m"].as<double>(), 0.1 + 0.2);  // 17 digits: the same double
  EXPECT_EQ(json["tau_left_knee_Nm"].as<double>(), -8.5);
  EXPECT_EQ(json["fsm_state"].as<double>(), 3.0);
  EXPECT_TRUE(json["bad_value"].IsNull()) << text;
  EXPECT_EQ(sender.sent(), 1u);
}

TEST(TelemetryTest, TimeIsAddedWhenTheLogHasNoTimeColumn) {
  UdpSocket receiver("127.0.0.1", 0);
  TelemetryConfig config;
  config.port = receiver.local_port();
  config.time_key = "time";
  TelemetrySender sender(config, {"a", "quote\"d"});
  const std::array<double, 2> row = {1.0, -std::numeric_limits<double>::infinity()};
  ASSERT_TRUE(sender.Send(0.5, row));
  std::string text;
  const YAML::Node json = ReceiveJson(&receiver, &text);
  EXPECT_EQ(json["time"].as<double>(), 0.5);
  EXPECT_EQ(json["a"].as<double>(), 1.0);
  EXPECT_TRUE(json["quote\"d"].IsNull()) << text;
}

TEST(TelemetryTest, DecimationSendsEveryNthRow) {
  UdpSocket receiver("127.0.0.1", 0);
  TelemetryConfig config;
  config.port = receiver.local_port();
  config.decimation = 4;
  TelemetrySender sender(config, {"t_s", "x"});
  int sent = 0;
  for (int k = 0; k < 10; ++k) {
    const std::array<double, 2> row = {0.001 * k, static_cast<double>(k)};
    sent += sender.Send(row[0], row);
  }
  EXPECT_EQ(sent, 3);  // rows 0, 4, 8
  for (const double expected : {0.0, 4.0, 8.0}) {
    std::string text;
    EXPECT_EQ(ReceiveJson(&receiver, &text)["x"].as<double>(), expected);
  }
}

TEST(TelemetryTest, SendDoesNotAllocate) {
  UdpSocket receiver("127.0.0.1", 0);
  TelemetryConfig config;
  config.port = receiver.local_port();
  config.decimation = 1;
  std::vector<std::string> columns;
  for (int i = 0; i < 200; ++i) columns.push_back("column_" + std::to_string(i));
  TelemetrySender sender(config, columns);
  std::vector<double> row(columns.size(), -1.2345678901234567e-300);
  test::AllocCounter counter;
  for (int k = 0; k < 20; ++k) sender.Send(0.001 * k, row);
  EXPECT_EQ(counter.count(), 0);
  std::string text;
  const YAML::Node json = ReceiveJson(&receiver, &text);
  EXPECT_EQ(json.size(), 201u);
  EXPECT_EQ(json["column_199"].as<double>(), -1.2345678901234567e-300);
}

TEST(TelemetryTest, TooManyColumnsForADatagramIsAConfigError) {
  TelemetryConfig config;
  std::vector<std::string> columns(3000, "");
  for (int i = 0; i < 3000; ++i) columns[i] = "a_rather_long_column_name_" + std::to_string(i);
  EXPECT_THROW(TelemetrySender(config, columns), ConfigError);
}

}  // namespace
}  // namespace hector::hw
