// The labels CSV reader (perception-eval, train --photos): any file gives rows or an error.

#include "fuzz_input.h"
#include "hybridcat/io/labels_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = hybridcat::fuzz::writeInput(data, size, "labels.csv");
  auto rows = hybridcat::io::readLabelsCsv(path);
  if (rows) (void)hybridcat::io::objectOfRows(*rows);
  return 0;
}
