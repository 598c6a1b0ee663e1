#include <chrono>
#include <filesystem>

#include <security/keystore.h>
#include <security/pem_files.h>

#include <core/replace_file.h>

namespace gf::security {
namespace {

namespace fs = std::filesystem;

constexpr const char* kOrganization = "guidefleet";

// The authority in dir/NAME.pem and dir/NAME_key.pem, made (self-signed) if either is missing.
core::Result<KeyAndCertificate> Authority(const std::string& dir, const std::string& name,
                                          const std::string& common_name, bool& made) {
  const std::string cert = dir + "/" + name + ".pem", key = dir + "/" + name + "_key.pem";
  if (fs::exists(cert) && fs::exists(key)) {
    auto k = ReadPemFile(key);
    if (!k.ok()) return k.status();
    auto c = ReadPemFile(cert);
    if (!c.ok()) return c.status();
    return KeyAndCertificate{*k, *c};
  }
  CertificateRequest r;
  r.common_name = common_name;
  r.organization = kOrganization;
  r.authority = true;
  r.valid_days = 3650;
  auto ca = MakeCertificate(r);
  if (!ca.ok()) return ca.status();
  if (core::Status s = WriteKeyFile(key, ca->key_pem); !s.ok()) return s;
  if (core::Status s = WriteCertificateFile(cert, ca->certificate_pem); !s.ok()) return s;
  made = true;
  return ca;
}

core::Status MakeDirectory(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return core::Status::Error("cannot make " + dir + ": " + ec.message());
  fs::permissions(dir, fs::perms::owner_all, ec);  // 0700: keys live here
  return core::Status::Ok();
}

}  // namespace

core::DdsSecurityFiles FilesOf(const std::string& dir, const std::string& name) {
  const std::string own = dir + "/participants/" + name;
  return {dir + "/identity_ca.pem",    own + "/cert.pem",       own + "/key.pem",
          dir + "/permissions_ca.pem", dir + "/governance.p7s", own + "/permissions.p7s"};
}

bool ParticipantNameOk(const std::string& name) {
  if (name.empty() || name.size() > 64 || name[0] == '.') return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

core::Result<KeystoreReport> MakeKeystore(const KeystoreRequest& request) {
  for (const DdsGrant& g : request.participants) {
    if (!ParticipantNameOk(g.name))
      return core::Status::Error("'" + g.name + "' cannot name a participant: use 1-64 of " +
                                 "A-Z a-z 0-9 _ . - (not starting with .)");
  }
  if (core::Status s = MakeDirectory(request.dir); !s.ok()) return s;
  KeystoreReport report;
  auto identity_ca = Authority(request.dir, "identity_ca", "guidefleet identity authority",
                               report.made_authorities);
  if (!identity_ca.ok()) return identity_ca.status();
  auto permissions_ca = Authority(request.dir, "permissions_ca", "guidefleet permissions authority",
                                  report.made_authorities);
  if (!permissions_ca.ok()) return permissions_ca.status();

  auto governance = SignSmime(GovernanceXml(), *permissions_ca);
  if (!governance.ok()) return governance.status();
  if (core::Status s = core::ReplaceFile(request.dir + "/governance.p7s", *governance, 0644);
      !s.ok())
    return s;

  const auto now = std::chrono::system_clock::now();
  const auto not_before = now - std::chrono::hours(1);  // clocks of a lab's machines differ
  const auto not_after = now + std::chrono::hours(24) * request.valid_days;
  for (DdsGrant grant : request.participants) {
    const core::DdsSecurityFiles files = FilesOf(request.dir, grant.name);
    if (core::Status s = MakeDirectory(request.dir + "/participants/" + grant.name); !s.ok())
      return s;
    CertificateRequest r;
    r.common_name = grant.name;
    r.organization = kOrganization;
    r.valid_days = request.valid_days;
    auto identity = MakeCertificate(r, &*identity_ca);
    if (!identity.ok()) return identity.status();
    auto subject = SubjectOf(identity->certificate_pem);
    if (!subject.ok()) return subject.status();
    grant.subject = *subject;
    auto permissions = SignSmime(PermissionsXml(grant, not_before, not_after), *permissions_ca);
    if (!permissions.ok()) return permissions.status();
    if (core::Status s = WriteKeyFile(files.private_key, identity->key_pem); !s.ok()) return s;
    if (core::Status s =
            WriteCertificateFile(files.identity_certificate, identity->certificate_pem);
        !s.ok())
      return s;
    if (core::Status s = core::ReplaceFile(files.permissions, *permissions, 0644); !s.ok())
      return s;
    report.participants.push_back(grant.name);
  }
  return report;
}

}  // namespace gf::security
