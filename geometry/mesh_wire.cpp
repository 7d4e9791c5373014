// mesh_wire.cpp: the worker's records, written and read (see the header). Both ends
// are the same executable on the same machine, so numbers travel in native order.
#include "geometry/mesh_wire.hpp"

#include "geometry/skeleton_wire.hpp"

#include <cmath>
#include <cstring>
#include <sys/mman.h>
#include <type_traits>

namespace furlab::wire {
namespace {

static_assert(sizeof(Vertex) == 12 * sizeof(float) && std::is_trivially_copyable_v<Vertex>,
              "a Vertex travels as its 12 floats");

// A mesh's counts: version, vertices, indices, the strings' bytes.
constexpr size_t kMeshHead = 4 + 8 + 8 + 8;
constexpr size_t kMaxName = 4096;

template <typename T>
void put(std::string& out, const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
}
void put_string(std::string& out, std::string_view s) {
    put(out, static_cast<uint64_t>(s.size()));
    out.append(s);
}
template <typename T>
T get(const char* at) {
    T v;
    std::memcpy(&v, at, sizeof v);
    return v;
}
// Takes a length-prefixed string of at most `cap` bytes off the front of `rest`.
bool take_string(std::string_view& rest, std::string& s, size_t cap) {
    if (rest.size() < 8) return false;
    const uint64_t n = get<uint64_t>(rest.data());
    rest.remove_prefix(8);
    if (n > cap || n > rest.size()) return false;
    s.assign(rest.substr(0, n));
    rest.remove_prefix(n);
    return true;
}
// Asks for transparent huge pages over the whole 2 MB blocks inside [at, at + bytes).
void prefer_huge_pages(void* at, size_t bytes) {
    constexpr uintptr_t kHuge = uintptr_t{2} << 20;
    const uintptr_t begin = (reinterpret_cast<uintptr_t>(at) + kHuge - 1) & ~(kHuge - 1);
    const uintptr_t end = (reinterpret_cast<uintptr_t>(at) + bytes) & ~(kHuge - 1);
    if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

std::string framing(Record type, uint64_t length) {
    std::string out(1, static_cast<char>(type));
    put(out, length);
    return out;
}

}  // namespace

std::string record(Record type, std::string_view payload) { return framing(type, payload.size()).append(payload); }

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

std::string timing_record(double seconds) {
    std::string p;
    put(p, seconds);
    return record(Record::timing, p);
}

MeshParts mesh_record(const Mesh& mesh) {
    MeshParts parts;
    put_string(parts.tail, mesh.name);
    put_string(parts.tail, mesh.color_texture);
    put_string(parts.tail, mesh.up_axis);
    put_string(parts.tail, skeleton_bytes(mesh));
    put_string(parts.tail, mesh.color_texture_bytes);
    parts.vertices = {reinterpret_cast<const char*>(mesh.vertices.data()), mesh.vertices.size() * sizeof(Vertex)};
    parts.indices = {reinterpret_cast<const char*>(mesh.indices.data()), mesh.indices.size() * sizeof(uint32_t)};
    parts.head = framing(Record::mesh, kMeshHead + parts.vertices.size() + parts.indices.size() + parts.tail.size());
    put(parts.head, kVersion);
    put(parts.head, static_cast<uint64_t>(mesh.vertices.size()));
    put(parts.head, static_cast<uint64_t>(mesh.indices.size()));
    put(parts.head, static_cast<uint64_t>(parts.tail.size()));
    return parts;
}

bool Reader::fail(std::string why) {
    error_ = std::move(why);
    return false;
}

Reader::Space Reader::space() {
    switch (part_) {
    case Part::header:
    case Part::mesh_head: return {header_ + got_, want_ - got_};
    case Part::message: return {message_.data() + got_, want_ - got_};
    case Part::vertices: return {reinterpret_cast<char*>(building_.vertices.data()) + got_, want_ - got_};
    case Part::indices: return {reinterpret_cast<char*>(building_.indices.data()) + got_, want_ - got_};
    case Part::tail: return {tail_.data() + got_, want_ - got_};
    }
    return {nullptr, 0};
}

bool Reader::advance(size_t n) {
    if (!error_.empty()) return false;
    got_ += n;
    // Parts of no bytes (an empty message, a mesh's empty tail) finish at once too.
    while (got_ == want_)
        if (!finish_part()) return false;
    return true;
}

bool Reader::finish_part() {
    got_ = 0;
    switch (part_) {
    case Part::header: {
        type_ = static_cast<Record>(header_[0]);
        length_ = get<uint64_t>(header_ + 1);
        const bool known = type_ == Record::hello || type_ == Record::progress || type_ == Record::warning ||
                           type_ == Record::error || type_ == Record::timing || type_ == Record::mesh;
        if (!known) return fail("an unknown record (" + std::to_string(static_cast<int>(header_[0])) + ")");
        const size_t cap = type_ == Record::mesh ? max_mesh_ : kMaxMessageBytes;
        if (length_ > cap)
            return fail("a record of " + std::to_string(length_) + " bytes (at most " + std::to_string(cap) + ")");
        if (type_ == Record::mesh) {
            if (length_ < kMeshHead) return fail("a mesh record too short for its counts");
            part_ = Part::mesh_head;
            want_ = kMeshHead;
        } else {
            part_ = Part::message;
            message_.assign(length_, '\0');
            want_ = length_;
        }
        return true;
    }
    case Part::message:
        messages.push_back({type_, std::move(message_)});
        message_.clear();
        break;
    case Part::mesh_head: {
        const uint32_t version = get<uint32_t>(header_);
        const uint64_t nv = get<uint64_t>(header_ + 4), ni = get<uint64_t>(header_ + 12),
                       nt = get<uint64_t>(header_ + 20);
        const uint64_t body = length_ - kMeshHead;
        if (version != kVersion) return fail("a mesh of another version (" + std::to_string(version) + ")");
        // The counts, against the record's length, before anything is allocated.
        if (nv > UINT32_MAX || nv > body / sizeof(Vertex) || ni > body / 4 || nt > body ||
            nv * sizeof(Vertex) + ni * 4 + nt != body)
            return fail("counts that do not fit the mesh's bytes (" + std::to_string(nv) + " vertices, " +
                        std::to_string(ni) + " indices, " + std::to_string(body) + " bytes)");
        building_ = Mesh{};
        // Reserved first, untouched, so the pages can be huge ones before resize()
        // touches them: 108 MB in 4 KB faults cost a quarter of a second here.
        building_.vertices.reserve(nv);
        building_.indices.reserve(ni);
        prefer_huge_pages(building_.vertices.data(), nv * sizeof(Vertex));
        prefer_huge_pages(building_.indices.data(), ni * sizeof(uint32_t));
        building_.vertices.resize(nv);
        building_.indices.resize(ni);
        tail_.assign(nt, '\0');
        part_ = Part::vertices;
        want_ = nv * sizeof(Vertex);
        return true;
    }
    case Part::vertices:
        part_ = Part::indices;
        want_ = building_.indices.size() * 4;
        return true;
    case Part::indices:
        part_ = Part::tail;
        want_ = tail_.size();
        return true;
    case Part::tail: {
        std::string_view rest = tail_;
        std::string skeleton;
        if (!take_string(rest, building_.name, kMaxName) || !take_string(rest, building_.color_texture, kMaxName) ||
            !take_string(rest, building_.up_axis, 1) || !take_string(rest, skeleton, rest.size()) ||
            !take_string(rest, building_.color_texture_bytes, rest.size()) || !rest.empty())
            return fail("a mesh whose names do not fit their bytes");
        if (!building_.up_axis.empty() && building_.up_axis != "y" && building_.up_axis != "z")
            return fail("a mesh with an up axis that is neither y nor z");
        std::string why;
        if (!validate_mesh(building_, why)) return fail("a damaged mesh (" + why + ")");
        if (!read_skeleton(skeleton, building_, why)) return fail(why);
        mesh = std::move(building_);
        building_ = Mesh{};
        tail_.clear();
        break;
    }
    }
    part_ = Part::header;
    want_ = 9;
    return true;
}

bool validate_mesh(const Mesh& m, std::string& error) {
    const size_t nv = m.vertices.size(), ni = m.indices.size();
    if (nv == 0 || ni == 0 || ni % 3 != 0) {
        error = std::to_string(nv) + " vertices and " + std::to_string(ni) + " indices, not whole triangles";
        return false;
    }
    auto finite = [](const float* f, int n) {
        for (int i = 0; i < n; ++i)
            if (!std::isfinite(f[i])) return false;
        return true;
    };
    auto unit = [](float x, float y, float z) { return std::abs(std::sqrt(x * x + y * y + z * z) - 1.0f) < 1e-3f; };
    for (size_t i = 0; i < nv; ++i) {
        const Vertex& v = m.vertices[i];
        if (!finite(&v.position.x, 3) || !finite(&v.uv.x, 2) || !finite(&v.normal.x, 3) || !finite(&v.tangent.x, 4) ||
            !unit(v.normal.x, v.normal.y, v.normal.z) || !unit(v.tangent.x, v.tangent.y, v.tangent.z) ||
            (v.tangent.w != 1.0f && v.tangent.w != -1.0f)) {
            error = "vertex " + std::to_string(i) + " is not a finite point with a unit normal and tangent";
            return false;
        }
    }
    for (size_t i = 0; i < ni; ++i)
        if (m.indices[i] >= nv) {
            error = "index " + std::to_string(i) + " is " + std::to_string(m.indices[i]) + ", past the " +
                    std::to_string(nv) + " vertices";
            return false;
        }
    return true;
}

std::optional<float> read_progress(std::string_view payload) {
    if (payload.size() != sizeof(float)) return std::nullopt;
    const float f = get<float>(payload.data());
    if (!std::isfinite(f) || f < 0.0f || f > 1.0f) return std::nullopt;
    return f;
}

std::optional<double> read_timing(std::string_view payload) {
    if (payload.size() != sizeof(double)) return std::nullopt;
    const double s = get<double>(payload.data());
    if (!std::isfinite(s) || s < 0.0) return std::nullopt;
    return s;
}

bool is_hello(std::string_view payload) {
    if (payload.size() != kHello.size() + sizeof(uint32_t) || payload.substr(0, kHello.size()) != kHello) return false;
    return get<uint32_t>(payload.data() + kHello.size()) == kVersion;
}

}  // namespace furlab::wire
