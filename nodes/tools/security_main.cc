// rdh_security: checks the DDS Security enclaves a run will use, before any process starts.
//   rdh_security check ENCLAVE...   e.g. /rdh/sim /rdh/learner /rdh/agent_0; the keystore is
//                                   $ROS_SECURITY_KEYSTORE (`--secure KEYSTORE` sets it)
// Prints one line per good enclave; the first bad file ends it with exit status 2 and a message
// naming the file (nodes/dds/security.h lists what is checked).
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "nodes/base/input_error.h"
#include "nodes/base/main_guard.h"
#include "nodes/dds/security.h"

int main(int argc, char** argv) {
  CLI::App app{"Check DDS Security enclaves (docs/security.md)."};
  app.require_subcommand(1);
  std::vector<std::string> enclaves;
  auto* check =
      app.add_subcommand("check", "check the files of each enclave of $ROS_SECURITY_KEYSTORE");
  check->add_option("enclave", enclaves, "an enclave name, e.g. /rdh/agent_0")->required();
  RDH_PARSE(app, argc, argv);
  return rdh::nodes::RunMain([&] {
    using namespace rdh::nodes;
    if (!std::getenv("ROS_SECURITY_KEYSTORE")) {
      throw InputError(
          "rdh_security check: ROS_SECURITY_KEYSTORE is not set (--secure KEYSTORE sets it)");
    }
    setenv("ROS_SECURITY_ENABLE", "true", 1);
    unsetenv("ROS_SECURITY_ENCLAVE_OVERRIDE");
    for (const std::string& name : enclaves) {
      const auto enclave = dds::EnclaveFromEnvironment(name);
      if (!enclave) continue;  // Permissive, and absent: said by the warning
      dds::CheckEnclave(*enclave);
      std::printf("ok: %s (%s)\n", enclave->name.c_str(), enclave->dir.c_str());
    }
    return 0;
  });
}
