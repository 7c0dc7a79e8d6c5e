#pragma once
// The names users give RenderRequest's choices (`render --edge-method`, the Python module's
// edge_method=, ...): one spelling for every front end. False for a name that is none.

#include <string>

#include "delegate/default_lights.h"
#include "delegate/render_request.h"

namespace hds {

bool ParseEdgeFieldMethod(const std::string& name, EdgeFieldMethod* method);   // exact, sparse
bool ParseColorPrecision(const std::string& name, ColorPrecision* precision);  // float, half
bool ParseDefaultLights(const std::string& name, DefaultLightsMode* mode);     // auto, on, off

}  // namespace hds
