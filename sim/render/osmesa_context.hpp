#pragma once
// A headless OpenGL context through OSMesa (software rendering, no display, no GPU).

#include <memory>
#include <vector>

struct osmesa_context;

namespace gv2r::sim {

class OsMesaContext {
 public:
  /// Creates an RGBA context with a 24-bit depth and 8-bit stencil buffer and a default
  /// framebuffer of width x height. Throws std::runtime_error when OSMesa fails.
  OsMesaContext(int width, int height);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  /// Binds the context to the calling thread. Throws std::runtime_error on failure.
  void make_current();

 private:
  osmesa_context* context_ = nullptr;
  std::vector<unsigned char> buffer_;
  int width_, height_;
};

}  // namespace gv2r::sim
