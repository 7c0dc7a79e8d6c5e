#pragma once
// The data of one layer, as authored: prim specs, property specs, metadata and arcs.
// A Layer is what the text parser produces (usda_parser.h) and what the writer writes
// (usda_writer.h); glTF files are mapped onto the same structure (gltf_layer.h).
// Composition (stage.h) reads Layers and never changes them.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "base/value.h"

namespace hds {

// USD list op: an explicit list replaces everything weaker; otherwise prepend/append/delete
// edit the weaker result.
template <class T>
struct ListOp {
  bool isExplicit = false;
  std::vector<T> explicitItems;
  std::vector<T> prepended;
  std::vector<T> appended;
  std::vector<T> deleted;
  std::vector<T> added;    // legacy `add`
  std::vector<T> ordered;  // legacy `reorder`
  bool IsEmpty() const {
    return !isExplicit && prepended.empty() && appended.empty() && deleted.empty() &&
           added.empty() && ordered.empty();
  }
  // Applies this op over `weaker` (already composed), returning the result.
  std::vector<T> ApplyTo(const std::vector<T>& weaker) const;
};

// `@asset@</prim/path>`; either part may be empty (an internal reference has no asset; an
// empty prim path means the referenced layer's defaultPrim).
struct Reference {
  std::string assetPath;  // as authored, unresolved
  std::string primPath;
  double layerOffset = 0.0;  // (offset = N) — parsed, recorded, applied to time samples
  double layerScale = 1.0;
  bool operator==(const Reference& o) const {
    return assetPath == o.assetPath && primPath == o.primPath;
  }
};

// Defined in layer.cpp for the two list item types layers use.
extern template struct ListOp<std::string>;
extern template struct ListOp<Reference>;

enum class Specifier { Def, Over, Class };
enum class Variability { Varying, Uniform };

struct PropertySpec {
  std::string name;  // full namespaced name: "primvars:st", "xformOp:translate:pivot"
  bool isRelationship = false;
  bool custom = false;
  Variability variability = Variability::Varying;
  std::string typeName;  // attribute type as authored, with "[]" for arrays ("float3[]")
  std::optional<Value> defaultValue;  // `= value` (Blocked for `= None`)
  TimeSamples timeSamples;            // `.timeSamples = { t: v, ... }`
  ListOp<std::string> connections;    // `.connect = </path.prop>` (attributes)
  ListOp<std::string> targets;        // relationship targets
  Dictionary metadata;                // interpolation, elementSize, doc, customData, ...
  int line = 0;
};

struct PrimSpec {
  Specifier specifier = Specifier::Over;
  std::string typeName;  // "Mesh", "Xform", "" for typeless
  std::string name;      // last path element ("" for the layer's pseudo-root)
  Dictionary metadata;   // kind, instanceable, active, doc, customData, hidden, ...
  ListOp<Reference> references;
  ListOp<Reference> payloads;
  ListOp<std::string> inherits;     // prim paths
  ListOp<std::string> specializes;  // prim paths
  ListOp<std::string> apiSchemas;
  ListOp<std::string> variantSetNames;
  std::map<std::string, std::string> variantSelections;  // `variants = { string set = "v" }`
  // variantSets: set name -> variant name -> the variant's contents (a PrimSpec with the same
  // path as this prim; its children and properties are this prim's under that variant).
  std::map<std::string, std::map<std::string, std::unique_ptr<PrimSpec>>> variantSets;
  std::vector<PropertySpec> properties;             // in authored order
  std::vector<std::unique_ptr<PrimSpec>> children;  // in authored order
  int line = 0;

  const PrimSpec* FindChild(const std::string& childName) const;
  PrimSpec* FindChild(const std::string& childName);
  const PropertySpec* FindProperty(const std::string& propName) const;
  PropertySpec* FindProperty(const std::string& propName);
  // The attribute `name`, added (with `typeName` and `variability`) when the prim has none;
  // a given value becomes its default. For readers that build layers from other formats.
  PropertySpec* AddAttribute(const std::string& name, const std::string& typeName,
                             std::optional<Value> value,
                             Variability variability = Variability::Varying);
};

struct Layer {
  std::string identifier;  // path the layer was opened from (or a name for anonymous layers)
  std::string format;      // what it was read from: "usda", "usdc 0.8.0", "glTF" ("" if built)
  Dictionary metadata;     // all layer metadata as authored (doc, upAxis, customLayerData, ...)
  std::vector<std::string> subLayers;      // as authored, unresolved; strongest first
  std::vector<Reference> subLayerOffsets;  // parallel to subLayers (offset/scale only)
  PrimSpec pseudoRoot;                     // root prims are its children
  // Files read to build the layer besides `identifier` (a glTF file's external buffers).
  std::vector<std::string> externalFiles;

  // Convenience reads of well-known layer metadata (empty/NaN-free fallbacks).
  std::string DefaultPrim() const;
  std::optional<double> GetDouble(const std::string& key) const;
  std::optional<std::string> GetToken(const std::string& key) const;

  // Finds a prim spec by absolute path ("/World/Mesh"); nullptr when absent.
  // Variant contents are reached with selection syntax: "/Prim{set=variant}Child".
  const PrimSpec* FindPrim(const std::string& path) const;
  PrimSpec* FindOrCreateOver(const std::string& path);  // for authoring
};

}  // namespace hds
