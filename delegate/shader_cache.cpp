#include "delegate/shader_cache.h"

#include "shading/glsl_library.h"

namespace hds {

std::string AssembleShaderSource(const std::string& file, const std::vector<std::string>& defines,
                                 std::string* error) {
  std::optional<std::string> body = GlslSource(file, error);
  if (!body) return "";
  std::string source = "#version 450 core\n";
  for (const std::string& d : defines) source += "#define " + d + "\n";
  // Keep the info log's line numbers those of the library file.
  source += "#line 1\n" + *body;
  return source;
}

const GlProgram* ShaderCache::Get(const std::string& vertexFile, const std::string& fragmentFile,
                                  const std::vector<std::string>& defines, std::string* error) {
  std::string key = vertexFile + "|" + fragmentFile;
  for (const std::string& d : defines) key += "|" + d;
  auto it = programs_.find(key);
  if (it != programs_.end()) return it->second.get();

  std::string assembleError;
  const std::string vs = AssembleShaderSource(vertexFile, defines, &assembleError);
  const std::string fs = AssembleShaderSource(fragmentFile, defines, &assembleError);
  if (vs.empty() || fs.empty()) {
    *error = "shader source missing: " + assembleError;
    return nullptr;
  }
  auto program = std::make_unique<GlProgram>();
  std::string buildError;
  if (!program->Build({{GL_VERTEX_SHADER, vs, vertexFile}, {GL_FRAGMENT_SHADER, fs, fragmentFile}},
                      &buildError)) {
    *error = buildError;
    return nullptr;
  }
  return (programs_[key] = std::move(program)).get();
}

const GlProgram* ShaderCache::GetCompute(const std::string& computeFile,
                                         const std::vector<std::string>& defines,
                                         std::string* error) {
  std::string key = "compute|" + computeFile;
  for (const std::string& d : defines) key += "|" + d;
  auto it = programs_.find(key);
  if (it != programs_.end()) return it->second.get();

  std::string assembleError;
  const std::string cs = AssembleShaderSource(computeFile, defines, &assembleError);
  if (cs.empty()) {
    *error = "shader source missing: " + assembleError;
    return nullptr;
  }
  auto program = std::make_unique<GlProgram>();
  std::string buildError;
  if (!program->Build({{GL_COMPUTE_SHADER, cs, computeFile}}, &buildError)) {
    *error = buildError;
    return nullptr;
  }
  return (programs_[key] = std::move(program)).get();
}

}  // namespace hds
