find_package(OpenSSL REQUIRED)
gf_add_test(NAME security_tests LABELS unit
  SOURCES certificates_test.cc dds_documents_test.cc
  LIBS gf_security OpenSSL::SSL OpenSSL::Crypto)

# A real `guidefleet serve` under every attack of the security review, over real sockets on
# 127.0.0.1: each refused with a reason while the operator's page and the robot carry on.
add_test(NAME security.HostileServeTest
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hostile_serve_test.py
                 $<TARGET_FILE:guidefleet> ${PROJECT_SOURCE_DIR} $<TARGET_FILE:bus_peer>)
set_tests_properties(security.HostileServeTest PROPERTIES LABELS integration TIMEOUT 400)

# A secured fleet end to end: security init, a run whose workers join with their certificates, and
# a capture of the loopback interface that finds no scene in the clear (an unsecured run's does).
add_test(NAME security.SecureFleetTest
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/secure_fleet_test.py
                 $<TARGET_FILE:guidefleet> ${PROJECT_SOURCE_DIR})
set_tests_properties(security.SecureFleetTest PROPERTIES LABELS integration TIMEOUT 400)
