#include <ctime>
#include <memory>

#include <fmt/format.h>
#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <security/dds_documents.h>

#include <core/format.h>

#include "openssl_handles.h"

namespace gf::security {
namespace {

constexpr const char* kDomains =
    "<domains><id_range><min>0</min><max>230</max></id_range></domains>";

std::string Iso8601(std::chrono::system_clock::time_point t) {
  const std::time_t s = std::chrono::system_clock::to_time_t(t);
  std::tm utc{};
  gmtime_r(&s, &utc);
  char text[32] = {};
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  return text;
}

std::string Criteria(const char* kind, const std::vector<DdsCriteria>& all) {
  std::string out;
  for (const DdsCriteria& c : all) {
    if (c.topics.empty()) continue;
    out += fmt::format("        <{}>\n          <topics>\n", kind);
    for (const std::string& t : c.topics)
      out += "            <topic>" + core::EscapeXml(t) + "</topic>\n";
    out += "          </topics>\n          <partitions>\n";
    // An empty <partition/> is the default partition, the one a writer without partitions is in.
    if (c.partitions.empty()) out += "            <partition></partition>\n";
    for (const std::string& p : c.partitions)
      out += "            <partition>" + core::EscapeXml(p) + "</partition>\n";
    out += fmt::format("          </partitions>\n        </{}>\n", kind);
  }
  return out;
}

core::Status Failed(const std::string& what) { return OpenSslFailure("S/MIME", what); }

}  // namespace

std::string GovernanceXml() {
  return fmt::format(R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      {}
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)",
                     kDomains);
}

std::string PermissionsXml(const DdsGrant& grant, std::chrono::system_clock::time_point not_before,
                           std::chrono::system_clock::time_point not_after) {
  return fmt::format(R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="{}">
      <subject_name>{}</subject_name>
      <validity>
        <not_before>{}</not_before>
        <not_after>{}</not_after>
      </validity>
      <allow_rule>
        {}
{}{}      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)",
                     core::EscapeXml(grant.name), core::EscapeXml(grant.subject),
                     Iso8601(not_before), Iso8601(not_after), kDomains,
                     Criteria("publish", grant.publish), Criteria("subscribe", grant.subscribe));
}

core::Result<std::string> SignSmime(const std::string& document, const KeyAndCertificate& signer) {
  Bio cert_in(BIO_new_mem_buf(signer.certificate_pem.data(),
                              static_cast<int>(signer.certificate_pem.size())));
  Cert cert(PEM_read_bio_X509(cert_in.get(), nullptr, nullptr, nullptr));
  if (!cert) return Failed("read the signer's certificate");
  Bio key_in(BIO_new_mem_buf(signer.key_pem.data(), static_cast<int>(signer.key_pem.size())));
  Key key(PEM_read_bio_PrivateKey(key_in.get(), nullptr, nullptr, nullptr));
  if (!key) return Failed("read the signer's key");
  constexpr int kFlags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  Bio content(BIO_new_mem_buf(document.data(), static_cast<int>(document.size())));
  Pkcs7 p7(PKCS7_sign(cert.get(), key.get(), nullptr, content.get(), kFlags));
  if (!p7) return Failed("sign");
  Bio out(BIO_new(BIO_s_mem()));
  if (!out || SMIME_write_PKCS7(out.get(), p7.get(), content.get(), kFlags) != 1)
    return Failed("write the signed document");
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, n > 0 ? static_cast<size_t>(n) : 0);
}

}  // namespace gf::security
