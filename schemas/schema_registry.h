#pragma once
// Schema definitions (prim types, applied API schemas, shader nodes) read from the
// schema.usda-style files in schemas/*.usda, which are embedded into the library.
//
// A prim type is a `class "Mesh" (inherits = </PointBased>) { ...fallbacks... }`; an applied
// API schema is a class whose name ends in "API"; a shader node definition is a
// `def Shader "Name" { uniform token info:id = "Name" ...input fallbacks... }`.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "schemas/stage.h"

namespace hds {

struct SchemaDefinition {
  std::string name;  // "Mesh", "ShapingAPI", or the shader's info:id
  bool isApi = false;
  std::vector<std::string> ancestry;  // itself first, then its bases ("Mesh", "PointBased", ...)
  std::map<std::string, Attribute> fallbacks;  // own and inherited properties with defaults
  std::string doc;
};

class SchemaRegistry {
 public:
  // The registry built from the embedded schema files (parsed once, on first use).
  static const SchemaRegistry& Get();
  // A registry from schema layer texts (file name -> text); problems go into `diag`.
  static std::unique_ptr<SchemaRegistry> FromTexts(const std::map<std::string, std::string>& files,
                                                   Diagnostics& diag);

  const SchemaDefinition* FindType(const std::string& typeName) const;
  // Multiple-apply instance names ("CollectionAPI:lights") find their API.
  const SchemaDefinition* FindApi(const std::string& apiName) const;
  const SchemaDefinition* FindShader(const std::string& infoId) const;

  // `typeName` is `base` or derives from it. An unknown type is only itself.
  bool IsA(const std::string& typeName, const std::string& base) const;
  // The fallback of `attribute` for a prim of `typeName` with `apiSchemas` applied (applied
  // APIs are stronger than the type, the first listed strongest); nullptr when none.
  const Attribute* FindFallback(const std::string& typeName,
                                const std::vector<std::string>& apiSchemas,
                                const std::string& attribute) const;

  std::vector<std::string> TypeNames() const;
  std::vector<std::string> ShaderIds() const;
  // Problems found while reading the schema files (empty for the embedded set).
  const Diagnostics& diagnostics() const { return diag_; }

 private:
  std::map<std::string, SchemaDefinition> types_, apis_, shaders_;
  Diagnostics diag_;
};

// The embedded schema files: file name -> text (generated at build time).
const std::map<std::string, std::string>& EmbeddedSchemaFiles();

}  // namespace hds
