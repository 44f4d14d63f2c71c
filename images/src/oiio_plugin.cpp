// libvfd_images_oiio.so: TIFF and OpenEXR through OpenImageIO (see
// oiio_plugin.hpp). Loaded by image_io.cpp on the first TIFF or EXR file.
#include "oiio_plugin.hpp"

#include <OpenImageIO/imageio.h>

#include <mutex>

namespace vfd::oiio_plugin {

namespace {

SampleType sampleType(OIIO::TypeDesc t) {
  switch (t.basetype) {
    case OIIO::TypeDesc::UINT8:
    case OIIO::TypeDesc::INT8:
      return SampleType::U8;
    case OIIO::TypeDesc::UINT16:
    case OIIO::TypeDesc::INT16:
      return SampleType::U16;
    case OIIO::TypeDesc::HALF:
      return SampleType::Half;
    case OIIO::TypeDesc::FLOAT:
      return SampleType::Float;
    default:
      return SampleType::Other;
  }
}

OIIO::TypeDesc typeDesc(SampleType t) {
  switch (t) {
    case SampleType::U8:
      return OIIO::TypeDesc::UINT8;
    case SampleType::U16:
      return OIIO::TypeDesc::UINT16;
    case SampleType::Half:
      return OIIO::TypeDesc::HALF;
    default:
      return OIIO::TypeDesc::FLOAT;
  }
}

class OiioReader final : public Reader {
 public:
  OiioReader(std::unique_ptr<OIIO::ImageInput> input) : input_(std::move(input)) {
    const OIIO::ImageSpec& s = input_->spec();
    header_.width = s.width;
    header_.height = s.height;
    header_.depth = s.depth;
    header_.channels = s.nchannels;
    header_.channel_names = s.channelnames;
    header_.alpha_channel = s.alpha_channel;
    header_.type = sampleType(s.format);
    header_.color_space = s.get_string_attribute("oiio:ColorSpace");
    header_.format = input_->format_name();
  }
  ~OiioReader() override { input_->close(); }

  const Header& header() const override { return header_; }

  bool read(SampleType as, void* out, std::string& error) override {
    const bool ok = input_->read_image(0, 0, 0, header_.channels, typeDesc(as), out);
    // Decoders may also record a recoverable problem (e.g. a premature end of
    // the data) yet report success; a picture with made-up pixels is no success.
    if (ok && !input_->has_error()) return true;
    error = input_->geterror();
    return false;
  }

 private:
  std::unique_ptr<OIIO::ImageInput> input_;
  Header header_;
};

std::unique_ptr<Reader> openFile(const std::string& path, std::string& error) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // keep straight alpha as stored
  std::unique_ptr<OIIO::ImageInput> input = OIIO::ImageInput::open(path, &config);
  if (!input) {
    error = OIIO::geterror();
    return nullptr;
  }
  return std::make_unique<OiioReader>(std::move(input));
}

bool writeFile(const std::string& path, const WriteRequest& r, std::string& error) {
  OIIO::ImageSpec spec(r.width, r.height, r.channels, typeDesc(r.file_type));
  static const std::vector<std::string> kNames[] = {
      {"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
  spec.channelnames = kNames[r.channels - 1];
  spec.alpha_channel = r.channels == 2 || r.channels == 4 ? r.channels - 1 : -1;
  spec.attribute("oiio:ColorSpace", r.linear ? "Linear" : "sRGB");
  spec.attribute("oiio:UnassociatedAlpha", 1);  // our alpha is straight: store it as is
  if (r.zip) spec.attribute("compression", "zip");
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(r.format);
  if (!out) {
    error = OIIO::geterror();
    return false;
  }
  if (!out->open(path, spec)) {
    error = out->geterror();
    return false;
  }
  const bool wrote = out->write_image(typeDesc(r.memory_type), r.samples);
  const bool closed = out->close();
  if (wrote && closed) return true;
  error = out->geterror();
  return false;
}

void limitThreads(int n) {
  static std::mutex mutex;
  static int applied = -1;
  const std::lock_guard<std::mutex> lock(mutex);
  if (n == applied) return;
  applied = n;
  OIIO::attribute("threads", n);  // 0: as many as the hardware has
  // OpenEXR's compression pool works beside the calling thread: n - 1 workers, and -1 (no
  // pool, the caller compresses) for n = 1; 0 is OpenImageIO's "all cores".
  OIIO::attribute("exr_threads", n == 0 ? 0 : n == 1 ? -1 : n - 1);
}

void threadSettings(int& threads, int& exr_threads) {
  OIIO::getattribute("threads", threads);
  OIIO::getattribute("exr_threads", exr_threads);
}

const Api kApi = {openFile, writeFile, limitThreads, threadSettings};

}  // namespace

}  // namespace vfd::oiio_plugin

extern "C" __attribute__((visibility("default"))) const vfd::oiio_plugin::Api*
vfd_images_oiio_api() {  // NOLINT(readability-identifier-naming): see oiio_plugin.hpp
  return &vfd::oiio_plugin::kApi;
}
