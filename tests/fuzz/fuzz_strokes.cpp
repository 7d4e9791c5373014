// fuzz_strokes.cpp: libFuzzer target for strokes files (groom/strokes.hpp): any bytes
// must give strokes or an error naming a JSON path, never a crash, a hang or undefined
// behaviour; strokes that parse must write back as a file that parses to the same
// text, and a few of them must paint a small sphere's maps without fault. Built and
// run by scripts/fuzz-strokes (clang -fsanitize=fuzzer,address,undefined), seeded
// with scripts/fuzz-strokes' own examples; a crash it finds becomes a case in
// tests/unit/groom_document_test.cpp.
#include "groom/strokes.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace furlab;
    static const Mesh sphere = make_sphere(16, 8);
    static const TexelSurface surface(sphere, 32);
    const std::string text(reinterpret_cast<const char*>(data), size);
    std::vector<Stroke> strokes;
    std::string error;
    if (!parse_strokes(text, "f.json", strokes, error)) {
        if (error.rfind("f.json: ", 0) != 0) __builtin_trap();  // the file named first
        return 0;
    }
    const std::string saved = strokes_to_json(strokes);
    std::vector<Stroke> again;
    if (!parse_strokes(saved, "f.json", again, error) || again.size() != strokes.size()) __builtin_trap();
    if (strokes_to_json(again) != saved) __builtin_trap();
    size_t points = 0;
    for (const Stroke& s : strokes) points += s.points.size();
    if (points > 64) return 0;  // painting is not what is fuzzed past a few dabs
    GroomMaps maps;
    maps.size = 32;
    for (const Stroke& s : strokes) apply_stroke(maps, surface, s);
    return 0;
}
