# gf_security: what a fleet needs to trust its parts - certificates (security/certificates.h) for
# the operator terminal's TLS and the DDS participants' identities, the signed DDS Security
# documents (security/dds_documents.h) and the keystore that holds them (security/keystore.h).
# security -> core, OpenSSL; nothing else.
find_package(OpenSSL REQUIRED)
find_package(fmt REQUIRED)
add_library(gf_security certificates.cc pem_files.cc dds_documents.cc keystore.cc)
target_link_libraries(gf_security
  PUBLIC gf_core
  PRIVATE gf_warnings OpenSSL::SSL OpenSSL::Crypto fmt::fmt)
