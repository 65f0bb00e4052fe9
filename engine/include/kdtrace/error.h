// The one exception type for bad input: it names the file (or option) and the problem. The CLI
// turns it into a message on stderr and exit code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace kdtrace {

class InputError : public std::runtime_error {
 public:
  /// `where` is a file path or an option name; `what` says what is wrong with it.
  InputError(const std::string& where, const std::string& what)
      : std::runtime_error(where + ": " + what), where_(where) {}
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

}  // namespace kdtrace
