#pragma once
// Reads MaterialX documents (.mtlx, through pugixml) into the Layer data model, the way
// OpenUSD's usdMtlx file format plugin maps them, so that a look referenced or sublayered from
// a .mtlx file (`references = @./Asset_mat.mtlx@</MaterialX/Materials>`) binds as in OpenUSD.
//
// Mapping (MaterialX 1.38+ documents: `surfacematerial` nodes and shader nodes):
// - Each `surfacematerial` M is a `Material` at /MaterialX/Materials/M whose
//   `outputs:mtlx:surface` connects to the surface shader node, a `Shader` child named after
//   its node definition (ND_<category>_<type>, e.g. ND_standard_surface_surfaceshader, also the
//   shader's info:id). The shader's values become the material's interface inputs, which the
//   shader's inputs connect to, as usdMtlx authors them.
// - A shader input connected to a nodegraph output (`nodegraph`/`output`) connects to
//   /MaterialX/Materials/M/NG.outputs:OUT, a `NodeGraph` child holding one `Shader` per node
//   (info:id ND_<category>_<type>, or the node's `nodedef`), with their connections. Nodes at
//   document level (`nodename`) are gathered into the implicit nodegraph
//   /MaterialX/Materials/M/NodeGraphs, as usdMtlx names it.
// - usdMtlx defines the shaders and nodegraphs once under /MaterialX/Shaders and
//   /MaterialX/NodeGraphs and references them into each material; here they are written
//   directly under each material, which composes to the same prims.
// - Values are typed as usdMtlx types them (color3 -> color3f, vector2 -> float2, filename ->
//   asset relative to the document, with `fileprefix` applied, ...).
// - Errors: a file that is not well-formed XML or not a <materialx> document returns nullptr
//   with one error naming the file and line. Nodes the toon look does not read are reported
//   once per material (docs/stage-vocabulary.md lists what is read).

#include <memory>
#include <string>

#include "base/diagnostics.h"
#include "schemas/layer.h"

namespace hds {

std::shared_ptr<Layer> ReadMtlxLayer(const std::string& path, Diagnostics& diag);

// True for the `.mtlx` extension (case-insensitive).
bool IsMtlxPath(const std::string& path);

}  // namespace hds
