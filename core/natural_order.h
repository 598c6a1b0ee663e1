// Natural order for names that carry numbers: digit runs compare as numbers ("r2" < "r10",
// "paper-s2" < "paper-s10", "lab-2/r3" < "lab-10/r1"), the rest as text. Robot ids, scene names
// and scene files are listed in it everywhere a person reads them.
#pragma once

#include <string_view>

namespace gf::core {

// Strict weak order: names equal up to leading zeros in their numbers ("r9" and "r09") compare in
// a fixed text order.
bool NaturalLess(std::string_view a, std::string_view b);

}  // namespace gf::core
