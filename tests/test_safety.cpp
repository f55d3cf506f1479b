// Hostile and careless inputs, as a user's CI feeds them (docs/safety.md): no shell, no
// output over an input or another output, no device or FIFO replaced, bounded inputs, no
// half-written file and no gap in a frame sequence. Each case reproduces a failure of the
// tool before these checks, and asserts the refusal, the exit code, and that nothing is lost.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>
#include <zlib.h>

#include "atomic_file.h"
#include "cli_support.h"
#include "png_io.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;
using vbx::test::read;
using vbx::test::Result;
using vbx::test::run;
using vbx::test::run_measured;
using vbx::test::run_with_env;

std::string quote(const fs::path& p) { return "'" + p.string() + "'"; } // test paths hold no '

std::string regression(const std::string& name) {
    return std::string(VERLETBOX_SOURCE_DIR) + "/fuzz/regressions/" + name;
}

int count_frames(const fs::path& dir) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        n += name.rfind("frame_", 0) == 0 && name.size() > 4 && name.substr(name.size() - 4) == ".png";
    }
    return n;
}

class Safety : public vbx::test::TempDirTest {
protected:
    // A 0.2 s copy of the drop scene in the test's folder (12 frames + the first at 60 frames/s).
    fs::path scene() {
        const fs::path s = dir_ / "s.toml";
        if (!fs::exists(s))
            std::ofstream(s) << read(vbx::test::scene_path("drop.toml")) << "[render]\nwidth = 64\nheight = 128\n";
        return s;
    }
    // An executable `ffmpeg` stand-in in dir_/bin running `body` (sh), for the --video tests.
    std::string stub_ffmpeg(const std::string& body) {
        const fs::path bin = dir_ / "bin";
        fs::create_directories(bin);
        std::ofstream(bin / "ffmpeg") << "#!/bin/sh\n" << body << "\n";
        fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
        return "PATH=" + bin.string() + ":/usr/bin:/bin";
    }
};

// --- no shell -------------------------------------------------------------------------------

// ffmpeg is started with an argument vector: a name full of shell syntax is a file name. The
// stub copies its input to the last argument (the temporary name verletbox renames).
constexpr const char* kGoodFfmpeg = "for a; do last=$a; done; cat > \"$last\"";

TEST_F(Safety, HostileVideoNamesAreFileNamesNotCommands) {
    const std::string env = stub_ffmpeg(kGoodFfmpeg);
    for (const std::string name : {"x'; touch PWNED; echo '.mp4", "Bob's clip.mp4", "$(touch PWNED2).mp4"}) {
        const fs::path video = dir_ / name;
        const Result r = vbx::test::run_args(
            {"run", scene().string(), "-q", "--duration", "0.2", "--video", video.string()}, {env}, dir_.string());
        EXPECT_EQ(r.code, 0) << name << ": " << r.out;
        // 13 frames of 64 × 128 RGBA went to the stub whole.
        EXPECT_EQ(fs::file_size(video), 13u * 64 * 128 * 4) << name;
    }
    EXPECT_FALSE(fs::exists(dir_ / "PWNED")); // the command ran in dir_: a shell would have made them there
    EXPECT_FALSE(fs::exists(dir_ / "PWNED2"));
    for (const auto& e : fs::directory_iterator(dir_))
        EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

// An ffmpeg that fails without reading: a verletbox message with what ffmpeg said, exit 1, no
// SIGPIPE death (exit 141 before), and no partial video.
TEST_F(Safety, FailingFfmpegIsReportedAndLeavesNoVideo) {
    const std::string env = stub_ffmpeg("echo 'Unknown encoder libx264' >&2; exit 1");
    const fs::path video = dir_ / "v.mp4";
    const Result r = run_with_env(env, "run " + scene().string() + " -q --duration 0.2 --video " + quote(video));
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_NE(r.out.find("Unknown encoder libx264"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("no video written"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(video));
    EXPECT_EQ(vbx::test::TempDirTest::files_in_dir(), 2u); // s.toml and bin/
}

// An ffmpeg killed by a signal after reading a little.
TEST_F(Safety, KilledFfmpegIsReported) {
    const std::string env = stub_ffmpeg("head -c 1000 > /dev/null; kill -9 $$");
    const fs::path video = dir_ / "v.mp4";
    const Result r = run_with_env(env, "run " + scene().string() + " -q --duration 0.2 --video " + quote(video));
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_NE(r.out.find("signal 9"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(video));
}

TEST_F(Safety, VideoContainerIsCheckedBeforeTheRun) {
    const std::string env = stub_ffmpeg(kGoodFfmpeg);
    const Result r = run_with_env(env, "run " + scene().string() + " -q --video " + quote(dir_ / "x.gif"));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find(".mp4, .mkv or .mov"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "x.gif"));
    // A missing folder is made, as for every output.
    const Result nested =
        run_with_env(env, "run " + scene().string() + " -q --duration 0.1 --video " + quote(dir_ / "new" / "v.mp4"));
    EXPECT_EQ(nested.code, 0) << nested.out;
    EXPECT_TRUE(fs::exists(dir_ / "new" / "v.mp4"));
}

// --- outputs never overwrite inputs or each other ---------------------------------------------

TEST_F(Safety, OutputOverInputOrOtherOutputIsRefused) {
    const fs::path s = scene();
    const std::string before = read(s);
    struct Case {
        std::string args, names;
    };
    const std::string out = (dir_ / "out").string();
    for (const Case& c : std::vector<Case>{
             {"run " + s.string() + " --state-csv " + s.string(), "--state-csv"},
             {"run " + s.string() + " --summary-json " + (dir_ / "." / "s.toml").string(), "--summary-json"},
             {"run " + s.string() + " --state-csv " + out + " --summary-json " + out, "is also given as"},
             {"frame " + s.string() + " --out " + s.string(), "refusing to overwrite an input"},
             {"compare " + s.string() + " --json " + s.string(), "refusing to overwrite an input"},
         }) {
        const Result r = run(c.args);
        EXPECT_EQ(r.code, 2) << c.args << "\n" << r.out;
        EXPECT_NE(r.out.find(c.names), std::string::npos) << r.out;
        EXPECT_EQ(read(s), before) << c.args;
    }
    EXPECT_FALSE(fs::exists(out));
}

// A symlink to the scene is the scene (same device and inode).
TEST_F(Safety, SymlinkToAnInputIsTheInput) {
    const fs::path s = scene(), link = dir_ / "link.csv";
    const std::string before = read(s);
    fs::create_symlink(s, link);
    const Result r = run("run " + s.string() + " -q --state-csv " + link.string());
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(read(s), before);
    EXPECT_TRUE(fs::is_symlink(link));
}

// A symlink to a regular file is written through: the target gets the CSV, the link stays.
TEST_F(Safety, SymlinkOutputIsWrittenThrough) {
    const fs::path target = dir_ / "real.csv", link = dir_ / "link.csv";
    std::ofstream(target) << "old\n";
    fs::create_symlink(target, link);
    const Result r = run("run " + scene().string() + " -q --duration 0.1 --state-csv " + link.string());
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(read(target).rfind("t,id,x,y,vx,vy\n", 0), 0u);
}

TEST_F(Safety, DiffOutOverItsInputIsRefused) {
    const fs::path a = dir_ / "a.png", b = dir_ / "b.png";
    ASSERT_EQ(run("frame " + scene().string() + " --out " + a.string()).code, 0);
    ASSERT_EQ(run("frame " + scene().string() + " --time 0.3 --out " + b.string()).code, 0);
    const std::string before = read(a);
    const Result r = run("diff " + a.string() + " " + b.string() + " --diff-out " + a.string());
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(read(a), before);
}

// A scene's [output] may not leave its folder, and `check` shows where it writes.
TEST_F(Safety, SceneOutputPathsStayInTheScenesFolder) {
    fs::create_directories(dir_ / "other");
    std::ofstream(dir_ / "other" / "notes.txt") << "keep\n";
    const std::string body = read(scene());
    for (const std::string path : {"../other/notes.txt", "/tmp/x.csv", "a/../../b.csv"}) {
        const fs::path s = dir_ / "sub" / "o.toml";
        fs::create_directories(s.parent_path());
        std::ofstream(s) << body << "[output]\nstate_csv = \"" << path << "\"\n";
        const Result r = run("run -q " + s.string());
        EXPECT_EQ(r.code, 2) << path << ": " << r.out;
        EXPECT_NE(r.out.find("o.toml:"), std::string::npos) << r.out; // located
        EXPECT_NE(r.out.find("state_csv"), std::string::npos) << r.out;
    }
    EXPECT_EQ(read(dir_ / "other" / "notes.txt"), "keep\n");
    const fs::path ok = dir_ / "sub" / "ok.toml";
    std::ofstream(ok) << body << "[output]\nstate_csv = \"runs/state.csv\"\nsummary_json = \"runs/s.json\"\n";
    const Result c = run("check " + ok.string());
    ASSERT_EQ(c.code, 0) << c.out;
    EXPECT_NE(c.out.find("output: state CSV -> " + (dir_ / "sub" / "runs" / "state.csv").string()), std::string::npos)
        << c.out;
    EXPECT_NE(c.out.find("output: summary JSON -> "), std::string::npos) << c.out;
}

// --- devices, FIFOs, folders ------------------------------------------------------------------

TEST_F(Safety, FifoTargetIsRefusedAndStaysAFifo) {
    const fs::path fifo = dir_ / "fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    for (const std::string flag : {"--summary-json", "--state-csv"}) {
        const Result r = run("run " + scene().string() + " -q " + flag + " " + fifo.string());
        EXPECT_EQ(r.code, 2) << r.out;
        EXPECT_NE(r.out.find("is a FIFO"), std::string::npos) << r.out;
        EXPECT_TRUE(fs::is_fifo(fifo));
    }
    // A FIFO as the scene is not read (it would block) but refused.
    const Result r = run("check " + fifo.string());
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("not a regular file"), std::string::npos) << r.out;
}

TEST_F(Safety, DeviceTargetIsRefusedAndStaysADevice) {
    const fs::path dev = dir_ / "null";
    if (::mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0)
        GTEST_SKIP() << "cannot make a device node here (needs root and CAP_MKNOD): " << std::strerror(errno);
    const Result r = run("run " + scene().string() + " -q --summary-json " + dev.string());
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("is a device"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::is_character_file(dev)); // (the machine's own /dev nodes are never used as targets here)
}

TEST_F(Safety, FolderWhereAFileGoesIsRefused) {
    fs::create_directories(dir_ / "d");
    const Result r = run("run " + scene().string() + " -q --state-csv " + (dir_ / "d").string());
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("is a folder"), std::string::npos) << r.out;
    // A file where a folder must go, for an output's parent and for --out.
    std::ofstream(dir_ / "f") << "x";
    EXPECT_EQ(run("run " + scene().string() + " -q --state-csv " + (dir_ / "f" / "x.csv").string()).code, 2);
    EXPECT_EQ(run("run " + scene().string() + " -q --out " + (dir_ / "f").string()).code, 2);
    EXPECT_EQ(read(dir_ / "f"), "x");
}

// Missing folders are made for every output before the run.
TEST_F(Safety, MissingParentFoldersAreMade) {
    const fs::path csv = dir_ / "a" / "b" / "s.csv", json = dir_ / "c" / "s.json";
    const Result r = run("run " + scene().string() + " -q --duration 0.1 --state-csv " + csv.string() +
                         " --summary-json " + json.string());
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_TRUE(fs::exists(csv));
    EXPECT_TRUE(fs::exists(json));
    const fs::path png = dir_ / "frames" / "one" / "f.png";
    ASSERT_EQ(run("frame " + scene().string() + " --out " + png.string()).code, 0);
    EXPECT_TRUE(fs::exists(png));
}

// --- frame folders --------------------------------------------------------------------------

TEST_F(Safety, OldFramesAreRefusedUnlessOverwrite) {
    const fs::path out = dir_ / "frames";
    ASSERT_EQ(run("run " + scene().string() + " -q --duration 1.0 --out " + out.string()).code, 0);
    ASSERT_EQ(count_frames(out), 61);
    const Result refused = run("run " + scene().string() + " -q --duration 0.2 --out " + out.string());
    EXPECT_EQ(refused.code, 2) << refused.out;
    EXPECT_NE(refused.out.find("already holds 61 frame(s)"), std::string::npos) << refused.out;
    EXPECT_EQ(count_frames(out), 61);
    const Result r = run("run " + scene().string() + " -q --duration 0.2 --overwrite --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(count_frames(out), 13); // no tail of the older run
    EXPECT_FALSE(fs::exists(out / vbx::test::frame_name(13)));
}

// The first frame that cannot be written stops the run: exit 1, frames 0 … k-1 and no later one.
// Frame 5's name is taken by a non-empty folder, so its rename fails.
TEST_F(Safety, FrameWriteFailureLeavesNoGap) {
    const fs::path out = dir_ / "frames";
    fs::create_directories(out / vbx::test::frame_name(5) / "blocker");
    const Result r = run("run " + scene().string() + " -q --duration 0.5 --out " + out.string());
    EXPECT_EQ(r.code, 1) << r.out;
    for (int i = 0; i < 5; ++i) EXPECT_TRUE(fs::is_regular_file(out / vbx::test::frame_name(i))) << i;
    for (int i = 6; i <= 30; ++i) EXPECT_FALSE(fs::exists(out / vbx::test::frame_name(i))) << i;
    for (const auto& e : fs::directory_iterator(out))
        EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

// A temporary file of a run that was killed (its process gone) is removed by the next run.
TEST_F(Safety, StaleTemporaryFilesAreRemoved) {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    ::waitpid(child, nullptr, 0); // a process id that no longer exists
    const fs::path out = dir_ / "frames";
    fs::create_directories(out);
    const std::string stale = vbx::test::frame_name(3) + ".tmp." + std::to_string(child);
    const std::string alive = vbx::test::frame_name(4) + ".tmp." + std::to_string(::getpid());
    std::ofstream(out / stale) << "half";
    std::ofstream(out / alive) << "in use";
    std::ofstream(dir_ / ("s.csv.tmp." + std::to_string(child))) << "half";
    ASSERT_EQ(run("run " + scene().string() + " -q --duration 0.1 --state-csv " + (dir_ / "s.csv").string() +
                  " --out " + out.string())
                  .code,
              0);
    EXPECT_FALSE(fs::exists(out / stale));
    EXPECT_TRUE(fs::exists(out / alive)); // its process (this test) still runs
    EXPECT_FALSE(fs::exists(dir_ / ("s.csv.tmp." + std::to_string(child))));
}

// What a signal handler removes (remove_temporaries_for_signal, called here directly): the
// temporary of every AtomicFile still open, and nothing else. A committed file's slot is free
// again (file 0 commits first, and its slot is taken by the next), so kSignalTemporaries open
// files are all known to it; the ones past that are not (their destructors still remove them).
TEST_F(Safety, ASignalRemovesEveryOpenTemporaryAndNothingElse) {
    // (names built by appending: g++ 12 warns falsely on "f" + std::to_string(k), -Wrestrict)
    auto target = [&](int k) {
        std::string name = "f";
        name += std::to_string(k);
        return (dir_ / name).string();
    };
    auto temp_of = [&](int k) {
        std::string name = target(k);
        name += ".tmp.";
        name += std::to_string(::getpid());
        return fs::path(name);
    };
    {
        vbx::AtomicFile first(target(0));
        first.stream() << "whole";
        first.commit();
    }
    const int past = 10, n = vbx::kSignalTemporaries + past;
    std::vector<std::unique_ptr<vbx::AtomicFile>> open;
    for (int k = 1; k <= n; ++k) {
        open.push_back(std::make_unique<vbx::AtomicFile>(target(k)));
        open.back()->stream() << "half";
        open.back()->stream().flush();
    }
    ASSERT_TRUE(fs::exists(temp_of(1)));
    vbx::remove_temporaries_for_signal();
    for (int k = 1; k <= vbx::kSignalTemporaries; ++k) EXPECT_FALSE(fs::exists(temp_of(k))) << k;
    for (int k = vbx::kSignalTemporaries + 1; k <= n; ++k) EXPECT_TRUE(fs::exists(temp_of(k))) << k;
    EXPECT_EQ(read(target(0)), "whole");
    open.clear(); // the destructors remove the rest and free every slot
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(dir_)) left.push_back(e.path().filename().string());
    EXPECT_EQ(left, std::vector<std::string>{"f0"});
    vbx::AtomicFile again(target(1)); // a free slot again
    vbx::remove_temporaries_for_signal();
    EXPECT_FALSE(fs::exists(temp_of(1)));
}

// A disk that fills up: a small tmpfs where the test may mount one (root in a namespace that
// allows it); the CSV fails at the frame that fills it, not at the end, and nothing is left.
TEST_F(Safety, FullDiskStopsTheRunAndLeavesNothing) {
    const fs::path mnt = dir_ / "small";
    fs::create_directories(mnt);
    if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=64k") != 0)
        GTEST_SKIP() << "cannot mount a 64 KiB tmpfs here: " << std::strerror(errno);
    // 120 s of the 400-circle pile writes 230 MB of CSV and takes about 30 s here; the disk is
    // full after two frames, so a run that stops there ends in well under 10 s.
    const fs::path csv = mnt / "s.csv";
    const auto start = std::chrono::steady_clock::now();
    const Result r =
        run("run " + vbx::test::scene_path("pile_400.toml") + " -q --duration 120 --state-csv " + csv.string());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int code = r.code;
    std::size_t left = 0;
    for (auto it = fs::directory_iterator(mnt); it != fs::directory_iterator(); ++it) ++left;
    ::umount(mnt.c_str());
    EXPECT_EQ(code, 1) << r.out;
    EXPECT_NE(r.out.find("No space left on device"), std::string::npos) << r.out;
    EXPECT_LT(seconds, 10.0);
    EXPECT_EQ(left, 0u);
}

// --- bounded inputs ---------------------------------------------------------------------------

TEST_F(Safety, DeepTomlIsRefusedLocatedAndFast) {
    const std::string deep_key = [] {
        std::string k = "q";
        for (int i = 0; i < 50000; ++i) k += ".q";
        return k;
    }();
    const std::string deep_array(40000, '[');
    for (const std::string& text : {deep_key + " = 1\n", "[" + deep_key + "]\n", "x = " + deep_array + "\n",
                                    "x = {a = {b = {c = " + std::string(30000, '{') + "\n"}) {
        const fs::path p = dir_ / "d.toml";
        std::ofstream(p) << text;
        const vbx::test::Measured m = run_measured({"check", p.string()});
        EXPECT_EQ(m.code, 2) << text.substr(0, 40);
        EXPECT_LT(m.seconds, 1.0);
        const Result r = run("check " + p.string());
        EXPECT_NE(r.out.find("d.toml:1:"), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("nested more than 64 levels"), std::string::npos) << r.out;
    }
}

// toml++ 3.3 reaches __builtin_unreachable on some non-ASCII characters where it expects
// blanks; they are refused before it sees them. In strings and comments they stay allowed.
TEST_F(Safety, NonAsciiOutsideStringsIsRefused) {
    const fs::path p = dir_ / "u.toml";
    std::ofstream(p) << "x = 1 \xc2\xb2\n";
    const Result r = run("check " + p.string());
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("u.toml:1:7:"), std::string::npos) << r.out;
    // Where toml++ 3.3 tests a character with is_whitespace() (UB for é, ö, ²): in a quoted key,
    // after a backslash, and on the line after a line-ending backslash (fuzz_scene's finding).
    for (const std::string& text : {std::string("\"k\xc3\xb6\" = 1\n"), std::string("x = \"\\\xc3\xb6\"\n"),
                                    std::string("description = \"\"\"a \\\n\xc3\xb6\"\"\"\n")}) {
        std::ofstream(p) << text;
        const Result bad = run("check " + p.string());
        EXPECT_EQ(bad.code, 2) << text << bad.out;
        EXPECT_NE(bad.out.find("non-ASCII"), std::string::npos) << bad.out;
    }
    const Result found = run("check " + regression("fuzz_scene-nonascii-after-backslash.toml"));
    EXPECT_EQ(found.code, 2) << found.out;
    EXPECT_NE(found.out.find(":4:20: (syntax): a non-ASCII character right after a backslash"), std::string::npos)
        << found.out;
    std::ofstream(p) << "# café ²\ndescription = \"café ² ☃ \\u00e9\"\n" << read(scene());
    const Result ok = run("check " + p.string());
    EXPECT_EQ(ok.code, 0) << ok.out;
}

TEST_F(Safety, SceneMustBeARegularFileOfBoundedSize) {
    const Result zero = run("check /dev/zero");
    EXPECT_EQ(zero.code, 2) << zero.out;
    EXPECT_NE(zero.out.find("not a regular file"), std::string::npos) << zero.out;
    const fs::path big = dir_ / "big.toml";
    std::ofstream(big) << "";
    fs::resize_file(big, 100u << 20); // 100 MB, sparse: read only as far as the limit
    const vbx::test::Measured m = run_measured({"check", big.string()});
    EXPECT_EQ(m.code, 2);
    EXPECT_LT(m.seconds, 1.0);
    EXPECT_LT(m.max_rss_kb, 100 * 1024);
    const Result r = run("check " + big.string());
    EXPECT_NE(r.out.find("at most 16777216 bytes"), std::string::npos) << r.out;
}

// An 8-bit PNG of `width` × `height` pixels of one value `fill` (grey, or a palette index when
// `palette` is given), deflated as it is written (never held whole): at 16384² grey, a 261 KB
// file that asks a decoder for 1 GiB.
void write_png(const fs::path& path, int width, int height, std::uint8_t fill = 0, const std::string& palette = "") {
    std::ofstream out(path, std::ios::binary);
    auto be32 = [](std::uint32_t v) {
        return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
                           static_cast<char>(v)};
    };
    auto chunk = [&](const std::string& type, const std::string& data) {
        const std::string body = type + data;
        out << be32(static_cast<std::uint32_t>(data.size())) << body
            << be32(static_cast<std::uint32_t>(
                   crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
    };
    out << "\x89PNG\r\n\x1a\n";
    const char colour_type = palette.empty() ? 0 : 3;
    chunk("IHDR", be32(static_cast<std::uint32_t>(width)) + be32(static_cast<std::uint32_t>(height)) +
                      std::string{8, colour_type, 0, 0, 0});
    if (!palette.empty()) chunk("PLTE", palette);
    z_stream z{};
    deflateInit(&z, 9);
    std::string idat, row(static_cast<std::size_t>(width) + 1, static_cast<char>(fill));
    row[0] = 0; // filter: none
    std::vector<unsigned char> buf(1 << 16);
    for (int y = 0; y <= height; ++y) {
        const bool last = y == height;
        z.next_in = reinterpret_cast<Bytef*>(row.data());
        z.avail_in = last ? 0 : static_cast<uInt>(row.size());
        do {
            z.next_out = buf.data();
            z.avail_out = static_cast<uInt>(buf.size());
            deflate(&z, last ? Z_FINISH : Z_NO_FLUSH);
            idat.append(reinterpret_cast<char*>(buf.data()), buf.size() - z.avail_out);
        } while (z.avail_out == 0);
    }
    deflateEnd(&z);
    chunk("IDAT", idat);
    chunk("IEND", "");
}

// A palette of two entries: index 1 decodes to its colour; index 5 (past the palette, which
// stb reads from uninitialised memory) is refused.
TEST_F(Safety, PaletteIndexPastThePaletteIsRefused) {
    const std::string palette = std::string("\x10\x20\x30", 3) + std::string("\xc8\x64\x32", 3);
    const fs::path good = dir_ / "good.png", bad = dir_ / "bad.png";
    write_png(good, 8, 4, 1, palette);
    write_png(bad, 8, 4, 5, palette);
    std::vector<std::uint8_t> rgba;
    int w = 0, h = 0;
    std::string error;
    ASSERT_TRUE(vbx::read_png(good.string(), rgba, w, h, error)) << error;
    ASSERT_EQ(rgba.size(), 8u * 4 * 4);
    EXPECT_EQ(rgba[0], 0xc8);
    EXPECT_EQ(rgba[1], 0x64);
    EXPECT_EQ(rgba[2], 0x32);
    EXPECT_EQ(rgba[3], 0xff);
    EXPECT_FALSE(vbx::read_png(bad.string(), rgba, w, h, error));
    EXPECT_NE(error.find("past the palette's 2 entries"), std::string::npos) << error;
    EXPECT_EQ(run("diff " + bad.string() + " " + bad.string()).code, 2);
}

TEST_F(Safety, PngBombIsRefusedFromItsHeader) {
    const fs::path bomb = dir_ / "bomb.png";
    write_png(bomb, 16384, 16384);
    ASSERT_LT(fs::file_size(bomb), 400'000u);
    const vbx::test::Measured m = run_measured({"diff", bomb.string(), bomb.string()});
    EXPECT_EQ(m.code, 2);
    EXPECT_LT(m.seconds, 1.0);
    EXPECT_LT(m.max_rss_kb, 100 * 1024); // measured: the process's whole peak, Mesa included
    const Result r = run("diff " + bomb.string() + " " + bomb.string());
    EXPECT_NE(r.out.find("more than the limit of 67108864"), std::string::npos) << r.out;
    // --max-pixels raises the limit (a small image under a smaller limit, to stay fast).
    const fs::path small = dir_ / "small.png";
    write_png(small, 300, 200);
    EXPECT_EQ(run("diff " + small.string() + " " + small.string()).code, 0);
    EXPECT_EQ(run("diff " + small.string() + " " + small.string() + " --max-pixels 59999").code, 2);
    EXPECT_EQ(run("diff " + small.string() + " " + small.string() + " --max-pixels 60000").code, 0);
}

// --- numbers the command line takes ------------------------------------------------------------

TEST_F(Safety, NumbersMustBeFiniteAndWithinTheScenesLimits) {
    const std::string s = scene().string();
    const fs::path png = dir_ / "f.png";
    for (const std::string& args :
         {"run " + s + " --duration 1e300", "run " + s + " --duration 1e12", "run " + s + " --duration nan",
          "run " + s + " --duration -1", "frame " + s + " --time nan --out " + png.string(),
          "frame " + s + " --time 1e9 --out " + png.string()}) {
        const Result r = run(args);
        EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    }
    EXPECT_FALSE(fs::exists(png));
    // --threshold nan passed every pair with exit 0 before.
    ASSERT_EQ(run("frame " + s + " --out " + png.string()).code, 0);
    const fs::path other = dir_ / "g.png";
    ASSERT_EQ(run("frame " + s + " --time 0.5 --out " + other.string()).code, 0);
    EXPECT_EQ(run("diff " + png.string() + " " + other.string()).code, 1);
    EXPECT_EQ(run("diff " + png.string() + " " + other.string() + " --threshold nan").code, 2);
}

// diff: 0 same, 1 differ, 2 any error, an unwritable --diff-out included (it was 1).
TEST_F(Safety, DiffErrorsExitTwo) {
    const fs::path a = dir_ / "a.png";
    ASSERT_EQ(run("frame " + scene().string() + " --out " + a.string()).code, 0);
    fs::create_directories(dir_ / "d");
    EXPECT_EQ(run("diff " + a.string() + " " + a.string() + " --diff-out " + (dir_ / "d").string()).code, 2);
    std::ofstream(dir_ / "bad.png") << "not a png";
    EXPECT_EQ(run("diff " + a.string() + " " + (dir_ / "bad.png").string()).code, 2);
    EXPECT_EQ(run("diff " + a.string() + " " + dir_.string()).code, 2);
}

// --- fuzz findings, kept fixed ------------------------------------------------------------------

// An integer a double cannot hold exactly (79045694150420949 > 2⁵³) made toml++'s value<double>()
// empty and the loader threw std::bad_optional_access (exit 1, no location). It is now read as
// the nearest double and refused by the key's range, located.
TEST_F(Safety, FuzzFindingIntegerPastTwoToThe53IsANumber) {
    const Result r = run("check " + regression("fuzz_scene-integer-past-2p53.toml"));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find(":7:10: world.height: must be <= 1e+06 (got 7.90457e+16)"), std::string::npos) << r.out;
    const fs::path ok = dir_ / "big_int.toml";
    std::ofstream(ok) << read(scene()) << "[[particles]]\npos = [1.0, 2.0]\nmass = 9007199254740993\n";
    EXPECT_EQ(run("check " + ok.string()).code, 2); // 9.007e15 kg is past the mass limit, refused, located
}

// A zero-length IDAT chunk (legal) reached memcpy(NULL, …, 0) inside stb (UBSan). It is dropped
// before decoding: the picture decodes, the same as the file without that chunk.
TEST_F(Safety, FuzzFindingEmptyDataChunkDecodes) {
    const std::string bytes = read(regression("fuzz_png-empty-idat.png"));
    ASSERT_EQ(bytes.substr(33, 8), std::string("\0\0\0\0IDAT", 8)); // the empty chunk right after IHDR
    const std::string without = bytes.substr(0, 33) + bytes.substr(45);
    std::vector<std::uint8_t> a, b;
    int w = 0, h = 0, w2 = 0, h2 = 0;
    std::string error, error2;
    const bool ok_a =
        vbx::decode_png(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), a, w, h, error);
    const bool ok_b =
        vbx::decode_png(reinterpret_cast<const std::uint8_t*>(without.data()), without.size(), b, w2, h2, error2);
    EXPECT_EQ(ok_a, ok_b) << error << " / " << error2;
    EXPECT_EQ(error, error2);
    EXPECT_EQ(a, b);
}

// Every input the fuzzers ever found, through the command line: a clear refusal or a result,
// never a crash or a hang (this suite also runs under ASan + UBSan; a million circles on a tall
// lattice once took check's overlap count O(N^1.5) pair tests, past libFuzzer's 30 s).
TEST_F(Safety, EveryFuzzFindingIsHandled) {
    int scenes = 0, steps = 0, pngs = 0;
    for (const auto& e : fs::directory_iterator(std::string(VERLETBOX_SOURCE_DIR) + "/fuzz/regressions")) {
        const std::string name = e.path().filename().string(), path = e.path().string();
        if (name.rfind("fuzz_scene-", 0) == 0) {
            const Result r = run("check " + path);
            EXPECT_TRUE(r.code == 0 || r.code == 2) << name << ": " << r.out;
            if (r.code == 2) {
                EXPECT_NE(r.out.find(path + ":"), std::string::npos) << r.out; // located
            }
            ++scenes;
        } else if (name.rfind("fuzz_step-", 0) == 0) { // the engine's findings: a run, or a run that went bad
            const Result r = run("run " + path + " -q --duration 0.1");
            EXPECT_TRUE(r.code == 0 || r.code == 3) << name << ": " << r.out;
            ++steps;
        } else if (name.rfind("fuzz_png-", 0) == 0) {
            const Result r = run("diff " + path + " " + path);
            EXPECT_TRUE(r.code == 0 || r.code == 2) << name << ": " << r.out;
            ++pngs;
        }
    }
    EXPECT_GE(scenes, 3);
    EXPECT_GE(steps, 1);
    EXPECT_GE(pngs, 2);
}

} // namespace
