// `ompl-deform predict`: mean and standard deviation of a GP cost model for rows a user gives.
#include <chrono>
#include <iostream>

#include "ompl_deform/cli/Commands.h"
#include "ompl_deform/gp/CostModel.h"
#include "ompl_deform/gp/PredictionFile.h"
#include "ompl_deform/util/OutputFile.h"

namespace ompl_deform::cli {
namespace {

struct PredictArgs {
  std::string model, in, out;
  int threads = 0;
};

void runPredict(const PredictArgs& a) {
  util::OutputFile::checkAll({{"--out", a.out}}, {{"--model", a.model}, {"--in", a.in}});
  const gp::CostModelPtr model = gp::CostModel::read(a.model);
  const Eigen::MatrixXd rows = gp::PredictionFile::readRows(a.in, model->dim(), model->radius());
  const auto t0 = std::chrono::steady_clock::now();
  Eigen::VectorXd mean, var;
  model->predictBatch(rows, mean, var, a.threads);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  gp::PredictionFile::write(a.out, model->dim(), rows, mean, var);
  std::cout << "predicted " << rows.rows() << " rows with " << a.model << " ("
            << gp::toString(model->strategy()) << ", dim " << model->dim() << ") in " << secs
            << " s; wrote " << a.out << "\n";
}

}  // namespace

void addPredictCommand(CLI::App& app) {
  auto a = std::make_shared<PredictArgs>();
  CLI::App* c = app.add_subcommand(
      "predict",
      "Predict the deformation cost of chosen trajectories with a trained model: reads one row "
      "per line, the input columns of the model's data set (theta_s,theta_e,l in 2D; "
      "theta_s,phi_s,theta_e,phi_e,l in 3D; radians and metres; an optional header line naming "
      "them), writes CSV with the inputs, mean and sd (J) per row");
  c->add_option("--model", a->model, "Model file (from train)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--in", a->in, "Rows to predict (CSV)")->required()->check(CLI::ExistingFile);
  c->add_option("--out", a->out, "Predictions to write (CSV, written atomically)")->required();
  c->add_option("--threads", a->threads, "Prediction threads (0: all cores)")
      ->capture_default_str();
  c->callback([a] { runPredict(*a); });
}

}  // namespace ompl_deform::cli
