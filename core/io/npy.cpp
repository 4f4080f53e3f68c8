#include "core/io/npy.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <numeric>
#include <regex>
#include <stdexcept>
#include <string>

#include "core/common/error.hpp"

namespace gv2r::core {

int64_t NpyArray::size() const {
  return std::accumulate(shape.begin(), shape.end(), int64_t{1}, std::multiplies<int64_t>());
}

NpyArray read_npy(const std::filesystem::path& path) {
  const std::string what = path.string();
  std::ifstream in(path, std::ios::binary);
  require_input(in.good(), what + ": missing or unreadable");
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

  std::smatch m;
  require_input(std::regex_search(header, m, std::regex("'descr'\\s*:\\s*'([^']*)'")),
                what + ": header has no 'descr'");
  const std::string descr = m[1];
  // One-byte types have no byte order ('|'); numpy writes bool as '|b1' and uint8 as '|u1'.
  NpyDtype dtype;
  if (descr == "<f4" || descr == "=f4") {
    dtype = NpyDtype::float32;
  } else if (descr == "<f8" || descr == "=f8") {
    dtype = NpyDtype::float64;
  } else if (descr == "|b1" || descr == "<b1" || descr == "=b1" || descr == "?") {
    dtype = NpyDtype::bool8;
  } else if (descr == "|u1" || descr == "<u1" || descr == "=u1") {
    dtype = NpyDtype::uint8;
  } else {
    throw InputError(what + ": dtype '" + descr +
                     "' is not float32, float64 (little-endian), bool or uint8");
  }
  const size_t item = dtype == NpyDtype::float32 ? 4 : dtype == NpyDtype::float64 ? 8 : 1;
  require_input(std::regex_search(header, m, std::regex("'fortran_order'\\s*:\\s*(True|False)")),
                what + ": header has no 'fortran_order'");
  require_input(m[1] == "False", what + ": Fortran-ordered arrays are not supported (use C order)");
  require_input(std::regex_search(header, m, std::regex("'shape'\\s*:\\s*\\(([^)]*)\\)")),
                what + ": header has no 'shape'");
  NpyArray array;
  array.dtype = dtype;
  const std::string dims = m[1];
  const std::regex number("[0-9]+");
  for (auto it = std::sregex_iterator(dims.begin(), dims.end(), number);
       it != std::sregex_iterator(); ++it)
    array.shape.push_back(std::stoll(it->str()));

  const int64_t count = array.size();
  std::vector<char> raw(static_cast<size_t>(count) * item);
  in.read(raw.data(), static_cast<std::streamsize>(raw.size()));
  require_input(in.gcount() == static_cast<std::streamsize>(raw.size()),
                what + ": data shorter than its shape says");
  array.values.resize(static_cast<size_t>(count));
  for (int64_t i = 0; i < count; ++i) {
    double& value = array.values[static_cast<size_t>(i)];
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
        value = raw[static_cast<size_t>(i)] != 0 ? 1.0 : 0.0;
        break;
      case NpyDtype::uint8:
        value = static_cast<unsigned char>(raw[static_cast<size_t>(i)]);
        break;
    }
  }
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
