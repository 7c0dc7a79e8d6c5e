#pragma once
// Programs assembled from the embedded GLSL library (shading/glsl/), compiled once per
// variant (a set of #defines) and kept for the life of the renderer.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "delegate/gl_program.h"

namespace hds {

class ShaderCache {
 public:
  // `vertexFile`/`fragmentFile` name files of the GLSL library; `defines` become `#define X`
  // lines after the version line. Returns null and fills `error` when a stage fails.
  const GlProgram* Get(const std::string& vertexFile, const std::string& fragmentFile,
                       const std::vector<std::string>& defines, std::string* error);
  // A compute program from one library file (the same defines and errors as Get).
  const GlProgram* GetCompute(const std::string& computeFile,
                              const std::vector<std::string>& defines, std::string* error);
  size_t size() const { return programs_.size(); }

 private:
  std::map<std::string, std::unique_ptr<GlProgram>> programs_;
};

// The library file with its #includes resolved, behind "#version 450 core" and the defines.
std::string AssembleShaderSource(const std::string& file, const std::vector<std::string>& defines,
                                 std::string* error);

}  // namespace hds
