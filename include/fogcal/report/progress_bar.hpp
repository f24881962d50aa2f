/// @file
/// A text progress bar for long Monte Carlo runs. The library never prints: this only formats
/// and decides; the CLI writes the text to stderr. The bar appears once a job has run for more
/// than `delay_s` (1 s by default), so quick jobs stay silent.
#pragma once

#include <chrono>
#include <string>

namespace fogcal::report {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label, double delay_s = 1.0, int width = 40)
      : label_(std::move(label)),
        delay_s_(delay_s),
        width_(width),
        start_(std::chrono::steady_clock::now()) {}

  /// The text to write for this update ("\r[####    ] 12/100 label"), or empty when the bar
  /// should not (yet) be shown.
  std::string update(int done, int total) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (elapsed < delay_s_ && !shown_) return {};
    if (total <= 0) return {};
    shown_ = true;
    const int filled = static_cast<int>(static_cast<long long>(width_) * done / total);
    std::string s = "\r[";
    s.append(static_cast<std::size_t>(filled), '#');
    s.append(static_cast<std::size_t>(width_ - filled), ' ');
    s += "] " + std::to_string(done) + "/" + std::to_string(total) + " " + label_;
    return s;
  }
  /// Text that ends the bar (a newline) when it was shown.
  std::string finish() const { return shown_ ? "\n" : ""; }
  bool shown() const { return shown_; }
  const std::string& label() const { return label_; }

 private:
  std::string label_;
  double delay_s_;
  int width_;
  std::chrono::steady_clock::time_point start_;
  bool shown_ = false;
};

}  // namespace fogcal::report
