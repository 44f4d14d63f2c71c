// The bad-image corpus (tests/data/bad/images): every file must give exactly
// one typed exception whose single-line message starts with the file name,
// and nothing may be printed (libpng likes to print its own errors).
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>

#include "image_test_util.hpp"
#include "test_support.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/images/image_io.hpp"

namespace vfd {
namespace {

enum class Kind { Io, InvalidInput };

struct BadImage {
  const char* file;      // under tests/data/bad/images
  Kind kind;             // exception readImage must throw
  const char* fragment;  // expected in the message
  bool header_readable;  // readImageSpec succeeds (damage is past the header)
};

// How each file was made (from 64x64 / 32x32 noise images written by oiiotool):
//   truncated_*: the first bytes of a valid file (header-only or half the data);
//   corrupt_data.png: 40 bytes of IDAT XOR-ed, so the chunk CRC fails;
//   zero_width.png: IHDR width set to 0 with a recomputed, valid CRC;
//   text_file.*: a few words of ASCII; random_bytes.png: 2 KiB of noise;
//   corrupt_scan.jpg: 60 bytes of entropy-coded data scrambled;
//   bmp_named.png: a valid BMP named .png; unsupported_format.gif: a valid GIF;
//   unknown_extension.xyz / no_extension: a valid PNG under a wrong name;
//   huge_text_chunk.png: found by scripts/fuzz.sh (image target): a 64x64 PNG whose second
//   tEXt chunk declares 1.8 GB in a 10 KB file (libpng allocated it before reading);
//   huge_dimensions.jpg: found by scripts/fuzz.sh: a 16x12 JPEG whose header claims
//   14300x14300 (the whole 2.4 GB float image was reserved before the first row failed).
const BadImage kCorpus[] = {
    {"zero_byte.png", Kind::InvalidInput, "empty file (0 bytes)", false},
    {"text_file.png", Kind::InvalidInput, "not a valid PNG file", false},
    {"random_bytes.png", Kind::InvalidInput, "not a valid PNG file", false},
    {"truncated_header.png", Kind::InvalidInput, "not a valid PNG file", false},
    {"zero_width.png", Kind::InvalidInput, "not a valid PNG file", false},
    {"truncated_data.png", Kind::Io, "truncated or damaged", true},
    {"huge_text_chunk.png", Kind::InvalidInput, "a tEXt chunk declares 1845493760 bytes", false},
    {"corrupt_data.png", Kind::Io, "CRC error", true},
    {"bmp_named.png", Kind::InvalidInput, "not a valid PNG file (its content is bmp)", false},
    {"text_file.jpg", Kind::InvalidInput, "not a valid JPEG file", false},
    {"corrupt_scan.jpg", Kind::Io, "Corrupt JPEG data", true},
    {"truncated_header.jpg", Kind::InvalidInput, "not a valid JPEG file", false},
    {"truncated_data.jpg", Kind::Io, "Premature end of JPEG file", true},
    {"huge_dimensions.jpg", Kind::Io, "truncated or damaged", true},
    {"text_file.tif", Kind::InvalidInput, "not a valid TIFF file", false},
    {"truncated_data.tif", Kind::Io, "truncated or damaged", true},
    {"text_file.exr", Kind::InvalidInput, "not a valid OpenEXR file", false},
    {"truncated_data.exr", Kind::Io, "truncated or damaged", true},
    {"unknown_extension.xyz", Kind::Io, "unsupported image format \".xyz\"", false},
    {"no_extension", Kind::Io, "unsupported image format (no extension)", false},
    {"unsupported_format.gif", Kind::Io, "unsupported image format \".gif\"", false},
};

/// Runs f, which must throw exactly `kind`; checks the message and that
/// nothing reached stderr.
void expectOneLineError(const std::filesystem::path& file, Kind kind, const std::string& fragment,
                        const std::function<void()>& f) {
  testing::internal::CaptureStderr();
  std::string message;
  bool threw = false;
  try {
    f();
  } catch (const InvalidInputError& e) {
    threw = true;
    message = e.what();
    if (kind != Kind::InvalidInput)
      ADD_FAILURE() << "InvalidInputError, expected IoError: " << message;
  } catch (const IoError& e) {
    threw = true;
    message = e.what();
    if (kind != Kind::Io) ADD_FAILURE() << "IoError, expected InvalidInputError: " << message;
  } catch (const std::exception& e) {
    threw = true;
    ADD_FAILURE() << "unexpected exception type: " << e.what();
  }
  const std::string printed = testing::internal::GetCapturedStderr();
  if (!threw) {
    ADD_FAILURE() << file << ": no exception";
    return;
  }
  EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u)
      << "message must start with the file: " << message;
  EXPECT_NE(message.find(fragment), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "message must be one line: " << message;
  EXPECT_EQ(printed, "") << "the library printed to stderr";
}

// One test over the whole corpus rather than one per file: every test
// process pays ~1 s to load OpenImageIO's shared libraries.
TEST(BadImageCorpus, ReadGivesOneTypedLineNamingTheFile) {
  for (const BadImage& bad : kCorpus) {
    SCOPED_TRACE(bad.file);
    const auto file = test::testData() / "bad" / "images" / bad.file;
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    expectOneLineError(file, bad.kind, bad.fragment, [&] { readImage(file); });
  }
}

TEST(BadImageCorpus, HeaderOnlyReadFailsOnlyWhenTheHeaderIsBad) {
  for (const BadImage& bad : kCorpus) {
    SCOPED_TRACE(bad.file);
    const auto file = test::testData() / "bad" / "images" / bad.file;
    if (bad.header_readable) {
      // Damage past the header: readImageSpec does not read pixel data.
      const ImageFileSpec spec = readImageSpec(file);
      EXPECT_GT(spec.width, 0);
      EXPECT_EQ(spec.channels, 3);
    } else {
      expectOneLineError(file, bad.kind, bad.fragment, [&] { readImageSpec(file); });
    }
  }
}

TEST(BadImages, CorpusHasNoUntestedFiles) {
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::testData() / "bad" / "images")) {
    ++files;
    const std::string name = e.path().filename().string();
    bool listed = false;
    for (const BadImage& b : kCorpus) listed = listed || name == b.file;
    EXPECT_TRUE(listed) << name << " is in the corpus folder but not in kCorpus";
  }
  EXPECT_EQ(files, std::size(kCorpus));
}

TEST(BadImages, MissingFileAndFolderAreIoErrors) {
  test::TempDir dir;
  expectOneLineError(dir / "missing.png", Kind::Io, "file not found",
                     [&] { readImage(dir / "missing.png"); });
  std::filesystem::create_directory(dir / "folder.png");
  expectOneLineError(dir / "folder.png", Kind::Io, "is a folder",
                     [&] { readImage(dir / "folder.png"); });
  expectOneLineError(dir / "folder.png", Kind::Io, "is a folder",
                     [&] { readImageSpec(dir / "folder.png"); });
}

TEST(BadImages, MislabelledButValidFilesAreRead) {
  // Content decides the decoder: a PNG saved as .jpg is still read.
  test::TempDir dir;
  const Image img = test::quantisedNoise(7, 5, 3, 255, 9, Encoding::SRGB);
  writeImage(dir / "real.png", img);
  std::filesystem::copy_file(dir / "real.png", dir / "named.jpg");
  testing::internal::CaptureStderr();
  const Image back = readImage(dir / "named.jpg");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(back.pixels, img.pixels);
}

}  // namespace
}  // namespace vfd
