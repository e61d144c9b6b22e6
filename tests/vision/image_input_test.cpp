#include "hybridcat/vision/image_input.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

namespace hybridcat::vision {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "hybridcat_image_input_test";
  std::filesystem::create_directories(dir);
  return dir / name;
}

void expectRefused(const cv::Mat& image, const std::string& words) {
  auto checked = checkedColorImage(image, "frame.png");
  ASSERT_FALSE(checked.ok());
  EXPECT_EQ(checked.error().code, ErrorCode::InvalidInput);
  EXPECT_NE(checked.error().message.find("frame.png"), std::string::npos);
  EXPECT_NE(checked.error().message.find(words), std::string::npos) << checked.error().message;
}

TEST(CheckedColorImage, RefusesWhatPerceptionCannotUse) {
  expectRefused(cv::Mat(), "empty");
  expectRefused(cv::Mat(1, 1, CV_8UC3, cv::Scalar(1, 2, 3)), "1x1");
  expectRefused(cv::Mat(100, 100, CV_8UC1, cv::Scalar(9)), "grayscale");
  expectRefused(cv::Mat(100, 100, CV_16UC3, cv::Scalar(9, 9, 9)), "16-bit");
  expectRefused(cv::Mat(100, 100, CV_32FC3, cv::Scalar(0.5, 0.5, 0.5)), "32-bit");
  // 48 megapixels: allocated, never touched, so the test stays cheap.
  expectRefused(cv::Mat(6000, 8000, CV_8UC3), "40 megapixels");
}

TEST(CheckedColorImage, AcceptsBgrAndDropsAlpha) {
  const cv::Mat bgr(32, 32, CV_8UC3, cv::Scalar(1, 2, 3));
  auto same = checkedColorImage(bgr, "x");
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same->data, bgr.data);  // passed through, not copied
  auto four = checkedColorImage(cv::Mat(32, 32, CV_8UC4, cv::Scalar(1, 2, 3, 4)), "x");
  ASSERT_TRUE(four.ok());
  EXPECT_EQ(four->type(), CV_8UC3);
  EXPECT_EQ(four->at<cv::Vec3b>(0, 0), cv::Vec3b(1, 2, 3));
}

TEST(LoadColorImage, NamesMissingEmptyCorruptAndTruncatedFiles) {
  auto missing = loadColorImage(scratch("does_not_exist.png").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::IoError);

  const auto empty = scratch("empty.png");
  std::ofstream(empty).close();
  auto from_empty = loadColorImage(empty.string());
  ASSERT_FALSE(from_empty.ok());
  EXPECT_EQ(from_empty.error().code, ErrorCode::ParseError);
  EXPECT_NE(from_empty.error().message.find("empty.png"), std::string::npos);

  const auto corrupt = scratch("corrupt.jpg");
  std::ofstream(corrupt) << "this is not a JPEG file at all";
  auto from_corrupt = loadColorImage(corrupt.string());
  ASSERT_FALSE(from_corrupt.ok());
  EXPECT_EQ(from_corrupt.error().code, ErrorCode::ParseError);

  std::vector<uchar> png;
  cv::imencode(".png", cv::Mat(64, 64, CV_8UC3, cv::Scalar(10, 20, 30)), png);
  const auto truncated = scratch("truncated.png");
  std::ofstream(truncated, std::ios::binary)
      .write(reinterpret_cast<const char*>(png.data()),
             static_cast<std::streamsize>(png.size() / 2));
  auto from_truncated = loadColorImage(truncated.string());
  ASSERT_FALSE(from_truncated.ok());
  EXPECT_EQ(from_truncated.error().code, ErrorCode::ParseError);
}

TEST(CheckEncodedImage, OnlyEverydayFormatsAndNoGiganticHeaders) {
  EXPECT_TRUE(checkEncodedImage("\xFF\xD8\xFF\xE0", "a.jpg").ok());
  EXPECT_TRUE(checkEncodedImage(std::string_view("II*\0", 4), "a.tif").ok());
  EXPECT_TRUE(checkEncodedImage("P6\n64 64\n255\n", "a.ppm").ok());
  // Found by fuzz/fuzz_perception: a 151-byte Radiance HDR header made OpenCV's decoder
  // allocate gigabytes (fuzz/corpus/perception/radiance-out-of-memory.hdr).
  const auto hdr = checkEncodedImage("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n", "a.hdr");
  ASSERT_FALSE(hdr.ok());
  EXPECT_EQ(hdr.error().code, ErrorCode::ParseError);
  EXPECT_NE(hdr.error().message.find("a.hdr: not a PNG, JPEG, BMP, TIFF, WebP or PNM image"),
            std::string::npos);
  // Found by fuzz/fuzz_perception: "P3" without white space after it is no PNM to OpenCV, whose
  // DICOM reader then took the bytes for its signature at offset 128 and aborted in an assertion
  // (fuzz/corpus/perception/pnm-magic-then-dicom.bin).
  std::string dicom = "P36666666" + std::string(119, '\xff') + "DICM";
  const auto not_pnm = checkEncodedImage(dicom, "a.pnm");
  ASSERT_FALSE(not_pnm.ok());
  EXPECT_EQ(not_pnm.error().code, ErrorCode::ParseError);
  const auto dicom_file = scratch("dicom.pnm");
  std::ofstream(dicom_file, std::ios::binary) << dicom;
  EXPECT_FALSE(loadColorImage(dicom_file.string()).ok());
  // The same signature after a WebP's RIFF header, which OpenCV's WebP reader declines
  // (fuzz/corpus/perception/webp-header-then-dicom.bin).
  std::string webp = std::string("RIFF\x10\0\0\0WEBPVP8X", 16) + std::string(112, '\xff') + "DICM";
  EXPECT_FALSE(checkEncodedImage(webp, "a.webp").ok());
  // A PNG whose header declares 40000 x 40000 pixels is refused before it is decoded.
  const std::string png("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\0\x9c\x40\0\0\x9c\x40\x08\x02", 26);
  const auto huge = checkEncodedImage(png, "huge.png");
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(huge.error().message.find("declares 40000x40000 pixels"), std::string::npos);
  const auto file = scratch("huge.png");
  std::ofstream(file, std::ios::binary) << png;
  EXPECT_FALSE(loadColorImage(file.string()).ok());
  std::vector<uchar> small;
  cv::imencode(".png", cv::Mat(64, 48, CV_8UC3, cv::Scalar(10, 20, 30)), small);
  EXPECT_TRUE(checkEncodedImage(std::string_view(reinterpret_cast<const char*>(small.data()), 32),
                                "small.png")
                  .ok());
}

TEST(CheckEncodedImage, JpegPnmWebpAndTiffHeadersAreReadForTheirSizeToo) {
  // Everyday pictures pass, whole: their sizes are read and are small.
  const cv::Mat picture(48, 64, CV_8UC3, cv::Scalar(10, 20, 30));
  for (const char* format : {".jpg", ".ppm", ".webp", ".tiff"}) {
    std::vector<uchar> encoded;
    ASSERT_TRUE(cv::imencode(format, picture, encoded)) << format;
    const std::string bytes(encoded.begin(), encoded.end());
    EXPECT_TRUE(checkEncodedImage(bytes, format).ok()) << format;
    EXPECT_TRUE(decodeColorImage(bytes, format).ok()) << format;
  }
  // A JPEG whose frame header, after an APP0 segment, declares 65000 x 65000 pixels.
  const std::string jpeg(
      "\xFF\xD8\xFF\xE0\x00\x10JFIF\x00\x01\x01\x00\x00\x01\x00\x01\x00\x00"
      "\xFF\xC0\x00\x11\x08\xFD\xE8\xFD\xE8\x03\x01\x22\x00",
      33);
  const auto huge_jpeg = checkEncodedImage(jpeg, "huge.jpg");
  ASSERT_FALSE(huge_jpeg.ok());
  EXPECT_NE(huge_jpeg.error().message.find("declares 65000x65000 pixels"), std::string::npos);
  const auto huge_pnm = checkEncodedImage("P6\n# a comment\n70000 70000\n255\n", "huge.ppm");
  ASSERT_FALSE(huge_pnm.ok());
  EXPECT_NE(huge_pnm.error().message.find("declares 70000x70000"), std::string::npos);
  EXPECT_FALSE(checkEncodedImage("P6\n" + std::string(400, '9') + " 1\n255\n", "x.ppm").ok());
  // An extended WebP whose canvas is 16384 x 16384 (each stored minus one, in 24 bits).
  const std::string webp(
      "RIFF\x20\x00\x00\x00WEBPVP8X\x0a\x00\x00\x00\x00\x00\x00\x00"
      "\xff\x3f\x00\xff\x3f\x00",
      30);
  const auto huge_webp = checkEncodedImage(webp, "huge.webp");
  ASSERT_FALSE(huge_webp.ok());
  EXPECT_NE(huge_webp.error().message.find("declares 16384x16384"), std::string::npos);
  // TIFFs of either byte order whose first directory declares a width of 70000 (a LONG) and a
  // height of 60000 (a SHORT).
  const std::string tiff_little(
      "II*\x00\x08\x00\x00\x00\x02\x00"
      "\x00\x01\x04\x00\x01\x00\x00\x00\x70\x11\x01\x00"
      "\x01\x01\x03\x00\x01\x00\x00\x00\x60\xEA\x00\x00",
      34);
  const std::string tiff_big(
      "MM\x00*\x00\x00\x00\x08\x00\x02"
      "\x01\x00\x00\x04\x00\x00\x00\x01\x00\x01\x11\x70"
      "\x01\x01\x00\x03\x00\x00\x00\x01\xEA\x60\x00\x00",
      34);
  for (const std::string& tiff : {tiff_little, tiff_big}) {
    const auto huge_tiff = checkEncodedImage(tiff, "huge.tif");
    ASSERT_FALSE(huge_tiff.ok());
    EXPECT_NE(huge_tiff.error().message.find("declares 70000x60000"), std::string::npos)
        << huge_tiff.error().message;
  }
  // A directory beyond the file's end says no size: decoding refuses it.
  EXPECT_TRUE(checkEncodedImage(std::string("II*\x00\xFF\xFF\x00\x00", 8), "cut.tif").ok());
}

TEST(LoadColorImage, RefusesGrayscaleAndSixteenBitFiles) {
  const auto gray = scratch("gray.png");
  cv::imwrite(gray.string(), cv::Mat(64, 64, CV_8UC1, cv::Scalar(100)));
  auto from_gray = loadColorImage(gray.string());
  ASSERT_FALSE(from_gray.ok());
  EXPECT_NE(from_gray.error().message.find("grayscale"), std::string::npos);

  const auto deep = scratch("deep.png");
  cv::imwrite(deep.string(), cv::Mat(64, 64, CV_16UC3, cv::Scalar(1000, 2000, 3000)));
  auto from_deep = loadColorImage(deep.string());
  ASSERT_FALSE(from_deep.ok());
  EXPECT_NE(from_deep.error().message.find("16-bit"), std::string::npos);
}

}  // namespace
}  // namespace hybridcat::vision
