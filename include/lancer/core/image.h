// A float image with named channels and text metadata: what is read, compared and written.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace lancer {

struct Image {
  int width = 0;
  int height = 0;
  // data window origin and display (full) window size: a crop of a larger image
  int x = 0, y = 0;
  int full_width = 0, full_height = 0;          // 0 = same as width/height
  std::vector<std::string> channels;            // e.g. R, G, B, variance.R, ...
  std::vector<float> pixels;                    // row-major from the top-left, channels interleaved
  std::map<std::string, std::string> metadata;  // attributes as text (read side)

  int channel_count() const { return int(channels.size()); }
  float at(int x, int y, int c) const { return pixels[(size_t(y) * width + x) * channels.size() + c]; }
  float& at(int x, int y, int c) { return pixels[(size_t(y) * width + x) * channels.size() + c]; }
};

}  // namespace lancer
