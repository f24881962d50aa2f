// fogcal inspect: per-position mean rates and norms of a static data set and, given
// coefficients, the indicators sigma and rms.
#include <cmath>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli_options.hpp"
#include "commands.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/io/static_data.hpp"
#include "fogcal/model/coefficients.hpp"
#include "fogcal/model/fog_model.hpp"
#include "fogcal/model/indicator.hpp"

namespace fogcal::cli {

namespace {

struct InspectArgs {
  std::string file;
  std::string coefficients;
  std::string json;
  bool force = false;
  StaticDataOptions data;
};

void run(const InspectArgs& a) {
  declare_outputs({a.json}, {}, a.force);
  const StaticData data = load_static_data(a.file, a.data);
  const StaticPositions& p = data.positions;
  const bool have_c = !a.coefficients.empty();
  const Coefficients c = have_c ? read_coefficients(a.coefficients) : Coefficients::ideal(1.0);
  nlohmann::ordered_json j;
  j["file"] = a.file;
  j["positions"] = p.size();
  j["quadric_rank"] = p.quadric_rank();
  fmt::print("{}: {} static positions (quadric rank {} of 9 needed)\n", a.file, p.size(),
             p.quadric_rank());
  fmt::print("{:>8} {:>9} {:>16} {:>16} {:>16} {:>14}{}\n", "position", "dwell_s", "Ngx", "Ngy",
             "Ngz", "|N|", have_c ? "  |w_hat| deg/h   r_k deg/h" : "");
  auto rows = nlohmann::ordered_json::array();
  const Eigen::VectorXd r = norm_residuals(c.data(), p.N);
  for (int k = 0; k < p.size(); ++k) {
    const Eigen::Vector3d n = p.N.row(k).transpose();
    const auto ks = static_cast<std::size_t>(k);
    nlohmann::ordered_json row;
    row["position"] = p.labels[ks];
    row["dwell_s"] = p.dwell_s[ks];
    row["N"] = {n[0], n[1], n[2]};
    row["norm"] = n.norm();
    std::string extra;
    if (have_c) {
      const Eigen::Vector3d w = compensate(c, n);
      row["w_hat_dph"] = {w[0], w[1], w[2]};
      row["w_hat_norm_dph"] = w.norm();
      row["residual_dph"] = r[k];
      extra = fmt::format("  {:14.8f} {:+12.3e}", w.norm(), r[k]);
    }
    rows.push_back(row);
    fmt::print("{:>8} {:9.2f} {:16.6f} {:16.6f} {:16.6f} {:14.6f}{}\n", p.labels[ks], p.dwell_s[ks],
               n[0], n[1], n[2], n.norm(), extra);
  }
  j["rows"] = rows;
  if (have_c) {
    const double sigma = indicator_sigma(c.data(), p.N);
    const double rms = indicator_rms(c.data(), p.N);
    j["sigma"] = sigma;
    j["rms"] = rms;
    j["coefficients"] = a.coefficients;
    fmt::print(
        "indicators with {}: sigma = {:.6e} (deg/h)^2, rms = {:.6e} (deg/h)^2, "
        "max |r_k| = {:.3e} deg/h\n",
        a.coefficients, sigma, rms, r.cwiseAbs().maxCoeff());
  }
  if (!a.json.empty()) {
    write_text_file(a.json, j.dump(2) + "\n", a.force);
    fmt::print("wrote {}\n", a.json);
  }
}

}  // namespace

void register_inspect(CLI::App& app) {
  auto args = std::make_shared<InspectArgs>();
  CLI::App* sub = app.add_subcommand(
      "inspect",
      "Per-position mean rates and norms of a positions CSV, samples CSV or PSINS log; "
      "with --coefficients also the indicators sigma and rms");
  sub->add_option("FILE", args->file, "Positions CSV, samples CSV or PSINS .imu")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--coefficients", args->coefficients, "Coefficients JSON to compensate with")
      ->check(CLI::ExistingFile);
  add_static_data_options(*sub, args->data);
  sub->add_option("--json", args->json, "Write the summary as JSON");
  sub->add_flag("--force", args->force, "Overwrite an existing output");
  sub->callback([args] { run(*args); });
}

}  // namespace fogcal::cli
