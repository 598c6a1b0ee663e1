// Certificates for a lab fleet, made with OpenSSL: a self-signed certificate authority, and
// certificates it issues (the operator terminal's TLS server certificate; later each DDS
// participant's identity). Keys are EC P-256, signatures ECDSA with SHA-256, serial numbers
// random (128 bits). PEM text in, PEM text out: writing files is the caller's.
#pragma once

#include <string>
#include <vector>

#include <core/status.h>

namespace gf::security {

struct KeyAndCertificate {
  std::string key_pem;          // PKCS#8, unencrypted: keep the file 0600
  std::string certificate_pem;  // X.509 v3
};

struct CertificateRequest {
  std::string common_name;  // CN of the subject
  std::string organization = "guidefleet";
  bool authority = false;  // a CA (basicConstraints CA:TRUE; keyCertSign, and digitalSignature
                           // for the documents a DDS permissions authority signs)
  std::vector<std::string> dns_names;     // subjectAltName DNS entries (a server's names)
  std::vector<std::string> ip_addresses;  // subjectAltName IP entries
  int valid_days = 365;
};

// Issued by `issuer`, or self-signed when `issuer` is null.
core::Result<KeyAndCertificate> MakeCertificate(const CertificateRequest& request,
                                                const KeyAndCertificate* issuer = nullptr);

// The subject of a PEM certificate, one line in RFC 2253 form ("CN=r1,O=guidefleet").
core::Result<std::string> SubjectOf(const std::string& certificate_pem);

}  // namespace gf::security
