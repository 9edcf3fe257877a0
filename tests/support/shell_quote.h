#pragma once
// Text quoted for the shell (std::system), so that paths with blanks or quotes pass as one word.
#include <string>

namespace pdamp::test {

/// `text` in single quotes, each ' in it written '\''.
inline std::string quoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace pdamp::test
