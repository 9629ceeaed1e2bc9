// Reading the figure files as data, independently of the code that wrote
// them: PNG header, GIF block structure, SVG as XML.
#pragma once

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace gig::testing {

inline std::string ReadBinary(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct ImageSize {
  int width = 0, height = 0;
};

inline std::uint32_t BigEndian32(const std::string& b, std::size_t at) {
  return (std::uint32_t(std::uint8_t(b[at])) << 24) | (std::uint32_t(std::uint8_t(b[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(b[at + 2])) << 8) | std::uint32_t(std::uint8_t(b[at + 3]));
}

// A complete PNG: the signature, IHDR first, chunks that fit, IEND last.
inline ImageSize PngSize(const std::string& path) {
  const std::string b = ReadBinary(path);
  static const std::string kSignature("\x89PNG\r\n\x1a\n", 8);
  if (b.compare(0, 8, kSignature) != 0) throw std::runtime_error(path + ": no PNG signature");
  std::size_t at = 8;
  ImageSize size;
  bool first = true, end = false;
  while (at + 12 <= b.size()) {
    const std::uint32_t length = BigEndian32(b, at);
    const std::string type = b.substr(at + 4, 4);
    if (at + 12 + length > b.size()) throw std::runtime_error(path + ": chunk " + type + " cut short");
    if (first) {
      if (type != "IHDR" || length != 13) throw std::runtime_error(path + ": first chunk is not IHDR");
      size.width = static_cast<int>(BigEndian32(b, at + 8));
      size.height = static_cast<int>(BigEndian32(b, at + 12));
      first = false;
    }
    at += 12 + length;
    if (type == "IEND") {
      end = true;
      break;
    }
  }
  if (!end || at != b.size()) throw std::runtime_error(path + ": no IEND at the end");
  return size;
}

struct GifInfo {
  ImageSize screen;
  int frames = 0;  // image descriptors
};

// Walks a GIF's blocks (extensions and images, their data sub-blocks) to the trailer.
inline GifInfo ReadGif(const std::string& path) {
  const std::string b = ReadBinary(path);
  if (b.size() < 13 || (b.compare(0, 6, "GIF89a") != 0 && b.compare(0, 6, "GIF87a") != 0))
    throw std::runtime_error(path + ": no GIF header");
  auto u8 = [&](std::size_t at) {
    if (at >= b.size()) throw std::runtime_error(path + ": cut short");
    return static_cast<int>(std::uint8_t(b[at]));
  };
  GifInfo info;
  info.screen.width = u8(6) | (u8(7) << 8);
  info.screen.height = u8(8) | (u8(9) << 8);
  std::size_t at = 13;
  if (u8(10) & 0x80) at += 3u << ((u8(10) & 7) + 1);
  auto skip_sub_blocks = [&] {
    for (int n = u8(at++); n != 0; n = u8(at++)) at += n;
  };
  for (;;) {
    const int block = u8(at++);
    if (block == 0x3B) break;  // trailer
    if (block == 0x21) {       // extension: label, sub-blocks
      ++at;
      skip_sub_blocks();
    } else if (block == 0x2C) {  // image descriptor
      ++info.frames;
      const int flags = u8(at + 8);
      at += 9;
      if (flags & 0x80) at += 3u << ((flags & 7) + 1);
      ++at;  // LZW minimum code size
      skip_sub_blocks();
    } else {
      throw std::runtime_error(path + ": unknown block " + std::to_string(block));
    }
  }
  return info;
}

// One plot element of a gnuplot SVG (<g> with a <title>): its label and how
// many <path> (lines), <use> (point markers) and <polygon> (fills) it holds.
struct SvgElement {
  std::string label;
  int paths = 0, markers = 0, polygons = 0;
};

namespace detail {
inline void Count(const boost::property_tree::ptree& node, SvgElement& e) {
  for (const auto& [tag, child] : node) {
    if (tag == "path") ++e.paths;
    if (tag == "use") ++e.markers;
    if (tag == "polygon") ++e.polygons;
    if (tag != "<xmlattr>") Count(child, e);
  }
}
inline void Collect(const boost::property_tree::ptree& node, std::vector<SvgElement>& out) {
  for (const auto& [tag, child] : node) {
    if (tag == "g" && child.count("title")) {
      SvgElement e{child.get<std::string>("title"), 0, 0, 0};
      Count(child, e);
      out.push_back(e);
      continue;
    }
    if (tag != "<xmlattr>") Collect(child, out);
  }
}
}  // namespace detail

// Parses the file as XML (throws on malformed XML) and lists its plot elements.
inline std::vector<SvgElement> SvgElements(const std::string& path) {
  boost::property_tree::ptree tree;
  std::istringstream in(ReadBinary(path));
  boost::property_tree::read_xml(in, tree);
  if (!tree.count("svg")) throw std::runtime_error(path + ": no <svg> root");
  std::vector<SvgElement> out;
  detail::Collect(tree.get_child("svg"), out);
  return out;
}

inline std::map<std::string, SvgElement> ByLabel(const std::vector<SvgElement>& elements) {
  std::map<std::string, SvgElement> out;
  for (const auto& e : elements) out[e.label] = e;
  return out;
}

}  // namespace gig::testing
