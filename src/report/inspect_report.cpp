#include "fogcal/report/inspect_report.hpp"

#include <fmt/format.h>

#include "fogcal/model/fog_model.hpp"
#include "fogcal/model/indicator.hpp"

namespace fogcal::report {

InspectReport inspect_report(const StaticPositions& p, const std::string& file,
                             const std::optional<Coefficients>& c,
                             const std::string& coefficients_file) {
  InspectReport out;
  nlohmann::ordered_json& j = out.json;
  j["file"] = file;
  j["positions"] = p.size();
  j["quadric_rank"] = p.quadric_rank();
  j["warnings"] = p.warnings;  // gaps, splits and drops of a samples log
  std::string& t = out.text;
  t = fmt::format("{}: {} static positions (quadric rank {} of 9 needed)\n", file, p.size(),
                  p.quadric_rank());
  t += fmt::format("{:>8} {:>9} {:>16} {:>16} {:>16} {:>14}{}\n", "position", "dwell_s", "Ngx",
                   "Ngy", "Ngz", "|N|", c ? "  |w_hat| deg/h   r_k deg/h" : "");
  auto rows = nlohmann::ordered_json::array();
  const Eigen::VectorXd r = norm_residuals((c ? *c : Coefficients::ideal(1.0)).data(), p.N);
  for (int k = 0; k < p.size(); ++k) {
    const Eigen::Vector3d n = p.N.row(k).transpose();
    const auto ks = static_cast<std::size_t>(k);
    nlohmann::ordered_json row;
    row["position"] = p.labels[ks];
    row["dwell_s"] = p.dwell_s[ks];
    row["N"] = {n[0], n[1], n[2]};
    row["norm"] = n.norm();
    std::string extra;
    if (c) {
      const Eigen::Vector3d w = compensate(*c, n);
      row["w_hat_dph"] = {w[0], w[1], w[2]};
      row["w_hat_norm_dph"] = w.norm();
      row["residual_dph"] = r[k];
      extra = fmt::format("  {:14.8f} {:+12.3e}", w.norm(), r[k]);
    }
    rows.push_back(row);
    t += fmt::format("{:>8} {:9.2f} {:16.6f} {:16.6f} {:16.6f} {:14.6f}{}\n", p.labels[ks],
                     p.dwell_s[ks], n[0], n[1], n[2], n.norm(), extra);
  }
  j["rows"] = rows;
  if (c) {
    const double sigma = indicator_sigma(c->data(), p.N);
    const double rms = indicator_rms(c->data(), p.N);
    j["sigma"] = sigma;
    j["rms"] = rms;
    j["coefficients"] = coefficients_file;
    t += fmt::format(
        "indicators with {}: sigma = {:.6e} (deg/h)^2, rms = {:.6e} (deg/h)^2, "
        "max |r_k| = {:.3e} deg/h\n",
        coefficients_file, sigma, rms, r.cwiseAbs().maxCoeff());
  }
  return out;
}

}  // namespace fogcal::report
