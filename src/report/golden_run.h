#pragma once
// `verletbox golden check|update MANIFEST` (README "Golden tests in your project"): each
// image of a manifest rendered and diffed against its reference; references written by
// update alone.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include <verletbox/golden.h>
#include <verletbox/image_diff.h>
#include <verletbox/render.h>

namespace vbx {

struct GoldenOptions {
    std::string out;      // overrides the manifest's folder for actual and diff images
    unsigned threads = 1; // simulation threads (results do not depend on it)
    GlBackend gl = default_gl_backend();
    std::ostream* progress = nullptr; // one line per image
};

struct GoldenOutcome {
    std::string name;
    bool passed = false;
    bool missing = false; // no reference yet
    DiffResult diff;
    std::int64_t allowed = 0;       // max_mismatched
    std::string actual, diff_image; // written on a failure
    double seconds = 0.0;
};

/// Every image, in manifest order. Scenes are read before anything is drawn (SceneError).
std::vector<GoldenOutcome> golden_check(const GoldenManifest& m, const GoldenOptions& o);
/// The summary table, one row per image, and a closing count.
std::string golden_table(const std::vector<GoldenOutcome>& outcomes);
/// JUnit XML, one testcase per image, for CI systems.
std::string golden_junit(const GoldenManifest& m, const std::vector<GoldenOutcome>& outcomes);

/// Render the named images (all when `names` is empty) and write each reference that is new or
/// changed; a line per image says which. UsageError for a name not in the manifest.
std::vector<std::string> golden_update(const GoldenManifest& m, const std::vector<std::string>& names,
                                       const GoldenOptions& o);

} // namespace vbx
