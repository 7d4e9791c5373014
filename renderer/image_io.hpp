// image_io.hpp: PNG files for Image. Writing is atomic (temporary file in the same
// folder, synced, renamed over the target), so a render or screenshot interrupted
// midway never leaves a truncated PNG where a good one was.
#pragma once

#include "renderer/render_target.hpp"

#include <optional>
#include <string>

namespace furlab {

// Writes `img` as an 8-bit RGBA PNG; false with `error` ("path: reason").
bool write_png(const std::string& path, const Image& img, std::string& error);

// Reads any PNG into RGBA; nullopt with `error` on failure (used by tests and tools).
std::optional<Image> read_png(const std::string& path, std::string& error);

}  // namespace furlab
