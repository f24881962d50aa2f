#include "fogcal/report/progress.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <unistd.h>

namespace fogcal::report {

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0.0) return "?";
  if (s < 10.0) return fmt::format("{:.1f} s", s);
  if (s < 60.0) return fmt::format("{:.0f} s", s);
  const auto total = static_cast<long long>(std::llround(s));
  if (total < 3600) return fmt::format("{} min {:02d} s", total / 60, static_cast<int>(total % 60));
  return fmt::format("{} h {:02d} min", total / 3600, static_cast<int>((total % 3600) / 60));
}

ProgressReporter::ProgressReporter(std::FILE* out, ProgressOptions options)
    : out_(out), options_(options), mode_(options.mode) {
  if (out_ == nullptr) mode_ = ProgressMode::quiet;
  if (mode_ == ProgressMode::automatic) {
    mode_ = ::isatty(::fileno(out_)) != 0 ? ProgressMode::bar : ProgressMode::lines;
  }
  start_ = std::chrono::steady_clock::now();
}

ProgressReporter::~ProgressReporter() {
  finish();
}

double ProgressReporter::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressReporter::begin_locked(std::string_view label) {
  if (active_ && label == label_) return;
  end_locked();
  label_ = std::string(label);
  active_ = true;
  shown_ = false;
  fraction_ = 0.0;
  start_ = std::chrono::steady_clock::now();
  last_draw_s_ = -1e300;
}

void ProgressReporter::draw_locked(bool force) {
  if (mode_ == ProgressMode::quiet || !active_) return;
  const double el = elapsed_s();
  if (!shown_ && el < options_.delay_s) return;
  const double interval = mode_ == ProgressMode::bar ? options_.redraw_s : options_.line_interval_s;
  // The first line comes at delay_s; lines mode then waits a whole interval between lines.
  if (!force && shown_ && el - last_draw_s_ < interval) return;
  last_draw_s_ = el;
  const double f = fraction_;
  const std::string eta =
      f > 0.0 && f < 1.0 ? ", ETA " + format_duration(el * (1.0 - f) / f) : std::string();
  if (mode_ == ProgressMode::bar) {
    const int filled = static_cast<int>(std::floor(f * options_.width));
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(options_.width - filled), '.');
    fmt::print(out_, "\r{} [{}] {:3.0f} %  {}{}\x1b[K", label_, bar, 100.0 * f, format_duration(el),
               eta);
  } else {
    fmt::print(out_, "{}: {:.0f} % after {}{}\n", label_, 100.0 * f, format_duration(el), eta);
  }
  std::fflush(out_);
  shown_ = true;
}

void ProgressReporter::end_locked() {
  if (!active_) return;
  if (shown_ && mode_ != ProgressMode::quiet) {
    fraction_ = 1.0;
    if (mode_ == ProgressMode::bar) {
      draw_locked(true);
      fmt::print(out_, "\n");
    } else {
      fmt::print(out_, "{}: done in {}\n", label_, format_duration(elapsed_s()));
    }
    std::fflush(out_);
  }
  active_ = false;
  shown_ = false;
}

void ProgressReporter::stage(std::string_view label) {
  const std::lock_guard<std::mutex> lock(mutex_);
  begin_locked(label);
}

void ProgressReporter::update(double fraction) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!active_) begin_locked(label_);
  fraction_ = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0);
  draw_locked(false);
}

void ProgressReporter::update(std::string_view label, double fraction) {
  const std::lock_guard<std::mutex> lock(mutex_);
  begin_locked(label);
  fraction_ = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0);
  draw_locked(false);
}

void ProgressReporter::finish() {
  const std::lock_guard<std::mutex> lock(mutex_);
  end_locked();
}

std::function<void(double)> ProgressReporter::fraction(std::string label) {
  return [this, label = std::move(label)](double f) { update(label, f); };
}

std::function<void(int, int)> ProgressReporter::counter(std::string label) {
  return [this, label = std::move(label)](int done, int total) {
    update(label, total > 0 ? static_cast<double>(done) / total : 0.0);
  };
}

std::function<void(const std::string&, double)> ProgressReporter::staged() {
  return [this](const std::string& label, double f) { update(label, f); };
}

std::function<void(const std::string&, int, int)> ProgressReporter::staged_counter() {
  return [this](const std::string& label, int done, int total) {
    update(label, total > 0 ? static_cast<double>(done) / total : 0.0);
  };
}

}  // namespace fogcal::report
