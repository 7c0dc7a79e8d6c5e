// hdstylized.paint: brush strokes applied through tools/paint_session.h's PaintSession, the
// painting core `hdstylized paint` runs, so a script and the command write the same bytes.
#include <pybind11/stl.h>

#include "python/bindings.h"
#include "python/stage.h"
#include "schemas/layer_file.h"
#include "schemas/stage_files.h"
#include "shading/stroke.h"
#include "tools/output_targets.h"
#include "tools/paint_session.h"

namespace hds::python {

namespace {

py::dict OffsetsOf(const PaintSession& session) {
  py::dict meshes;
  for (const auto& [mesh, primvar] : session.TouchedPrimvars()) {
    const Attribute* painted = session.Offsets(mesh, primvar);
    if (!painted) continue;
    py::dict values;
    if (painted->defaultValue && painted->defaultValue->HasValue())
      values[py::str("default")] = ToPython(*painted->defaultValue);
    for (const auto& [time, value] : painted->timeSamples)
      values[py::float_(time)] = ToPython(value);
    const py::str key(mesh);
    if (!meshes.contains(key)) meshes[key] = py::dict();
    meshes[key][py::str(primvar)] = values;
  }
  return meshes;
}

py::dict Paint(const std::shared_ptr<PyStage>& stage, const py::object& strokes,
               std::optional<std::string> out) {
  Diagnostics diag;
  std::vector<Stroke> parsed;
  std::string strokeFile;
  if (py::isinstance<py::str>(strokes)) {
    strokeFile = strokes.cast<std::string>();
    parsed = ReadStrokeFile(strokeFile, diag);
  } else {
    // The dicts through the stroke file's own parser, so both give the same strokes and the
    // same errors (each naming the stroke index and field).
    py::dict file;
    file["strokes"] = py::list(strokes);
    const std::string text = py::module_::import("json").attr("dumps")(file).cast<std::string>();
    parsed = ParseStrokes(text, "<strokes>", diag);
  }
  if (diag.HasErrors()) ThrowDiagnostics("the strokes cannot be painted", diag);
  std::string error;
  if (out) {
    if (!IsWritableLayerPath(*out))
      throw py::value_error("out '" + *out + "' must end in .usda, .usd (text) or .usdc (crate)");
    // As `paint --out`: the output is none of the stage's layers and files, nor the strokes.
    std::vector<StageFile> inputs = FilesReadByStage(*stage->stage);
    if (!strokeFile.empty()) inputs.push_back(StageFile{strokeFile, "the stroke file"});
    if (!CheckOutputTargets({{*out, "out="}}, inputs, &error)) throw Failure{error, {}};
  }
  PaintSession session(stage->stage);
  std::vector<std::string> warnings;
  {
    py::gil_scoped_release release;  // a stroke's RBF solve or picking render takes a while
    for (const Stroke& stroke : parsed) {
      PaintReport report;
      std::string warning;
      if (!session.Apply(stroke, &report, &error, &warning)) break;
      if (!warning.empty()) warnings.push_back(warning);
    }
  }
  for (const std::string& w : warnings)  // as `paint` warns; an error under -W error
    if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 1) < 0) throw py::error_already_set();
  if (!error.empty()) throw Failure{error, {}};
  if (out) {
    if (!WriteLayerFile(session.BuildLayer(*out, stage->path), *out,
                        diag))  // .usdc: crate; else text
      ThrowDiagnostics("cannot write '" + *out + "'", diag);
  }
  return OffsetsOf(session);
}

}  // namespace

void BindPaint(py::module_& m) {
  m.def("paint", &Paint, py::arg("stage"), py::arg("strokes"), py::arg("out") = py::none(),
        "Applies `strokes` in order, each from the offsets the previous ones left: dicts in "
        "the stroke file format of docs/paint.md (or a stroke file's path). Returns {mesh: "
        "{primvar: {frame or 'default': float32 offsets per vertex}}}, the painted primvars "
        "merged over the stage's own samples. out=PATH (.usda, .usd, .usdc) writes the layer "
        "`hdstylized paint --out PATH` writes: it sublayers the stage and holds the offsets. "
        "Raises Error naming the stroke when one cannot be painted; nothing is written then.");
}

}  // namespace hds::python
