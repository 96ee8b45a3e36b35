#pragma once
// printf-style formatting into a std::string (progress lines built before they are printed).
#include <string>

namespace sf {

[[gnu::format(printf, 1, 2)]] std::string formatted(const char *format, ...);

} // namespace sf
