// DDS Security in one process: Cyclone's access control keeps one set of local permissions per
// process and domain, so participants that share a process share an enclave (composed agents
// take /rdh/agents_<first>-<last>), and a participant with another one is refused before it is
// created instead of acting under the first one's permissions.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "nodes/dds/dds.h"
#include "nodes/dds/msgs.h"

namespace rdh::nodes::dds {
namespace {

namespace fs = std::filesystem;

class SecureProcess : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("rdh_security_test_" + std::to_string(getpid()));
    const std::string keystore = (dir_ / "keystore").string();
    fs::create_directories(dir_);
    const std::string make = "bash " RDH_SOURCE_DIR "/launch_scripts/keystore.sh " + keystore +
                             " --agents 3 --agents-per-process 2 > " +
                             (dir_ / "keystore.log").string();
    ASSERT_EQ(std::system(make.c_str()), 0) << make;
    setenv("CYCLONEDDS_URI", "file://" RDH_SOURCE_DIR "/config/cyclonedds.xml", 0);
    setenv("ROS_SECURITY_ENABLE", "true", 1);
    setenv("ROS_SECURITY_STRATEGY", "Enforce", 1);
    setenv("ROS_SECURITY_KEYSTORE", keystore.c_str(), 1);
    unsetenv("ROS_SECURITY_ENCLAVE_OVERRIDE");
  }
  static void TearDownTestSuite() {
    unsetenv("ROS_SECURITY_ENABLE");
    fs::remove_all(dir_);
  }
  static dds_entity_t ObservationTopic(Participant& p, int agent) {
    return p.Topic(MsgType<msg::Observation>::descriptor(),
                   "rt/agent_" + std::to_string(agent) + "/observation");
  }
  static inline fs::path dir_;
};

TEST_F(SecureProcess, ComposedAgentsShareTheirProcessEnclave) {
  Participant a("agent_0", 0, "/rdh/agents_0-1"), b("agent_1", 0, "/rdh/agents_0-1");
  EXPECT_GT(ObservationTopic(a, 0), 0);
  EXPECT_GT(ObservationTopic(b, 1), 0);
}

TEST_F(SecureProcess, TheSharedEnclaveGrantsOnlyItsAgentsTopics) {
  Participant a("agent_0", 0, "/rdh/agents_0-1");
  EXPECT_THROW(ObservationTopic(a, 2), DdsError);  // agent_2 runs in another process
}

TEST_F(SecureProcess, AnotherEnclaveInTheSameProcessIsRefused) {
  {
    Participant a("agent_0", 0, "/rdh/agent_0");
    try {
      Participant b("agent_1", 0, "/rdh/agent_1");
      FAIL() << "a second enclave on the same domain was accepted";
    } catch (const DdsError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("would authenticate as /rdh/agent_1"), std::string::npos) << what;
      EXPECT_NE(what.find("authenticated as /rdh/agent_0"), std::string::npos) << what;
      EXPECT_NE(what.find("keystore.sh --agents-per-process"), std::string::npos) << what;
    }
    EXPECT_GT(ObservationTopic(a, 0), 0);  // the first participant is unharmed
  }
  // Once the process's participants on the domain are gone, another enclave may take it.
  Participant b("agent_1", 0, "/rdh/agent_1");
  EXPECT_GT(ObservationTopic(b, 1), 0);
}

}  // namespace
}  // namespace rdh::nodes::dds
