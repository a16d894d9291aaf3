// docksim sweep — a word for a POSIX shell command line (job scripts, plotting commands).
#pragma once

#include <string>

namespace docksim::sweep {

// 'text' with every ' written as '\'' : the shell reads it back as exactly `s`.
inline std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace docksim::sweep
