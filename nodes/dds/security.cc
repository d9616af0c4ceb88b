#include "nodes/dds/security.h"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>

#include "nodes/base/input_error.h"

namespace rdh::nodes::dds {
namespace {

namespace fs = std::filesystem;

// The enclave's files under SROS2's names.
constexpr const char* kIdentityCa = "identity_ca.cert.pem";
constexpr const char* kCertificate = "cert.pem";
constexpr const char* kPrivateKey = "key.pem";
constexpr const char* kPermissionsCa = "permissions_ca.cert.pem";
constexpr const char* kGovernance = "governance.p7s";
constexpr const char* kPermissions = "permissions.p7s";

template <auto Free>
struct Deleter {
  template <typename T>
  void operator()(T* p) const {
    Free(p);
  }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO_free_all>>;
using Cert = std::unique_ptr<X509, Deleter<X509_free>>;
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY_free>>;
using Store = std::unique_ptr<X509_STORE, Deleter<X509_STORE_free>>;
using StoreCtx = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7_free>>;

[[noreturn]] void Refuse(const std::string& file, const std::string& why) {
  ERR_clear_error();
  throw InputError("DDS Security: " + file + ": " + why);
}

// OpenSSL's most recent error, for a message.
std::string SslReason() {
  const unsigned long e = ERR_get_error();
  ERR_clear_error();
  if (e == 0) return "not in the expected format";
  char buf[256];
  ERR_error_string_n(e, buf, sizeof buf);
  return buf;
}

Bio Open(const std::string& file) {
  Bio bio(BIO_new_file(file.c_str(), "r"));
  if (!bio) Refuse(file, "cannot be read");
  return bio;
}

Cert ReadCert(const std::string& file) {
  Bio bio = Open(file);
  Cert cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) Refuse(file, "not a PEM certificate (" + SslReason() + ")");
  return cert;
}

// What was written into a memory BIO.
std::string Contents(BIO* mem) {
  char* data = nullptr;
  const long n = BIO_get_mem_data(mem, &data);
  return std::string(data, static_cast<size_t>(n));
}

std::string Text(const ASN1_TIME* t) {
  Bio mem(BIO_new(BIO_s_mem()));
  ASN1_TIME_print(mem.get(), t);
  return Contents(mem.get());
}

std::string Subject(X509* cert) {
  Bio mem(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(mem.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253);
  return Contents(mem.get());
}

void CheckValidity(X509* cert, const std::string& file) {
  if (X509_cmp_current_time(X509_get0_notAfter(cert)) < 0) {
    Refuse(file, "certificate expired on " + Text(X509_get0_notAfter(cert)) +
                     " (make a new keystore with launch_scripts/keystore.sh)");
  }
  if (X509_cmp_current_time(X509_get0_notBefore(cert)) > 0) {
    Refuse(file, "certificate not valid before " + Text(X509_get0_notBefore(cert)) +
                     " (is this host's clock right?)");
  }
}

Store StoreOf(X509* ca) {
  Store store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  return store;
}

// A distinguished name as a sorted set of "KEY=value" parts: "CN=a,O=b" equals "O=b, CN=a".
std::vector<std::string> NameParts(const std::string& name) {
  std::vector<std::string> parts;
  std::stringstream in(name);
  std::string part;
  while (std::getline(in, part, ',')) {
    const size_t b = part.find_first_not_of(" \t\n");
    const size_t e = part.find_last_not_of(" \t\n");
    if (b != std::string::npos) parts.push_back(part.substr(b, e - b + 1));
  }
  std::sort(parts.begin(), parts.end());
  return parts;
}

// Verifies an S/MIME-signed document (governance, permissions) against the permissions CA;
// returns the signed text.
std::string VerifySigned(const std::string& file, X509* permissions_ca,
                         const std::string& ca_file) {
  Bio bio = Open(file);
  BIO* content = nullptr;
  Pkcs7 p7(SMIME_read_PKCS7(bio.get(), &content));
  Bio content_owner(content);
  if (!p7) Refuse(file, "not an S/MIME signed document (" + SslReason() + ")");
  Store store = StoreOf(permissions_ca);
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1) {
    const std::string reason = SslReason();
    Refuse(file, "not signed by the permissions CA " + ca_file +
                     (reason.find("digest failure") != std::string::npos
                          ? " (its text was changed after it was signed)"
                          : " (" + reason + ")"));
  }
  return Contents(out.get());
}

}  // namespace

std::optional<Enclave> EnclaveFromEnvironment(const std::string& default_enclave) {
  const char* enable = std::getenv("ROS_SECURITY_ENABLE");
  if (!enable || std::string(enable) != "true") return std::nullopt;
  const char* strategy_env = std::getenv("ROS_SECURITY_STRATEGY");
  const std::string strategy = strategy_env && *strategy_env ? strategy_env : "Enforce";
  if (strategy != "Enforce" && strategy != "Permissive") {
    throw InputError("ROS_SECURITY_STRATEGY='" + strategy + "': expected Enforce or Permissive");
  }
  const char* keystore = std::getenv("ROS_SECURITY_KEYSTORE");
  if (!keystore || !*keystore) {
    throw InputError(
        "ROS_SECURITY_ENABLE=true but ROS_SECURITY_KEYSTORE is not set (a keystore "
        "from launch_scripts/keystore.sh)");
  }
  const char* override_env = std::getenv("ROS_SECURITY_ENCLAVE_OVERRIDE");
  Enclave e;
  e.name = override_env && *override_env ? override_env : default_enclave;
  if (e.name.empty() || e.name[0] != '/' || e.name.find("..") != std::string::npos) {
    throw InputError("enclave '" + e.name + "': expected an absolute name such as /rdh/agent_0");
  }
  std::error_code ec;
  const fs::path dir = fs::absolute(fs::path(keystore) / "enclaves" / e.name.substr(1), ec);
  e.dir = dir.string();
  if (!fs::is_directory(dir, ec)) {
    if (strategy == "Permissive") {
      std::fprintf(stderr,
                   "warning: DDS Security: no enclave %s in keystore %s; running WITHOUT "
                   "security (ROS_SECURITY_STRATEGY=Permissive)\n",
                   e.name.c_str(), keystore);
      return std::nullopt;
    }
    const bool composed = e.name.rfind("/rdh/agents_", 0) == 0;
    throw InputError(
        "DDS Security: enclave " + e.name + " not found: " + e.dir +
        " is not a folder (is ROS_SECURITY_KEYSTORE=" + keystore +
        " a keystore from launch_scripts/keystore.sh for this many agents?" +
        (composed ? " Composed agents authenticate as one enclave per process: make the keystore "
                    "with launch_scripts/keystore.sh --agents N --agents-per-process K)"
                  : ")"));
  }
  return e;
}

void CheckEnclave(const Enclave& enclave) {
  for (const char* f :
       {kIdentityCa, kCertificate, kPrivateKey, kPermissionsCa, kGovernance, kPermissions}) {
    if (!fs::is_regular_file(enclave.File(f))) Refuse(enclave.File(f), "missing");
  }
  const std::string identity_ca_file = enclave.File(kIdentityCa),
                    cert_file = enclave.File(kCertificate);
  const Cert identity_ca = ReadCert(identity_ca_file);
  CheckValidity(identity_ca.get(), identity_ca_file);
  const Cert cert = ReadCert(cert_file);
  CheckValidity(cert.get(), cert_file);
  {
    Store store = StoreOf(identity_ca.get());
    StoreCtx ctx(X509_STORE_CTX_new());
    X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr);
    if (X509_verify_cert(ctx.get()) != 1) {
      Refuse(cert_file, std::string("not accepted by the identity CA ") + identity_ca_file + ": " +
                            X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get())));
    }
  }
  {
    const std::string key_file = enclave.File(kPrivateKey);
    Bio bio = Open(key_file);
    Key key(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
    if (!key) Refuse(key_file, "not a PEM private key without a password (" + SslReason() + ")");
    if (X509_check_private_key(cert.get(), key.get()) != 1) {
      Refuse(key_file, "not the private key of " + cert_file);
    }
  }
  const std::string permissions_ca_file = enclave.File(kPermissionsCa);
  const Cert permissions_ca = ReadCert(permissions_ca_file);
  CheckValidity(permissions_ca.get(), permissions_ca_file);
  VerifySigned(enclave.File(kGovernance), permissions_ca.get(), permissions_ca_file);
  const std::string permissions_file = enclave.File(kPermissions);
  const std::string permissions =
      VerifySigned(permissions_file, permissions_ca.get(), permissions_ca_file);
  const std::string subject = Subject(cert.get());
  bool granted = false;
  std::string granted_to;
  for (size_t at = permissions.find("<subject_name>"); at != std::string::npos;
       at = permissions.find("<subject_name>", at + 1)) {
    const size_t begin = at + std::string("<subject_name>").size();
    const size_t end = permissions.find("</subject_name>", begin);
    if (end == std::string::npos) break;
    const std::string name = permissions.substr(begin, end - begin);
    granted = granted || NameParts(name) == NameParts(subject);
    granted_to += (granted_to.empty() ? "'" : ", '") + name + "'";
  }
  if (!granted) {
    Refuse(permissions_file, "grants " +
                                 (granted_to.empty() ? std::string("no subject") : granted_to) +
                                 ", not " + cert_file + "'s subject '" + subject + "'");
  }
}

void SetSecurityProperties(const Enclave& enclave, dds_qos_t* qos) {
  const auto uri = [&](const char* f) { return "file:" + enclave.File(f); };
  const std::pair<const char*, std::string> props[] = {
      {"dds.sec.auth.library.path", "dds_security_auth"},
      {"dds.sec.auth.library.init", "init_authentication"},
      {"dds.sec.auth.library.finalize", "finalize_authentication"},
      {"dds.sec.crypto.library.path", "dds_security_crypto"},
      {"dds.sec.crypto.library.init", "init_crypto"},
      {"dds.sec.crypto.library.finalize", "finalize_crypto"},
      {"dds.sec.access.library.path", "dds_security_ac"},
      {"dds.sec.access.library.init", "init_access_control"},
      {"dds.sec.access.library.finalize", "finalize_access_control"},
      {"dds.sec.auth.identity_ca", uri(kIdentityCa)},
      {"dds.sec.auth.identity_certificate", uri(kCertificate)},
      {"dds.sec.auth.private_key", uri(kPrivateKey)},
      {"dds.sec.access.permissions_ca", uri(kPermissionsCa)},
      {"dds.sec.access.governance", uri(kGovernance)},
      {"dds.sec.access.permissions", uri(kPermissions)},
  };
  for (const auto& [name, value] : props) dds_qset_prop(qos, name, value.c_str());
}

}  // namespace rdh::nodes::dds
