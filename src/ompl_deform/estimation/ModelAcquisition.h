#pragma once
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ompl_deform/estimation/DepthImage.h"
#include "ompl_deform/fem/SurfaceMesh.h"
#include "ompl_deform/fem/TetMesh.h"
#include "ompl_deform/fem/VoxelMesher.h"

namespace ompl_deform::estimation {

/** \brief Model acquisition of thesis 4.1.2: depth scans of an object standing on a table,
    taken from known but noisy camera poses, to a tet mesh.

    0. Each scan's pose is corrected so that the support plane it sees (a least-squares
       plane through its points near z = tableZ) lies on z = tableZ.
    1. Each scan is triangulated by joining neighbouring pixels whose points lie closer than
       maxEdge (thesis 10 cm); pixels on or below the support plane (the table) and pixels
       in no triangle (isolated "flying" pixels at depth jumps) are dropped.
    2. The scans are registered in turn with Trimmed ICP (trimRatio): scan k is aligned
       to the points of scans 0..k-1, which corrects the noise of its pose (scan 0 is the
       reference).
    3. The registered scans are fused on a voxel grid (cell size cellSize) standing on the
       support plane: a cell is outside if some scan sees through it (its centre lies more
       than truncation in front of the observed depth, lies in front of or near a pixel
       that sees the table, or projects onto pixels that saw nothing), otherwise its sign is that of
   the mean signed distance of the scans that observe it within truncation (Curless and Levoy 1996);
   cells that some scan sees hidden behind the surface and none sees through, such as the bottom
   resting on the table, are inside: the support plane closes the model. Cells no scan has in view
       are outside.
    4. The boundary of the inside cells is a closed surface that the fem::VoxelMesher turns
       into the tet mesh (largest component only). */
class ModelAcquisition {
 public:
  /** \brief Parameters. */
  struct Options {
    /** \brief Longest triangle edge of the scan triangulation (m). */
    double maxEdge = 0.1;
    /** \brief Trimmed ICP: fraction of the pairs kept (thesis: 50 %). Enough for pose errors
        of a few mm and 0.01 rad; for errors of degrees on a box, 50 % keeps mostly the top
        face and leaves the yaw free (a 3 degree error is corrected only to 2.6 degrees),
        while 0.8 corrects it to about 0.5 degrees. */
    double trimRatio = 0.5;
    /** \brief Trimmed ICP: most iterations per scan. */
    int icpIterations = 200;
    /** \brief Register the scans (false: trust the poses). */
    bool registerScans = true;
    /** \brief Height of the support plane z = tableZ in the world frame (m). */
    double tableZ = 0;
    /** \brief The support plane is fitted to the points within tableBand of z = tableZ and
        moved onto it, which corrects each scan's tilt and height (m). */
    double tableBand = 0.03;
    /** \brief Points below tableZ + tableMargin belong to the table and are dropped (m). */
    double tableMargin = 0.005;
    /** \brief Voxel edge of the fusion grid and of the tet mesh (m). */
    double cellSize = 0.01;
    /** \brief Truncation distance of the signed-distance fusion (m). */
    double truncation = 0.02;
    /** \brief Boundary smoothing passes of the VoxelMesher (0: blocky). */
    int smoothingIterations = 0;
  };
  /** \brief What happened to one scan. */
  struct ScanReport {
    /** \brief Points kept after the table and flying pixels are dropped. */
    int points = 0;
    /** \brief Triangles of its triangulation. */
    int triangles = 0;
    /** \brief Rigid correction applied to the scan's reported pose by the support-plane fit
        and the registration (world frame): the corrected pose is correction * pose. */
    Eigen::Isometry3d correction = Eigen::Isometry3d::Identity();
    /** \brief Trimmed mean squared distance after registration (m^2; 0 for scan 0). */
    double icpMse = 0;
    /** \brief ICP iterations. */
    int icpIterations = 0;
  };
  /** \brief Result of acquire(). */
  struct Result {
    /** \brief The tet mesh. */
    fem::TetMeshConstPtr mesh;
    /** \brief The registered scan triangulations, merged (world frame). */
    fem::SurfaceMesh scanSurface;
    /** \brief The closed boundary of the fused voxels that was meshed. */
    fem::SurfaceMesh closedSurface;
    /** \brief Per-scan report. */
    std::vector<ScanReport> scans;
    /** \brief The voxel mesher's report. */
    fem::VoxelMeshReport voxels;
  };
  /** \brief A simulated scanning session (DepthCamera) for tests and `acquire --simulate`. */
  struct ScanSetup {
    /** \brief Cameras on a ring around the object, looking at its centre. */
    int views = 8;
    /** \brief Horizontal distance of the ring from the object's centre (m). */
    double radius = 0.6;
    /** \brief Height of the ring above the object's centre (m). */
    double height = 0.45;
    /** \brief Add a view from straight above (at radius + height). */
    bool topView = true;
    /** \brief Render a 2 m table square (5 cm tiles) at z = tableZ as well (real scans see the
     * table). */
    bool table = true;
    /** \brief Height of that table (m). */
    double tableZ = 0;
    /** \brief Intrinsics and depth noise of the cameras. */
    DepthCamera::Options camera = defaultCamera();
    /** \brief Pose noise: sigma of the translation (m, per axis) and rotation (rad, per axis)
        of the reported camera poses. */
    double poseSigmaTranslation = 0.005, poseSigmaRotation = 0.01;
    /** \brief Seed of the pose noise (the depth noise uses camera.seed + view). */
    std::uint64_t seed = 1;
    /** \brief A 320 x 240 camera with focal length 300 pixels. */
    static DepthCamera::Options defaultCamera();
  };
  /** \brief Called with (stage, done, total) as the work proceeds. */
  using Progress = std::function<void(const std::string&, int, int)>;

  /** \brief Acquisition with \p options; throws EstimationError if they are invalid. */
  explicit ModelAcquisition(const Options& options);
  /** \brief Acquisition with default options. */
  ModelAcquisition() : ModelAcquisition(Options()) {}
  /** \brief The options. */
  const Options& options() const { return options_; }

  /** \brief Tet mesh from \p scans; throws EstimationError naming the scan (its source) if it
      keeps fewer than three points, or if nothing is left inside. */
  Result acquire(const std::vector<DepthImage>& scans, const Progress& progress = nullptr) const;

  /** \brief Triangulation of \p image in the world frame: the two triangles of every 2 x 2
      block of valid pixels whose edges are all shorter than \p maxEdge, facing the camera.
      Pixels with a world z below \p minZ count as invalid. */
  static fem::SurfaceMesh triangulate(const DepthImage& image, double maxEdge,
                                      double minZ = -INFINITY);
  /** \brief Depth images of \p object rendered from the true camera poses of \p setup, each
      tagged with a noisy pose (as a real robot would report it); the true poses go to
      \p truePoses if given. */
  static std::vector<DepthImage> simulateScans(const fem::SurfaceMesh& object,
                                               const ScanSetup& setup,
                                               std::vector<Eigen::Isometry3d>* truePoses = nullptr);

 private:
  Options options_;
};

}  // namespace ompl_deform::estimation
