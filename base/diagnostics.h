#pragma once
// Errors and warnings a user can cause, reported with where they come from.
// Library code never aborts: it records a Diagnostic and returns.

#include <stdexcept>
#include <string>
#include <vector>

namespace hds {

struct SourceLocation {
  std::string file;  // layer path as opened (or the glTF file)
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;    // 1-based; 0 when unknown
  std::string prim;  // prim path, when the problem belongs to a prim
};

// Problems a pipeline cannot accept although the render goes on with the rest
// (`hdstylized render --strict` exits 1 on them, and on every error). The source that reports
// a problem gives it its class; None is advisory (the image still shows what the stage means).
enum class StrictClass {
  None,
  UnreadableLayer,    // a sublayer, reference or payload that could not be read
  MissingMaterial,    // a material binding to a prim that is not a Material
  SkippedMesh,        // a mesh not drawn (bad topology, points, refinement)
  UnreadableTexture,  // a texture file that could not be read
  NothingDrawn,       // every mesh rejected, or none to draw: an empty image
};

// "unreadable-layer", "missing-material", "skipped-mesh", "unreadable-texture",
// "nothing-drawn"; "" for None.
const char* StrictClassName(StrictClass c);

// A number as messages print it: shortest of %g ("0.25", "1e+30").
std::string NumberText(double v);

struct Diagnostic {
  enum class Severity { Warning, Error };
  Severity severity = Severity::Error;
  SourceLocation where;
  std::string message;  // what was found and what was expected
  StrictClass strictClass = StrictClass::None;

  // Every error, and the warnings of a strict class.
  bool FailsStrict() const {
    return severity == Severity::Error || strictClass != StrictClass::None;
  }

  // "file:line:col: error: <prim>: message"
  std::string Format() const;
};

// Collects diagnostics; warnings with the same text are kept once.
class Diagnostics {
 public:
  void Error(SourceLocation where, std::string message,
             StrictClass strictClass = StrictClass::None);
  void Warning(SourceLocation where, std::string message,
               StrictClass strictClass = StrictClass::None);
  bool HasErrors() const;
  const std::vector<Diagnostic>& All() const { return items_; }
  std::vector<Diagnostic> Errors() const;
  std::vector<Diagnostic> Warnings() const;
  void Append(const Diagnostics& other);

 private:
  std::vector<Diagnostic> items_;
};

// Thrown only inside the library (e.g. by the parser) and caught at its API boundary,
// where it becomes a Diagnostic. Never escapes a public function.
struct ParseError : std::runtime_error {
  SourceLocation where;
  ParseError(SourceLocation w, const std::string& what)
      : std::runtime_error(what), where(std::move(w)) {}
};

}  // namespace hds
