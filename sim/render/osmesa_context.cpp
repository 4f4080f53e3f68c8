#include "sim/render/osmesa_context.hpp"

#include <GL/osmesa.h>

#include <stdexcept>

namespace gv2r::sim {

OsMesaContext::OsMesaContext(int width, int height)
    : buffer_(static_cast<size_t>(width) * height * 4), width_(width), height_(height) {
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (context_ == nullptr) throw std::runtime_error("OSMesa: cannot create a context");
  make_current();
}

OsMesaContext::~OsMesaContext() {
  if (context_ != nullptr) OSMesaDestroyContext(context_);
}

void OsMesaContext::make_current() {
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("OSMesa: cannot make the context current");
}

}  // namespace gv2r::sim
