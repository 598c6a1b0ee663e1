# gf_security: what a lab fleet needs to trust its parts - certificates (security/certificates.h)
# for the operator terminal's TLS and, with the DDS Security plugins, the participants.
# security -> core, OpenSSL; nothing else.
find_package(OpenSSL REQUIRED)
add_library(gf_security certificates.cc pem_files.cc)
target_link_libraries(gf_security
  PUBLIC gf_core
  PRIVATE gf_warnings OpenSSL::SSL OpenSSL::Crypto)
