// `ompl-deform estimate`: Young's modulus and Poisson ratio of an object from probing samples
// (thesis 4.2): Rprop per sample (Algorithm 1) and a joint Levenberg-Marquardt estimate, with
// 95 % intervals, the material file and optionally the error surface of Figure 4.4 as SVG.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "ompl_deform/cli/Commands.h"
#include "ompl_deform/cli/ProgressBar.h"
#include "ompl_deform/estimation/EstimationError.h"
#include "ompl_deform/estimation/JointEstimator.h"
#include "ompl_deform/estimation/LeaveOneOut.h"
#include "ompl_deform/estimation/MaterialFile.h"
#include "ompl_deform/estimation/ProbeCsvFile.h"
#include "ompl_deform/estimation/ProbingSimulator.h"
#include "ompl_deform/estimation/RpropEstimator.h"
#include "ompl_deform/estimation/SampleObjective.h"
#include "ompl_deform/estimation/SamplesFile.h"
#include "ompl_deform/fem/BoxMesher.h"
#include "ompl_deform/fem/GmshReader.h"
#include "ompl_deform/fem/TetGenReader.h"
#include "ompl_deform/util/AtomicFileWriter.h"
#include "ompl_deform/util/OutputFile.h"

namespace ompl_deform::cli {

namespace est = ompl_deform::estimation;

namespace {

struct EstimateArgs {
  std::string mesh, samples, probes, materialOut, surfacePlot, synthesize, method = "both";
  std::vector<std::string> clouds;
  std::vector<double> box;
  int cells = 5, lattice = 6, plotSample = 0, plotGrid = 21, seed = 1;
  double initialE = 50, initialNu = 0.2, density = 100, trueE = 100, trueNu = 0.3;
  std::vector<std::string> noise;
  bool quiet = false, noLeaveOneOut = false;
};

constexpr double kPaPerNdm2 = 100.0;  // 1 N/dm^2 = 100 Pa

fem::TetMeshConstPtr loadMesh(const EstimateArgs& a) {
  if (!a.mesh.empty()) {
    const bool gmsh = a.mesh.size() > 4 && a.mesh.compare(a.mesh.size() - 4, 4, ".msh") == 0;
    return std::make_shared<fem::TetMesh>(gmsh ? fem::GmshReader::read(a.mesh)
                                               : fem::TetGenReader::read(a.mesh));
  }
  if (a.box.size() != 3) throw est::EstimationError("give --mesh or --box SX SY SZ");
  const Eigen::Vector3d size(a.box[0], a.box[1], a.box[2]);
  return std::make_shared<fem::TetMesh>(fem::BoxMesher::mesh(
      size, Eigen::Vector3i::Constant(a.cells), Eigen::Vector3d(0, 0, size.z() / 2)));
}

// Ten samples from 3 to 30 N pushing down at the top centre, with the chosen noise.
std::vector<est::Sample> synthesize(const EstimateArgs& a, const est::ProbeModelConstPtr& model) {
  est::NoiseModel noise;
  noise.seed = static_cast<std::uint64_t>(a.seed);
  for (const std::string& n : a.noise) {
    if (n == "depth" || n == "all") noise.depth = true;
    if (n == "force" || n == "all") noise.force = true;
    if (n == "contact" || n == "all") noise.contact = true;
    if (n != "depth" && n != "force" && n != "contact" && n != "all" && n != "none")
      throw est::EstimationError("--noise: unknown source '" + n +
                                 "' (expected depth, force, contact, all or none)");
  }
  const auto [lo, hi] = model->mesh().bounds();
  const Eigen::Vector3d top(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), hi.z());
  est::ProbingSimulator sim(model, a.trueE * kPaPerNdm2, a.trueNu, noise);
  std::vector<est::Sample> out;
  for (int k = 1; k <= 10; ++k)
    out.push_back(sim.sampleAtForce(top, Eigen::Vector3d(0, 0, -3.0 * k)));
  est::SamplesFile::write(a.synthesize, out);
  return out;
}

std::string interval(double value, double half, int precision) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << value << " +- " << half;
  return s.str();
}

void printEstimate(const std::string& label, const est::Estimate& e) {
  std::cout << std::left << std::setw(12) << label << " E " << std::setw(22)
            << interval(e.youngsModulus / kPaPerNdm2, e.youngsModulusHalfWidth / kPaPerNdm2, 2)
            << " N/dm^2  nu " << std::setw(16)
            << interval(e.poissonRatio, e.poissonRatioHalfWidth, 3) << "  MSE " << std::fixed
            << std::setprecision(4) << e.mse * 1e6 << " mm^2  (" << e.iterations << " iterations"
            << (e.converged ? "" : ", not converged") << ")\n"
            << std::right;
}

// Colour of t in [0, 1] on a blue-to-yellow ramp.
std::string colour(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const int r = static_cast<int>(255 * std::min(1.0, 2 * t));
  const int g = static_cast<int>(60 + 195 * t);
  const int b = static_cast<int>(200 * (1 - t));
  std::ostringstream s;
  s << "rgb(" << r << "," << g << "," << b << ")";
  return s.str();
}

// Eq. 4.5 of one sample over a grid of (E, nu) as an SVG heat map (log error), with the
// grid minimum and the joint estimate marked.
void writeSurfacePlot(const EstimateArgs& a, const est::ProbeModel& model,
                      const est::Sample& sample, double centreE, double markE, double markNu) {
  const est::SurfaceError error;
  est::SampleObjective f(model, sample, error);
  const int n = a.plotGrid;
  const double eLo = 0.25 * centreE, eHi = 4 * centreE, nuLo = 0.0, nuHi = 0.49;
  std::vector<double> grid(static_cast<size_t>(n * n));
  std::unique_ptr<ProgressBar> bar;
  if (!a.quiet) {
    bar = std::make_unique<ProgressBar>(grid.size(), "error surface");
    bar->start();
  }
  for (int j = 0; j < n; ++j)  // nu outer: one FEM solve per row
    for (int i = 0; i < n; ++i) {
      const double E = eLo * std::pow(eHi / eLo, i / (n - 1.0));
      grid[j * n + i] = f.error(E, nuLo + (nuHi - nuLo) * j / (n - 1.0));
      if (bar) bar->update(static_cast<size_t>(j * n + i + 1));
    }
  if (bar) bar->finish();
  const auto [mn, mx] = std::minmax_element(grid.begin(), grid.end());
  const double lmin = std::log10(std::max(*mn, 1e-30)), lmax = std::log10(std::max(*mx, 1e-30));
  const int cell = 20, left = 70, top = 30, w = n * cell, h = n * cell;
  util::AtomicFileWriter file(a.surfacePlot);
  std::ostream& out = file.stream();
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << left + w + 30 << "\" height=\""
      << top + h + 60 << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<text x=\"" << left << "\" y=\"18\">Eq. 4.5 error (log10 m^2, " << std::setprecision(3)
      << lmin << " .. " << lmax << ") of " << sample.name << "</text>\n";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double t =
          lmax > lmin ? (std::log10(std::max(grid[j * n + i], 1e-30)) - lmin) / (lmax - lmin) : 0.0;
      out << "<rect x=\"" << left + i * cell << "\" y=\"" << top + (n - 1 - j) * cell
          << "\" width=\"" << cell << "\" height=\"" << cell << "\" fill=\"" << colour(t)
          << "\"/>\n";
    }
  const size_t best = static_cast<size_t>(mn - grid.begin());
  auto px = [&](double E) {
    return left + cell / 2.0 + (n - 1) * cell * std::log(E / eLo) / std::log(eHi / eLo);
  };
  auto py = [&](double nu) {
    return top + cell / 2.0 + (n - 1) * cell * (1 - (nu - nuLo) / (nuHi - nuLo));
  };
  out << "<rect x=\"" << left + (best % n) * cell << "\" y=\"" << top + (n - 1 - best / n) * cell
      << "\" width=\"" << cell << "\" height=\"" << cell
      << "\" fill=\"none\" stroke=\"white\" stroke-width=\"2\"/>\n"
      << "<circle cx=\"" << px(markE) << "\" cy=\"" << py(markNu)
      << "\" r=\"5\" fill=\"red\" stroke=\"black\"/>\n";
  for (int k = 0; k <= 4; ++k) {
    const double E = eLo * std::pow(eHi / eLo, k / 4.0), nu = nuLo + (nuHi - nuLo) * k / 4.0;
    out << "<text x=\"" << px(E) << "\" y=\"" << top + h + 16 << "\" text-anchor=\"middle\">"
        << std::setprecision(3) << E / kPaPerNdm2 << "</text>\n"
        << "<text x=\"" << left - 6 << "\" y=\"" << py(nu) + 4 << "\" text-anchor=\"end\">"
        << std::setprecision(2) << nu << "</text>\n";
  }
  out << "<text x=\"" << left + w / 2 << "\" y=\"" << top + h + 36
      << "\" text-anchor=\"middle\">E (N/dm^2, log scale); white: grid minimum, red: joint "
         "estimate</text>\n"
      << "<text x=\"16\" y=\"" << top + h / 2 << "\" transform=\"rotate(-90 16 " << top + h / 2
      << ")\" text-anchor=\"middle\">Poisson ratio</text>\n</svg>\n";
  file.commit();
}

// Each sample predicted from the joint estimate on the others (force and displacement).
void printLeaveOneOut(const EstimateArgs& a, const est::ProbeModel& model,
                      const std::vector<est::Sample>& samples, const est::JointEstimator& joint) {
  std::unique_ptr<ProgressBar> bar;
  if (!a.quiet) {
    bar = std::make_unique<ProgressBar>(samples.size(), "leave-one-out");
    bar->start();
  }
  const auto r = est::LeaveOneOut::run(model, samples, joint, [&](int done, int) {
    if (bar) bar->update(static_cast<size_t>(done));
  });
  if (bar) bar->finish();
  std::cout << "leave-one-out (each sample predicted from the joint estimate on the others):\n";
  for (size_t k = 0; k < r.rows.size(); ++k) {
    const auto& row = r.rows[k];
    std::cout << "sample " << std::left << std::setw(5) << k + 1 << std::right << std::fixed
              << std::setprecision(2) << " E " << std::setw(8)
              << row.estimate.youngsModulus / kPaPerNdm2 << " N/dm^2  nu " << std::setprecision(3)
              << row.estimate.poissonRatio << "  force " << std::setprecision(2)
              << row.measuredForce << " N, predicted " << row.predictedForce << " N ("
              << std::showpos << std::setprecision(1) << 100 * row.relativeForceError
              << std::noshowpos << " %), surface rms " << std::setprecision(3)
              << row.displacementRms * 1e3 << " mm\n";
  }
  std::cout << "leave-one-out force error: mean |e| " << std::setprecision(2)
            << 100 * r.meanAbsRelativeForceError << " %, rms " << 100 * r.rmsRelativeForceError
            << " %; surface rms " << std::setprecision(3) << r.rmsDisplacement * 1e3 << " mm\n"
            << std::defaultfloat;
}

void runEstimate(const EstimateArgs& a) {
  if (a.samples.empty() + a.synthesize.empty() + a.probes.empty() != 2)
    throw est::EstimationError("give exactly one of --samples, --probes and --synthesize");
  if (!a.clouds.empty() && a.probes.empty()) throw est::EstimationError("--clouds needs --probes");
  if (a.method != "rprop" && a.method != "joint" && a.method != "both")
    throw est::EstimationError("--method must be rprop, joint or both");
  std::vector<util::OutputFile::Named> outputs = {{"--material-out", a.materialOut},
                                                  {"--surface-plot", a.surfacePlot},
                                                  {"--synthesize", a.synthesize}};
  util::OutputFile::checkAll(
      outputs, {{"--samples", a.samples}, {"--probes", a.probes}, {"--mesh", a.mesh}});
  est::ProbeModel::Options po;
  po.latticeDivisions = a.lattice;
  po.density = a.density;
  const auto model = std::make_shared<const est::ProbeModel>(loadMesh(a), po);
  const std::string source = !a.samples.empty() ? a.samples : a.probes;
  const std::vector<est::Sample> samples = !a.samples.empty() ? est::SamplesFile::read(a.samples)
                                           : !a.probes.empty()
                                               ? est::ProbeCsvFile::samples(a.probes, a.clouds)
                                               : synthesize(a, model);
  if (a.plotSample < 0 || a.plotSample > static_cast<int>(samples.size()))
    throw est::EstimationError("--plot-sample " + std::to_string(a.plotSample) +
                               " is outside [1, " + std::to_string(samples.size()) + "]");
  for (const est::Sample& s : samples) model->checkSample(s);
  std::cout << "mesh       " << model->mesh().numTets() << " tets, " << model->fixedNodes().size()
            << " nodes on the table, " << model->surfacePoints().size() << " surface points\n"
            << "samples    " << samples.size() << (a.synthesize.empty() ? " from " : " written to ")
            << (a.synthesize.empty() ? source : a.synthesize) << "\n";

  est::JointEstimator::Options jo;
  jo.initialE = a.initialE * kPaPerNdm2;
  jo.initialNu = a.initialNu;
  const est::JointEstimator joint(jo);
  std::vector<std::pair<std::string, est::Estimate>> rows;
  if (a.method != "joint") {
    est::RpropEstimator::Options ro;
    ro.initialE = jo.initialE;
    ro.initialNu = jo.initialNu;
    const est::RpropEstimator rprop(ro);
    std::unique_ptr<ProgressBar> bar;
    if (!a.quiet) {
      bar = std::make_unique<ProgressBar>(samples.size(), "Rprop per sample");
      bar->start();
    }
    for (size_t k = 0; k < samples.size(); ++k) {
      est::Estimate e = rprop.estimate(*model, samples[k]);
      joint.intervals(*model, {samples[k]}, e);
      rows.emplace_back("sample " + std::to_string(k + 1), e);
      if (bar) bar->update(k + 1);
    }
    if (bar) bar->finish();
    std::cout << "Rprop per sample (Algorithm 1):\n";
    for (const auto& [label, e] : rows) printEstimate(label, e);
  }
  est::Estimate result;
  if (a.method != "rprop") {
    result = joint.estimate(*model, samples, [&](int it, double E, double nu, double err) {
      if (!a.quiet)
        std::cerr << "joint iteration " << it << ": E " << E / kPaPerNdm2 << " N/dm^2, nu " << nu
                  << ", mean error " << err * 1e6 << " mm^2\n";
    });
    std::cout << "joint estimate over " << samples.size() << " samples:\n";
    printEstimate("joint", result);
    if (!a.noLeaveOneOut && samples.size() >= 2) printLeaveOneOut(a, *model, samples, joint);
  } else {
    // The material of an Rprop-only run: the median over the samples.
    std::vector<double> E, nu;
    for (const auto& row : rows) {
      E.push_back(row.second.youngsModulus);
      nu.push_back(row.second.poissonRatio);
    }
    std::nth_element(E.begin(), E.begin() + E.size() / 2, E.end());
    std::nth_element(nu.begin(), nu.begin() + nu.size() / 2, nu.end());
    result.youngsModulus = E[E.size() / 2];
    result.poissonRatio = nu[nu.size() / 2];
    joint.intervals(*model, samples, result);
  }
  if (!a.materialOut.empty()) {
    est::MaterialEstimate m;
    m.material.youngsModulus = result.youngsModulus;
    m.material.poissonRatio = result.poissonRatio;
    m.material.density = a.density;
    m.youngsModulusInterval << result.youngsModulus - result.youngsModulusHalfWidth,
        result.youngsModulus + result.youngsModulusHalfWidth;
    m.poissonRatioInterval << std::max(0.0, result.poissonRatio - result.poissonRatioHalfWidth),
        std::min(0.5, result.poissonRatio + result.poissonRatioHalfWidth);
    est::MaterialFile::write(a.materialOut, m);
    std::cout << "material   " << a.materialOut << "\n";
  }
  if (!a.surfacePlot.empty()) {
    const size_t k = a.plotSample > 0 ? static_cast<size_t>(a.plotSample - 1) : samples.size() - 1;
    writeSurfacePlot(a, *model, samples[k], result.youngsModulus, result.youngsModulus,
                     result.poissonRatio);
    std::cout << "plot       " << a.surfacePlot << "\n";
  }
}

}  // namespace

void addEstimateCommand(CLI::App& app) {
  auto a = std::make_shared<EstimateArgs>();
  CLI::App* c = app.add_subcommand(
      "estimate", "Estimate Young's modulus and Poisson ratio from probing samples (thesis 4.2)");
  c->add_option("--mesh", a->mesh, "Tet mesh of the object: Gmsh .msh or TetGen .node/.ele")
      ->check(CLI::ExistingPath);
  c->add_option("--box", a->box, "Instead of --mesh: a box SX SY SZ (m) on the table")->expected(3);
  c->add_option("--cells", a->cells, "Cubes per axis of --box (5 tets each)")
      ->capture_default_str()
      ->check(CLI::Range(1, 40));
  c->add_option("--samples", a->samples, "Samples file (docs/estimation.md)")
      ->check(CLI::ExistingFile);
  c->add_option("--probes", a->probes,
                "Instead of --samples: probing CSV of contact points and forces, each row's "
                "observation in its cloud column or in --clouds (docs/estimation.md)")
      ->check(CLI::ExistingFile);
  c->add_option("--clouds", a->clouds,
                "Observations of the --probes rows in order (.ply, .pcd, or .png with its .yaml) "
                "when the CSV has no cloud column")
      ->check(CLI::ExistingFile);
  c->add_option("--synthesize", a->synthesize,
                "Instead of --samples: simulate 10 samples (3..30 N down at the top centre) "
                "with --true-E/--true-nu/--noise, write them here and estimate from them");
  c->add_option("--true-E", a->trueE, "Young's modulus of --synthesize (N/dm^2)")
      ->capture_default_str();
  c->add_option("--true-nu", a->trueNu, "Poisson ratio of --synthesize")->capture_default_str();
  c->add_option("--noise", a->noise, "Noise of --synthesize: depth, force, contact, all, none");
  c->add_option("--seed", a->seed, "Noise seed of --synthesize")->capture_default_str();
  c->add_option("--method", a->method, "rprop (per sample), joint, or both")->capture_default_str();
  c->add_option("--initial-E", a->initialE, "Start of the optimisers (N/dm^2)")
      ->capture_default_str();
  c->add_option("--initial-nu", a->initialNu, "Start of the optimisers")->capture_default_str();
  c->add_option("--density", a->density, "Density written to the material file (kg/m^3)")
      ->capture_default_str();
  c->add_option("--lattice", a->lattice, "Surface points: lattice divisions per triangle edge")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  c->add_option("--material-out", a->materialOut, "Material file to write (docs/estimation.md)");
  c->add_option("--surface-plot", a->surfacePlot,
                "SVG of the error over (E, nu) for one sample (Figure 4.4)");
  c->add_option("--plot-sample", a->plotSample, "Sample of --surface-plot (1-based; 0: the last)")
      ->capture_default_str();
  c->add_option("--plot-grid", a->plotGrid, "Grid points per axis of --surface-plot")
      ->capture_default_str()
      ->check(CLI::Range(3, 101));
  c->add_flag("--no-leave-one-out", a->noLeaveOneOut,
              "Skip the leave-one-out force and displacement prediction (one joint estimate per "
              "sample)");
  c->add_flag("--quiet", a->quiet, "No progress output");
  c->callback([a] { runEstimate(*a); });
}

}  // namespace ompl_deform::cli
