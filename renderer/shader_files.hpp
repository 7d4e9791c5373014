// shader_files.hpp: where the GLSL files live and how they are read. Shaders are data
// read at run time (so artists can edit them); this finds the folder and reads files
// with errors that name the path.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace furlab {

// The shader folder: `override_dir` if not empty, else $FURLAB_SHADERS, else the
// source tree's shaders/ (a developer build), else the installed data folder. Returns
// nullopt and sets `error` when the folder (or its shell.vert) is missing.
std::optional<std::filesystem::path> find_shader_dir(const std::string& override_dir, std::string& error);

// The program's own shader folder (the source tree's shaders/, else the installed
// one), whatever FURLAB_SHADERS says; nullopt when neither exists. Edits in the
// editor never go there (live/shader_folders.hpp makes a copy).
std::optional<std::filesystem::path> shipped_shader_dir();
// Whether `dir` is that folder (compared after resolving links and dots).
bool is_shipped_shader_dir(const std::filesystem::path& dir);

// Whether a file of the shader folder is a shader source (.vert, .frag, .glsl): what
// the hot reload watches, the annotation scan reads, the shader editor lists and the
// last good copy keeps.
bool is_shader_file(const std::filesystem::path& path);
// The shader files of `dir` (regular files, is_shader_file), sorted by name; empty if
// the folder cannot be read.
std::vector<std::filesystem::path> list_shader_files(const std::filesystem::path& dir);

// Reads a shader file through the one reader (io/file_read.hpp): regular files only,
// never blocking, at most kMaxShaderBytes, no NUL bytes; nullopt with `error`
// ("path: reason") on failure.
std::optional<std::string> read_text_file(const std::filesystem::path& path, std::string& error);

}  // namespace furlab
