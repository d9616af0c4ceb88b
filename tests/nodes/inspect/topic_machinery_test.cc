// What rdh_topic's verbs share (nodes/inspect/): how a topic named on the command line resolves
// among the discovered ones, the reader's QoS for a topic's writers, echo's --field and --csv
// shaping, and the windows hz, bw and delay print.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "nodes/inspect/select.h"
#include "nodes/inspect/subscribe.h"
#include "nodes/inspect/text.h"
#include "nodes/inspect/window.h"

namespace rdh::nodes::inspect {
namespace {

Endpoint At(const std::string& topic, bool writer, bool reliable = true,
            bool transient_local = false) {
  Endpoint e;
  e.topic = topic;
  e.writer = writer;
  e.qos.reliable = reliable;
  e.qos.transient_local = transient_local;
  return e;
}

TEST(TopicArg, MapsAsRos2DoesAndSaysWhatItLookedFor) {
  EXPECT_EQ(TopicArg("/world/state").dds, "rt/world/state");
  EXPECT_EQ(TopicArg("world/state").dds, "rt/world/state");
  EXPECT_EQ(TopicArg("rt/world/state").dds, "rt/world/state");
  EXPECT_EQ(TopicArg("/world/state").Sought(), "'rt/world/state'");
  EXPECT_EQ(TopicArg("KS").Sought(), "'KS' or 'rt/KS'");
}

TEST(Select, PrefersATopicOfExactlyTheNameGiven) {
  const std::vector<Endpoint> all = {At("KS", true), At("rt/KS", true), At("rt/KS", false),
                                     At("rt/world/state", true)};
  const TopicEndpoints plain = Select(TopicArg("KS"), all, false);
  EXPECT_EQ(plain.topic, "KS");
  ASSERT_EQ(plain.endpoints.size(), 1u);
  const TopicEndpoints mapped = Select(TopicArg("/KS"), all, false);
  EXPECT_EQ(mapped.topic, "rt/KS");
  EXPECT_EQ(mapped.endpoints.size(), 2u);
  EXPECT_EQ(Select(TopicArg("/KS"), all, /*writers_only=*/true).endpoints.size(), 1u);
  EXPECT_TRUE(Select(TopicArg("/nowhere"), all, false).endpoints.empty());
}

TEST(ReaderProfile, MatchesWhatTheWritersOffer) {
  const std::vector<Endpoint> latched = {At("t", true, true, true), At("t", true, true, true)};
  const std::vector<Endpoint> mixed = {At("t", true, true, true), At("t", true, true, false)};
  const std::vector<Endpoint> sensor = {At("t", true, false, false)};
  EXPECT_EQ(ReaderProfile(latched, ""), dds::Profile::kRos2Latched);
  EXPECT_EQ(ReaderProfile(mixed, ""), dds::Profile::kSensorData);
  EXPECT_EQ(ReaderProfile(sensor, ""), dds::Profile::kSensorData);
  EXPECT_EQ(ReaderProfile(mixed, "reliable"), dds::Profile::kRos2Default);
  EXPECT_EQ(ReaderProfile(latched, "best_effort"), dds::Profile::kSensorData);
}

TEST(EchoText, FieldKeepsItsItems) {
  const std::string text = "step: 3\nothers:\n- kind: 0\n- kind: 1\nforce: [1, 2]\n";
  EXPECT_EQ(FieldOf(text, "others"), "others:\n- kind: 0\n- kind: 1\n");
  EXPECT_EQ(FieldOf(text, "step"), "step: 3\n");
  EXPECT_EQ(FieldOf(text, "nothing"), "");
}

TEST(EchoText, CsvListsEveryValueInOrder) {
  EXPECT_EQ(CsvLine("a: 1\nb: [2, 3]\nc:\n  d: x\n  e: ~\n"), "1,2,3,x,\n");
}

TEST(ArrivalWindow, RateBandwidthAndDelay) {
  ArrivalWindow w(100);
  EXPECT_EQ(w.Text(Measure::kRate), "");  // fewer than two samples
  for (int i = 0; i <= 10; ++i) w.Add({i * 0.1, 1000, 0.002 * (i % 2)});
  EXPECT_EQ(w.Text(Measure::kRate).rfind("average rate: 10.000\n", 0), 0u)
      << w.Text(Measure::kRate);
  EXPECT_EQ(w.Text(Measure::kBandwidth).rfind("11.00 KB/s from 11 messages\n", 0), 0u)
      << w.Text(Measure::kBandwidth);
  EXPECT_EQ(
      w.Text(Measure::kDelay).rfind("average delay: 0.000909\n\tmin: 0.000000s max: 0.002000s", 0),
      0u)
      << w.Text(Measure::kDelay);
}

TEST(ArrivalWindow, KeepsTheNewestInTimeOrder) {
  ArrivalWindow w(3);
  for (const double stamp : {0.0, 1.0, 1.5, 1.25}) w.Add({stamp, 10, 0});
  EXPECT_EQ(w.size(), 3u);  // 0.0 dropped
  // In time order 1.0, 1.25, 1.5: periods 0.25 each (as added, they would be 0.5 and -0.25).
  EXPECT_NE(w.Text(Measure::kRate).find("min: 0.250000s max: 0.250000s"), std::string::npos)
      << w.Text(Measure::kRate);
}

}  // namespace
}  // namespace rdh::nodes::inspect
