// fbx_binary.hpp: a binary FBX 7400 file, as Blender's and Maya's exporters write it
// (node records with 32-bit offsets, typed properties, raw arrays), for the tests:
// tori placed by their models' "Lcl Translation", with UVs by polygon vertex. The
// tests need it because assimp 5.2's own binary FBX exporter writes files its
// importer rejects (assimp issue #4686: the padding records come out empty). Only
// the records assimp's importer reads are written; not a general FBX writer.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

namespace furlab::test {

class FbxWriter {
public:
    // One property of a node record.
    struct Prop {
        char type;
        std::string bytes;
    };
    static Prop i32(int32_t v) { return {'I', raw(v)}; }
    static Prop i64(int64_t v) { return {'L', raw(v)}; }
    static Prop f64(double v) { return {'D', raw(v)}; }
    static Prop str(const std::string& s) { return {'S', raw(static_cast<uint32_t>(s.size())) + s}; }
    template <class T>
    static Prop array(char type, const std::vector<T>& v) {
        std::string data(v.size() * sizeof(T), '\0');
        if (!v.empty()) std::memcpy(data.data(), v.data(), data.size());
        // Element count, encoding 0 (not deflated), byte length, the elements.
        return {type, raw(static_cast<uint32_t>(v.size())) + raw(uint32_t{0}) + raw(static_cast<uint32_t>(data.size())) + data};
    }

    // A node: its name, properties and children (written in the order given).
    struct Node {
        std::string name;
        std::vector<Prop> props;
        std::vector<Node> children;
    };

    static std::string file(const std::vector<Node>& top) {
        std::string out = std::string("Kaydara FBX Binary  ") + '\0' + "\x1a" + '\0';
        out += raw(uint32_t{7400});
        for (const Node& n : top) write(n, out);
        out += std::string(13, '\0');  // the top level's end
        return out;
    }

private:
    template <class T>
    static std::string raw(T v) {
        std::string s(sizeof v, '\0');
        std::memcpy(s.data(), &v, sizeof v);
        return s;
    }
    static void write(const Node& n, std::string& out) {
        const size_t start = out.size();
        std::string props;
        for (const Prop& p : n.props) props += p.type + p.bytes;
        out += raw(uint32_t{0});  // end offset, patched below
        out += raw(static_cast<uint32_t>(n.props.size())) + raw(static_cast<uint32_t>(props.size()));
        out += static_cast<char>(n.name.size()) + n.name + props;
        if (!n.children.empty()) {
            for (const Node& c : n.children) write(c, out);
            out += std::string(13, '\0');  // the null record that closes a nested list
        }
        const uint32_t end = static_cast<uint32_t>(out.size());
        std::memcpy(out.data() + start, &end, sizeof end);
    }
};

// Tori (radii 1 and 0.4, `seg` x `ring` quads, UVs in [0, 1]) as a binary FBX 7400,
// one model per entry of `offsets_x`, each moved that far along x by its transform.
// `up_axis` >= 0: GlobalSettings say so (1 is Y, 2 is Z), as Blender's and Max's do.
inline std::string torus_fbx(int seg, int ring, const std::vector<double>& offsets_x, int up_axis = -1) {
    using W = FbxWriter;
    const double pi = std::numbers::pi;
    std::vector<double> verts, uv;
    std::vector<int32_t> poly, uv_index;
    for (int i = 0; i < seg; ++i)
        for (int j = 0; j < ring; ++j) {
            double u = 2 * pi * i / seg, v = 2 * pi * j / ring;
            verts.insert(verts.end(), {(1 + 0.4 * std::cos(v)) * std::cos(u), 0.4 * std::sin(v), (1 + 0.4 * std::cos(v)) * std::sin(u)});
        }
    for (int i = 0; i <= seg; ++i)
        for (int j = 0; j <= ring; ++j) uv.insert(uv.end(), {double(i) / seg, double(j) / ring});
    for (int i = 0; i < seg; ++i)
        for (int j = 0; j < ring; ++j) {
            int a[4][2] = {{i, j}, {i, j + 1}, {i + 1, j + 1}, {i + 1, j}};
            for (int k = 0; k < 4; ++k) {
                int32_t index = (a[k][0] % seg) * ring + (a[k][1] % ring);
                poly.push_back(k == 3 ? -index - 1 : index);  // FBX ends a polygon with ~index
                uv_index.push_back(a[k][0] * (ring + 1) + a[k][1]);
            }
        }
    W::Node header{"FBXHeaderExtension", {}, {{"FBXHeaderVersion", {W::i32(1003)}, {}}, {"FBXVersion", {W::i32(7400)}, {}}}};
    W::Node objects{"Objects", {}, {}}, connections{"Connections", {}, {}};
    for (size_t m = 0; m < offsets_x.size(); ++m) {
        const int64_t geometry_id = 1000 + static_cast<int64_t>(m), model_id = 2000 + static_cast<int64_t>(m);
        W::Node uv_layer{"LayerElementUV", {W::i32(0)}, {
            {"Version", {W::i32(101)}, {}},
            {"Name", {W::str("UVMap")}, {}},
            {"MappingInformationType", {W::str("ByPolygonVertex")}, {}},
            {"ReferenceInformationType", {W::str("IndexToDirect")}, {}},
            {"UV", {W::array('d', uv)}, {}},
            {"UVIndex", {W::array('i', uv_index)}, {}},
        }};
        W::Node layer{"Layer", {W::i32(0)}, {
            {"Version", {W::i32(100)}, {}},
            {"LayerElement", {}, {{"Type", {W::str("LayerElementUV")}, {}}, {"TypedIndex", {W::i32(0)}, {}}}},
        }};
        objects.children.push_back({"Geometry", {W::i64(geometry_id), W::str(std::string("torus\0\x01Geometry", 15)), W::str("Mesh")}, {
            {"Vertices", {W::array('d', verts)}, {}},
            {"PolygonVertexIndex", {W::array('i', poly)}, {}},
            {"GeometryVersion", {W::i32(124)}, {}},
            uv_layer,
            layer,
        }});
        W::Node translation{"P", {W::str("Lcl Translation"), W::str("Lcl Translation"), W::str(""), W::str("A"),
                                  W::f64(offsets_x[m]), W::f64(0), W::f64(0)}, {}};
        objects.children.push_back({"Model", {W::i64(model_id), W::str(std::string("torus\0\x01Model", 12)), W::str("Mesh")}, {
            {"Version", {W::i32(232)}, {}},
            {"Properties70", {}, {translation}},
        }});
        connections.children.push_back({"C", {W::str("OO"), W::i64(geometry_id), W::i64(model_id)}, {}});
        connections.children.push_back({"C", {W::str("OO"), W::i64(model_id), W::i64(0)}, {}});
    }
    if (up_axis < 0) return W::file({header, objects, connections});
    W::Node settings{"GlobalSettings", {}, {
        {"Version", {W::i32(1000)}, {}},
        {"Properties70", {}, {{"P", {W::str("UpAxis"), W::str("int"), W::str("Integer"), W::str(""), W::i32(up_axis)}, {}}}},
    }};
    return W::file({header, settings, objects, connections});
}

}  // namespace furlab::test
