// shader_source.cpp: #include expansion with its line map (see header).
#include "renderer/shader_source.hpp"

#include "renderer/shader_files.hpp"

#include <algorithm>

namespace furlab {
namespace {

constexpr int kMaxDepth = 8;

namespace fs = std::filesystem;

// Whether `inner` lies inside `root` (both normalised the same way).
bool inside(const fs::path& root, const fs::path& inner) {
    const fs::path rel = inner.lexically_relative(root);
    return !rel.empty() && *rel.begin() != ".." && !rel.is_absolute();
}

// Where `name`, included from `from`, resolves, or why it may not be read: includes
// are files of the shader folder (`root`, the folder of the file being loaded) and of
// its subfolders only. The reason never shows the refused file's content, which is
// never read.
std::optional<fs::path> resolve_include(const fs::path& folder, const fs::path& from, std::string_view name,
                                        std::string& why) {
    const fs::path root = folder.empty() ? fs::path(".") : folder;
    const fs::path inc(name);
    if (inc.is_absolute()) {
        why = "an absolute path; includes are files of the shader folder";
        return std::nullopt;
    }
    const fs::path target = (from.parent_path() / inc).lexically_normal();
    // Judged as absolute paths, so a folder given as "" or "." compares as any other.
    if (!inside(fs::absolute(root).lexically_normal(), fs::absolute(target).lexically_normal())) {
        why = "leaves the shader folder; includes are files of the shader folder";
        return std::nullopt;
    }
    // A symlink inside the folder may point out of it: judged by where it leads.
    std::error_code ec;
    if (fs::exists(target, ec)) {
        const fs::path real = fs::canonical(target, ec), real_root = fs::canonical(root, ec);
        if (!ec && !inside(real_root, real)) {
            why = "a link that leaves the shader folder; includes are files of the shader folder";
            return std::nullopt;
        }
    }
    return target;
}

bool expand(const fs::path& root, const fs::path& path, int depth, const ShaderFileReader& read,
            ShaderSource& out, ShaderSourceError& error) {
    if (depth > kMaxDepth) {
        error = {path.string(), 0, "includes nest deeper than " + std::to_string(kMaxDepth) + " (a cycle?)"};
        return false;
    }
    std::string read_error;
    auto text = read ? read(path, read_error) : read_text_file(path, read_error);
    if (!text) {
        // The reader's "path: reason": the reason is the message.
        const std::string prefix = path.string() + ": ";
        const bool named = read_error.compare(0, prefix.size(), prefix) == 0;
        error = {path.string(), 0, named ? read_error.substr(prefix.size()) : read_error};
        return false;
    }
    const int number = static_cast<int>(out.files.size());
    out.files.push_back(path.string());

    int line_no = 0;
    size_t pos = 0;
    while (pos < text->size()) {
        size_t end = text->find('\n', pos);
        if (end == std::string::npos) end = text->size();
        std::string_view line = std::string_view(*text).substr(pos, end - pos);
        pos = end + 1;
        ++line_no;
        const IncludeLine inc = parse_include_line(line);
        if (inc.kind == IncludeLine::malformed) {
            error = {path.string(), line_no, "expected #include \"file\""};
            return false;
        }
        if (inc.kind == IncludeLine::include) {
            std::string why;
            const auto target = resolve_include(root, path, inc.name, why);
            if (!target) {
                error = {path.string(), line_no, "#include \"" + std::string(inc.name) + "\" is refused: " + why};
                return false;
            }
            ShaderSourceError inner;
            if (!expand(root, *target, depth + 1, read, out, inner)) {
                error = {path.string(), line_no, "in this include: " + inner.to_string()};
                return false;
            }
            continue;
        }
        out.text += line;
        out.text += '\n';
        out.lines.push_back({number, line_no});
    }
    return true;
}

}  // namespace

std::string ShaderSourceError::to_string() const {
    return line > 0 ? file + ":" + std::to_string(line) + ": " + message : file + ": " + message;
}

IncludeLine parse_include_line(std::string_view line) {
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos || line.compare(first, 8, "#include") != 0) return {};
    const size_t open = line.find('"', first + 8);
    const size_t close = open == std::string_view::npos ? open : line.find('"', open + 1);
    if (close == std::string_view::npos || close == open + 1) return {IncludeLine::malformed, {}};
    return {IncludeLine::include, line.substr(open + 1, close - open - 1)};
}

void ShaderSource::insert_after_first_line(const std::string& block) {
    size_t eol = text.find('\n');
    if (eol == std::string::npos || block.empty()) return;
    text.insert(eol + 1, block);
    size_t count = static_cast<size_t>(std::count(block.begin(), block.end(), '\n'));
    SourceLine first = lines.empty() ? SourceLine{0, 1} : lines.front();
    lines.insert(lines.begin() + (lines.empty() ? 0 : 1), count, first);
}

std::optional<ShaderSource> load_shader_source(const std::filesystem::path& path, ShaderSourceError& error,
                                               const ShaderFileReader& read) {
    ShaderSource src;
    if (!expand(path.parent_path(), path, 0, read, src, error)) return std::nullopt;
    return src;
}

std::optional<ShaderSource> load_shader_source(const std::filesystem::path& path, std::string& error) {
    ShaderSourceError e;
    auto src = load_shader_source(path, e);
    if (!src) error = e.to_string();
    return src;
}

}  // namespace furlab
