// hdstylized.Error and hdstylized.Diagnostic: the library's diagnostics (file, line, prim,
// message) as Python objects, and every failure as an exception instead of a crash.
#include <pybind11/stl.h>

#include "python/bindings.h"

namespace hds::python {

namespace {

const char* SeverityName(Diagnostic::Severity s) {
  return s == Diagnostic::Severity::Error ? "error" : "warning";
}

}  // namespace

void ThrowDiagnostics(const std::string& message, const Diagnostics& diag) {
  Failure f{message, diag.Errors()};
  if (f.diagnostics.empty()) f.diagnostics = diag.All();
  // The first problem in the message too, so an uncaught Error says where it comes from.
  if (!f.diagnostics.empty()) f.message += ": " + f.diagnostics[0].Format();
  if (f.diagnostics.size() > 1)
    f.message += " (and " + std::to_string(f.diagnostics.size() - 1) + " more)";
  throw f;
}

py::list DiagnosticList(const std::vector<Diagnostic>& diagnostics) {
  py::list list;
  for (const Diagnostic& d : diagnostics) list.append(py::cast(d));
  return list;
}

void BindErrors(py::module_& m) {
  py::class_<Diagnostic>(m, "Diagnostic",
                         "An error or warning with where it comes from (base/diagnostics.h).")
      .def_property_readonly(
          "severity", [](const Diagnostic& d) { return SeverityName(d.severity); },
          "'error' or 'warning'.")
      .def_property_readonly(
          "file", [](const Diagnostic& d) { return d.where.file; },
          "The layer (or glTF file) as opened; '' when unknown.")
      .def_property_readonly(
          "line", [](const Diagnostic& d) { return d.where.line; }, "1-based; 0 when unknown.")
      .def_property_readonly(
          "column", [](const Diagnostic& d) { return d.where.column; }, "1-based; 0 when unknown.")
      .def_property_readonly(
          "prim", [](const Diagnostic& d) { return d.where.prim; },
          "The prim path the problem belongs to; '' when none.")
      .def_readonly("message", &Diagnostic::message, "What was found and what was expected.")
      .def_property_readonly(
          "strict_class", [](const Diagnostic& d) { return StrictClassName(d.strictClass); },
          "The --strict class ('unreadable-layer', 'missing-material', 'skipped-mesh', "
          "'unreadable-texture', 'nothing-drawn'); '' for none.")
      .def_property_readonly("fails_strict", &Diagnostic::FailsStrict,
                             "True for errors and for warnings of a strict class.")
      .def("__str__", &Diagnostic::Format)
      .def("__repr__",
           [](const Diagnostic& d) { return "<hdstylized.Diagnostic " + d.Format() + ">"; });

  // An Exception subclass made by Python, so scripts catch it as any other; the diagnostics
  // go on each instance as attributes (file/line/prim of the first one, for the common case).
  static py::exception<Failure> error(m, "Error");
  error.doc() =
      "Raised when hdstylized cannot do what was asked. `diagnostics` lists the problems "
      "(hdstylized.Diagnostic); `file`, `line` and `prim` are those of the first one.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Failure& f) {
      py::object e = py::handle(error.ptr())(f.message);  // an instance, to carry attributes
      e.attr("diagnostics") = DiagnosticList(f.diagnostics);
      const SourceLocation where =
          f.diagnostics.empty() ? SourceLocation{} : f.diagnostics[0].where;
      e.attr("file") = where.file;
      e.attr("line") = where.line;
      e.attr("prim") = where.prim;
      PyErr_SetObject(error.ptr(), e.ptr());
    }
  });
}

}  // namespace hds::python
