#include <fstream>
#include <sstream>

#include <security/pem_files.h>

#include <core/replace_file.h>

namespace gf::security {

core::Status WriteKeyFile(const std::string& path, const std::string& pem) {
  return core::ReplaceFile(path, pem, 0600);
}

core::Status WriteCertificateFile(const std::string& path, const std::string& pem) {
  return core::ReplaceFile(path, pem, 0644);
}

core::Result<std::string> ReadPemFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return core::Status::Error("cannot read " + path);
  std::stringstream text;
  text << in.rdbuf();
  if (text.str().find("-----BEGIN ") == std::string::npos)
    return core::Status::Error(path + " is not a PEM file");
  return text.str();
}

}  // namespace gf::security
