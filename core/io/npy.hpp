#pragma once
// NumPy .npy files (format versions 1-3) of little-endian float32/float64, bool or uint8 in C
// order: what CoTracker tracks/visibility and AnyGrasp/graspnetAPI grasp groups look like when
// saved with numpy.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace gv2r::core {

/// Element types read and written: numpy '<f4', '<f8', '|b1' (bool), '|u1' (uint8).
enum class NpyDtype { float32, float64, bool8, uint8 };
/// "float32" | "float64" | "bool" | "uint8" (for messages).
const char* npy_dtype_name(NpyDtype dtype);

struct NpyArray {
  std::vector<int64_t> shape;
  std::vector<double> values;          ///< C order, converted to double (bool -> 0/1)
  NpyDtype dtype = NpyDtype::float64;  ///< the file's element type (read_npy sets it)
  int64_t size() const;
};

/// Reads a .npy file. Throws InputError naming the file when it is missing, not
/// float32/float64/bool/uint8, Fortran-ordered or big-endian, when a dimension of its shape is
/// not a non-negative integer (a sign, a letter, beyond int64), or when the data size the shape
/// implies is not exactly the bytes after the header (checked before anything is allocated).
NpyArray read_npy(const std::filesystem::path& path);

/// Writes a little-endian C-order .npy (version 1.0) as float32 (`as_float32`) or float64.
void write_npy(const std::filesystem::path& path, const NpyArray& array, bool as_float32 = true);
/// Writes with an explicit element type: bool stores value != 0; uint8 requires every value
/// to be an integer in 0..255 (std::invalid_argument otherwise).
void write_npy(const std::filesystem::path& path, const NpyArray& array, NpyDtype dtype);

}  // namespace gv2r::core
