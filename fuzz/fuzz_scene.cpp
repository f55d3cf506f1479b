// libFuzzer harness for the scene loader: any bytes through the text guard, toml++ (compiled
// from its headers here, so it is instrumented too), validation, `check`'s description and
// the stability advisories. A SceneError is the expected answer to a bad scene; anything
// else escaping, a sanitizer report, or a hang is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <verletbox/errors.h>
#include <verletbox/scene_load.h>

#include "advisories.h"
#include "scene_text.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > vbx::kMaxSceneBytes) return 0; // read_scene_text refuses these before parsing
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const vbx::Scene scene = vbx::load_scene_string(text, "fuzz.toml");
        (void)vbx::describe(scene);
        (void)vbx::advisories(scene);
    } catch (const vbx::SceneError&) {
    }
    return 0;
}
