#pragma once
// 8-bit PNG frames through libpng, without OpenImageIO (issue 20: loading OpenImageIO's ~250
// libraries is most of a farm task's start-up). The bytes are those OpenImageIO 2.4's PNG
// writer wrote for the same frame: straight alpha, sRGB bytes (tools/eight_bit.h), its chunks
// (oFFs, sRGB + gAMA + cHRM, one tEXt per string attribute, "oiio:ColorSpace" first), no
// filters and the same zlib level (tests/gl/png_writer_test.cpp compares them byte for byte).

#include <string>
#include <vector>

#include "tools/image_writer.h"

namespace hds {

// False for what only OpenImageIO writes the way it did: metadata names its PNG writer turns
// into other chunks (DateTime, Artist, ...), which then go through OpenImageIO.
bool EncodesPngWithoutOiio(const ImageLayers& image);

// The color layer (3 or 4 float channels, linear, alpha premultiplied) as a PNG file's bytes.
bool EncodePng(const ImageLayers& image, int compressionLevel, std::vector<unsigned char>* out,
               std::string* error);

}  // namespace hds
