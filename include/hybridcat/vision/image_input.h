#pragma once

#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <string_view>

#include "hybridcat/core/result.h"

namespace hybridcat::vision {

/// Limits on images perception accepts.
inline constexpr int kMinImageSide = 16;               ///< pixels
inline constexpr double kMaxImagePixels = 40'000'000;  ///< 40 megapixels

/// Checks that `image` is something perception can work on and returns it as 8-bit BGR:
/// 3-channel 8-bit images pass unchanged, 4-channel 8-bit ones lose their alpha channel.
/// Empty, tiny (< 16 px a side), huge (> 40 Mpx), grayscale and 16-bit or float images are
/// refused with an error naming `name` and what is wrong.
Result<cv::Mat> checkedColorImage(const cv::Mat& image, std::string_view name);

/// Reads an image file (any format OpenCV decodes) and checks it as above. A missing file is an
/// IoError, an undecodable one a ParseError.
Result<cv::Mat> loadColorImage(const std::string& path);

/// The largest picture file read, in bytes: a camera's or a person's photograph is far below.
inline constexpr std::uintmax_t kMaxImageFileBytes = 256ULL << 20;

/// An image file's bytes, read whole: a missing file is an IoError; an empty file, one beyond
/// kMaxImageFileBytes or one whose first bytes fail checkEncodedImage() a ParseError (the
/// latter keeps checkEncodedImage()'s code). loadColorImage() is this, then decodeColorImage().
Result<std::string> readEncodedImage(const std::string& path);

/// Decodes a picture's bytes and checks the image as checkedColorImage(); `name` labels the
/// error (ParseError for bytes that are not a picture).
Result<cv::Mat> decodeColorImage(std::string_view bytes, std::string_view name);

/// Checks an encoded image before a decoder sees it: the format must be one a camera or a
/// person hands over (PNG, JPEG, BMP, TIFF, WebP, PNM), and where its header says the size
/// (PNG, BMP, JPEG's frame header, PNM, WebP) it must be within kMaxImagePixels. A few bytes of
/// a header can declare an image of gigabytes, which the decoder would allocate. `bytes` is the
/// whole file or at least its header (a JPEG's frame header may follow kilobytes of others);
/// `name` labels the error.
Status checkEncodedImage(std::string_view bytes, std::string_view name);

/// Whether the file name ends like a picture's (.png, .jpg, .jpeg, .bmp, .ppm, .pgm, .tif,
/// .tiff, .webp; any case).
bool hasImageExtension(const std::filesystem::path& path);

}  // namespace hybridcat::vision
