#pragma once
// The interface of libvfd_images_oiio.so, the plugin that reads and writes
// TIFF and OpenEXR through OpenImageIO. OpenImageIO and its ~250 shared
// libraries are loaded only when a TIFF or EXR file is read or written
// (image_io.cpp), so nothing else pays for them. Internal to vfd_images: both
// sides are built from this header by the same build.
//
// The plugin only talks to OpenImageIO; every check, channel mapping and
// message is made by image_io.cpp. Errors come back as OpenImageIO's text.
#include <memory>
#include <string>
#include <vector>

namespace vfd::oiio_plugin {

enum class SampleType { U8, U16, Half, Float, Other };

/// What OpenImageIO reports about a file's first subimage.
struct Header {
  int width = 0, height = 0, depth = 0, channels = 0;
  std::vector<std::string> channel_names;
  int alpha_channel = -1;
  SampleType type = SampleType::Other;
  std::string color_space;  ///< the "oiio:ColorSpace" attribute
  std::string format;       ///< ImageInput::format_name(): "tiff", "openexr", "png", ...
};

/// An open file.
class Reader {
 public:
  virtual ~Reader() = default;
  virtual const Header& header() const = 0;
  /// Reads every channel of every pixel as `as` (U8, U16 or Float) into
  /// `out` (width * height * channels samples). False, with OpenImageIO's
  /// error text in `error`, when the data is damaged.
  virtual bool read(SampleType as, void* out, std::string& error) = 0;
};

struct WriteRequest {
  std::string format;  ///< "tiff" or "openexr"
  int width = 0, height = 0, channels = 0;
  SampleType file_type = SampleType::U8;
  SampleType memory_type = SampleType::U8;  ///< U8, U16 or Float
  const void* samples = nullptr;
  bool linear = false;  ///< the samples' encoding (recorded as oiio:ColorSpace)
  bool zip = false;     ///< OpenEXR: zip compression
};

struct Api {
  /// Opens a file in any format OpenImageIO reads (straight alpha kept);
  /// nullptr with the error text when it cannot.
  std::unique_ptr<Reader> (*open)(const std::string& path, std::string& error);
  /// Writes the file `path` in request.format; false with the error text on
  /// failure.
  bool (*write)(const std::string& path, const WriteRequest& request, std::string& error);
  /// Caps OpenImageIO's and OpenEXR's own pools so that, with the calling thread, at most n
  /// threads work (0: their defaults, all cores); cheap when n has not changed.
  void (*limit_threads)(int n);
  /// OpenImageIO's "threads" and "exr_threads" attributes as they are now.
  void (*thread_settings)(int& threads, int& exr_threads);
};

}  // namespace vfd::oiio_plugin

/// The plugin's one exported symbol (image_io.cpp looks it up by name, with C
/// linkage: the name is the plugin interface, hence not camelBack).
// NOLINTNEXTLINE(readability-identifier-naming)
extern "C" const vfd::oiio_plugin::Api* vfd_images_oiio_api();
