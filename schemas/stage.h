#pragma once
// A composed stage: layers combined by USD's composition rules (LIVRPS: local opinions,
// inherits, variants, references, payloads, specializes; subLayer stacks within each), with
// the strongest opinion winning per field, flattened into a tree of composed Prims.
//
// The stage is immutable once opened, but for session edits (SetValue): a host's live changes,
// stronger than every layer and saved to none. Values are resolved at a time code on request.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "base/value.h"
#include "schemas/layer.h"

namespace hds {

class Prim;

// A composed attribute: the strongest opinion's default and time samples, the union of
// metadata (strongest per key), and the strongest connection list.
struct Attribute {
  std::string name;
  std::string typeName;  // as declared by the strongest spec ("float3[]")
  Variability variability = Variability::Varying;
  bool custom = false;
  std::optional<Value> defaultValue;
  TimeSamples timeSamples;               // already mapped through layer offsets
  std::vector<std::string> connections;  // absolute target paths ("/Mat/Tex.outputs:rgb")
  Dictionary metadata;                   // interpolation, elementSize, ...
  SourceLocation where;                  // the strongest authoring spec
  bool isFallback = false;               // true when it comes from the schema definition

  // Time samples win over the default; linear interpolation between samples (held for
  // non-numeric types), held before the first and after the last. A blocked (`None`) value,
  // or nothing at all, returns an empty Value.
  Value Get(double time) const;
  // More than one distinct time sample.
  bool IsTimeVarying() const;
  std::string Interpolation() const;  // metadata "interpolation" or "" when not authored
  int ElementSize() const;            // metadata "elementSize" or 1
};

struct Relationship {
  std::string name;
  std::vector<std::string> targets;  // absolute paths, composed list ops applied
  SourceLocation where;
  Dictionary metadata;  // bindMaterialAs, ... (strongest per key)
};

class Prim {
 public:
  const std::string& path() const { return path_; }
  const std::string& name() const { return name_; }
  const std::string& typeName() const { return typeName_; }
  Specifier specifier() const { return specifier_; }
  const std::vector<std::string>& apiSchemas() const { return apiSchemas_; }
  bool HasAPI(const std::string& api) const;
  // Type hierarchy from the schema definitions: IsA("Gprim") holds for a Mesh.
  bool IsA(const std::string& schemaType) const;
  bool IsActive() const { return active_; }
  bool IsInstanceable() const { return instanceable_; }
  // Instanceable prims with equal non-empty keys are instances of one prototype
  // (composition.cpp InstanceKey says what counts as the same); "" otherwise.
  const std::string& instanceKey() const { return instanceKey_; }
  const Dictionary& metadata() const { return metadata_; }
  const SourceLocation& where() const { return where_; }

  const Prim* parent() const { return parent_; }
  const std::vector<const Prim*>& children() const { return children_; }

  // Authored attribute, or the schema fallback for the prim's type and applied API schemas,
  // or nullptr.
  const Attribute* GetAttribute(const std::string& name) const;
  const Relationship* GetRelationship(const std::string& name) const;
  // Value at `time`: authored, else schema fallback, else empty.
  Value Get(const std::string& name, double time) const;
  // Authored properties only, in name order.
  const std::map<std::string, Attribute>& attributes() const { return attributes_; }
  const std::map<std::string, Relationship>& relationships() const { return relationships_; }

 private:
  friend class StageBuilder;
  friend class Stage;
  std::string path_, name_, typeName_;
  Specifier specifier_ = Specifier::Def;
  std::vector<std::string> apiSchemas_;
  bool active_ = true;
  bool instanceable_ = false;
  std::string instanceKey_;
  Dictionary metadata_;
  SourceLocation where_;
  const Prim* parent_ = nullptr;
  std::vector<const Prim*> children_;
  std::map<std::string, Attribute> attributes_;
  std::map<std::string, Relationship> relationships_;
};

struct StageTimeRange {
  double startTimeCode = 0.0;  // 0 and 0 when not authored
  double endTimeCode = 0.0;
  double timeCodesPerSecond = 24.0;
  double framesPerSecond = 24.0;
  bool authored = false;  // startTimeCode/endTimeCode present in the root layer
};

class Stage {
 public:
  // Opens a .usda/.usd text layer (or a .gltf/.glb file) and composes it. Returns nullptr
  // only when the root layer itself cannot be read; problems in referenced layers (missing
  // files, cycles, bad values) are recorded in `diag` naming the layer and the arc, and the
  // rest of the stage still composes.
  static std::unique_ptr<Stage> Open(const std::string& path, Diagnostics& diag);
  // Composes an in-memory root layer (tests, tools); its identifier anchors relative paths.
  static std::unique_ptr<Stage> FromLayer(std::shared_ptr<const Layer> root, Diagnostics& diag);

  const Prim& PseudoRoot() const;
  const Prim* GetPrim(const std::string& path) const;
  // Depth-first, pre-order, authored child order; `def` prims only (no classes, no pure
  // overs without a def), active ones only.
  std::vector<const Prim*> Traverse() const;

  const StageTimeRange& timeRange() const { return timeRange_; }
  char upAxis() const { return upAxis_; }  // 'Y' (default) or 'Z'
  double metersPerUnit() const { return metersPerUnit_; }
  const std::string& defaultPrim() const { return defaultPrim_; }
  const Layer& rootLayer() const { return *rootLayer_; }
  // Every layer that took part in composition, root first (for `inspect`).
  const std::vector<std::shared_ptr<const Layer>>& usedLayers() const { return usedLayers_; }

  // A session edit: `value` becomes the attribute's value at every time (its time samples go).
  // The attribute must exist (authored or a schema fallback) and `value` must have its shape
  // (numbers or text, tuple size, array or not); false with `error` otherwise.
  bool SetValue(const std::string& primPath, const std::string& attribute, const Value& value,
                std::string* error);
  // A session edit of an attribute's whole opinion (default and time samples), which may be
  // new to the prim (painted offsets). An attribute the prim has keeps its type: false with
  // `error` when `attribute.typeName` differs, or the prim does not exist.
  bool SetAttribute(const std::string& primPath, const Attribute& attribute, std::string* error);

 private:
  friend class StageBuilder;
  std::shared_ptr<const Layer> rootLayer_;
  std::vector<std::shared_ptr<const Layer>> usedLayers_;
  std::vector<std::unique_ptr<Prim>> prims_;  // owns every composed prim; [0] is the root
  std::map<std::string, const Prim*> byPath_;
  StageTimeRange timeRange_;
  char upAxis_ = 'Y';
  double metersPerUnit_ = 0.01;
  std::string defaultPrim_;
};

}  // namespace hds
