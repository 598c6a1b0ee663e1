// WritePng (scene_render.h): librsvg renders the SVG into a cairo image surface.
#include <cairo.h>
#include <librsvg/rsvg.h>

#include <sim/scene_render.h>

namespace gf::sim {

core::Status WritePng(const std::string& svg, const std::filesystem::path& path) {
  GError* error = nullptr;
  RsvgHandle* handle =
      rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &error);
  if (handle == nullptr) {
    std::string message = error ? error->message : "unknown error";
    if (error) g_error_free(error);
    return core::Status::Error("cannot render the picture: " + message);
  }
  gdouble width = 0.0, height = 0.0;
  if (!rsvg_handle_get_intrinsic_size_in_pixels(handle, &width, &height)) {
    width = 720.0;
    height = 720.0;
  }
  cairo_surface_t* surface = cairo_image_surface_create(
      CAIRO_FORMAT_ARGB32, static_cast<int>(width), static_cast<int>(height));
  cairo_t* cr = cairo_create(surface);
  const RsvgRectangle viewport{0.0, 0.0, width, height};
  const bool rendered = rsvg_handle_render_document(handle, cr, &viewport, &error);
  cairo_destroy(cr);
  core::Status status = core::Status::Ok();
  if (!rendered) {
    status = core::Status::Error(std::string("cannot render the picture: ") +
                                 (error ? error->message : "unknown"));
    if (error) g_error_free(error);
  } else if (cairo_surface_write_to_png(surface, path.c_str()) != CAIRO_STATUS_SUCCESS) {
    status = core::Status::Error(path.string() + ": cannot write the PNG file");
  }
  cairo_surface_destroy(surface);
  g_object_unref(handle);
  return status;
}

}  // namespace gf::sim
