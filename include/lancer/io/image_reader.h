// Reads images through OpenImageIO into float pixels with their channel names and metadata.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace lancer {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::string> channels;  // e.g. R, G, B
  std::vector<float> pixels;          // row-major from the top-left, channels interleaved
  std::map<std::string, std::string> metadata;  // every attribute, as text

  int channel_count() const { return int(channels.size()); }
  float at(int x, int y, int c) const { return pixels[(size_t(y) * width + x) * channels.size() + c]; }
};

/// Reads any format OpenImageIO reads (first subimage, full data window); throws UsageError
/// naming the file when it cannot be read.
Image read_image(const std::string& path);

}  // namespace lancer
