#pragma once
#include <Eigen/Core>
#include <memory>
#include <vector>

namespace ompl_deform::navigation {

/** \brief Pure-pursuit path following (Coulter 1992) for a differential-drive robot with pose
    (x, y, theta): the robot steers on the circular arc through the point of the path one
    look-ahead distance ahead of its projection onto the path. The projection only moves
    forward along the path (it is searched from the previous one), so loops and switchbacks of
    a grid path are followed in order. The speed is the maximum speed, reduced so that the
    turn rate stays within its limit and, near the goal, proportionally to the remaining
    distance; a target behind the robot makes it turn on the spot. done() once the robot is
    within the goal tolerance of the path's last point. */
class PurePursuit {
 public:
  /** \brief Follower settings. */
  struct Settings {
    /** \brief Look-ahead distance along the path in m (> 0). */
    double lookAhead = 0.4;
    /** \brief Largest forward speed in m/s (> 0). */
    double maxSpeed = 0.5;
    /** \brief Largest turn rate in rad/s (> 0). */
    double maxTurnRate = 1.5;
    /** \brief Distance to the last path point at which the goal counts as reached, m (> 0). */
    double goalTolerance = 0.05;
    /** \brief Deceleration gain near the goal: speed <= gain * remaining distance (1/s). */
    double goalGain = 1.5;
  };
  /** \brief A velocity command. */
  struct Command {
    /** \brief Forward speed in m/s (>= 0). */
    double speed = 0;
    /** \brief Turn rate in rad/s (counter-clockwise positive). */
    double turnRate = 0;
  };

  /** \brief Follower with the default settings. */
  PurePursuit();
  /** \brief Follower with \p settings; throws NavigationError naming a non-positive field. */
  explicit PurePursuit(const Settings& settings);
  /** \brief Follow the world polyline \p path (>= 1 point) from its start; throws
      NavigationError for an empty path. */
  void setPath(std::vector<Eigen::Vector2d> path);
  /** \brief The command at robot pose \p pose; advances the projection. Zero once done(). */
  Command command(const Eigen::Vector3d& pose);
  /** \brief Advance the projection of \p p onto the path (searched forward from the last one,
      within one look-ahead) and return its arc length. */
  double project(const Eigen::Vector2d& p);
  /** \brief True once the robot came within the goal tolerance of the last point. */
  bool done() const { return done_; }
  /** \brief Arc length of the robot's projection onto the path (m). */
  double progress() const { return progress_; }
  /** \brief Total arc length of the path (m). */
  double length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
  /** \brief The path. */
  const std::vector<Eigen::Vector2d>& path() const { return path_; }
  /** \brief Point of the path at arc length \p s (clamped to the path). */
  Eigen::Vector2d pointAt(double s) const;
  /** \brief Distance from \p p to the nearest point of the whole path. */
  double distanceToPath(const Eigen::Vector2d& p) const;
  /** \brief The settings. */
  const Settings& settings() const { return settings_; }

  /** \brief Pose after driving \p command for \p dt s from \p pose (exact arc of the
      differential drive). */
  static Eigen::Vector3d integrate(const Eigen::Vector3d& pose, const Command& command, double dt);

 private:
  Settings settings_;
  std::vector<Eigen::Vector2d> path_;
  std::vector<double> cumulative_;
  std::size_t segment_ = 0;
  double progress_ = 0;
  bool done_ = false;
};

}  // namespace ompl_deform::navigation
