#pragma once
// DDS Security for the project's participants, selected the way ROS 2 selects it
// (docs/security.md): ROS_SECURITY_ENABLE=true turns it on, ROS_SECURITY_KEYSTORE names an
// SROS2-style keystore (launch_scripts/keystore.sh makes one), and each process uses its own
// enclave in it, ROS_SECURITY_ENCLAVE_OVERRIDE or its role's, /rdh/<role>. The enclave's files go
// to Cyclone's standard authentication, access control and cryptography plugins as participant QoS
// properties; before that they are checked here, so that a bad certificate is refused with a
// message naming the file instead of Cyclone's bare "not allowed by security".
#include <dds/dds.h>

#include <optional>
#include <string>
#include <vector>

namespace rdh::nodes::dds {

// The files of one identity: an enclave folder of the keystore.
struct Enclave {
  std::string name;  // "/rdh/agent_0"
  std::string dir;   // KEYSTORE/enclaves/rdh/agent_0 (absolute)
  std::string File(const char* file) const { return dir + "/" + file; }
};

// The enclave this process uses, or nullopt when security is off (ROS_SECURITY_ENABLE unset or
// not "true"). `default_enclave` is the role's own ("/rdh/sim"). With
// ROS_SECURITY_STRATEGY=Permissive a missing enclave means running without security (with a
// warning), as in ROS 2; otherwise (Enforce, the default) it is an error. Throws InputError
// naming the variable or folder.
std::optional<Enclave> EnclaveFromEnvironment(const std::string& default_enclave);

// What Cyclone's plugins would refuse, each with the file it is about: a missing file; an
// identity certificate outside its validity or not issued by the identity CA; a private key
// that is not the certificate's; governance or permissions not signed by the permissions CA;
// permissions granted to another subject than the certificate's. Throws InputError.
void CheckEnclave(const Enclave& enclave);

// The enclave as the DDS Security QoS properties of a participant (plugins and file: URIs).
void SetSecurityProperties(const Enclave& enclave, dds_qos_t* qos);

}  // namespace rdh::nodes::dds
