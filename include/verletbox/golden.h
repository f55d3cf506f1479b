#pragma once
// Golden-image manifests (README "Golden tests in your project"): which frames of which scenes
// a project keeps as references, with the tolerances each is checked with. Read by
// `verletbox golden check|update MANIFEST`.
#include <cstdint>
#include <string>
#include <vector>

namespace vbx {

struct GoldenImage {
    std::string name;          // the reference is REFERENCES/NAME.png
    std::string scene;         // path, resolved against the manifest's folder
    double time = 0.0;         // s
    int width = 0, height = 0; // pixels (0: the scene's [render] size)
    double threshold = 0.1;    // the diff's YIQ threshold
    bool include_aa = false;   // count anti-aliased pixels as differences
    std::int64_t max_mismatched = 0;
    int line = 0; // where the entry starts in the manifest
};

struct GoldenManifest {
    std::string path;       // the manifest file
    std::string references; // folder of NAME.png, resolved against the manifest's folder
    std::string out;        // where NAME.actual.png and NAME.diff.png go on a failure
    std::vector<GoldenImage> images;
};

/// Read and check a manifest (at most 16 MiB, 10,000 images). SceneError names file, line,
/// column and key; a name is letters, digits, '_' and '-', used once.
GoldenManifest load_golden_manifest(const std::string& path);

} // namespace vbx
