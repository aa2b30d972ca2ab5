// Strict readers for OBJ, OFF, PLY and STL, and the step from raw polygons to a TriMesh.
//
// Why libzome parses these formats itself instead of calling OpenMesh's readers: tried on
// broken files, OpenMesh 9 silently skips an OBJ vertex line holding "nan", reads "nan" in OFF
// and PLY as 0, returns an empty mesh for an OFF file with a '#' comment before the counts,
// reports success for garbage text, and drops faces it cannot add with only a console warning.
// Here every record is checked, and the first problem is thrown with the file and line.
#include "zome/openmesh_gcc_warning.hpp"  // first: silences a GCC 12 false positive in OpenMesh
#include "zome/mesh_io.hpp"


#include <algorithm>
#include <array>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include <OpenMesh/Core/System/omstream.hh>

#include "zome/error.hpp"

namespace zome {
namespace {

// ---------------------------------------------------------------------------------------------
// Small text helpers

[[noreturn]] void fail(const std::string& file, const std::string& what) { throw InputError(file + ": " + what); }

std::string lowerExtension(const std::string& path) {
  const size_t slash = path.find_last_of("/\\");
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = (char)std::tolower((unsigned char)c);
  return ext;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, std::string("cannot open file (") + std::strerror(errno) + ")");
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) fail(path, "read error");
  return content;
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

std::vector<std::string_view> splitWords(std::string_view line) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSpace(line[i])) ++i;
    const size_t start = i;
    while (i < line.size() && !isSpace(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

/// A printable excerpt of a token for error messages (binary garbage stays readable).
std::string quote(std::string_view token) {
  std::string s;
  for (char c : token.substr(0, 24)) s += (std::isprint((unsigned char)c) ? c : '?');
  if (token.size() > 24) s += "...";
  return "'" + s + "'";
}

/// Parses a whole token as a double ("nan" and "inf" are accepted: they are reported, not hidden).
bool parseDouble(std::string_view token, double& value) {
  if (token.empty()) return false;
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (*begin == '+') ++begin;  // from_chars does not accept a leading '+'
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) {  // overflow to ±inf or underflow to 0, like strtod
    value = std::strtod(std::string(token).c_str(), nullptr);
    return true;
  }
  return ec == std::errc() && ptr == end;
}

bool parseInteger(std::string_view token, long long& value) {
  if (token.empty()) return false;
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (*begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, value);
  return ec == std::errc() && ptr == end;
}

/// The content split into lines, with '#' comments removed when asked.
struct Line {
  size_t number;  // 1-based
  std::vector<std::string_view> words;
};

std::vector<Line> wordLines(const std::string& content, bool stripHashComments) {
  std::vector<Line> lines;
  size_t start = 0, number = 0;
  while (start <= content.size()) {
    size_t end = content.find('\n', start);
    if (end == std::string::npos) end = content.size();
    ++number;
    std::string_view line(content.data() + start, end - start);
    if (stripHashComments) {
      const size_t hash = line.find('#');
      if (hash != std::string_view::npos) line = line.substr(0, hash);
    }
    auto words = splitWords(line);
    if (!words.empty()) lines.push_back({number, std::move(words)});
    if (end == content.size()) break;
    start = end + 1;
  }
  return lines;
}

std::string at(size_t line) { return "line " + std::to_string(line) + ": "; }

void checkIndex(const std::string& file, long long index, size_t vertexCount, size_t face, const std::string& where) {
  if (index < 0 || (unsigned long long)index >= vertexCount)
    fail(file, where + "face " + std::to_string(face) + " refers to " +
                   (index == LLONG_MIN ? std::string("a vertex index beyond the 64-bit range") : "vertex " + std::to_string(index)) +
                   ", but the file has " +
                   std::to_string(vertexCount) + " vertices (indices 0.." + std::to_string((long long)vertexCount - 1) + ")");
}

// ---------------------------------------------------------------------------------------------
// OBJ

void readObj(const std::string& content, PolygonSoup& soup) {
  static const std::unordered_set<std::string_view> kIgnored = {
      "vt", "vn", "vp", "g", "o", "s", "usemtl", "mtllib", "l", "p", "mg", "cstype", "deg", "bmat", "step",
      "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "con", "bevel", "c_interp",
      "d_interp", "lod", "maplib", "usemap", "shadow_obj", "trace_obj", "ctech", "stech"};
  struct PendingIndex {
    long long index;
    size_t line;
  };
  std::vector<std::vector<PendingIndex>> faces;
  for (const Line& line : wordLines(content, true)) {
    const std::string_view kw = line.words[0];
    if (kw == "v") {
      if (line.words.size() < 4 || line.words.size() > 8)
        fail(soup.file, at(line.number) + "a vertex needs 3 coordinates ('v x y z'), got " +
                            std::to_string(line.words.size() - 1) + " values");
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k)
        if (!parseDouble(line.words[k + 1], p[k]))
          fail(soup.file, at(line.number) + "vertex coordinate " + quote(line.words[k + 1]) + " is not a number");
      for (size_t k = 4; k < line.words.size(); ++k) {  // optional w or r g b: must still be numbers
        double ignored;
        if (!parseDouble(line.words[k], ignored))
          fail(soup.file, at(line.number) + "vertex value " + quote(line.words[k]) + " is not a number");
      }
      soup.points.push_back(p);
    } else if (kw == "f" || kw == "fo") {
      if (line.words.size() < 4)
        fail(soup.file, at(line.number) + "a face needs at least 3 corners, got " + std::to_string(line.words.size() - 1));
      std::vector<PendingIndex> face;
      for (size_t k = 1; k < line.words.size(); ++k) {
        const std::string_view corner = line.words[k];
        const std::string_view vertex = corner.substr(0, corner.find('/'));
        long long index = 0;
        if (!parseInteger(vertex, index) || index == 0)
          fail(soup.file, at(line.number) + "face corner " + quote(corner) + " is not a vertex index (1-based or negative)");
        // Negative indices count back from the last vertex read so far.
        face.push_back({index < 0 ? (long long)soup.points.size() + index : index - 1, line.number});
      }
      faces.push_back(std::move(face));
    } else if (kIgnored.count(kw)) {
      continue;
    } else {
      fail(soup.file, at(line.number) + "unknown OBJ statement " + quote(kw) + " (is this an OBJ file?)");
    }
  }
  soup.faces.reserve(faces.size());
  for (size_t f = 0; f < faces.size(); ++f) {
    std::vector<int> face;
    for (const PendingIndex& c : faces[f]) {
      checkIndex(soup.file, c.index, soup.points.size(), f, at(c.line));
      face.push_back((int)c.index);
    }
    soup.faces.push_back(std::move(face));
  }
}

// ---------------------------------------------------------------------------------------------
// OFF (ascii). One vertex or face per line; extra values on a line (colours, normals, texture
// coordinates of COFF/NOFF/STOFF) are ignored. '#' starts a comment anywhere.

void readOff(const std::string& content, PolygonSoup& soup) {
  const std::vector<Line> lines = wordLines(content, true);
  if (lines.empty()) fail(soup.file, "empty file (no OFF header)");
  const std::string_view header = lines[0].words[0];
  const bool knownHeader = header == "OFF" || header == "COFF" || header == "NOFF" || header == "CNOFF" ||
                           header == "STOFF" || header == "STCOFF" || header == "STNOFF" || header == "STCNOFF";
  if (!knownHeader) {
    if (header.size() >= 3 && header.substr(header.size() - 3) == "OFF")
      fail(soup.file, at(lines[0].number) + "OFF variant " + quote(header) + " is not supported (only 3-D OFF, COFF, NOFF, STOFF)");
    fail(soup.file, at(lines[0].number) + "expected the OFF header, found " + quote(header));
  }
  // The counts may follow the keyword on the same line.
  std::vector<std::string_view> countWords(lines[0].words.begin() + 1, lines[0].words.end());
  size_t next = 1;
  if (!countWords.empty() && countWords[0] == "BINARY")
    fail(soup.file, "binary OFF is not supported (convert it to ascii OFF, PLY or STL)");
  size_t countLine = lines[0].number;
  if (countWords.empty()) {
    if (next >= lines.size()) fail(soup.file, "truncated: the OFF header has no vertex/face counts");
    countWords = lines[next].words;
    countLine = lines[next].number;
    ++next;
  }
  long long nv = 0, nf = 0, ne = 0;
  if (countWords.size() < 2 || !parseInteger(countWords[0], nv) || !parseInteger(countWords[1], nf) ||
      (countWords.size() > 2 && !parseInteger(countWords[2], ne)) || nv < 0 || nf < 0)
    fail(soup.file, at(countLine) + "expected the counts 'vertices faces edges', found " + quote(countWords.empty() ? "" : countWords[0]));
  if (nv > (long long)INT32_MAX || nf > (long long)INT32_MAX) fail(soup.file, at(countLine) + "vertex/face counts are too large");
  const size_t available = lines.size() - next;
  if ((unsigned long long)(nv + nf) > available)
    fail(soup.file, "truncated: the header announces " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                        " faces, but only " + std::to_string(available) + " records follow");
  soup.points.reserve((size_t)nv);
  for (long long i = 0; i < nv; ++i, ++next) {
    const Line& line = lines[next];
    if (line.words.size() < 3)
      fail(soup.file, at(line.number) + "vertex " + std::to_string(i) + " needs 3 coordinates, got " + std::to_string(line.words.size()));
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k)
      if (!parseDouble(line.words[k], p[k]))
        fail(soup.file, at(line.number) + "vertex " + std::to_string(i) + ": coordinate " + quote(line.words[k]) + " is not a number");
    soup.points.push_back(p);
  }
  soup.faces.reserve((size_t)nf);
  for (long long f = 0; f < nf; ++f, ++next) {
    const Line& line = lines[next];
    long long n = 0;
    if (!parseInteger(line.words[0], n))
      fail(soup.file, at(line.number) + "face " + std::to_string(f) + ": corner count " + quote(line.words[0]) + " is not an integer");
    if (n < 3) fail(soup.file, at(line.number) + "face " + std::to_string(f) + " has " + std::to_string(n) + " corners (at least 3 needed)");
    if ((long long)line.words.size() < n + 1)
      fail(soup.file, at(line.number) + "face " + std::to_string(f) + " announces " + std::to_string(n) + " corners but lists " +
                          std::to_string(line.words.size() - 1));
    std::vector<int> face((size_t)n);
    for (long long k = 0; k < n; ++k) {
      long long index = 0;
      if (!parseInteger(line.words[(size_t)k + 1], index))
        fail(soup.file, at(line.number) + "face " + std::to_string(f) + ": index " + quote(line.words[(size_t)k + 1]) + " is not an integer");
      checkIndex(soup.file, index, soup.points.size(), (size_t)f, at(line.number));
      face[(size_t)k] = (int)index;
    }
    soup.faces.push_back(std::move(face));
  }
}

// ---------------------------------------------------------------------------------------------
// PLY (ascii, binary little and big endian)

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool plyType(std::string_view name, PlyType& t) {
  static const std::pair<const char*, PlyType> kTypes[] = {
      {"char", PlyType::Int8},     {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},   {"uint8", PlyType::UInt8},
      {"short", PlyType::Int16},   {"int16", PlyType::Int16},     {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16},
      {"int", PlyType::Int32},     {"int32", PlyType::Int32},     {"uint", PlyType::UInt32},   {"uint32", PlyType::UInt32},
      {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64}, {"float64", PlyType::Float64}};
  for (const auto& [n, type] : kTypes)
    if (name == n) {
      t = type;
      return true;
    }
  return false;
}

size_t plySize(PlyType t) {
  switch (t) {
    case PlyType::Int8: case PlyType::UInt8: return 1;
    case PlyType::Int16: case PlyType::UInt16: return 2;
    case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 0;
}

bool plyIsInteger(PlyType t) { return t != PlyType::Float32 && t != PlyType::Float64; }

struct PlyProperty {
  std::string name;
  bool isList = false;
  PlyType countType = PlyType::UInt8;
  PlyType type = PlyType::Float32;
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

/// Reads the values of the body in order, ascii or binary.
class PlyBody {
public:
  PlyBody(const std::string& file, const std::string& content, size_t offset, int encoding)
      : file_(file), content_(content), pos_(offset), encoding_(encoding) {}

  double scalar(PlyType t, const char* what) {
    if (encoding_ == 0) {
      const std::string_view token = word(what);
      double v;
      if (!parseDouble(token, v)) fail(file_, std::string(what) + ": " + quote(token) + " is not a number");
      if (plyIsInteger(t) && (!std::isfinite(v) || v != std::floor(v)))
        fail(file_, std::string(what) + ": " + quote(token) + " is not an integer");
      return v;
    }
    const size_t n = plySize(t);
    if (pos_ + n > content_.size()) fail(file_, std::string("truncated binary data (while reading ") + what + ")");
    unsigned char bytes[8];
    std::memcpy(bytes, content_.data() + pos_, n);
    pos_ += n;
    if (encoding_ == 2) std::reverse(bytes, bytes + n);  // big endian → host (little endian, checked below)
    switch (t) {
      case PlyType::Int8: { int8_t v; std::memcpy(&v, bytes, 1); return v; }
      case PlyType::UInt8: { uint8_t v; std::memcpy(&v, bytes, 1); return v; }
      case PlyType::Int16: { int16_t v; std::memcpy(&v, bytes, 2); return v; }
      case PlyType::UInt16: { uint16_t v; std::memcpy(&v, bytes, 2); return v; }
      case PlyType::Int32: { int32_t v; std::memcpy(&v, bytes, 4); return v; }
      case PlyType::UInt32: { uint32_t v; std::memcpy(&v, bytes, 4); return v; }
      case PlyType::Float32: { float v; std::memcpy(&v, bytes, 4); return v; }
      case PlyType::Float64: { double v; std::memcpy(&v, bytes, 8); return v; }
    }
    return 0;
  }

private:
  std::string_view word(const char* what) {
    while (pos_ < content_.size() && isSpace(content_[pos_])) ++pos_;
    const size_t start = pos_;
    while (pos_ < content_.size() && !isSpace(content_[pos_])) ++pos_;
    if (pos_ == start) fail(file_, std::string("truncated ascii data (while reading ") + what + ")");
    return std::string_view(content_.data() + start, pos_ - start);
  }

  const std::string& file_;
  const std::string& content_;
  size_t pos_;
  int encoding_;  // 0 ascii, 1 little endian, 2 big endian
};

void readPly(const std::string& content, PolygonSoup& soup) {
  static_assert(sizeof(float) == 4 && sizeof(double) == 8, "IEEE floats expected");
  {
    const uint16_t probe = 1;
    unsigned char first;
    std::memcpy(&first, &probe, 1);
    if (first != 1) fail(soup.file, "PLY reading needs a little-endian host");
  }
  if (content.compare(0, 3, "ply") != 0 || content.size() < 4 || (content[3] != '\n' && content[3] != '\r'))
    fail(soup.file, "not a PLY file (it must start with the line 'ply')");
  const size_t endHeader = content.find("end_header");
  if (endHeader == std::string::npos) fail(soup.file, "truncated PLY header (no 'end_header')");
  size_t bodyStart = content.find('\n', endHeader);
  bodyStart = bodyStart == std::string::npos ? content.size() : bodyStart + 1;

  int encoding = -1;
  std::vector<PlyElement> elements;
  const std::string header = content.substr(0, endHeader);  // the lines' words point into it
  for (const Line& line : wordLines(header, false)) {
    const auto& w = line.words;
    if (line.number == 1) continue;  // "ply"
    if (w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "format") {
      if (w.size() < 2) fail(soup.file, at(line.number) + "incomplete 'format' line");
      if (w[1] == "ascii") encoding = 0;
      else if (w[1] == "binary_little_endian") encoding = 1;
      else if (w[1] == "binary_big_endian") encoding = 2;
      else fail(soup.file, at(line.number) + "unknown PLY format " + quote(w[1]));
    } else if (w[0] == "element") {
      long long count = 0;
      if (w.size() != 3 || !parseInteger(w[2], count) || count < 0)
        fail(soup.file, at(line.number) + "expected 'element NAME COUNT'");
      if (count > (long long)INT32_MAX) fail(soup.file, at(line.number) + "element count is too large");
      elements.push_back({std::string(w[1]), count, {}});
    } else if (w[0] == "property") {
      if (elements.empty()) fail(soup.file, at(line.number) + "property before any element");
      PlyProperty p;
      if (w.size() == 5 && w[1] == "list") {
        p.isList = true;
        if (!plyType(w[2], p.countType) || !plyType(w[3], p.type) || !plyIsInteger(p.countType))
          fail(soup.file, at(line.number) + "unknown list property types " + quote(w[2]) + " " + quote(w[3]));
        p.name = std::string(w[4]);
      } else if (w.size() == 3) {
        if (!plyType(w[1], p.type)) fail(soup.file, at(line.number) + "unknown property type " + quote(w[1]));
        p.name = std::string(w[2]);
      } else {
        fail(soup.file, at(line.number) + "malformed property line");
      }
      elements.back().properties.push_back(p);
    } else {
      fail(soup.file, at(line.number) + "unknown PLY header line " + quote(w[0]));
    }
  }
  if (encoding < 0) fail(soup.file, "PLY header has no 'format' line");
  soup.encoding = encoding == 0 ? "ascii" : (encoding == 1 ? "binary_little_endian" : "binary_big_endian");

  const PlyElement* vertexElement = nullptr;
  for (const auto& e : elements)
    if (e.name == "vertex") vertexElement = &e;
  if (!vertexElement) fail(soup.file, "PLY header has no 'vertex' element");
  int xyz[3] = {-1, -1, -1};
  for (size_t k = 0; k < vertexElement->properties.size(); ++k) {
    const auto& p = vertexElement->properties[k];
    for (int c = 0; c < 3; ++c)
      if (!p.isList && p.name == std::string(1, char('x' + c))) xyz[c] = (int)k;
  }
  for (int c = 0; c < 3; ++c)
    if (xyz[c] < 0) fail(soup.file, std::string("PLY vertex element has no '") + char('x' + c) + "' property");

  // Guard against absurd counts before reserving: every value needs at least one byte.
  PlyBody body(soup.file, content, bodyStart, encoding);
  const size_t bodyBytes = content.size() - bodyStart;
  for (const auto& e : elements) {
    const bool isVertex = &e == vertexElement;
    const bool isFace = e.name == "face";
    int indexProperty = -1;
    if (isFace)
      for (size_t k = 0; k < e.properties.size(); ++k)
        if (e.properties[k].isList && (e.properties[k].name == "vertex_indices" || e.properties[k].name == "vertex_index"))
          indexProperty = (int)k;
    if (isFace && indexProperty < 0) fail(soup.file, "PLY face element has no 'vertex_indices' list property");
    if ((unsigned long long)e.count > bodyBytes) fail(soup.file, "truncated: element '" + e.name + "' announces " + std::to_string(e.count) + " records");
    if (isVertex) soup.points.reserve((size_t)e.count);
    if (isFace) soup.faces.reserve((size_t)e.count);
    for (long long i = 0; i < e.count; ++i) {
      const std::string what = e.name + " " + std::to_string(i);
      Eigen::Vector3d p;
      std::vector<int> face;
      for (size_t k = 0; k < e.properties.size(); ++k) {
        const auto& prop = e.properties[k];
        if (!prop.isList) {
          const double v = body.scalar(prop.type, what.c_str());
          if (isVertex)
            for (int c = 0; c < 3; ++c)
              if ((int)k == xyz[c]) p[c] = v;
          continue;
        }
        const double n = body.scalar(prop.countType, what.c_str());
        if (n < 0) fail(soup.file, what + ": negative list length");
        if (n > (double)bodyBytes) fail(soup.file, what + ": list length " + std::to_string(n) + " is larger than the file");
        const bool indices = isFace && (int)k == indexProperty;
        if (indices) {
          if (n < 3) fail(soup.file, "face " + std::to_string(i) + " has " + std::to_string((long long)n) + " corners (at least 3 needed)");
          if (!plyIsInteger(prop.type)) fail(soup.file, "PLY face indices must have an integer type");
        }
        for (long long j = 0; j < (long long)n; ++j) {
          const double v = body.scalar(prop.type, what.c_str());
          if (indices) {
            // Range-check as a double first: casting a huge value to an integer is undefined.
            checkIndex(soup.file, v > -1e18 && v < 1e18 ? (long long)v : LLONG_MIN, vertexElement->count,
                       (size_t)i, "");
            face.push_back((int)v);
          }
        }
      }
      if (isVertex) soup.points.push_back(p);
      if (isFace) soup.faces.push_back(std::move(face));
    }
    // Vertices must come before faces for indices to be checked; PLY writers always do so.
    if (isFace && soup.points.size() != (size_t)vertexElement->count)
      fail(soup.file, "the PLY face element comes before the vertex element");
  }
}

// ---------------------------------------------------------------------------------------------
// STL (ascii and binary). Corners are welded on bit-identical coordinates (−0 = +0).

struct PointKey {
  std::array<uint64_t, 3> bits;
  bool operator==(const PointKey& o) const { return bits == o.bits; }
};
struct PointKeyHash {
  size_t operator()(const PointKey& k) const noexcept {
    return (size_t)(k.bits[0] * 0x9E3779B97F4A7C15ull ^ (k.bits[1] + 0x632BE59BD9B4E019ull) * 31 ^ k.bits[2]);
  }
};

class Welder {
public:
  explicit Welder(PolygonSoup& soup) : soup_(soup) {}
  int add(const Eigen::Vector3d& p) {
    PointKey key;
    for (int c = 0; c < 3; ++c) {
      const double v = p[c] + 0.0;  // turns −0 into +0
      std::memcpy(&key.bits[c], &v, 8);
    }
    auto [it, inserted] = map_.emplace(key, (int)soup_.points.size());
    if (inserted) soup_.points.push_back(p);
    return it->second;
  }

private:
  PolygonSoup& soup_;
  std::unordered_map<PointKey, int, PointKeyHash> map_;
};

void readStlBinary(const std::string& content, PolygonSoup& soup) {
  uint32_t n;
  std::memcpy(&n, content.data() + 80, 4);
  soup.encoding = "binary_little_endian";
  Welder weld(soup);
  soup.faces.reserve(n);
  for (uint32_t t = 0; t < n; ++t) {
    const char* rec = content.data() + 84 + 50 * (size_t)t;
    std::vector<int> face(3);
    for (int c = 0; c < 3; ++c) {
      float xyz[3];
      std::memcpy(xyz, rec + 12 + 12 * c, 12);
      face[c] = weld.add(Eigen::Vector3d(xyz[0], xyz[1], xyz[2]));
    }
    soup.faces.push_back(std::move(face));
  }
}

void readStlAscii(const std::string& content, PolygonSoup& soup) {
  const std::vector<Line> lines = wordLines(content, false);
  Welder weld(soup);
  size_t i = 0;
  auto expect = [&](std::initializer_list<const char*> words, size_t minExtra) -> const Line& {
    if (i >= lines.size()) fail(soup.file, std::string("truncated ascii STL (expected '") + *words.begin() + "')");
    const Line& line = lines[i++];
    size_t k = 0;
    for (const char* w : words) {
      if (k >= line.words.size() || line.words[k] != w)
        fail(soup.file, at(line.number) + "expected '" + w + "', found " + quote(k < line.words.size() ? line.words[k] : ""));
      ++k;
    }
    if (line.words.size() < k + minExtra) fail(soup.file, at(line.number) + "missing values after '" + *words.begin() + "'");
    return line;
  };
  while (i < lines.size()) {
    expect({"solid"}, 0);
    while (true) {
      if (i >= lines.size()) fail(soup.file, "truncated ascii STL (no 'endsolid')");
      if (lines[i].words[0] == "endsolid") {
        ++i;
        break;
      }
      const Line& facet = expect({"facet", "normal"}, 3);
      for (int c = 0; c < 3; ++c) {
        double v;
        if (!parseDouble(facet.words[2 + c], v))
          fail(soup.file, at(facet.number) + "normal component " + quote(facet.words[2 + c]) + " is not a number");
      }
      expect({"outer", "loop"}, 0);
      std::vector<int> face;
      for (int c = 0; c < 3; ++c) {
        const Line& vl = expect({"vertex"}, 3);
        Eigen::Vector3d p;
        for (int k = 0; k < 3; ++k)
          if (!parseDouble(vl.words[1 + k], p[k]))
            fail(soup.file, at(vl.number) + "vertex coordinate " + quote(vl.words[1 + k]) + " is not a number");
        face.push_back(weld.add(p));
      }
      expect({"endloop"}, 0);
      expect({"endfacet"}, 0);
      soup.faces.push_back(std::move(face));
    }
  }
}

void readStl(const std::string& content, PolygonSoup& soup) {
  if (content.size() >= 84) {
    uint32_t n;
    std::memcpy(&n, content.data() + 80, 4);
    if (84 + 50 * (uint64_t)n == content.size()) return readStlBinary(content, soup);
  }
  size_t first = 0;
  while (first < content.size() && isSpace(content[first])) ++first;
  // A binary STL may also start with "solid"; NUL bytes in its first records tell it apart.
  const bool hasNul = content.find('\0', 0) < std::min<size_t>(content.size(), 512);
  if (content.compare(first, 5, "solid") == 0 && !hasNul) return readStlAscii(content, soup);
  if (content.size() >= 84) {
    uint32_t n;
    std::memcpy(&n, content.data() + 80, 4);
    fail(soup.file, "binary STL announces " + std::to_string(n) + " triangles (" + std::to_string(84 + 50 * (uint64_t)n) +
                        " bytes) but the file has " + std::to_string(content.size()) + " bytes (truncated?)");
  }
  fail(soup.file, "not an STL file (too short for binary STL, and it does not start with 'solid')");
}

// ---------------------------------------------------------------------------------------------
// Triangulation of a polygon: ear clipping in the plane of its Newell normal (falls back to a
// fan when the polygon is not simple in that projection).

std::vector<std::array<int, 3>> triangulate(const std::vector<int>& face, const std::vector<Eigen::Vector3d>& points) {
  const size_t n = face.size();
  std::vector<std::array<int, 3>> out;
  if (n == 3) {
    out.push_back({face[0], face[1], face[2]});
    return out;
  }
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < n; ++k) normal += points[face[k]].cross(points[face[(k + 1) % n]]);
  int drop = 0;
  normal.cwiseAbs().maxCoeff(&drop);
  const int u = (drop + 1) % 3, v = (drop + 2) % 3;
  const double orient = normal[drop] >= 0 ? 1.0 : -1.0;  // keeps the polygon counter-clockwise in 2-D
  auto p2 = [&](int idx) { return Eigen::Vector2d(points[idx][u], points[idx][v]); };
  auto cross2 = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  };
  std::vector<int> ring(face);
  // Ear clipping costs O(n³) here; very large polygons (never seen in surface meshes) get a fan.
  constexpr size_t kMaxEarClipping = 256;
  while (ring.size() > 3 && n <= kMaxEarClipping) {
    bool clipped = false;
    for (size_t k = 0; k < ring.size() && !clipped; ++k) {
      const int a = ring[(k + ring.size() - 1) % ring.size()], b = ring[k], c = ring[(k + 1) % ring.size()];
      const Eigen::Vector2d pa = p2(a), pb = p2(b), pc = p2(c);
      if (orient * cross2(pa, pb, pc) <= 0) continue;  // reflex or straight corner
      bool empty = true;
      for (int q : ring) {
        if (q == a || q == b || q == c) continue;
        const Eigen::Vector2d pq = p2(q);
        if (orient * cross2(pa, pb, pq) >= 0 && orient * cross2(pb, pc, pq) >= 0 && orient * cross2(pc, pa, pq) >= 0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back({a, b, c});
      ring.erase(ring.begin() + (long)k);
      clipped = true;
    }
    if (!clipped) break;
  }
  if (ring.size() == 3) {
    out.push_back({ring[0], ring[1], ring[2]});
    return out;
  }
  out.clear();  // not simple in projection: fan from the first corner
  for (size_t k = 1; k + 1 < n; ++k) out.push_back({face[0], face[k], face[k + 1]});
  return out;
}

/// Silences OpenMesh's console streams while in scope (library code never prints).
class QuietOpenMesh {
public:
  QuietOpenMesh() : err_(omerr().is_enabled()), log_(omlog().is_enabled()), out_(omout().is_enabled()) {
    omerr().disable();
    omlog().disable();
    omout().disable();
  }
  ~QuietOpenMesh() {
    if (err_) omerr().enable();
    if (log_) omlog().enable();
    if (out_) omout().enable();
  }

private:
  bool err_, log_, out_;
};

std::string plural(size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

}  // namespace

PolygonSoup polygonSoup(const TriMesh& mesh) {
  PolygonSoup soup;
  soup.format = "mesh";
  soup.points.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    soup.points.emplace_back(p[0], p[1], p[2]);
  }
  soup.faces.reserve(mesh.n_faces());
  for (auto f : mesh.faces()) {
    std::vector<int> face;
    for (auto v : mesh.fv_range(f)) face.push_back(v.idx());
    soup.faces.push_back(std::move(face));
  }
  return soup;
}

PolygonSoup parsePolygonSoup(const std::string& content, const std::string& format, const std::string& name) {
  PolygonSoup soup;
  soup.file = name;
  soup.format = format;
  if (soup.format != "obj" && soup.format != "off" && soup.format != "ply" && soup.format != "stl")
    fail(name, "unsupported file type '" + (soup.format.empty() ? std::string("(none)") : "." + soup.format) +
                   "' (expected .obj, .off, .ply or .stl)");
  if (content.find_first_not_of(" \t\r\n") == std::string::npos) fail(name, "empty file");
  if (soup.format == "obj") readObj(content, soup);
  else if (soup.format == "off") readOff(content, soup);
  else if (soup.format == "ply") readPly(content, soup);
  else readStl(content, soup);
  if (soup.points.empty()) fail(name, "no vertices");
  if (soup.faces.empty()) fail(name, "no faces (" + plural(soup.points.size(), "vertex", "vertices") + " only)");
  if (soup.points.size() > (size_t)INT32_MAX) fail(name, "too many vertices");
  return soup;
}

PolygonSoup readPolygonSoup(const std::string& path) {
  const std::string format = lowerExtension(path);
  if (format != "obj" && format != "off" && format != "ply" && format != "stl")
    fail(path, "unsupported file type '" + (format.empty() ? std::string("(none)") : "." + format) +
                   "' (expected .obj, .off, .ply or .stl)");
  return parsePolygonSoup(readAll(path), format, path);
}

TriMesh surfaceFromPolygons(const PolygonSoup& soup, const ReadOptions& options, MeshReport* reportOut) {
  const MeshReport report = inspectPolygons(soup);
  if (reportOut) *reportOut = report;
  for (size_t i = 0; i < soup.points.size(); ++i) {
    const Eigen::Vector3d& p = soup.points[i];
    if (!p.allFinite()) {
      std::ostringstream s;
      s << "vertex " << i << " has a non-finite coordinate (" << p.x() << " " << p.y() << " " << p.z() << ")";
      if (report.nonFiniteCoordinates > 1) s << "; " << report.nonFiniteCoordinates << " vertices are affected";
      fail(soup.file, s.str());
    }
  }
  if (options.requireDisk) {
    const std::string problem = report.diskProblem();
    if (!problem.empty()) fail(soup.file, "not a usable disk: " + problem);
  }
  // Defects a manifold halfedge mesh cannot hold: refuse them here rather than let OpenMesh drop faces.
  if (report.nonManifoldEdges || report.nonManifoldVertices || report.inconsistentOrientation || report.duplicateFaces) {
    MeshReport onlyStructural = report;
    onlyStructural.degenerateFaces = 0;
    onlyStructural.isolatedVertices = 0;
    fail(soup.file, "cannot be stored as a manifold triangle mesh: " + onlyStructural.diskProblem());
  }
  TriMesh mesh;
  QuietOpenMesh quiet;
  mesh.reserve(soup.points.size(), soup.faces.size() * 3 / 2 + 3, soup.faces.size() * 2);
  for (const Eigen::Vector3d& p : soup.points) mesh.add_vertex(TriMesh::Point(p.x(), p.y(), p.z()));
  for (size_t f = 0; f < soup.faces.size(); ++f) {
    const std::vector<int>& face = soup.faces[f];
    std::vector<int> sorted(face);
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      fail(soup.file, "face " + std::to_string(f) + " uses a vertex twice");
    for (const auto& t : triangulate(face, soup.points)) {
      const TriMesh::FaceHandle fh =
          mesh.add_face(TriMesh::VertexHandle(t[0]), TriMesh::VertexHandle(t[1]), TriMesh::VertexHandle(t[2]));
      if (!fh.is_valid())
        fail(soup.file, "face " + std::to_string(f) + " cannot be added to a manifold triangle mesh (its triangulation "
                                                       "creates a non-manifold edge or vertex)");
    }
  }
  mesh.update_normals();
  return mesh;
}

TriMesh readSurface(const std::string& path, const ReadOptions& options, MeshReport* report) {
  return surfaceFromPolygons(readPolygonSoup(path), options, report);
}

}  // namespace zome
