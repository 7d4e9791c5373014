// shader_log.cpp: compiler logs and expansion errors into diagnostics (see header).
#include "renderer/shader_log.hpp"

#include <cctype>
#include <utility>

namespace furlab {
namespace {

constexpr std::string_view kEllipsis = "...";

bool is_digit(char c) { return c >= '0' && c <= '9'; }

void trim_front(std::string_view& s) {
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
}

void trim_back(std::string_view& s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
}

// Calls `each` with every line of `log`, without its line break and trailing space;
// blank lines are skipped.
template <class F>
void for_each_line(std::string_view log, F&& each) {
    size_t pos = 0;
    while (pos < log.size()) {
        size_t end = log.find('\n', pos);
        if (end == std::string_view::npos) end = log.size();
        std::string_view ln = log.substr(pos, end - pos);
        pos = end + 1;
        trim_back(ln);
        if (!ln.empty()) each(ln);
    }
}

const std::string& main_file(const ShaderSource& source) {
    static const std::string unknown = "?";
    return source.files.empty() ? unknown : source.files.front();
}

// The file and line the artist wrote for line `line` of the compiled text; the main
// file with `line` itself when the map has no such line (or a broken entry).
ShaderDiagnostic placed(const ShaderSource& source, int line, std::string_view severity, std::string_view message) {
    std::string_view file = main_file(source);
    if (line >= 1 && static_cast<size_t>(line) <= source.lines.size()) {
        const SourceLine& origin = source.lines[static_cast<size_t>(line - 1)];
        if (origin.file >= 0 && static_cast<size_t>(origin.file) < source.files.size()) {
            file = source.files[static_cast<size_t>(origin.file)];
            line = origin.line;
        }
    }
    return make_diagnostic(file, line, severity, message);
}

// "error"/"warning" at the start of `rest` (removed with what follows it up to the
// message: NVIDIA's code "C0000" and the colon); "error" when neither is there.
std::string_view take_severity(std::string_view& rest) {
    for (std::string_view sev : {std::string_view("error"), std::string_view("warning")}) {
        if (rest.substr(0, sev.size()) != sev) continue;
        rest.remove_prefix(sev.size());
        size_t c = rest.find(':');
        if (c != std::string_view::npos && c < 8) rest.remove_prefix(c + 1);
        trim_front(rest);
        return sev;
    }
    return "error";
}

}  // namespace

std::string clip_diagnostic_text(std::string_view text, size_t max_chars) {
    if (text.size() <= max_chars) return std::string(text);
    if (max_chars <= kEllipsis.size()) return std::string(kEllipsis.substr(0, max_chars));
    // The start says what it is, the end which file: keep both.
    const size_t keep = max_chars - kEllipsis.size(), head = keep - keep / 4, tail = keep / 4;
    std::string out(text.substr(0, head));
    out += kEllipsis;
    out += text.substr(text.size() - tail);
    return out;
}

ShaderDiagnostic make_diagnostic(std::string_view file, int line, std::string_view severity,
                                 std::string_view message) {
    return {clip_diagnostic_text(file, kMaxDiagnosticFile), line < 0 ? 0 : line, std::string(severity),
            clip_diagnostic_text(message, kMaxDiagnosticMessage)};
}

std::optional<int> parse_line_number(std::string_view text, size_t& pos) {
    const size_t start = pos;
    while (pos < text.size() && is_digit(text[pos])) ++pos;
    const size_t digits = pos - start;
    if (digits == 0 || digits > 9) return std::nullopt;
    int value = 0;
    for (size_t i = start; i < pos; ++i) value = value * 10 + (text[i] - '0');
    return value;
}

std::vector<ShaderDiagnostic> parse_info_log(std::string_view log, const ShaderSource& source) {
    std::vector<ShaderDiagnostic> out;
    for_each_line(log, [&](std::string_view ln) {
        // Mesa: "0:12(5): error: msg"; NVIDIA: "0(12) : error C1008: msg".
        size_t i = 0;
        while (i < ln.size() && is_digit(ln[i])) ++i;
        std::optional<int> line;
        size_t k = i + 1;
        if (i > 0 && i < ln.size() && (ln[i] == ':' || ln[i] == '(')) line = parse_line_number(ln, k);
        if (!line) {
            out.push_back(make_diagnostic(main_file(source), 0, "error", ln));
            return;
        }
        size_t colon = ln.find(':', k);
        std::string_view rest = colon == std::string_view::npos ? ln.substr(k) : ln.substr(colon + 1);
        trim_front(rest);
        const std::string_view severity = take_severity(rest);
        out.push_back(placed(source, *line, severity, rest));
    });
    return out;
}

std::vector<ShaderDiagnostic> parse_glslang_log(std::string_view log, const ShaderSource& source) {
    std::vector<ShaderDiagnostic> out;
    for_each_line(log, [&](std::string_view ln) {
        std::string_view severity;
        for (auto [prefix, sev] : {std::pair<std::string_view, std::string_view>{"ERROR: ", "error"},
                                   std::pair<std::string_view, std::string_view>{"WARNING: ", "warning"}}) {
            if (ln.substr(0, prefix.size()) != prefix) continue;
            ln.remove_prefix(prefix.size());
            severity = sev;
            break;
        }
        if (severity.empty()) return;  // glslang's other output: not a message
        // "<string>:<line>: <message>"
        size_t pos = 0;
        std::optional<int> line;
        if (parse_line_number(ln, pos) && pos < ln.size() && ln[pos] == ':') {
            ++pos;
            line = parse_line_number(ln, pos);
            if (line && (pos >= ln.size() || ln[pos] != ':')) line.reset();
        }
        if (!line) {
            // "1 compilation errors.  No code generated.": the count, not an error.
            size_t p = 0;
            if (parse_line_number(ln, p) && ln.substr(p, 13) == " compilation ") return;
            out.push_back(make_diagnostic(main_file(source), 0, severity, ln));
            return;
        }
        std::string_view message = ln.substr(pos + 1);
        trim_front(message);
        out.push_back(placed(source, *line, severity, message));
    });
    return out;
}

ShaderDiagnostic diagnostic_from_source_error(const ShaderSourceError& error) {
    return make_diagnostic(error.file, error.line, "error", error.message);
}

}  // namespace furlab
