#pragma once
// Scene files (TOML) to Scene structs, with complete validation. Every refusal is a SceneError
// naming file, line, column and key.
#include <string>
#include <string_view>

#include <verletbox/scene.h>

namespace vbx {

/// Largest particle count a scene may declare (memory is checked before anything is allocated).
inline constexpr std::int64_t kMaxParticles = 10'000'000;
/// Largest number of steps a run may take.
inline constexpr std::int64_t kMaxSteps = 10'000'000'000;

Scene load_scene_file(const std::string& path);
/// Steps to reach `seconds` at the scene's h, for a time given on the command line (`flag`
/// names it): refused with UsageError unless finite, within [0, 1e9] s (above 0 when
/// `positive`), and within kMaxSteps, the limits a scene file's duration has.
std::int64_t steps_for_time(const Scene& scene, double seconds, const std::string& flag, bool positive);
/// `name` stands for the file in messages.
Scene load_scene_string(std::string_view text, const std::string& name);

} // namespace vbx
