find_package(OpenSSL REQUIRED)
gf_add_test(NAME security_tests LABELS unit
  SOURCES certificates_test.cc
  LIBS gf_security OpenSSL::SSL OpenSSL::Crypto)

# A real `guidefleet serve` under every attack of the security review, over real sockets on
# 127.0.0.1: each refused with a reason while the operator's page and the robot carry on.
add_test(NAME security.HostileServeTest
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hostile_serve_test.py
                 $<TARGET_FILE:guidefleet> ${PROJECT_SOURCE_DIR})
set_tests_properties(security.HostileServeTest PROPERTIES LABELS integration TIMEOUT 400)
