#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <tuple>

#include "FirstSolution.h"
#include "PrmTestWorld.h"
#include "ompl_deform/planning/DeformationPRMstar.h"
#include "ompl_deform/planning/PlanningError.h"
#include "ompl_deform/planning/RoadmapFile.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace prm_test;
using ompl_deform::planning::DeformationPRMstar;
using ompl_deform::planning::PlanningError;

namespace {

std::string tempFile(const std::string& name) { return ::testing::TempDir() + name; }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void spit(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Every cached cost of an edge, both directions, bit for bit.
void expectSameCosts(const DeformationPRMstar::EdgeCosts& a,
                     const DeformationPRMstar::EdgeCosts& b) {
  ASSERT_EQ(a.u, b.u);
  ASSERT_EQ(a.v, b.v);
  ASSERT_EQ(a.travel, b.travel);
  ASSERT_EQ(a.deformationMean, b.deformationMean);
  ASSERT_EQ(a.deformationStddev, b.deformationStddev);
  ASSERT_EQ(a.weight, b.weight);
  ASSERT_EQ(a.travelReverse, b.travelReverse);
  ASSERT_EQ(a.deformationMeanReverse, b.deformationMeanReverse);
  ASSERT_EQ(a.deformationStddevReverse, b.deformationStddevReverse);
  ASSERT_EQ(a.weightReverse, b.weightReverse);
}

// readRoadmap(path) must throw a PlanningError naming the file and containing \p what.
void expectRejected(DeformationPRMstar& planner, const std::string& path, const std::string& what) {
  try {
    planner.readRoadmap(path);
    ADD_FAILURE() << path << " was accepted (expected: " << what << ")";
  } catch (const PlanningError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

std::shared_ptr<DeformationPRMstar> planner(const World& w) {
  auto p = std::make_shared<DeformationPRMstar>(w.si);
  p->setProblemDefinition(makeQuery(w, 1, 1, 9, 9));
  p->setup();
  return p;
}

// \p body with its checksum line, computed here independently of RoadmapFile: standard FNV-1a
// (version 3), or from the legacy start value 1469598103934665603 (version 2 files).
std::string withChecksum(const std::string& body, std::uint64_t h = 14695981039346656037ull) {
  for (unsigned char c : body) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[40];
  std::snprintf(buf, sizeof buf, "checksum %016llx\n", static_cast<unsigned long long>(h));
  return body + buf;
}

constexpr std::uint64_t kLegacyBasis = 1469598103934665603ull;

}  // namespace

// (d) Save, load into a fresh planner: identical roadmap, solutions and costs.
TEST(RoadmapFile, RoundTripGivesIdenticalSolutions) {
  World w = makeWorld(0.5);
  auto a = planner(w);
  a->growRoadmap(400);
  const std::string file = tempFile("roundtrip.roadmap");
  a->writeRoadmap(file);
  std::ifstream probe(file + ".tmp." + std::to_string(::getpid()));
  EXPECT_FALSE(probe.good()) << "temporary file left behind";
  const std::string text = slurp(file);
  EXPECT_EQ(text.rfind("ompl_deform_roadmap 3\nspace 2 2 ", 0), 0u) << text.substr(0, 80);

  const long calls = w.discs[0]->calls + w.discs[1]->calls;
  auto b = planner(w);
  b->readRoadmap(file);
  EXPECT_EQ(w.discs[0]->calls + w.discs[1]->calls, calls) << "loading re-evaluated costs";
  ASSERT_EQ(b->milestoneCount(), a->milestoneCount());
  ASSERT_EQ(b->edgeCount(), a->edgeCount());
  const auto ca = a->edgeCosts(), cb = b->edgeCosts();
  for (std::size_t i = 0; i < ca.size(); ++i) {
    ASSERT_NO_FATAL_FAILURE(expectSameCosts(ca[i], cb[i]));
  }
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 10);
  for (int q = 0; q < 10; ++q) {
    double c[4];
    do {
      for (double& v : c) v = u(rng);
    } while (!w.checker->free(c[0], c[1]) || !w.checker->free(c[2], c[3]));
    auto pa = makeQuery(w, c[0], c[1], c[2], c[3]), pb = makeQuery(w, c[0], c[1], c[2], c[3]);
    a->setProblemDefinition(pa);
    b->setProblemDefinition(pb);
    ASSERT_EQ(a->solve(planning_test::firstSolution(pa, 5)), ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_EQ(b->solve(planning_test::firstSolution(pb, 5)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(a->lastSolutionCost(), b->lastSolutionCost());
    const auto& xa = *pa->getSolutionPath()->as<og::PathGeometric>();
    const auto& xb = *pb->getSolutionPath()->as<og::PathGeometric>();
    ASSERT_EQ(xa.getStateCount(), xb.getStateCount());
    for (std::size_t i = 0; i < xa.getStateCount(); ++i)
      EXPECT_TRUE(w.si->equalStates(xa.getState(i), xb.getState(i)));
  }
  // The query milestones are not saved: saving again gives the same file.
  const std::string again = tempFile("roundtrip2.roadmap");
  b->writeRoadmap(again);
  EXPECT_EQ(slurp(again), text);
  std::remove(file.c_str());
  std::remove(again.c_str());
}

// Truncated, corrupt, foreign and other-space files are rejected with the file's name.
TEST(RoadmapFile, BadFilesAreRejectedNamingTheFile) {
  World w = makeWorld(0.5);
  auto a = planner(w);
  a->growRoadmap(100);
  const std::string good = tempFile("good.roadmap");
  a->writeRoadmap(good);
  const std::string text = slurp(good);
  auto b = planner(w);
  const std::size_t v = b->milestoneCount();

  const std::string truncated = tempFile("truncated.roadmap");
  spit(truncated, text.substr(0, text.size() * 2 / 3));
  expectRejected(*b, truncated, "truncated");
  const std::string cut = tempFile("cut.roadmap");  // cut at a line end: no checksum line
  spit(cut, text.substr(0, text.rfind('\n', text.size() / 2) + 1));
  expectRejected(*b, cut, "truncated");

  std::string flipped = text;
  const std::size_t pos = flipped.find("\nv ") + 5;
  flipped[pos] = flipped[pos] == '1' ? '2' : '1';
  const std::string corrupt = tempFile("corrupt.roadmap");
  spit(corrupt, flipped);
  expectRejected(*b, corrupt, "checksum");

  const std::string foreign = tempFile("foreign.roadmap");
  spit(foreign, "hello\nchecksum 0000000000000000\n");
  expectRejected(*b, foreign, ":1: not a roadmap file");
  expectRejected(*b, tempFile("missing.roadmap"), "cannot open");

  // A well-formed file (valid checksum) of another format version or with a bad edge.
  const std::string version = tempFile("version.roadmap");
  spit(version, withChecksum("ompl_deform_roadmap 4\n"));
  expectRejected(*b, version, "version 4");
  const std::string badEdge = tempFile("badedge.roadmap");
  spit(badEdge, withChecksum("ompl_deform_roadmap 2\nspace 2 2 " + w.space->getName() +
                                 "\ncosts deformation\nobjects 0\nvertices 1\nedges 1\n"
                                 "v 0x1p+0 0x1p+0\ne 0 3 0x1p+0 0 0 0x1p+0 0 0\n",
                             kLegacyBasis));
  expectRejected(*b, badEdge, ":8:");
  // A version 2 edge line with only one direction's costs.
  const std::string oneWay = tempFile("oneway.roadmap");
  spit(oneWay, withChecksum("ompl_deform_roadmap 2\nspace 2 2 " + w.space->getName() +
                                "\ncosts deformation\nobjects 0\nvertices 2\nedges 1\n"
                                "v 0x1p+0 0x1p+0\nv 0x1p+1 0x1p+0\ne 0 1 0x1p+0 0 0\n",
                            kLegacyBasis));
  expectRejected(*b, oneWay, ":9: missing reverse travel cost");

  // Another state space (R^3) is rejected naming both spaces.
  auto r3 = std::make_shared<ob::RealVectorStateSpace>(3);
  r3->setBounds(0, 10);
  auto si3 = std::make_shared<ob::SpaceInformation>(r3);
  si3->setStateValidityChecker([](const ob::State*) { return true; });
  si3->setup();
  DeformationPRMstar c(si3);
  c.setup();
  c.growRoadmap(20);
  const std::string other = tempFile("r3.roadmap");
  c.writeRoadmap(other);
  expectRejected(*b, other, "state space");

  // Nothing was replaced by the failed loads.
  EXPECT_EQ(b->milestoneCount(), v);
  b->readRoadmap(good);
  EXPECT_EQ(b->milestoneCount(), a->milestoneCount());
  for (const auto& f : {good, truncated, cut, corrupt, foreign, version, badEdge, oneWay, other})
    std::remove(f.c_str());
}

// Crashed fuzz/fuzz_roadmap (out of memory): counts in the file were allocated before the lines
// were read (a claimed 10^11 reals per state or vertices ran out of memory).
TEST(RoadmapFile, HugeCountsAreRejectedWithoutAllocating) {
  using ompl_deform::planning::RoadmapFile;
  const std::string path = tempFile("huge.roadmap");
  auto readError = [&](const std::string& body) {
    spit(path, withChecksum(body));
    try {
      RoadmapFile::read(path);
    } catch (const PlanningError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(readError("ompl_deform_roadmap 3\nspace 3 100000000000 SE2\ncosts generic\n"
                      "objects 0\nvertices 1\nedges 0\nv 0x0p+0 0x0p+0 0x0p+0\n")
                .find(path + ":2: reals per state 100000000000 exceed the file size"),
            std::string::npos);
  EXPECT_NE(readError("ompl_deform_roadmap 3\nspace 2 2 R2\ncosts generic\nobjects 0\n"
                      "vertices 100000000000\nedges 0\nv 0x0p+0 0x0p+0\n")
                .find(path + ":6: vertex count 100000000000 or edge count 0 exceeds"),
            std::string::npos);
  EXPECT_NE(readError("ompl_deform_roadmap 3\nspace 2 2 R2\ncosts generic\nobjects 0\n"
                      "vertices 2\nedges 18446744073709551615\nv 0x0p+0 0x0p+0\nv 0x1p+0 0x0p+0\n")
                .find(path + ":6: vertex count 2 or edge count 18446744073709551615 exceeds"),
            std::string::npos);
  std::remove(path.c_str());
}

// Costs of a file whose objects differ (an object moved since saving) are not adopted.
TEST(RoadmapFile, MovedObjectsAreRecostedOnLoad) {
  World w = makeWorld(0.5);
  auto a = planner(w);
  a->growRoadmap(200);
  const std::string file = tempFile("objects.roadmap");
  a->writeRoadmap(file);
  EXPECT_NE(slurp(file).find("\nobjects 2\no "), std::string::npos);
  w.discs[1]->setPose(DiscCost::translation(8, 8));
  const long calls = w.discs[0]->calls + w.discs[1]->calls;
  auto b = planner(w);
  b->readRoadmap(file);
  EXPECT_GT(w.discs[0]->calls + w.discs[1]->calls, calls) << "stale costs were adopted";
  for (const auto& e : b->edgeCosts()) {
    const double t = truthWeight(w, b->milestoneState(e.u), b->milestoneState(e.v));
    ASSERT_NEAR(e.weight, t, 1e-12 * (1 + t));
  }
  std::remove(file.c_str());
}

// A roadmap saved with a generic objective is re-costed when loaded under the deformation one.
TEST(RoadmapFile, CostKindMismatchRecosts) {
  World w = makeWorld(0.5);
  auto length = std::make_shared<ob::PathLengthOptimizationObjective>(w.si);
  auto a = std::make_shared<DeformationPRMstar>(w.si);
  a->setProblemDefinition(makeQuery(w, 1, 1, 9, 9, length));
  a->setup();
  a->growRoadmap(100);
  const std::string file = tempFile("generic.roadmap");
  a->writeRoadmap(file);
  EXPECT_NE(slurp(file).find("\ncosts generic\n"), std::string::npos);
  auto b = planner(w);
  b->readRoadmap(file);
  for (const auto& e : b->edgeCosts()) {
    const double t = truthWeight(w, b->milestoneState(e.u), b->milestoneState(e.v));
    ASSERT_NEAR(e.weight, t, 1e-12 * (1 + t));
  }
  std::remove(file.c_str());
}

// Version 1 files (deformation costs of one direction per edge, written before the roadmap
// became direction-aware) are rejected naming the file and the version, even when intact.
TEST(RoadmapFile, Version1FilesAreRejected) {
  World w = makeWorld(0.5);
  auto a = planner(w);
  a->growRoadmap(50);
  const std::string file = tempFile("v2.roadmap");
  a->writeRoadmap(file);
  // Rewrite it as version 1 would have: header 1, edge lines with three costs, fresh checksum.
  std::istringstream in(slurp(file));
  std::string body, line;
  while (std::getline(in, line)) {
    if (line.rfind("checksum ", 0) == 0) break;
    if (line.rfind("ompl_deform_roadmap ", 0) == 0) line = "ompl_deform_roadmap 1";
    if (line.rfind("e ", 0) == 0) {
      std::istringstream f(line);
      std::string tok[8];
      for (auto& t : tok) f >> t;
      line = "e " + tok[1] + " " + tok[2] + " " + tok[3] + " " + tok[4] + " " + tok[5];
    }
    body += line + "\n";
  }
  const std::string old = tempFile("v1.roadmap");
  spit(old, withChecksum(body));
  auto b = planner(w);
  expectRejected(*b, old, "unsupported roadmap format version 1");
  expectRejected(*b, old, "both directions");
  EXPECT_EQ(b->milestoneCount(), 0u);
  std::remove(file.c_str());
  std::remove(old.c_str());
}

// Direction-dependent costs survive the round trip: both directions of every edge, and the
// loaded planner charges them the same way.
TEST(RoadmapFile, BothDirectionsRoundTrip) {
  World w = makeWorld(0.5, {},
                      {std::make_shared<DirectedDiscCost>("gap", 5, 7, 1.3, 3.0, 0.5),
                       std::make_shared<DirectedDiscCost>("left", 2.5, 5, 1.0, 1.0, 0.2)});
  w.objective->setRiskFactor(0.5);
  auto a = planner(w);
  a->growRoadmap(300);
  const std::string file = tempFile("directed.roadmap");
  a->writeRoadmap(file);
  const long calls = w.discs[0]->calls + w.discs[1]->calls;
  auto b = planner(w);
  b->readRoadmap(file);
  EXPECT_EQ(w.discs[0]->calls + w.discs[1]->calls, calls) << "loading re-evaluated costs";
  const auto ca = a->edgeCosts(), cb = b->edgeCosts();
  ASSERT_EQ(ca.size(), cb.size());
  std::size_t asymmetric = 0;
  for (std::size_t i = 0; i < ca.size(); ++i) {
    ASSERT_NO_FATAL_FAILURE(expectSameCosts(ca[i], cb[i]));
    const double r = truthWeight(w, b->milestoneState(cb[i].v), b->milestoneState(cb[i].u));
    ASSERT_NEAR(cb[i].weightReverse, r, 1e-12 * (1 + r));
    asymmetric += cb[i].weight != cb[i].weightReverse;
  }
  EXPECT_GT(asymmetric, 10u);
  for (auto [sx, sy, gx, gy] : {std::tuple{1.0, 7.0, 9.0, 7.0}, std::tuple{9.0, 7.0, 1.0, 7.0}}) {
    auto pa = makeQuery(w, sx, sy, gx, gy), pb = makeQuery(w, sx, sy, gx, gy);
    a->setProblemDefinition(pa);
    b->setProblemDefinition(pb);
    ASSERT_EQ(a->solve(planning_test::firstSolution(pa, 5)), ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_EQ(b->solve(planning_test::firstSolution(pb, 5)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(a->lastSolutionCost(), b->lastSolutionCost());
  }
  std::remove(file.c_str());
}

// A roadmap saved before a new wall closed the wide gap is re-validated on load: the milestones
// and edges the wall invalidates are dropped, and queries go around it (analytic check at 1 mm).
TEST(RoadmapFile, LoadedRoadmapIsRevalidatedAgainstTheScene) {
  World open = makeWorld(0.0);
  auto a = planner(open);
  a->growRoadmap(600);
  const std::string file = tempFile("revalidate.roadmap");
  a->writeRoadmap(file);

  World closed = makeWorld(0.0, {{4.6, 0, 5.4, 2}, {4.6, 3, 5.4, 10}});  // the wide gap walled
  closed.space->setName(open.space->getName());
  auto b = planner(closed);
  b->readRoadmap(file);
  std::remove(file.c_str());
  const auto [droppedMilestones, droppedEdges] = b->lastReadDropped();
  EXPECT_GT(droppedEdges, 0u);
  EXPECT_EQ(b->milestoneCount() + droppedMilestones, a->milestoneCount());
  auto blocked = [&](const ob::State* s, const ob::State* t) {
    for (int i = 0; i <= 10000; ++i) {
      const double f = i / 10000.0;
      if (!closed.checker->free(x(s) + f * (x(t) - x(s)), y(s) + f * (y(t) - y(s)))) return true;
    }
    return false;
  };
  for (const auto& e : b->edgeCosts())
    ASSERT_FALSE(blocked(b->milestoneState(e.u), b->milestoneState(e.v)))
        << "edge " << e.u << "-" << e.v << " crosses the new wall";
  auto pdef = makeQuery(closed, 1, 7, 9, 7);
  b->setProblemDefinition(pdef);
  ASSERT_EQ(b->solve(planning_test::firstSolution(pdef, 5)), ob::PlannerStatus::EXACT_SOLUTION);
  const auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  for (std::size_t i = 1; i < path.getStateCount(); ++i)
    EXPECT_FALSE(blocked(path.getState(i - 1), path.getState(i)));
}

// Non-finite coordinates are corruption (an error naming the file); states outside the space's
// bounds are dropped like invalid ones, and queries on the rest work (no use of freed states).
TEST(RoadmapFile, NonFiniteAndOutOfBoundsMilestones) {
  World w = makeWorld(0.5);
  auto a = planner(w);
  a->growRoadmap(200);
  const std::string file = tempFile("nonfinite.roadmap");
  a->writeRoadmap(file);
  ompl_deform::planning::RoadmapFile f = ompl_deform::planning::RoadmapFile::read(file);
  f.vertices[3][0] = std::nan("");
  f.write(file);
  auto b = planner(w);
  b->setProblemDefinition(makeQuery(w, 1, 1, 9, 9));
  expectRejected(*b, file, "non-finite");
  f.vertices[3][0] = 20.0;  // outside [0, 10]
  f.write(file);
  b->readRoadmap(file);
  std::remove(file.c_str());
  EXPECT_EQ(b->lastReadDropped().first, 1u);
  for (int q = 0; q < 3; ++q) {
    auto pdef = makeQuery(w, 1, 1 + q, 9, 9 - q);
    b->setProblemDefinition(pdef);
    EXPECT_EQ(b->solve(planning_test::firstSolution(pdef, 5)), ob::PlannerStatus::EXACT_SOLUTION);
  }
}

// Version 3 carries the standard FNV-1a over the bytes before the checksum line; version 2
// files (legacy start value) still load; counts the file cannot hold fail before allocation.
TEST(RoadmapFile, Version3ChecksumVersion2StillReadAndCountsChecked) {
  World w = makeWorld(0.5);
  auto a = planner(w);
  a->growRoadmap(60);
  const std::string file = tempFile("standard_fnv.roadmap");
  a->writeRoadmap(file);
  const std::string text = slurp(file);
  ASSERT_EQ(text.rfind("ompl_deform_roadmap 3\n", 0), 0u);
  const std::string body = text.substr(0, text.rfind("checksum "));
  EXPECT_EQ(text, withChecksum(body));
  // The same roadmap as the previous release wrote it.
  const std::string old = tempFile("legacy_fnv.roadmap");
  spit(old, withChecksum("ompl_deform_roadmap 2" + body.substr(body.find('\n')), kLegacyBasis));
  auto b = planner(w);
  b->readRoadmap(old);
  EXPECT_EQ(b->milestoneCount(), a->milestoneCount());
  EXPECT_EQ(b->edgeCount(), a->edgeCount());
  // A version 3 body with the legacy checksum is corrupt.
  spit(old, withChecksum(body, kLegacyBasis));
  expectRejected(*b, old, "corrupt roadmap file (checksum");
  // Intact files whose counts exceed what their size can hold.
  const std::string head =
      "ompl_deform_roadmap 3\nspace 2 2 " + w.space->getName() + "\ncosts deformation\nobjects ";
  spit(old, withChecksum(head + "0\nvertices 1000000000000\nedges 0\n"));
  expectRejected(*b, old, ":6: vertex count 1000000000000 or edge count 0 exceeds what the");
  spit(old, withChecksum(head + "0\nvertices 0\nedges 18446744073709551615\n"));
  expectRejected(*b, old, ":6: vertex count 0 or edge count 18446744073709551615 exceeds");
  spit(old, withChecksum(head + "100000000\nvertices 0\nedges 0\n"));
  expectRejected(*b, old, ":4: object count 100000000 exceeds what the file can hold");
  spit(old, withChecksum("ompl_deform_roadmap 3\nspace 2 1000000000000 x\n"));
  expectRejected(*b, old, ":2: reals per state 1000000000000 exceed the file size");
  std::remove(file.c_str());
  std::remove(old.c_str());
}
