#include "tools/frame_images.h"

#include <algorithm>

#include "delegate/aov.h"
#include "tools/frame_spec.h"

namespace hds {

ImageLayers ToImageLayers(const RenderResult& r, const std::vector<std::string>& aovs,
                          double frame) {
  ImageLayers layers;
  layers.width = r.width;
  layers.height = r.height;
  for (const std::string& aov : aovs) {
    const AovDescriptor* descriptor = FindAov(aov);  // names were checked when parsed
    const std::vector<float>* values = r.Values(aov);
    if (!descriptor || !values) continue;
    ImageLayer layer;
    layer.name = aov;
    layer.channels = descriptor->channels;
    if (descriptor->storage == AovStorage::Uint) {
      layer.storage = ChannelStorage::Uint;  // ids: exact above 2^24
      layer.uintValues.reserve(values->size());
      for (float v : *values) layer.uintValues.push_back(uint32_t(v + 0.5f));
    } else {
      layer.values = *values;
    }
    layers.layers.push_back(std::move(layer));
  }
  layers.metadata["hds:frame"] = FormatFrameNumber(frame, 1);
  // The id -> prim map belongs with the id AOV (EXR only): one attribute, line N naming id N,
  // instead of an attribute per prim in every file (5.3 MB for 100k meshes at 32x32).
  if (std::find(aovs.begin(), aovs.end(), "id") != aovs.end()) {
    std::string map;
    for (const std::string& path : r.primPaths) map += path + "\n";
    layers.metadata["hds:idPrims"] = map;
  }
  return layers;
}

}  // namespace hds
