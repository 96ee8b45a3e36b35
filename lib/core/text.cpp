#include "core/text.hpp"

#include <cstdarg>
#include <cstdio>
#include <vector>

namespace sf {

std::string formatted(const char *format, ...)
{
  va_list args, again;
  va_start(args, format);
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  std::vector<char> text(n > 0 ? n + 1 : 1);
  std::vsnprintf(text.data(), text.size(), format, again);
  va_end(again);
  return std::string(text.data(), n > 0 ? n : 0);
}

} // namespace sf
