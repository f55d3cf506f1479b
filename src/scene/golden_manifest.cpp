// Golden-image manifests (verletbox/golden.h), read with the scene reader's located fields.
#include <verletbox/errors.h>
#include <verletbox/golden.h>

#include <filesystem>
#include <set>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "scene_fields.h"
#include "scene_text.h"

namespace vbx {

namespace {
constexpr std::size_t kMaxGoldenImages = 10'000;

bool valid_name(const std::string& n) {
    if (n.empty() || n.size() > 100) return false;
    for (char c : n)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
    return true;
}

std::string against(const std::filesystem::path& dir, const std::string& p) {
    const std::filesystem::path q(p);
    return (q.is_absolute() ? q : dir / q).lexically_normal().string();
}
} // namespace

GoldenManifest load_golden_manifest(const std::string& path) {
    const std::string text = read_scene_text(path);
    guard_toml_text(text, path);
    toml::table root;
    try {
        root = toml::parse(text, path);
    } catch (const toml::parse_error& e) {
        throw SceneError(path, static_cast<int>(e.source().begin.line), static_cast<int>(e.source().begin.column),
                         "(syntax)", std::string(e.description()));
    }
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    Fields top(root, "", path);
    GoldenManifest m;
    m.path = path;
    m.references = against(dir, top.string("references", "."));
    m.out = against(dir, top.string("out", "golden_out"));
    const double threshold = top.number("threshold", 0.1, Range{0.0, 1.0});
    const bool include_aa = top.boolean("include_aa", false);
    const std::int64_t max_mismatched = top.integer("max_mismatched", 0, 0, std::int64_t{1} << 40);
    std::set<std::string> names;
    std::vector<Fields> entries = top.tables("image");
    if (entries.empty()) top.fail("image", "a manifest lists at least one [[image]]");
    if (entries.size() > kMaxGoldenImages)
        top.fail("image", fmt::format("{} images; at most {}", entries.size(), kMaxGoldenImages));
    std::size_t k = 0;
    for (Fields& f : entries) {
        GoldenImage g;
        g.line = static_cast<int>(root["image"].as_array()->at(k++).source().begin.line);
        g.name = f.string("name", std::nullopt);
        if (!valid_name(g.name)) f.fail("name", "letters, digits, '_' and '-' only (it names NAME.png)");
        if (!names.insert(g.name).second) f.fail("name", "'" + g.name + "' is used twice");
        g.scene = against(dir, f.string("scene", std::nullopt));
        g.time = f.number("time", 0.0, Range{0.0, 1e9});
        g.width = static_cast<int>(f.integer("width", 0, 0, 16384));
        g.height = static_cast<int>(f.integer("height", 0, 0, 16384));
        if ((g.width == 0) != (g.height == 0)) f.fail("width", "give both width and height, or neither");
        g.threshold = f.number("threshold", threshold, Range{0.0, 1.0});
        g.include_aa = f.boolean("include_aa", include_aa);
        g.max_mismatched = f.integer("max_mismatched", max_mismatched, 0, std::int64_t{1} << 40);
        f.finish();
        m.images.push_back(std::move(g));
    }
    top.finish();
    return m;
}

} // namespace vbx
