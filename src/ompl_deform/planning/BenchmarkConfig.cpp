#include "ompl_deform/planning/BenchmarkConfig.h"

#include <algorithm>
#include <boost/property_tree/ini_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>

#include "ompl_deform/planning/PlanningError.h"
#include "ompl_deform/util/InputFile.h"
#include "ompl_deform/util/IoError.h"
#include "ompl_deform/util/NumberParser.h"

namespace pt = boost::property_tree;
namespace fs = std::filesystem;

namespace ompl_deform::planning {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

double number(const std::string& file, const std::string& key, const std::string& v, double lo) {
  double x = 0;
  if (util::NumberParser::parseDouble(v, x) != util::NumberParser::Status::Ok || x < lo)
    throw PlanningError(file + ": " + key + ": expected a number >= " + std::to_string(lo) +
                        ", got '" + v + "'");
  return x;
}

}  // namespace

BenchmarkConfig BenchmarkConfig::read(const std::string& path) {
  pt::ptree tree;
  try {
    std::istringstream text(
        util::InputFile::readAll(path, util::InputFile::kMaxConfigBytes, "benchmark config"));
    pt::read_ini(text, tree);
  } catch (const util::IoError& e) {
    throw PlanningError(e.what());
  } catch (const pt::ini_parser_error& e) {
    throw PlanningError(path + ":" + std::to_string(e.line()) + ": " + e.message());
  }
  BenchmarkConfig c;
  c.source = path;
  const fs::path base = fs::path(path).parent_path();
  for (const auto& [section, body] : tree) {
    if (section != "problem" && section != "benchmark" && section != "planner")
      throw PlanningError(path + ": unknown section [" + section +
                          "] (expected problem, benchmark, planner)");
    for (const auto& [key, node] : body) {
      const std::string v = trim(node.data());
      const std::string where = "[" + section + "] " + key;
      if (section == "problem") {
        if (key == "name") {
          c.name = v;
        } else if (key == "scene") {
          c.scene = fs::path(v).is_absolute() ? v : (base / v).lexically_normal().string();
        } else if (key == "views") {
          c.views.clear();
          std::stringstream ss(v);
          std::string item;
          while (std::getline(ss, item, ',')) {
            item = trim(item);
            static const std::set<std::string> known{"aware", "ignore", "rigid", "online"};
            if (!known.count(item))
              throw PlanningError(path + ": " + where + ": unknown view '" + item +
                                  "' (expected aware, ignore, rigid, online)");
            c.views.push_back(item);
          }
          if (c.views.empty()) throw PlanningError(path + ": " + where + ": no view given");
        } else if (key == "collision") {
          if (v != "bullet" && v != "fcl")
            throw PlanningError(path + ": " + where + ": expected bullet or fcl, got '" + v + "'");
          c.collision = v;
        } else if (key == "alpha") {
          c.alpha = number(path, where, v, 0);
          if (c.alpha > 1) throw PlanningError(path + ": " + where + ": alpha must be <= 1");
        } else if (key == "risk_factor") {
          c.riskFactor = number(path, where, v, 0);
        } else if (key == "simulate") {
          if (v != "true" && v != "false" && v != "1" && v != "0")
            throw PlanningError(path + ": " + where + ": expected true or false, got '" + v + "'");
          c.simulate = v == "true" || v == "1";
        } else {
          throw PlanningError(path + ": unknown key " + where +
                              " (expected name, scene, views, collision, alpha, risk_factor, "
                              "simulate)");
        }
      } else if (section == "benchmark") {
        if (key == "time_limit") {
          c.timeLimit = number(path, where, v, 1e-6);
        } else if (key == "mem_limit") {
          c.memLimit = number(path, where, v, 1);
        } else if (key == "run_count") {
          const double n = number(path, where, v, 1);
          if (n != std::floor(n)) throw PlanningError(path + ": " + where + ": not an integer");
          if (n > kMaxRunCount)
            throw PlanningError(path + ": " + where + ": " + v +
                                " runs is more than the limit of " + std::to_string(kMaxRunCount));
          c.runCount = static_cast<unsigned>(n);
        } else if (key == "output") {
          c.output = fs::path(v).is_absolute() ? v : (base / v).lexically_normal().string();
        } else {
          throw PlanningError(path + ": unknown key " + where +
                              " (expected time_limit, mem_limit, run_count, output)");
        }
      } else {  // planner: `name =` or `name.param = value`
        const auto dot = key.find('.');
        const std::string planner = key.substr(0, dot);
        auto it = std::find_if(c.planners.begin(), c.planners.end(),
                               [&](const PlannerEntry& p) { return p.name == planner; });
        if (dot == std::string::npos) {
          if (it != c.planners.end())
            throw PlanningError(path + ": " + where + ": planner listed twice");
          c.planners.push_back({planner, {}});
        } else {
          if (it == c.planners.end())
            throw PlanningError(path + ": " + where + ": parameter of planner '" + planner +
                                "' before its line `" + planner + " =`");
          it->params[key.substr(dot + 1)] = v;
        }
      }
    }
  }
  if (c.scene.empty()) throw PlanningError(path + ": [problem] scene is missing");
  if (c.planners.empty()) throw PlanningError(path + ": [planner] lists no planner");
  if (c.name.empty()) c.name = fs::path(path).stem().string();
  if (c.output.empty()) c.output = fs::path(path).stem().string();
  return c;
}

}  // namespace ompl_deform::planning
