#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

namespace ompl_deform::estimation {

/** \brief One probing observation z_t = (P_t, c_t, f_t) of thesis 4.1.3: the observed points
    of the deformed surface, the contact point and the force applied there (N, pointing into
    the object), all in the frame of the object's rest mesh (metres). */
struct Sample {
  /** \brief Observed surface points P_t. */
  std::vector<Eigen::Vector3d> points;
  /** \brief Contact point c_t. */
  Eigen::Vector3d contact = Eigen::Vector3d::Zero();
  /** \brief Force f_t acting on the object at the contact point. */
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  /** \brief Name of the record in error messages, e.g. "samples.txt:12 (sample 3)". */
  std::string name = "sample";
};

}  // namespace ompl_deform::estimation
