// Access tokens of the operator terminal: random secrets a page or the text client presents to be
// let in (terminal/access.h). A token is 32 lowercase hex digits (128 bits from the kernel's
// random source, getrandom(2)); tokens are compared in constant time, so the time a refusal takes
// says nothing about how much of a guess was right.
#pragma once

#include <string>
#include <string_view>

#include <core/status.h>

namespace gf::terminal {

// A fresh token; fails only when the kernel gives no random bytes.
core::Result<std::string> NewAccessToken();

// Whether `given` equals `expected`, in time that depends on their lengths only.
bool SameToken(std::string_view given, std::string_view expected);

}  // namespace gf::terminal
