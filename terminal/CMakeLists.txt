# gf_terminal: the operator terminal - the HTTP/WebSocket server the orchestrator runs (Boost.Beast),
# its page (assets/, compiled in), the command protocol, and the HTTP client the text client uses.
# terminal -> orchestrator (OperatorClient, FleetView), operator_queue, core; never worker or sim.
find_package(Boost 1.74 REQUIRED)
set(GF_TERMINAL_ASSETS)
foreach(entry "index.html:kIndexHtml" "terminal.js:kTerminalJs" "terminal.css:kTerminalCss")
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 file)
  list(GET parts 1 symbol)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/asset_${symbol}.cc)
  gf_embed_text(OUTPUT ${out} HEADER terminal/assets.h NAMESPACE gf::terminal SYMBOL ${symbol}
                FILE ${CMAKE_CURRENT_SOURCE_DIR}/assets/${file})
  list(APPEND GF_TERMINAL_ASSETS ${out})
endforeach()
find_package(OpenSSL REQUIRED)
add_library(gf_terminal
  access.cc
  access_token.cc
  assets.cc
  http_client.cc
  operator_commands.cc
  server.cc
  page_view.cc
  snapshot.cc
  token_file.cc
  ${GF_TERMINAL_ASSETS}
)
target_link_libraries(gf_terminal
  PUBLIC gf_orchestrator gf_operator_queue gf_core nlohmann_json::nlohmann_json
  PRIVATE gf_warnings Boost::boost spdlog::spdlog Threads::Threads OpenSSL::SSL OpenSSL::Crypto)
# GCC 12 at -O3 reports "potential null pointer dereference" inside Boost.Asio 1.74's scheduler
# (scheduler.ipp:325), inlined into our code; the warning stays on everywhere else.
set_source_files_properties(server.cc http_client.cc PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
