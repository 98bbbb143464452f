#pragma once
// One exception hierarchy for everything a user can get wrong or a solver can fail at.
#include <stdexcept>
#include <string>

namespace odyn {

/// Base of every exception odyn throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An element's data is invalid or refers to something that does not exist.
/// The message names the element's kind and name.
class ModelError : public Error {
 public:
  ModelError(const std::string& kind, const std::string& name, const std::string& what)
      : Error(kind + " '" + name + "': " + what), kind_(kind), element_(name) {}
  const std::string& kind() const { return kind_; }
  const std::string& element() const { return element_; }

 private:
  std::string kind_;
  std::string element_;
};

/// A model input file is malformed or names something that does not exist. The message
/// starts with "FILE:LINE:COLUMN: ".
class InputError : public Error {
 public:
  InputError(const std::string& file, int line, int column, const std::string& what)
      : Error(line > 0 ? file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + what : file + ": " + what),
        file_(file), line_(line) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  /// The same error with a note after its message (the include chain of a part's error).
  InputError withNote(const std::string& note) const { return InputError(std::string(what()) + note, file_, line_); }

 private:
  InputError(const std::string& message, const std::string& file, int line) : Error(message), file_(file), line_(line) {}
  std::string file_;
  int line_;
};

/// A parameter override (`--set element.key=value`) that does not fit the model: no such
/// element or key, a value of another type than the file's. The message starts with the
/// override as given ("--set clutch.mu=abc: ...").
class OverrideError : public Error {
 public:
  using Error::Error;
};

/// An analysis could not reach its answer: no convergence, a singular matrix.
class AnalysisError : public Error {
 public:
  using Error::Error;
};

/// Results could not be written (a folder that cannot be created, a full disk): not the
/// model's fault; the command line exits with its own code for it.
class OutputError : public Error {
 public:
  using Error::Error;
};

/// A force, rate or residual came out NaN or infinite. The message names the element (or
/// the quantity) that produced it. Integrators do not retry with a smaller step: a
/// non-finite value is a defect of the model's data, not of the step size.
class NonFiniteError : public AnalysisError {
 public:
  using AnalysisError::AnalysisError;
};

}  // namespace odyn
