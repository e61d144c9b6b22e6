// The labels CSV reader (perception-eval, train --photos): any file gives rows or an error.

#include "fuzz_input.h"
#include "hybridcat/io/labels_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const hybridcat::fuzz::InputFile file(data, size, "labels.csv");
  auto rows = hybridcat::io::readLabelsCsv(file.path());
  if (rows) (void)hybridcat::io::objectOfRows(*rows);
  return 0;
}
