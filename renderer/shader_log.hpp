// shader_log.hpp: compiler messages into diagnostics: a GL driver's info log (Mesa
// or NVIDIA), glslang's log, and the include expansion's own errors. Every parser
// here reads its input once, left to right, with bounded numbers (no stoi, no regex:
// a log or a file name is artist or driver text of any length) and clips what it
// copies out (clip_diagnostic_text), so a hostile file name cannot overflow a
// stack or flood a terminal. Text only: no GL, no glslang.
#pragma once

#include "renderer/shader_diagnostic.hpp"
#include "renderer/shader_source.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace furlab {

// The longest file name and message a diagnostic carries; longer ones keep their
// start and end with "...".
inline constexpr size_t kMaxDiagnosticFile = 256;
inline constexpr size_t kMaxDiagnosticMessage = 1024;
std::string clip_diagnostic_text(std::string_view text, size_t max_chars);
// A diagnostic with file and message clipped to the limits above.
ShaderDiagnostic make_diagnostic(std::string_view file, int line, std::string_view severity,
                                 std::string_view message);

// Parses a GL info log (Mesa "0:12(5): error: ..." or NVIDIA "0(12) : error C0000: ...")
// into diagnostics, mapping each line number of the compiled text back to the file
// and line it came from (see shader_source.hpp). Lines it cannot parse are kept
// whole, line 0, against the main file.
std::vector<ShaderDiagnostic> parse_info_log(std::string_view log, const ShaderSource& source);

// Parses glslang's log ("ERROR: 0:12: 'x' : undeclared identifier", "WARNING: ...")
// the same way. Its summary lines ("ERROR: 1 compilation errors.  No code
// generated.") are dropped; other lines of "ERROR: "/"WARNING: " without a place are
// kept, line 0, against the main file; lines of neither kind are dropped.
std::vector<ShaderDiagnostic> parse_glslang_log(std::string_view log, const ShaderSource& source);

// An include expansion failure as a diagnostic: at the #include line when there is
// one, else against the file as a whole.
ShaderDiagnostic diagnostic_from_source_error(const ShaderSourceError& error);

// The digits at `pos` as a line number, `pos` moved past them: nullopt when there
// are none, or more than 9 (no line of a shader is that far down; the caller then
// treats the text as unparsed rather than overflowing).
std::optional<int> parse_line_number(std::string_view text, size_t& pos);

}  // namespace furlab
