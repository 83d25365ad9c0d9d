#include "omni3d/io/image_io.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <libdeflate.h>
#include <opencv2/core.hpp>

#include "oiio_codec.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/enum_names.h"
#include "omni3d/io/error.h"
#include "omni3d/io/limits.h"
#include "png_decode.h"

namespace omni3d {
namespace fs = std::filesystem;

namespace {
using namespace std::string_view_literals;

// The OpenImageIO reader of the format that a file's first bytes name, or "" when they name none
// of the formats omni3d reads. The content decides, not the name (a JPEG named .png reads), and
// only that reader opens the file: OpenImageIO's own fallback tries every reader it has on a file
// that the first refuses (about 0.1 s a file under the sanitizers; the image fuzz target's speed).
std::string oiio_reader_for(std::istream& in) {
  char head[8] = {};
  in.read(head, sizeof(head));
  const std::string_view bytes(head, sizeof(head));
  struct Magic {
    std::string_view bytes;
    const char* reader;
  };
  // sv literals: the TIFF signatures hold NUL bytes.
  static constexpr Magic kMagics[] = {{"\x89PNG\r\n\x1a\n"sv, "png"},
                                      {"\xff\xd8\xff"sv, "jpeg"},
                                      {"\x76\x2f\x31\x01"sv, "openexr"},
                                      {"II*\0"sv, "tiff"},
                                      {"MM\0*"sv, "tiff"},
                                      {"BM"sv, "bmp"},
                                      {"P5"sv, "pnm"},
                                      {"P6"sv, "pnm"}};
  for (const Magic& magic : kMagics) {
    if (bytes.substr(0, magic.bytes.size()) == magic.bytes) return magic.reader;
  }
  return "";
}

// A NUL-terminated string of at most `max` characters; empty with the stream failed when longer.
std::string read_c_string(std::istream& in, size_t max) {
  std::string out;
  for (char c; in.get(c) && c != '\0';) {
    if (out.size() == max) {
      in.setstate(std::ios::failbit);
      return "";
    }
    out += c;
  }
  return out;
}

// The bytes a header claims (and `trailing` bytes after them), checked against what is left of
// the file from the stream's position.
void check_claim(std::istream& in, std::int64_t file_bytes, std::int64_t claimed,
                 const fs::path& file, const std::string& what, std::int64_t trailing = 0) {
  const std::int64_t left = file_bytes - static_cast<std::int64_t>(in.tellg());
  if (claimed < 0 || claimed + trailing > left) {
    throw InputError(file.string(), 0, "",
                     "cannot read image: " + what + " claims " + std::to_string(claimed) +
                         " bytes, the file has " + std::to_string(left) + " left");
  }
}

// OpenEXR 3.1 allocates what a header attribute claims before it reads the value (1.9 GB from a
// 150-byte file: the image fuzz target, tests/fuzz/regressions/image/): every attribute's size
// is checked against what is left of the file first. After the 8 bytes of magic and version:
// headers of attributes (name, type, int32 size, value) up to an empty name; a multi-part file
// has headers up to an empty one. What cannot be walked (a truncated header) is left for the
// reader to refuse.
void check_exr_attribute_sizes(std::istream& in, std::int64_t file_bytes, const fs::path& file) {
  in.seekg(5);
  const bool multipart = (in.get() & 0x10) != 0;  // bit 12 of the version field
  in.seekg(8);
  for (;;) {
    int attributes = 0;
    for (std::string name; in && !(name = read_c_string(in, 255)).empty(); ++attributes) {
      const std::string type = read_c_string(in, 255);
      unsigned char size_le[4] = {};
      if (!in.read(reinterpret_cast<char*>(size_le), sizeof(size_le))) return;
      const std::int64_t size =
          static_cast<std::int32_t>(size_le[0] | size_le[1] << 8 | size_le[2] << 16 |
                                    static_cast<std::uint32_t>(size_le[3]) << 24);
      check_claim(in, file_bytes, size, file,
                  "OpenEXR header attribute '" + name + "' (" + type + ")");
      in.seekg(size, std::ios::cur);
    }
    if (!in || !multipart || attributes == 0) return;
  }
}

// The CRC-32 (PNG's, zlib's, libdeflate's) of a PNG chunk's type and `length` bytes of data read
// from `in`, in blocks of at most 64 KiB; the data appended to `keep` when it is not null.
std::uint32_t chunk_crc(std::istream& in, const unsigned char* type, std::int64_t length,
                        std::string* keep) {
  std::uint32_t crc = libdeflate_crc32(0, type, 4);
  std::string scratch;
  std::string& into = keep ? *keep : scratch;
  for (std::int64_t left = length; left > 0 && in;) {
    const auto n = static_cast<std::size_t>(std::min<std::int64_t>(left, 65536));
    const std::size_t at = keep ? into.size() : 0;
    into.resize(at + n);
    if (!in.read(into.data() + at, static_cast<std::streamsize>(n))) break;
    crc = libdeflate_crc32(crc, into.data() + at, n);
    left -= static_cast<std::int64_t>(n);
  }
  return crc;
}

std::uint32_t big_endian_u32(const unsigned char* b) {
  return static_cast<std::uint32_t>(b[0]) << 24 | static_cast<std::uint32_t>(b[1]) << 16 |
         static_cast<std::uint32_t>(b[2]) << 8 | b[3];
}

// The chunks of a plain PNG: pixels, and what no reader turns into pixels or warnings.
constexpr std::string_view kPlainPngChunks[] = {"IHDR", "IDAT", "IEND", "oFFs",
                                                "tIME", "pHYs", "tEXt", "zTXt"};

// The fields of IHDR data when they are a plain PNG's: 8 or 16 bits of grey (colour type 0) or RGB
// (2), deflate (compression method 0), adaptive filtering (filter method 0), not interlaced: the
// images whose pixels png::decode, OpenCV's and OpenImageIO's PNG readers give alike, whatever
// their libpng options (no palette, no bit depth below 8).
std::optional<png::PlainPng> plain_png_header(const std::string& ihdr) {
  const auto* b = reinterpret_cast<const unsigned char*>(ihdr.data());
  if (ihdr.size() != 13 || (b[8] != 8 && b[8] != 16) || (b[9] != 0 && b[9] != 2) || b[10] != 0 ||
      b[11] != 0 || b[12] != 0) {
    return std::nullopt;
  }
  png::PlainPng png;
  png.width = big_endian_u32(b);
  png.height = big_endian_u32(b + 4);
  png.bit_depth = b[8];
  png.colour_type = b[9];
  return png;
}

// Whether a chunk `type` after those before it keeps the file a plain PNG: IHDR first (and only
// there), the IDAT chunks one after the other, only chunks of kPlainPngChunks.
bool plain_png_next(const std::string& type, const std::string& previous, bool* idat_ended) {
  const bool known = std::find(std::begin(kPlainPngChunks), std::end(kPlainPngChunks), type) !=
                     std::end(kPlainPngChunks);
  if (type != "IDAT" && previous == "IDAT") *idat_ended = true;
  return known && (type == "IHDR") == previous.empty() && !(type == "IDAT" && *idat_ended);
}

// libpng allocates a chunk's buffer from its claimed length before reading it (1.85 GB from a
// 272-byte file: the image fuzz target, tests/fuzz/regressions/image/): every chunk's length,
// up to IEND, is checked against what is left of the file first. Every chunk's CRC is checked
// too, so that a damaged file is refused here, in one line, and never reaches libpng, which
// would print its own "libpng error: ..." on stderr (OpenImageIO 2.4's error handler returns to
// it). After the 8-byte signature, chunks: big-endian uint32 length, 4-byte type, data, CRC, up
// to IEND. Returns the IHDR fields and IDAT data of a plain PNG (plain_png_header,
// plain_png_next; the data only when `keep_pixels`), nullopt for any other PNG.
std::optional<png::PlainPng> check_png_chunks(std::istream& in, std::int64_t file_bytes,
                                              const fs::path& file, bool keep_pixels) {
  in.seekg(8);
  bool plain = true, idat_ended = false, idat_seen = false;
  std::string previous, ihdr, idat;
  if (keep_pixels) idat.reserve(static_cast<std::size_t>(file_bytes));
  for (unsigned char head[8]; in.read(reinterpret_cast<char*>(head), sizeof(head));) {
    const std::int64_t length = big_endian_u32(head);
    const std::string type(reinterpret_cast<const char*>(head + 4), 4);
    plain = plain && plain_png_next(type, previous, &idat_ended);
    check_claim(in, file_bytes, length, file, "PNG chunk '" + type + "'", /*CRC*/ 4);
    std::string* keep =
        type == "IHDR" ? &ihdr : (type == "IDAT" && plain && keep_pixels ? &idat : nullptr);
    const std::uint32_t computed = chunk_crc(in, head + 4, length, keep);
    unsigned char stored[4];
    if (!in.read(reinterpret_cast<char*>(stored), sizeof(stored))) break;
    if (computed != big_endian_u32(stored)) {
      throw InputError(file.string(), 0, "",
                       "cannot read image: the PNG chunk '" + type +
                           "' is damaged (its CRC does not match its data)");
    }
    if (type == "IEND") {
      // No IDAT: not plain, libpng's own reason.
      std::optional<png::PlainPng> png = plain && idat_seen ? plain_png_header(ihdr) : std::nullopt;
      if (png) png->zlib_data = std::move(idat);
      return png;
    }
    idat_seen = idat_seen || type == "IDAT";
    previous = type;
  }
  // Cut short between chunks: said here, once, rather than by libpng on stderr and then again.
  throw InputError(file.string(), 0, "", "cannot read image: the PNG data is cut short (no IEND)");
}

// libjpeg decodes a JPEG that is cut short with a warning only, filling the missing rows with
// grey: the file must end with the end-of-image marker (FF D9), after any zero padding.
void check_jpeg_end(std::istream& in, std::int64_t file_bytes, const fs::path& file) {
  const std::int64_t tail = std::min<std::int64_t>(file_bytes, 4096);
  std::string bytes(static_cast<size_t>(tail), '\0');
  in.clear();
  in.seekg(file_bytes - tail);
  in.read(bytes.data(), tail);
  const size_t end = bytes.find_last_not_of('\0');
  if (!in || end == std::string::npos || end < 1 || bytes.compare(end - 1, 2, "\xff\xd9") != 0) {
    throw InputError(file.string(), 0, "",
                     "cannot read image: the JPEG data is cut short (no end-of-image marker)");
  }
}

// The JPEG's APP1 and APP13 segments before its first scan, each named by a zero-terminated string
// ("Exif", XMP's namespace, "Photoshop 3.0"): OpenImageIO 2.4's reader compares their payloads
// with strcmp, which reads past a payload that holds no zero byte (ASan's strict string checks
// caught it in scripts/fuzz.sh's image target). Such a segment is refused; a file whose segments
// cannot be walked is left to the reader's own reason.
void check_jpeg_app_names(std::istream& in, const fs::path& file) {
  in.clear();
  in.seekg(2);  // after the start-of-image marker
  std::string payload;
  for (;;) {
    int marker = in.get();
    if (marker != 0xff) return;
    while (marker == 0xff) marker = in.get();                            // fill bytes
    if (marker == EOF || marker == 0xda || marker == 0xd9) return;       // the scan, or the end
    if (marker == 0x01 || (marker >= 0xd0 && marker <= 0xd7)) continue;  // no length
    const int high = in.get(), low = in.get();
    if (low == EOF || high == EOF) return;
    const int length = (high << 8 | low) - 2;
    if (length < 0) return;
    const std::streamoff at = in.tellg();  // the payload's first byte
    if (marker == 0xe1 || marker == 0xed) {
      payload.resize(static_cast<size_t>(length));
      if (!in.read(payload.data(), length)) return;
      if (payload.find('\0') == std::string::npos) {
        throw InputError(file.string(), 0, "",
                         "cannot read image: the JPEG's APP" + std::to_string(marker - 0xe0) +
                             " segment at byte " + std::to_string(at - 4) +
                             " holds no zero-terminated name (a malformed file)");
      }
    } else if (!in.seekg(length, std::ios::cur)) {
      return;
    }
  }
}

// The maximum value of a PNM (P5/P6) header, "P5 <width> <height> <maxval>" with whitespace and
// # comments between: 1 to 65535 (the netpbm rule); OpenImageIO takes 0 and divides by it.
void check_pnm_maxval(std::istream& in, const fs::path& file) {
  in.clear();
  in.seekg(2);
  long long value = -1;
  for (int field = 0; field < 3 && in; ++field) {
    while (in && (std::isspace(in.peek()) != 0 || in.peek() == '#')) {
      if (in.get() == '#') in.ignore(1 << 20, '\n');
    }
    if (!(in >> value)) return;  // a malformed header: the reader's own reason
  }
  if (value < 1 || value > 65535) {
    throw InputError(
        file.string(), 0, "",
        "cannot read image: PNM maxval " + std::to_string(value) + " (it must be 1 to 65535)");
  }
}

}  // namespace

bool is_image_file_name(const fs::path& file) {
  // One per format of oiio_reader_for.
  static constexpr std::string_view kExtensions[] = {".png",  ".jpg", ".jpeg", ".exr", ".tif",
                                                     ".tiff", ".bmp", ".pgm",  ".ppm", ".pnm"};
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return std::find(std::begin(kExtensions), std::end(kExtensions), ext) != std::end(kExtensions);
}

namespace {

// An image opened by OpenImageIO's reader (through the module of oiio_codec.h), closed with it.
struct OpenedImage {
  void* handle = nullptr;
  oiio::ImageHeader header;

  OpenedImage() = default;
  OpenedImage(const OpenedImage&) = delete;
  OpenedImage& operator=(const OpenedImage&) = delete;
  ~OpenedImage() {
    if (handle != nullptr) oiio::oiio_codec().close_image(handle);
  }
};

// The file opened by its format's reader, its header checked (sizes it claims, the image size)
// before anything is allocated for the pixels. With `plain_png`, a plain PNG is not opened by a
// reader: nullptr, its header and pixel data in *plain_png (check_png_chunks).
std::unique_ptr<OpenedImage> open_image(const fs::path& file,
                                        std::optional<png::PlainPng>* plain_png = nullptr) {
  check_input_file(file, limits::kMaxImageFileBytes);
  std::ifstream head(file, std::ios::binary);
  const std::string reader = oiio_reader_for(head);
  if (reader.empty()) {
    throw InputError(file.string(), 0, "",
                     "cannot read image: not a PNG, JPEG, OpenEXR, TIFF, BMP or PNM (P5/P6) file");
  }
  // Where a library would allocate what a header claims before reading it, the claims are
  // checked against the file first.
  const auto file_bytes = static_cast<std::int64_t>(fs::file_size(file));
  if (reader == "openexr") check_exr_attribute_sizes(head, file_bytes, file);
  if (reader == "png") {
    std::optional<png::PlainPng> plain =
        check_png_chunks(head, file_bytes, file, plain_png != nullptr);
    if (plain && plain_png) {
      check_image_size(plain->width, plain->height, file.string(), 0, "image size");
      *plain_png = std::move(plain);
      return nullptr;
    }
  }
  if (reader == "jpeg") {
    check_jpeg_end(head, file_bytes, file);
    check_jpeg_app_names(head, file);
  }
  if (reader == "pnm") check_pnm_maxval(head, file);
  head.close();
  auto in = std::make_unique<OpenedImage>();
  const std::string error =
      oiio::oiio_codec().open_image(file.string(), reader, &in->handle, &in->header);
  if (!error.empty()) throw InputError(file.string(), 0, "", "cannot read image: " + error);
  check_image_size(in->header.width, in->header.height, file.string(), 0, "image size");
  return in;
}

}  // namespace

cv::Size read_image_size(const fs::path& file) {
  const auto in = open_image(file);
  return {in->header.width, in->header.height};
}

cv::Mat read_image(const fs::path& file) {
  // A plain PNG (renders', most captures') decoded by png::decode: 8 instead of 15 ms CPU (libpng
  // through OpenCV) or 22 ms (through OpenImageIO) for a 1024 x 1024 16-bit render, of which
  // slam reads two a frame. The same pixels (ReadImage.PlainPngsReadAsOpenImageIOReadsThem).
  std::optional<png::PlainPng> plain_png;
  const auto in = open_image(file, &plain_png);
  if (!in) return png::decode(*plain_png, file);
  const oiio::ImageHeader& header = in->header;
  const int channels = header.channels >= 3 ? 3 : 1;
  cv::Mat image(header.height, header.width, CV_MAKETYPE(header.depth, channels));
  const std::string error =
      oiio::oiio_codec().read_pixels(in->handle, channels, header.depth, image.data);
  if (!error.empty()) throw InputError(file.string(), 0, "", "cannot decode image: " + error);
  return image;
}

cv::Mat read_image_gray_float(const fs::path& file) {
  cv::Mat image = read_image(file);
  double scale = image.depth() == CV_8U ? 1.0 / 255.0 : image.depth() == CV_16U ? 1.0 / 65535.0 : 1;
  cv::Mat as_float;
  image.convertTo(as_float, CV_32F, scale);
  if (as_float.channels() == 1) return as_float;
  cv::Mat gray(as_float.rows, as_float.cols, CV_32F);
  cv::transform(as_float, gray, cv::Matx13f(0.2126f, 0.7152f, 0.0722f));  // linear Rec.709 luma
  return gray;
}

void write_image(const fs::path& file, const cv::Mat& image, ImageBits bits, int png_compression) {
  if (image.empty()) throw InputError(file.string(), 0, "", "refusing to write an empty image");
  cv::Mat out;
  if (bits == ImageBits::kFloat) {
    image.convertTo(out, CV_32F);
  } else {
    const double full = bits == ImageBits::k8 ? 255.0 : 65535.0;
    const double scale = image.depth() == CV_32F || image.depth() == CV_64F ? full : 1.0;
    image.convertTo(out, bits == ImageBits::k8 ? CV_8U : CV_16U, scale);  // saturates = clamps
  }
  // Encoded in memory, then written by write_file_atomic: one place writes files and reports
  // their errors in words (a full disk, a read-only folder).
  std::vector<unsigned char> bytes;
  const std::string error =
      oiio::oiio_codec().encode_image(file.string(), out, png_compression, &bytes);
  if (!error.empty()) throw InputError(file.string(), 0, "", "cannot encode image: " + error);
  write_file_atomic(file,
                    std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

const EnumNames<ImageBits>& image_bits_names() {
  static const EnumNames<ImageBits> names{
      {ImageBits::k8, "8"}, {ImageBits::k16, "16"}, {ImageBits::kFloat, "float"}};
  return names;
}

}  // namespace omni3d
