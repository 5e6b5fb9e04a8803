// `lancer merge PIECE.exr... -o FULL.exr`: assembles crops of one render, checking that they
// come from the same scene and settings and cover the image exactly once.
#include "app/commands.h"
#include "lancer/core/error.h"
#include "lancer/io/image_reader.h"
#include "lancer/io/image_writer.h"

#include <fmt/format.h>

#include <memory>

namespace lancer::app {
namespace {

// metadata that must agree between pieces (render time, crop and version may differ)
const char* const same_keys[] = {"lancer:scene_path", "lancer:scene_hash", "lancer:spp", "lancer:seed", "lancer:max_depth",
                                 "lancer:split_depth",
                                 "lancer:sampler", "lancer:filter", "lancer:filter_radius", "lancer:light_samples",
                                 "lancer:light_sampling", "lancer:ray_epsilon", "lancer:width", "lancer:height",
                                 "lancer:shutter"};

std::string meta(const Image& img, const std::string& key) {
  const auto it = img.metadata.find(key);
  return it == img.metadata.end() ? "(absent)" : it->second;
}

int run_merge(const std::vector<std::string>& pieces, const std::string& out) {
  check_output_path(out);
  if (image_kind_for(out) != ImageKind::Exr) throw UsageError(fmt::format("{}: merge writes EXR", out));
  std::vector<Image> images;
  images.reserve(pieces.size());
  for (const auto& p : pieces) images.push_back(read_image(p));
  const Image& first = images.front();
  const int w = first.full_width > 0 ? first.full_width : first.width, h = first.full_height > 0 ? first.full_height : first.height;
  for (size_t i = 0; i < images.size(); ++i) {
    const Image& im = images[i];
    const int iw = im.full_width > 0 ? im.full_width : im.width, ih = im.full_height > 0 ? im.full_height : im.height;
    if (iw != w || ih != h) throw SceneError(fmt::format("{}: full image {}x{}, {} has {}x{}", pieces[i], iw, ih, pieces[0], w, h));
    if (im.channels != first.channels) throw SceneError(fmt::format("{}: channels differ from {}", pieces[i], pieces[0]));
    for (const char* key : same_keys) {
      if (meta(im, key) != meta(first, key)) {
        throw SceneError(fmt::format("{}: {} is {}, but {} in {}", pieces[i], key, meta(im, key), meta(first, key), pieces[0]));
      }
    }
  }
  Image full = first;
  full.x = full.y = 0;
  full.width = w;
  full.height = h;
  full.full_width = full.full_height = 0;
  full.pixels.assign(size_t(w) * h * first.channels.size(), 0.0f);
  std::vector<int> owner(size_t(w) * h, -1);
  const size_t nc = first.channels.size();
  for (size_t i = 0; i < images.size(); ++i) {
    const Image& im = images[i];
    if (im.x < 0 || im.y < 0 || im.x + im.width > w || im.y + im.height > h) {
      throw SceneError(fmt::format("{}: data window outside the {}x{} image", pieces[i], w, h));
    }
    for (int y = 0; y < im.height; ++y) {
      for (int x = 0; x < im.width; ++x) {
        const size_t p = size_t(im.y + y) * w + size_t(im.x + x);
        if (owner[p] >= 0) {
          throw SceneError(fmt::format("{} and {} overlap at pixel ({}, {})", pieces[size_t(owner[p])], pieces[i], im.x + x, im.y + y));
        }
        owner[p] = int(i);
        for (size_t c = 0; c < nc; ++c) full.pixels[p * nc + c] = im.pixels[(size_t(y) * im.width + x) * nc + c];
      }
    }
  }
  for (size_t p = 0; p < owner.size(); ++p) {
    if (owner[p] < 0) {
      size_t missing = 0;
      for (int o : owner) missing += o < 0;
      throw SceneError(fmt::format("the pieces leave a gap: pixel ({}, {}) and {} others are in no piece", p % size_t(w), p / size_t(w),
                                   missing - 1));
    }
  }
  ImageMetadata metadata;
  for (const auto& [k, v] : first.metadata) {
    if (k.rfind("lancer:", 0) == 0 && k != "lancer:crop" && k != "lancer:render_time") metadata.push_back({k, v});
  }
  metadata.push_back({"lancer:crop", fmt::format("0,{},0,{}", w, h)});  // the whole frame: --resume can take it further
  metadata.push_back({"lancer:merged_pieces", int(images.size())});
  write_image(out, full, metadata, 0.0f);
  fmt::print("merged {} pieces into {} ({}x{})\n", images.size(), out, w, h);
  return 0;
}

}  // namespace

Command add_merge_command(CLI::App& app) {
  struct Args {
    std::vector<std::string> pieces;
    std::string out;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("merge", "Assemble the EXR crops of one render (--crop/--tile) into the full image");
  cmd->add_option("pieces", args->pieces, "EXR pieces")->required();
  cmd->add_option("-o,--output", args->out, "The full image (.exr)")->required();
  return [args] { return run_merge(args->pieces, args->out); };
}

}  // namespace lancer::app
