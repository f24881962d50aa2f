#include "fogcal/core/memory_budget.hpp"

#include <unistd.h>

#include <cmath>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"

namespace fogcal {

std::uint64_t memory_budget_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return std::uint64_t{4} << 30;  // unknown: assume 8 GiB
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) / 2;
}

void require_fits_in_memory(std::string_view field, double count, double bytes_each,
                            std::string_view advice) {
  const double need = count * bytes_each;
  const auto budget = static_cast<double>(memory_budget_bytes());
  if (!std::isfinite(need) || need > budget) {
    throw_option_error(field, fmt::format("{:.3g} samples would need {:.3g} GiB, more than the "
                                          "{:.3g} GiB this job may hold (half the memory); {}",
                                          count, need / (1u << 30), budget / (1u << 30), advice));
  }
}

}  // namespace fogcal
