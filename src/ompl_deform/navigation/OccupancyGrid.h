#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace ompl_deform::navigation {

/** \brief A 2D occupancy grid map (thesis 6.3, Figure 6.9c) in the format of ROS's map_server:
    a YAML file (image, resolution, origin [x, y, yaw], occupied_thresh, free_thresh, negate,
    mode trinary) next to a PGM image (P5 binary or P2 ASCII, maxval up to 65535).

    Cell (ix, iy) covers [ix, ix + 1) x [iy, iy + 1) times the resolution in the map frame,
    whose origin and yaw in the world are `origin`; iy = 0 is the bottom row, i.e. the last
    row of the image (as map_server reads it). A pixel of value v (maxval m) has occupancy
    p = (m - v) / m, or v / m with negate; p > occupied_thresh is Occupied, p < free_thresh
    Free, anything else Unknown. Planning treats Unknown as Occupied. */
class OccupancyGrid {
 public:
  /** \brief The three states of a cell (values as in ROS's nav_msgs/OccupancyGrid). */
  enum class Cell : std::int8_t { Free = 0, Occupied = 100, Unknown = -1 };

  /** \brief An empty (0 x 0) map. */
  OccupancyGrid() = default;
  /** \brief A \p width x \p height map of cells of side \p resolution (> 0) m, every cell
      \p fill, with the map frame at world (\p origin.x, \p origin.y) rotated by \p origin.z
      (yaw, rad); throws NavigationError for a bad resolution or size. */
  OccupancyGrid(unsigned width, unsigned height, double resolution,
                const Eigen::Vector3d& origin = Eigen::Vector3d::Zero(), Cell fill = Cell::Free);

  /** \brief Read the map_server YAML file \p yamlPath and the image it names (relative to the
      YAML's folder). Errors (NavigationError) name the file and field: missing or unreadable
      image, wrong PGM magic, image size that does not match its header, thresholds outside
      [0, 1] or free_thresh >= occupied_thresh, resolution <= 0, a mode other than trinary,
      unknown or repeated keys. */
  static OccupancyGrid read(const std::string& yamlPath);
  /** \brief Write the map to \p yamlPath and a binary PGM \p imagePath (default: the YAML
      path with extension .pgm; the YAML names it relative to its folder when they share
      it), each atomically (a failure leaves no half file; the image is written first).
      Occupied cells are written as 0, free as 254, unknown as 205 (map_saver's values), or
      other values if this map's thresholds and negate flag need them; throws NavigationError
      if the thresholds leave no value for a class present in the map. */
  void write(const std::string& yamlPath, const std::string& imagePath = "") const;
  /** \brief Read a PGM image (P5 or P2) \p path as a map with these settings (checked as
      read() checks them); errors name \p path. */
  static OccupancyGrid fromPgm(const std::string& path, double resolution,
                               const Eigen::Vector3d& origin, double occupiedThresh,
                               double freeThresh, bool negate);

  /** \brief Cells along x. */
  unsigned width() const { return width_; }
  /** \brief Cells along y. */
  unsigned height() const { return height_; }
  /** \brief Side of a cell in m. */
  double resolution() const { return resolution_; }
  /** \brief World x, y and yaw of the map frame (the lower left corner of cell (0, 0)). */
  const Eigen::Vector3d& origin() const { return origin_; }
  /** \brief occupied_thresh. */
  double occupiedThresh() const { return occupiedThresh_; }
  /** \brief free_thresh. */
  double freeThresh() const { return freeThresh_; }
  /** \brief negate. */
  bool negate() const { return negate_; }
  /** \brief Set the thresholds used when saving: 0 <= free < occupied <= 1, else throws
      NavigationError. */
  void setThresholds(double occupiedThresh, double freeThresh);
  /** \brief Set the negate flag used when saving. */
  void setNegate(bool negate) { negate_ = negate; }

  /** \brief True if (ix, iy) is a cell of the map. */
  bool inside(long ix, long iy) const {
    return ix >= 0 && iy >= 0 && ix < static_cast<long>(width_) && iy < static_cast<long>(height_);
  }
  /** \brief State of cell (ix, iy) (must be inside()). */
  Cell at(unsigned ix, unsigned iy) const { return cells_[index(ix, iy)]; }
  /** \brief Set cell (ix, iy) (must be inside()). */
  void set(unsigned ix, unsigned iy, Cell c) { cells_[index(ix, iy)] = c; }
  /** \brief True if (ix, iy) is inside and Free. */
  bool isFree(long ix, long iy) const {
    return inside(ix, iy) && cells_[index(ix, iy)] == Cell::Free;
  }
  /** \brief Row-major index of (ix, iy): iy * width + ix. */
  std::size_t index(unsigned ix, unsigned iy) const {
    return static_cast<std::size_t>(iy) * width_ + ix;
  }
  /** \brief All cells, row-major from the bottom row. */
  const std::vector<Cell>& cells() const { return cells_; }
  /** \brief World position of the centre of cell (ix, iy). */
  Eigen::Vector2d cellCentre(unsigned ix, unsigned iy) const;
  /** \brief The cell holding world point \p p; false (and \p ix, \p iy untouched) outside
      the map. */
  bool cellOf(const Eigen::Vector2d& p, long& ix, long& iy) const;
  /** \brief True if world point \p p lies in a Free cell. */
  bool isFreeAt(const Eigen::Vector2d& p) const;
  /** \brief World position of map-frame point \p local (m). */
  Eigen::Vector2d toWorld(const Eigen::Vector2d& local) const;
  /** \brief Map-frame position of world point \p world. */
  Eigen::Vector2d toMap(const Eigen::Vector2d& world) const;
  /** \brief Set every cell whose centre lies in the map-frame rectangle [\p lo, \p hi] (m)
      to \p c (for maps built in code). */
  void fillRectangle(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, Cell c);

  /** \brief Distance in m from every cell's centre to the nearest centre of an Occupied or
      Unknown cell (exact Euclidean distance transform; infinity if there is none), indexed
      like cells(). */
  std::vector<double> distanceToObstacles() const;
  /** \brief The map with every cell Occupied whose centre lies closer than \p radius +
      sqrt(2) resolution to the centre of an Occupied or Unknown cell (by
      distanceToObstacles()), Unknown cells Occupied: a disc robot of \p radius whose centre
      stays on straight segments between the centres of free cells that are 4-neighbors
      (or 8-neighbors with both 4-neighbors free) touches no Occupied or Unknown cell of
      this map. Throws NavigationError for a negative radius. */
  OccupancyGrid inflated(double radius) const;

 private:
  unsigned width_ = 0, height_ = 0;
  double resolution_ = 0.05;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double occupiedThresh_ = 0.65, freeThresh_ = 0.196;
  bool negate_ = false;
  std::vector<Cell> cells_;
};

/** \brief Shared pointer to an occupancy grid. */
using OccupancyGridPtr = std::shared_ptr<OccupancyGrid>;
/** \brief Shared pointer to a constant occupancy grid. */
using OccupancyGridConstPtr = std::shared_ptr<const OccupancyGrid>;

}  // namespace ompl_deform::navigation
