// EnumNames: the one table of names of an enum's values, shared by everything that reads or writes
// them as text - the command line, experiment and jobs files, the wire, the database, the terminal
// - so that the legal values are listed once and a bad one is refused wherever it enters.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gf::core {

template <typename E, size_t N>
class EnumNames {
 public:
  using Entry = std::pair<E, std::string_view>;
  constexpr explicit EnumNames(std::array<Entry, N> entries) : entries_(entries) {}

  // The value's name; every value of E is in the table.
  constexpr std::string_view Name(E value) const {
    for (const Entry& e : entries_) {
      if (e.first == value) return e.second;
    }
    return "?";
  }
  constexpr std::optional<E> Parse(std::string_view name) const {
    for (const Entry& e : entries_) {
      if (e.second == name) return e.first;
    }
    return std::nullopt;
  }
  // Every (value, name), in the table's order.
  constexpr const std::array<Entry, N>& entries() const { return entries_; }
  // Every name, in the table's order (for CLI11's IsMember).
  std::vector<std::string> Names() const {
    std::vector<std::string> out;
    for (const Entry& e : entries_) out.emplace_back(e.second);
    return out;
  }
  // "a, b, c": for messages that say what would have been accepted.
  std::string List() const {
    std::string out;
    for (size_t i = 0; i < N; ++i) {
      if (i > 0) out += ", ";
      out += entries_[i].second;
    }
    return out;
  }

 private:
  std::array<Entry, N> entries_;
};

}  // namespace gf::core
