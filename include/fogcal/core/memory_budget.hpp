/// @file
/// Sizes implied by options or files are checked against memory before anything is allocated:
/// a simulation of 10^9 samples or a log that would not fit is refused with the numbers, not
/// met by `bad_alloc` (or the machine's swap) minutes later.
#pragma once

#include <cstdint>
#include <string_view>

namespace fogcal {

/// The memory one job may plan to hold: half the machine's physical memory.
std::uint64_t memory_budget_bytes();

/// OptionError naming `field` when `count` items of `bytes_each` exceed the budget (or `count`
/// is not finite); `advice` says what to change.
void require_fits_in_memory(std::string_view field, double count, double bytes_each,
                            std::string_view advice);

}  // namespace fogcal
