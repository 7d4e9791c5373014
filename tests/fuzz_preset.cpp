// fuzz_preset.cpp: libFuzzer target for the preset loader: any bytes must give a
// result (ok, or errors), never a crash, a hang or undefined behaviour. Built and run
// by scripts/fuzz-presets (clang -fsanitize=fuzzer,address,undefined), seeded with the
// library and the JSONTestSuite; a crash it finds becomes a case in preset_test.cpp.
// Every input that loads must also survive a save and a second load unchanged.
#include "presets/preset.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string text(reinterpret_cast<const char*>(data), size);
    furlab::PresetLoad r = furlab::parse_preset(text);
    // A load either succeeds or says why.
    if (!r.ok && r.errors.empty()) __builtin_trap();
    if (r.ok) {
        // Load -> save -> load: what loads must save as text that loads back, to equal
        // parameters (exactly, not as formatted) and the same text.
        std::string saved = furlab::preset_to_json(r.preset);
        furlab::PresetLoad again = furlab::parse_preset(saved);
        if (!again.ok) __builtin_trap();
        if (!furlab::exactly_equal(again.preset.params, r.preset.params)) __builtin_trap();
        if (again.preset.name != r.preset.name || again.preset.description != r.preset.description) __builtin_trap();
        if (furlab::preset_to_json(again.preset) != saved) __builtin_trap();
    }
    return 0;
}
