// The lab certificates (security/certificates.h), checked with OpenSSL's own verifier.
#include <memory>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <openssl/pem.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>
#include <openssl/x509v3.h>
#include <security/certificates.h>
#include <security/pem_files.h>
#include <sys/stat.h>

#include "../support/scratch_dir.h"

namespace gf::security {
namespace {

using ::testing::HasSubstr;

X509* Read(const std::string& pem) {
  BIO* bio = BIO_new_mem_buf(pem.data(), static_cast<int>(pem.size()));
  X509* cert = PEM_read_bio_X509(bio, nullptr, nullptr, nullptr);
  BIO_free(bio);
  return cert;
}

// Whether `leaf` verifies against `ca` alone, for `host` (when given).
bool Verifies(const std::string& leaf_pem, const std::string& ca_pem,
              const std::string& host = "") {
  X509* leaf = Read(leaf_pem);
  X509* ca = Read(ca_pem);
  X509_STORE* store = X509_STORE_new();
  X509_STORE_add_cert(store, ca);
  X509_STORE_CTX* ctx = X509_STORE_CTX_new();
  X509_STORE_CTX_init(ctx, store, leaf, nullptr);
  if (!host.empty()) {
    X509_VERIFY_PARAM_set1_host(X509_STORE_CTX_get0_param(ctx), host.c_str(), host.size());
  }
  const bool ok = X509_verify_cert(ctx) == 1;
  X509_STORE_CTX_free(ctx);
  X509_STORE_free(store);
  X509_free(ca);
  X509_free(leaf);
  return ok;
}

TEST(CertificatesTest, AnAuthorityIssuesCertificatesThatVerifyForTheirNamesOnly) {
  CertificateRequest ca_request;
  ca_request.common_name = "lab authority";
  ca_request.authority = true;
  auto ca = MakeCertificate(ca_request);
  ASSERT_TRUE(ca.ok()) << ca.message();
  EXPECT_THAT(ca->key_pem, HasSubstr("-----BEGIN PRIVATE KEY-----"));
  EXPECT_TRUE(Verifies(ca->certificate_pem, ca->certificate_pem));
  CertificateRequest server;
  server.common_name = "lab-pc";
  server.dns_names = {"lab-pc", "localhost"};
  server.ip_addresses = {"127.0.0.1"};
  auto issued = MakeCertificate(server, &*ca);
  ASSERT_TRUE(issued.ok()) << issued.message();
  EXPECT_TRUE(Verifies(issued->certificate_pem, ca->certificate_pem, "lab-pc"));
  EXPECT_TRUE(Verifies(issued->certificate_pem, ca->certificate_pem, "localhost"));
  EXPECT_FALSE(Verifies(issued->certificate_pem, ca->certificate_pem, "attacker.example"));
  // Another authority's word counts for nothing.
  auto other = MakeCertificate(ca_request);
  ASSERT_TRUE(other.ok());
  EXPECT_FALSE(Verifies(issued->certificate_pem, other->certificate_pem));
  // A certificate that is not an authority cannot issue one that verifies.
  auto forged = MakeCertificate(server, &*issued);
  ASSERT_TRUE(forged.ok());
  EXPECT_FALSE(Verifies(forged->certificate_pem, issued->certificate_pem));
  auto subject = SubjectOf(issued->certificate_pem);
  ASSERT_TRUE(subject.ok());
  EXPECT_EQ(*subject, "CN=lab-pc,O=guidefleet");
  EXPECT_FALSE(SubjectOf("not a certificate").ok());
}

TEST(CertificatesTest, KeysAreWrittenForTheirOwnerOnly) {
  gf::testing::ScratchDir dir("pem_files");
  const std::string key = (dir / "k.pem").string(), cert = (dir / "c.pem").string();
  ASSERT_TRUE(WriteKeyFile(key, "-----BEGIN PRIVATE KEY-----\n").ok());
  ASSERT_TRUE(WriteCertificateFile(cert, "-----BEGIN CERTIFICATE-----\n").ok());
  struct stat st {};
  ASSERT_EQ(stat(key.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  ASSERT_EQ(stat(cert.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
  EXPECT_TRUE(ReadPemFile(key).ok());
  EXPECT_FALSE(ReadPemFile((dir / "missing.pem").string()).ok());
}

}  // namespace
}  // namespace gf::security
