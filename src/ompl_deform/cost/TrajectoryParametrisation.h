#pragma once
#include <Eigen/Core>
#include <vector>

namespace ompl_deform::cost {

/** \brief Parametrisation of straight robot trajectories relative to a deformable object
    (thesis 5.2, Figure 5.1) and its use for planning (thesis 6.1, Eq. 6.2, Figure 6.3).

    A trajectory starts at a point s and heads for a point e, both on a virtual bounding sphere
    (dim 3) or bounding circle (dim 2) of radius r centred at the origin of the object's frame;
    l is the distance travelled from s along the straight chord toward e (0 <= l <= |e - s| for
    trajectories inside the sphere).

    Input vectors (the convention of DataSet):
    - dim 2: x = [theta_s, theta_e, l]; the circle lies in the plane z = planeHeight(), a point
      on it is (r cos theta, r sin theta, planeHeight());
    - dim 3: x = [theta_s, phi_s, theta_e, phi_e, l]; a point is r (cos phi cos theta,
      cos phi sin theta, sin phi).

    theta is the azimuth, normalised to [0, 2 pi); phi the elevation, normalised to
    [-pi/2, pi/2]. At the poles (and for the zero vector) the azimuth is undefined and set to 0.

    This is a small value type; copying it is cheap. */
class TrajectoryParametrisation {
 public:
  /** \brief A world segment clipped with the bounding sphere (dim 3) or circle (dim 2), in
      the parameters of a GP query (thesis Figure 6.3).

      The deformation cost of the segment a -> b is GP(s, e, l1) - GP(s, e, l2) (Eq. 6.2): the
      cost of the whole motion from the sphere entry point s up to the clipped end, minus the
      cost of the motion from s up to the clipped start, which preceding segments already
      account for. When a is outside the sphere, l2 = 0 and the second term is the cost of no
      motion (0). */
  struct Segment {
    /** \brief Entry point of the line a -> b into the sphere (circle), on the sphere; for
        dim 2 its z is planeHeight(). */
    Eigen::Vector3d start = Eigen::Vector3d::Zero();
    /** \brief Exit point of the line a -> b out of the sphere (circle), on the sphere. */
    Eigen::Vector3d end = Eigen::Vector3d::Zero();
    /** \brief Distance from start to the end of the clipped segment (min(b, exit) along the
        line); in [l2, chordLength]. */
    double l1 = 0;
    /** \brief Distance from start to the start of the clipped segment (max(a, entry) along the
        line); 0 when a is outside the sphere. */
    double l2 = 0;
    /** \brief Length |end - start| of the full chord through the sphere. */
    double chordLength = 0;
    /** \brief True if a lies strictly inside the sphere (circle). */
    bool aInside = false;
    /** \brief True if b lies strictly inside the sphere (circle). */
    bool bInside = false;
  };

  /** \brief Parametrisation of dimension \p dim (2 or 3) with bounding radius \p radius > 0
      and, for dim 2, the circle in the plane z = \p planeHeight. Throws CostError
      on a bad dim or radius. */
  explicit TrajectoryParametrisation(int dim = 2, double radius = 1.0, double planeHeight = 0.0);

  /** \brief 2 (circle, wheeled robot) or 3 (sphere, manipulator). */
  int dim() const { return dim_; }
  /** \brief Radius r of the bounding circle or sphere in m. */
  double radius() const { return radius_; }
  /** \brief Height z of the plane of the bounding circle (dim 2 only; ignored for dim 3). */
  double planeHeight() const { return planeHeight_; }
  /** \brief Length of an input vector: 3 (dim 2) or 5 (dim 3). */
  int inputDim() const { return dim_ == 2 ? 3 : 5; }

  /** \brief Unit vector (cos phi cos theta, cos phi sin theta, sin phi); any angles are
      accepted. */
  static Eigen::Vector3d unitVector(double theta, double phi = 0.0);
  /** \brief Azimuth theta in [0, 2 pi) and elevation phi in [-pi/2, pi/2] of the direction of
      \p v (need not be unit). theta = 0 at the poles and for the zero vector. */
  static void anglesOf(const Eigen::Vector3d& v, double& theta, double& phi);
  /** \brief \p theta wrapped into [0, 2 pi). */
  static double normaliseAzimuth(double theta);
  /** \brief Bring any (theta, phi) into the ranges of the convention while keeping the
      direction: an elevation past a pole folds back and turns the azimuth by pi. Unlike
      anglesOf, the azimuth is kept (normalised) at the poles. */
  static void normaliseAngles(double& theta, double& phi);

  /** \brief Point on the bounding circle (dim 2: (r cos theta, r sin theta, planeHeight()),
      \p phi ignored) or sphere (dim 3: r unitVector(theta, phi)). */
  Eigen::Vector3d point(double theta, double phi = 0.0) const;
  /** \brief Angles of a point in the object frame: dim 3 the direction of \p p; dim 2 the
      azimuth of its xy components and phi = 0. */
  void anglesOfPoint(const Eigen::Vector3d& p, double& theta, double& phi) const;

  /** \brief Input vector of the trajectory from \p start toward \p end with travelled length
      \p l. Only the directions of start and end are used (dim 2: of their xy components), so
      points off the sphere are projected radially onto it. */
  Eigen::VectorXd toInput(const Eigen::Vector3d& start, const Eigen::Vector3d& end, double l) const;
  /** \brief Start and end points on the sphere (circle) and the travelled length of input
      \p x. Throws CostError if x has the wrong size. */
  void fromInput(const Eigen::VectorXd& x, Eigen::Vector3d& start, Eigen::Vector3d& end,
                 double& l) const;

  /** \brief Distance between two points of the bounding circle or sphere given by their
      angles: 2 r sin(gamma / 2) with gamma the angle between the directions. */
  double chordLength(double thetaS, double phiS, double thetaE, double phiE) const;
  /** \brief Length |e - s| of the chord of input \p x (its l is ignored). */
  double chordLength(const Eigen::VectorXd& x) const;

  /** \brief Clip the segment \p a -> \p b (in the object frame; dim 2 uses only the xy
      components) with the bounding sphere (circle) and fill \p out as documented at Segment.

      Returns true when a part of positive length of the segment lies inside the sphere; false
      when the line misses the sphere or only touches it, when a == b (in dim 2: in xy), or
      when the segment lies entirely before the entry or after the exit. On false, \p out still
      holds start, end and chordLength if the line crosses the sphere, with l1 = l2 (clamped to
      the chord) and the inside flags; otherwise it is reset to its defaults apart from the
      inside flags. */
  bool intersect(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Segment& out) const;

  /** \brief Azimuths k * resolutionDeg degrees, k = 0 .. round(360 / resolutionDeg) - 1, in
      radians: the 2D start/end point set of thesis 5.5 (360 angles at 1 degree). Throws
      CostError unless 0 < resolutionDeg <= 120. */
  static std::vector<double> circleAngles(double resolutionDeg = 1.0);
  /** \brief \p n >= 2 near-uniformly distributed unit vectors on the sphere: the generalised
      spiral of Rakhmanov, Saff and Zhou (1994), the 3D point set of thesis 5.5 (5,473
      points).

      For k = 1 .. n: h_k = -1 + 2 (k - 1) / (n - 1), polar angle acos(h_k) (from +z),
      azimuth_k = (azimuth_{k-1} + 3.6 / sqrt(n) / sqrt(1 - h_k^2)) mod 2 pi for 1 < k < n and
      azimuth_1 = azimuth_n = 0. Point k - 1 of the result is point k of the spiral, from the
      south pole (0, 0, -1) to the north pole (0, 0, 1).

      Spacing: away from the poles the nearest-neighbor distance is within 0.83 - 1 of its
      mean (about sqrt(8 pi / (sqrt(3) n)), hexagonal order). The plain spiral crowds only at
      the poles: each pole is 2 / sqrt(n - 1) from its neighbor, about 0.57 of the mean
      spacing. Throws CostError for n < 2. */
  static std::vector<Eigen::Vector3d> spiralPoints(int n = 5473);

  /** \brief Same dimension, radius and plane height. */
  bool operator==(const TrajectoryParametrisation& o) const;
  /** \brief Not operator==. */
  bool operator!=(const TrajectoryParametrisation& o) const { return !(*this == o); }

 private:
  int dim_;
  double radius_;
  double planeHeight_;
};

}  // namespace ompl_deform::cost
