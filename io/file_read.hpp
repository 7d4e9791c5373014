// file_read.hpp: the one way furlab reads a file. It opens without blocking (a FIFO
// in the shader folder or as a preset must never freeze the editor), refuses what is
// not a regular file (FIFOs, devices, directories, with the kind named), caps the
// size per kind of file (so /dev/zero or a huge file cannot eat the memory), and names
// the file in every error (control bytes escaped, io/printable.hpp). Symlinks are followed: what they point at must pass the
// same checks. It does not decide which files may be read (the shader folder's
// include rule lives with the shader sources); it only makes reading safe.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace furlab {

// Size caps per kind of file: far above anything real, far below what would hurt.
inline constexpr size_t kMaxPresetBytes = 1u << 20;   // 1 MiB
inline constexpr size_t kMaxShaderBytes = 1u << 20;   // 1 MiB per shader or include
inline constexpr size_t kMaxConfigBytes = 64u << 10;  // 64 KiB (window.json and the like)
inline constexpr size_t kMaxImageBytes = 256u << 20;  // 256 MiB per map image

// The bytes of `path`, at most `max_bytes` of them; nullopt with `error` set
// ("FILE: is a directory, not a regular file", "FILE: cannot open (reason)", "FILE: too large
// (N bytes, at most M)").
std::optional<std::string> read_file(const std::filesystem::path& path, size_t max_bytes, std::string& error);

// As read_file, and the content must be text: a NUL byte is refused with its offset,
// so every reader of shaders judges such a file the same way.
std::optional<std::string> read_text(const std::filesystem::path& path, size_t max_bytes, std::string& error);

// What a non-regular file is, for messages: "a directory", "a FIFO", "a device", ...
// Empty for a regular file or one that does not exist.
std::string special_file_kind(const std::filesystem::path& path);

}  // namespace furlab
