#include <memory>

#include <openssl/bio.h>
#include <openssl/bn.h>
#include <openssl/ec.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/rand.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>
#include <security/certificates.h>

#include "openssl_handles.h"

namespace gf::security {
namespace {

core::Status Failed(const std::string& what) { return OpenSslFailure("certificate", what); }

std::string BioText(BIO* bio) {
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio, &data);
  return n > 0 ? std::string(data, static_cast<size_t>(n)) : std::string();
}

Bio ReadBio(const std::string& text) {
  return Bio(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
}

bool AddExtension(X509* cert, X509* issuer, int nid, const std::string& value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer, cert, nullptr, nullptr, 0);
  Ext ext(X509V3_EXT_conf_nid(nullptr, &ctx, nid, value.c_str()));
  return ext && X509_add_ext(cert, ext.get(), -1) == 1;
}

}  // namespace

core::Result<KeyAndCertificate> MakeCertificate(const CertificateRequest& request,
                                                const KeyAndCertificate* issuer) {
  Key key(EVP_EC_gen("P-256"));
  if (!key) return Failed("make a key");
  Cert cert(X509_new());
  if (!cert || X509_set_version(cert.get(), 2) != 1) return Failed("make a certificate");
  unsigned char serial[16];
  if (RAND_bytes(serial, sizeof serial) != 1) return Failed("draw a serial number");
  serial[0] &= 0x7F;  // positive
  Big serial_bn(BN_bin2bn(serial, sizeof serial, nullptr));
  if (!serial_bn ||
      BN_to_ASN1_INTEGER(serial_bn.get(), X509_get_serialNumber(cert.get())) == nullptr)
    return Failed("set the serial number");
  X509_gmtime_adj(X509_getm_notBefore(cert.get()), -60 * 60);  // an hour of clock skew
  X509_gmtime_adj(X509_getm_notAfter(cert.get()), 60L * 60 * 24 * request.valid_days);
  X509_NAME* name = X509_get_subject_name(cert.get());
  auto text = [](const std::string& s) {
    return reinterpret_cast<const unsigned char*>(s.c_str());
  };
  if (X509_NAME_add_entry_by_txt(name, "O", MBSTRING_UTF8, text(request.organization), -1, -1, 0) !=
          1 ||
      X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_UTF8, text(request.common_name), -1, -1, 0) !=
          1)
    return Failed("name the subject");
  if (X509_set_pubkey(cert.get(), key.get()) != 1) return Failed("set the public key");

  Cert issuer_cert;
  Key issuer_key;
  if (issuer != nullptr) {
    Bio cb = ReadBio(issuer->certificate_pem);
    issuer_cert.reset(PEM_read_bio_X509(cb.get(), nullptr, nullptr, nullptr));
    Bio kb = ReadBio(issuer->key_pem);
    issuer_key.reset(PEM_read_bio_PrivateKey(kb.get(), nullptr, nullptr, nullptr));
    if (!issuer_cert || !issuer_key) return Failed("read the issuer's certificate and key");
    if (X509_set_issuer_name(cert.get(), X509_get_subject_name(issuer_cert.get())) != 1)
      return Failed("name the issuer");
  } else if (X509_set_issuer_name(cert.get(), name) != 1) {
    return Failed("name the issuer");
  }
  X509* signer_cert = issuer != nullptr ? issuer_cert.get() : cert.get();
  bool ok = AddExtension(cert.get(), signer_cert, NID_subject_key_identifier, "hash") &&
            AddExtension(cert.get(), signer_cert, NID_authority_key_identifier, "keyid:always");
  if (request.authority) {
    // digitalSignature too: a DDS permissions authority signs the governance and permissions
    // documents itself (S/MIME), as DDS Security expects.
    ok = ok && AddExtension(cert.get(), signer_cert, NID_basic_constraints, "critical,CA:TRUE") &&
         AddExtension(cert.get(), signer_cert, NID_key_usage,
                      "critical,keyCertSign,cRLSign,digitalSignature");
  } else {
    ok = ok && AddExtension(cert.get(), signer_cert, NID_basic_constraints, "critical,CA:FALSE") &&
         AddExtension(cert.get(), signer_cert, NID_key_usage, "critical,digitalSignature") &&
         AddExtension(cert.get(), signer_cert, NID_ext_key_usage, "serverAuth,clientAuth");
  }
  std::string alt;
  for (const std::string& d : request.dns_names) alt += (alt.empty() ? "DNS:" : ",DNS:") + d;
  for (const std::string& a : request.ip_addresses) alt += (alt.empty() ? "IP:" : ",IP:") + a;
  if (!alt.empty()) ok = ok && AddExtension(cert.get(), signer_cert, NID_subject_alt_name, alt);
  if (!ok) return Failed("add the certificate's extensions");
  EVP_PKEY* signing_key = issuer != nullptr ? issuer_key.get() : key.get();
  if (X509_sign(cert.get(), signing_key, EVP_sha256()) == 0) return Failed("sign the certificate");

  Bio key_out(BIO_new(BIO_s_mem()));
  Bio cert_out(BIO_new(BIO_s_mem()));
  if (!key_out || !cert_out ||
      PEM_write_bio_PrivateKey(key_out.get(), key.get(), nullptr, nullptr, 0, nullptr, nullptr) !=
          1 ||
      PEM_write_bio_X509(cert_out.get(), cert.get()) != 1)
    return Failed("write the key and certificate");
  return KeyAndCertificate{BioText(key_out.get()), BioText(cert_out.get())};
}

core::Result<std::string> SubjectOf(const std::string& certificate_pem) {
  Bio in = ReadBio(certificate_pem);
  Cert cert(PEM_read_bio_X509(in.get(), nullptr, nullptr, nullptr));
  if (!cert) return Failed("read the certificate");
  Bio out(BIO_new(BIO_s_mem()));
  if (X509_NAME_print_ex(out.get(), X509_get_subject_name(cert.get()), 0, XN_FLAG_RFC2253) < 0)
    return Failed("print the subject");
  return BioText(out.get());
}

}  // namespace gf::security
