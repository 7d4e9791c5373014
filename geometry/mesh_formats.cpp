// mesh_formats.cpp: the formats by extension and the content checks (see the header).
// The checks are cheap looks at headers, not parsers: what they cannot judge (an
// OBJ's or a Collada file's body) is left to assimp, inside the import worker.
#include "geometry/mesh_formats.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <sstream>

namespace furlab {
namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

uint32_t le32(std::string_view b, size_t at) {
    uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<size_t>(i)]);
    return v;
}

bool has_nul(std::string_view b, size_t within) { return b.substr(0, within).find('\0') != std::string_view::npos; }

std::string_view skip_bom_and_space(std::string_view b) {
    if (b.substr(0, 3) == "\xEF\xBB\xBF") b.remove_prefix(3);
    while (!b.empty() && std::isspace(static_cast<unsigned char>(b.front()))) b.remove_prefix(1);
    return b;
}

std::string check_glb(std::string_view b) {
    if (b.size() < 20 || b.substr(0, 4) != "glTF") return "not a binary glTF file (no \"glTF\" header)";
    if (uint32_t version = le32(b, 4); version != 2)
        return "glTF version " + std::to_string(version) + "; furlab reads glTF 2.0";
    const uint64_t length = le32(b, 8), chunk = le32(b, 12);
    if (length > b.size())
        return "declares " + std::to_string(length) + " bytes, but the file has " + std::to_string(b.size());
    if (chunk + 20 > b.size())
        return "declares a JSON chunk of " + std::to_string(chunk) + " bytes, but the file has " +
               std::to_string(b.size());
    if (b.substr(16, 4) != "JSON") return "a binary glTF whose first chunk is not JSON";
    return {};
}

std::string check_stl(std::string_view b) {
    if (b.size() >= 84) {
        const uint64_t n = le32(b, 80);
        if (84 + 50 * n == b.size()) return {};  // binary, even when the header says "solid"
        if (skip_bom_and_space(b).substr(0, 5) != "solid")
            return "a binary STL declaring " + std::to_string(n) + " triangles (" + std::to_string(84 + 50 * n) +
                   " bytes), but the file has " + std::to_string(b.size());
    }
    if (skip_bom_and_space(b).substr(0, 5) != "solid") return "not an STL file (neither \"solid\" nor a binary STL)";
    return {};
}

// Each element's smallest size in the file: a binary scalar's bytes, a list's count;
// in ASCII at least a digit and a separator per value.
std::string check_ply(std::string_view b) {
    if (b.substr(0, 3) != "ply" || b.size() < 4 || (b[3] != '\n' && b[3] != '\r'))
        return "not a PLY file (no \"ply\" header)";
    const size_t end = b.find("end_header");
    if (end == std::string_view::npos || end > (1u << 20)) return "a PLY file without \"end_header\"";
    const size_t body_at = b.find('\n', end);
    const uint64_t body = body_at == std::string_view::npos ? 0 : b.size() - body_at - 1;
    std::istringstream header{std::string(b.substr(0, end))};
    bool ascii = true;
    struct Element {
        std::string name;
        double count = 0;
        uint64_t min_bytes = 0;
    };
    std::vector<Element> elements;
    auto scalar_size = [](const std::string& t) -> uint64_t {
        if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
        if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
        if (t == "double" || t == "float64") return 8;
        return 4;
    };
    for (std::string line; std::getline(header, line);) {
        std::istringstream words(line);
        std::string word;
        words >> word;
        if (word == "format") {
            std::string f;
            words >> f;
            ascii = f == "ascii";
        } else if (word == "element") {
            Element e;
            std::string count;
            words >> e.name >> count;
            if (count.empty() || count.find_first_not_of("0123456789") != std::string::npos)
                return "a PLY element \"" + e.name + "\" with the count \"" + count + "\"";
            e.count = std::stod(count);
            elements.push_back(e);
        } else if (word == "property" && !elements.empty()) {
            std::string type;
            words >> type;
            if (type == "list") words >> type;  // the count's type: a list has at least it
            elements.back().min_bytes += ascii ? 2 : scalar_size(type);
        }
    }
    double need = 0;
    for (const Element& e : elements) need += e.count * static_cast<double>(e.min_bytes);
    if (need > static_cast<double>(body)) {
        const Element& big = *std::max_element(elements.begin(), elements.end(), [](const Element& x, const Element& y) {
            return x.count * x.min_bytes < y.count * y.min_bytes;
        });
        std::ostringstream o;
        o.precision(0);
        o << std::fixed << "declares " << big.count << " " << big.name << " elements, at least " << need
          << " bytes, but the file has " << body << " after its header";
        return o.str();
    }
    return {};
}

}  // namespace

const std::vector<MeshFormat>& mesh_formats() {
    static const std::vector<MeshFormat> f = {{"obj", "OBJ"},         {"gltf", "glTF"}, {"glb", "binary glTF"},
                                              {"fbx", "FBX"},         {"ply", "PLY"},   {"stl", "STL"},
                                              {"dae", "Collada"}};
    return f;
}

const MeshFormat* mesh_format_of(const std::filesystem::path& path) {
    std::string ext = lower(path.extension().string());
    if (!ext.empty()) ext.erase(0, 1);
    for (const MeshFormat& f : mesh_formats())
        if (f.extension == ext) return &f;
    return nullptr;
}

std::string mesh_extensions_list() {
    std::string out = "it reads ";
    const auto& f = mesh_formats();
    for (size_t i = 0; i < f.size(); ++i) out += (i == 0 ? "." : i + 1 == f.size() ? " and ." : ", .") + f[i].extension;
    return out;
}

std::string check_mesh_content(const MeshFormat& format, std::string_view b) {
    const std::string& ext = format.extension;
    if (ext == "glb") return check_glb(b);
    if (ext == "stl") return check_stl(b);
    if (ext == "ply") return check_ply(b);
    if (ext == "gltf") {
        if (skip_bom_and_space(b).substr(0, 1) != "{") return "not a glTF file (not JSON; a .glb is binary glTF)";
        return {};
    }
    if (ext == "dae") {
        if (b.substr(0, 4096).find("<COLLADA") == std::string_view::npos) return "not a Collada file (no <COLLADA>)";
        return {};
    }
    if (ext == "fbx") {
        static constexpr std::string_view kBinary("Kaydara FBX Binary", 18);
        if (b.substr(0, kBinary.size()) == kBinary) return {};
        if (has_nul(b, 4096)) return "not an FBX file (binary, without the FBX header)";
        return {};
    }
    // OBJ: text with no declared counts; a binary file named .obj is not one.
    if (has_nul(b, 65536)) return "not an OBJ file (binary content; OBJ is text)";
    return {};
}

}  // namespace furlab
