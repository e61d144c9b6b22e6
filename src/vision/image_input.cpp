#include "hybridcat/vision/image_input.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <set>
#include <string_view>
#include <utility>

namespace hybridcat::vision {

Result<cv::Mat> checkedColorImage(const cv::Mat& image, std::string_view name) {
  std::string where(name);
  where += ": ";
  if (image.empty()) return Error{ErrorCode::InvalidInput, where + "image is empty"};
  const std::string size = std::to_string(image.cols) + "x" + std::to_string(image.rows);
  if (image.cols < kMinImageSide || image.rows < kMinImageSide) {
    return Error{ErrorCode::InvalidInput, where + "image is " + size + " pixels; at least " +
                                              std::to_string(kMinImageSide) + "x" +
                                              std::to_string(kMinImageSide) + " is needed"};
  }
  if (static_cast<double>(image.cols) * image.rows > kMaxImagePixels) {
    return Error{ErrorCode::InvalidInput, where + "image is " + size +
                                              " pixels, more than the 40 megapixels accepted; "
                                              "scale it down first"};
  }
  if (image.depth() != CV_8U) {
    return Error{ErrorCode::InvalidInput, where + "image has " +
                                              std::to_string(8 * image.elemSize1()) +
                                              "-bit channels; perception needs 8 bits per channel"};
  }
  if (image.channels() == 1) {
    return Error{ErrorCode::InvalidInput,
                 where + "image is grayscale; color features need a color image"};
  }
  if (image.channels() == 4) {
    cv::Mat bgr;
    cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
    return bgr;
  }
  if (image.channels() != 3) {
    return Error{ErrorCode::InvalidInput, where + "image has " + std::to_string(image.channels()) +
                                              " channels; perception needs 3 (BGR)"};
  }
  return image;
}

namespace {

std::uint32_t bigEndian32(std::string_view bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i)
    value = value << 8 | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

std::int64_t littleEndian32(std::string_view bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (std::size_t i = 4; i-- > 0;) value = value << 8 | static_cast<unsigned char>(bytes[at + i]);
  return static_cast<std::int32_t>(value);  // BMP heights are negative for top-down rows
}

bool startsWith(std::string_view bytes, std::string_view prefix) {
  return bytes.substr(0, prefix.size()) == prefix;
}

std::uint32_t bigEndian16(std::string_view bytes, std::size_t at) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at])) << 8 |
         static_cast<unsigned char>(bytes[at + 1]);
}

std::uint32_t littleEndian(std::string_view bytes, std::size_t at, std::size_t width) {
  std::uint32_t value = 0;
  for (std::size_t i = width; i-- > 0;)
    value = value << 8 | static_cast<unsigned char>(bytes[at + i]);
  return value;
}

using Size = std::pair<double, double>;

// A JPEG's size is in its start-of-frame segment, after any number of others: walk the
// segments (each FF, a marker and a big-endian length) until one says it.
std::optional<Size> jpegSize(std::string_view bytes) {
  std::size_t at = 2;
  while (at + 9 < bytes.size() && static_cast<unsigned char>(bytes[at]) == 0xFF) {
    const auto marker = static_cast<unsigned char>(bytes[at + 1]);
    if (marker == 0xFF) {  // fill byte
      ++at;
      continue;
    }
    // SOF0 to SOF15, but for DHT (C4), JPG (C8) and DAC (CC), which share the range.
    if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) {
      return Size{bigEndian16(bytes, at + 7), bigEndian16(bytes, at + 5)};
    }
    if (marker == 0xD9 || marker == 0xDA) return std::nullopt;  // the scan: no frame header
    at += 2 + bigEndian16(bytes, at + 2);
  }
  return std::nullopt;
}

// A PNM's header: magic, then width and height as text, with '#' comments between.
std::optional<Size> pnmSize(std::string_view bytes) {
  std::size_t at = 2;
  double numbers[2] = {0, 0};
  for (double& number : numbers) {
    while (at < bytes.size() &&
           (std::isspace(static_cast<unsigned char>(bytes[at])) || bytes[at] == '#')) {
      if (bytes[at] == '#') {
        while (at < bytes.size() && bytes[at] != '\n') ++at;
      } else {
        ++at;
      }
    }
    if (at >= bytes.size() || !std::isdigit(static_cast<unsigned char>(bytes[at]))) {
      return std::nullopt;
    }
    while (at < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[at]))) {
      // Held below 10^12, which is refused all the same, so that a thousand digits stay a
      // number that the message can print.
      number = std::min(number * 10 + (bytes[at++] - '0'), 1e12);
    }
  }
  return Size{numbers[0], numbers[1]};
}

// A WebP's size: the canvas of an extended file (VP8X, 24 bits each, minus one), or the
// frame of a lossless (VP8L, 14 bits each, minus one) or lossy (VP8, 14 bits each) one.
std::optional<Size> webpSize(std::string_view bytes) {
  if (bytes.size() < 30) return std::nullopt;
  const std::string_view chunk = bytes.substr(12, 4);
  if (chunk == "VP8X") {
    return Size{littleEndian(bytes, 24, 3) + 1.0, littleEndian(bytes, 27, 3) + 1.0};
  }
  if (chunk == "VP8L") {
    const std::uint32_t bits = littleEndian(bytes, 21, 4);
    return Size{(bits & 0x3FFF) + 1.0, ((bits >> 14) & 0x3FFF) + 1.0};
  }
  if (chunk == "VP8 ") {
    return Size{littleEndian(bytes, 26, 2) & 0x3FFF, littleEndian(bytes, 28, 2) & 0x3FFF};
  }
  return std::nullopt;
}

// A TIFF's size: the ImageWidth (256) and ImageLength (257) entries of its first image file
// directory, a SHORT or LONG each, in the byte order its header names ("II" little, "MM" big).
std::optional<Size> tiffSize(std::string_view bytes) {
  if (bytes.size() < 8) return std::nullopt;
  const bool little = bytes[0] == 'I';
  auto number = [&](std::size_t at, std::size_t width) -> std::uint32_t {
    std::uint32_t value = 0;
    for (std::size_t i = 0; i < width; ++i) {
      const auto byte = static_cast<unsigned char>(bytes[little ? at + width - 1 - i : at + i]);
      value = value << 8 | byte;
    }
    return value;
  };
  const std::size_t directory = number(4, 4);
  if (directory > bytes.size() || bytes.size() - directory < 2) return std::nullopt;
  const std::size_t entries = number(directory, 2);
  std::optional<double> width, height;
  for (std::size_t e = 0; e < entries; ++e) {
    const std::size_t at = directory + 2 + 12 * e;
    if (at + 12 > bytes.size()) break;
    const std::uint32_t tag = number(at, 2);
    const std::uint32_t type = number(at + 2, 2);
    if ((tag != 256 && tag != 257) || (type != 3 && type != 4)) continue;
    const double value = type == 3 ? number(at + 8, 2) : number(at + 8, 4);
    (tag == 256 ? width : height) = value;
  }
  if (!width || !height) return std::nullopt;
  return Size{*width, *height};
}

}  // namespace

Status checkEncodedImage(std::string_view bytes, std::string_view name) {
  const std::string where = std::string(name) + ": ";
  // OpenCV hands bytes that the reader of their format declines to its other readers; DICOM's
  // (GDCM) takes any with its signature at offset 128 and aborts on what it cannot parse.
  if (bytes.size() >= 132 && bytes.substr(128, 4) == "DICM") {
    return Error{ErrorCode::ParseError, where + "not a PNG, JPEG, BMP, TIFF, WebP or PNM image"};
  }
  std::optional<Size> declared;
  if (startsWith(bytes, "\xFF\xD8\xFF")) {
    declared = jpegSize(bytes);
  } else if (bytes.size() >= 3 && bytes[0] == 'P' && bytes[1] >= '1' && bytes[1] <= '6' &&
             std::isspace(static_cast<unsigned char>(bytes[2]))) {
    // White space after the magic, as OpenCV's PNM reader asks: bytes it declines go on to
    // the other decoders it has, DICOM's among them, which trusts what it reads.
    declared = pnmSize(bytes);
  } else if (bytes.size() >= 12 && startsWith(bytes, "RIFF") && bytes.substr(8, 4) == "WEBP") {
    declared = webpSize(bytes);
  } else if (startsWith(bytes, "\x89PNG\r\n\x1a\n")) {
    if (bytes.size() >= 24) declared = {bigEndian32(bytes, 16), bigEndian32(bytes, 20)};
  } else if (startsWith(bytes, "BM")) {
    if (bytes.size() >= 26) {
      declared = {static_cast<double>(std::abs(littleEndian32(bytes, 18))),
                  static_cast<double>(std::abs(littleEndian32(bytes, 22)))};
    }
  } else if (startsWith(bytes, std::string_view("II*\0", 4)) ||
             startsWith(bytes, std::string_view("MM\0*", 4))) {
    declared = tiffSize(bytes);
  } else {
    return Error{ErrorCode::ParseError, where + "not a PNG, JPEG, BMP, TIFF, WebP or PNM image"};
  }
  if (declared && declared->first * declared->second > kMaxImagePixels) {
    return Error{ErrorCode::InvalidInput,
                 where + "declares " + std::to_string(static_cast<std::int64_t>(declared->first)) +
                     "x" + std::to_string(static_cast<std::int64_t>(declared->second)) +
                     " pixels, more than the 40 megapixels accepted; scale it down first"};
  }
  return Ok{};
}

Result<std::string> readEncodedImage(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return Error{ErrorCode::IoError, path + ": no such image file"};
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return Error{ErrorCode::IoError, path + ": cannot read (" + ec.message() + ")"};
  if (size == 0) return Error{ErrorCode::ParseError, path + ": file is empty, not an image"};
  if (size > kMaxImageFileBytes) {
    return Error{ErrorCode::ParseError,
                 path + ": " + std::to_string(size >> 20) + " MB is beyond the " +
                     std::to_string(kMaxImageFileBytes >> 20) + " MB a picture file may have"};
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) return Error{ErrorCode::IoError, path + ": cannot open"};
  std::string bytes(static_cast<std::size_t>(size), '\0');
  file.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (static_cast<std::uintmax_t>(file.gcount()) != size) {
    return Error{ErrorCode::IoError, path + ": cannot read the whole file"};
  }
  if (auto checked = checkEncodedImage(bytes, path); !checked) {
    return checked.error();
  }
  return bytes;
}

Result<cv::Mat> decodeColorImage(std::string_view bytes, std::string_view name) {
  const std::string label(name);
  if (auto checked = checkEncodedImage(bytes, label); !checked) {
    return checked.error();
  }
  // imdecode only reads the buffer; OpenCV's Mat header takes a non-const pointer.
  const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data()));
  cv::Mat image;
  try {
    image = cv::imdecode(buffer, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    return Error{ErrorCode::ParseError, label + ": cannot decode image (" + e.err + ")"};
  }
  if (image.empty()) {
    return Error{ErrorCode::ParseError,
                 label + ": cannot decode image (corrupt, truncated or not an image format)"};
  }
  return checkedColorImage(image, label);
}

Result<cv::Mat> loadColorImage(const std::string& path) {
  auto bytes = readEncodedImage(path);
  if (!bytes) return bytes.error();
  return decodeColorImage(*bytes, path);
}

bool hasImageExtension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  static const std::set<std::string> known{".png", ".jpg", ".jpeg", ".bmp", ".ppm",
                                           ".pgm", ".tif", ".tiff", ".webp"};
  return known.count(extension) > 0;
}

}  // namespace hybridcat::vision
