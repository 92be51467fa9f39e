#pragma once
// The little text handling the sweep's flags and environment need: trimming, splitting a
// comma list, whole numbers (digits only: no sign, no spaces inside).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mitpar::sweep {

std::string trimmed(const std::string& text);

// "a, b,,c" -> {"a", "b", "", "c"}: every part trimmed, empty parts kept.
std::vector<std::string> split_list(const std::string& text, char separator = ',');

// None for anything but 1 to 19 digits.
std::optional<std::uint64_t> whole_number(const std::string& text);

}  // namespace mitpar::sweep
