// atomic_file.hpp: writes a file so that it is never half-written: the bytes go to a
// temporary file in the same folder, are flushed and synced, and the temporary is
// renamed over the target. Any failure leaves the previous file as it was and says
// why. Used for PNGs and presets. No GL.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace furlab {

// `fail_after_bytes` makes the write fail after that many bytes (tests only).
bool write_file_atomically(const std::string& path, std::string_view bytes, std::string& error,
                           size_t fail_after_bytes = static_cast<size_t>(-1));

}  // namespace furlab
