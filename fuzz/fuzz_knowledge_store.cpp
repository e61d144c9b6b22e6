// Opening a knowledge file (every command with --kb): a damaged or foreign SQLite file is
// refused with an error, or read completely (each task's learner and every episode).

#include <filesystem>

#include "fuzz_input.h"
#include "hybridcat/io/knowledge_store.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hybridcat;
  const fuzz::InputFile file(data, size, "kb.db");
  const std::string& path = file.path();
  {
    auto store = io::KnowledgeStore::open(path, io::StoreAccess::ReadOnly);
    if (store) {
      (void)store->learner();
      (void)store->episodes();
      // Every task the file names, as `kb --task` opens it.
      if (auto tasks = store->tasks()) {
        for (std::size_t t = 1; t < tasks->size() && t < 4; ++t) {
          auto other =
              io::KnowledgeStore::open(path, io::StoreAccess::ReadOnly, {}, (*tasks)[t].name);
          if (other) {
            (void)other->learner();
            (void)other->episodes();
          }
        }
      }
    }
  }
  for (const char* suffix : {"-wal", "-shm", "-journal", "-writer"}) {
    std::filesystem::remove(path + suffix);
  }
  return 0;
}
