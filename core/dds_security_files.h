// The files of one DDS Security participant (OMG DDS Security 1.1), all PEM or S/MIME: what the
// wire needs to secure a participant (idl::DdsOptions) and what a keystore holds for it
// (security/keystore.h, whose FilesOf says where). Plain paths; all empty: unsecured.
#pragma once

#include <string>

namespace gf::core {

struct DdsSecurityFiles {
  std::string identity_ca;           // the authority that issued every participant's identity
  std::string identity_certificate;  // this participant's
  std::string private_key;           // its key (mode 0600)
  std::string permissions_ca;        // the authority that signed governance and permissions
  std::string governance;            // signed: what the domain protects, and how
  std::string permissions;           // signed: what this participant may write and read
  bool enabled() const { return !identity_certificate.empty(); }
};

}  // namespace gf::core
