// The command line as a user runs it: exit codes, files written whole or not at all, messages.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

#include <csignal>
#include <thread>

#include <unistd.h>

#include "cli_support.h"
#include "png_io.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;

using vbx::test::read;
using vbx::test::Result;
using vbx::test::run;
using vbx::test::run_command;
using vbx::test::run_with_env;
using Cli = vbx::test::TempDirTest;

// The README's example: exercise 3's CSV ends at t = 0.3 with x = 1.2, v = 2.
TEST_F(Cli, Exercise3StateCsv) {
    const fs::path csv = dir_ / "out.csv";
    const Result r = run("run " + vbx::test::scene_path("exercise3.toml") + " --quiet --state-csv " + csv.string());
    ASSERT_EQ(r.code, 0) << r.out;
    const std::string text = read(csv);
    EXPECT_EQ(text.rfind("t,id,x,y,vx,vy\n", 0), 0u);
    EXPECT_NE(text.find("\n0.3,0,0,1.2,0,2\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\n0.1,0,0,0.5,0,4\n"), std::string::npos) << text;
    EXPECT_EQ(files_in_dir(), 1u); // no temporary left behind
}

TEST_F(Cli, SummaryJsonAndDurationOverride) {
    const fs::path json = dir_ / "s.json";
    const Result r = run("run " + vbx::test::scene_path("pendulum_90.toml") + " --quiet --duration 3 --summary-json " +
                         json.string());
    ASSERT_EQ(r.code, 0) << r.out;
    const std::string j = read(json);
    EXPECT_NE(j.find("\"steps\": 3000"), std::string::npos) << j;
    EXPECT_NE(j.find("\"period_exact\": 2.367841947"), std::string::npos) << j;
}

// A separation that leaves overlap is told before the first step, and the summary says so: 400
// circles of r = 0.5 m placed in a 2 × 2 m box of a 12 × 12 m window cannot fit (1,024 passes),
// and the steps then push the overlaps left apart as speed (energy from 0 J, the warning's
// claim); a 10 × 10 lattice placed 10 % into itself with room around it separates, starts at
// rest and stays there (no warning, the kinetic energy rounding's alone).
TEST_F(Cli, SeparationStoppedAtItsCapIsTold) {
    auto write_scene = [&](const std::string& name, const std::string& world, const std::string& particles) {
        const fs::path p = dir_ / name;
        std::ofstream(p) << "name = 'jam'\n[world]\n"
                         << world << "\n[time]\nfps = 60\nsubsteps = 8\nduration = 0.1\n[[particles]]\n"
                         << particles << "\nradius = 0.5\n[collisions]\n";
        return p.string();
    };
    const std::string jammed =
        write_scene("jammed.toml", "width = 12.0\nheight = 12.0",
                    "kind = 'random'\ncount = 400\nseed = 3\nmin = [5.0, 5.0]\nmax = [7.0, 7.0]");
    Result r = run("run " + jammed + " --quiet --summary-json -");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("warning: the separation before the first step stopped at its cap of 1024 passes with "),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("\"separation_passes\": 1024,\n  \"separation_stopped_at_cap\": true"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("\"energy_initial\": 0,"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("\"energy_final\": 0,"), std::string::npos) << r.out; // speed from the push

    const std::string fits =
        write_scene("fits.toml", "width = 40.0\nheight = 40.0",
                    "kind = 'grid'\norigin = [15.0, 15.0]\nspacing = [0.9, 0.9]\ncount = [10, 10]");
    r = run("run " + fits + " --quiet --summary-json -");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(r.out.find("stopped at its cap"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"separation_stopped_at_cap\": false"), std::string::npos) << r.out;
    const std::size_t at = r.out.find("\"kinetic_energy\": ");
    ASSERT_NE(at, std::string::npos) << r.out;
    EXPECT_LT(std::stod(r.out.substr(at + 18)), 1e-9) << r.out; // 100 circles of 1 kg: < 5 µm/s each

    // 110 circles in a 10 × 10 m window pass the area test (86 % of it) but cannot all fit: the
    // passes stop moving them before the cap, with overlap left, and that is told too.
    const std::string stuck = write_scene("stuck.toml", "width = 10.0\nheight = 10.0",
                                          "kind = 'random'\ncount = 110\nseed = 3\nmin = [0.5, 0.5]\nmax = [9.5, 9.5]");
    r = run("run " + stuck + " --quiet --summary-json -");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("warning: the separation before the first step ended after "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("passes, the circles no longer moving, with "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"separation_stopped_at_cap\": false"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("\"energy_final\": 0,"), std::string::npos) << r.out; // speed from the push
}

TEST_F(Cli, PendulumCsvHeader) {
    const fs::path csv = dir_ / "p.csv";
    ASSERT_EQ(
        run("run " + vbx::test::scene_path("pendulum_10.toml") + " -q --duration 0.1 --state-csv " + csv.string()).code,
        0);
    EXPECT_EQ(read(csv).rfind("t,theta,w\n0,0.174532925199433,0\n", 0), 0u) << read(csv);
}

// A bad scene: exit 2, the message located, and nothing written.
TEST_F(Cli, BadSceneExitsTwoAndWritesNothing) {
    const fs::path scene = dir_ / "bad.toml";
    std::ofstream(scene) << "[time]\nh = 0.01\nduration = 1.0\n[[particles]]\npos = [1.0, 1.0]\nmass = -3\n";
    const fs::path csv = dir_ / "never.csv";
    const Result r = run("run " + scene.string() + " --state-csv " + csv.string() + " --summary-json " +
                         (dir_ / "never.json").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.out.find(scene.string() + ":6:8: particles[0].mass: must be > 0"), std::string::npos) << r.out;
    EXPECT_EQ(files_in_dir(), 1u); // only the scene itself
}

// A run that goes non-finite: exit 3, the step and particle named, no partial CSV.
TEST_F(Cli, NonFiniteRunExitsThreeAndLeavesNoPartialFile) {
    const fs::path scene = dir_ / "boom.toml";
    std::ofstream(scene) << "[time]\nh = 0.5\nduration = 1000.0\n[[particles]]\npos = [1.0, 1.0]\n"
                            "[[forces.anchor]]\nparticle = 0\nanchor = [0.0, 1.0]\nks = 10000.0\nrest = 0.5\n";
    const Result r = run("run " + scene.string() + " --state-csv " + (dir_ / "partial.csv").string());
    EXPECT_EQ(r.code, 3) << r.out;
    EXPECT_NE(r.out.find("particle 0"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("warning: stiffest spring"), std::string::npos) << r.out; // warned before starting
    EXPECT_EQ(files_in_dir(), 1u);
}

// [output] in the scene names the files when no flag does; a flag wins over it.
// [output] paths are relative to the scene file's folder, wherever the command runs from (the
// test's working folder is the build tree, not dir_).
TEST_F(Cli, OutputBlockGivesDefaultPaths) {
    const fs::path scene = dir_ / "out.toml";
    std::ofstream(scene) << "[time]\nh = 0.1\nduration = 0.3\n[[particles]]\npos = [0.0, 0.0]\n"
                            "[output]\nstate_csv = \"from_scene.csv\"\n";
    ASSERT_EQ(run("run -q " + scene.string()).code, 0);
    EXPECT_TRUE(fs::exists(dir_ / "from_scene.csv"));
    ASSERT_EQ(run("run -q " + scene.string() + " --state-csv " + (dir_ / "from_flag.csv").string()).code, 0);
    EXPECT_TRUE(fs::exists(dir_ / "from_flag.csv"));
    EXPECT_EQ(files_in_dir(), 3u);
}

TEST_F(Cli, CheckDescribesTheScene) {
    const Result r = run("check " + vbx::test::scene_path("damped_spring.toml"));
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("integrator: verlet-pc"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("velocity needed by forces: yes"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("h*omega = 0.02"), std::string::npos) << r.out;
}

// bench prints the documented CSV: the header, then one row per thread count and repeat,
// with the same accuracy columns whatever the thread count (results do not depend on it).
TEST_F(Cli, BenchPrintsCsvRows) {
    const Result r = run("bench " + vbx::test::scene_path("galton.toml") + " --frames 5 --threads 1,2 --repeat 2");
    ASSERT_EQ(r.code, 0) << r.out;
    std::istringstream lines(r.out);
    std::string line;
    std::getline(lines, line);
    EXPECT_EQ(line, "scene,particles,threads,frames,ms_per_frame,particle_substeps_per_s,mean_overlap,max_overlap,"
                    "kinetic_energy,kinetic_energy_last_s_mean");
    std::vector<std::string> accuracy;
    int rows = 0;
    while (std::getline(lines, line)) {
        ++rows;
        EXPECT_NE(line.find(",586,"), std::string::npos) << line; // 400 balls + 186 pegs
        // The last four columns: mean and max overlap, kinetic energy at the end and settled.
        std::size_t at = line.size();
        for (int c = 0; c < 4; ++c) at = line.rfind(',', at - 1);
        accuracy.push_back(line.substr(at));
    }
    EXPECT_EQ(rows, 4);
    for (const std::string& a : accuracy) EXPECT_EQ(a, accuracy.front());
    EXPECT_EQ(run("bench " + vbx::test::scene_path("pendulum_10.toml")).code, 2);
}

// `bench ARGS`'s first row's accuracy columns: mean and max overlap, kinetic energy at the end
// and over the last second (the same bits whatever makes only the speed differ).
std::string bench_accuracy(const std::string& args) {
    const Result r = run("bench " + args);
    EXPECT_EQ(r.code, 0) << r.out;
    const std::size_t row = r.out.find('\n') + 1;
    const std::string line = r.out.substr(row, r.out.find('\n', row) - row);
    std::size_t at = line.size();
    for (int c = 0; c < 4; ++c) at = line.rfind(',', at - 1);
    return line.substr(at);
}

// bench --substeps N runs the scene at N steps a frame over the same frames: the accuracy
// columns are those of the scene file itself written with `substeps = N`, and they differ from
// the scene's default 8 (a test that the flag reaches the run).
TEST_F(Cli, BenchSubstepsRunsTheSceneAtThatStep) {
    auto accuracy = [](const std::string& scene, const std::string& flag) {
        return bench_accuracy(scene + " --frames 30 --threads 1" + flag);
    };
    const std::string scene = vbx::test::scene_path("pile_400.toml");
    std::string text = read(scene);
    const std::size_t at = text.find("[time]\n");
    ASSERT_NE(at, std::string::npos);
    ASSERT_EQ(text.find("\nsubsteps"), std::string::npos) << "pile_400.toml is expected to take the default 8";
    text.insert(at + 7, "substeps = 4\n");
    const fs::path four = dir_ / "pile_400_4.toml";
    std::ofstream(four) << text;
    const std::string flagged = accuracy(scene, " --substeps 4");
    EXPECT_EQ(flagged, accuracy(four.string(), ""));
    EXPECT_NE(flagged, accuracy(scene, ""));
    EXPECT_EQ(run("bench " + scene + " --substeps 0").code, 2);
}

// bench --passes N and --velocity-sweeps N run the scene with those [collisions] keys: the
// accuracy columns are those of the scene file written with `passes = 3` and
// `velocity_sweeps = 1`, and they differ from the scene's own (1 pass, 2 sweeps).
TEST_F(Cli, BenchPassesAndSweepsRunTheSceneWithThoseKeys) {
    const std::string scene = vbx::test::scene_path("pile_400.toml");
    std::string text = read(scene);
    const std::size_t at = text.find("[collisions]\n");
    ASSERT_NE(at, std::string::npos);
    ASSERT_EQ(text.find("\npasses"), std::string::npos) << "pile_400.toml is expected to take 1 pass";
    ASSERT_EQ(text.find("velocity_sweeps"), std::string::npos) << "and 2 velocity sweeps";
    text.insert(at + 13, "passes = 3\nvelocity_sweeps = 1\n");
    const fs::path keyed = dir_ / "pile_400_3x1.toml";
    std::ofstream(keyed) << text;
    const std::string args = " --frames 30 --threads 1";
    const std::string flagged = bench_accuracy(scene + args + " --passes 3 --velocity-sweeps 1");
    EXPECT_EQ(flagged, bench_accuracy(keyed.string() + args));
    EXPECT_NE(flagged, bench_accuracy(scene + args));
    EXPECT_EQ(run("bench " + scene + " --passes 0").code, 2);
    EXPECT_EQ(run("bench " + scene + " --velocity-sweeps 1001").code, 2);
    EXPECT_EQ(run("bench " + vbx::test::scene_path("pendulum_90.toml") + " --passes 2").code, 2);
}

// bench --kernels: the baseline loops give the accuracy columns of the default (the best this
// CPU runs), and an unknown name is a bad flag.
TEST_F(Cli, BenchKernelsChangeSpeedOnly) {
    auto accuracy = [](const std::string& flag) {
        return bench_accuracy(vbx::test::scene_path("galton.toml") + " --frames 20 --threads 1" + flag);
    };
    const std::string best = accuracy("");
    EXPECT_EQ(accuracy(" --kernels baseline"), best);
    EXPECT_GT(best.size(), 4u) << best;
    EXPECT_EQ(run("bench " + vbx::test::scene_path("galton.toml") + " --kernels avx9").code, 2);
}

std::vector<std::string> files(const fs::path& dir) {
    std::vector<std::string> out;
    if (!fs::exists(dir)) return out;
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

std::string bytes(const fs::path& p) { return read(p); }

// --out writes frame_000000.png … one per frame (t = 0 included), each a complete, opaque PNG.
TEST_F(Cli, RenderFramesToDirectory) {
    const fs::path out = dir_ / "frames";
    const Result r = run("run " + vbx::test::scene_path("drop.toml") + " -q --duration 0.5 --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.out;
    const auto names = files(out);
    ASSERT_EQ(names.size(), 31u); // 0.5 s at 60 frames/s, and the first frame
    for (std::size_t i = 0; i < names.size(); ++i) {
        EXPECT_EQ(names[i], "frame_" + std::string(6 - std::to_string(i).size(), '0') + std::to_string(i) + ".png");
        std::vector<std::uint8_t> rgba;
        int w = 0, h = 0;
        std::string error;
        ASSERT_TRUE(vbx::read_png((out / names[i]).string(), rgba, w, h, error)) << names[i] << ": " << error;
        EXPECT_EQ(w, 800);
        std::size_t translucent = 0; // frames are opaque: every alpha byte 255
        for (std::size_t k = 3; k < rgba.size(); k += 4) translucent += rgba[k] != 255;
        EXPECT_EQ(translucent, 0u) << names[i];
    }
}

// Byte-identical PNGs across runs, and with llvmpipe on one thread (LP_NUM_THREADS=1).
TEST_F(Cli, FramesAreByteIdenticalAcrossRunsAndLlvmpipeThreads) {
    const std::string scene = vbx::test::scene_path("galton.toml");
    ASSERT_EQ(run("frame " + scene + " --time 1.5 --out " + (dir_ / "a.png").string()).code, 0);
    ASSERT_EQ(run("frame " + scene + " --time 1.5 --out " + (dir_ / "b.png").string()).code, 0);
    const std::string cmd = "LP_NUM_THREADS=1 " + std::string(VERLETBOX_EXE) + " frame " + scene +
                            " --time 1.5 --out " + (dir_ / "c.png").string();
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    EXPECT_EQ(bytes(dir_ / "a.png"), bytes(dir_ / "b.png"));
    EXPECT_EQ(bytes(dir_ / "a.png"), bytes(dir_ / "c.png"));
    EXPECT_GT(bytes(dir_ / "a.png").size(), 1000u);
}

// verletbox with these arguments in a child process: stdout to /dev/null, stderr to `err`.
pid_t spawn(std::vector<std::string> args, const fs::path& err = "/dev/null") {
    args.insert(args.begin(), VERLETBOX_EXE);
    const pid_t pid = fork();
    if (pid == 0) {
        std::freopen("/dev/null", "w", stdout);
        std::freopen(err.c_str(), "w", stderr);
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        execv(VERLETBOX_EXE, argv.data());
        _exit(127);
    }
    return pid;
}

// SIGINT during a rendered run: the frame in hand is finished, every file left is a complete
// PNG, numbered without gaps, no temporary is left, and the exit code is 130.
TEST_F(Cli, InterruptLeavesOnlyCompleteFrames) {
    const fs::path out = dir_ / "frames";
    const pid_t pid = spawn({"run", vbx::test::scene_path("pile_5k.toml"), "-q", "--out", out.string()});
    ASSERT_GT(pid, 0);
    // Wait until a few frames exist, then interrupt (at most 60 s).
    for (int i = 0; i < 600 && files(out).size() < 5; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ASSERT_EQ(kill(pid, SIGINT), 0);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 130);
    const auto names = files(out);
    ASSERT_GE(names.size(), 5u);
    EXPECT_LT(names.size(), 601u); // it stopped early
    for (std::size_t i = 0; i < names.size(); ++i) {
        EXPECT_EQ(names[i], vbx::test::frame_name(i));
        std::vector<std::uint8_t> rgba;
        int w = 0, h = 0;
        std::string error;
        EXPECT_TRUE(vbx::read_png((out / names[i]).string(), rgba, w, h, error)) << names[i] << ": " << error;
    }
}

// SIGINT during the separation before the first step (a 150 × 150 lattice placed 10 % into
// itself: 4,773 passes, about 5 s here) ends the run there: exit 130, "interrupted at t = 0 s"
// with no frame, and no file written. Before this the separation ran to its end, and the run
// stopped after its first frame (t = 1/60 s, two frames written). The signal is sent once the
// scene's overlap warning, printed just before the run starts, has appeared, plus 0.3 s.
TEST_F(Cli, InterruptDuringTheSeparationWritesNothing) {
    const fs::path scene = dir_ / "jam150.toml", out = dir_ / "frames", csv = dir_ / "state.csv",
                   err = dir_ / "stderr.txt";
    std::ofstream(scene) << "name = 'jam150'\n[world]\nwidth = 300.0\nheight = 300.0\n[time]\nfps = 60\n"
                            "substeps = 8\nduration = 1.0\n[[particles]]\nkind = 'grid'\norigin = [80.0, 80.0]\n"
                            "spacing = [0.9, 0.9]\ncount = [150, 150]\nradius = 0.5\n[collisions]\n";
    const pid_t pid = spawn({"run", scene.string(), "-q", "--out", out.string(), "--state-csv", csv.string()}, err);
    ASSERT_GT(pid, 0);
    auto stderr_text = [&] {
        std::ifstream in(err);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    for (int i = 0; i < 600 && stderr_text().find("overlaps at t = 0") == std::string::npos; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    ASSERT_EQ(kill(pid, SIGINT), 0);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 130);
    const std::string text = stderr_text();
    EXPECT_NE(text.find("interrupted at t = 0 s: 0 complete frame(s) written"), std::string::npos) << text;
    EXPECT_FALSE(fs::exists(csv));
    EXPECT_TRUE(files(out).empty());
}

// Every name under `dir`, recursively, that holds ".tmp." (an AtomicFile's temporary).
std::vector<std::string> temporaries(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.path().filename().string().find(".tmp.") != std::string::npos) out.push_back(e.path().string());
    return out;
}

// A signal that ends the process leaves no temporary behind: `frame` killed by SIGINT while it
// steps to t = 9 s (its PNG's temporary opened before the stepping), and `run` given SIGTERM
// right after SIGINT (the first asks for a stop after the frame in hand; the second, microseconds
// later, ends the process while the state CSV's and the summary's temporaries are open and
// frames are being written; two SIGINTs sent at once can merge into one), and the same with a
// --video run. All die by the signal, and the only files left are complete frames. Before the handler removed them,
// both left their temporaries (a.png.tmp.PID; s.csv.tmp.PID and sum.json.tmp.PID).
TEST_F(Cli, SignalsLeaveNoTemporaries) {
    const std::string pile = vbx::test::scene_path("pile_20k.toml");
    auto wait_for = [](auto&& ready) {
        for (int i = 0; i < 1200 && !ready(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
        return ready();
    };
    auto killed_by = [](pid_t pid, int sig, int or_sig) {
        int status = 0;
        return waitpid(pid, &status, 0) == pid && WIFSIGNALED(status) &&
               (WTERMSIG(status) == sig || WTERMSIG(status) == or_sig);
    };

    const fs::path one = dir_ / "one";
    fs::create_directories(one);
    pid_t pid = spawn({"frame", pile, "--time", "9", "--out", (one / "a.png").string()});
    ASSERT_GT(pid, 0);
    ASSERT_TRUE(wait_for([&] { return !temporaries(one).empty(); }));
    ASSERT_EQ(kill(pid, SIGINT), 0);
    EXPECT_TRUE(killed_by(pid, SIGINT, SIGINT));
    EXPECT_TRUE(files(one).empty()) << files(one).front();

    const fs::path two = dir_ / "two";
    fs::create_directories(two);
    pid = spawn({"run", pile, "-q", "--out", (two / "frames").string(), "--state-csv", (two / "s.csv").string(),
                 "--summary-json", (two / "sum.json").string()});
    ASSERT_GT(pid, 0);
    ASSERT_TRUE(wait_for([&] { return files(two / "frames").size() >= 2; }));
    ASSERT_GE(temporaries(two).size(), 2u); // the CSV's and the summary's at least
    ASSERT_EQ(kill(pid, SIGINT), 0);
    ASSERT_EQ(kill(pid, SIGTERM), 0); // two of one signal sent at once may arrive as one
    EXPECT_TRUE(killed_by(pid, SIGINT, SIGTERM));
    EXPECT_EQ(temporaries(two), std::vector<std::string>{});
    EXPECT_EQ(files(two), std::vector<std::string>{"frames"});
    for (const std::string& name : files(two / "frames")) {
        std::vector<std::uint8_t> rgba;
        int w = 0, h = 0;
        std::string error;
        EXPECT_TRUE(vbx::read_png((two / "frames" / name).string(), rgba, w, h, error)) << name << ": " << error;
    }

    // ffmpeg's output too, under its temporary name until the run renames it (with ffmpeg
    // installed, as tools/install-deps.sh does).
    if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) return;
    const fs::path three = dir_ / "three";
    fs::create_directories(three);
    pid = spawn({"run", pile, "-q", "--video", (three / "v.mp4").string()});
    ASSERT_GT(pid, 0);
    ASSERT_TRUE(wait_for([&] { return !temporaries(three).empty(); }));
    std::this_thread::sleep_for(std::chrono::milliseconds(300)); // frames on their way to ffmpeg
    ASSERT_EQ(kill(pid, SIGINT), 0);
    ASSERT_EQ(kill(pid, SIGTERM), 0);
    EXPECT_TRUE(killed_by(pid, SIGINT, SIGTERM));
    EXPECT_TRUE(files(three).empty()) << files(three).front();
}

// Without ffmpeg on PATH, --video is refused before the run (exit 2) and no video appears.
TEST_F(Cli, VideoNeedsFfmpeg) {
    const Result r = run_with_env("PATH=/nonexistent", "run " + vbx::test::scene_path("drop.toml") +
                                                           " -q --duration 0.2 --video " + (dir_ / "v.mp4").string());
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("--video needs ffmpeg"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "v.mp4"));
}

// With the real ffmpeg (tools/install-deps.sh installs it), the video holds every frame the
// run writes: 0.2 s at 60 fps is frames 0–12, 13 frames of the scene's render size at 60 fps,
// as ffprobe decodes them.
TEST_F(Cli, VideoHoldsEveryFrame) {
    if (std::system("command -v ffprobe >/dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not installed";
    const fs::path video = dir_ / "v.mp4";
    const Result r = run("run " + vbx::test::scene_path("drop.toml") + " -q --duration 0.2 --video " + video.string());
    ASSERT_EQ(r.code, 0) << r.out;
    const Result probe = run_command("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                     "stream=nb_read_frames,width,height,r_frame_rate -of csv=p=0 " +
                                     video.string());
    ASSERT_EQ(probe.code, 0) << probe.out;
    EXPECT_EQ(probe.out, "800,800,60/1,13\n"); // drop.toml has no [render]: the default 800 × 800
}

// compare prints the table and writes side-by-side frames three panels wide; a scene Box2D
// cannot represent is refused with the reason and exit 2.
TEST_F(Cli, CompareTableFramesAndRefusal) {
    const fs::path out = dir_ / "cmp";
    const Result r = run("compare " + vbx::test::scene_path("drop.toml") + " --frames 10 --out " + out.string() +
                         " --json " + (dir_ / "cmp.json").string());
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("| | verletbox | Box2D 2.4.1 |"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("b2_linearSlop"), std::string::npos);
    EXPECT_NE(read(dir_ / "cmp.json").find("\"box2d\": {"), std::string::npos);
    ASSERT_EQ(files(out).size(), 11u);
    std::vector<std::uint8_t> rgba;
    int w = 0, h = 0;
    std::string error;
    ASSERT_TRUE(vbx::read_png((out / "frame_000010.png").string(), rgba, w, h, error)) << error;
    EXPECT_EQ(w, 3 * 800 + 2 * 2); // three panels and two 2-pixel dividers
    EXPECT_EQ(h, 800 + 24);        // under a label bar
    const Result refused = run("compare " + vbx::test::scene_path("pendulum_90.toml"));
    EXPECT_EQ(refused.code, 2);
    EXPECT_NE(refused.out.find("not comparable with Box2D: a pendulum scene"), std::string::npos) << refused.out;
}

TEST_F(Cli, BenchWithBox2dHasEngineColumnAndRatio) {
    const Result r = run("bench " + vbx::test::scene_path("galton.toml") + " --frames 3 --threads 1 --box2d");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(r.out.rfind("engine,scene,particles,threads,frames,", 0), 0u) << r.out;
    EXPECT_NE(r.out.find("\nverletbox,"), std::string::npos);
    EXPECT_NE(r.out.find("\nbox2d,"), std::string::npos);
    EXPECT_NE(r.out.find("\nratio: verletbox "), std::string::npos) << r.out;
    EXPECT_EQ(run("bench " + vbx::test::scene_path("pendulum_10.toml") + " --box2d").code, 2);
}

// diff: exit 0 when the counted pixels match (or within an allowance), 1 when they differ, 2 on
// an error, naming both sizes when they differ; --json has the documented keys.
TEST_F(Cli, DiffExitCodesJsonAndDiffImage) {
    const std::string scene = vbx::test::scene_path("drop.toml");
    const std::string a = (dir_ / "a.png").string(), b = (dir_ / "b.png").string(), small = (dir_ / "s.png").string();
    ASSERT_EQ(run("frame " + scene + " --time 0.5 --width 100 --height 200 --out " + a).code, 0);
    ASSERT_EQ(run("frame " + scene + " --time 0.6 --width 100 --height 200 --out " + b).code, 0);
    ASSERT_EQ(run("frame " + scene + " --time 0.5 --width 50 --height 100 --out " + small).code, 0);
    EXPECT_EQ(run("diff " + a + " " + a).code, 0);
    const Result differ = run("diff " + a + " " + b + " --json --diff-out " + (dir_ / "d.png").string());
    EXPECT_EQ(differ.code, 1) << differ.out;
    for (const char* key : {"\"mismatched\"", "\"ratio\"", "\"max_channel_delta\"", "\"psnr\""})
        EXPECT_NE(differ.out.find(key), std::string::npos) << key << " in " << differ.out;
    EXPECT_TRUE(fs::exists(dir_ / "d.png"));
    EXPECT_EQ(run("diff " + a + " " + b + " --max-diff-pixels 100000").code, 0);
    EXPECT_EQ(run("diff " + a + " " + b + " --max-diff-ratio 0.5").code, 0);
    const Result sizes = run("diff " + a + " " + small);
    EXPECT_EQ(sizes.code, 2);
    EXPECT_NE(sizes.out.find("is 100x200"), std::string::npos) << sizes.out;
    EXPECT_NE(sizes.out.find("is 50x100"), std::string::npos) << sizes.out;
    EXPECT_EQ(run("diff " + a + " /nonexistent.png").code, 2);
}

TEST_F(Cli, UsageErrorsExitTwo) {
    EXPECT_EQ(run("").code, 2);
    EXPECT_EQ(run("run").code, 2);
    EXPECT_EQ(run("run " + vbx::test::scene_path("spring.toml") + " --duration -1").code, 2);
    EXPECT_EQ(run("run /nonexistent.toml").code, 2);
    EXPECT_EQ(run("--help").code, 0);
}

// `report` needs gnuplot for its plots: without it on PATH the command says so, exits 1 and
// writes nothing; a missing reference scene is named (exit 2), again with nothing written.
TEST_F(Cli, ReportRefusesWithoutGnuplotOrScenes) {
    const fs::path out = dir_ / "report";
    const Result no_gnuplot = run_with_env(
        "PATH=/nonexistent", "report --quick --scenes " + std::string(VERLETBOX_SCENES_DIR) + " --out " + out.string());
    EXPECT_EQ(no_gnuplot.code, 1) << no_gnuplot.out;
    EXPECT_NE(no_gnuplot.out.find("gnuplot is not on PATH"), std::string::npos) << no_gnuplot.out;
    EXPECT_FALSE(fs::exists(out));

    const Result no_scenes = run("report --quick --scenes " + (dir_ / "none").string() + " --out " + out.string());
    EXPECT_EQ(no_scenes.code, 2) << no_scenes.out;
    EXPECT_NE(no_scenes.out.find("none/projectile.toml"), std::string::npos) << no_scenes.out;
    EXPECT_FALSE(fs::exists(out));
}

// --version names the version of the build and the commit it was built from.
TEST_F(Cli, VersionNamesVersionAndCommit) {
    const Result r = run("--version");
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("verletbox 0.2.0 (commit "), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("unknown)"), std::string::npos) << "built outside git? " << r.out;
}

// A mistyped command is named, with the closest one and the list, exit 2.
TEST_F(Cli, UnknownCommandNamesTheClosest) {
    for (const auto& [typed, meant] : {std::pair{"chek", "check"}, {"rnu", "run"}, {"golde", "golden"}}) {
        const Result r = run(std::string(typed) + " scenes/drop.toml");
        EXPECT_EQ(r.code, 2) << typed;
        EXPECT_NE(r.out.find("unknown command '" + std::string(typed) + "'; did you mean '" + meant + "'"),
                  std::string::npos)
            << r.out;
    }
}

// `bench ... > x.csv` is CSV: a header and rows of the same number of fields, the ratio and
// notes on stderr.
TEST_F(Cli, BenchStdoutIsOnlyCsv) {
    const std::string csv = (dir_ / "b.csv").string(), err = (dir_ / "b.err").string();
    const Result r = run_command(std::string(VERLETBOX_EXE) + " bench " + vbx::test::scene_path("galton.toml") +
                                 " --frames 5 --threads 1 --box2d > " + csv + " 2> " + err);
    ASSERT_EQ(r.code, 0);
    std::istringstream lines(read(csv));
    std::string line;
    std::vector<std::size_t> fields;
    while (std::getline(lines, line))
        fields.push_back(static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1);
    ASSERT_EQ(fields.size(), 3u) << read(csv); // header, verletbox, box2d
    for (std::size_t f : fields) EXPECT_EQ(f, fields[0]);
    EXPECT_EQ(read(csv).rfind("engine,scene,", 0), 0u);
    EXPECT_NE(read(err).find("ratio:"), std::string::npos);
}

// Without --scenes, report looks in ./scenes, then beside the binary (installed, or the source
// tree of a build folder); a binary with neither says to give --scenes, exit 2, before any work.
TEST_F(Cli, ReportWithoutScenesNamesTheFlag) {
    const fs::path lone = dir_ / "bin" / "verletbox";
    fs::create_directories(lone.parent_path());
    fs::copy_file(VERLETBOX_EXE, lone);
    const Result r = run_command("cd " + dir_.string() + " && " + lone.string() + " report --quick --out " +
                                 (dir_ / "rep").string() + " 2>&1");
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("give --scenes DIR"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "rep"));
}

} // namespace
