#pragma once
// UsdRender RenderSettings: reads the prim into scene/render_settings_data.h.

#include <glm/glm.hpp>
#include <optional>
#include <string>

#include "scene/render_settings_data.h"
#include "schemas/stage.h"

namespace hds {

// The first RenderSettings prim in traversal order (or the one at `path`), with schema
// defaults for what is not authored; nullopt when the stage has none.
std::optional<RenderSettingsData> ReadRenderSettings(const Stage& stage, double time,
                                                     const std::string& path = "");

}  // namespace hds
