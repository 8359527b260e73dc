// Fuzz target: TetGen .node/.ele pairs (fem::TetGenReader). The input is the .node text, a
// line "@ele", then the .ele text (no such line: all of it is the .node file, the .ele empty).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "FuzzInput.h"
#include "ompl_deform/fem/TetGenReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto [node, ele] = ompl_deform::fuzz::splitInput(
      std::string_view(reinterpret_cast<const char*>(data), size), "\n@ele\n");
  ompl_deform::fuzz::writeInput(node, "input.node");
  const std::string base = ompl_deform::fuzz::writeInput(ele, "input.ele");
  ompl_deform::fuzz::expectCleanResult([&] { ompl_deform::fem::TetGenReader::read(base); });
  return 0;
}
