gf_add_test(NAME terminal_tests LABELS unit
  SOURCES snapshot_and_commands_test.cc server_test.cc page_hands_test.cc access_test.cc
          hostile_client_test.cc tls_test.cc
  LIBS gf_terminal gf_security)
# As in terminal/: GCC 12 -O3 warns inside Boost.Asio 1.74's scheduler.
set_source_files_properties(server_test.cc hostile_client_test.cc tls_test.cc PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)

# The page in a real headless Chromium against a real `guidefleet serve` with four workers.
add_test(NAME terminal.BrowserTest
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py
                 $<TARGET_FILE:guidefleet> ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
set_tests_properties(terminal.BrowserTest PROPERTIES LABELS "integration;browser" TIMEOUT 600)
