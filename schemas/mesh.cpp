#include "schemas/mesh.h"

#include <cmath>
#include <glm/gtc/constants.hpp>

namespace hds {

namespace {

SourceLocation At(const Prim& prim, const Attribute* attr = nullptr) {
  SourceLocation where = prim.where();
  if (attr && !attr->isFallback) where.line = attr->where.line, where.file = attr->where.file;
  where.prim = prim.path();
  return where;
}

std::string Token(const Prim& prim, const char* name, double time) {
  return prim.Get(name, time).AsString();
}

bool IsVaryingAttr(const Prim& prim, const char* name) {
  const Attribute* a = prim.GetAttribute(name);
  return a && a->IsTimeVarying();
}

Interpolation ParseInterpolation(const std::string& s, Interpolation fallback, bool* known) {
  *known = true;
  if (s == "constant") return Interpolation::Constant;
  if (s == "uniform") return Interpolation::Uniform;
  if (s == "vertex") return Interpolation::Vertex;
  if (s == "varying") return Interpolation::Varying;
  if (s == "faceVarying") return Interpolation::FaceVarying;
  *known = s.empty();
  return fallback;
}

}  // namespace

bool ReadMeshTopology(const Prim& mesh, double time, MeshTopology* out, Diagnostics& diag) {
  MeshTopology t;
  std::string scheme = Token(mesh, "subdivisionScheme", time);
  if (scheme == "loop")
    t.scheme = SubdivisionScheme::Loop;
  else if (scheme == "bilinear")
    t.scheme = SubdivisionScheme::Bilinear;
  else if (scheme == "none")
    t.scheme = SubdivisionScheme::None;
  else if (scheme.empty() || scheme == "catmullClark")
    t.scheme = SubdivisionScheme::CatmullClark;
  else {
    diag.Warning(At(mesh, mesh.GetAttribute("subdivisionScheme")),
                 "unknown subdivisionScheme '" + scheme +
                     "' (expected catmullClark, loop, bilinear or none); using catmullClark");
  }
  t.leftHanded = Token(mesh, "orientation", time) == "leftHanded";
  t.faceVertexCounts = mesh.Get("faceVertexCounts", time).AsIntArray();
  t.faceVertexIndices = mesh.Get("faceVertexIndices", time).AsIntArray();
  auto tokenOr = [&](const char* name, const std::string& current) {
    std::string v = Token(mesh, name, time);
    return v.empty() ? current : v;
  };
  t.interpolateBoundary = tokenOr("interpolateBoundary", t.interpolateBoundary);
  t.faceVaryingLinearInterpolation =
      tokenOr("faceVaryingLinearInterpolation", t.faceVaryingLinearInterpolation);
  t.triangleSubdivisionRule = tokenOr("triangleSubdivisionRule", t.triangleSubdivisionRule);
  t.creaseIndices = mesh.Get("creaseIndices", time).AsIntArray();
  t.creaseLengths = mesh.Get("creaseLengths", time).AsIntArray();
  t.creaseSharpnesses = mesh.Get("creaseSharpnesses", time).AsFloatArray();
  t.cornerIndices = mesh.Get("cornerIndices", time).AsIntArray();
  t.cornerSharpnesses = mesh.Get("cornerSharpnesses", time).AsFloatArray();
  t.holeIndices = mesh.Get("holeIndices", time).AsIntArray();

  // Validation: every problem names the prim and the attribute.
  const Attribute* countsAttr = mesh.GetAttribute("faceVertexCounts");
  const Attribute* indicesAttr = mesh.GetAttribute("faceVertexIndices");
  size_t sum = 0;
  for (size_t f = 0; f < t.faceVertexCounts.size(); ++f) {
    if (t.faceVertexCounts[f] < 0) {
      diag.Error(At(mesh, countsAttr), "faceVertexCounts[" + std::to_string(f) + "] = " +
                                           std::to_string(t.faceVertexCounts[f]) + " is negative");
      return false;
    }
    sum += size_t(t.faceVertexCounts[f]);
  }
  if (sum != t.faceVertexIndices.size()) {
    diag.Error(At(mesh, countsAttr), "faceVertexCounts sum to " + std::to_string(sum) +
                                         " but faceVertexIndices has " +
                                         std::to_string(t.faceVertexIndices.size()) + " entries");
    return false;
  }
  size_t pointCount = mesh.Get("points", time).Count();
  for (size_t i = 0; i < t.faceVertexIndices.size(); ++i) {
    int index = t.faceVertexIndices[i];
    if (index < 0 || size_t(index) >= pointCount) {
      diag.Error(At(mesh, indicesAttr),
                 "faceVertexIndices[" + std::to_string(i) + "] = " + std::to_string(index) +
                     " is out of range: 'points' has " + std::to_string(pointCount) + " entries");
      return false;
    }
  }
  for (int hole : t.holeIndices) {
    if (hole < 0 || size_t(hole) >= t.faceVertexCounts.size()) {
      diag.Error(At(mesh, mesh.GetAttribute("holeIndices")),
                 "holeIndices entry " + std::to_string(hole) + " is not a face index (mesh has " +
                     std::to_string(t.faceVertexCounts.size()) + " faces)");
      return false;
    }
  }
  size_t creaseSum = 0;
  for (int l : t.creaseLengths) creaseSum += size_t(std::max(0, l));
  if (creaseSum != t.creaseIndices.size()) {
    diag.Warning(At(mesh, mesh.GetAttribute("creaseLengths")),
                 "creaseLengths sum to " + std::to_string(creaseSum) + " but creaseIndices has " +
                     std::to_string(t.creaseIndices.size()) + " entries; creases ignored");
    t.creaseIndices.clear();
    t.creaseLengths.clear();
    t.creaseSharpnesses.clear();
  }
  if (t.cornerSharpnesses.size() != t.cornerIndices.size()) {
    diag.Warning(At(mesh, mesh.GetAttribute("cornerSharpnesses")),
                 "cornerSharpnesses and cornerIndices differ in length; corners ignored");
    t.cornerIndices.clear();
    t.cornerSharpnesses.clear();
  }
  *out = std::move(t);
  return true;
}

std::vector<glm::vec3> ReadPoints(const Prim& mesh, double time) {
  return mesh.Get("points", time).AsVec3Array();
}

bool IsTopologyTimeVarying(const Prim& mesh) {
  return IsVaryingAttr(mesh, "faceVertexCounts") || IsVaryingAttr(mesh, "faceVertexIndices");
}

bool ArePointsTimeVarying(const Prim& mesh) { return IsVaryingAttr(mesh, "points"); }

std::vector<std::string> PrimvarNames(const Prim& prim) {
  std::vector<std::string> names;
  static const std::string prefix = "primvars:", suffix = ":indices";
  for (const auto& [name, attr] : prim.attributes()) {
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      continue;
    names.push_back(name.substr(prefix.size()));
  }
  return names;
}

namespace {

// The numbers per element a well-known primvar must have (0: any).
int ExpectedTupleSize(const std::string& name) {
  if (name == "normals" || name == "displayColor") return 3;
  if (name == "displayOpacity") return 1;
  if (name == "st") return 2;
  if (name.compare(0, 9, "stylized:") == 0) return 1;
  return 0;
}

// The faces, face-vertices and vertices a primvar on `prim` must cover: the authored topology
// of a Mesh (unvalidated: only its sizes are used), the tessellation of an implicit shape.
// Nullopt for prims without topology, whose primvars are not counted.
std::optional<MeshTopology> TopologyForCounts(const Prim& prim, double time) {
  MeshTopology topo;
  if (IsImplicitShape(prim)) {
    std::vector<glm::vec3> points;
    if (!TessellateImplicitShape(prim, time, &topo, &points)) return std::nullopt;
    return topo;
  }
  if (!prim.GetAttribute("faceVertexCounts") && !prim.GetAttribute("faceVertexIndices"))
    return std::nullopt;
  topo.faceVertexCounts = prim.Get("faceVertexCounts", time).AsIntArray();
  topo.faceVertexIndices = prim.Get("faceVertexIndices", time).AsIntArray();
  return topo;
}

const char* ElementOf(Interpolation interp) {
  switch (interp) {
    case Interpolation::Constant:
      return "in all";
    case Interpolation::Uniform:
      return "per face";
    case Interpolation::Vertex:
    case Interpolation::Varying:
      return "per vertex";
    case Interpolation::FaceVarying:
      return "per face-vertex";
  }
  return "";
}

// A primvar with fewer elements than its interpolation needs on this topology (the indices'
// count when indexed, else the values' count over elementSize) would be read past its end
// when refined: the reason it is dropped, or empty when it is long enough.
std::string ShortfallOf(const Primvar& pv, const MeshTopology& topo) {
  const bool indexed = !pv.indices.empty();
  const size_t elementSize = size_t(std::max(1, pv.elementSize));
  const size_t needed = Primvar::ExpectedCount(pv.interpolation, topo, 1);
  const size_t have = indexed ? pv.indices.size() : pv.value.Count() / elementSize;
  if (have >= needed) return {};
  const size_t count = indexed ? have : pv.value.Count();
  std::string what = std::to_string(count) + (indexed ? (count == 1 ? " index" : " indices")
                                                      : (count == 1 ? " value" : " values"));
  if (!indexed && elementSize > 1)
    what += " (" + std::to_string(have) + " elements of elementSize " +
            std::to_string(elementSize) + ")";
  return "has " + what + " but " + ToString(pv.interpolation) +
         " interpolation on this mesh needs " + std::to_string(needed) + " " +
         (indexed ? "indices" : "elements") + " (" + std::string(ElementOf(pv.interpolation)) + ")";
}

std::optional<Primvar> BuildPrimvar(const Prim& prim, const Attribute& attr,
                                    const std::string& name, const Attribute* indicesAttr,
                                    double time, Interpolation defaultInterp, Diagnostics* diag) {
  Value v = attr.Get(time);
  if (!v.HasValue()) return std::nullopt;
  std::string declared = attr.typeName.empty() ? v.typeName() : attr.typeName;
  auto reject = [&](const std::string& why) -> std::optional<Primvar> {
    if (diag)
      diag->Warning(At(prim, &attr),
                    "attribute '" + attr.name + "' is " + declared + ": " + why + "; ignored");
    return std::nullopt;
  };
  bool known = true;
  Interpolation interp = ParseInterpolation(attr.Interpolation(), defaultInterp, &known);
  if (!known && diag)
    diag->Warning(At(prim, &attr), "attribute '" + attr.name + "' has unknown interpolation '" +
                                       attr.Interpolation() + "'; using " + ToString(interp));
  int want = ExpectedTupleSize(name);
  if (want > 0) {
    if (!v.IsNumeric()) return reject("expected numbers");
    if (v.TupleSize() != want)
      return reject("expected " + std::to_string(want) + " numbers per element");
    if (!v.isArray() && interp != Interpolation::Constant)
      return reject("expected an array for " + std::string(ToString(interp)) + " interpolation");
  }
  if (name == "normals" && !v.isArray()) return reject("expected an array of normals (normal3f[])");
  Primvar pv;
  pv.name = name;
  pv.typeName = declared;
  pv.interpolation = interp;
  pv.elementSize = attr.ElementSize();
  pv.value = v;
  pv.timeVarying = attr.IsTimeVarying();
  if (indicesAttr) {
    Value indices = indicesAttr->Get(time);
    if (indices.HasValue()) pv.indices = indices.AsIntArray();  // `= None` blocks the indexing
    pv.timeVarying = pv.timeVarying || indicesAttr->IsTimeVarying();
    size_t count = v.Count() / size_t(std::max(1, pv.elementSize));
    for (size_t i = 0; i < pv.indices.size(); ++i) {
      const int index = pv.indices[i];
      if (index < 0 || size_t(index) >= count) {
        if (diag)
          diag->Warning(At(prim, indicesAttr),
                        "'" + indicesAttr->name + "'[" + std::to_string(i) +
                            "] = " + std::to_string(index) + " is not an element of '" + attr.name +
                            "', which has " + std::to_string(count) + " (valid indices: " +
                            (count ? "0 to " + std::to_string(count - 1) : "none") + "); ignored");
        return std::nullopt;
      }
    }
  }
  if (std::optional<MeshTopology> topo = TopologyForCounts(prim, time)) {
    const std::string shortfall = ShortfallOf(pv, *topo);
    if (!shortfall.empty()) {
      const Attribute& counted = !pv.indices.empty() && indicesAttr ? *indicesAttr : attr;
      if (diag)
        diag->Warning(At(prim, &counted), "'" + counted.name + "' " + shortfall + "; ignored");
      return std::nullopt;
    }
  }
  return pv;
}

}  // namespace

std::optional<Primvar> ReadPrimvar(const Prim& prim, const std::string& name, double time,
                                   Diagnostics* diag) {
  auto it = prim.attributes().find("primvars:" + name);
  if (it == prim.attributes().end()) return std::nullopt;
  auto indices = prim.attributes().find("primvars:" + name + ":indices");
  const Attribute* indicesAttr = indices == prim.attributes().end() ? nullptr : &indices->second;
  return BuildPrimvar(prim, it->second, name, indicesAttr, time, Interpolation::Constant, diag);
}

std::optional<Primvar> ReadNormals(const Prim& mesh, double time, Diagnostics* diag) {
  if (mesh.attributes().count("primvars:normals")) return ReadPrimvar(mesh, "normals", time, diag);
  auto it = mesh.attributes().find("normals");
  if (it == mesh.attributes().end()) return std::nullopt;
  return BuildPrimvar(mesh, it->second, "normals", nullptr, time, Interpolation::Vertex, diag);
}

std::vector<GeomSubset> ReadGeomSubsets(const Prim& mesh, double time) {
  std::vector<GeomSubset> subsets;
  for (const Prim* child : mesh.children()) {
    if (child->typeName() != "GeomSubset" || !child->IsActive()) continue;
    GeomSubset s;
    s.path = child->path();
    s.elementType = child->Get("elementType", time).AsString("face");
    s.familyName = child->Get("familyName", time).AsString();
    s.indices = child->Get("indices", time).AsIntArray();
    subsets.push_back(std::move(s));
  }
  return subsets;
}

bool IsDrawnGprim(const Prim& prim) { return prim.IsA("Mesh") || IsImplicitShape(prim); }

bool IsImplicitShape(const Prim& prim) {
  const std::string& t = prim.typeName();
  return t == "Sphere" || t == "Cube" || t == "Cylinder" || t == "Cone" || t == "Capsule";
}

namespace {

constexpr int kRadialSegments = 10;  // Hydra's implicit-surface resolution
constexpr int kSphereRings = 10;
constexpr int kCapsuleCapRings = 4;

// A surface of revolution about +Z from a profile of (radius, z) points, bottom to top.
// Zero-radius profile points are single pole vertices. Faces wind counter-clockwise seen from
// outside (right-handed).
void Lathe(const std::vector<glm::dvec2>& profile, std::vector<glm::vec3>* points,
           MeshTopology* topo) {
  std::vector<std::vector<int>> rings;
  for (const glm::dvec2& p : profile) {
    std::vector<int> ring;
    if (p.x == 0.0) {
      int pole = int(points->size());
      points->push_back(glm::vec3(0.0f, 0.0f, float(p.y)));
      ring.assign(kRadialSegments, pole);
    } else {
      for (int j = 0; j < kRadialSegments; ++j) {
        double phi = 2.0 * glm::pi<double>() * j / kRadialSegments;
        ring.push_back(int(points->size()));
        points->push_back(
            glm::vec3(float(p.x * std::cos(phi)), float(p.x * std::sin(phi)), float(p.y)));
      }
    }
    rings.push_back(ring);
  }
  for (size_t i = 0; i + 1 < rings.size(); ++i) {
    for (int j = 0; j < kRadialSegments; ++j) {
      int k = (j + 1) % kRadialSegments;
      int quad[4] = {rings[i][j], rings[i][k], rings[i + 1][k], rings[i + 1][j]};
      std::vector<int> face;
      for (int q : quad)
        if (face.empty() || (face.back() != q && face.front() != q)) face.push_back(q);
      if (face.size() < 3) continue;
      topo->faceVertexCounts.push_back(int(face.size()));
      topo->faceVertexIndices.insert(topo->faceVertexIndices.end(), face.begin(), face.end());
    }
  }
}

}  // namespace

bool TessellateImplicitShape(const Prim& prim, double time, MeshTopology* topology,
                             std::vector<glm::vec3>* points) {
  if (!IsImplicitShape(prim)) return false;
  MeshTopology topo;
  std::vector<glm::vec3> pts;
  const std::string& type = prim.typeName();
  // As OpenUSD's geomUtil generators: the cube is bilinear, the round shapes are catmullClark
  // cages, smoothed by the refine level like any mesh (at level 0 they are their cage).
  topo.scheme = type == "Cube" ? SubdivisionScheme::Bilinear : SubdivisionScheme::CatmullClark;
  double radius = prim.Get("radius", time).AsDouble(1.0);
  double height = prim.Get("height", time).AsDouble(2.0);
  if (type == "Cube") {
    float h = float(prim.Get("size", time).AsDouble(2.0) * 0.5);
    pts = {{-h, -h, -h}, {h, -h, -h}, {h, h, -h}, {-h, h, -h},
           {-h, -h, h},  {h, -h, h},  {h, h, h},  {-h, h, h}};
    topo.faceVertexCounts.assign(6, 4);
    topo.faceVertexIndices = {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4,
                              3, 7, 6, 2, 0, 4, 7, 3, 1, 2, 6, 5};
  } else if (type == "Sphere") {
    std::vector<glm::dvec2> profile;
    for (int i = 0; i <= kSphereRings; ++i) {
      double theta = glm::pi<double>() * i / kSphereRings;
      double rho = i == 0 || i == kSphereRings ? 0.0 : radius * std::sin(theta);
      profile.push_back({rho, -radius * std::cos(theta)});
    }
    Lathe(profile, &pts, &topo);
  } else if (type == "Cylinder") {
    double z = height * 0.5;
    // Caps and side are separate pieces so the cap edges stay sharp.
    Lathe({{0.0, -z}, {radius, -z}}, &pts, &topo);
    Lathe({{radius, -z}, {radius, z}}, &pts, &topo);
    Lathe({{radius, z}, {0.0, z}}, &pts, &topo);
  } else if (type == "Cone") {
    double z = height * 0.5;
    Lathe({{0.0, -z}, {radius, -z}}, &pts, &topo);
    Lathe({{radius, -z}, {0.0, z}}, &pts, &topo);
  } else {  // Capsule: a cylinder of `height` with hemispherical caps of `radius`
    radius = prim.Get("radius", time).AsDouble(0.5);
    height = prim.Get("height", time).AsDouble(1.0);
    double z = height * 0.5;
    std::vector<glm::dvec2> profile;
    for (int i = 0; i <= kCapsuleCapRings; ++i) {
      double theta = 0.5 * glm::pi<double>() * i / kCapsuleCapRings;
      profile.push_back({i == 0 ? 0.0 : radius * std::sin(theta), -z - radius * std::cos(theta)});
    }
    for (int i = kCapsuleCapRings; i >= 0; --i) {
      double theta = 0.5 * glm::pi<double>() * i / kCapsuleCapRings;
      profile.push_back({i == 0 ? 0.0 : radius * std::sin(theta), z + radius * std::cos(theta)});
    }
    Lathe(profile, &pts, &topo);
  }
  // Shapes are built about Z; `axis` turns Z onto X or Y by a cyclic permutation (a rotation).
  std::string axis = prim.Get("axis", time).AsString("Z");
  if (type != "Cube" && type != "Sphere" && axis != "Z") {
    for (glm::vec3& p : pts) p = axis == "X" ? glm::vec3(p.z, p.x, p.y) : glm::vec3(p.y, p.z, p.x);
  }
  if (prim.Get("orientation", time).AsString() == "leftHanded") topo.leftHanded = true;
  *topology = std::move(topo);
  *points = std::move(pts);
  return true;
}

}  // namespace hds
