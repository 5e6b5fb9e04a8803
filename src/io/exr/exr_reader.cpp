// EXR input through OpenEXR, giving what OpenImageIO 2.4's EXR reader gives (channel order,
// windows, attribute names), so that callers see the same Image whichever library read it.
#include "io/exr/exr_io.h"

#include "lancer/core/error.h"

#include <ImfChannelList.h>
#include <ImfChromaticitiesAttribute.h>
#include <ImfCompressionAttribute.h>
#include <ImfDoubleAttribute.h>
#include <ImfFloatAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfIntAttribute.h>
#include <ImfMatrixAttribute.h>
#include <ImfRationalAttribute.h>
#include <ImfStringAttribute.h>
#include <ImfVecAttribute.h>
#include <ImfBoxAttribute.h>
#include <fmt/format.h>
#include <strings.h>

#include <algorithm>
#include <cstdio>
#include <map>

namespace lancer::exr {
namespace {

struct ChannelOrder {
  std::string name, layer, suffix;  // layer keeps its trailing '.', as in OpenImageIO's split_name
  int special = 10000;
};

int special_index(const std::string& suffix, bool xyz_layer) {
  // OpenImageIO's canonical order within a layer (exrinput.cpp, ChanNameHolder)
  static const char* const usual[] = {"R",  "Red", "G",  "Green", "B",  "Blue", "Y",  "real", "imag", "A", "Alpha",
                                      "AR", "RA",  "AG", "GA",    "AB", "BA",   "Z",  "Depth", "Zback", nullptr};
  static const char* const xyz[] = {"R",  "Red",   "G",  "Green", "B",  "Blue", "X",  "Y",     "Z",     "real", "imag",
                                    "A",  "Alpha", "AR", "RA",    "AG", "GA",   "AB", "BA",    "Depth", "Zback", nullptr};
  const char* const* names = xyz_layer ? xyz : usual;
  for (int i = 0; names[i] != nullptr; ++i)
    if (::strcasecmp(suffix.c_str(), names[i]) == 0) return i;
  return 10000;
}

std::vector<std::string> channels_in_oiio_order(const Imf::ChannelList& list) {
  std::vector<ChannelOrder> ch;
  for (auto it = list.begin(); it != list.end(); ++it) {
    ChannelOrder c;
    c.name = it.name();
    const size_t dot = c.name.find_last_of('.');
    c.layer = dot == std::string::npos ? "" : c.name.substr(0, dot + 1);
    c.suffix = dot == std::string::npos ? c.name : c.name.substr(dot + 1);
    ch.push_back(c);
  }
  std::sort(ch.begin(), ch.end(), [](const ChannelOrder& a, const ChannelOrder& b) { return a.layer < b.layer; });
  for (auto begin = ch.begin(); begin != ch.end();) {
    auto end = std::find_if(begin, ch.end(), [&](const ChannelOrder& c) { return c.layer != begin->layer; });
    auto has = [&](const char* s) {
      return std::any_of(begin, end, [&](const ChannelOrder& c) { return ::strcasecmp(c.suffix.c_str(), s) == 0; });
    };
    const bool xyz_layer = has("X") && (has("Y") || has("Z"));
    for (auto c = begin; c != end; ++c) c->special = special_index(c->suffix, xyz_layer);
    std::sort(begin, end, [](const ChannelOrder& a, const ChannelOrder& b) {
      return a.special != b.special ? a.special < b.special : a.suffix < b.suffix;
    });
    begin = end;
  }
  std::vector<std::string> names;
  for (const auto& c : ch) names.push_back(c.name);
  return names;
}

const char* compression_name(Imf::Compression c) {
  switch (c) {
    case Imf::NO_COMPRESSION: return "none";
    case Imf::RLE_COMPRESSION: return "rle";
    case Imf::ZIPS_COMPRESSION: return "zips";
    case Imf::ZIP_COMPRESSION: return "zip";
    case Imf::PIZ_COMPRESSION: return "piz";
    case Imf::PXR24_COMPRESSION: return "pxr24";
    case Imf::B44_COMPRESSION: return "b44";
    case Imf::B44A_COMPRESSION: return "b44a";
    case Imf::DWAA_COMPRESSION: return "dwaa";
    case Imf::DWAB_COMPRESSION: return "dwab";
    default: return nullptr;
  }
}

template <typename T>
std::string join(const T* v, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += fmt::format("{}{}", i ? ", " : "", v[i]);
  return s;
}

/// An attribute's value as text, as OpenImageIO's ParamValue::get_string lists values (", "
/// between them), except that floats print in full (round-trip) precision; "" when not kept.
std::string attribute_text(const Imf::Attribute& a) {
  const std::string type = a.typeName();
  if (type == "string") return static_cast<const Imf::StringAttribute&>(a).value();
  if (type == "int") return fmt::format("{}", static_cast<const Imf::IntAttribute&>(a).value());
  if (type == "float") return fmt::format("{}", static_cast<const Imf::FloatAttribute&>(a).value());
  if (type == "double") return fmt::format("{}", static_cast<const Imf::DoubleAttribute&>(a).value());
  if (type == "v2i") return join(&static_cast<const Imf::V2iAttribute&>(a).value().x, 2);
  if (type == "v2f") return join(&static_cast<const Imf::V2fAttribute&>(a).value().x, 2);
  if (type == "v2d") return join(&static_cast<const Imf::V2dAttribute&>(a).value().x, 2);
  if (type == "v3i") return join(&static_cast<const Imf::V3iAttribute&>(a).value().x, 3);
  if (type == "v3f") return join(&static_cast<const Imf::V3fAttribute&>(a).value().x, 3);
  if (type == "v3d") return join(&static_cast<const Imf::V3dAttribute&>(a).value().x, 3);
  if (type == "m33f") return join(&static_cast<const Imf::M33fAttribute&>(a).value()[0][0], 9);
  if (type == "m44f") return join(&static_cast<const Imf::M44fAttribute&>(a).value()[0][0], 16);
  if (type == "m33d") return join(&static_cast<const Imf::M33dAttribute&>(a).value()[0][0], 9);
  if (type == "m44d") return join(&static_cast<const Imf::M44dAttribute&>(a).value()[0][0], 16);
  if (type == "box2i") {
    const auto& b = static_cast<const Imf::Box2iAttribute&>(a).value();
    return fmt::format("{}, {}, {}, {}", b.min.x, b.min.y, b.max.x, b.max.y);
  }
  if (type == "box2f") {
    const auto& b = static_cast<const Imf::Box2fAttribute&>(a).value();
    return fmt::format("{}, {}, {}, {}", b.min.x, b.min.y, b.max.x, b.max.y);
  }
  if (type == "chromaticities") {
    const auto& c = static_cast<const Imf::ChromaticitiesAttribute&>(a).value();
    const float v[8] = {c.red.x, c.red.y, c.green.x, c.green.y, c.blue.x, c.blue.y, c.white.x, c.white.y};
    return join(v, 8);
  }
  if (type == "rational") {
    const auto& r = static_cast<const Imf::RationalAttribute&>(a).value();
    return fmt::format("{}/{}", r.n, r.d);
  }
  return "";
}

std::map<std::string, std::string> metadata_of(const Imf::Header& header) {
  // OpenImageIO's names for the EXR attributes it renames; "" = handled elsewhere or dropped
  static const std::map<std::string, std::string> renamed = {
      {"cameraTransform", "worldtocamera"}, {"capDate", "DateTime"}, {"comments", "ImageDescription"},
      {"owner", "Copyright"}, {"pixelAspectRatio", "PixelAspectRatio"}, {"xDensity", "XResolution"},
      {"expTime", "ExposureTime"}, {"aperture", "FNumber"}, {"chunkCount", "openexr:chunkCount"},
      {"maxSamplesPerPixel", "openexr:maxSamplesPerPixel"}, {"dwaCompressionLevel", "openexr:dwaCompressionLevel"},
      {"channels", ""}, {"compression", ""}, {"dataWindow", ""}, {"displayWindow", ""}, {"envmap", ""},
      {"tiledesc", ""}, {"tiles", ""}, {"type", ""}};
  std::map<std::string, std::string> out;
  if (const char* c = compression_name(header.compression())) out["compression"] = c;
  for (auto it = header.begin(); it != header.end(); ++it) {
    const auto r = renamed.find(it.name());
    const std::string name = r == renamed.end() ? it.name() : r->second;
    if (name.empty()) continue;
    std::string text = attribute_text(it.attribute());
    if (!text.empty()) out[name] = std::move(text);
  }
  return out;
}

}  // namespace

bool has_exr_magic(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return false;
  unsigned char magic[4] = {0, 0, 0, 0};
  const size_t n = std::fread(magic, 1, 4, f);
  std::fclose(f);
  return n == 4 && magic[0] == 0x76 && magic[1] == 0x2f && magic[2] == 0x31 && magic[3] == 0x01;
}

std::optional<Image> read_exr(const std::string& path) {
  use_all_cores();  // for Imf::InputFile (tiled files)
  try {
    Imf::InputFile file(path.c_str());
    const Imf::Header& header = file.header();
    if (header.hasType() && header.type().rfind("deep", 0) == 0) return std::nullopt;
    for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
      const Imf::Channel& c = it.channel();
      if (c.xSampling != 1 || c.ySampling != 1 || c.type == Imf::UINT) return std::nullopt;
    }
    const Imath::Box2i data = header.dataWindow(), display = header.displayWindow();
    Image img;
    img.x = data.min.x;
    img.y = data.min.y;
    img.width = data.max.x - data.min.x + 1;
    img.height = data.max.y - data.min.y + 1;
    img.full_width = display.max.x - display.min.x + 1;
    img.full_height = display.max.y - display.min.y + 1;
    img.channels = channels_in_oiio_order(header.channels());
    const size_t nc = img.channels.size();
    img.pixels.assign(size_t(img.width) * size_t(img.height) * nc, 0.0f);
    if (!decode_scanlines(path, img)) {
      Imf::FrameBuffer fb;
      for (size_t c = 0; c < nc; ++c) {
        fb.insert(img.channels[c], Imf::Slice::Make(Imf::FLOAT, img.pixels.data() + c, data, sizeof(float) * nc,
                                                    sizeof(float) * nc * size_t(img.width)));
      }
      file.setFrameBuffer(fb);
      file.readPixels(data.min.y, data.max.y);
    }
    img.metadata = metadata_of(header);
    return img;
  } catch (const std::exception& e) {
    throw UsageError(fmt::format("{}: cannot read image: {}", path, e.what()));
  }
}

}  // namespace lancer::exr
