#include "core/io/npy.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "core/common/error.hpp"
#include "tests/fixtures/input_error.hpp"

namespace gv2r::core {
namespace {
namespace fs = std::filesystem;

fs::path out_path(const std::string& name) {
  fs::create_directories(GV2R_TEST_OUTPUT_DIR);
  return fs::path(GV2R_TEST_OUTPUT_DIR) / name;
}

TEST(Npy, RoundTripsFloat32AndFloat64) {
  NpyArray a{{2, 3, 2}, {}};
  for (int i = 0; i < 12; ++i) a.values.push_back(i * 0.5);
  for (bool f32 : {true, false}) {
    const auto path = out_path(f32 ? "a32.npy" : "a64.npy");
    write_npy(path, a, f32);
    const NpyArray b = read_npy(path);
    EXPECT_EQ(b.shape, a.shape);
    EXPECT_EQ(b.values, a.values);
  }
}

TEST(Npy, ReadsAHandWrittenNumpyHeader) {
  // Exactly what numpy 1.x writes for np.zeros((1, 2), np.float64) with one value set.
  const auto path = out_path("numpy.npy");
  std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (1, 2), }";
  header.append((64 - (10 + header.size() + 1) % 64) % 64, ' ');
  header += '\n';
  std::ofstream out(path, std::ios::binary);
  out.write("\x93NUMPY\x01\x00", 8);
  const char len[2] = {static_cast<char>(header.size()), 0};
  out.write(len, 2);
  out << header;
  const double values[2] = {1.25, -3.0};
  out.write(reinterpret_cast<const char*>(values), sizeof(values));
  out.close();
  const NpyArray a = read_npy(path);
  EXPECT_EQ(a.shape, (std::vector<int64_t>{1, 2}));
  EXPECT_EQ(a.values, (std::vector<double>{1.25, -3.0}));
}

// A version-1.0 file with header dictionary `dict` and `payload_bytes` zero bytes of data.
void write_raw_npy(const fs::path& path, const std::string& dict, size_t payload_bytes) {
  std::string header = dict;
  header.append((64 - (10 + header.size() + 1) % 64) % 64, ' ');
  header += '\n';
  std::ofstream out(path, std::ios::binary);
  out.write("\x93NUMPY\x01\x00", 8);
  const char len[2] = {static_cast<char>(header.size()), 0};
  out.write(len, 2);
  out << header << std::string(payload_bytes, '\0');
}

TEST(Npy, RejectsOtherDtypesOrderAndTruncation) {
  const auto path = out_path("bad.npy");
  write_raw_npy(path, "{'descr': '<i8', 'fortran_order': False, 'shape': (2,), }", 16);
  EXPECT_THROW(read_npy(path), InputError);
  write_raw_npy(path, "{'descr': '<f4', 'fortran_order': True, 'shape': (2, 2), }", 16);
  EXPECT_THROW(read_npy(path), InputError);
  write_raw_npy(path, "{'descr': '<f4', 'fortran_order': False, 'shape': (4, 4), }", 16);
  EXPECT_THROW(read_npy(path), InputError);
  EXPECT_THROW(read_npy(out_path("does-not-exist.npy")), InputError);
}

std::string shape_dict(const std::string& shape) {
  return "{'descr': '<f8', 'fortran_order': False, 'shape': (" + shape + "), }";
}

TEST(Npy, AShapeBeyondTheFileIsRefusedBeforeAllocating) {
  const auto path = out_path("huge-shape.npy");
  write_raw_npy(path, shape_dict("20000000, 17"), 136);
  ASSERT_EQ(fs::file_size(path), 264u);
  const auto start = std::chrono::steady_clock::now();
  const std::string message = fixtures::input_error_of([&] { read_npy(path); });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(message.find("huge-shape.npy: shape (20000000, 17) of float64 needs 2720000000 "
                         "bytes of data but the file holds 136"),
            std::string::npos)
      << message;
  EXPECT_LT(seconds, 0.5);  // nothing of the declared 2.7 GB was allocated and zeroed

  write_raw_npy(path, shape_dict("2, 17"), 2 * 17 * 8 + 8);  // longer than its shape
  EXPECT_NE(fixtures::input_error_of([&] { read_npy(path); }).find("longer than its shape says"),
            std::string::npos);
  write_raw_npy(path, shape_dict("2, 17"), 2 * 17 * 8);
  EXPECT_EQ(read_npy(path).shape, (std::vector<int64_t>{2, 17}));
}

TEST(Npy, NegativeNonNumericAndOverflowingDimensionsAreRefused) {
  const auto path = out_path("bad-shape.npy");
  for (const auto& [shape, token] : {std::pair<std::string, std::string>{"-1, 17", "-1"},
                                     {"+1, 17", "+1"},
                                     {"x, 17", "x"},
                                     {"1.5, 17", "1.5"},
                                     {"1, , 17", ""},
                                     {"99999999999999999999, 17", "99999999999999999999"}}) {
    write_raw_npy(path, shape_dict(shape), 17 * 8);
    const std::string message = fixtures::input_error_of([&] { read_npy(path); });
    EXPECT_NE(message.find("bad-shape.npy: shape (" + shape + ") has a dimension '" + token +
                           "' that is not a non-negative integer"),
              std::string::npos)
        << shape << ": " << message;
  }
  // Each dimension fits int64 but their product does not.
  write_raw_npy(path, shape_dict("4294967296, 4294967296"), 8);
  EXPECT_NE(fixtures::input_error_of([&] { read_npy(path); }).find("data size overflows"),
            std::string::npos);
  // A scalar and an empty array are valid.
  write_raw_npy(path, shape_dict(""), 8);
  EXPECT_EQ(read_npy(path).values.size(), 1u);
  write_raw_npy(path, shape_dict("0, 17"), 0);
  EXPECT_EQ(read_npy(path).shape, (std::vector<int64_t>{0, 17}));
}

TEST(Npy, ReadsNumpyBoolAndUint8) {
  // What numpy writes for np.array([[True, False, True]]) and the same as np.uint8.
  for (const auto& [descr, bytes, expected] :
       {std::tuple<std::string, std::string, std::vector<double>>{
            "|b1", std::string("\x01\x00\x01", 3), {1, 0, 1}},
        std::tuple<std::string, std::string, std::vector<double>>{
            "|u1", std::string("\x00\x07\xff", 3), {0, 7, 255}}}) {
    const auto path = out_path("small" + descr.substr(1) + ".npy");
    std::string header = "{'descr': '" + descr + "', 'fortran_order': False, 'shape': (1, 3), }";
    header.append((64 - (10 + header.size() + 1) % 64) % 64, ' ');
    header += '\n';
    std::ofstream out(path, std::ios::binary);
    out.write("\x93NUMPY\x01\x00", 8);
    const char len[2] = {static_cast<char>(header.size()), 0};
    out.write(len, 2);
    out << header << bytes;
    out.close();
    const NpyArray a = read_npy(path);
    EXPECT_EQ(a.shape, (std::vector<int64_t>{1, 3}));
    EXPECT_EQ(a.values, expected) << descr;
    EXPECT_EQ(a.dtype, descr == "|b1" ? NpyDtype::bool8 : NpyDtype::uint8);
  }
}

TEST(Npy, RoundTripsEveryDtypeAndReportsIt) {
  const NpyArray a{{2, 2}, {0, 1, 2, 255}};
  for (const NpyDtype dtype :
       {NpyDtype::float32, NpyDtype::float64, NpyDtype::bool8, NpyDtype::uint8}) {
    const auto path = out_path(std::string("dtype-") + npy_dtype_name(dtype) + ".npy");
    write_npy(path, a, dtype);
    const NpyArray b = read_npy(path);
    EXPECT_EQ(b.dtype, dtype);
    EXPECT_EQ(b.shape, a.shape);
    if (dtype == NpyDtype::bool8) {
      EXPECT_EQ(b.values, (std::vector<double>{0, 1, 1, 1}));
    } else {
      EXPECT_EQ(b.values, a.values) << npy_dtype_name(dtype);
    }
  }
  EXPECT_THROW(write_npy(out_path("bad-u1.npy"), NpyArray{{1}, {256}}, NpyDtype::uint8),
               std::invalid_argument);
  EXPECT_THROW(write_npy(out_path("bad-u1.npy"), NpyArray{{1}, {0.5}}, NpyDtype::uint8),
               std::invalid_argument);
}

TEST(Npy, TruncatedBoolDataIsAnError) {
  const auto path = out_path("short-bool.npy");
  std::string header = "{'descr': '|b1', 'fortran_order': False, 'shape': (4,), }";
  header.append((64 - (10 + header.size() + 1) % 64) % 64, ' ');
  header += '\n';
  std::ofstream out(path, std::ios::binary);
  out.write("\x93NUMPY\x01\x00", 8);
  const char len[2] = {static_cast<char>(header.size()), 0};
  out.write(len, 2);
  out << header << std::string("\x01\x00", 2);
  out.close();
  EXPECT_THROW(read_npy(path), InputError);
}

}  // namespace
}  // namespace gv2r::core
