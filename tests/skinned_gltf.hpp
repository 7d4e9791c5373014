// skinned_gltf.hpp: a skinned, animated glTF 2.0 file the tests write for themselves:
// a cylinder standing on +y (radius 0.3, height 2) with a chain of joints, by default
// two: "root" at its foot and "tip" at its middle, the upper half weighted to the tip
// (blended over the middle fifth), and one clip, "bend", that turns the tip 90 degrees
// about +z (towards -x) at 1 s and back at 2 s. With more joints (one every 2/N up the
// cylinder, each weighted so over its own length) each turns by 90/(N-1) degrees, so
// the whole chain curls by 90. The flaws break it in the ways a hostile or broken
// exporter does, one each, for the import's messages. Not the still meshes of
// gltf_files.hpp.
#pragma once

#include "tests/mesh_files.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

namespace furlab::test {

struct SkinFlaws {
    bool zero_weights = false;      // a vertex's weights sum to 0
    bool joint_out_of_range = false;  // a vertex names joint 7 of 2
    bool nan_matrix = false;        // the tip's inverse bind matrix is NaN
    int extra_joints = 0;           // more joints (10,000 for the cap), unweighted
    bool zero_length = false;       // the clip's one key at 0 s
    bool keys_out_of_order = false;  // its times 0, 2, 1
};

inline std::string bending_cylinder_gltf(const SkinFlaws& flaw = {}, int seg = 24, int rings = 20, int chain = 2) {
    const float pi = std::numbers::pi_v<float>;
    std::string pos, nrm, uv, joints, weights, idx, ibm, times, rots;
    auto put = [](std::string& s, auto v) { s.append(reinterpret_cast<const char*>(&v), sizeof v); };
    for (int i = 0; i <= seg; ++i)
        for (int j = 0; j <= rings; ++j) {
            const float a = 2 * pi * i / seg, y = 2.0f * j / rings;
            for (float v : {0.3f * std::cos(a), y, -0.3f * std::sin(a)}) put(pos, v);
            for (float v : {std::cos(a), 0.0f, -std::sin(a)}) put(nrm, v);
            put(uv, float(i) / seg);
            put(uv, float(j) / rings);
            // Between the joint below (k) and the next (k + 1), blended over a fifth.
            const float u = y * chain / 2.0f;
            const int k = std::min(static_cast<int>(u), chain - 1), next = std::min(k + 1, chain - 1);
            const float x = std::clamp((u - k - 0.8f) / 0.4f, 0.0f, 1.0f), tip = next == k ? 0.0f : x * x * (3 - 2 * x);
            const bool first = i == 0 && j == 0, last = i == 0 && j == rings;  // the foot, the top
            const uint16_t held = flaw.joint_out_of_range && last ? 7 : static_cast<uint16_t>(k);
            for (uint16_t v : {held, static_cast<uint16_t>(next), uint16_t{0}, uint16_t{0}}) put(joints, v);
            const float w0 = flaw.zero_weights && first ? 0.0f : 1.0f - tip, w1 = flaw.zero_weights && first ? 0.0f : tip;
            for (float v : {w0, w1, 0.0f, 0.0f}) put(weights, v);
        }
    auto vi = [&](int i, int j) { return static_cast<uint32_t>(i * (rings + 1) + j); };
    for (int i = 0; i < seg; ++i)
        for (int j = 0; j < rings; ++j) {
            const uint32_t a = vi(i, j), b = vi(i + 1, j), c = vi(i + 1, j + 1), d = vi(i, j + 1);
            for (uint32_t k : {a, b, c, a, c, d}) put(idx, k);
        }
    const int joint_count = chain + flaw.extra_joints;
    for (int k = 0; k < joint_count; ++k) {
        const float ty = k < chain ? -2.0f * k / chain : 0.0f, bad = flaw.nan_matrix && k == 1 ? NAN : 1.0f;
        for (float v : {bad, 0.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, ty, 0.f, 1.f}) put(ibm, v);
    }
    const float half = pi / 4 / static_cast<float>(chain - 1);  // half of each joint's turn
    const float s45 = std::sin(half), c45 = std::cos(half);
    int keys = 3;
    if (flaw.zero_length) {
        keys = 1;
        put(times, 0.0f);
        for (float v : {0.f, 0.f, 0.f, 1.f}) put(rots, v);
    } else {
        for (float t : {0.0f, flaw.keys_out_of_order ? 2.0f : 1.0f, flaw.keys_out_of_order ? 1.0f : 2.0f}) put(times, t);
        for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, s45, c45, 0.f, 0.f, 0.f, 1.f}) put(rots, v);
    }
    const int vertices = (seg + 1) * (rings + 1);
    std::string bin;
    std::string views;
    size_t at = 0;
    for (const std::string* part : {&pos, &nrm, &uv, &joints, &weights, &idx, &ibm, &times, &rots}) {
        views += std::string(views.empty() ? "" : ",") + R"({"buffer":0,"byteOffset":)" + std::to_string(at) +
                 R"(,"byteLength":)" + std::to_string(part->size()) + "}";
        bin += *part;
        at += part->size();
    }
    auto acc = [](int view, int type, int count, const char* shape, const std::string& extra = "") {
        return R"({"bufferView":)" + std::to_string(view) + R"(,"componentType":)" + std::to_string(type) +
               R"(,"count":)" + std::to_string(count) + R"(,"type":")" + shape + "\"" + extra + "}";
    };
    const std::string n = std::to_string(vertices);
    std::string accessors = acc(0, 5126, vertices, "VEC3", R"(,"min":[-0.3,0,-0.3],"max":[0.3,2,0.3])") + "," +
                            acc(1, 5126, vertices, "VEC3") + "," + acc(2, 5126, vertices, "VEC2") + "," +
                            acc(3, 5123, vertices, "VEC4") + "," + acc(4, 5126, vertices, "VEC4") + "," +
                            acc(5, 5125, 6 * seg * rings, "SCALAR") + "," + acc(6, 5126, joint_count, "MAT4") + "," +
                            acc(7, 5126, keys, "SCALAR",
                                R"(,"min":[0],"max":[)" + std::string(flaw.zero_length ? "0" : "2") + "]") +
                            "," + acc(8, 5126, keys, "VEC4");
    // Nodes: 0 the mesh, 1 root, then the chain (2 the tip of two, each a child of the
    // one before, 2/N up), then the extra joints (children of root).
    auto name = [&](int k) {
        return k == 0 ? std::string("root") : chain == 2 ? std::string("tip") : "joint" + std::to_string(k);
    };
    std::string nodes = R"({"mesh":0,"skin":0,"name":"cylinder"})";
    std::string skin_joints, channels;
    for (int k = 0; k < chain; ++k) {
        std::string children;
        if (k + 1 < chain) children = std::to_string(2 + k);
        if (k == 0)
            for (int e = 0; e < flaw.extra_joints; ++e) children += (children.empty() ? "" : ",") + std::to_string(1 + chain + e);
        nodes += R"(,{"name":")" + name(k) + "\"" + (k ? R"(,"translation":[0,)" + std::to_string(2.0 / chain) + ",0]" : "") +
                 (children.empty() ? "" : R"(,"children":[)" + children + "]") + "}";
        skin_joints += (k ? "," : "") + std::to_string(1 + k);
        if (k > 0) channels += std::string(channels.empty() ? "" : ",") + R"({"sampler":0,"target":{"node":)" +
                               std::to_string(1 + k) + R"(,"path":"rotation"}})";
    }
    for (int k = 0; k < flaw.extra_joints; ++k) {
        nodes += R"(,{"name":"extra)" + std::to_string(k) + "\"}";
        skin_joints += "," + std::to_string(1 + chain + k);
    }
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,1]}],"nodes":[)" + nodes + R"(],
"meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2,"JOINTS_0":3,"WEIGHTS_0":4},"indices":5}]}],
"skins":[{"inverseBindMatrices":6,"skeleton":1,"joints":[)" + skin_joints + R"(]}],
"animations":[{"name":"bend","samplers":[{"input":7,"output":8,"interpolation":"LINEAR"}],
  "channels":[)" + channels + R"(]}],
"buffers":[{"byteLength":)" + std::to_string(bin.size()) + R"(,"uri":"data:application/octet-stream;base64,)" +
           base64(bin) + R"("}],
"bufferViews":[)" + views + R"(],
"accessors":[)" + accessors + "]}";
}

}  // namespace furlab::test
