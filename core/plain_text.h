// What the fleet takes from outside as names and documents, checked the same way everywhere:
// - IsPlainName: names given on a command line or in a URL (operator names, tokens, request and
//   robot ids, filters): ASCII letters, digits and - _ . (and / where allowed), never altered -
//   a value that is not plain is refused, not stripped into another one;
// - JsonNestingDepth: how deeply a JSON text nests, counted without parsing it, so that a
//   document too deep for the recursive parsers and printers (a stack overflow at 200,000
//   levels) is refused before any of them sees it.
#pragma once

#include <cstddef>
#include <string_view>

namespace gf::core {

// Whether `text` is 1 to `max_chars` characters of [A-Za-z0-9-_.], and / when `slash`.
bool IsPlainName(std::string_view text, size_t max_chars, bool slash);

// The deepest nesting of arrays and objects in `text`, outside strings (escapes included), or
// the first depth past `limit` (counting stops there); an unbalanced closer counts as nothing.
int JsonNestingDepth(std::string_view text, int limit);

}  // namespace gf::core
