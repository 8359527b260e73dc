// Fuzz target: GP model files (gp::CostModel::read). The checksums are re-stamped over the
// mutated input, so that mutations reach the checks and the model construction behind them:
// the payload checksum in the JSON header (line 2) and, from version 4, the header checksum of
// line 3 (inputs whose line 2 is not a JSON object are read as they are).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>

#include "FuzzInput.h"
#include "ompl_deform/gp/CostModel.h"
#include "ompl_deform/util/Checksum.h"

namespace {

namespace util = ompl_deform::util;

/** The payload checksum of a model file of \p version (docs/gp-model-format.md): before
    version 4 FNV-1a over 64-bit words from the legacy start value, then bytewise FNV-1a. */
std::string payloadChecksum(int version, const char* bytes, std::size_t words) {
  if (version >= 4) return util::toHex(util::fnv1a64(bytes, 8 * words));
  std::uint64_t h = util::kLegacyFnvBasis;
  for (std::size_t i = 0; i < words; ++i) {
    std::uint64_t w;
    std::memcpy(&w, bytes + 8 * i, 8);
    h = util::fnv1a64Step(h, w);
  }
  return util::toHex(h);
}

std::string restamp(const std::string& text) {
  const std::size_t a = text.find('\n');
  if (a == std::string::npos) return text;
  const std::size_t b = text.find('\n', a + 1);
  if (b == std::string::npos) return text;
  int version = 0;
  if (std::sscanf(text.c_str(), "%*s %d", &version) != 1) return text;
  nlohmann::json h = nlohmann::json::parse(text.substr(a + 1, b - a - 1), nullptr, false);
  if (h.is_discarded() || !h.is_object()) return text;
  std::size_t start = b + 1;  // the payload's first byte
  if (version >= 4) {
    const std::size_t c = text.find('\n', b + 1);
    if (c == std::string::npos) return text;
    start = c + 1;
  }
  std::size_t payload = text.size() - start;
  const char* end = "\nend\n";
  if (payload >= 5 && text.compare(text.size() - 5, 5, end) == 0) payload -= 5;
  h["payload_checksum"] = payloadChecksum(version, text.data() + start, payload / 8);
  const std::string head = text.substr(0, a + 1) + h.dump() + "\n";
  if (version < 4) return head + text.substr(b + 1);
  return head + "header_checksum " + util::toHex(util::fnv1a64(head.data(), head.size())) + "\n" +
         text.substr(start);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = ompl_deform::fuzz::writeInput(
      restamp(std::string(reinterpret_cast<const char*>(data), size)), "input.gpm");
  ompl_deform::fuzz::expectCleanResult([&] { ompl_deform::gp::CostModel::read(path); });
  return 0;
}
