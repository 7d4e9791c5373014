// mesh_files.hpp: mesh files the tests write for themselves (the repository ships no
// third-party models): a torus in OBJ with or without UVs, a cube of quads, a
// positions-only binary PLY, an ASCII STL, a glTF with its buffer embedded (or
// pointing at a missing file). Generated, so every format is covered without a
// downloaded asset.
#pragma once

#include <glm/vec3.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace furlab::test {

inline void write_bytes(const std::filesystem::path& file, const std::string& bytes) {
    std::ofstream(file, std::ios::binary) << bytes;
}

// A torus (radii R, r) as OBJ, quads of `seg` x `ring`; with UVs when `uvs`.
inline std::string torus_obj(int seg, int ring, bool uvs, float R = 1.0f, float r = 0.4f) {
    std::ostringstream o;
    const float pi = std::numbers::pi_v<float>;
    for (int i = 0; i < seg; ++i)
        for (int j = 0; j < ring; ++j) {
            float u = 2 * pi * i / seg, v = 2 * pi * j / ring;
            o << "v " << (R + r * std::cos(v)) * std::cos(u) << " " << r * std::sin(v) << " "
              << (R + r * std::cos(v)) * std::sin(u) << "\n";
        }
    if (uvs)
        for (int i = 0; i <= seg; ++i)
            for (int j = 0; j <= ring; ++j) o << "vt " << float(i) / seg << " " << float(j) / ring << "\n";
    auto vi = [&](int i, int j) { return (i % seg) * ring + (j % ring) + 1; };
    auto ti = [&](int i, int j) { return i * (ring + 1) + j + 1; };
    for (int i = 0; i < seg; ++i)
        for (int j = 0; j < ring; ++j) {
            // Counter-clockwise seen from outside.
            int a[4][2] = {{i, j}, {i, j + 1}, {i + 1, j + 1}, {i + 1, j}};
            o << "f";
            for (auto& c : a) {
                o << " " << vi(c[0], c[1]);
                if (uvs) o << "/" << ti(c[0], c[1]);
            }
            o << "\n";
        }
    return o.str();
}

// A lumpy creature-like blob with two ear-like bumps, no UVs: a latitude-longitude
// grid (`seg` round, `ring` from pole to pole) whose radius varies with direction,
// the poles one vertex each. 2 * seg * (ring - 1) triangles.
inline std::string blob_obj(int seg, int ring) {
    std::ostringstream o;
    const float pi = std::numbers::pi_v<float>;
    auto radius = [](glm::vec3 d) {
        auto bump = [&](glm::vec3 c, float w) {
            glm::vec3 e = d - c;
            return std::exp(-(e.x * e.x + e.y * e.y + e.z * e.z) / w);
        };
        return 1.0f + 0.55f * bump({0.45f, 0.85f, 0.28f}, 0.02f) + 0.55f * bump({-0.45f, 0.85f, 0.28f}, 0.02f) +
               0.25f * bump({0.0f, 0.3f, 0.95f}, 0.05f) + 0.08f * std::sin(3 * d.x) * std::sin(2 * d.y + 1);
    };
    auto put = [&](float theta, float phi) {
        glm::vec3 d(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
        glm::vec3 p = d * radius(d) * glm::vec3(1.0f, 0.9f, 1.1f);
        o << "v " << p.x << " " << p.y << " " << p.z << "\n";
    };
    put(0, 0);  // vertex 1: north pole
    for (int i = 1; i < ring; ++i)
        for (int j = 0; j < seg; ++j) put(pi * i / ring, 2 * pi * j / seg);
    put(pi, 0);  // the south pole, last
    auto v = [&](int i, int j) { return 2 + (i - 1) * seg + (j % seg); };
    const int south = 2 + (ring - 1) * seg;
    for (int j = 0; j < seg; ++j) o << "f 1 " << v(1, j + 1) << " " << v(1, j) << "\n";
    for (int i = 1; i < ring - 1; ++i)
        for (int j = 0; j < seg; ++j)
            o << "f " << v(i, j) << " " << v(i, j + 1) << " " << v(i + 1, j + 1) << " " << v(i + 1, j) << "\n";
    for (int j = 0; j < seg; ++j) o << "f " << south << " " << v(ring - 1, j) << " " << v(ring - 1, j + 1) << "\n";
    return o.str();
}

// A unit cube of six quads (and one face as a pentagon-free n-gon test elsewhere).
inline std::string cube_obj() {
    return "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
           "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
}

// A regular hexagon as one n-gon face.
inline std::string hexagon_obj() {
    std::ostringstream o;
    for (int i = 0; i < 6; ++i) o << "v " << std::cos(i * std::numbers::pi / 3) << " " << std::sin(i * std::numbers::pi / 3) << " 0\n";
    o << "f 1 2 3 4 5 6\n";
    return o.str();
}

// A tetrahedron as binary little-endian PLY, positions only; `vertex_bytes_cut`
// bytes are left off the end (a truncated file), `nan` puts a NaN in one coordinate.
inline std::string tetra_ply(size_t cut = 0, bool nan = false) {
    std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n";
    float v[12] = {1, 1, 1, -1, -1, 1, -1, 1, -1, 1, -1, -1};
    if (nan) v[4] = std::nanf("");
    s.append(reinterpret_cast<const char*>(v), sizeof v);
    const int32_t f[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
    for (auto& t : f) {
        s.push_back(3);
        s.append(reinterpret_cast<const char*>(t), sizeof t);
    }
    s.resize(s.size() - cut);
    return s;
}

inline std::string tetra_stl() {
    const char* t[4][3] = {{"1 1 1", "-1 -1 1", "-1 1 -1"}, {"1 1 1", "1 -1 -1", "-1 -1 1"},
                           {"1 1 1", "-1 1 -1", "1 -1 -1"}, {"-1 -1 1", "1 -1 -1", "-1 1 -1"}};
    std::string s = "solid t\n";
    for (auto& f : t) {
        s += " facet normal 0 0 0\n  outer loop\n";
        for (auto& v : f) s += "   vertex " + std::string(v) + "\n";
        s += "  endloop\n endfacet\n";
    }
    return s + "endsolid t\n";
}

// `bin` in base64, as a glTF data URI embeds a buffer.
inline std::string base64(const std::string& bin) {
    static const char* b64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string enc;
    for (size_t i = 0; i < bin.size(); i += 3) {
        uint32_t n = uint8_t(bin[i]) << 16 | (i + 1 < bin.size() ? uint8_t(bin[i + 1]) << 8 : 0) |
                     (i + 2 < bin.size() ? uint8_t(bin[i + 2]) : 0);
        enc += b64[n >> 18 & 63];
        enc += b64[n >> 12 & 63];
        enc += i + 1 < bin.size() ? b64[n >> 6 & 63] : '=';
        enc += i + 2 < bin.size() ? b64[n & 63] : '=';
    }
    return enc;
}

// One triangle as glTF 2.0; the buffer embedded as a data URI, or `uri` naming a file.
inline std::string triangle_gltf(const std::string& uri = "") {
    // 3 float positions (36 bytes) + 3 uint16 indices (6 bytes, padded to 8) = 44.
    float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    uint16_t idx[4] = {0, 1, 2, 0};
    std::string bin(reinterpret_cast<const char*>(pos), sizeof pos);
    bin.append(reinterpret_cast<const char*>(idx), sizeof idx);
    const std::string u = uri.empty() ? "data:application/octet-stream;base64," + base64(bin) : uri;
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0,"translation":[5,0,0]}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
"buffers":[{"byteLength":44,"uri":")" + u + R"("}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
{"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})";
}

// The same triangle as binary glTF (.glb): the JSON chunk and the buffer as the BIN
// chunk, both padded to 4 bytes.
inline std::string triangle_glb() {
    std::string json = triangle_gltf("X");
    json.replace(json.find(R"(,"uri":"X")"), 10, "");
    while (json.size() % 4) json += ' ';
    float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    uint16_t idx[4] = {0, 1, 2, 0};
    std::string bin(reinterpret_cast<const char*>(pos), sizeof pos);
    bin.append(reinterpret_cast<const char*>(idx), sizeof idx);
    auto u32 = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    const uint32_t total = 12 + 8 + static_cast<uint32_t>(json.size()) + 8 + static_cast<uint32_t>(bin.size());
    return "glTF" + u32(2) + u32(total) + u32(static_cast<uint32_t>(json.size())) + "JSON" + json +
           u32(static_cast<uint32_t>(bin.size())) + std::string("BIN\0", 4) + bin;
}

// A tetrahedron as Collada 1.4, under a node that scales it.
inline std::string tetra_dae() {
    return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
<library_geometries><geometry id="t"><mesh>
<source id="p"><float_array id="pa" count="12">1 1 1 -1 -1 1 -1 1 -1 1 -1 -1</float_array>
<technique_common><accessor source="#pa" count="4" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
<vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
<triangles count="4"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2 0 3 1 0 2 3 1 3 2</p></triangles>
</mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node id="n"><scale>3 3 3</scale><instance_geometry url="#t"/></node></visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";
}

}  // namespace furlab::test
