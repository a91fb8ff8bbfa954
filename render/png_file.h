// PNG files of an Image (render/image.h): frames, golden images, the UI's screenshots.
#pragma once

#include "render/image.h"

#include <filesystem>

namespace render {

// PNG through VTK's writer, written to a temporary name and renamed (atomic). compression 0-9.
void write_png(const Image& image, const std::filesystem::path& path, int compression = 4);
// An RGBA image of a PNG file (grey and RGB files filled out to RGBA, opaque where no alpha).
Image read_png(const std::filesystem::path& path);

}  // namespace render
