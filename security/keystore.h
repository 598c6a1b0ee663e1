// A fleet's DDS Security keystore: the folder `guidefleet security init DIR` makes and `--security
// DIR` reads. Layout (docs/security.md):
//   DIR/identity_ca.pem, identity_ca_key.pem       the authority of every participant's identity
//   DIR/permissions_ca.pem, permissions_ca_key.pem  the authority of governance and permissions
//   DIR/governance.p7s                             signed governance, shared by all
//   DIR/participants/NAME/cert.pem, key.pem        NAME's identity (subject CN=NAME,O=guidefleet)
//   DIR/participants/NAME/permissions.p7s          NAME's signed permissions
// Keys are mode 0600. The authorities' keys stay in DIR so that robots can be added later; a
// fleet that ships DIR to its machines gives each machine only its own participant's folder and
// the three public files (docs/security.md, "Deploying").
#pragma once

#include <string>
#include <vector>

#include <security/dds_documents.h>

#include <core/dds_security_files.h>
#include <core/status.h>

namespace gf::security {

// The paths of participant `name`'s files in keystore `dir` (absolute if `dir` is), whether or
// not they exist: what idl::DdsOptions::security takes.
core::DdsSecurityFiles FilesOf(const std::string& dir, const std::string& name);

// Whether `name` may name a participant: 1-64 of [A-Za-z0-9_.-], not starting with '.' (it
// becomes a folder, a certificate's CN and a DDS partition).
bool ParticipantNameOk(const std::string& name);

struct KeystoreRequest {
  std::string dir;
  std::vector<DdsGrant> participants;  // subject filled in from the name
  int valid_days = 365;                // of the certificates and the permissions
};

struct KeystoreReport {
  bool made_authorities = false;  // false: the ones already in dir were used
  std::vector<std::string> participants;
};

// Makes the authorities (or reuses those already in dir), signs the governance, and issues a
// certificate, key and signed permissions to every participant named (replacing what it had).
core::Result<KeystoreReport> MakeKeystore(const KeystoreRequest& request);

}  // namespace gf::security
