// hostile_files.hpp: small files built as an attacker would build them, each a class of
// the red-team run of issue #23 (a Collada array whose count lies, a glTF whose nodes
// chain 20,000 deep or repeat as a DAG, a PLY or glb whose header declares gigabytes,
// a PNG header declaring 16384x16384). Generated here, so the tests need no corpus.
// Not the well-formed files (mesh_files.hpp).
#pragma once

#include "tests/mesh_files.hpp"

#include <cstdint>
#include <string>

namespace furlab::test {

// tetra_dae with its float_array's count attribute and values replaced.
inline std::string lying_collada(const std::string& count, const std::string& values) {
    std::string s = tetra_dae();
    const std::string from = R"(count="12">1 1 1 -1 -1 1 -1 1 -1 1 -1 -1<)";
    s.replace(s.find(from), from.size(), "count=\"" + count + "\">" + values + "<");
    return s;
}

// `depth` Collada <node>s nested, the tetrahedron in the innermost.
inline std::string nested_collada(int depth) {
    std::string s = tetra_dae();
    const std::string from = R"(<node id="n"><scale>3 3 3</scale><instance_geometry url="#t"/></node>)";
    std::string nodes;
    for (int i = 0; i < depth; ++i) nodes += "<node>";
    nodes += R"(<instance_geometry url="#t"/>)";
    for (int i = 0; i < depth; ++i) nodes += "</node>";
    s.replace(s.find(from), from.size(), nodes);
    return s;
}

// triangle_gltf with its one node replaced by `nodes` (the JSON array's items) and the
// scene's roots by `roots`.
inline std::string gltf_with_nodes(const std::string& nodes, const std::string& roots = "[0]") {
    std::string s = triangle_gltf();
    const std::string from = R"("nodes":[{"mesh":0,"translation":[5,0,0]}])";
    s.replace(s.find(from), from.size(), "\"nodes\":[" + nodes + "]");
    const std::string scene = R"("scenes":[{"nodes":[0]}])";
    s.replace(s.find(scene), scene.size(), "\"scenes\":[{\"nodes\":" + roots + "}]");
    return s;
}

// `n` nodes, each the child of the one before; the mesh on the last.
inline std::string chained_gltf(int n) {
    std::string nodes;
    for (int i = 0; i < n; ++i) {
        if (i) nodes += ",";
        nodes += i + 1 < n ? "{\"children\":[" + std::to_string(i + 1) + "]}" : "{\"mesh\":0}";
    }
    return gltf_with_nodes(nodes);
}

// `levels` nodes, each naming the next twice as its children: 2^levels instances of
// the triangle once the DAG is expanded into a tree.
inline std::string dag_gltf(int levels) {
    std::string nodes;
    for (int i = 0; i < levels; ++i) {
        const std::string next = std::to_string(i + 1);
        nodes += "{\"children\":[" + next + "," + next + "]},";
    }
    nodes += "{\"mesh\":0}";
    return gltf_with_nodes(nodes);
}

// An ASCII PLY declaring `vertices` vertices and holding one.
inline std::string ply_declaring(const std::string& vertices) {
    return "ply\nformat ascii 1.0\nelement vertex " + vertices +
           "\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
           "property list uchar int vertex_indices\nend_header\n0 0 0\n3 0 0 0\n";
}

// triangle_glb whose JSON chunk's length says `length`.
inline std::string glb_with_json_length(uint32_t length) {
    std::string s = triangle_glb();
    for (int i = 0; i < 4; ++i) s[12 + i] = static_cast<char>((length >> (8 * i)) & 0xff);
    return s;
}

// A PNG's signature, IHDR (8-bit RGBA at w x h) and IEND, without pixel data: what a
// header check sees of a small file that decodes to gigabytes. The CRCs are zero:
// stb_image does not check them.
inline std::string png_header(uint32_t w, uint32_t h) {
    auto be32 = [](uint32_t v) {
        return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
                           static_cast<char>(v)};
    };
    std::string s("\x89PNG\r\n\x1a\n", 8);
    s += be32(13) + "IHDR" + be32(w) + be32(h) + std::string("\x08\x06\x00\x00\x00", 5) + be32(0);
    s += be32(0) + "IEND" + be32(0);
    return s;
}

}  // namespace furlab::test
