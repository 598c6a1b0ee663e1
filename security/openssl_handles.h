// OpenSSL objects owned by unique_ptr, and OpenSSL's reason for a failure, for security/'s own
// sources (internal: no other module sees OpenSSL).
#pragma once

#include <memory>
#include <string>

#include <openssl/bio.h>
#include <openssl/bn.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>

#include <core/status.h>

namespace gf::security {

template <typename T, void (*Free)(T*)>
struct OpenSslDeleter {
  void operator()(T* p) const { Free(p); }
};
using Key = std::unique_ptr<EVP_PKEY, OpenSslDeleter<EVP_PKEY, EVP_PKEY_free>>;
using Cert = std::unique_ptr<X509, OpenSslDeleter<X509, X509_free>>;
using Bio = std::unique_ptr<BIO, OpenSslDeleter<BIO, BIO_free_all>>;
using Ext = std::unique_ptr<X509_EXTENSION, OpenSslDeleter<X509_EXTENSION, X509_EXTENSION_free>>;
using Big = std::unique_ptr<BIGNUM, OpenSslDeleter<BIGNUM, BN_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, OpenSslDeleter<PKCS7, PKCS7_free>>;

// "SUBJECT: cannot WHAT: " and OpenSSL's first queued reason; the queue is cleared.
inline core::Status OpenSslFailure(const std::string& subject, const std::string& what) {
  char reason[256] = "no reason given";
  if (const unsigned long e = ERR_get_error(); e != 0) ERR_error_string_n(e, reason, sizeof reason);
  ERR_clear_error();
  return core::Status::Error(subject + ": cannot " + what + ": " + reason);
}

}  // namespace gf::security
