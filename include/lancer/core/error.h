// User-facing errors: bad scene input and bad command-line arguments (both exit with code 2).
#pragma once

#include <stdexcept>
#include <string>

namespace lancer {

/// Bad scene input; the message names the file and where in it (line/column or JSON path).
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad command-line usage (an option out of range, a missing argument).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace lancer
