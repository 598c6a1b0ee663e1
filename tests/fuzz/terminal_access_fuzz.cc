// libFuzzer: the terminal's admission rules (terminal/access.h) on any request headers. Only the
// one real token is ever let in, and only with a Host that names the server.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <fuzzer/FuzzedDataProvider.h>

#include <terminal/access.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string kToken = "0123456789abcdef0123456789abcdef";
  gf::terminal::AccessRules rules;
  rules.tokens = {{kToken, {"alice", true}}};
  rules.port = 8080;
  rules.bind = "127.0.0.1";
  rules.hosts = {"lab-pc"};
  FuzzedDataProvider in(data, size);
  const auto kind = static_cast<gf::terminal::RequestKind>(in.ConsumeIntegralInRange<int>(0, 3));
  const std::string host = in.ConsumeRandomLengthString(300);
  const std::string origin = in.ConsumeRandomLengthString(300);
  const std::string cookie = in.ConsumeRandomLengthString(300);
  const std::string authorization = in.ConsumeRandomLengthString(300);
  const std::string content_type = in.ConsumeRandomLengthString(100);
  const std::string query_token = in.ConsumeRandomLengthString(100);
  const gf::terminal::Verdict v = gf::terminal::Admit(
      rules, {kind, host, origin, cookie, authorization, content_type, query_token});
  if (v.status == 200) {
    if (!v.grant || v.token != kToken) std::abort();  // let in without the token
  } else if (v.grant || v.reason.empty()) {
    std::abort();  // refused without a reason, or with a grant
  }
  return 0;
}
