#include "fogcal/io/axes_map.hpp"

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "io/detail/line_scanner.hpp"

namespace fogcal {

double AxesMap::determinant() const {
  // Sign of the permutation (its inversions) times the product of the signs.
  int inversions = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j)
      inversions += from[static_cast<std::size_t>(i)] > from[static_cast<std::size_t>(j)];
  }
  return (inversions % 2 ? -1.0 : 1.0) * sign[0] * sign[1] * sign[2];
}

std::string AxesMap::text() const {
  std::string s;
  for (std::size_t i = 0; i < 3; ++i) {
    if (i) s += ',';
    if (sign[i] < 0) s += '-';
    s += static_cast<char>('x' + from[i]);
  }
  return s;
}

AxesMap parse_axes_map(std::string_view text, std::string_view field) {
  std::vector<std::string_view> parts;
  io::detail::split(text, ',', parts);
  auto bad = [&](std::string_view why) {
    throw_option_error(field, fmt::format("'{}': {}; expected three of x,y,z each once with an "
                                          "optional sign, fogcal's x,y,z in that order (e.g. "
                                          "y,x,-z: fogcal's x = the file's y)",
                                          text, why));
  };
  if (parts.size() != 3) bad(fmt::format("{} entries", parts.size()));
  AxesMap m;
  std::array<bool, 3> seen{};
  for (std::size_t i = 0; i < 3; ++i) {
    std::string_view p = io::detail::trim(parts[i]);
    m.sign[i] = 1.0;
    if (!p.empty() && (p.front() == '-' || p.front() == '+')) {
      if (p.front() == '-') m.sign[i] = -1.0;
      p.remove_prefix(1);
    }
    if (p.size() != 1 || p[0] < 'x' || p[0] > 'z') bad(fmt::format("unknown axis '{}'", parts[i]));
    const int a = p[0] - 'x';
    if (seen[static_cast<std::size_t>(a)]) bad(fmt::format("axis {} given twice", p));
    seen[static_cast<std::size_t>(a)] = true;
    m.from[i] = a;
  }
  if (m.determinant() < 0) {
    throw_option_error(
        field, fmt::format("'{}' mirrors the frame (determinant -1: a right-handed triad would "
                           "become left-handed, and turns and Earth-rate directions would change "
                           "sign); a body-frame change is a rotation: flip the sign of one more "
                           "axis or swap two more (e.g. FRD to fogcal's RFU is y,x,-z)",
                           text));
  }
  return m;
}

}  // namespace fogcal
