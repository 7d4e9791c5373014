// mesh_wire.hpp: what the import worker sends its parent over a pipe, in a small
// versioned binary form: a stream of records (hello, progress, warning, error, mesh),
// each a type byte, a 64-bit length and the payload. The parent trusts none of it:
// every length is checked against what arrived and a cap, and a mesh is accepted only
// when its counts fit its bytes exactly, every number is finite, normals and tangents
// are unit, and every index is in range, so a worker that was subverted or died
// mid-write cannot hand the renderer something it would read out of bounds.
// Not here: spawning the worker or its limits (mesh_worker).
#pragma once

#include "renderer/mesh.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace furlab::wire {

inline constexpr uint32_t kVersion = 1;
inline constexpr std::string_view kHello = "furlab-import-worker";

enum class Record : uint8_t { hello = 'H', progress = 'P', warning = 'W', error = 'E', mesh = 'M' };

// A message record's payload is at most this; a mesh's at most `max_mesh_bytes`.
inline constexpr size_t kMaxMessageBytes = 64u << 10;

// One record, framed.
std::string record(Record type, std::string_view payload);
std::string hello_record();  // kHello and kVersion
std::string progress_record(float fraction);
std::string mesh_record(const Mesh& mesh);

// Takes the records that have fully arrived off the front of `buffer`.
struct Parsed {
    Record type;
    std::string payload;
};
// False with `error` when the stream is malformed (an unknown type, a length over
// its cap); the records read so far are in `out`.
bool take_records(std::string& buffer, size_t max_mesh_bytes, std::vector<Parsed>& out, std::string& error);

// The mesh in a mesh record's payload, validated (see the file's opening); nullopt
// with `error` saying what was wrong ("index 7 is 9, past the 8 vertices").
std::optional<Mesh> read_mesh(std::string_view payload, std::string& error);
// The fraction in a progress record (nullopt unless 4 bytes of a finite 0..1).
std::optional<float> read_progress(std::string_view payload);
// Whether a hello record names this protocol and version.
bool is_hello(std::string_view payload);

}  // namespace furlab::wire
