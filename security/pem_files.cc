#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <security/pem_files.h>

namespace gf::security {
namespace {

core::Status WriteWithMode(const std::string& path, const std::string& text, mode_t mode) {
  const std::string temp = path + ".new";
  unlink(temp.c_str());
  const int fd = open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, mode);
  if (fd < 0) return core::Status::Error("cannot write " + temp + ": " + std::strerror(errno));
  const bool written = fchmod(fd, mode) == 0 &&
                       write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  const bool closed = close(fd) == 0;
  if (!written || !closed || rename(temp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    unlink(temp.c_str());
    return core::Status::Error("cannot write " + path + ": " + why);
  }
  return core::Status::Ok();
}

}  // namespace

core::Status WriteKeyFile(const std::string& path, const std::string& pem) {
  return WriteWithMode(path, pem, 0600);
}

core::Status WriteCertificateFile(const std::string& path, const std::string& pem) {
  return WriteWithMode(path, pem, 0644);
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
