#pragma once
// Typed errors. Library code throws these and never exits; the command line maps them to
// exit codes (InputError -> 2, everything else -> 1).
#include <stdexcept>
#include <string>

namespace bedshear {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The user's input is wrong. `where` names the file, line or key; `remedy` says what to do.
class InputError : public Error {
 public:
  InputError(std::string where, const std::string& what, std::string remedy)
      : Error(where + ": " + what + (remedy.empty() ? "" : "\n  remedy: " + remedy)),
        where_(std::move(where)),
        problem_(what),
        remedy_(std::move(remedy)) {}
  const std::string& where() const { return where_; }
  const std::string& problem() const { return problem_; }
  const std::string& remedy() const { return remedy_; }

 private:
  std::string where_;
  std::string problem_;
  std::string remedy_;
};

// A file could not be read or written.
class IoError : public Error {
 public:
  using Error::Error;
};

// The numerics failed (a solver did not converge, a state became non-finite).
class NumericalError : public Error {
 public:
  using Error::Error;
};

}  // namespace bedshear
