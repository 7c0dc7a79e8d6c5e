// hdstylized.Stage, Prim and Attribute: a composed stage (schemas/stage_open.h OpenStage, as
// the commands open it) read from Python.
#include <pybind11/stl.h>

#include "python/bindings.h"
#include "python/stage.h"
#include "schemas/stage_open.h"

namespace hds::python {

namespace {

const Attribute& Resolve(const PyAttribute& a) {
  const Attribute* attribute = a.prim->GetAttribute(a.name);
  if (!attribute)  // only an attribute that existed is handed out, and none is ever removed
    throw Failure{"<" + a.prim->path() + ">." + a.name + " does not exist", {}};
  return *attribute;
}

py::list Prims(const std::shared_ptr<Stage>& stage, const std::vector<const Prim*>& prims) {
  py::list list;
  for (const Prim* p : prims) list.append(PyPrim{stage, p});
  return list;
}

double DefaultTime(const Stage& stage, std::optional<double> time) {
  return time.value_or(stage.timeRange().startTimeCode);
}

}  // namespace

void BindStage(py::module_& m) {
  py::class_<PyAttribute>(m, "Attribute",
                          "A composed attribute: the strongest opinion, or the schema fallback.")
      .def_property_readonly("name", [](const PyAttribute& a) { return a.name; })
      .def_property_readonly(
          "type_name", [](const PyAttribute& a) { return Resolve(a).typeName; },
          "The USD type as declared ('float3[]', 'token').")
      .def(
          "get",
          [](const PyAttribute& a, std::optional<double> time) {
            return ToPython(Resolve(a).Get(DefaultTime(*a.stage, time)));
          },
          py::arg("time") = py::none(),
          "The value at `time` (default: the stage's start time code): time samples win over "
          "the default, linear between samples, held outside them. None when blocked or "
          "unauthored; numpy arrays for tuples, matrices and numeric arrays.")
      .def_property_readonly(
          "time_samples",
          [](const PyAttribute& a) {
            std::vector<double> times;
            for (const auto& [t, v] : Resolve(a).timeSamples) times.push_back(t);
            return times;
          },
          "The time codes of the time samples, ascending.")
      .def_property_readonly("is_time_varying",
                             [](const PyAttribute& a) { return Resolve(a).IsTimeVarying(); })
      .def_property_readonly(
          "interpolation", [](const PyAttribute& a) { return Resolve(a).Interpolation(); },
          "The primvar interpolation metadata; '' when not authored.")
      .def_property_readonly(
          "is_fallback", [](const PyAttribute& a) { return Resolve(a).isFallback; },
          "True when the value is the schema's fallback, not authored.")
      .def_property_readonly("connections",
                             [](const PyAttribute& a) { return Resolve(a).connections; })
      .def_property_readonly(
          "file", [](const PyAttribute& a) { return Resolve(a).where.file; },
          "The layer of the strongest authoring spec.")
      .def_property_readonly("line", [](const PyAttribute& a) { return Resolve(a).where.line; })
      .def("__repr__", [](const PyAttribute& a) {
        return "<hdstylized.Attribute " + a.prim->path() + "." + a.name + ">";
      });

  py::class_<PyPrim>(m, "Prim", "A composed prim of a Stage.")
      .def_property_readonly("path", [](const PyPrim& p) { return p.prim->path(); })
      .def_property_readonly("name", [](const PyPrim& p) { return p.prim->name(); })
      .def_property_readonly(
          "type_name", [](const PyPrim& p) { return p.prim->typeName(); }, "'Mesh', 'Xform', ...")
      .def_property_readonly("api_schemas", [](const PyPrim& p) { return p.prim->apiSchemas(); })
      .def(
          "is_a", [](const PyPrim& p, const std::string& type) { return p.prim->IsA(type); },
          py::arg("schema_type"), "The schema type hierarchy: is_a('Gprim') holds for a Mesh.")
      .def_property_readonly("active", [](const PyPrim& p) { return p.prim->IsActive(); })
      .def_property_readonly("file", [](const PyPrim& p) { return p.prim->where().file; })
      .def_property_readonly("line", [](const PyPrim& p) { return p.prim->where().line; })
      .def_property_readonly(
          "parent",
          [](const PyPrim& p) -> std::optional<PyPrim> {
            if (!p.prim->parent()) return std::nullopt;
            return PyPrim{p.stage, p.prim->parent()};
          },
          "None for the pseudo-root.")
      .def_property_readonly("children",
                             [](const PyPrim& p) { return Prims(p.stage, p.prim->children()); })
      .def(
          "attributes",
          [](const PyPrim& p) {
            std::vector<PyAttribute> list;
            for (const auto& [name, a] : p.prim->attributes())
              list.push_back(PyAttribute{p.stage, p.prim, name});
            return list;
          },
          "The authored attributes, in name order.")
      .def(
          "attribute",
          [](const PyPrim& p, const std::string& name) -> std::optional<PyAttribute> {
            if (!p.prim->GetAttribute(name)) return std::nullopt;
            return PyAttribute{p.stage, p.prim, name};
          },
          py::arg("name"), "An authored attribute or the schema fallback; None when neither.")
      .def(
          "get",
          [](const PyPrim& p, const std::string& name, std::optional<double> time) {
            return ToPython(p.prim->Get(name, DefaultTime(*p.stage, time)));
          },
          py::arg("name"), py::arg("time") = py::none(),
          "The attribute's value at `time` (authored, else the schema fallback, else None).")
      .def(
          "relationships",
          [](const PyPrim& p) {
            std::map<std::string, std::vector<std::string>> out;
            for (const auto& [name, r] : p.prim->relationships()) out[name] = r.targets;
            return out;
          },
          "Relationship name -> target paths ('material:binding': ['/Looks/Red']).")
      .def("__repr__", [](const PyPrim& p) {
        return "<hdstylized.Prim " + p.prim->typeName() + " " + p.prim->path() + ">";
      });

  py::class_<PyStage, std::shared_ptr<PyStage>>(m, "Stage", "A composed USD stage (or glTF asset).")
      .def_static(
          "open",
          [](const std::string& path, const std::vector<std::string>& allowAssetPaths,
             bool strict) {
            auto s = std::make_shared<PyStage>();
            s->path = path;
            StageOpenOptions options;
            options.allowedAssetPaths = allowAssetPaths;
            {
              py::gil_scoped_release release;  // a large stage takes seconds to compose
              s->stage = OpenStage(path, s->diagnostics, options);
            }
            if (!s->stage) ThrowDiagnostics("cannot open stage '" + path + "'", s->diagnostics);
            if (strict)
              for (const Diagnostic& d : s->diagnostics.All())
                if (d.FailsStrict())
                  throw Failure{"strict: stage '" + path + "': " + d.Format(), {d}};
            return s;
          },
          py::arg("path"), py::arg("allow_asset_paths") = std::vector<std::string>(),
          py::arg("strict") = false,
          "Opens and composes `path` (.usda, .usdc, .usd, .usdz, .gltf, .glb). Raises Error "
          "when the root layer cannot be read or parsed; problems in the rest (a missing "
          "reference, a bad value) are in `diagnostics` and the rest composes. strict=True "
          "raises on any error and on warnings of a --strict class, as `render --strict`. "
          "allow_asset_paths: folders a glTF file's buffers and images may also come from.")
      .def_property_readonly("path", [](const PyStage& s) { return s.path; })
      .def(
          "prims", [](const PyStage& s) { return Prims(s.stage, s.stage->Traverse()); },
          "Every active `def` prim, depth first in authored order.")
      .def(
          "prim",
          [](const PyStage& s, const std::string& path) -> std::optional<PyPrim> {
            const Prim* p = s.stage->GetPrim(path);
            if (!p) return std::nullopt;
            return PyPrim{s.stage, p};
          },
          py::arg("path"), "The prim at `path`; None when there is none.")
      .def_property_readonly("pseudo_root",
                             [](const PyStage& s) {
                               return PyPrim{s.stage, &s.stage->PseudoRoot()};
                             })
      .def_property_readonly(
          "diagnostics", [](const PyStage& s) { return DiagnosticList(s.diagnostics.All()); },
          "Everything opening reported (errors the stage survived and warnings).")
      .def_property_readonly(
          "warnings", [](const PyStage& s) { return DiagnosticList(s.diagnostics.Warnings()); },
          "The warnings opening reported.")
      .def_property_readonly(
          "errors", [](const PyStage& s) { return DiagnosticList(s.diagnostics.Errors()); },
          "The errors the stage survived (an unreadable reference, a bad value).")
      .def_property_readonly("start_time_code",
                             [](const PyStage& s) { return s.stage->timeRange().startTimeCode; })
      .def_property_readonly("end_time_code",
                             [](const PyStage& s) { return s.stage->timeRange().endTimeCode; })
      .def_property_readonly("frames_per_second",
                             [](const PyStage& s) { return s.stage->timeRange().framesPerSecond; })
      .def_property_readonly("up_axis",
                             [](const PyStage& s) { return std::string(1, s.stage->upAxis()); })
      .def_property_readonly("meters_per_unit",
                             [](const PyStage& s) { return s.stage->metersPerUnit(); })
      .def_property_readonly("default_prim",
                             [](const PyStage& s) { return s.stage->defaultPrim(); })
      .def_property_readonly(
          "layers",
          [](const PyStage& s) {
            std::vector<std::string> ids;
            for (const auto& layer : s.stage->usedLayers()) ids.push_back(layer->identifier);
            return ids;
          },
          "Every layer that took part in composition, root first.")
      .def("__repr__", [](const PyStage& s) { return "<hdstylized.Stage '" + s.path + "'>"; });
}

}  // namespace hds::python
