// mesh_wire.cpp: the worker's records, written and checked (see the header). Both ends
// are the same executable on the same machine, so numbers travel in native order.
#include "renderer/mesh_wire.hpp"

#include <cmath>
#include <cstring>
#include <type_traits>

namespace furlab::wire {
namespace {

static_assert(sizeof(Vertex) == 12 * sizeof(float) && std::is_trivially_copyable_v<Vertex>,
              "a Vertex travels as its 12 floats");

template <typename T>
void put(std::string& out, const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
}
void put_string(std::string& out, std::string_view s) {
    put(out, static_cast<uint64_t>(s.size()));
    out.append(s);
}

// Reads from the front of a payload, every read checked against what is left.
struct Reader {
    std::string_view rest;
    template <typename T>
    bool get(T& v) {
        if (rest.size() < sizeof v) return false;
        std::memcpy(&v, rest.data(), sizeof v);
        rest.remove_prefix(sizeof v);
        return true;
    }
    bool get_string(std::string& s, size_t cap) {
        uint64_t n = 0;
        if (!get(n) || n > cap || n > rest.size()) return false;
        s.assign(rest.substr(0, n));
        rest.remove_prefix(n);
        return true;
    }
};

bool finite(const float* f, int n) {
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(f[i])) return false;
    return true;
}

}  // namespace

std::string record(Record type, std::string_view payload) {
    std::string out;
    out.reserve(9 + payload.size());
    out.push_back(static_cast<char>(type));
    put(out, static_cast<uint64_t>(payload.size()));
    out.append(payload);
    return out;
}

std::string hello_record() {
    std::string p(kHello);
    put(p, kVersion);
    return record(Record::hello, p);
}

std::string progress_record(float fraction) {
    std::string p;
    put(p, fraction);
    return record(Record::progress, p);
}

std::string mesh_record(const Mesh& mesh) {
    std::string p;
    p.reserve(64 + mesh.name.size() + mesh.color_texture.size() + mesh.color_texture_bytes.size() +
              mesh.vertices.size() * sizeof(Vertex) + mesh.indices.size() * 4);
    put(p, kVersion);
    put(p, static_cast<uint64_t>(mesh.vertices.size()));
    put(p, static_cast<uint64_t>(mesh.indices.size()));
    put_string(p, mesh.name);
    put_string(p, mesh.color_texture);
    put_string(p, mesh.color_texture_bytes);
    p.append(reinterpret_cast<const char*>(mesh.vertices.data()), mesh.vertices.size() * sizeof(Vertex));
    p.append(reinterpret_cast<const char*>(mesh.indices.data()), mesh.indices.size() * sizeof(uint32_t));
    return record(Record::mesh, p);
}

bool take_records(std::string& buffer, size_t max_mesh_bytes, std::vector<Parsed>& out, std::string& error) {
    size_t at = 0;
    bool ok = true;
    while (buffer.size() - at >= 9) {
        const auto type = static_cast<Record>(buffer[at]);
        uint64_t length = 0;
        std::memcpy(&length, buffer.data() + at + 1, sizeof length);
        const bool known = type == Record::hello || type == Record::progress || type == Record::warning ||
                           type == Record::error || type == Record::mesh;
        const size_t cap = type == Record::mesh ? max_mesh_bytes : kMaxMessageBytes;
        if (!known || length > cap) {
            error = !known ? "an unknown record (" + std::to_string(static_cast<int>(type)) + ")"
                           : "a record of " + std::to_string(length) + " bytes (at most " + std::to_string(cap) + ")";
            ok = false;
            break;
        }
        if (buffer.size() - at - 9 < length) break;  // not all here yet
        out.push_back({type, buffer.substr(at + 9, length)});
        at += 9 + length;
    }
    buffer.erase(0, at);
    return ok;
}

std::optional<Mesh> read_mesh(std::string_view payload, std::string& error) {
    Reader r{payload};
    uint32_t version = 0;
    uint64_t nv = 0, ni = 0;
    Mesh m;
    if (!r.get(version) || version != kVersion) {
        error = "a mesh of another version";
        return std::nullopt;
    }
    if (!r.get(nv) || !r.get(ni) || !r.get_string(m.name, 4096) || !r.get_string(m.color_texture, 4096) ||
        !r.get_string(m.color_texture_bytes, r.rest.size())) {
        error = "a truncated mesh header";
        return std::nullopt;
    }
    // Counts first, against the bytes there are, before anything is allocated.
    if (nv == 0 || ni == 0 || ni % 3 != 0 || nv > UINT32_MAX || nv > r.rest.size() / sizeof(Vertex) ||
        ni > r.rest.size() / 4 || nv * sizeof(Vertex) + ni * 4 != r.rest.size()) {
        error = "counts that do not fit the mesh's bytes (" + std::to_string(nv) + " vertices, " +
                std::to_string(ni) + " indices, " + std::to_string(r.rest.size()) + " bytes)";
        return std::nullopt;
    }
    m.vertices.resize(nv);
    m.indices.resize(ni);
    std::memcpy(m.vertices.data(), r.rest.data(), nv * sizeof(Vertex));
    std::memcpy(m.indices.data(), r.rest.data() + nv * sizeof(Vertex), ni * 4);
    for (size_t i = 0; i < nv; ++i) {
        const Vertex& v = m.vertices[i];
        const bool unit = std::abs(std::sqrt(v.normal.x * v.normal.x + v.normal.y * v.normal.y + v.normal.z * v.normal.z) - 1.0f) < 1e-3f &&
                          std::abs(std::sqrt(v.tangent.x * v.tangent.x + v.tangent.y * v.tangent.y + v.tangent.z * v.tangent.z) - 1.0f) < 1e-3f;
        if (!finite(&v.position.x, 3) || !finite(&v.uv.x, 2) || !finite(&v.normal.x, 3) || !finite(&v.tangent.x, 4) ||
            !unit || (v.tangent.w != 1.0f && v.tangent.w != -1.0f)) {
            error = "vertex " + std::to_string(i) + " is not a finite point with a unit normal and tangent";
            return std::nullopt;
        }
    }
    for (size_t i = 0; i < ni; ++i)
        if (m.indices[i] >= nv) {
            error = "index " + std::to_string(i) + " is " + std::to_string(m.indices[i]) + ", past the " +
                    std::to_string(nv) + " vertices";
            return std::nullopt;
        }
    return m;
}

std::optional<float> read_progress(std::string_view payload) {
    float f = 0;
    if (payload.size() != sizeof f) return std::nullopt;
    std::memcpy(&f, payload.data(), sizeof f);
    if (!std::isfinite(f) || f < 0.0f || f > 1.0f) return std::nullopt;
    return f;
}

bool is_hello(std::string_view payload) {
    uint32_t v = 0;
    if (payload.size() != kHello.size() + sizeof v || payload.substr(0, kHello.size()) != kHello) return false;
    std::memcpy(&v, payload.data() + kHello.size(), sizeof v);
    return v == kVersion;
}

}  // namespace furlab::wire
