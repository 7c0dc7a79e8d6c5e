#pragma once
// A rendered frame as the image layers its file holds: `hdstylized render`'s outputs and the
// Python module's RenderSession.render(out=...) write the same bytes through it.

#include <string>
#include <vector>

#include "delegate/render_request.h"
#include "tools/image_writer.h"

namespace hds {

// The AOVs of `result` named in `aovs` (known names; others are left out) as layers, ids as
// unsigned integers, with the frame number and, with an id AOV, the id -> prim map.
ImageLayers ToImageLayers(const RenderResult& result, const std::vector<std::string>& aovs,
                          double frame);

}  // namespace hds
