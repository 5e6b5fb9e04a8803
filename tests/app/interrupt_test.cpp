// Never lose a render, with real processes and real signals: SIGINT/SIGTERM, `timeout`, and a
// process-group kill (the signal delivered twice) write the passes finished so far as a valid
// partial EXR and exit 130/143; --resume completes it bit-identically (the reference is the
// straight render: an invariance); a later second signal exits at once; checkpoints survive a kill -9.
#include "lancer/io/image_reader.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace lancer {
namespace {

/// Starts lancer with args (no shell), stderr to `log` (or /dev/null), in its own process group
/// when asked (as `timeout`, shells and job runners start their children); returns its pid.
pid_t start(const std::vector<std::string>& args, const std::string& log = "/dev/null", bool own_group = false) {
  std::vector<std::string> all = {LANCER_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  if (own_group) {
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attr, 0);
  }
  pid_t pid = -1;
  posix_spawn(&pid, LANCER_BINARY, &fa, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Waits (up to a minute) until path exists: the render has finished at least one pass.
bool wait_for_file(const std::string& path) {
  for (int i = 0; i < 6000 && !test::file_exists(path); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return test::file_exists(path);
}

int spp_done(const Image& img) { return std::stoi(img.metadata.at("lancer:spp_done")); }

const std::vector<std::string> base = {"render", "--width", "160", "--height", "160", "--threads", "1"};
const std::vector<std::string> slow = {"render", "--width", "160", "--height", "160", "--spp", "128", "--threads", "1"};

std::vector<std::string> with(std::vector<std::string> a, std::initializer_list<std::string> more) {
  a.insert(a.end(), more);
  return a;
}

TEST(Interrupt, SignalsWritePartialImagesThatResumeBitIdentically) {
  const std::string dir = test::temp_dir("interrupt");
  ASSERT_EQ(wait_exit(start(with(slow, {"-o", dir + "/full.exr"}))), 0);
  const Image full = read_image(dir + "/full.exr");
  for (int sig : {SIGINT, SIGTERM}) {
    const std::string out = dir + "/part" + std::to_string(sig) + ".exr";
    // frequent checkpoints tell when a pass is done: then interrupt
    const pid_t pid = start(with(slow, {"-o", out, "--checkpoint", "0.01"}));
    ASSERT_TRUE(wait_for_file(out));
    kill(pid, sig);
    EXPECT_EQ(wait_exit(pid), 128 + sig);
    const Image partial = read_image(out);
    EXPECT_EQ(partial.metadata.at("lancer:partial"), "1");
    EXPECT_GT(spp_done(partial), 0);
    EXPECT_LT(spp_done(partial), 128);
    ASSERT_EQ(wait_exit(start(with(slow, {"-o", out, "--resume"}))), 0);
    const Image resumed = read_image(out);
    EXPECT_EQ(resumed.metadata.count("lancer:partial"), 0u);
    EXPECT_EQ(resumed.pixels, full.pixels) << "signal " << sig;
  }
}

TEST(Interrupt, TimeoutKeepsAPartialImageOfAHugeRender) {
  if (std::system("command -v timeout > /dev/null 2>&1") != 0) GTEST_SKIP() << "no timeout(1)";
  const std::string dir = test::temp_dir("timeout");
  // 100000 spp: without passes that start small, nothing would be finished after 4 seconds;
  // timeout signals the process and its group, and the second copy must not count as "exit now"
  const std::string out = dir + "/huge.exr";
  auto r = test::run_shell("timeout 4 LANCER render --spp 100000 --width 96 --height 96 --threads 1 -o " + out);
  EXPECT_EQ(r.exit_code, 124) << r.output;  // timeout's own code for "timed out"
  EXPECT_NE(r.output.find("interrupted: "), std::string::npos) << r.output;
  ASSERT_TRUE(test::file_exists(out)) << r.output;
  const Image partial = read_image(out);
  EXPECT_EQ(partial.metadata.at("lancer:partial"), "1");
  EXPECT_GT(spp_done(partial), 0);
  EXPECT_EQ(partial.width, 96);
  // --preserve-status passes lancer's own code through: 128 + SIGTERM
  r = test::run_shell("timeout --preserve-status 4 LANCER render --spp 100000 --width 96 --height 96 --threads 1 -o " + out);
  EXPECT_EQ(r.exit_code, 143) << r.output;
  EXPECT_EQ(read_image(out).metadata.at("lancer:partial"), "1");
}

TEST(Interrupt, AProcessGroupKillIsOneStopAndKeepsTheWorkDone) {
  const std::string dir = test::temp_dir("pgroup");
  const std::string out = dir + "/g.exr", log = dir + "/g.log";
  const std::vector<std::string> args = {"render", "--width", "128", "--height", "128", "--threads", "1", "--sampler", "sobol"};
  const pid_t pid = start(with(args, {"--spp", "100000", "-o", out, "--checkpoint", "0.01"}), log, true);
  ASSERT_TRUE(wait_for_file(out));
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const int done_a_second_before = spp_done(read_image(out));
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  // what `timeout`, `kill -- -PGID` from a shell, and job runners do: the process, then its group
  kill(pid, SIGTERM);
  kill(-pid, SIGTERM);
  EXPECT_EQ(wait_exit(pid), 143);
  const std::string messages = read_text(log);
  EXPECT_NE(messages.find("interrupted: "), std::string::npos) << messages;
  const Image partial = read_image(out);
  EXPECT_EQ(partial.metadata.at("lancer:partial"), "1");
  EXPECT_GE(spp_done(partial), done_a_second_before);  // nothing finished a second before the stop is lost
  EXPECT_GT(spp_done(partial), 0);
  // --resume to a target just above it takes 3 more samples (sobol samples do not depend on the spp)
  const int done = spp_done(partial);
  ASSERT_EQ(wait_exit(start(with(args, {"--spp", std::to_string(done + 3), "-o", out, "--resume"}))), 0);
  ASSERT_EQ(wait_exit(start(with(args, {"--spp", std::to_string(done + 3), "-o", dir + "/straight.exr"}))), 0);
  EXPECT_EQ(read_image(out).pixels, read_image(dir + "/straight.exr").pixels);
}

TEST(Interrupt, ProgressJsonReportsTheRealFractionWhenStopped) {
  const std::string dir = test::temp_dir("progress");
  const std::string out = dir + "/p.exr", log = dir + "/p.log";
  const pid_t pid = start(with(base, {"--spp", "5000", "-o", out, "--checkpoint", "0.01", "--progress", "json"}), log);
  ASSERT_TRUE(wait_for_file(out));
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 130);
  const std::string text = read_text(log);
  const size_t at = text.rfind("{\"progress\": ");
  ASSERT_NE(at, std::string::npos) << text;
  const std::string last = text.substr(at);
  EXPECT_NE(last.find("\"interrupted\": true"), std::string::npos) << last;
  const double fraction = std::stod(last.substr(13));
  const int done = spp_done(read_image(out));
  EXPECT_NEAR(fraction, done / 5000.0, 1e-6) << last;
  EXPECT_LT(fraction, 1.0);
  EXPECT_EQ(text.find("\"progress\": 1.0"), std::string::npos) << text;
}

TEST(Interrupt, TheSameSignalTwiceIsOneStopAndALaterOneExitsAtOnce) {
  const std::string dir = test::temp_dir("interrupt2");
  // twice within the window: one stop, the partial is written
  const std::string once = dir + "/once.exr", log = dir + "/once.log";
  pid_t pid = start(with(base, {"--spp", "100000", "-o", once, "--checkpoint", "0.01"}), log);
  ASSERT_TRUE(wait_for_file(once));
  kill(pid, SIGINT);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 130);
  EXPECT_NE(read_text(log).find("interrupted: "), std::string::npos) << read_text(log);
  // a second signal more than a second later: exit at once, no broken file and no temporary
  // left (a 2048x2048 pass takes seconds, so the second signal comes while it runs)
  const std::string twice = dir + "/twice.exr";
  pid = start({"render", "--width", "2048", "--height", "2048", "--spp", "1000", "--threads", "1", "--grace", "30", "-o", twice});
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGINT);
  std::this_thread::sleep_for(std::chrono::milliseconds(1300));
  const auto second = std::chrono::steady_clock::now();
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 130);
  EXPECT_LT(std::chrono::steady_clock::now() - second, std::chrono::seconds(5));
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path() == twice || e.path() == once) EXPECT_NO_THROW(read_image(e.path().string()));
    else if (e.path().extension() != ".log") ADD_FAILURE() << "left behind: " << e.path();
  }
}

TEST(Interrupt, AnAbandonedPassIsDroppedAndCheckpointsSurviveAKill) {
  const std::string dir = test::temp_dir("interrupt3");
  ASSERT_EQ(wait_exit(start(with(slow, {"-o", dir + "/full.exr"}))), 0);
  const Image full = read_image(dir + "/full.exr");
  // --grace 0: the pass running at the signal is dropped at once; the film goes back to the
  // passes before it, so the resumed image is still the straight one
  const std::string now = dir + "/now.exr";
  const pid_t p1 = start(with(slow, {"-o", now, "--checkpoint", "0.01", "--grace", "0"}));
  ASSERT_TRUE(wait_for_file(now));
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  kill(p1, SIGTERM);
  EXPECT_EQ(wait_exit(p1), 143);
  EXPECT_EQ(read_image(now).metadata.at("lancer:partial"), "1");
  ASSERT_EQ(wait_exit(start(with(slow, {"-o", now, "--resume"}))), 0);
  EXPECT_EQ(read_image(now).pixels, full.pixels);
  // checkpoints, then kill -9: the last checkpoint resumes to the full image
  const std::string ck = dir + "/ck.exr";
  const pid_t p2 = start(with(slow, {"-o", ck, "--checkpoint", "0.01"}));
  ASSERT_TRUE(wait_for_file(ck));
  kill(p2, SIGKILL);
  wait_exit(p2);
  ASSERT_TRUE(test::file_exists(ck));
  EXPECT_EQ(read_image(ck).metadata.at("lancer:partial"), "1");
  ASSERT_EQ(wait_exit(start(with(slow, {"-o", ck, "--resume"}))), 0);
  EXPECT_EQ(read_image(ck).pixels, full.pixels);
}

}  // namespace
}  // namespace lancer
