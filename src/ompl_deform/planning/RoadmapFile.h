#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ompl_deform::planning {

/** \brief Contents of a roadmap file (format "ompl_deform_roadmap", version 3), a plain value
    type written and read by DeformationPRMstar::writeRoadmap / readRoadmap.

    Text format, one record a line, reals as C99 hex floats (exact round trip):
    \code
    ompl_deform_roadmap 3
    space <dimension> <reals per state> <state space name>
    costs deformation|generic
    objects <k>
    o <radius> <dim> <12 reals: pose rotation row-major, translation> <name>   (k lines)
    vertices <n>
    edges <m>
    v <real> ...                      (n lines, vertex i is the i-th)
    e <u> <v> <travel> <mean> <std> <travel'> <mean'> <std'>   (m lines)
    checksum <standard FNV-1a 64 of all bytes before this line, 16 hex digits>
    \endcode
    Each edge line holds the costs of the motion u -> v, then (primed) of v -> u: deformation
    costs depend on the direction (Eq. 6.2). "deformation": travel is the distance, mean/std
    the summed deformation mean and standard deviation; "generic": travel is the objective's
    motion cost, mean = std = 0. Version 2 files (the same layout, checksum from a non-standard
    start value) are still read; version 1 files (one direction per edge) are rejected. The object
    lines record the deformable objects the costs were computed with (empty for "generic"), so
    that a loaded roadmap is re-costed when the objects differ. */
struct RoadmapFile {
  /** \brief Format name of the first line. */
  static constexpr const char* formatName = "ompl_deform_roadmap";
  /** \brief Version written (3: standard FNV-1a checksum); 2 is read as well. */
  static constexpr int formatVersion = 3;
  /** \brief Largest roadmap file read, in bytes (1 GiB; about 5 million edges). */
  static constexpr std::uint64_t maxBytes = 1ull << 30;

  /** \brief One edge between vertex indices u and v with its cached costs of u -> v and
      (...Reverse) of v -> u. */
  struct Edge {
    /** \brief Vertex indices. */
    std::size_t u = 0, v = 0;
    /** \brief Travel cost (or generic motion cost) of u -> v. */
    double travel = 0;
    /** \brief Summed deformation mean of u -> v. */
    double mean = 0;
    /** \brief Summed per-object deformation standard deviation of u -> v. */
    double stddev = 0;
    /** \brief Travel cost (or generic motion cost) of v -> u. */
    double travelReverse = 0;
    /** \brief Summed deformation mean of v -> u. */
    double meanReverse = 0;
    /** \brief Summed per-object deformation standard deviation of v -> u. */
    double stddevReverse = 0;
  };

  /** \brief Name of the state space (StateSpace::getName). */
  std::string spaceName;
  /** \brief StateSpace::getDimension. */
  unsigned dimension = 0;
  /** \brief Reals per state (StateSpace::copyToReals). */
  std::size_t realsPerState = 0;
  /** \brief True for deformation costs, false for a generic objective's motion costs. */
  bool deformationCosts = true;
  /** \brief A deformable object the costs were computed with. */
  struct Object {
    /** \brief DeformationCostFunction::name. */
    std::string name;
    /** \brief Bounding radius. */
    double radius = 0;
    /** \brief 2 or 3. */
    int dimension = 2;
    /** \brief Pose: rotation row-major (9), then translation (3). */
    std::vector<double> pose;
  };
  /** \brief Objects of the deformation costs, in the objective's order. */
  std::vector<Object> objects;
  /** \brief Vertex states as reals, realsPerState each. */
  std::vector<std::vector<double>> vertices;
  /** \brief Edges. */
  std::vector<Edge> edges;

  /** \brief Write atomically to \p path (temporary file, then rename); std::runtime_error /
      PlanningError name the file on failure. */
  void write(const std::string& path) const;
  /** \brief Read \p path; PlanningError naming the file (and line) if it is missing, not a
      regular file, larger than maxBytes, truncated, corrupt (checksum), of another format or
      version, or inconsistent (counts larger than the file can hold fail before allocation). */
  static RoadmapFile read(const std::string& path);
};

}  // namespace ompl_deform::planning
