#pragma once
// What the binding files of the `hdstylized` Python module share: each Bind* adds one concept
// to the module (module.cpp calls them in order), and errors and values cross into Python the
// same way everywhere.

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "base/value.h"

namespace hds::python {

namespace py = pybind11;

// Thrown by binding code; becomes a `hdstylized.Error` carrying `diagnostics` (errors.cpp).
struct Failure {
  std::string message;
  std::vector<Diagnostic> diagnostics;
};
// Throws Failure with `message` and the errors of `diag` (every item when it has none).
[[noreturn]] void ThrowDiagnostics(const std::string& message, const Diagnostics& diag);

// A USD value as a Python value: None (empty, blocked), bool / int / float / str for scalars,
// numpy arrays for tuples, matrices and numeric arrays, a list of str for text arrays, a dict
// for dictionaries (values.cpp).
py::object ToPython(const Value& value);
// A Python value as a Value of USD type `typeName` (the attribute's, "float3[]"); false with
// `error` when it does not fit the type.
bool FromPython(const py::handle& object, const std::string& typeName, Value* value,
                std::string* error);

py::list DiagnosticList(const std::vector<Diagnostic>& diagnostics);

void BindErrors(py::module_& m);   // Error, Diagnostic
void BindStage(py::module_& m);    // Stage, Prim, Attribute
void BindSession(py::module_& m);  // RenderSession
void BindPaint(py::module_& m);    // paint()

}  // namespace hds::python
