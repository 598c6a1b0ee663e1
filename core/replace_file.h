// ReplaceFile: writes a file whole, so that no reader ever sees part of it and no moment exists
// where it is open to more than `mode` allows: a new file beside it (created exclusively with
// `mode`, never through a symbolic link), written, then renamed over `path`. For what only its
// owner may read (keys, access tokens: 0600) as much as for what anyone may (0644).
#pragma once

#include <string>

#include <core/status.h>

namespace gf::core {

Status ReplaceFile(const std::string& path, const std::string& text, unsigned mode);

}  // namespace gf::core
