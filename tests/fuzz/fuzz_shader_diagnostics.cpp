// fuzz_shader_diagnostics.cpp: libFuzzer target for everything that turns shader
// text into diagnostics: the #include expansion (over in-memory files cut from the
// input), the GL info-log and glslang-log parsers, and expansion errors. Any bytes
// must give diagnostics within the length caps, placed on a file the expansion
// read, never a crash, a hang or undefined behaviour. Built and run by
// scripts/fuzz-shaders (clang -fsanitize=fuzzer,address,undefined); a crash it
// finds becomes a case in tests/unit/shader_diagnostics_test.cpp.
#include "renderer/shader_log.hpp"
#include "renderer/shader_source.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace {

using namespace furlab;

void check(const std::vector<ShaderDiagnostic>& diags) {
    for (const ShaderDiagnostic& d : diags)
        if (d.file.size() > kMaxDiagnosticFile || d.message.size() > kMaxDiagnosticMessage || d.line < 0)
            __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    // The input is files separated by NUL bytes: "main.frag", then "1.glsl",
    // "2.glsl", ...; the last part is also read as a compiler log.
    std::map<std::string, std::string> files;
    size_t pos = 0;
    std::string_view last;
    for (int n = 0; pos <= input.size(); ++n) {
        size_t end = input.find('\0', pos);
        if (end == std::string_view::npos) end = input.size();
        last = input.substr(pos, end - pos);
        files[n == 0 ? "d/main.frag" : "d/" + std::to_string(n) + ".glsl"] = std::string(last);
        pos = end + 1;
    }
    auto read = [&](const std::filesystem::path& p, std::string& error) -> std::optional<std::string> {
        auto it = files.find(p.string());
        if (it != files.end()) return it->second;
        error = p.string() + ": cannot open (fuzz)";
        return std::nullopt;
    };
    ShaderSourceError error;
    auto src = load_shader_source("d/main.frag", error, read);
    if (!src) {
        if (error.file.empty() || error.message.empty()) __builtin_trap();
        check({diagnostic_from_source_error(error)});
        return 0;
    }
    if (src->lines.size() != static_cast<size_t>(std::count(src->text.begin(), src->text.end(), '\n')))
        __builtin_trap();
    src->insert_after_first_line("#define FURLAB_FUZZ 1\n");
    check(parse_info_log(last, *src));
    check(parse_glslang_log(last, *src));
    return 0;
}
