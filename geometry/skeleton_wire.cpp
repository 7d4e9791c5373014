// skeleton_wire.cpp: a mesh's skeleton and skin in the import worker's mesh record (one string
// of its tail, mesh_wire.cpp): counts, then each part's fields in order, numbers as
// they lie in memory. The parent reads it with every count checked against the bytes
// left before anything is allocated, then skeleton_problem (skeleton.hpp) on the whole, so a
// subverted worker cannot hand the renderer a joint index past its matrices.
#include "geometry/skeleton_wire.hpp"

#include <cstring>

namespace furlab::wire {
namespace {

constexpr size_t kMaxName = 4096;

template <typename T>
void put(std::string& out, const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
}
void put_name(std::string& out, const std::string& s) {
    put(out, static_cast<uint32_t>(std::min(s.size(), kMaxName)));
    out.append(s, 0, std::min(s.size(), kMaxName));
}
template <typename T>
void put_keys(std::string& out, const std::vector<Key<T>>& keys) {
    put(out, static_cast<uint64_t>(keys.size()));
    for (const Key<T>& k : keys) {
        put(out, k.time);
        put(out, k.value);
    }
}

struct In {
    std::string_view rest;
    bool ok = true;
    template <typename T>
    T get() {
        T v{};
        if (rest.size() < sizeof v) {
            ok = false;
            return v;
        }
        std::memcpy(&v, rest.data(), sizeof v);
        rest.remove_prefix(sizeof v);
        return v;
    }
    // A count of items of at least `each` bytes: no more than the bytes left allow.
    size_t count(size_t each) {
        const uint64_t n = get<uint64_t>();
        if (!ok || n > rest.size() / each) ok = false;
        return ok ? static_cast<size_t>(n) : 0;
    }
    std::string name() {
        const uint32_t n = get<uint32_t>();
        if (!ok || n > kMaxName || n > rest.size()) {
            ok = false;
            return {};
        }
        std::string s(rest.substr(0, n));
        rest.remove_prefix(n);
        return s;
    }
    template <typename T>
    void keys(std::vector<Key<T>>& out) {
        const size_t n = count(sizeof(double) + sizeof(T));
        out.reserve(n);
        for (size_t i = 0; i < n && ok; ++i) {
            const double t = get<double>();
            out.push_back({t, get<T>()});
        }
    }
};

}  // namespace

std::string skeleton_bytes(const Mesh& mesh) {
    const Skeleton& skeleton = mesh.skeleton;
    std::string out;
    if (skeleton.empty()) return out;
    put(out, skeleton.to_unit);
    put(out, static_cast<uint64_t>(skeleton.nodes.size()));
    for (const RigNode& n : skeleton.nodes) {
        put_name(out, n.name);
        put(out, n.parent);
        put(out, n.translation);
        put(out, n.scale);
        put(out, n.rotation);
    }
    put(out, static_cast<uint64_t>(skeleton.joints.size()));
    for (const RigJoint& j : skeleton.joints) {
        put_name(out, j.name);
        put(out, j.node);
        put(out, j.offset);
    }
    put(out, static_cast<uint64_t>(skeleton.clips.size()));
    for (const Clip& c : skeleton.clips) {
        put_name(out, c.name);
        put(out, c.duration);
        put(out, static_cast<uint64_t>(c.channels.size()));
        for (const Channel& ch : c.channels) {
            put(out, ch.node);
            put_keys(out, ch.translation);
            put_keys(out, ch.rotation);
            put_keys(out, ch.scale);
        }
    }
    put(out, static_cast<uint64_t>(mesh.skin.size()));
    out.append(reinterpret_cast<const char*>(mesh.skin.data()), mesh.skin.size() * sizeof(VertexSkin));
    return out;
}

bool read_skeleton(std::string_view bytes, Mesh& mesh, std::string& error) {
    mesh.skeleton = Skeleton{};
    mesh.skin.clear();
    if (bytes.empty()) return true;
    In in{bytes};
    Skeleton& skeleton = mesh.skeleton;
    skeleton.to_unit = in.get<glm::mat4>();
    const size_t nodes = in.count(4 + 4 + 40);
    skeleton.nodes.reserve(nodes);
    for (size_t i = 0; i < nodes && in.ok; ++i) {
        RigNode n;
        n.name = in.name();
        n.parent = in.get<int32_t>();
        n.translation = in.get<glm::vec3>();
        n.scale = in.get<glm::vec3>();
        n.rotation = in.get<glm::quat>();
        skeleton.nodes.push_back(std::move(n));
    }
    const size_t joints = in.count(4 + 4 + 64);
    if (joints > kMaxJoints) in.ok = false;
    skeleton.joints.reserve(joints);
    for (size_t i = 0; i < joints && in.ok; ++i) {
        RigJoint j;
        j.name = in.name();
        j.node = in.get<uint32_t>();
        j.offset = in.get<glm::mat4>();
        skeleton.joints.push_back(std::move(j));
    }
    const size_t clips = in.count(4 + 8 + 8);
    if (clips > kMaxClips) in.ok = false;
    for (size_t i = 0; i < clips && in.ok; ++i) {
        Clip c;
        c.name = in.name();
        c.duration = in.get<double>();
        const size_t channels = in.count(4 + 24);
        for (size_t k = 0; k < channels && in.ok; ++k) {
            Channel ch;
            ch.node = in.get<uint32_t>();
            in.keys(ch.translation);
            in.keys(ch.rotation);
            in.keys(ch.scale);
            c.channels.push_back(std::move(ch));
        }
        skeleton.clips.push_back(std::move(c));
    }
    const size_t skin = in.count(sizeof(VertexSkin));
    if (in.ok && skin * sizeof(VertexSkin) == in.rest.size()) {
        mesh.skin.resize(skin);
        std::memcpy(mesh.skin.data(), in.rest.data(), in.rest.size());
        in.rest = {};
    } else {
        in.ok = false;
    }
    if (!in.ok) {
        error = "a skeleton whose counts do not fit its bytes";
        return false;
    }
    if (std::string why = skeleton_problem(skeleton, mesh.skin, mesh.vertices.size()); !why.empty() || skeleton.empty()) {
        error = "a damaged skeleton (" + (why.empty() ? std::string("no joints") : why) + ")";
        return false;
    }
    return true;
}

}  // namespace furlab::wire
