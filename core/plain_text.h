// What the fleet takes from outside as names and documents, checked the same way everywhere:
// - IsPlainName: names given on a command line or in a URL (operator names, tokens, request and
//   robot ids, filters): ASCII letters, digits and - _ . (and / where allowed), never altered -
//   a value that is not plain is refused, not stripped into another one;
// - JsonNestingDepth: how deeply a JSON text nests, counted without parsing it, so that a
//   document too deep for the recursive parsers and printers (a stack overflow at 200,000
//   levels) is refused before any of them sees it;
// - PercentEncoded / PercentDecoded: a value in a URL's query (RFC 3986), so that any id travels
//   in one and arrives as it was.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace gf::core {

// Whether `text` is 1 to `max_chars` characters of [A-Za-z0-9-_.], and / when `slash`.
bool IsPlainName(std::string_view text, size_t max_chars, bool slash);

// Whether `text` holds a control character (below 0x20, or 0x7F): in an id, a newline or an
// escape sequence would forge lines in logs and terminals.
bool HasControlCharacter(std::string_view text);

// The deepest nesting of arrays and objects in `text`, outside strings (escapes included), or
// the first depth past `limit` (counting stops there); an unbalanced closer counts as nothing.
int JsonNestingDepth(std::string_view text, int limit);

// `text` with every byte but A-Z a-z 0-9 - _ . ~ written %XX.
std::string PercentEncoded(std::string_view text);
// `text` with every %XX turned into its byte; a % not followed by two hex digits stays as it is.
std::string PercentDecoded(std::string_view text);

}  // namespace gf::core
