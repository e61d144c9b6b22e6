#include "hybridcat/core/provenance.h"

#include <gtest/gtest.h>

#include "hybridcat/version.h"

namespace hybridcat {
namespace {

TEST(Provenance, NamesTheBuildTheFormatTheRunTheTimeAndTheHost) {
  const Provenance p = makeProvenance("hybridcat-sort", 1, "default --set theta_mc=0.5", 7);
  EXPECT_EQ(p.hybridcat, kVersion);
  EXPECT_EQ(p.seed, 7u);
  ASSERT_EQ(p.time.size(), 20u);  // 2026-12-16T20:50:00Z
  EXPECT_EQ(p.time[10], 'T');
  EXPECT_EQ(p.time.back(), 'Z');
  EXPECT_FALSE(p.host.empty());
  const std::string line = provenanceComment(p);
  EXPECT_EQ(line, "# hybridcat " + std::string(kVersion) +
                      "; format hybridcat-sort 1; configuration default --set theta_mc=0.5; "
                      "seed 7; time " +
                      p.time + "; host " + p.host);
  EXPECT_EQ(provenanceComment(makeProvenance("hybridcat-x", 2)).find("seed"), std::string::npos);
}

}  // namespace
}  // namespace hybridcat
