// Test scenes and process helpers.
#include "support/test_scenes.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace lancer::test {

Scene plane_with_point_light(float albedo, float intensity, const DVec3& light, const DVec3& eye, double half) {
  Scene s;
  Material m;
  m.name = "plane";
  m.albedo = Rgb(albedo);
  s.materials.push_back(m);
  const float h = float(half);
  s.meshes.push_back(make_quad_mesh(Vec3(-h, 0, h), Vec3(h, 0, h), Vec3(h, 0, -h), Vec3(-h, 0, -h)));
  Shape plane;
  plane.geometry = 0;
  plane.material = 0;
  s.shapes.push_back(plane);
  Light l;
  l.position = light;
  l.intensity = Rgb(intensity);
  s.lights.push_back(l);
  s.camera.position = eye;
  s.camera.look_at = DVec3(eye.x, 0.0, eye.z);
  s.camera.up = DVec3(0, 0, -1);
  return s;
}

RunResult run_lancer(const std::string& args, const std::string& env) {
  return run_shell((env.empty() ? "" : "env " + env + " ") + "LANCER " + args);
}

RunResult run_shell(const std::string& command) {
  RunResult r;
  std::string cmd = command;
  // the word LANCER, not LANCER_OIIO_MODULE and the like
  auto word_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (size_t at = cmd.find("LANCER"); at != std::string::npos; at = cmd.find("LANCER", at + 1)) {
    if ((at > 0 && word_char(cmd[at - 1])) || (at + 6 < cmd.size() && word_char(cmd[at + 6]))) continue;
    cmd.replace(at, 6, LANCER_BINARY);
  }
  cmd = "{ " + cmd + "; } 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("lancer-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

void write_file(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

bool file_exists(const std::string& path) { return std::filesystem::exists(path); }

}  // namespace lancer::test
