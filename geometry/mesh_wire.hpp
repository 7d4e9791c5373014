// mesh_wire.hpp: what the import worker sends its parent over a pipe, in a small
// versioned binary form: a stream of records (hello, progress, warning, error, timing,
// mesh), each a type byte, a 64-bit length and the payload. A mesh's payload is its
// counts, then its vertices and indices as they lie in memory, then its strings, so
// both ends move them without a copy: the worker writes them from the Mesh's own
// vectors, and the parent reads them straight into the new Mesh's (a 1M-triangle
// mesh is 108 MB; two extra copies of it cost more than the spawn).
// The parent trusts none of it: every length is checked against a cap before
// anything is allocated, and a mesh is accepted only when its counts fit its bytes
// exactly, every number is finite, normals and tangents are unit, and every index is
// in range, so a worker that was subverted or died mid-write cannot hand the renderer
// something it would read out of bounds. Not here: spawning the worker (mesh_worker).
#pragma once

#include "geometry/mesh.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace furlab::wire {

inline constexpr uint32_t kVersion = 3;  // 2: the mesh's stated up axis; 3: its skeleton
inline constexpr std::string_view kHello = "furlab-import-worker";

enum class Record : uint8_t { hello = 'H', progress = 'P', warning = 'W', error = 'E', timing = 'T', mesh = 'M' };

// A message record's payload is at most this; a mesh's at most the reader's cap.
inline constexpr size_t kMaxMessageBytes = 64u << 10;

// One message record, framed.
std::string record(Record type, std::string_view payload);
std::string hello_record();  // kHello and kVersion
std::string progress_record(float fraction);
std::string timing_record(double seconds);

// A mesh record in the parts the worker writes one after the other: `head` (the
// framing and the counts), the vertices' and indices' bytes where they lie in
// `mesh`, and `tail` (the strings). Valid while `mesh` is.
struct MeshParts {
    std::string head;
    std::string_view vertices, indices;
    std::string tail;
};
MeshParts mesh_record(const Mesh& mesh);

// The parent's side: fed from the pipe, record by record. space() says where the
// next read() goes and how much it may take (the mesh's vectors themselves while a
// mesh arrives); advance() takes that many bytes as read.
class Reader {
public:
    explicit Reader(size_t max_mesh_bytes) : max_mesh_(max_mesh_bytes) {}
    struct Space {
        char* at;
        size_t size;
    };
    Space space();
    // False with error() when the stream is malformed (an unknown record, a length
    // over its cap, a mesh that fails validation); nothing more is read then.
    bool advance(size_t n);
    const std::string& error() const { return error_; }

    // What has arrived, in order: the message records (not the mesh), taken by the caller.
    struct Message {
        Record type;
        std::string payload;
    };
    std::vector<Message> messages;
    // The mesh, once it has arrived whole and passed validation.
    std::optional<Mesh> mesh;
    // Whether a record is part-way in (the stream ended early if so).
    bool mid_record() const { return part_ != Part::header || got_ != 0; }

private:
    enum class Part { header, message, mesh_head, vertices, indices, tail } part_ = Part::header;
    bool fail(std::string why);
    bool finish_part();
    size_t max_mesh_;
    char header_[9 + 28] = {};  // the record's framing, then a mesh's counts
    size_t got_ = 0, want_ = 9;
    Record type_ = Record::hello;
    uint64_t length_ = 0;
    std::string message_, tail_;
    Mesh building_;
    std::string error_;
};

// Whether `mesh` (as received) is fit to draw; else why not ("index 7 is 9, past the
// 8 vertices").
bool validate_mesh(const Mesh& mesh, std::string& error);
// The fraction in a progress record (nullopt unless 4 bytes of a finite 0..1).
std::optional<float> read_progress(std::string_view payload);
// The seconds in a timing record (nullopt unless 8 bytes of a finite, non-negative number).
std::optional<double> read_timing(std::string_view payload);
// Whether a hello record names this protocol and version.
bool is_hello(std::string_view payload);

}  // namespace furlab::wire
