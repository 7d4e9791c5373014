// gltf_files.hpp: a textured torus as glTF 2.0 that the tests write for themselves:
// positions, texture coordinates and a material whose baseColorTexture is either an
// image file beside the model (by URI) or image bytes inside the model's buffer (a
// bufferView, which assimp hands over as the embedded texture "*0"); as .gltf (the
// buffer a data: URI) or as .glb (the buffer the BIN chunk). Not the untextured
// triangle of mesh_files.hpp, which the import tests use.
#pragma once

#include "tests/mesh_files.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

namespace furlab::test {

// Where the torus's colour texture is: `image_uri` names a file (relative to the
// model's folder), or else `image_bytes` (PNG, JPEG) go into the buffer.
struct GltfTexture {
    std::string image_uri;
    std::string image_bytes;
};

enum class GltfContainer { gltf, glb };

// A torus (radii 1 and 0.4, `seg` x `ring` quads, counter-clockwise seen from outside)
// with UVs (s round the big circle, t round the tube) and the texture `tex`.
inline std::string textured_torus_gltf(const GltfTexture& tex, GltfContainer container, int seg = 48,
                                       int ring = 24) {
    const float R = 1.0f, r = 0.4f, pi = std::numbers::pi_v<float>;
    std::string pos, uv, idx;
    auto put = [](std::string& s, auto v) { s.append(reinterpret_cast<const char*>(&v), sizeof v); };
    // (seg + 1) x (ring + 1) vertices: the seams doubled, so the UVs do not jump.
    for (int i = 0; i <= seg; ++i)
        for (int j = 0; j <= ring; ++j) {
            const float u = 2 * pi * i / seg, v = 2 * pi * j / ring;
            put(pos, (R + r * std::cos(v)) * std::cos(u));
            put(pos, r * std::sin(v));
            put(pos, (R + r * std::cos(v)) * std::sin(u));
            put(uv, float(i) / seg);
            put(uv, float(j) / ring);
        }
    auto vi = [&](int i, int j) { return static_cast<uint32_t>(i * (ring + 1) + j); };
    for (int i = 0; i < seg; ++i)
        for (int j = 0; j < ring; ++j) {
            const uint32_t a = vi(i, j), b = vi(i, j + 1), c = vi(i + 1, j + 1), d = vi(i + 1, j);
            for (uint32_t k : {a, b, c, a, c, d}) put(idx, k);
        }
    std::string bin = pos + uv + idx;
    const size_t image_offset = bin.size();
    bin += tex.image_bytes;
    while (bin.size() % 4) bin.push_back('\0');
    const int vertices = (seg + 1) * (ring + 1);
    auto view = [](size_t offset, size_t length) {
        return R"({"buffer":0,"byteOffset":)" + std::to_string(offset) + R"(,"byteLength":)" +
               std::to_string(length) + "}";
    };
    std::string views = view(0, pos.size()) + "," + view(pos.size(), uv.size()) + "," +
                        view(pos.size() + uv.size(), idx.size());
    std::string image;
    if (tex.image_uri.empty()) {
        views += "," + view(image_offset, tex.image_bytes.size());
        image = R"({"bufferView":3,"mimeType":"image/png"})";
    } else {
        image = R"({"uri":")" + tex.image_uri + R"("})";
    }
    const std::string buffer_uri =
        container == GltfContainer::gltf ? R"(,"uri":"data:application/octet-stream;base64,)" + base64(bin) + "\"" : "";
    std::string json = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0,"TEXCOORD_0":1},"indices":2,"material":0}]}],
"materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],
"textures":[{"source":0}],"images":[)" + image + R"(],
"buffers":[{"byteLength":)" + std::to_string(bin.size()) + buffer_uri + R"(}],
"bufferViews":[)" + views + R"(],
"accessors":[{"bufferView":0,"componentType":5126,"count":)" + std::to_string(vertices) +
                       R"(,"type":"VEC3","min":[-1.4,-0.4,-1.4],"max":[1.4,0.4,1.4]},
{"bufferView":1,"componentType":5126,"count":)" + std::to_string(vertices) + R"(,"type":"VEC2"},
{"bufferView":2,"componentType":5125,"count":)" + std::to_string(6 * seg * ring) + R"(,"type":"SCALAR"}]})";
    if (container == GltfContainer::gltf) return json;
    while (json.size() % 4) json += ' ';
    auto u32 = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    const uint32_t total = 12 + 8 + static_cast<uint32_t>(json.size()) + 8 + static_cast<uint32_t>(bin.size());
    return "glTF" + u32(2) + u32(total) + u32(static_cast<uint32_t>(json.size())) + "JSON" + json +
           u32(static_cast<uint32_t>(bin.size())) + std::string("BIN\0", 4) + bin;
}

}  // namespace furlab::test
