// Never lose a render: SIGINT/SIGTERM write the passes finished so far as a valid partial EXR and
// exit 130/143; --resume completes it bit-identically; checkpoints survive a kill -9.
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
#include <thread>

extern char** environ;

namespace lancer {
namespace {

/// Starts lancer with args (no shell); returns its pid.
pid_t start(const std::vector<std::string>& args) {
  std::vector<std::string> all = {LANCER_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  posix_spawn(&pid, LANCER_BINARY, &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// about 1.5 s on one thread, in passes of 16 spp
/// Waits (up to a minute) until path exists: the render has finished at least one pass.
bool wait_for_file(const std::string& path) {
  for (int i = 0; i < 6000 && !test::file_exists(path); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return test::file_exists(path);
}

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
    const int done = std::stoi(partial.metadata.at("lancer:spp_done"));
    EXPECT_GT(done, 0);
    EXPECT_LT(done, 128);
    ASSERT_EQ(wait_exit(start(with(slow, {"-o", out, "--resume"}))), 0);
    const Image resumed = read_image(out);
    EXPECT_EQ(resumed.metadata.count("lancer:partial"), 0u);
    EXPECT_EQ(resumed.pixels, full.pixels) << "signal " << sig;
  }
}

TEST(Interrupt, ASecondSignalExitsAtOnceAndCheckpointsSurviveAKill) {
  const std::string dir = test::temp_dir("interrupt2");
  const std::string out = dir + "/twice.exr";
  const pid_t pid = start(with(slow, {"-o", out, "--grace", "30"}));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(pid, SIGINT);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 130);
  // no broken file and no temporary left behind
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path() == out) EXPECT_NO_THROW(read_image(out));
    else ADD_FAILURE() << "left behind: " << e.path();
  }
  // checkpoints every 0.2 s, then kill -9: the last checkpoint resumes to the full image
  const std::string ck = dir + "/ck.exr";
  const pid_t p2 = start(with(slow, {"-o", ck, "--checkpoint", "0.01"}));
  ASSERT_TRUE(wait_for_file(ck));
  kill(p2, SIGKILL);
  wait_exit(p2);
  ASSERT_TRUE(test::file_exists(ck));
  EXPECT_EQ(read_image(ck).metadata.at("lancer:partial"), "1");
  ASSERT_EQ(wait_exit(start(with(slow, {"-o", ck, "--resume"}))), 0);
  ASSERT_EQ(wait_exit(start(with(slow, {"-o", dir + "/full.exr"}))), 0);
  EXPECT_EQ(read_image(ck).pixels, read_image(dir + "/full.exr").pixels);
}

}  // namespace
}  // namespace lancer
