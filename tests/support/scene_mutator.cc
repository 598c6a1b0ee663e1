#include "scene_mutator.h"

#include <vector>

#include <nlohmann/json.hpp>

#include <core/random.h>

namespace gf::testing {
namespace {

using nlohmann::ordered_json;

std::string MutateBytes(std::string text, core::Rng& rng) {
  const size_t n = text.size();
  switch (rng.Below(6)) {
    case 0:  // flip a byte
      text[rng.Below(n)] = static_cast<char>(rng.Below(256));
      break;
    case 1: {  // cut a range
      const size_t at = rng.Below(n);
      text.erase(at, rng.Below(200));
      break;
    }
    case 2: {  // duplicate a range
      const size_t at = rng.Below(n);
      text.insert(rng.Below(n), text.substr(at, rng.Below(300)));
      break;
    }
    case 3: {  // junk
      static const std::string kJunk[] = {"{",        "}",    "[",     "]",
                                          ",",        ":",    "\"",    "\\",
                                          "NaN",      "-",    "1e999", std::string(1, '\0'),
                                          "\xff\xfe", "null", "\n"};
      text.insert(rng.Below(n), kJunk[rng.Below(std::size(kJunk))]);
      break;
    }
    case 4:  // truncate
      text.resize(rng.Below(n));
      break;
    default:  // several flips
      for (int i = 0; i < 8; ++i) text[rng.Below(n)] = static_cast<char>(rng.Below(256));
  }
  return text;
}

ordered_json RandomValue(core::Rng& rng) {
  switch (rng.Below(10)) {
    case 0:
      return nullptr;
    case 1:
      return true;
    case 2:
      return "text";
    case 3:
      return -1.0;
    case 4:
      return 0;
    case 5:
      return 1e308;
    case 6:
      return -1e-300;
    case 7:
      return ordered_json::array({1, 2, 3});
    case 8:
      return ordered_json::object({{"x", 1}});
    default:
      return rng.Uniform(-3.0, 3.0);
  }
}

// Every node of the document, as pointers into it.
void Collect(ordered_json& node, std::vector<ordered_json*>& out) {
  out.push_back(&node);
  if (node.is_object() || node.is_array()) {
    for (auto& child : node) Collect(child, out);
  }
}

std::string MutateStructure(const std::string& text, core::Rng& rng) {
  ordered_json doc = ordered_json::parse(text);
  std::vector<ordered_json*> nodes;
  Collect(doc, nodes);
  ordered_json& target = *nodes[rng.Below(nodes.size())];
  switch (rng.Below(5)) {
    case 0:  // replace any node by any value
      target = RandomValue(rng);
      break;
    case 1:  // delete a field of an object
      if (target.is_object() && !target.empty()) {
        auto it = target.begin();
        std::advance(it, static_cast<long>(rng.Below(target.size())));
        target.erase(it.key());
      }
      break;
    case 2:  // an unknown field
      if (target.is_object())
        target["unexpected_" + std::to_string(rng.Below(100))] = RandomValue(rng);
      break;
    case 3: {  // one object onto another
      auto& objects = doc["objects"];
      if (objects.is_array() && objects.size() >= 2) {
        const size_t a = rng.Below(objects.size()), b = rng.Below(objects.size());
        objects[a]["x"] = objects[b]["x"];
        objects[a]["y"] = objects[b]["y"];
      }
      break;
    }
    default:  // a number nudged by up to 10 cm, which may create overlaps or leave the shelf
      if (target.is_number()) target = target.get<double>() + rng.Uniform(-0.1, 0.1);
  }
  return doc.dump(rng.Below(2) ? 2 : -1);
}

}  // namespace

std::string MutateScene(const std::string& valid_json, uint64_t seed) {
  core::Rng rng(seed);
  std::string text = valid_json;
  const int rounds = 1 + static_cast<int>(rng.Below(3));
  for (int i = 0; i < rounds; ++i) {
    if (!text.empty() && ordered_json::accept(text) && rng.Below(2) == 0) {
      text = MutateStructure(text, rng);
    } else if (!text.empty()) {
      text = MutateBytes(text, rng);
    }
  }
  return text;
}

}  // namespace gf::testing
