#include "fogcal/noise/noise_model_file.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fogcal/core/error.hpp"
#include "fogcal/core/json_file.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/noise/datasheet.hpp"

namespace fogcal::noise {

namespace {

using nlohmann::json;

// One datasheet key of an axis object: where it goes in NoiseTerms and its conversion.
struct Key {
  std::string_view name;
  double NoiseTerms::*member;  // nullptr: the Gauss-Markov sigma / tau
  double (*to_terms)(double);
  double (*from_terms)(double);
};

double identity(double v) {
  return v;
}
double accel(double v) {
  return datasheet::accel_from_ug(v);
}
double ug(double v) {
  return datasheet::ug_from_accel(v);
}

constexpr std::array<Key, 5> kGyroKeys = {{
    {"arw_deg_rth", &NoiseTerms::white, datasheet::white_from_arw_deg_rth,
     datasheet::arw_deg_rth_from_white},
    {"bias_instability_dph", &NoiseTerms::flicker, identity, identity},
    {"rrw_dph_rth", &NoiseTerms::random_walk, datasheet::random_walk_from_rrw_dph_rth,
     datasheet::rrw_dph_rth_from_random_walk},
    {"quantisation_arcsec", &NoiseTerms::quantisation, datasheet::quantisation_from_arcsec,
     datasheet::arcsec_from_quantisation},
    {"rate_ramp_dph_per_h", &NoiseTerms::ramp, datasheet::ramp_from_dph_per_h,
     datasheet::dph_per_h_from_ramp},
}};
constexpr std::array<Key, 5> kAccelKeys = {{
    {"vrw_ug_rthz", &NoiseTerms::white, datasheet::white_from_vrw_ug_rthz,
     datasheet::vrw_ug_rthz_from_white},
    {"bias_instability_ug", &NoiseTerms::flicker, accel, ug},
    {"rrw_ug_rts", &NoiseTerms::random_walk, accel, ug},
    {"quantisation_ug_s", &NoiseTerms::quantisation, accel, ug},
    {"rate_ramp_ug_per_s", &NoiseTerms::ramp, accel, ug},
}};

struct Sensor {
  std::string_view name;  // "gyro" / "accel"
  std::array<std::string_view, 3> axes;
  const std::array<Key, 5>& keys;
  std::string_view gm_sigma_key;  // gauss_markov_dph / gauss_markov_ug
  double (*gm_to)(double);
  double (*gm_from)(double);
};

const Sensor kGyro{"gyro", {"gx", "gy", "gz"}, kGyroKeys, "gauss_markov_dph", identity, identity};
const Sensor kAccel{"accel", {"ax", "ay", "az"}, kAccelKeys, "gauss_markov_ug", accel, ug};
constexpr std::string_view kGmTauKey = "gauss_markov_tau_s";

// Beyond any real sensor, and far below what overflows the simulation (1e300 deg/sqrt(h) made
// NaN samples): the bound of the datasheet flags (--arw ...), in the file's datasheet units.
constexpr double kMaxFigure = 1e6;
constexpr double kMaxTimeS = 1e12;  // a correlation time: some 30 000 years

double number(const json& v, std::string_view source, const std::string& field,
              double max = kMaxFigure) {
  if (!v.is_number()) {
    throw_input_error(source, 0, fmt::format("'{}' must be a number, got {}", field, v.dump()));
  }
  const double d = v.get<double>();
  if (!std::isfinite(d) || d < 0.0) {
    throw_input_error(source, 0, fmt::format("'{}' = {} must be a finite number >= 0", field, d));
  }
  if (d > max) {
    throw_input_error(
        source, 0,
        fmt::format("'{}' = {:g} is beyond any physical sensor (at most {:g})", field, d, max));
  }
  return d;
}

bool is_axis_key(const Sensor& s, const std::string& key) {
  for (auto a : s.axes) {
    if (key == a) return true;
  }
  return false;
}

NoiseTerms parse_axis(const json& obj, const Sensor& s, std::string_view source,
                      const std::string& path) {
  if (!obj.is_object()) {
    throw_input_error(source, 0, fmt::format("'{}' must be an object", path));
  }
  NoiseTerms t;
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const std::string field = fmt::format("{}.{}", path, it.key());
    bool known = false;
    for (const Key& k : s.keys) {
      if (it.key() == k.name) {
        t.*(k.member) = k.to_terms(number(it.value(), source, field));
        known = true;
      }
    }
    if (it.key() == s.gm_sigma_key) {
      t.gauss_markov.sigma = s.gm_to(number(it.value(), source, field));
      known = true;
    } else if (it.key() == kGmTauKey) {
      t.gauss_markov.tau_s = number(it.value(), source, field, kMaxTimeS);
      known = true;
    }
    if (!known) {
      throw_input_error(source, 0, fmt::format("unknown key '{}'", field));
    }
  }
  if (t.gauss_markov.sigma > 0.0 && !(t.gauss_markov.tau_s > 0.0)) {
    throw_input_error(source, 0,
                      fmt::format("'{}.{}' must be > 0 when '{}.{}' is set", path, kGmTauKey, path,
                                  s.gm_sigma_key));
  }
  return t;
}

std::array<NoiseTerms, 3> parse_sensor(const json& obj, const Sensor& s, std::string_view source) {
  const std::string name(s.name);
  if (!obj.is_object()) throw_input_error(source, 0, fmt::format("'{}' must be an object", name));
  bool per_axis = false, shorthand = false;
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    (is_axis_key(s, it.key()) ? per_axis : shorthand) = true;
  }
  std::array<NoiseTerms, 3> out;
  if (per_axis && shorthand) {
    throw_input_error(source, 0,
                      fmt::format("'{}' mixes axis objects ({}, {}, {}) with keys for all axes",
                                  name, s.axes[0], s.axes[1], s.axes[2]));
  }
  if (per_axis) {
    for (std::size_t a = 0; a < 3; ++a) {
      const std::string axis(s.axes[a]);
      if (!obj.contains(axis)) {
        throw_input_error(source, 0, fmt::format("'{}' lacks the axis '{}'", name, axis));
      }
      out[a] = parse_axis(obj.at(axis), s, source, fmt::format("{}.{}", name, axis));
    }
  } else {
    out[0] = out[1] = out[2] = parse_axis(obj, s, source, name);
  }
  return out;
}

json axis_json(const NoiseTerms& t, const Sensor& s) {
  json j = json::object();
  for (const Key& k : s.keys) j[std::string(k.name)] = k.from_terms(t.*(k.member));
  if (t.gauss_markov.sigma > 0.0) {
    j[std::string(s.gm_sigma_key)] = s.gm_from(t.gauss_markov.sigma);
    j[std::string(kGmTauKey)] = t.gauss_markov.tau_s;
  }
  return j;
}

ImuNoiseModel parse_model(const json& j, std::string_view source) {
  if (!j.is_object()) throw_input_error(source, 0, "a noise model must be a JSON object");
  ImuNoiseModel m;
  bool have_gyro = false;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it.key() == "gyro") {
      m.gyro = parse_sensor(it.value(), kGyro, source);
      have_gyro = true;
    } else if (it.key() == "accel") {
      m.accel = parse_sensor(it.value(), kAccel, source);
    } else if (it.key() == "flicker") {
      const json& f = it.value();
      if (!f.is_object()) throw_input_error(source, 0, "'flicker' must be an object");
      for (auto fi = f.begin(); fi != f.end(); ++fi) {
        const std::string field = "flicker." + fi.key();
        if (fi.key() == "tau_min_s") {
          m.flicker.tau_min_s = number(fi.value(), source, field, kMaxTimeS);
        } else if (fi.key() == "tau_max_s") {
          m.flicker.tau_max_s = number(fi.value(), source, field, kMaxTimeS);
        } else if (fi.key() == "per_decade") {
          if (!fi.value().is_number_integer()) {
            throw_input_error(source, 0, fmt::format("'{}' must be an integer", field));
          }
          m.flicker.per_decade = fi.value().get<int>();
        } else {
          throw_input_error(source, 0, fmt::format("unknown key '{}'", field));
        }
      }
      try {
        m.flicker.validate("flicker");
      } catch (const OptionError& e) {
        throw_input_error(source, 0, e.what());
      }
    } else {
      throw_input_error(source, 0,
                        fmt::format("unknown key '{}' (expected gyro, accel, flicker)", it.key()));
    }
  }
  if (!have_gyro) throw_input_error(source, 0, "the key 'gyro' is required");
  return m;
}

}  // namespace

ImuNoiseModel noise_model_from_json(const json& j, std::string_view source) {
  if (j.is_object() && j.contains("noise_model")) {
    // A report embedding its model (`fogcal allan --json`): the model is that member, the
    // report's other members are not read.
    return parse_model(j.at("noise_model"), fmt::format("{} (noise_model)", source));
  }
  if (j.is_object() && j.contains("axes") && !j.contains("gyro")) {
    const auto note = j.find("noise_model_note");
    throw_input_error(
        source, 0,
        fmt::format("an Allan report without a noise model{}",
                    note != j.end() && note->is_string() ? " (" + note->get<std::string>() + ")"
                                                         : std::string()));
  }
  return parse_model(j, source);
}

ImuNoiseModel read_noise_model(const std::filesystem::path& path) {
  return with_json_errors(
      path.string(), [&] { return noise_model_from_json(read_json_file(path), path.string()); });
}

nlohmann::json to_json(const ImuNoiseModel& m) {
  json j = json::object();
  json g = json::object();
  for (std::size_t a = 0; a < 3; ++a) g[std::string(kGyro.axes[a])] = axis_json(m.gyro[a], kGyro);
  j["gyro"] = g;
  if (m.accel) {
    json acc = json::object();
    for (std::size_t a = 0; a < 3; ++a) {
      acc[std::string(kAccel.axes[a])] = axis_json((*m.accel)[a], kAccel);
    }
    j["accel"] = acc;
  }
  j["flicker"] = {{"tau_min_s", m.flicker.tau_min_s},
                  {"tau_max_s", m.flicker.tau_max_s},
                  {"per_decade", m.flicker.per_decade}};
  return j;
}

void write_noise_model(const std::filesystem::path& path, const ImuNoiseModel& model, bool force) {
  write_text_file(path, to_json(model).dump(2) + "\n", force);
}

ImuNoiseModel paper_gyro_noise() {
  ImuNoiseModel m;
  NoiseTerms t;
  t.white = datasheet::white_from_arw_deg_rth(0.0005);
  t.flicker = 0.005;
  m.gyro = {t, t, t};
  return m;
}

}  // namespace fogcal::noise
