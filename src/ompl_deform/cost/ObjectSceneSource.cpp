#include "ompl_deform/cost/ObjectSceneSource.h"

#include <stdexcept>

#include "ompl_deform/cost/ObjectLibrary.h"

namespace ompl_deform::cost {

fem::SceneObject ObjectSceneSource::object(const std::string& name) const {
  DeformableObject obj = ObjectLibrary::make(name);
  std::string summary =
      "object " + obj.name + ": " + obj.description + "\n  anchoring: " + obj.anchoring + "\n";
  return {std::move(obj.mesh), obj.material, std::move(obj.fixedNodes), std::move(summary)};
}

fem::SceneObject ObjectSceneSource::fromFile(const std::string& path, const fem::Material& material,
                                             const std::string& anchor, int voxelCells) const {
  AnchorRule rule = AnchorRule::None;
  if (anchor == "bottom")
    rule = AnchorRule::Bottom;
  else if (anchor == "top")
    rule = AnchorRule::Top;
  else if (anchor != "none")
    throw std::invalid_argument("anchor must be 'none', 'bottom' or 'top', is '" + anchor + "'");
  DeformableObject obj = ObjectLibrary::fromFile(path, material, rule, 0.02, voxelCells);
  return {std::move(obj.mesh), obj.material, std::move(obj.fixedNodes), ""};
}

}  // namespace ompl_deform::cost
