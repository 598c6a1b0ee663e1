gf_add_test(NAME terminal_tests LABELS unit
  SOURCES snapshot_and_commands_test.cc page_view_test.cc server_test.cc page_hands_test.cc access_test.cc
          hostile_client_test.cc tls_test.cc
  LIBS gf_terminal gf_security)
# As in terminal/: GCC 12 -O3 warns inside Boost.Asio 1.74's scheduler.
set_source_files_properties(server_test.cc hostile_client_test.cc tls_test.cc PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)

# The page in a real headless Chromium against a real `guidefleet serve` with four workers.
add_test(NAME terminal.BrowserTest
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py
                 $<TARGET_FILE:guidefleet> ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
set_tests_properties(terminal.BrowserTest PROPERTIES LABELS "integration;browser" TIMEOUT 600)

# The page at a thousand robots: the real terminal server over a fake fleet of 1000 robots and a
# moving queue of 300, in a real headless Chromium.
add_executable(large_fleet_terminal large_fleet_terminal.cc)
target_link_libraries(large_fleet_terminal PRIVATE gf_terminal gf_operator_queue gf_warnings
                                           spdlog::spdlog)
add_test(NAME terminal.LargeFleetBrowserTest
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/large_fleet_browser_test.py
                 $<TARGET_FILE:large_fleet_terminal> ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
set_tests_properties(terminal.LargeFleetBrowserTest PROPERTIES LABELS "integration;browser"
                     TIMEOUT 300)
