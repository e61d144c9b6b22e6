// The stream CSV reader (sort --stream, session --stream): any bytes give a stream or an
// error, and a stream it reads is one its writer writes back the same.

#include <cstdlib>
#include <sstream>

#include "fuzz_input.h"
#include "hybridcat/io/stream_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in{std::string(hybridcat::fuzz::asText(data, size))};
  auto stream = hybridcat::io::readStreamCsv(in, "fuzz.csv");
  if (!stream) return 0;
  std::ostringstream written;
  hybridcat::io::writeStreamCsv(written, *stream);
  std::istringstream again(written.str());
  auto reread = hybridcat::io::readStreamCsv(again, "rewritten.csv", &stream->actions);
  if (!reread || !(*reread == *stream)) std::abort();
  return 0;
}
