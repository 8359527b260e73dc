#pragma once
#include "ompl_deform/fem/SimulationScene.h"

namespace ompl_deform::cost {

/** \brief The ObjectLibrary as the fem::SceneObjectSource of fem::SimulationScene::read:
    `mesh.object` names a built-in object, a surface `mesh.file` is voxel-meshed and anchored
    (tolerance 0.02 of the object's height). */
class ObjectSceneSource : public fem::SceneObjectSource {
 public:
  /** \brief ObjectLibrary::make(\p name); the summary names the object, its description and
      its anchoring. */
  fem::SceneObject object(const std::string& name) const override;
  /** \brief ObjectLibrary::fromFile with \p anchor "none", "bottom" or "top". */
  fem::SceneObject fromFile(const std::string& path, const fem::Material& material,
                            const std::string& anchor, int voxelCells) const override;
};

}  // namespace ompl_deform::cost
