// The XML documents of DDS Security's built-in access control (OMG DDS Security 1.1, section 9.4)
// for a guidefleet domain, and their signing: the governance (what every participant of the
// domain must do) and one participant's permissions (what it may write and read, where). Both
// are S/MIME-signed by the permissions authority (as `openssl smime -sign -text` does), which is
// what Cyclone DDS's access-control plugin verifies.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include <security/certificates.h>

#include <core/status.h>

namespace gf::security {

// The governance of every domain guidefleet uses (ids 0-230): no unauthenticated participants,
// join access control on, discovery and liveliness encrypted, and for every topic read and write
// access control on and data and metadata encrypted.
std::string GovernanceXml();

// Topics in partitions (names or patterns, as DDS Security matches them: fnmatch). No
// partitions: the default partition "" only.
struct DdsCriteria {
  std::vector<std::string> topics;
  std::vector<std::string> partitions;
};

// What one participant may do, in DDS terms: what it may publish and subscribe.
struct DdsGrant {
  std::string name;     // the grant's name: the participant's
  std::string subject;  // its identity certificate's subject, RFC 2253 ("CN=r1,O=guidefleet")
  std::vector<DdsCriteria> publish;
  std::vector<DdsCriteria> subscribe;
};

// A permissions document with `grant` alone, valid from `not_before` to `not_after` (UTC), on
// domains 0-230; everything it does not allow is denied.
std::string PermissionsXml(const DdsGrant& grant, std::chrono::system_clock::time_point not_before,
                           std::chrono::system_clock::time_point not_after);

// `document` signed by `signer` as S/MIME (multipart/signed, detached PKCS#7, text mode).
core::Result<std::string> SignSmime(const std::string& document, const KeyAndCertificate& signer);

}  // namespace gf::security
