find_package(OpenSSL REQUIRED)
gf_add_test(NAME security_tests LABELS unit
  SOURCES certificates_test.cc
  LIBS gf_security OpenSSL::SSL OpenSSL::Crypto)
