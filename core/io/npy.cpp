#include "core/io/npy.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <numeric>
#include <regex>
#include <stdexcept>
#include <string>

#include "core/common/error.hpp"

namespace gv2r::core {

int64_t NpyArray::size() const {
  return std::accumulate(shape.begin(), shape.end(), int64_t{1}, std::multiplies<int64_t>());
}

namespace {

// Reads the magic, version and header dictionary text; leaves `in` at the first data byte.
std::string read_header_text(std::ifstream& in, const std::string& what) {
  char magic[6];
  in.read(magic, 6);
  require_input(in.good() && std::memcmp(magic, "\x93NUMPY", 6) == 0, what + ": not a .npy file");
  unsigned char version[2];
  in.read(reinterpret_cast<char*>(version), 2);
  uint32_t header_len = 0;
  if (version[0] == 1) {
    unsigned char b[2];
    in.read(reinterpret_cast<char*>(b), 2);
    header_len = b[0] | (b[1] << 8);
  } else {
    require_input(version[0] == 2 || version[0] == 3,
                  what + ": unsupported .npy version " + std::to_string(version[0]));
    unsigned char b[4];
    in.read(reinterpret_cast<char*>(b), 4);
    header_len = b[0] | (b[1] << 8) | (b[2] << 16) | (static_cast<uint32_t>(b[3]) << 24);
  }
  require_input(in.good() && header_len < (1u << 20), what + ": truncated header");
  std::string header(header_len, '\0');
  in.read(header.data(), header_len);
  require_input(in.good(), what + ": truncated header");
  return header;
}

// One-byte types have no byte order ('|'); numpy writes bool as '|b1' and uint8 as '|u1'.
NpyDtype parse_descr(const std::string& descr, const std::string& what) {
  if (descr == "<f4" || descr == "=f4") return NpyDtype::float32;
  if (descr == "<f8" || descr == "=f8") return NpyDtype::float64;
  if (descr == "|b1" || descr == "<b1" || descr == "=b1" || descr == "?") return NpyDtype::bool8;
  if (descr == "|u1" || descr == "<u1" || descr == "=u1") return NpyDtype::uint8;
  throw InputError(what + ": dtype '" + descr +
                   "' is not float32, float64 (little-endian), bool or uint8");
}

// The dimensions of a header's 'shape' tuple ("20, 17", "4," or "" for a scalar): each a
// non-negative decimal integer that fits int64; a sign, a letter or an overflow is refused.
std::vector<int64_t> parse_shape(const std::string& dims, const std::string& what) {
  std::vector<std::string> tokens(1);
  for (const char c : dims) {
    if (c == ',') {
      tokens.emplace_back();
    } else if (c != ' ' && c != '\t') {
      tokens.back() += c;
    }
  }
  if (tokens.size() > 1 && tokens.back().empty()) tokens.pop_back();  // "(4,)"
  std::vector<int64_t> shape;
  if (tokens.size() == 1 && tokens[0].empty()) return shape;  // "()"
  for (const std::string& token : tokens) {
    int64_t dim = -1;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), dim);
    require_input(!token.empty() && std::isdigit(static_cast<unsigned char>(token[0])) &&
                      ec == std::errc() && end == token.data() + token.size(),
                  what + ": shape (" + dims + ") has a dimension '" + token +
                      "' that is not a non-negative integer");
    shape.push_back(dim);
  }
  return shape;
}

// Bytes of data the shape implies; InputError when they overflow int64.
uint64_t data_size(const std::vector<int64_t>& shape, size_t item, const std::string& what) {
  const auto limit = static_cast<uint64_t>(std::numeric_limits<int64_t>::max());
  uint64_t bytes = item;
  for (const int64_t dim : shape) {
    const auto d = static_cast<uint64_t>(dim);
    require_input(d == 0 || bytes <= limit / d, what + ": the shape's data size overflows");
    bytes *= d;
  }
  return bytes;
}

// Requires the bytes from the stream's position to the file's end to be exactly `data_bytes`,
// before anything is allocated: a corrupted header must not ask for gigabytes.
void require_data_bytes(std::ifstream& in, uint64_t data_bytes, const std::string& shape_text,
                        NpyDtype dtype, const std::string& what) {
  const auto data_begin = in.tellg();
  in.seekg(0, std::ios::end);
  const auto file_end = in.tellg();
  in.seekg(data_begin);
  require_input(data_begin >= 0 && file_end >= data_begin && in.good(),
                what + ": cannot determine the data size");
  const auto remaining = static_cast<uint64_t>(file_end - data_begin);
  require_input(remaining == data_bytes,
                what + ": shape (" + shape_text + ") of " + npy_dtype_name(dtype) + " needs " +
                    std::to_string(data_bytes) + " bytes of data but the file holds " +
                    std::to_string(remaining) + " (data " +
                    (remaining < data_bytes ? "shorter" : "longer") + " than its shape says)");
}

void convert_values(const std::vector<char>& raw, NpyDtype dtype, std::vector<double>& values) {
  for (size_t i = 0; i < values.size(); ++i) {
    double& value = values[i];
    switch (dtype) {
      case NpyDtype::float32: {
        float f;
        std::memcpy(&f, raw.data() + i * 4, 4);
        value = f;
        break;
      }
      case NpyDtype::float64:
        std::memcpy(&value, raw.data() + i * 8, 8);
        break;
      case NpyDtype::bool8:
        value = raw[i] != 0 ? 1.0 : 0.0;
        break;
      case NpyDtype::uint8:
        value = static_cast<unsigned char>(raw[i]);
        break;
    }
  }
}

}  // namespace

NpyArray read_npy(const std::filesystem::path& path) {
  const std::string what = path.string();
  std::ifstream in(path, std::ios::binary);
  require_input(in.good(), what + ": missing or unreadable");
  const std::string header = read_header_text(in, what);

  std::smatch m;
  require_input(std::regex_search(header, m, std::regex("'descr'\\s*:\\s*'([^']*)'")),
                what + ": header has no 'descr'");
  NpyArray array;
  array.dtype = parse_descr(m[1], what);
  const size_t item = array.dtype == NpyDtype::float32   ? 4
                      : array.dtype == NpyDtype::float64 ? 8
                                                         : 1;
  require_input(std::regex_search(header, m, std::regex("'fortran_order'\\s*:\\s*(True|False)")),
                what + ": header has no 'fortran_order'");
  require_input(m[1] == "False", what + ": Fortran-ordered arrays are not supported (use C order)");
  require_input(std::regex_search(header, m, std::regex("'shape'\\s*:\\s*\\(([^)]*)\\)")),
                what + ": header has no 'shape'");
  const std::string shape_text = m[1];
  array.shape = parse_shape(shape_text, what);
  const uint64_t data_bytes = data_size(array.shape, item, what);
  require_data_bytes(in, data_bytes, shape_text, array.dtype, what);

  std::vector<char> raw(static_cast<size_t>(data_bytes));
  in.read(raw.data(), static_cast<std::streamsize>(raw.size()));
  require_input(in.gcount() == static_cast<std::streamsize>(raw.size()),
                what + ": data shorter than its shape says");
  array.values.resize(static_cast<size_t>(data_bytes / item));
  convert_values(raw, array.dtype, array.values);
  return array;
}

void write_npy(const std::filesystem::path& path, const NpyArray& array, bool as_float32) {
  write_npy(path, array, as_float32 ? NpyDtype::float32 : NpyDtype::float64);
}

void write_npy(const std::filesystem::path& path, const NpyArray& array, NpyDtype dtype) {
  const char* descr = dtype == NpyDtype::float32   ? "<f4"
                      : dtype == NpyDtype::float64 ? "<f8"
                      : dtype == NpyDtype::bool8   ? "|b1"
                                                   : "|u1";
  if (dtype == NpyDtype::uint8)
    for (double v : array.values)
      if (!(v >= 0 && v <= 255 && v == std::floor(v)))
        throw std::invalid_argument("write_npy: uint8 value out of range 0..255");
  std::string shape = "(";
  for (size_t i = 0; i < array.shape.size(); ++i)
    shape += std::to_string(array.shape[i]) +
             (array.shape.size() == 1 || i + 1 < array.shape.size() ? "," : "");
  shape += ")";
  std::string header =
      std::string("{'descr': '") + descr + "', 'fortran_order': False, 'shape': " + shape + ", }";
  // Pad so that magic(6)+version(2)+len(2)+header is a multiple of 64, ending in '\n'.
  const size_t total = 10 + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header += '\n';
  std::ofstream out(path, std::ios::binary);
  require_input(out.good(), path.string() + ": cannot write");
  out.write("\x93NUMPY\x01\x00", 8);
  const uint16_t len = static_cast<uint16_t>(header.size());
  const char len_bytes[2] = {static_cast<char>(len & 0xff), static_cast<char>(len >> 8)};
  out.write(len_bytes, 2);
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  for (double v : array.values) {
    switch (dtype) {
      case NpyDtype::float32: {
        const float f = static_cast<float>(v);
        out.write(reinterpret_cast<const char*>(&f), 4);
        break;
      }
      case NpyDtype::float64:
        out.write(reinterpret_cast<const char*>(&v), 8);
        break;
      case NpyDtype::bool8:
        out.put(v != 0 ? 1 : 0);
        break;
      case NpyDtype::uint8:
        out.put(static_cast<char>(static_cast<unsigned char>(v)));
        break;
    }
  }
}

const char* npy_dtype_name(NpyDtype dtype) {
  switch (dtype) {
    case NpyDtype::float32:
      return "float32";
    case NpyDtype::float64:
      return "float64";
    case NpyDtype::bool8:
      return "bool";
    case NpyDtype::uint8:
      return "uint8";
  }
  return "float64";
}

}  // namespace gv2r::core
