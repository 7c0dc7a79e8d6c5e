#include "base/diagnostics.h"

#include <algorithm>
#include <cstdio>

namespace hds {

std::string Diagnostic::Format() const {
  std::string s = where.file.empty() ? "hdstylized" : where.file;
  if (where.line > 0) {
    s += ":" + std::to_string(where.line);
    if (where.column > 0) s += ":" + std::to_string(where.column);
  }
  s += severity == Severity::Error ? ": error: " : ": warning: ";
  if (!where.prim.empty()) s += where.prim + ": ";
  return s + message;
}

const char* StrictClassName(StrictClass c) {
  switch (c) {
    case StrictClass::None:
      return "";
    case StrictClass::UnreadableLayer:
      return "unreadable-layer";
    case StrictClass::MissingMaterial:
      return "missing-material";
    case StrictClass::SkippedMesh:
      return "skipped-mesh";
    case StrictClass::UnreadableTexture:
      return "unreadable-texture";
    case StrictClass::NothingDrawn:
      return "nothing-drawn";
  }
  return "";
}

void Diagnostics::Error(SourceLocation where, std::string message, StrictClass strictClass) {
  items_.push_back(
      {Diagnostic::Severity::Error, std::move(where), std::move(message), strictClass});
}

void Diagnostics::Warning(SourceLocation where, std::string message, StrictClass strictClass) {
  Diagnostic d{Diagnostic::Severity::Warning, std::move(where), std::move(message), strictClass};
  const std::string text = d.Format();
  for (const Diagnostic& other : items_)
    if (other.severity == d.severity && other.Format() == text) return;
  items_.push_back(std::move(d));
}

bool Diagnostics::HasErrors() const {
  return std::any_of(items_.begin(), items_.end(),
                     [](const Diagnostic& d) { return d.severity == Diagnostic::Severity::Error; });
}

std::vector<Diagnostic> Diagnostics::Errors() const {
  std::vector<Diagnostic> out;
  for (const Diagnostic& d : items_)
    if (d.severity == Diagnostic::Severity::Error) out.push_back(d);
  return out;
}

std::vector<Diagnostic> Diagnostics::Warnings() const {
  std::vector<Diagnostic> out;
  for (const Diagnostic& d : items_)
    if (d.severity == Diagnostic::Severity::Warning) out.push_back(d);
  return out;
}

void Diagnostics::Append(const Diagnostics& other) {
  for (const Diagnostic& d : other.items_) items_.push_back(d);
}

std::string NumberText(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace hds
