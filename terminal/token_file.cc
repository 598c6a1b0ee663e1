#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <sys/stat.h>
#include <unistd.h>

#include <core/replace_file.h>
#include <terminal/token_file.h>

namespace gf::terminal {
namespace {

std::string Folder() {
  if (const char* run = std::getenv("XDG_RUNTIME_DIR"); run != nullptr && *run == '/') {
    struct stat st {};
    if (stat(run, &st) == 0 && S_ISDIR(st.st_mode)) return std::string(run) + "/guidefleet";
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home == '/') {
    return std::string(home) + "/.local/state/guidefleet";
  }
  return "/tmp/guidefleet-" + std::to_string(getuid());
}

// mkdir -p with 0700 for the folders it makes.
core::Status MakeFolders(const std::string& path) {
  for (size_t at = 1; at <= path.size(); ++at) {
    if (at != path.size() && path[at] != '/') continue;
    const std::string prefix = path.substr(0, at);
    if (mkdir(prefix.c_str(), 0700) != 0 && errno != EEXIST) {
      return core::Status::Error("cannot make folder " + prefix + ": " + std::strerror(errno));
    }
  }
  return core::Status::Ok();
}

std::string Parent(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos || slash == 0 ? std::string(slash == 0 ? "/" : ".")
                                                  : path.substr(0, slash);
}

}  // namespace

std::string DefaultTokenFile(uint16_t port) {
  return Folder() + "/terminal-" + std::to_string(port) + ".json";
}

core::Status WriteTokenFile(const std::string& path, const std::string& url,
                            const std::vector<std::pair<std::string, Grant>>& tokens) {
  if (core::Status s = MakeFolders(Parent(path)); !s.ok()) return s;
  nlohmann::json doc = {{"url", url}, {"tokens", nlohmann::json::array()}};
  for (const auto& [token, grant] : tokens) {
    doc["tokens"].push_back(
        {{"operator", grant.operator_id}, {"answers", grant.answers}, {"token", token}});
  }
  return core::ReplaceFile(path, doc.dump(2) + "\n", 0600);
}

core::Result<std::string> ReadTokenFile(const std::string& path, const std::string& operator_id) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) {
    return core::Status::Error("no token file " + path +
                               " (is the orchestrator running on this machine and port? or give "
                               "--token)");
  }
  if ((st.st_mode & 077) != 0 || st.st_uid != getuid()) {
    return core::Status::Error("the token file " + path +
                               " is open to other users or not yours; refusing to use it");
  }
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json doc = nlohmann::json::parse(text.str(), nullptr, false);
  if (!doc.is_object() || !doc.contains("tokens") || !doc["tokens"].is_array()) {
    return core::Status::Error(path + " is not a guidefleet token file");
  }
  const nlohmann::json* first = nullptr;
  const nlohmann::json* first_answering = nullptr;
  for (const nlohmann::json& t : doc["tokens"]) {
    if (!t.is_object() || !t.contains("token") || !t["token"].is_string() ||
        !t.contains("operator") || !t["operator"].is_string()) {
      return core::Status::Error(path + " is not a guidefleet token file");
    }
    if (!operator_id.empty() && t["operator"] == operator_id) return t["token"].get<std::string>();
    if (first == nullptr) first = &t;
    if (first_answering == nullptr && t.value("answers", false)) first_answering = &t;
  }
  if (!operator_id.empty()) {
    return core::Status::Error("no operator '" + operator_id + "' in " + path);
  }
  const nlohmann::json* chosen = first_answering != nullptr ? first_answering : first;
  if (chosen == nullptr) return core::Status::Error(path + " holds no token");
  return (*chosen)["token"].get<std::string>();
}

}  // namespace gf::terminal
