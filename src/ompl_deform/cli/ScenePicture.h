#pragma once
#include <Eigen/Core>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "ompl_deform/navigation/OccupancyGrid.h"
#include "ompl_deform/planning/Scene.h"

namespace ompl_deform::cli {

/** \brief A top view (xy) of a planning scene as SVG: bounds, rigid obstacles (grey),
    deformables (their rest surface, blue, with the dashed bounding circle of their cost model),
    an optional roadmap (thin lines), paths with a legend, start and goal. */
class ScenePicture {
 public:
  /** \brief Picture of \p scene; \p pixelsPerMetre sets the scale. */
  explicit ScenePicture(const planning::Scene& scene, double pixelsPerMetre = 150);
  /** \brief Draw the roadmap edges (world xy of their end points; at most 4,000 of them, evenly
      thinned, with the total in the legend). */
  void setRoadmap(std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> edges);
  /** \brief Draw \p map under the scene: occupied cells dark grey, unknown light grey. */
  void setMap(const navigation::OccupancyGrid& map);
  /** \brief Draw \p deformables too (e.g. the same objects in another placement), with the
      bounding radius \p radius each. */
  void addDeformables(const std::vector<planning::DeformableInstance>& deformables, double radius);
  /** \brief Bounding radius to draw around deformable \p index (0: none). */
  void setBoundingRadius(std::size_t index, double radius);
  /** \brief Add a path (world points) with a legend \p label and a CSS colour. An empty path is
      listed in the legend as "no solution". */
  void addPath(const std::string& label, const std::string& colour,
               std::vector<Eigen::Vector3d> points);
  /** \brief Add line segments (world xy end points, e.g. laser beams) in a CSS colour and
      stroke width in pixels, with one legend entry \p label (none if empty). */
  void addSegments(const std::string& label, const std::string& colour,
                   std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments,
                   double width = 1.0);
  /** \brief The SVG document. */
  std::string svg() const;
  /** \brief Write the SVG to \p path atomically (errors name the file). */
  void write(const std::string& path) const;

 private:
  struct Path {
    std::string label, colour;
    std::vector<Eigen::Vector3d> points;
  };
  planning::Scene scene_;
  double scale_;
  std::vector<double> radii_;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> roadmap_;
  std::size_t roadmapTotal_ = 0;
  std::vector<Path> paths_;
  struct Segments {
    std::string label, colour;
    std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> lines;
    double width = 1;
  };
  std::vector<Segments> segments_;
  std::vector<std::pair<std::array<Eigen::Vector2d, 4>, bool>> mapRuns_;  // (corners, occupied)
};

}  // namespace ompl_deform::cli
