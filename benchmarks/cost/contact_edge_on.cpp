// contact_edge_on: what the node-only contact does to a thin object hit edge-on (issue #4's
// curtain error budget). Straight 2D trajectories through the centre of a built-in object at
// given angles to its x axis (the curtain's plane); prints the cost, the peak elastic energy
// and, three quarters along the path, the largest distance between two nodes that share their
// rest (x, z) (the slab's thickness, 2 cm at rest for the curtain) and the object's x extent.
// Both contact responses are run: sliding (the default) and held (the first release).
// Not a test: an experiment that reproduces a README figure.
//
//   contact_edge_on [OBJECT [ANGLE_DEG ...]]     default: curtain 0 3 10 30 90
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "ompl_deform/cost/ContactSimulator.h"
#include "ompl_deform/cost/DataSetGenerator.h"
#include "ompl_deform/cost/ObjectLibrary.h"

using namespace ompl_deform;

int main(int argc, char** argv) {
  try {
    const std::string name = argc > 1 ? argv[1] : "curtain";
    std::vector<double> angles;
    for (int i = 2; i < argc; ++i) angles.push_back(std::atof(argv[i]));
    if (angles.empty()) angles = {0, 3, 10, 30, 90};
    auto object = std::make_shared<cost::DeformableObject>(cost::ObjectLibrary::make(name));
    const cost::RobotShape robot = cost::DataSetGenerator::defaultRobot(*object, 2);
    const double r = cost::DataSetGenerator::defaultRadius(*object, robot, 2);
    const auto& rest = object->mesh.nodes();
    // Node pairs through the thickness: same rest x and z.
    std::vector<std::pair<int, int>> pairs;
    for (size_t i = 0; i < rest.size(); ++i)
      for (size_t j = i + 1; j < rest.size(); ++j)
        if (std::abs(rest[i].x() - rest[j].x()) < 1e-9 &&
            std::abs(rest[i].z() - rest[j].z()) < 1e-9)
          pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
    std::printf("%s, robot %s, bounding circle %.3f m, %zu node pairs through the thickness\n",
                name.c_str(), robot.toString().c_str(), r, pairs.size());
    std::printf(
        "response  angle deg   cost J   peak energy J   thickness m   x extent m   (at 3/4 of the "
        "path)\n");
    for (auto response : {cost::ContactResponse::Sliding, cost::ContactResponse::Held})
      for (double deg : angles) {
        cost::ContactSettings settings;
        settings.response = response;
        const cost::ContactSimulator sim(object, robot, settings);
        const double a = deg * M_PI / 180;
        const Eigen::Vector3d dir(std::cos(a), std::sin(a), 0);
        std::vector<Eigen::VectorXd> frames;
        const auto res = sim.simulate(-r * dir, r * dir, &frames);
        const Eigen::VectorXd& f = frames[frames.size() * 3 / 4];
        auto node = [&](int i) { return Eigen::Vector3d(f[3 * i], f[3 * i + 1], f[3 * i + 2]); };
        double thick = 0, xmin = 1e300, xmax = -1e300;
        for (const auto& [i, j] : pairs) thick = std::max(thick, (node(i) - node(j)).norm());
        for (size_t i = 0; i < rest.size(); ++i) {
          xmin = std::min(xmin, f[3 * i]);
          xmax = std::max(xmax, f[3 * i]);
        }
        std::printf("%-8s %10.1f %8.0f %15.2f %13.3f %12.3f\n", cost::contactResponseName(response),
                    deg, res.cost, res.peakEnergy, thick, xmax - xmin);
      }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "contact_edge_on: %s\n", e.what());
    return 1;
  }
}
