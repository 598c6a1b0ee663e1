// The DDS Security documents and keystore (security/dds_documents.h, security/keystore.h): what
// they say, and their signatures checked with OpenSSL's own S/MIME verifier, as Cyclone DDS's
// access-control plugin checks them.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <security/certificates.h>
#include <security/dds_documents.h>
#include <security/keystore.h>
#include <security/pem_files.h>
#include <sys/stat.h>

#include "../support/scratch_dir.h"

namespace gf::security {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// The content of S/MIME `smime` if its signature verifies against `ca_pem` alone, else "".
std::string Verified(const std::string& smime, const std::string& ca_pem) {
  BIO* in = BIO_new_mem_buf(smime.data(), static_cast<int>(smime.size()));
  BIO* content = nullptr;
  PKCS7* p7 = SMIME_read_PKCS7(in, &content);
  BIO* ca_bio = BIO_new_mem_buf(ca_pem.data(), static_cast<int>(ca_pem.size()));
  X509* ca = PEM_read_bio_X509(ca_bio, nullptr, nullptr, nullptr);
  X509_STORE* store = X509_STORE_new();
  X509_STORE_add_cert(store, ca);
  BIO* out = BIO_new(BIO_s_mem());
  std::string text;
  if (p7 != nullptr && PKCS7_verify(p7, nullptr, store, content, out, PKCS7_TEXT) == 1) {
    char* data = nullptr;
    const long n = BIO_get_mem_data(out, &data);
    for (long i = 0; i < n; ++i) {
      if (data[i] != '\r') text.push_back(data[i]);  // text mode signs CRLF lines
    }
  }
  BIO_free(out);
  X509_STORE_free(store);
  X509_free(ca);
  BIO_free(ca_bio);
  PKCS7_free(p7);
  BIO_free(content);
  BIO_free(in);
  return text;
}

KeyAndCertificate Authority(const std::string& name) {
  CertificateRequest r;
  r.common_name = name;
  r.authority = true;
  auto ca = MakeCertificate(r);
  EXPECT_TRUE(ca.ok()) << ca.message();
  return *ca;
}

std::string FileText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

unsigned Mode(const std::filesystem::path& path) {
  struct stat st {};
  stat(path.c_str(), &st);
  return st.st_mode & 0777u;
}

TEST(DdsDocumentsTest, ASignedDocumentVerifiesAgainstItsAuthorityOnlyAndUnchanged) {
  const KeyAndCertificate ca = Authority("permissions authority");
  const std::string document = GovernanceXml();
  auto signed_doc = SignSmime(document, ca);
  ASSERT_TRUE(signed_doc.ok()) << signed_doc.message();
  EXPECT_THAT(*signed_doc, HasSubstr("multipart/signed"));
  EXPECT_EQ(Verified(*signed_doc, ca.certificate_pem), document);
  EXPECT_EQ(Verified(*signed_doc, Authority("another").certificate_pem), "");
  std::string tampered = *signed_doc;
  tampered.replace(tampered.find("<allow_unauthenticated_participants>false"),
                   std::string("<allow_unauthenticated_participants>false").size(),
                   "<allow_unauthenticated_participants>true!");
  EXPECT_EQ(Verified(tampered, ca.certificate_pem), "");
}

TEST(DdsDocumentsTest, TheGovernanceAuthenticatesEveryoneAndEncryptsEverything) {
  const std::string g = GovernanceXml();
  EXPECT_THAT(g, HasSubstr("<allow_unauthenticated_participants>false<"));
  EXPECT_THAT(g, HasSubstr("<enable_join_access_control>true<"));
  EXPECT_THAT(g, HasSubstr("<discovery_protection_kind>ENCRYPT<"));
  EXPECT_THAT(g, HasSubstr("<liveliness_protection_kind>ENCRYPT<"));
  EXPECT_THAT(g, HasSubstr("<topic_expression>*<"));
  EXPECT_THAT(g, HasSubstr("<enable_write_access_control>true<"));
  EXPECT_THAT(g, HasSubstr("<enable_read_access_control>true<"));
  EXPECT_THAT(g, HasSubstr("<data_protection_kind>ENCRYPT<"));
  EXPECT_THAT(g, HasSubstr("<metadata_protection_kind>ENCRYPT<"));
}

TEST(DdsDocumentsTest, PermissionsAllowWhatTheGrantSaysAndDenyTheRest) {
  DdsGrant grant{"r1",
                 "CN=r1,O=guidefleet",
                 {{{"gf_robot_status"}, {"robots/r1"}}},
                 {{{"gf_job_assignment"}, {"fleet"}}, {{"rt/r1/estop"}, {}}}};
  using std::chrono::system_clock;
  const auto t0 = system_clock::from_time_t(1'800'000'000);  // 2027-01-15T08:00:00Z
  const std::string p = PermissionsXml(grant, t0, t0 + std::chrono::hours(24));
  EXPECT_THAT(p, HasSubstr("<grant name=\"r1\">"));
  EXPECT_THAT(p, HasSubstr("<subject_name>CN=r1,O=guidefleet</subject_name>"));
  EXPECT_THAT(p, HasSubstr("<not_before>2027-01-15T08:00:00</not_before>"));
  EXPECT_THAT(p, HasSubstr("<not_after>2027-01-16T08:00:00</not_after>"));
  EXPECT_THAT(
      p, HasSubstr("<publish>\n          <topics>\n            <topic>gf_robot_status</topic>"));
  EXPECT_THAT(p, HasSubstr("<partition>robots/r1</partition>"));
  EXPECT_THAT(p,
              HasSubstr("<subscribe>\n          <topics>\n            <topic>gf_job_assignment"));
  // No partitions: the default one, as an empty element.
  EXPECT_THAT(p,
              HasSubstr("<topic>rt/r1/estop</topic>\n          </topics>\n          <partitions>\n"
                        "            <partition></partition>"));
  EXPECT_THAT(p, HasSubstr("<default>DENY</default>"));
  grant.subject = "CN=<r1>&co";
  EXPECT_THAT(PermissionsXml(grant, t0, t0), HasSubstr("CN=&lt;r1&gt;&amp;co"));
}

TEST(KeystoreTest, MakesTheLayoutKeepsKeysPrivateAndReusesItsAuthorities) {
  gf::testing::ScratchDir scratch("gf-keystore");
  const std::filesystem::path dir = scratch.path() / "ks";
  KeystoreRequest request;
  request.dir = dir.string();
  request.participants = {{"orchestrator", "", {{{"gf_job_assignment"}, {"fleet"}}}, {}},
                          {"r1", "", {{{"gf_robot_status"}, {"robots/r1"}}}, {}}};
  auto first = MakeKeystore(request);
  ASSERT_TRUE(first.ok()) << first.message();
  EXPECT_TRUE(first->made_authorities);
  EXPECT_EQ(first->participants, (std::vector<std::string>{"orchestrator", "r1"}));
  const core::DdsSecurityFiles r1 = FilesOf(dir.string(), "r1");
  for (const std::string& f : {r1.identity_ca, r1.identity_certificate, r1.private_key,
                               r1.permissions_ca, r1.governance, r1.permissions}) {
    EXPECT_TRUE(std::filesystem::exists(f)) << f;
  }
  EXPECT_EQ(Mode(r1.private_key), 0600u);
  EXPECT_EQ(Mode(dir / "identity_ca_key.pem"), 0600u);
  EXPECT_EQ(Mode(dir / "permissions_ca_key.pem"), 0600u);
  EXPECT_EQ(Mode(dir), 0700u);
  // r1's permissions name its certificate's subject, and verify against the keystore's authority.
  const std::string permissions = Verified(FileText(r1.permissions), FileText(r1.permissions_ca));
  auto subject = SubjectOf(FileText(r1.identity_certificate));
  ASSERT_TRUE(subject.ok());
  EXPECT_EQ(*subject, "CN=r1,O=guidefleet");
  EXPECT_THAT(permissions, HasSubstr("<subject_name>CN=r1,O=guidefleet</subject_name>"));
  EXPECT_THAT(Verified(FileText(r1.governance), FileText(r1.permissions_ca)),
              HasSubstr("<domain_access_rules>"));

  // A robot added later: the authorities stay, so the others' files stay valid.
  const std::string identity_ca = FileText(r1.identity_ca);
  request.participants = {{"r2", "", {{{"gf_robot_status"}, {"robots/r2"}}}, {}}};
  auto second = MakeKeystore(request);
  ASSERT_TRUE(second.ok()) << second.message();
  EXPECT_FALSE(second->made_authorities);
  EXPECT_EQ(FileText(r1.identity_ca), identity_ca);
  EXPECT_TRUE(std::filesystem::exists(FilesOf(dir.string(), "r2").permissions));
  EXPECT_THAT(
      Verified(FileText(FilesOf(dir.string(), "r2").permissions), FileText(r1.permissions_ca)),
      Not(""));
}

TEST(KeystoreTest, NamesThatAreNotPlainAreRefused) {
  for (const char* bad : {"", "../r1", ".hidden", "r 1", "r*", "a/b"}) {
    EXPECT_FALSE(ParticipantNameOk(bad)) << bad;
  }
  EXPECT_TRUE(ParticipantNameOk("r1"));
  EXPECT_TRUE(ParticipantNameOk("orchestrator"));
  gf::testing::ScratchDir scratch("gf-keystore-bad");
  KeystoreRequest request;
  request.dir = (scratch.path() / "ks").string();
  request.participants = {{"../escape", "", {}, {}}};
  auto made = MakeKeystore(request);
  ASSERT_FALSE(made.ok());
  EXPECT_THAT(made.message(), HasSubstr("cannot name a participant"));
  EXPECT_FALSE(std::filesystem::exists(scratch.path() / "ks"));
}

}  // namespace
}  // namespace gf::security
