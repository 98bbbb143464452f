#pragma once
// PObject: the root of the element hierarchy (the paper's top class, section 3).
#include <string>
#include <string_view>

namespace odyn {

class ElementDirectory;

/// Every model element is a PObject with a unique name and a kind.
/// The model drives each element through the lifecycle of the paper's Fig. 2:
/// indexing (by the model), resolveReferences() (Resolve_Ref: find the bodies and markers
/// it refers to) and initialize() (check its own data). After that it is immutable.
class PObject {
 public:
  explicit PObject(std::string name);
  virtual ~PObject() = default;
  PObject(const PObject&) = delete;
  PObject& operator=(const PObject&) = delete;

  const std::string& name() const { return name_; }
  /// The element's kind as a user writes it ("revolute", "body", "spring_damper").
  virtual std::string_view kind() const = 0;

  /// Resolve_Ref: look up referenced objects. Throws ModelError naming this element.
  virtual void resolveReferences(const ElementDirectory& /*directory*/) {}
  /// Initialize: validate parameters. Throws ModelError naming this element.
  virtual void initialize() {}

  /// Integer discrete states (modes) this element owns, such as a switch or a lock flag.
  /// The model gives them slots in the mode vector; elements read them back by offset.
  virtual int numModes() const { return 0; }
  /// Initial values of the element's modes (numModes() entries).
  virtual void initialModes(int* modes) const {
    for (int k = 0; k < numModes(); ++k) modes[k] = 0;
  }
  /// Data that is legal but probably a mistake (a spring of zero free length), as one
  /// sentence for the user; "" when there is none. Asked after initialize().
  virtual std::string dataWarning() const { return ""; }
  /// First slot of this element's modes, -1 when it has none.
  int modeOffset() const { return modeOffset_; }

 protected:
  /// Throws ModelError("<kind> '<name>': <what>").
  [[noreturn]] void fail(const std::string& what) const;

 private:
  friend class Model;
  std::string name_;
  int modeOffset_ = -1;
};

}  // namespace odyn
