// MutateScene: seeded damage to a valid scene file, for the "never crash, never hang" tests of the
// scene parser and `guidefleet scene check`. Byte-level mutations (flips, cuts, duplications,
// junk, truncation) and structural ones (a field deleted, retyped, set to an extreme value, an
// unknown field, one object moved onto another).
#pragma once

#include <cstdint>
#include <string>

namespace gf::testing {

std::string MutateScene(const std::string& valid_json, uint64_t seed);

}  // namespace gf::testing
