// The lancer binary loads OpenImageIO (through its module) only when a file needs it, as the
// dynamic linker itself reports (LD_DEBUG=files), and says clearly when the module is missing.
// Environment maps go the same way: an EXR one needs no module, a PNG (or .hdr) one loads it.
#include "support/test_scenes.h"

#include <gtest/gtest.h>

namespace lancer {
namespace {

using test::run_lancer;

const std::string scenes = std::string(LANCER_SOURCE_DIR) + "/scenes/";
const std::string small = " --width 16 --height 16 --spp 1 --progress none";

/// Whether glibc reports loading OpenImageIO or lancer's module; the run must succeed, and
/// LD_DEBUG must be seen working (OpenEXR is always loaded), so a silent LD_DEBUG fails the test.
bool loads_oiio(const std::string& args) {
  const auto r = run_lancer(args, "LD_DEBUG=files");
  EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.output.substr(r.output.size() > 2000 ? r.output.size() - 2000 : 0);
  EXPECT_NE(r.output.find("file=libOpenEXR"), std::string::npos) << "no LD_DEBUG output for " << args;
  return r.output.find("libOpenImageIO") != std::string::npos || r.output.find("liblancer_oiio") != std::string::npos;
}

TEST(ImageModule, ExrOnlyProcessesNeverLoadOpenImageIo) {
  const std::string dir = test::temp_dir("module-exr");
  EXPECT_FALSE(loads_oiio("--version"));
  EXPECT_FALSE(loads_oiio("render" + small + " -o " + dir + "/a.exr"));
  EXPECT_FALSE(loads_oiio("render " + scenes + "cornell-gltf.gltf" + small + " --seed 2 -o " + dir + "/b.exr"));
  EXPECT_FALSE(loads_oiio("compare " + dir + "/a.exr " + dir + "/b.exr --max-rmse 10 --fail-percent 100"));
  EXPECT_FALSE(loads_oiio("merge " + dir + "/a.exr -o " + dir + "/m.exr"));
  EXPECT_FALSE(loads_oiio("render" + small + " --env " + dir + "/a.exr -o " + dir + "/e.exr"));
}

TEST(ImageModule, PngOutputAndTexturedGltfLoadIt) {
  const std::string dir = test::temp_dir("module-png");
  EXPECT_TRUE(loads_oiio("render" + small + " -o " + dir + "/a.png"));
  EXPECT_TRUE(loads_oiio("render " + scenes + "textured.gltf" + small + " -o " + dir + "/t.exr"));
  EXPECT_TRUE(loads_oiio("compare " + dir + "/a.png " + dir + "/a.png"));
  EXPECT_TRUE(loads_oiio("render" + small + " --env " + dir + "/a.png -o " + dir + "/e.exr"));
}

TEST(ImageModule, MissingModuleIsAClearErrorNamingTheFile) {
  const std::string dir = test::temp_dir("module-missing");
  const std::string missing = "LANCER_OIIO_MODULE=" + dir + "/no/liblancer_oiio.so";
  // a PNG output fails before the render, with no file written
  auto r = run_lancer("render" + small + " -o " + dir + "/a.png", missing);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("error: " + dir + "/a.png: this format needs lancer's OpenImageIO module"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(dir + "/no/liblancer_oiio.so: no such file"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("spp, load+build"), std::string::npos) << "rendered before failing";
  EXPECT_FALSE(test::file_exists(dir + "/a.png"));
  // glTF textures name the image
  r = run_lancer("render " + scenes + "textured.gltf" + small + " -o " + dir + "/t.exr", missing);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("textured.gltf: images["), std::string::npos) << r.output;
  EXPECT_FALSE(test::file_exists(dir + "/t.exr"));
  // EXR needs no module
  r = run_lancer("render" + small + " -o " + dir + "/a.exr", missing);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  test::write_file(dir + "/p.png", "\x89PNG\r\n\x1a\n");
  r = run_lancer("compare " + dir + "/a.exr " + dir + "/p.png", missing);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("error: " + dir + "/p.png: this format needs"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace lancer
