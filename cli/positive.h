// A CLI11 check for options that must be positive numbers, with a message a person can read
// (CLI::PositiveNumber prints the whole range up to DBL_MAX, digit by digit).
#pragma once

#include <cmath>
#include <string>

#include <CLI/CLI.hpp>

namespace gf::cli {

inline const CLI::Validator kPositive(
    [](std::string& text) -> std::string {
      double value = 0.0;
      if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value) || value <= 0.0) {
        return "must be a positive number, got " + text;
      }
      return {};
    },
    "POSITIVE");

}  // namespace gf::cli
