// libFuzzer: the terminal's command protocol (terminal/operator_commands.h) on any text, over the
// terminal's test fleet (a real OperatorQueue with two open requests). Every reply must be an
// object that says whether it worked.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <terminal/json_text.h>
#include <terminal/operator_commands.h>

#include "../terminal/fake_fleet.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static gf::terminal::FakeFleet* fleet = [] {
    auto* f = new gf::terminal::FakeFleet();
    f->AddRequest(gf::terminal::MakeRequest("a", "r1", 1));
    f->AddRequest(gf::terminal::MakeRequest("b", "r2", 2));
    return f;
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const bool watch : {false, true}) {
    const nlohmann::json reply = gf::terminal::RunCommand(*fleet, "fuzzer", text, watch);
    if (!reply.is_object() || !reply.contains("ok") || !reply["ok"].is_boolean()) std::abort();
    (void)gf::terminal::JsonText(reply);  // what the page is sent: never throws
  }
  return 0;
}
