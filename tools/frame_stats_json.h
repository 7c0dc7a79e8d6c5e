#pragma once
// One frame's FrameStats as `hdstylized render --stats` writes them (and the Python module's
// RenderSession.stats() returns them).

#include <nlohmann/json.hpp>

#include "delegate/render_stats.h"

namespace hds {

nlohmann::json StatsJson(const FrameStats& stats);

}  // namespace hds
