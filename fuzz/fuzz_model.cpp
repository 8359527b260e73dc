// Fuzz target: GP model files (gp::CostModel::load). The payload checksum in the JSON header is
// re-stamped over the mutated payload, so that mutations reach the checks and the model
// construction behind it (inputs whose line 2 is not a JSON object are read as they are).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>

#include "FuzzInput.h"
#include "ompl_deform/gp/CostModel.h"

namespace {

/** FNV-1a over 64-bit words from the file format's offset basis (docs/gp-model-format.md). */
std::string payloadChecksum(const char* bytes, std::size_t words) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < words; ++i) {
    std::uint64_t w;
    std::memcpy(&w, bytes + 8 * i, 8);
    h ^= w;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string restamp(const std::string& text) {
  const std::size_t a = text.find('\n');
  if (a == std::string::npos) return text;
  const std::size_t b = text.find('\n', a + 1);
  if (b == std::string::npos) return text;
  nlohmann::json h = nlohmann::json::parse(text.substr(a + 1, b - a - 1), nullptr, false);
  if (h.is_discarded() || !h.is_object()) return text;
  std::size_t payload = text.size() - (b + 1);
  const char* end = "\nend\n";
  if (payload >= 5 && text.compare(text.size() - 5, 5, end) == 0) payload -= 5;
  h["payload_checksum"] = payloadChecksum(text.data() + b + 1, payload / 8);
  return text.substr(0, a + 1) + h.dump() + text.substr(b);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = ompl_deform::fuzz::writeInput(
      restamp(std::string(reinterpret_cast<const char*>(data), size)), "input.gpm");
  ompl_deform::fuzz::expectCleanResult([&] { ompl_deform::gp::CostModel::read(path); });
  return 0;
}
