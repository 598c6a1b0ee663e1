// Reading and writing the PEM files of security/: keys only for their owner (mode 0600, written
// to a new file and renamed into place, so no moment exists where others could read one),
// certificates for anyone (0644).
#pragma once

#include <string>

#include <core/status.h>

namespace gf::security {

core::Status WriteKeyFile(const std::string& path, const std::string& pem);
core::Status WriteCertificateFile(const std::string& path, const std::string& pem);
core::Result<std::string> ReadPemFile(const std::string& path);

}  // namespace gf::security
