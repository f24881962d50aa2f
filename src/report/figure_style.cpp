#include "fogcal/report/figure_style.hpp"

#include <array>
#include <cctype>

namespace fogcal::report {

namespace {

struct Entry {
  std::string_view key, label, short_label, color;
  int point_type, open_point_type, dash;
};

// Okabe-Ito: vermillion, orange, reddish purple, blue, bluish green, sky blue, black.
constexpr std::array<Entry, 9> kStyles = {{
    {"nafsa", "NAFSA", "NAFSA", "#D55E00", 7, 6, 0},
    {"oafsa", "OAFSA", "OAFSA", "#E69F00", 5, 4, 2},
    {"safsa", "SAFSA", "SAFSA", "#CC79A7", 9, 8, 4},
    {"lm", "LM", "LM", "#0072B2", 13, 12, 0},
    {"turntable", "conventional (turntable)", "turntable", "#009E73", 11, 10, 5},
    {"conventional", "conventional (turntable)", "conventional", "#009E73", 11, 10, 5},
    {"stale preset", "stale preset", "stale preset", "#56B4E9", 15, 14, 3},
    {"truth", "truth (exact coefficients)", "truth", "#000000", 3, 3, 0},
    {"reference", "DGPS reference", "DGPS", "#999999", 1, 1, 0},
}};

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

MethodStyle method_style(std::string_view name) {
  const std::string key = lower(name);
  for (const Entry& s : kStyles) {
    if (s.key == key) {
      return {std::string(s.label), std::string(s.short_label), std::string(s.color),
              s.point_type,         s.open_point_type,          s.dash};
    }
  }
  // Others (pagmo peers, user files): a palette colour and a marker chosen from the name
  // (Okabe-Ito without its yellow, which is unreadable on white).
  constexpr std::array<int, 6> kPoints = {2, 1, 12, 14, 8, 4};
  constexpr std::array<std::size_t, 7> kColours = {6, 5, 7, 3, 1, 2, 0};
  std::size_t h = 0;
  for (char c : key) h = h * 31 + static_cast<unsigned char>(c);
  const int pt = kPoints[h % kPoints.size()];
  return {gnuplot_literal(name),
          gnuplot_literal(name),
          std::string(kOkabeIto[kColours[h % kColours.size()]]),
          pt,
          pt,
          static_cast<int>(h % 3)};
}

void apply_style(Series& s, std::string_view name, bool open) {
  const MethodStyle st = method_style(name);
  s.color = st.color;
  s.point_type = open ? st.open_point_type : st.point_type;
  s.dash = st.dash;
}

}  // namespace fogcal::report
