// Never lose work (docs/RELIABILITY.md): a child process saves documents A and B in turn
// with saveKinema, as fast as it can, and is killed with SIGKILL at a random moment. Each
// time, the file on disk must load and be A or B (never a torn or empty file), and once it
// has existed it must never be missing. The temporary files killed saves leave behind are
// removed by the next save, so they never pile up.
//
// Kills: 1,000 by default (the count; about 12 s here), 10,000 with KINEMA_STRESS=1. Each round forks a child, waits until it
// reports a random number (0-3) of finished saves through a pipe, lets it run for a random part
// of one and a half save cycles more and kills it. Waiting on the child's own reports, not on a
// clock, is what makes both documents turn up on any machine: a kill delay taken from a cycle
// timed in the parent alone saw only A on a CI machine whose forked child saved more slowly.
// The seed is printed; KINEMA_SEED=<n> repeats a run.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <thread>

#include "io/kinema_file.h"
#include "model/edits.h"

namespace kinema {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

bool stress() { return std::getenv("KINEMA_STRESS") && std::string(std::getenv("KINEMA_STRESS")) == "1"; }

unsigned seedFromEnvironment()
{
    if (const char* s = std::getenv("KINEMA_SEED")) return static_cast<unsigned>(std::strtoul(s, nullptr, 0));
    return std::random_device{}();
}

// A document of `tracks` translation tracks with `keys` keys per curve: 30-60 KB of JSON,
// big enough that a kill can land inside the write, small enough to load 50 times quickly.
Document bigDocument(int tracks, int keys, double phase)
{
    Document doc;
    Scene scene;
    for (int i = 1; i <= tracks; ++i) {
        Node n;
        n.id = static_cast<NodeId>(i);
        n.name = "joint" + std::to_string(i);
        n.parent = i == 1 ? kNoNode : static_cast<NodeId>(i - 1);
        scene.nodes.push_back(n);
    }
    doc.scene = scene;
    Clip clip;
    clip.name = "take";
    clip.duration = (keys - 1) / 30.0;
    for (int i = 1; i <= tracks; ++i) {
        Track t = makeTrack(static_cast<NodeId>(i), TrackKind::Translation);
        for (std::size_t c = 0; c < 3; ++c) {
            Curve curve;
            for (int k = 0; k < keys; ++k) {
                Key key;
                key.time = k / 30.0;
                key.value = std::sin(phase + 0.1 * k + static_cast<double>(c) + i);
                key.interpolation = Interpolation::Linear;
                key.tangentMode = TangentMode::Linear;
                curve.keys.push_back(key);
            }
            t.curves[c] = curve;
        }
        clip.tracks.emplace_back(std::move(t));
    }
    return addClip(doc, clip);
}

std::size_t temporariesIn(const fs::path& dir)
{
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().rfind("doc.kinema.tmp-", 0) == 0) ++n;
    return n;
}

TEST(SaveKill, AKilledSaveLeavesTheOldDocumentOrTheNewOneNeverABrokenOne)
{
    const unsigned seed = seedFromEnvironment();
    const int kills = stress() ? 10000 : 1000;
    SCOPED_TRACE("seed " + std::to_string(seed) + " (KINEMA_SEED=" + std::to_string(seed) + " repeats this run), " +
                 std::to_string(kills) + " kills");
    std::mt19937 rng(seed);

    const Document a = bigDocument(8, 30, 0.0);  // two documents of different sizes, so a
    const Document b = bigDocument(8, 60, 1.0);  // file cut short or mixed cannot pass as one
    // What a load of each gives back, by the public reader (the saves are what is tested).
    const Document loadedA = parseKinema(toKinemaJson(a), "a.kinema");
    const Document loadedB = parseKinema(toKinemaJson(b), "b.kinema");
    ASSERT_FALSE(loadedA == loadedB);

    const fs::path dir = fs::path(::testing::TempDir()) / ("save_kill_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string path = (dir / "doc.kinema").string();

    // One save cycle (A then B) measured here sets the range of the kill delays: up to one
    // and a half cycles, so kills land before the first save, inside writes (fsync takes most
    // of a save), renames and serialising.
    const auto t0 = Clock::now();
    saveKinema(a, (dir / "probe.kinema").string());
    saveKinema(b, (dir / "probe.kinema").string());
    const auto cycle = std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - t0);
    fs::remove(dir / "probe.kinema");
    std::uniform_int_distribution<long> delay(0, 3 * cycle.count() / 2 + 1000);

    bool existed = false;
    int sawA = 0, sawB = 0, missing = 0, leftTemporary = 0;
    std::size_t mostTemporaries = 0;
    for (int round = 0; round < kills; ++round) {
        SCOPED_TRACE("kill " + std::to_string(round));
        int reports[2];
        ASSERT_EQ(::pipe(reports), 0) << "pipe failed";
        const pid_t child = ::fork();
        ASSERT_GE(child, 0) << "fork failed";
        if (child == 0) {
            ::close(reports[0]);
            try {
                for (;;) {
                    saveKinema(a, path);
                    if (::write(reports[1], "a", 1) != 1) break;
                    saveKinema(b, path);
                    if (::write(reports[1], "b", 1) != 1) break;
                }
            } catch (...) {
            }
            ::_exit(3);  // a save threw: the parent reports it
        }
        ::close(reports[1]);
        // Let the child finish 0-3 saves (so the file holds A or B, either way round), then
        // kill it at a random moment of the saves after those.
        const int finished = std::uniform_int_distribution<int>(0, 3)(rng);
        for (int n = 0; n < finished; ++n) {
            char c = 0;
            if (::read(reports[0], &c, 1) != 1) break;  // the child ended: the check below says so
        }
        std::this_thread::sleep_for(std::chrono::microseconds(delay(rng)));
        ::kill(child, SIGKILL);
        ::close(reports[0]);
        int status = 0;
        ASSERT_EQ(::waitpid(child, &status, 0), child);
        ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the saving child ended by itself: a save failed";

        const std::size_t temporaries = temporariesIn(dir);
        mostTemporaries = std::max(mostTemporaries, temporaries);
        if (temporaries > 0) ++leftTemporary;
        // The killed child's own, and at most one of the child before it (killed while it
        // was removing that one): never a pile.
        ASSERT_LE(temporaries, 2u) << "temporary files pile up";
        if (!fs::exists(path)) {
            ASSERT_FALSE(existed) << "the document disappeared";
            ++missing;
            continue;
        }
        existed = true;
        Document onDisk;
        try {
            onDisk = loadKinema(path);
        } catch (const std::exception& e) {
            FAIL() << "the file on disk does not load: " << e.what();
        }
        const bool isA = onDisk == loadedA, isB = onDisk == loadedB;
        ASSERT_TRUE(isA || isB) << "the file on disk is neither document";
        sawA += isA;
        sawB += isB;
    }
    // Kills after an odd or even number of finished saves saw both documents (each round
    // has about an even chance of either, so 1,000 rounds without a B means a broken save).
    EXPECT_GT(sawA, 0);
    EXPECT_GT(sawB, 0);
    // A save after all this leaves only the document: the last killed save's temporary goes.
    saveKinema(a, path);
    EXPECT_EQ(temporariesIn(dir), 0u);
    EXPECT_EQ(loadKinema(path), loadedA);
    std::printf("[ figures  ] %d kills (seed %u), save cycle %.1f ms: A %d, B %d, missing before the first save %d, "
                "a temporary left by the kill %d times (at most %zu at once)\n",
                kills, seed, static_cast<double>(cycle.count()) / 1000, sawA, sawB, missing, leftTemporary, mostTemporaries);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace kinema
