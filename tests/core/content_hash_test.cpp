#include "hybridcat/core/content_hash.h"

#include <gtest/gtest.h>

namespace hybridcat {
namespace {

TEST(ContentHash, IsThePublishedFnv1aOfTheBytes) {
  // The 64-bit FNV-1a test vectors of its definition: "" and "a".
  EXPECT_EQ(contentHash(""), "fnv1a-64:cbf29ce484222325");
  EXPECT_EQ(contentHash("a"), "fnv1a-64:af63dc4c8601ec8c");
  EXPECT_EQ(contentHash("foobar"), "fnv1a-64:85944171f73967e8");
}

TEST(ContentHash, EveryByteCountsAndNulBytesToo) {
  const std::string picture("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16);
  std::string changed = picture;
  changed[9] = '\x01';
  EXPECT_NE(contentHash(picture), contentHash(changed));
  EXPECT_NE(contentHash(picture), contentHash(picture.substr(0, 15)));
  EXPECT_EQ(contentHash(picture), contentHash(std::string(picture)));
}

}  // namespace
}  // namespace hybridcat
